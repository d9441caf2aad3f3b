#include "zoo/arap_solver.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <random>

#include "zoo/deformation_metrics.h"
#include "zoo/error.h"
#include "zoo/primitives.h"

namespace zoo {
namespace {

Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> g;
  Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
  q.normalize();
  return q.toRotationMatrix();
}

Eigen::Matrix3d svd_rotation(const Eigen::Matrix3d& M) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d U = svd.matrixU();
  if ((U * svd.matrixV().transpose()).determinant() < 0) U.col(2) *= -1;
  return U * svd.matrixV().transpose();
}

TEST(FitRotation, MatchesTheSvdAnswerFromAnyStart) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.05, 3.0);
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Matrix3d Rtrue = random_rotation(rng);
    const Eigen::Matrix3d Q = random_rotation(rng);
    // Anisotropic SPD factor, sometimes nearly flat (one-rings of smooth surfaces are nearly planar).
    Eigen::Vector3d s(u(rng), u(rng), trial % 3 == 0 ? 1e-6 : u(rng));
    const Eigen::Matrix3d M = Rtrue * Q * s.asDiagonal() * Q.transpose();
    Eigen::Matrix3d R = trial % 2 ? Eigen::Matrix3d::Identity() : random_rotation(rng);
    fit_rotation(M, R);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
    EXPECT_LT((R - Rtrue).cwiseAbs().maxCoeff(), 1e-9) << "trial " << trial;
  }
}

TEST(FitRotation, NeverReturnsAReflection) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Matrix3d M = Eigen::Matrix3d::Random();
    if (M.determinant() > 0) M.col(0) *= -1;  // det M < 0: the orthogonal polar factor is a reflection
    Eigen::Matrix3d R = random_rotation(rng);
    fit_rotation(M, R);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
    EXPECT_LT((R - svd_rotation(M)).cwiseAbs().maxCoeff(), 1e-7) << "trial " << trial;
    EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  }
}

