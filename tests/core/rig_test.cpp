#include "zoo/rig.h"

#include <gtest/gtest.h>

#include <cmath>

#include "zoo/error.h"
#include "zoo/primitives.h"

namespace zoo {
namespace {

// A tube along Z (length 3) with a 3-bone chain inside it (joints at z = 0, 1, 2, 3), straight or slightly
// kinked (not collinear: handles on all joints then fix a rigid motion completely).
struct TubeRig {
  Rig rig;
  explicit TubeRig(bool kinked = false) {
    Mesh tube = make_cylinder(0.25, 3.0, 30, 16);
    const double k = kinked ? 0.1 : 0.0;
    std::vector<Joint> j = {{"root", Vec3(0, 0, 0), -1}, {"a", Vec3(0, 0, 1), 0}, {"b", Vec3(k, 0, 2), 1}, {"tip", Vec3(0, k, 3), 2}};
    rig = Rig::build(tube, Skeleton(j));
  }
  std::vector<int> joint_handles(std::initializer_list<const char*> names) const {
    std::vector<int> h;
    for (const char* n : names) h.push_back(rig.pseudo_mesh().joint_vertex[rig.skeleton().find(n)]);
    return h;
  }
};

Eigen::Isometry3d some_motion() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.rotate(Eigen::AngleAxisd(0.9, Vec3(0.3, 1, 0.2).normalized()));
  T.pretranslate(Vec3(1.5, -0.5, 2.0));
  return T;
}

TEST(Rig, RestPoseIsTheRestSurface) {
  TubeRig t;
  EXPECT_LT((t.rig.posed_surface() - t.rig.surface().V).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_TRUE(t.rig.handles().empty());
  EXPECT_EQ(t.rig.bone_transforms().size(), 3u);
}

TEST(Rig, AllHandlesMovedRigidlyMoveTheSurfaceRigidly) {
  TubeRig t(true);
  // The joints plus one ring vertex: a nearly straight chain of joints alone leaves the roll about itself a
  // soft mode that ARAP resolves only slowly.
  std::vector<int> h = t.joint_handles({"root", "a", "b", "tip"});
  h.push_back(t.rig.pseudo_mesh().bone_vertices[1].back());
  t.rig.set_handles(h);
  const Eigen::Isometry3d T = some_motion();
  Points targets = t.rig.handle_positions();
  for (Eigen::Index k = 0; k < targets.rows(); ++k) targets.row(k) = (T * Vec3(targets.row(k).transpose())).transpose();
  t.rig.pose(targets, 1000);
  for (const auto& B : t.rig.bone_transforms()) EXPECT_LT((B.matrix() - T.matrix()).cwiseAbs().maxCoeff(), 1e-6);
  Points expected = t.rig.surface().V;
  for (Eigen::Index i = 0; i < expected.rows(); ++i) expected.row(i) = (T * Vec3(expected.row(i).transpose())).transpose();
  EXPECT_LT((t.rig.posed_surface() - expected).cwiseAbs().maxCoeff(), 1e-6);
  // Normals turn with the surface.
  const Points n0 = vertex_normals(t.rig.surface().V, t.rig.surface().F);
  for (Eigen::Index i = 0; i < n0.rows(); i += 37)
    EXPECT_GT(Vec3(t.rig.posed_normals().row(i).transpose()).dot(T.linear() * Vec3(n0.row(i).transpose())), 0.999);
}

TEST(Rig, BendingTheTipKeepsBoneLengthsAndThePinnedRoot) {
  TubeRig t;
  t.rig.set_handles(t.joint_handles({"root", "a", "tip"}));
  Points targets = t.rig.handle_positions();
  targets.row(2) = Eigen::RowVector3d(1.2, 0, 2.6);  // swing the tip sideways
  t.rig.pose(targets, 100);
  const Points& J = t.rig.posed_joints();
  EXPECT_TRUE(t.rig.posed_surface().allFinite());
  EXPECT_EQ(Vec3(J.row(0).transpose()), Vec3(0, 0, 0));
  for (int b = 0; b < t.rig.skeleton().bone_count(); ++b) {
    const Bone& B = t.rig.skeleton().bone(b);
    const double l = (J.row(B.child_joint) - J.row(B.parent_joint)).norm();
    EXPECT_NEAR(l, t.rig.skeleton().bone_length(b), 0.05 * t.rig.skeleton().bone_length(b)) << "bone " << b;
  }
  // The fitted transform of the last bone carries its head joint to (about) its posed position.
  const Bone& last = t.rig.skeleton().bone(2);
  const Vec3 head = t.rig.bone_transforms()[2] * t.rig.skeleton().joint(last.parent_joint).position;
  EXPECT_LT((head - Vec3(J.row(last.parent_joint).transpose())).norm(), 0.05);
  // Vertices near the pinned root stay nearly where they are (bone 'a' is pinned at both ends, but the ring
  // it shares with bone 'b' tilts halfway into the bend, so it tilts by a few degrees: 2% of the length).
  for (Eigen::Index i = 0; i < t.rig.surface().V.rows(); ++i)
    if (t.rig.surface().V(i, 2) < 0.05) EXPECT_LT((t.rig.posed_surface().row(i) - t.rig.surface().V.row(i)).norm(), 0.06);
}

TEST(Rig, WarmStartedPosesConvergeToTheSameAnswer) {
  TubeRig a, b;
  for (TubeRig* t : {&a, &b}) t->rig.set_handles(t->joint_handles({"root", "tip"}));
  Points targets = a.rig.handle_positions();
  targets.row(1) = Eigen::RowVector3d(0.8, 0.3, 2.7);
  a.rig.pose(targets, 300);
  for (int frame = 0; frame < 30; ++frame) b.rig.pose(targets, 10);  // 10 per frame, as in the editor
  EXPECT_LT((a.rig.posed_surface() - b.rig.posed_surface()).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(Rig, BadInputLeavesThePoseUnchanged) {
  TubeRig t;
  EXPECT_THROW(t.rig.set_handles({0, 0}), InvalidInput);
  EXPECT_THROW(t.rig.set_handles({100000}), InvalidInput);
  t.rig.set_handles(t.joint_handles({"root", "tip"}));
  Points targets = t.rig.handle_positions();
  targets.row(1) += Eigen::RowVector3d(0.5, 0, 0);
  t.rig.pose(targets);
  const Points before = t.rig.posed_surface();
  Points bad = targets;
  bad(1, 0) = std::nan("");
  EXPECT_THROW(t.rig.pose(bad), InvalidInput);
  EXPECT_THROW(t.rig.pose(Points::Zero(3, 3)), InvalidInput);
  EXPECT_EQ(t.rig.posed_surface(), before);
  EXPECT_EQ(t.rig.handle_of_joint(t.rig.skeleton().find("tip")), 1);
  EXPECT_EQ(t.rig.handle_of_joint(t.rig.skeleton().find("a")), -1);
}

TEST(Rig, ChangingHandlesKeepsThePose) {
  TubeRig t;
  t.rig.set_handles(t.joint_handles({"root", "tip"}));
  Points targets = t.rig.handle_positions();
  targets.row(1) += Eigen::RowVector3d(0.7, 0, -0.3);
  t.rig.pose(targets, 100);
  const Points joints = t.rig.posed_joints();
  t.rig.set_handles(t.joint_handles({"root", "b", "tip"}));  // add a handle where the joint is now
  const Points h = t.rig.handle_positions();
  EXPECT_LT((Vec3(h.row(1).transpose()) - Vec3(joints.row(t.rig.skeleton().find("b")).transpose())).norm(), 1e-12);
  t.rig.pose(h, 10);
  EXPECT_LT((t.rig.posed_joints() - joints).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(Rig, ExportSceneMatchesTheRigsOwnSkinning) {
  TubeRig t;
  t.rig.set_handles(t.joint_handles({"root", "tip"}));
  std::vector<std::vector<Eigen::Isometry3d>> frames;
  std::vector<Points> surfaces;
  for (int f = 0; f < 4; ++f) {
    Points targets = t.rig.handle_positions();
    targets.row(1) = Eigen::RowVector3d(0.3 * f, 0, 3.0 - 0.05 * f);
    t.rig.pose(targets, 30);
    frames.push_back(t.rig.bone_transforms());
    surfaces.push_back(t.rig.posed_surface());
  }
  const ExportScene s = make_export_scene(t.rig, frames, 24.0, 0, UpAxis::Z, 1.0, "tube");
  EXPECT_NO_THROW(validate_export_scene(s));
  ASSERT_EQ(s.frame_count(), 4);
  EXPECT_EQ(s.bones[0].name, "a");
  EXPECT_EQ(s.bones[0].parent, -1);
  EXPECT_EQ(s.bones[2].parent, 1);
  for (int f = 0; f < 4; ++f) EXPECT_LT((s.baked_vertices[f] - surfaces[f]).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace zoo
