// `zooworld-cli pose --rotate "JOINT=ax,ay,az,deg"` end to end (the posing issue's check): the rotated joint's
// region turns by the asked angle (best-fit rotation of its vertices within 3°) while the fixed feet stay within
// 0.5% of the bounding-box diagonal; on a zoo cow and on a generated tube; and its errors.
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>
#include <string>

#include "support/rotation_check.h"
#include "support/test_support.h"
#include "zoo/mesh_io.h"
#include "zoo/primitives.h"
#include "zoo/project.h"
#include "zoo/skeleton_io.h"

namespace zoo {
namespace {

using test::run_cli;
using test::write_file;

std::string q(const std::string& s) { return "'" + s + "'"; }

Eigen::Quaterniond degrees_about(double deg, const Vec3& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(deg * std::numbers::pi / 180, axis.normalized()));
}

/// Runs pose --rotate on `project` and checks the rotated region and the held bones (both ends fixed, or a
/// fixed leaf).
void check_rotate(const test::TempDir& dir, const std::string& project, const std::string& joint, const Vec3& axis,
                  double degrees, const std::vector<std::string>& fixed) {
  std::string args = "pose " + q(project) + " --rotate " +
                     q(joint + "=" + std::to_string(axis.x()) + "," + std::to_string(axis.y()) + "," +
                       std::to_string(axis.z()) + "," + std::to_string(degrees));
  for (const std::string& f : fixed) args += " --fix " + q(f);
  const std::string out = dir.file("posed.off");
  const auto r = run_cli(args + " -o " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Project p = load_project(project);
  const Rig rig = rig_from_project(p);
  const Skeleton& sk = rig.skeleton();
  const Points& rest = rig.surface().V;
  const Points posed = read_mesh(out).V;
  ASSERT_EQ(posed.rows(), rest.rows());
  const std::vector<int> region = test::subtree_vertices(sk, rig.weights(), sk.find(joint), 0.9);
  ASSERT_GE(region.size(), 10u);
  const Eigen::Quaterniond asked = degrees_about(degrees, axis);
  const double err = test::rotation_error_degrees(rest, posed, region, asked);
  EXPECT_LE(err, 3.0) << joint << " turned " << degrees << "°: best-fit error " << err << "°";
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
    const double d = test::max_displacement(rest, posed, held);
    std::printf("%s %g°: %s held within %.5f × diagonal; rotation error %.3f°\n", joint.c_str(), degrees,
                sk.joint(bone.child_joint).name.c_str(), d / diagonal, err);
    EXPECT_LE(d, 0.005 * diagonal) << sk.joint(bone.child_joint).name << " moved " << d / diagonal << " × diagonal";
  }
  EXPECT_GE(checked, 10);
}

TEST(PoseRotateCli, CowHeadTurnsByTheAskedAngleWithFeetFixed) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  test::TempDir dir;
  const std::string project = dir.file("cow.zoo");
  const auto r = run_cli("rig " + test::zoo_mesh("cow") + " --skeleton " +
                         q(std::string(ZOO_SOURCE_DIR) + "/examples/zoo/cow.txt") + " -o " + q(project));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> feet = {"foot.L", "toe.L",    "foot.R", "toe.R",
                                         "hand.L", "finger.L", "hand.R", "finger.R"};
  check_rotate(dir, project, "head", Vec3(0, 1, 0), 30, feet);   // the cow is Y-up: turn the head
  check_rotate(dir, project, "head", Vec3(1, 0, 0), -20, feet);  // roll it
  check_rotate(dir, project, "neck", Vec3(0, 0, 1), 25, feet);   // nod neck and head
}

TEST(PoseRotateCli, GeneratedTubeTurnsItsEndAndHoldsItsBase) {
  test::TempDir dir;
  const std::string mesh = dir.file("tube.off"), skel = dir.file("tube.txt"), project = dir.file("tube.zoo");
  write_mesh(mesh, make_cylinder(0.2, 5.0, 60, 16));
  write_file(skel,
             "node_name x y z previous_node_name\n"
             "0 base 0 0 0.02\n"
             "1 b1 0 0 1 base\n"
             "2 b2 0.05 0 2 b1\n"
             "3 b3 0 0.05 3 b2\n"
             "4 b4 0 0 4 b3\n"
             "5 tip 0.03 0 4.98 b4\n");
  const auto r = run_cli("rig " + q(mesh) + " --skeleton " + q(skel) + " --up z -o " + q(project));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  check_rotate(dir, project, "b4", Vec3(1, 0, 0), 30, {"base", "b1"});
  check_rotate(dir, project, "b3", Vec3(0.2, 1, 0), 30, {"base", "b1"});
}

TEST(PoseRotateCli, ErrorsNameTheFault) {
  test::TempDir dir;
  const std::string mesh = dir.file("tube.off"), skel = dir.file("tube.txt"), project = dir.file("tube.zoo");
  write_mesh(mesh, make_cylinder(0.2, 2.0, 20, 12));
  write_file(skel, "node_name x y z previous_node_name\n0 base 0 0 0.02\n1 mid 0 0 1 base\n2 tip 0 0 1.98 mid\n");
  ASSERT_EQ(run_cli("rig " + q(mesh) + " --skeleton " + q(skel) + " -o " + q(project)).exit_code, 0);
  auto err = [&](const std::string& spec, const std::string& expect) {
    const auto res = run_cli("pose " + q(project) + " --rotate " + q(spec) + " -o " + q(dir.file("o.off")));
    EXPECT_EQ(res.exit_code, 1) << spec;
    EXPECT_NE(res.err.find(expect), std::string::npos) << spec << ": " << res.err;
  };
  err("mdi=1,0,0,30", "has no joint 'mdi'; did you mean 'mid'");
  err("mid=0,0,0,30", "axis of 'mid=0,0,0,30' is zero");
  err("mid=1,0,0,inf", "'inf' is not a finite number");
  err("mid=1,0,nan,30", "'nan' is not a finite number");
  err("mid=1,0,30", "expected 4 comma-separated numbers");
  err("tip=1,0,0,30", "joint 'tip' of");
  const auto twice =
      run_cli("pose " + q(project) + " --rotate mid=1,0,0,10 --rotate mid=0,1,0,10 -o " + q(dir.file("o.off")));
  EXPECT_NE(twice.err.find("rotated twice"), std::string::npos) << twice.err;
  const auto frame = run_cli("pose " + q(project) + " --frame 0 --rotate mid=1,0,0,10 -o " + q(dir.file("o.off")));
  EXPECT_NE(frame.err.find("--rotate"), std::string::npos) << frame.err;
}

}  // namespace
}  // namespace zoo