TEST(FitRotation, KeepsTheWarmStartWhenThereIsNoInformation) {
  std::mt19937 rng(3);
  const Eigen::Matrix3d R0 = random_rotation(rng);
  Eigen::Matrix3d R = R0;
  fit_rotation(Eigen::Matrix3d::Zero(), R);
  EXPECT_LT((R - R0).cwiseAbs().maxCoeff(), 1e-14);
  Eigen::Matrix3d nan = Eigen::Matrix3d::Constant(std::nan(""));
  fit_rotation(nan, R);
  EXPECT_LT((R - R0).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_TRUE(R.allFinite());
}

TEST(FitRotation, EveryLaneOfABatchGetsTheAnswerItGetsAlone) {
  // The solver fits four vertices per SIMD pass; lanes that converge at once, need many steps, carry no
  // information or need the SVD fallback sit side by side and must not disturb one another.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.05, 3.0);
  std::vector<Eigen::Matrix3d> M, R;
  std::vector<Eigen::Quaterniond> q;
  for (int k = 0; k < 103; ++k) {  // not a multiple of four: the tail is padded
    const Eigen::Matrix3d Rtrue = random_rotation(rng);
    Eigen::Matrix3d m;
    switch (k % 6) {
      case 0: m = Rtrue * Eigen::Vector3d(u(rng), u(rng), u(rng)).asDiagonal(); break;  // far from the start
      case 1: m = Eigen::Matrix3d::Zero(); break;                                       // no information
      case 2: m = Eigen::Matrix3d::Random(); break;                                     // any, maybe det < 0
      case 3: m = Rtrue * Eigen::Vector3d(1.0, 1e-9, 0.0).asDiagonal(); break;          // rank one
      case 4: m = Eigen::Matrix3d::Constant(std::nan("")); break;                       // garbage
      default: m = Rtrue * Eigen::Vector3d(2.0, 1.0, 1e-6).asDiagonal(); break;         // nearly flat
    }
    M.push_back(m);
    q.push_back(Eigen::Quaterniond(random_rotation(rng)));
  }
  std::vector<Eigen::Quaterniond> q_batch = q;
  R.resize(M.size());
  fit_rotations(static_cast<int>(M.size()), M.data(), q_batch.data(), R.data());
  for (size_t k = 0; k < M.size(); ++k) {
    Eigen::Quaterniond qk = q[k];
    Eigen::Matrix3d Rk;
    fit_rotations(1, &M[k], &qk, &Rk);
    EXPECT_EQ(R[k], Rk) << "matrix " << k;
    EXPECT_EQ(q_batch[k].coeffs(), qk.coeffs()) << "matrix " << k;
    EXPECT_NEAR(R[k].determinant(), 1.0, 1e-12) << "matrix " << k;
    if (k % 6 == 1 || k % 6 == 4) {
      EXPECT_LT((R[k] - q[k].toRotationMatrix()).cwiseAbs().maxCoeff(), 1e-15);
    }
    if (k % 6 == 0 || k % 6 == 2 || k % 6 == 5) {
      EXPECT_LT((R[k] - svd_rotation(M[k])).cwiseAbs().maxCoeff(), 1e-7) << "matrix " << k;
    }
  }
}

// A cylinder along Z; handles = the bottom ring(s) and the top ring(s).
struct Tube {
  Mesh mesh = make_cylinder(0.15, 4.0, 40, 16);
  int rings = 40, segments = 16;
  std::vector<int> ring(int r) const {
    std::vector<int> v;
    for (int s = 0; s < segments; ++s) v.push_back(r * segments + s);
    return v;
  }
};

Points gather(const Points& P, const std::vector<int>& idx) {
  Points out(static_cast<Eigen::Index>(idx.size()), 3);
  for (size_t k = 0; k < idx.size(); ++k) out.row(static_cast<Eigen::Index>(k)) = P.row(idx[k]);
  return out;
}

Points transform(const Points& P, const Eigen::Isometry3d& T) {
  Points out(P.rows(), 3);
  for (Eigen::Index i = 0; i < P.rows(); ++i) out.row(i) = (T * Vec3(P.row(i).transpose())).transpose();
  return out;
}

class ArapEnergies : public ::testing::TestWithParam<ArapEnergy> {};

TEST_P(ArapEnergies, HandlesMovedByOneRigidMotionGiveThatRigidMotion) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.rotate(Eigen::AngleAxisd(1.1, Vec3(1, 2, 0.5).normalized()));
  T.pretranslate(Vec3(0.3, -2.0, 5.0));
  ArapOptions opt;
  opt.energy = GetParam();
  {
    // From rest: the solver has to find the rotation itself.
    const Mesh s = make_sphere(1.0, 16, 24);
    std::vector<int> handles;
    for (int v = 0; v < s.vertex_count(); v += 7) handles.push_back(v);
    const Points expected = transform(s.V, T);
    ArapSolver arap;
    arap.precompute(s.V, s.F, handles, opt);
    Points P = s.V;
    const auto stats = arap.solve(gather(expected, handles), P, 300, 0.0);
    EXPECT_LT((P - expected).cwiseAbs().maxCoeff(), 1e-9) << "after " << stats.iterations << " iterations";
  }
  {
    // A long tube converges slowly from rest; from a rigidly moved guess the answer must stay exact when the
    // first rotations are fitted to that guess (fit_initial_rotations; the default keeps the solver's own
    // rotations, identity after precompute, as CGAL, and needs many iterations from such a guess).
    Tube t;
    std::vector<int> handles = t.ring(0);
    for (int v : t.ring(t.rings)) handles.push_back(v);
    const Points expected = transform(t.mesh.V, T);
    ArapSolver arap;
    ArapOptions warm = opt;
    warm.fit_initial_rotations = true;
    arap.precompute(t.mesh.V, t.mesh.F, handles, warm);
    Points P = expected;
    const auto stats = arap.solve(gather(expected, handles), P, 5, 0.0);
    EXPECT_LT((P - expected).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LT(stats.energy.back(), 1e-20);
  }
}

TEST_P(ArapEnergies, EnergyNeverIncreasesAndHandlesAreMetExactly) {
  Tube t;
  std::vector<int> handles = t.ring(0);
  const std::vector<int> top = t.ring(t.rings);
  handles.insert(handles.end(), top.begin(), top.end());
  // Bend: the top ring turned 90° about X and moved sideways.
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(Vec3(0, 2.5, 2.5));
  T.rotate(Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitX()));  // end tangent +Z -> +Y: a quarter circle
  T.translate(Vec3(0, 0, -4.0));
  Points targets = gather(t.mesh.V, handles);
  for (size_t k = t.segments; k < handles.size(); ++k)
    targets.row(static_cast<Eigen::Index>(k)) = (T * Vec3(t.mesh.V.row(handles[k]).transpose())).transpose();

  ArapSolver arap;
  ArapOptions opt;
  opt.energy = GetParam();
  arap.precompute(t.mesh.V, t.mesh.F, handles, opt);
  Points P = t.mesh.V;
  const auto stats = arap.solve(targets, P, 60, 0.0);
  ASSERT_EQ(stats.energy.size(), static_cast<size_t>(stats.iterations) + 1);
  for (size_t k = 1; k < stats.energy.size(); ++k)
    EXPECT_LE(stats.energy[k], stats.energy[k - 1] * (1 + 1e-12) + 1e-14) << "iteration " << k;
  EXPECT_LT(stats.energy.back(), 0.5 * stats.energy.front());
  for (size_t k = 0; k < handles.size(); ++k)
    EXPECT_EQ(Vec3(P.row(handles[k]).transpose()), Vec3(targets.row(static_cast<Eigen::Index>(k)).transpose()));
  EXPECT_NEAR(arap.energy(P), stats.energy.back(), 1e-12 * stats.energy.back());

  // The tube bends instead of stretching: edge lengths stay within a few percent.
  std::vector<double> change;
  for (int f = 0; f < t.mesh.face_count(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = t.mesh.F(f, k), j = t.mesh.F(f, (k + 1) % 3);
      const double l0 = (t.mesh.V.row(i) - t.mesh.V.row(j)).norm(), l1 = (P.row(i) - P.row(j)).norm();
      change.push_back(std::abs(l1 - l0) / l0);
    }
  std::sort(change.begin(), change.end());
  EXPECT_LT(change[change.size() / 2], 0.02) << "median relative edge-length change";
  EXPECT_LT(change[change.size() * 95 / 100], 0.06) << "95th percentile";
  EXPECT_EQ(measure_deformation(t.mesh.V, P, t.mesh.F).flipped_triangles, 0);
}

TEST_P(ArapEnergies, WarmStartAndRefactoringAgreeWithAFreshSolve) {
  Tube t;
  std::vector<int> handles = t.ring(0);
  const std::vector<int> top = t.ring(t.rings);
  handles.insert(handles.end(), top.begin(), top.end());
  Points targets = gather(t.mesh.V, handles);
  for (size_t k = t.segments; k < handles.size(); ++k) targets(static_cast<Eigen::Index>(k), 0) += 1.0;

  ArapOptions opt;
  opt.energy = GetParam();
  ArapSolver a;
  a.precompute(t.mesh.V, t.mesh.F, t.ring(0), opt);  // different set first, then switch
  a.set_constrained(handles);
  ArapSolver b;
  b.precompute(t.mesh.V, t.mesh.F, handles, opt);
  Points Pa = t.mesh.V, Pb = t.mesh.V;
  a.solve(targets, Pa, 20);
  b.solve(targets, Pb, 20);
  EXPECT_LT((Pa - Pb).cwiseAbs().maxCoeff(), 1e-10);
  // Continuing from the previous result starts at the previous energy (warm start).
  const auto more = b.solve(targets, Pb, 5);
  EXPECT_LE(more.energy.back(), more.energy.front());
}

TEST_P(ArapEnergies, OneCoreAndTwoCoresGiveTheSameBits) {
  // Large meshes use both cores (parallel_threshold picks), small ones one. Every row of the back-substitution
  // sees the same operations in the same order either way (SupernodalLdlt), so the result has the same bits.
  Tube t;
  std::vector<int> handles = t.ring(0);
  const std::vector<int> top = t.ring(t.rings);
  handles.insert(handles.end(), top.begin(), top.end());
  Points targets = gather(t.mesh.V, handles);
  for (size_t k = t.segments; k < handles.size(); ++k)
    targets.row(static_cast<Eigen::Index>(k)) += Eigen::RowVector3d(1.0, 0.5, -0.3);
  ArapOptions serial, split;
  serial.energy = split.energy = GetParam();
  serial.parallel_threshold = 1 << 30;
  split.parallel_threshold = 0;
  ArapSolver a, b;
  a.precompute(t.mesh.V, t.mesh.F, handles, serial);
  b.precompute(t.mesh.V, t.mesh.F, handles, split);
  Points Pa = t.mesh.V, Pb = t.mesh.V;
  a.solve(targets, Pa, 15, 0.0);
  b.solve(targets, Pb, 15, 0.0);
  EXPECT_GT((Pa - t.mesh.V).cwiseAbs().maxCoeff(), 0.1);  // it did deform
  EXPECT_EQ((Pa - Pb).cwiseAbs().maxCoeff(), 0.0);
}

TEST_P(ArapEnergies, ASmallFreeBandSkipsTheRestAndKeepsTheEnergyExact) {
  // Surface refinement's case: most vertices constrained (two rigid halves), a band of 5 rings free. The
  // local steps after the first visit only the band and its neighbours (the active set); the energy they
  // report must still be the whole mesh's (the full pass of energy() agrees), never increase, and the band
  // must really move.
  Tube t;
  std::vector<int> handles;
  Points targets(0, 3);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(Vec3(0, 0, 2.0));
  T.rotate(Eigen::AngleAxisd(0.9, Vec3::UnitX()));
  T.translate(Vec3(0, 0, -2.0));
  for (int r = 0; r <= t.rings; ++r) {
    if (r >= 18 && r <= 22) continue;
    for (int v : t.ring(r)) handles.push_back(v);
  }
  targets = gather(t.mesh.V, handles);
  for (Eigen::Index k = 0; k < targets.rows(); ++k)
    if (t.mesh.V(handles[static_cast<size_t>(k)], 2) > 2.0)
      targets.row(k) = (T * Vec3(targets.row(k).transpose())).transpose();
  ArapOptions opt;
  opt.energy = GetParam();
  ArapSolver arap;
  arap.precompute(t.mesh.V, t.mesh.F, handles, opt);
  Points P = t.mesh.V;
  const ArapSolveStats st = arap.solve(targets, P, 12);
  ASSERT_TRUE(P.allFinite());
  for (size_t k = 2; k < st.energy.size(); ++k) EXPECT_LE(st.energy[k], st.energy[k - 1] * (1 + 1e-9)) << k;
  const double full = arap.energy(P);
  EXPECT_NEAR(st.energy.back(), full, 1e-9 * std::max(full, 1e-12));
  EXPECT_GT((P - t.mesh.V).rowwise().norm().maxCoeff(), 0.1);
  // A second solve from this result continues exactly where the first stopped (the kept rotations).
  Points P2 = P;
  const ArapSolveStats st2 = arap.solve(targets, P2, 3);
  EXPECT_LE(st2.energy.back(), st.energy.back() * (1 + 1e-9));
}

INSTANTIATE_TEST_SUITE_P(BothEnergies, ArapEnergies, ::testing::Values(ArapEnergy::Spokes, ArapEnergy::SpokesAndRims),
                         [](const auto& tp) { return tp.param == ArapEnergy::Spokes ? "Spokes" : "SpokesAndRims"; });

TEST(Arap, ComponentsWithoutConstraintsStayWhereTheyAre) {
  Mesh a = make_box(Vec3(1, 1, 1), 2), b = make_box(Vec3(1, 1, 1), 2);
  Mesh m;
  m.V.resize(a.V.rows() + b.V.rows(), 3);
  m.V << a.V, (b.V.rowwise() + Eigen::RowVector3d(5, 0, 0));
  m.F.resize(a.F.rows() + b.F.rows(), 3);
  m.F << a.F, (b.F.array() + static_cast<int>(a.V.rows())).matrix();
  ArapSolver arap;
  arap.precompute(m.V, m.F, {0});
  EXPECT_EQ(arap.held_vertices().size(), static_cast<size_t>(b.V.rows()));
  Points P = m.V;
  Points target(1, 3);
  target << m.V.row(0) + Eigen::RowVector3d(0, 0, 1);
  arap.solve(target, P, 5);
  EXPECT_TRUE(P.allFinite());
  EXPECT_EQ(P.bottomRows(b.V.rows()), m.V.bottomRows(b.V.rows()));
  EXPECT_EQ(Vec3(P.row(0).transpose()), Vec3(target.row(0).transpose()));
}

TEST(Arap, RejectsBadInputWithClearMessages) {
  Tube t;
  ArapSolver arap;
  EXPECT_THROW(arap.precompute(t.mesh.V, t.mesh.F, {}), InvalidInput);
  EXPECT_THROW(arap.precompute(t.mesh.V, t.mesh.F, {0, 0}), InvalidInput);
  try {
    arap.precompute(t.mesh.V, t.mesh.F, {1, 100000});
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("100000"), std::string::npos);
  }
  Points bad = t.mesh.V;
  bad(3, 1) = std::nan("");
  EXPECT_THROW(arap.precompute(bad, t.mesh.F, {0}), InvalidInput);
  Triangles badF = t.mesh.F;
  badF(2, 1) = -1;
  EXPECT_THROW(arap.precompute(t.mesh.V, badF, {0}), InvalidInput);
  EXPECT_THROW(arap.solve(Points::Zero(1, 3), bad, 1), InvalidInput);  // before precompute

  arap.precompute(t.mesh.V, t.mesh.F, {0, 1});
  Points P = t.mesh.V;
  Points targets = gather(t.mesh.V, {0, 1});
  targets(1, 2) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(arap.solve(targets, P, 3), InvalidInput);
  EXPECT_EQ(P, t.mesh.V) << "a rejected solve must not touch the positions";
  EXPECT_THROW(arap.solve(Points::Zero(3, 3), P, 3), InvalidInput);
  Points short_guess = Points::Zero(5, 3);
  EXPECT_THROW(arap.solve(gather(t.mesh.V, {0, 1}), short_guess, 3), InvalidInput);
}

TEST(Arap, DegenerateTrianglesDoNotProduceNaN) {
  Mesh m = make_cylinder(0.2, 2.0, 10, 12);
  // Collapse one triangle to a point and make another a needle.
  m.V.row(m.F(5, 1)) = m.V.row(m.F(5, 0));
  m.V.row(m.F(30, 2)) = 0.5 * (m.V.row(m.F(30, 0)) + m.V.row(m.F(30, 1)));
  ArapSolver arap;
  arap.precompute(m.V, m.F, {0, 1, 2});
  Points P = m.V;
  Points targets = gather(m.V, {0, 1, 2});
  targets.col(1).array() += 0.5;
  const auto stats = arap.solve(targets, P, 10);
  EXPECT_TRUE(P.allFinite());
  for (double e : stats.energy) EXPECT_TRUE(std::isfinite(e));
}

}  // namespace
}  // namespace zoo
