// Surface refinement and pins (docs/arap.md): a refined 90° knee / elbow (the zoo bear, Y-up, and the zoo cow
// turned to Z-up) distorts the joint's triangles less than LBS and DQS (volume and self-intersections are
// measured and printed too, and docs/arap.md reports them: refinement does NOT beat LBS on those two on every
// joint, so they are not asserted); a fixed foot keeps its surface in place with and without refinement; the
// held set does not depend on the pose; the seam distances behind SurfaceRefineOptions::band.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "support/joint_bend.h"
#include "support/test_support.h"
#include "zoo/error.h"
#include "zoo/project.h"
#include "zoo/rig.h"
#include "zoo/surface_refine.h"

namespace zoo {
namespace {

const Rig& bear_rig() {
  static const Rig rig = test::bend_rig(test::BendAnimal::BearYUp);
  return rig;
}

const Rig& cow_z_up_rig() {
  static const Rig rig = test::bend_rig(test::BendAnimal::CowZUp);
  return rig;
}

struct BendCase {
  test::BendAnimal animal;
  const char* joint;
  /// Refined distortion below this times LBS's and DQS's: the bear's cases keep the bound they had before the
  /// cow joined (0.5); the Z-up cow's measured ratios are 0.50 (knee) and 0.81 (elbow).
  double ratio;
};

class JointBendTest : public ::testing::TestWithParam<BendCase> {};

TEST_P(JointBendTest, RefinedDistortsTheJointLessThanLbsAndDqs) {
  ZOO_REQUIRE_ZOO_MESH("bear");
  ZOO_REQUIRE_ZOO_MESH("cow");
  const BendCase bc = GetParam();
  const Rig& rig = bc.animal == test::BendAnimal::BearYUp ? bear_rig() : cow_z_up_rig();
  const int joint = rig.skeleton().find(bc.joint);
  ASSERT_GE(joint, 0);
  const test::JointBend bend = test::bend_joint(rig.skeleton(), joint, M_PI / 2);
  const test::BendComparison c = test::compare_bend(rig.surface(), rig.weights(), bend, 50);
  ASSERT_TRUE(c.refined_surface.allFinite());
  const std::string what = std::string(test::bend_animal_name(bc.animal)) + " " + bc.joint;
  std::printf(
      "[ bend ] %s: volume change LBS %.3f DQS %.3f refined %.3f; distortion %.3f %.3f %.3f; "
      "intersections %d %d %d\n",
      what.c_str(), c.lbs.volume_change, c.dqs.volume_change, c.refined.volume_change, c.lbs.joint_distortion,
      c.dqs.joint_distortion, c.refined.joint_distortion, c.lbs.self_intersections, c.dqs.self_intersections,
      c.refined.self_intersections);
  // Measured (docs/arap.md): bear 0.19 / 0.20 LBS, 0.05 / 0.07 refined; Z-up cow 0.26 / 0.18 LBS, 0.13 / 0.15
  // refined. Volume and self-intersections are NOT asserted: refinement does not beat LBS on them on every
  // joint (the bear's knee and elbow lose more volume and fold more), see docs/arap.md.
  EXPECT_LT(c.refined.joint_distortion, bc.ratio * c.lbs.joint_distortion) << what;
  EXPECT_LT(c.refined.joint_distortion, bc.ratio * c.dqs.joint_distortion) << what;
  EXPECT_GT(c.lbs.joint_distortion, 0.05) << "the bend must hurt LBS at all";
  // Held vertices stay exactly at their skinned positions.
  for (int v : dominated_vertices(rig.weights(), 0.95)) ASSERT_EQ(c.refined_surface.row(v), c.lbs_surface.row(v));
}

// The example skeletons: thigh.L is the knee (joints are named after the bone ending there), upperarm.L the
// elbow.
INSTANTIATE_TEST_SUITE_P(KneeAndElbow, JointBendTest,
                         ::testing::Values(BendCase{test::BendAnimal::BearYUp, "thigh.L", 0.5},
                                           BendCase{test::BendAnimal::BearYUp, "upperarm.L", 0.5},
                                           BendCase{test::BendAnimal::CowZUp, "thigh.L", 0.9},
                                           BendCase{test::BendAnimal::CowZUp, "upperarm.L", 0.9}),
                         [](const ::testing::TestParamInfo<BendCase>& p) {
                           return std::string(p.param.animal == test::BendAnimal::BearYUp ? "BearYUp" : "CowZUp") +
                                  (std::string(p.param.joint) == "thigh.L" ? "Knee" : "Elbow");
                         });

double foot_drift(Rig& rig, int refine) {
  const Skeleton& sk = rig.skeleton();
  const int foot = sk.find("foot.L"), head = sk.find("head");
  std::vector<int> handles{rig.pseudo_mesh().joint_vertex[foot], rig.pseudo_mesh().joint_vertex[head],
                           rig.pseudo_mesh().joint_vertex[sk.find("foot.R")]};
  rig.reset_pose();
  rig.set_handles(handles);
  rig.set_refine_iterations(refine);
  Points targets = rig.handle_positions();
  const double diag = bounding_box_diagonal(rig.surface().V);
  targets.row(1) += Eigen::RowVector3d(0.15, -0.1, 0.1) * diag;  // the head moves far: the body bends
  rig.pose(targets, 50);
  EXPECT_TRUE(rig.pinned_bones()[sk.bone_of_joint(foot)]);
  const Points& P = rig.posed_surface();
  const int b = sk.bone_of_joint(foot);
  double drift = 0;
  int count = 0;
  for (int i = 0; i < rig.surface().vertex_count(); ++i)
    if (rig.weights().bone(i, 0) == b && rig.weights().weight(i, 0) >= 0.95) {
      drift = std::max(drift, (P.row(i) - rig.surface().V.row(i)).norm());
      ++count;
    }
  EXPECT_GT(count, 10);
  return drift / diag;
}

TEST(Pins, AFixedFootKeepsItsSurfaceWithAndWithoutRefinement) {
  ZOO_REQUIRE_ZOO_MESH("bear");
  Rig rig = Rig::assemble(bear_rig().surface(), bear_rig().skeleton(), bear_rig().pseudo_mesh(), bear_rig().weights());
  rig.set_pin_fixed_bones(true);
  EXPECT_LE(foot_drift(rig, 0), 1e-3);
  EXPECT_LE(foot_drift(rig, 10), 1e-3);
  // The pose really moved the body.
  EXPECT_GT((rig.posed_surface() - rig.surface().V).rowwise().norm().maxCoeff(),
            0.05 * bounding_box_diagonal(rig.surface().V));
}

TEST(SurfaceRefine, HeldSetIsTheDominatedVerticesAndRefusesBadInput) {
  ZOO_REQUIRE_ZOO_MESH("bear");
  const Rig& rig = bear_rig();
  SurfaceRefiner r(rig.surface(), rig.weights());
  EXPECT_EQ(r.held(), dominated_vertices(rig.weights(), 0.95));
  EXPECT_GT(r.held().size(), 0u);
  EXPECT_LT(r.held().size(), static_cast<size_t>(rig.surface().vertex_count()));
  Points bad = rig.surface().V;
  bad(3, 1) = std::nan("");
  EXPECT_THROW(r.refine(bad, 3), InvalidInput);
  Points small(3, 3);
  EXPECT_THROW(r.refine(small, 3), InvalidInput);
  // The rest surface is a fixed point: refining it changes nothing (to rounding).
  Points P = rig.surface().V;
  r.refine(P, 5);
  EXPECT_LT((P - rig.surface().V).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Pins, HoldPinnedBonesIsContinuousAndExactWhereDominated) {
  SkinWeights w;
  w.influences = 2;
  w.bone.resize(3, 2);
  w.weight.resize(3, 2);
  w.bone << 0, 1, 0, 1, 1, 0;
  w.weight << 1.0, 0.0, 0.7, 0.3, 0.6, 0.4;
  Points rest(3, 3), skinned(3, 3);
  rest.setZero();
  skinned.setOnes();
  std::vector<Eigen::Isometry3d> T(2, Eigen::Isometry3d::Identity());
  T[1].translate(Vec3(1, 1, 1));
  EXPECT_EQ(hold_pinned_bones(T, w, rest, skinned), 1);
  EXPECT_EQ(skinned.row(0), rest.row(0));  // dominated by the pinned bone: at rest
  EXPECT_GT(skinned(1, 0), 0);             // in the band: between
  EXPECT_LT(skinned(1, 0), 1);
  EXPECT_EQ(skinned.row(2), Eigen::RowVector3d::Ones());  // the pinned bone has 0.4 < 0.5: untouched
}

TEST(SurfaceRefine, SeamDistancesAndTheBandHoldMoreButNeverLess) {
  ZOO_REQUIRE_ZOO_MESH("bear");
  const Rig& rig = bear_rig();
  const std::vector<double> d = seam_distances(rig.surface(), rig.weights());
  ASSERT_EQ(d.size(), static_cast<size_t>(rig.surface().vertex_count()));
  int zero = 0;
  for (int i = 0; i < rig.surface().vertex_count(); ++i) {
    ASSERT_GE(d[i], 0) << i;  // infinity only where no seam reaches
    zero += d[i] == 0;
  }
  EXPECT_GT(zero, 0);
  SurfaceRefineOptions o;
  o.band = 0.1;
  SurfaceRefiner narrow(rig.surface(), rig.weights(), o);
  const std::vector<int> dominated = dominated_vertices(rig.weights(), 0.95);
  EXPECT_GT(narrow.held().size(), dominated.size());
  EXPECT_TRUE(std::includes(narrow.held().begin(), narrow.held().end(), dominated.begin(), dominated.end()));
  o.band = 0;
  EXPECT_THROW(SurfaceRefiner(rig.surface(), rig.weights(), o), InvalidInput);
  // Wrongly sized weights are refused, not read out of bounds.
  SkinWeights w = rig.weights();
  w.bone.conservativeResize(10, w.bone.cols());
  w.weight.conservativeResize(10, w.weight.cols());
  EXPECT_THROW(seam_distances(rig.surface(), w), InvalidInput);
  Mesh bad = rig.surface();
  bad.F(0, 1) = bad.vertex_count() + 5;
  EXPECT_THROW(seam_distances(bad, rig.weights()), InvalidInput);
}

}  // namespace
}  // namespace zoo
