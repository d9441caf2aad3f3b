#pragma once
// A small left/right symmetric rig for the weight tool and brush tests: a box of 2 × 1 × 1 (x across the
// plane x = 0), a spine and a head up the middle and an arm to each side (".L" at +x; bones are named by their child
// joint: spine, head, arm.L, arm.R), with bone-heat weights; and the
// checks every edited weight set must pass.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "support/test_skeletons.h"
#include "zoo/bone_heat.h"
#include "zoo/primitives.h"
#include "zoo/skin_weights.h"
#include "zoo/symmetry.h"

namespace zoo::test {

struct WeightRig {
  Mesh mesh = make_box(Vec3(2, 1, 1), 10);
  Skeleton skeleton = [] {
    SkeletonBuilder b;
    b.add("root", {0, -0.4, 0}, "");
    b.add("spine", {0, 0.1, 0}, "root");
    b.add("head", {0, 0.42, 0}, "spine");
    b.add("arm.L", {0.9, 0.1, 0.05}, "spine");
    b.add("arm.R", {-0.9, 0.1, 0.05}, "spine");
    return b.build();
  }();
  SkinWeights weights = compute_bone_heat_weights(mesh, skeleton);
  SymmetryPlane plane;  // x = 0
  int bone(const char* child) const { return skeleton.bone_of_joint(skeleton.find(child)); }
};

/// Rows sum to 1, at most K influences, valid; and every bone in `locked` has its weights of `before`.
inline void expect_valid_weights(const SkinWeights& w, int nv, int nb, int K, const SkinWeights* before = nullptr,
                                 const std::vector<char>& locked = {}) {
  EXPECT_EQ(w.influences, K);
  EXPECT_NO_THROW(validate_skin_weights(w, nv, nb));
  const Eigen::MatrixXd D = skin_weights_to_dense(w, nb);
  for (int i = 0; i < nv; ++i) {
    EXPECT_NEAR(D.row(i).sum(), 1.0, 1e-12) << "vertex " << i;
    EXPECT_LE((D.row(i).array() > 0).count(), K) << "vertex " << i;
  }
  if (!before) return;
  const Eigen::MatrixXd B = skin_weights_to_dense(*before, nb);
  for (int b = 0; b < nb && b < static_cast<int>(locked.size()); ++b)
    if (locked[b]) {
      for (int i = 0; i < nv; ++i) ASSERT_EQ(D(i, b), B(i, b)) << "locked bone " << b << " changed at vertex " << i;
    }
}

}  // namespace zoo::test
