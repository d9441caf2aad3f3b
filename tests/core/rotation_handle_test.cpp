// Rotation handles (zoo/rig.h): rotating joint J turns J's subtree about J, the rest follows by ARAP.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "support/rotation_check.h"
#include "support/test_support.h"
#include "support/tube_rig.h"
#include "support/zoo_meshes.h"
#include "zoo/error.h"
#include "zoo/mesh_io.h"
#include "zoo/project.h"
#include "zoo/rig.h"
#include "zoo/skeleton_io.h"

namespace zoo {
namespace {

Eigen::Quaterniond degrees_about(double deg, const Vec3& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(deg * std::numbers::pi / 180, axis.normalized()));
}

/// Poses `rig` with the named joints fixed at rest and `joint` rotated by q; returns the posed surface.
Points pose_rotated(Rig& rig, const std::vector<std::string>& fixed, const std::string& joint,
                    const Eigen::Quaterniond& q, int iterations = 100) {
  const Skeleton& sk = rig.skeleton();
  std::vector<int> hv;
  Points targets(static_cast<Eigen::Index>(fixed.size()), 3);
  for (size_t k = 0; k < fixed.size(); ++k) {
    const int j = sk.find(fixed[k]);
    EXPECT_GE(j, 0) << fixed[k];
    hv.push_back(rig.pseudo_mesh().joint_vertex[static_cast<size_t>(j)]);
    targets.row(static_cast<Eigen::Index>(k)) = sk.joint(j).position.transpose();
  }
  rig.set_handles(hv);
  rig.set_rotation_handles({sk.find(joint)});
  rig.reset_pose();  // from rest: the pivot (the joint is no position handle) is its rest position
  rig.pose(targets, {q}, iterations);
  return rig.posed_surface();
}

/// The check of the posing issue: the rotated joint's region turns by the asked angle (best fit within 3°), the
/// fixed joints' regions stay within 0.5% of the diagonal.
void expect_rotation(Rig& rig, const std::vector<std::string>& fixed, const std::string& joint,
                     const Eigen::Quaterniond& q) {
  const Points posed = pose_rotated(rig, fixed, joint, q);
  ASSERT_TRUE(posed.allFinite());
  const Skeleton& sk = rig.skeleton();
  const Points& rest = rig.surface().V;
  const std::vector<int> region = test::subtree_vertices(sk, rig.weights(), sk.find(joint), 0.9);
  ASSERT_GE(region.size(), 10u) << joint;
  EXPECT_LE(test::rotation_error_degrees(rest, posed, region, q), 3.0) << joint;
  // It did turn: the identity is far from the fit.
  EXPECT_GE(test::rotation_error_degrees(rest, posed, region, Eigen::Quaterniond::Identity()),
            0.8 * q.angularDistance(Eigen::Quaterniond::Identity()) * 180 / std::numbers::pi);
  // The fixed region: the vertices that bones held at both ends (or ending at a fixed leaf joint) dominate.
  const double diagonal = bounding_box_diagonal(rest);
  std::vector<char> is_fixed(static_cast<size_t>(sk.joint_count()), 0);
  for (const std::string& f : fixed) is_fixed[static_cast<size_t>(sk.find(f))] = 1;
  int checked = 0;
  for (int b = 0; b < sk.bone_count(); ++b) {
    const Bone& bone = sk.bone(b);
    if (!is_fixed[static_cast<size_t>(bone.child_joint)]) continue;
    if (!sk.children(bone.child_joint).empty() && !is_fixed[static_cast<size_t>(bone.parent_joint)]) continue;
    std::vector<int> held;
    for (int v = 0; v < rig.weights().vertex_count(); ++v)
      if (rig.weights().bone(v, 0) == b && rig.weights().weight(v, 0) >= 0.9) held.push_back(v);
    checked += static_cast<int>(held.size());
    EXPECT_LE(test::max_displacement(rest, posed, held), 0.005 * diagonal) << sk.joint(bone.child_joint).name;
  }
  EXPECT_GE(checked, 10);
}

TEST(RotationHandle, KinkedTubeTurnsTheSubtreeAboutTheJoint) {
  // Pins (rig.h) hold the bone between the two fixed joints: without them the twist below spreads up the
  // whole chain (ARAP distributes it), as it should for a tube held only at two joint centres.
  RigOptions options;
  options.pin_fixed_bones = true;
  Rig rig = Rig::build(test::kinked_tube_mesh(), test::kinked_tube_skeleton(), options);
  expect_rotation(rig, {"root", "a"}, "b", degrees_about(30, Vec3(1, 0, 0)));
  expect_rotation(rig, {"root", "a"}, "b", degrees_about(45, Vec3(0.3, 1, 0.1)));
  // About the bone's own axis: a twist of the last bone.
  expect_rotation(rig, {"root", "a"}, "b", degrees_about(40, Vec3(-0.1, 0.1, 1)));
  // The joint itself stays where it was (it is the pivot): at rest here.
  const Points& P = rig.posed_joints();
  EXPECT_LT((P.row(2) - rig.skeleton().joint(2).position.transpose()).norm(), 1e-9);
}

TEST(RotationHandle, CowHeadTurnsWithFeetFixed) {
  const std::string mesh = test::zoo_mesh("cow");
  if (!std::filesystem::exists(mesh)) GTEST_FAIL() << mesh << " is missing (scripts/setup.sh extracts the zoo)";
  const Skeleton sk = read_skeleton(std::string(ZOO_SOURCE_DIR) + "/examples/zoo/cow.txt");
  Rig rig = Rig::build(read_mesh(mesh), sk);
  const std::vector<std::string> feet = {"toe.L",  "toe.R",  "finger.L", "finger.R",
                                         "foot.L", "foot.R", "hand.L",   "hand.R"};
  expect_rotation(rig, feet, "head", degrees_about(30, Vec3(0, 1, 0)));   // turn (the cow's up axis is +Y)
  expect_rotation(rig, feet, "head", degrees_about(-25, Vec3(0, 0, 1)));  // nod
  expect_rotation(rig, feet, "neck", degrees_about(20, Vec3(0, 1, 0)));   // the neck and head together
}

TEST(RotationHandle, PositionTargetIsThePivotAndRotationsPersist) {
  Rig rig = Rig::build(test::kinked_tube_mesh(), test::kinked_tube_skeleton());
  const Skeleton& sk = rig.skeleton();
  const int b = sk.find("b");
  rig.set_handles({rig.pseudo_mesh().joint_vertex[0], rig.pseudo_mesh().joint_vertex[static_cast<size_t>(b)]});
  rig.set_rotation_handles({b});
  ASSERT_EQ(rig.rotation_handles(), std::vector<int>{b});
  EXPECT_EQ(rig.rotation_handle_of_joint(b), 0);
  EXPECT_EQ(rig.rotation_handle_of_joint(0), -1);
  EXPECT_LT(rig.handle_rotations()[0].angularDistance(Eigen::Quaterniond::Identity()), 1e-12);
  Points targets(2, 3);
  targets.row(0) = sk.joint(0).position.transpose();
  targets.row(1) = (sk.joint(b).position + Vec3(0.3, 0, 0)).transpose();
  const Eigen::Quaterniond q = degrees_about(35, Vec3(0, 1, 0));
  rig.pose(targets, {q}, 100);
  EXPECT_LT((rig.posed_joints().row(b) - targets.row(1)).norm(), 1e-9);
  // The bone starting at b is rotated by q exactly (its box is constrained to the rotated rest box).
  const int bone = sk.bone_of_joint(sk.children(b).front());
  EXPECT_LT(Eigen::Quaterniond(rig.bone_transforms()[static_cast<size_t>(bone)].rotation()).angularDistance(q), 1e-6);
  // pose(targets) alone keeps the rotation.
  rig.pose(targets, 10);
  EXPECT_LT(rig.handle_rotations()[0].angularDistance(q), 1e-12);
  EXPECT_LT(Eigen::Quaterniond(rig.bone_transforms()[static_cast<size_t>(bone)].rotation()).angularDistance(q), 1e-6);
  // Changing the rotation handles keeps the current pose's rotation as the start.
  rig.set_rotation_handles({b, sk.find("a")});
  EXPECT_LT(rig.handle_rotations()[0].angularDistance(q), 1e-6);
}

TEST(RotationHandle, BadInputIsRefusedAndThePoseKept) {
  Rig rig = Rig::build(test::kinked_tube_mesh(), test::kinked_tube_skeleton());
  const Skeleton& sk = rig.skeleton();
  EXPECT_THROW(rig.set_rotation_handles({sk.find("tip")}), InvalidInput);  // a leaf: no bone to rotate
  EXPECT_THROW(rig.set_rotation_handles({1, 1}), InvalidInput);
  EXPECT_THROW(rig.set_rotation_handles({7}), InvalidInput);
  EXPECT_NE(test::message_of<InvalidInput>([&] { rig.set_rotation_handles({sk.find("tip")}); }).find("'tip'"),
            std::string::npos);
  rig.set_handles({0});
  rig.set_rotation_handles({1});
  Points t(1, 3);
  t.row(0) = sk.joint(0).position.transpose();
  rig.pose(t, {degrees_about(20, Vec3(1, 0, 0))});
  const Points before = rig.posed_pseudo();
  EXPECT_THROW(rig.pose(t, std::vector<Eigen::Quaterniond>{}), InvalidInput);  // wrong count
  EXPECT_THROW(rig.pose(t, {Eigen::Quaterniond(0, 0, 0, 0)}), InvalidInput);
  EXPECT_THROW(rig.pose(t, {Eigen::Quaterniond(std::nan(""), 0, 0, 1)}), InvalidInput);
  EXPECT_EQ(rig.posed_pseudo(), before);
  // Rotation handles alone (no position handle) pose too, and an unnormalised quaternion is normalised.
  rig.set_handles({});
  rig.reset_pose();
  rig.pose(Points(0, 3), {Eigen::Quaterniond(2, 0, 0, 0)});
  EXPECT_TRUE(rig.posed_surface().allFinite());
  EXPECT_LT((rig.posed_surface() - rig.surface().V).cwiseAbs().maxCoeff(), 1e-6);  // identity: rest
}

TEST(RotationHandle, SavedPoseKeepsItsRotations) {
  test::TempDir dir;
  const std::string mesh = dir.file("tube.off"), project = dir.file("tube.zoo");
  write_mesh(mesh, test::kinked_tube_mesh());
  Rig rig = Rig::build(read_mesh(mesh), test::kinked_tube_skeleton());
  const Skeleton& sk = rig.skeleton();
  rig.set_handles({rig.pseudo_mesh().joint_vertex[0]});
  rig.set_rotation_handles({sk.find("b"), sk.find("a")});
  Points t(1, 3);
  t.row(0) = sk.joint(0).position.transpose();
  rig.pose(t, {degrees_about(30, Vec3(1, 0, 0)), degrees_about(-15, Vec3(0, 1, 0))}, 100);
  save_project(project, project_from_rig(rig, mesh, UpAxis::Z, 1.0, WeightsSource::BoneHeat));
  const Project p = load_project(project);
  ASSERT_EQ(p.rotations.size(), 2u);
  EXPECT_EQ(p.rotations[0].joint, "b");
  EXPECT_EQ(p.rotations[1].joint, "a");
  const Rig back = rig_from_project(p);
  EXPECT_EQ(back.rotation_handles(), rig.rotation_handles());
  for (size_t r = 0; r < 2; ++r)
    EXPECT_LT(back.handle_rotations()[r].angularDistance(rig.handle_rotations()[r]), 1e-12);
  EXPECT_LT((back.posed_surface() - rig.posed_surface()).cwiseAbs().maxCoeff(), 1e-9);
  // Hostile rotations are clear errors naming the JSON pointer.
  const nlohmann::json saved = nlohmann::json::parse(test::read_file(project));
  ASSERT_TRUE(saved.contains("rotations"));
  auto with = [&](const std::string& rotations) {
    nlohmann::json j = saved;
    j["rotations"] = nlohmann::json::parse(rotations);
    test::write_file(project, j.dump());
    return test::message_of<ParseError>([&] { load_project(project); });
  };
  EXPECT_NE(with(R"([{"joint": "tip", "rotation": [0, 0, 0, 1]}])").find("/rotations/0/joint"), std::string::npos);
  EXPECT_NE(with(R"([{"joint": "a", "rotation": [0, 0, 0, 0]}])").find("/rotations/0/rotation"), std::string::npos);
  EXPECT_NE(with(R"([{"joint": "nobody", "rotation": [0, 0, 0, 1]}])").find("no joint is named"), std::string::npos);
}

}  // namespace
}  // namespace zoo
