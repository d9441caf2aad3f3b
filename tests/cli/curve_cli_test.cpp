// The graph editor's curves are what gets baked: `zooworld-cli pose --frame N` on a project whose clip has Bézier
// handles, cyclic extrapolation and rotation keys poses the handle exactly at the curve's value (the value
// AnimationTrack::evaluate and the graph view's sample_channel give), and the surface bake() gives.
#include <gtest/gtest.h>

#include <numbers>

#include "support/test_support.h"
#include "zoo/animation.h"
#include "zoo/animation_curve.h"
#include "zoo/mesh_io.h"
#include "zoo/primitives.h"
#include "zoo/project.h"

namespace zoo {
namespace {

using test::run_cli;

std::string q(const std::string& s) { return "'" + s + "'"; }

TEST(CurveCli, PoseFrameIsTheCurveValue) {
  test::TempDir dir;
  const std::string mesh = dir.file("tube.off"), skel = dir.file("tube.txt"), project = dir.file("tube.zoo");
  write_mesh(mesh, make_cylinder(0.25, 3.0, 30, 16));
  test::write_file(skel,
                   "node_name x y z previous_node_name\n0 root 0 0 0\n1 a 0 0 1 root\n2 b 0.1 0 2 a\n"
                   "3 tip 0 0.1 3 b\n");
  ASSERT_EQ(run_cli("rig " + q(mesh) + " --skeleton " + q(skel) + " --up z -o " + q(project)).exit_code, 0);
  Project p = load_project(project);
  AnimationClip clip;
  clip.first_frame = 0;
  clip.last_frame = 40;
  AnimationTrack root;
  root.joint = "root";
  root.keys = {{0, Vec3(0, 0, 0), Interpolation::Constant}};
  AnimationTrack tip;  // a cycle of 16 frames with hand-moved handles
  tip.joint = "tip";
  tip.extrapolation = Extrapolation::Cyclic;
  tip.keys = {{0, Vec3(0, 0.1, 3), Interpolation::Smooth},
              {5, Vec3(0.6, 0.3, 2.8), Interpolation::Smooth},
              {11, Vec3(-0.4, 0.5, 2.85), Interpolation::Linear},
              {16, Vec3(0, 0.1, 3), Interpolation::Smooth}};
  tip.set_handle(1, 0, true, Eigen::Vector2d(2.0, 0.3));
  tip.set_handle_type(1, 1, HandleType::AutoClamped);
  tip.set_handle(0, 2, true, Eigen::Vector2d(1.0, -0.2));
  AnimationTrack a;  // a turns its bone while the tip is keyed
  a.joint = "a";
  a.set_rotation_key({0, Eigen::Quaterniond::Identity(), Interpolation::Smooth});
  a.set_rotation_key({20, Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Vec3(1, 0, 0))), Interpolation::Smooth});
  a.set_rotation_key({40, Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Vec3(0, 1, 0))), Interpolation::Smooth});
  clip.tracks = {root, tip, a};
  p.animation = clip;
  save_project(project, p);

  for (int frame : {7, 29}) {  // 29: past the tip's keys, cyclic (= frame 13)
    const std::string out = dir.file("f" + std::to_string(frame) + ".obj");
    const auto r = run_cli("pose " + q(project) + " --frame " + std::to_string(frame) + " -o " + q(out));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Project loaded = load_project(project);
    ASSERT_TRUE(loaded.animation.has_value());
    EXPECT_EQ(*loaded.animation, clip);  // handles, rotations and extrapolation survived the .zoo
    Rig rig = rig_from_project(loaded);
    bake(rig, *loaded.animation, frame, frame);
    const Skeleton& sk = rig.skeleton();
    const Vec3 curve(sample_channel(tip, AnimationChannel::X, frame, frame, 1).front().value,
                     sample_channel(tip, AnimationChannel::Y, frame, frame, 1).front().value,
                     sample_channel(tip, AnimationChannel::Z, frame, frame, 1).front().value);
    EXPECT_EQ(curve, *tip.evaluate(frame));
    EXPECT_LT((rig.posed_joints().row(sk.find("tip")).transpose() - curve).norm(), 1e-9) << frame;
    const int bone = sk.bone_of_joint(sk.find("b"));  // the bone starting at a
    EXPECT_LT(Eigen::Quaterniond(rig.bone_transforms()[static_cast<size_t>(bone)].rotation())
                  .angularDistance(*a.evaluate_rotation(frame)),
              1e-6)
        << frame;
    const Points cli = read_mesh(out).V;
    const Points& baked = rig.posed_surface();
    ASSERT_EQ(cli.rows(), baked.rows());
    EXPECT_LT((cli - baked).cwiseAbs().maxCoeff(), 1e-5 * bounding_box_diagonal(baked)) << frame;
  }
  EXPECT_LT((*tip.evaluate(29) - *tip.evaluate(13)).norm(), 1e-12);

  // Every exporter bakes the same frames: the OBJ sequence's frame 29 is pose --frame 29, bit for bit, and the
  // glTF and FBX exports of the clip succeed.
  const auto e = run_cli("export " + q(project) + " -o " + q(dir.file("seq.obj")));
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_EQ(read_mesh(dir.file("seq_0029.obj")).V, read_mesh(dir.file("f29.obj")).V);
  EXPECT_NE(read_mesh(dir.file("seq_0029.obj")).V, read_mesh(dir.file("seq_0007.obj")).V);
  for (const char* ext : {"glb", "fbx"}) {
    const auto x = run_cli("export " + q(project) + " -o " + q(dir.file(std::string("clip.") + ext)));
    EXPECT_EQ(x.exit_code, 0) << ext << ": " << x.err;
  }
}

}  // namespace
}  // namespace zoo
