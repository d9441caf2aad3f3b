// Whole-surface ARAP on real zoo meshes with many negative cotangent weights (cow 16%, triceratops 17%,
// camel 12%): a large bend flips no triangle with the default (clamped) weights, while raw spokes weights
// demonstrably do (the remedy of docs/arap.md matters).
#include <gtest/gtest.h>

#include "support/deform_scenarios.h"
#include "support/test_support.h"
#include "zoo/arap_solver.h"
#include "zoo/cotangent.h"
#include "zoo/deformation_metrics.h"
#include "zoo/error.h"
#include "zoo/mesh_io.h"

namespace zoo {
namespace {

struct Case {
  const char* mesh;
  ArapEnergy energy;
};

class ZooArap : public ::testing::TestWithParam<Case> {};

TEST_P(ZooArap, LargeBendFlipsNoTriangle) {
  ZOO_REQUIRE_ZOO_MESH(GetParam().mesh);
  const Mesh m = read_mesh(test::zoo_mesh(GetParam().mesh));
  ASSERT_GE(negative_cotangent_share(m.V, m.F), 0.10);
  const auto sc = test::bend_scenario(m.V);
  ArapSolver arap;
  ArapOptions opt;
  opt.energy = GetParam().energy;
  arap.precompute(m.V, m.F, sc.handles, opt);
  Points P = m.V;
  const auto stats = arap.solve(sc.targets, P, 100);  // the CLI default
  ASSERT_TRUE(P.allFinite());
  for (size_t k = 1; k < stats.energy.size(); ++k) EXPECT_LE(stats.energy[k], stats.energy[k - 1] * (1 + 1e-9));
  const DeformationQuality q = measure_deformation(m.V, P, m.F);
  EXPECT_EQ(q.flipped_triangles, 0);
  EXPECT_LT(q.edge_distortion_mean, 0.03);
  // The deformation really is large: the moved end travelled a quarter of the length or more.
  const double len = (m.V.colwise().maxCoeff() - m.V.colwise().minCoeff()).maxCoeff();
  EXPECT_GT((P.row(sc.handles.back()) - m.V.row(sc.handles.back())).norm(), 0.2 * len);
}

INSTANTIATE_TEST_SUITE_P(NegativeCotangentMeshes, ZooArap,
                         ::testing::Values(Case{"cow", ArapEnergy::SpokesAndRims}, Case{"cow", ArapEnergy::Spokes},
                                           Case{"triceratops", ArapEnergy::SpokesAndRims},
                                           Case{"triceratops", ArapEnergy::Spokes},
                                           Case{"camel", ArapEnergy::SpokesAndRims}, Case{"camel", ArapEnergy::Spokes}),
                         [](const auto& tp) {
                           return std::string(tp.param.mesh) +
                                  (tp.param.energy == ArapEnergy::Spokes ? "_spokes" : "_spokes_and_rims");
                         });

TEST(ZooArapRemedy, RawSpokesWeightsFlipTrianglesOnTheCow) {
  // The problem the clamped weights solve, reproduced: same mesh, same bend, raw signed weights.
  ZOO_REQUIRE_ZOO_MESH("cow");
  const Mesh m = read_mesh(test::zoo_mesh("cow"));
  const auto sc = test::bend_scenario(m.V);
  ArapSolver arap;
  ArapOptions opt;
  opt.energy = ArapEnergy::Spokes;
  opt.weights = WeightPolicy::Raw;
  arap.precompute(m.V, m.F, sc.handles, opt);
  Points P = m.V;
  arap.solve(sc.targets, P, 60);
  EXPECT_GT(measure_deformation(m.V, P, m.F).flipped_triangles, 0);
}

TEST(ZooArapRemedy, SignedSpokesAndRimsWeightsStayPositiveDefiniteOnSlivers) {
  // The triceratops has two slivers (smallest angle sine 3.5e-6). With a cotangent bound per corner their
  // stiffness was indefinite and so was L_ff; with one denominator per triangle (cotangent.h) each triangle's
  // signed ½-cot stiffness is positive semi-definite, so the raw weights (CGAL's) factor, the default (Auto)
  // uses them, and the solve folds nothing and never raises the energy.
  ZOO_REQUIRE_ZOO_MESH("triceratops");
  const Mesh m = read_mesh(test::zoo_mesh("triceratops"));
  const auto sc = test::bend_scenario(m.V);
  for (WeightPolicy policy : {WeightPolicy::Raw, WeightPolicy::Auto}) {
    ArapSolver arap;
    ArapOptions opt;
    opt.weights = policy;
    ASSERT_NO_THROW(arap.precompute(m.V, m.F, sc.handles, opt)) << weight_policy_name(policy);
    EXPECT_EQ(arap.options().weights, WeightPolicy::Raw);
    Points P = m.V;
    const ArapSolveStats st = arap.solve(sc.targets, P, 30);
    ASSERT_TRUE(P.allFinite());
    for (size_t k = 2; k < st.energy.size(); ++k) EXPECT_LE(st.energy[k], st.energy[k - 1] * (1 + 1e-9)) << k;
    EXPECT_EQ(measure_deformation(m.V, P, m.F).flipped_triangles, 0);
  }
  // Spokes keep the floor by default: their one-ring cells are not non-negative with signed weights.
  ArapSolver spokes;
  ArapOptions opt;
  opt.energy = ArapEnergy::Spokes;
  spokes.precompute(m.V, m.F, sc.handles, opt);
  EXPECT_EQ(spokes.options().weights, WeightPolicy::Clamped);
}

}  // namespace
}  // namespace zoo
