#include "zoo/weight_tools.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/weight_rig.h"
#include "zoo/error.h"

namespace zoo {
namespace {

using test::expect_valid_weights;
using test::WeightRig;

// Sum over mesh edges of the squared difference of one bone's weights: how rough its weights are.
double roughness(const Mesh& m, const Eigen::MatrixXd& D, int b) {
  double r = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) r += std::pow(D(m.F(f, k), b) - D(m.F(f, (k + 1) % 3), b), 2);
  return r;
}

// An asymmetric, rough version of the rig's weights: arm.L's weights speckled on the left.
SkinWeights speckled(const WeightRig& rig) {
  Eigen::MatrixXd D = skin_weights_to_dense(rig.weights, rig.skeleton.bone_count());
  const int L = rig.bone("arm.L");
  for (int i = 0; i < rig.mesh.vertex_count(); ++i)
    if (rig.mesh.V(i, 0) > 0.2 && i % 3 == 0) D(i, L) += 0.6;
  return skin_weights_from_dense(D, 3);
}

TEST(WeightTools, NormaliseAllKeepsLockedBones) {
  WeightRig rig;
  const int nb = rig.skeleton.bone_count(), nv = rig.mesh.vertex_count();
  SkinWeights w = rig.weights;
  for (int i = 0; i < nv; ++i) w.weight.row(i) *= 0.5 + (i % 7) * 0.2;  // rows no longer sum to 1
  BoneLocks locked(static_cast<size_t>(nb), 0);
  const int sp = rig.bone("spine");
  locked[sp] = 1;
  WeightToolReport rep;
  const SkinWeights n = normalize_weights(w, nb, locked, &rep);
  expect_valid_weights(n, nv, nb, w.influences);
  EXPECT_GT(rep.vertices_changed, 0);
  // The locked bone keeps its weight except where that is impossible (locked weight above 1, or nothing
  // unlocked to rescale), and those vertices are counted.
  const Eigen::MatrixXd W0 = skin_weights_to_dense(w, nb), N0 = skin_weights_to_dense(n, nb);
  int impossible = 0;
  for (int i = 0; i < nv; ++i) {
    const double unlocked = W0.row(i).sum() - W0(i, sp);
    if (W0(i, sp) > 1 || (unlocked == 0 && std::abs(W0(i, sp) - 1) > 1e-12))
      ++impossible;
    else
      ASSERT_EQ(N0(i, sp), W0(i, sp)) << "vertex " << i;
  }
  EXPECT_GT(impossible, 0);
  EXPECT_EQ(rep.locked_rescaled, impossible);
  // Unlocked ratios are kept.
  const Eigen::MatrixXd A = skin_weights_to_dense(w, nb), B = skin_weights_to_dense(n, nb);
  const int L = rig.bone("arm.L"), R = rig.bone("arm.R");
  for (int i = 0; i < nv; ++i)
    if (A(i, L) > 0 && A(i, R) > 0) {
      EXPECT_NEAR(B(i, L) / B(i, R), A(i, L) / A(i, R), 1e-9);
    }
  SkinWeights bad = w;
  bad.weight(5, 0) = -1;
  EXPECT_THROW(normalize_weights(bad, nb), InvalidInput);
}

TEST(WeightTools, LimitTotalDropsTheSmallestUnlocked) {
  WeightRig rig;
  const int nb = rig.skeleton.bone_count(), nv = rig.mesh.vertex_count();
  const Eigen::MatrixXd A = skin_weights_to_dense(rig.weights, nb);
  BoneLocks locked(static_cast<size_t>(nb), 0);
  locked[rig.bone("arm.R")] = 1;
  WeightToolReport rep;
  const SkinWeights w = limit_influences(rig.weights, nb, 2, locked, &rep);
  expect_valid_weights(w, nv, nb, 2, &rig.weights, locked);
  EXPECT_GT(rep.influences_dropped, 0);
  const SkinWeights one = limit_influences(rig.weights, nb, 1);
  expect_valid_weights(one, nv, nb, 1);
  for (int i = 0; i < nv; ++i) {
    int top = 0;
    A.row(i).maxCoeff(&top);
    EXPECT_EQ(one.bone(i, 0), top);
  }
  EXPECT_THROW(limit_influences(rig.weights, nb, 0), InvalidInput);
  EXPECT_THROW(limit_influences(rig.weights, nb, kMaxInfluences + 1), InvalidInput);
}

TEST(WeightTools, CleanDropsSmallWeights) {
  WeightRig rig;
  const int nb = rig.skeleton.bone_count(), nv = rig.mesh.vertex_count();
  BoneLocks locked(static_cast<size_t>(nb), 0);
  locked[rig.bone("spine")] = 1;
  const SkinWeights w = clean_weights(rig.weights, nb, 0.2, locked);
  expect_valid_weights(w, nv, nb, rig.weights.influences, &rig.weights, locked);
  const Eigen::MatrixXd D = skin_weights_to_dense(w, nb);
  int small = 0;
  for (int i = 0; i < nv; ++i) {
    int largest = -1;  // the largest unlocked weight is kept whatever its size
    for (int b = 0; b < nb; ++b)
      if (!locked[b] && D(i, b) > 0 && (largest < 0 || D(i, b) > D(i, largest))) largest = b;
    for (int b = 0; b < nb; ++b)
      if (!locked[b] && b != largest && D(i, b) > 0 && D(i, b) < 0.2) ++small;
  }
  EXPECT_EQ(small, 0);
}

TEST(WeightTools, SmoothMakesTheBoneSmootherAndKeepsLocks) {
  WeightRig rig;
  const int nb = rig.skeleton.bone_count(), nv = rig.mesh.vertex_count(), L = rig.bone("arm.L");
  const SkinWeights rough = speckled(rig);
  BoneLocks locked(static_cast<size_t>(nb), 0);
  locked[rig.bone("arm.R")] = 1;
  const SkinWeights s = smooth_bone_weights(rig.mesh, rough, nb, L, 4, 0.5, locked);
  expect_valid_weights(s, nv, nb, 3, &rough, locked);
  // Roughness counts the weights' legitimate gradient too: 4 steps remove the speckle (below the bone-heat
  // weights it was added to), and more steps smooth more.
  const double heat = roughness(rig.mesh, skin_weights_to_dense(rig.weights, nb), L);
  const double before = roughness(rig.mesh, skin_weights_to_dense(rough, nb), L);
  const double after = roughness(rig.mesh, skin_weights_to_dense(s, nb), L);
  const double more = roughness(rig.mesh, skin_weights_to_dense(smooth_bone_weights(rig.mesh, rough, nb, L, 8), nb), L);
  EXPECT_GT(before, heat);
  EXPECT_LT(after, heat);
  EXPECT_LT(more, after);
  EXPECT_THROW(smooth_bone_weights(rig.mesh, rough, nb, rig.bone("arm.R"), 4, 0.5, locked), InvalidInput);
  EXPECT_THROW(smooth_bone_weights(rig.mesh, rough, nb, nb, 4, 0.5), InvalidInput);
}

TEST(WeightTools, MirrorMakesWeightsSymmetric) {
  WeightRig rig;
  const int nb = rig.skeleton.bone_count(), nv = rig.mesh.vertex_count();
  const std::vector<int> twin = mirror_bone_map(rig.skeleton, rig.plane);
  EXPECT_EQ(twin[rig.bone("arm.L")], rig.bone("arm.R"));
  EXPECT_EQ(twin[rig.bone("arm.R")], rig.bone("arm.L"));
  EXPECT_EQ(twin[rig.bone("spine")], rig.bone("spine"));
  const SkinWeights rough = speckled(rig);  // asymmetric
  WeightToolReport rep;
  const SkinWeights m = mirror_weights(rig.mesh, rig.skeleton, rough, rig.plane, +1, {}, -1, &rep);
  expect_valid_weights(m, nv, nb, 3);
  EXPECT_GT(rep.vertices_changed, 0);
  EXPECT_LT(rep.max_mirror_distance, 1e-12);
  const std::vector<int> mv = mirror_vertex_map(rig.mesh.V, rig.plane);
  const Eigen::MatrixXd D = skin_weights_to_dense(m, nb), S = skin_weights_to_dense(rough, nb);
  for (int i = 0; i < nv; ++i) {
    for (int b = 0; b < nb; ++b) ASSERT_NEAR(D(i, b), D(mv[i], twin[b]), 1e-12) << "vertex " << i << " bone " << b;
    if (rig.mesh.V(i, 0) > 0.01) {
      ASSERT_TRUE(D.row(i) == S.row(i)) << "source vertex " << i << " changed";
    }
  }
  // From the other side: the left now copies the (smooth) right.
  const SkinWeights back = mirror_weights(rig.mesh, rig.skeleton, rough, rig.plane, -1);
  const Eigen::MatrixXd E = skin_weights_to_dense(back, nb);
  for (int i = 0; i < nv; ++i)
    if (rig.mesh.V(i, 0) > 0.01) {
      EXPECT_NEAR(E(i, rig.bone("arm.L")), S(mv[i], rig.bone("arm.R")), 1e-12);
    }
  // Locked bones keep their weights on the receiving side.
  BoneLocks locked(static_cast<size_t>(nb), 0);
  locked[rig.bone("spine")] = 1;
  const SkinWeights ml = mirror_weights(rig.mesh, rig.skeleton, rough, rig.plane, +1, locked);
  expect_valid_weights(ml, nv, nb, 3, &rough, locked);
}

TEST(WeightTools, RecomputeBoneHeatForSelectedBonesOnly) {
  WeightRig rig;
  const int nb = rig.skeleton.bone_count(), nv = rig.mesh.vertex_count(), L = rig.bone("arm.L");
  const SkinWeights rough = speckled(rig);
  BoneLocks locked(static_cast<size_t>(nb), 0);
  locked[rig.bone("spine")] = 1;
  WeightToolReport rep;
  const SkinWeights r = recompute_bone_heat_for(rig.mesh, rig.skeleton, rough, {L}, {}, locked, {}, &rep);
  expect_valid_weights(r, nv, nb, 3, &rough, locked);
  // arm.L is bone heat's again wherever the other bones could make room.
  BoneHeatOptions opt;
  opt.influences = 3;
  const Eigen::MatrixXd H = skin_weights_to_dense(compute_bone_heat_weights(rig.mesh, rig.skeleton, opt), nb);
  const Eigen::MatrixXd D = skin_weights_to_dense(r, nb), S = skin_weights_to_dense(rough, nb);
  const int R = rig.bone("arm.R");
  int same = 0, compared = 0;
  for (int i = 0; i < nv; ++i) {
    const double others = 1 - S(i, rig.bone("spine")) - S(i, L);
    if (others > 1e-9 && H(i, L) <= 1 - S(i, rig.bone("spine"))) {
      ++compared;
      same += std::abs(D(i, L) - H(i, L)) < 1e-9;
    }
    // An unselected, unlocked bone keeps its share relative to the other unselected ones.
    const int hd = rig.bone("head");
    if (S(i, R) > 0 && S(i, hd) > 0 && D(i, R) > 0 && D(i, hd) > 0) {
      EXPECT_NEAR(D(i, R) / D(i, hd), S(i, R) / S(i, hd), 1e-9);
    }
  }
  EXPECT_GT(compared, nv / 4);
  EXPECT_GT(same, compared * 9 / 10);
  EXPECT_THROW(recompute_bone_heat_for(rig.mesh, rig.skeleton, rough, {}), InvalidInput);
  EXPECT_THROW(recompute_bone_heat_for(rig.mesh, rig.skeleton, rough, {rig.bone("spine")}, {}, locked), InvalidInput);
}

}  // namespace
}  // namespace zoo
