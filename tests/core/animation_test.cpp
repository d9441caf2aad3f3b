#include "zoo/animation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/test_support.h"
#include "support/tube_rig.h"
#include "zoo/error.h"
#include "zoo/fbx_export.h"
#include "zoo/gltf_export.h"
#include "zoo/primitives.h"
#include "zoo/project.h"

namespace zoo {
namespace {

AnimationTrack track(std::vector<AnimationKey> keys) {
  AnimationTrack t;
  t.joint = "tip";
  t.keys = std::move(keys);
  return t;
}

TEST(AnimationTrack, ValuesAtKeysAreExactForEveryInterpolation) {
  for (Interpolation i : {Interpolation::Constant, Interpolation::Linear, Interpolation::Smooth}) {
    const AnimationTrack t = track({{0, Vec3(1, 2, 3), i}, {4, Vec3(-1, 0.5, 7), i}, {10, Vec3(0.3, -2, 1), i}});
    for (const AnimationKey& k : t.keys) EXPECT_EQ(*t.evaluate(k.frame), k.position) << interpolation_name(i);
  }
}

TEST(AnimationTrack, LinearMidpointsAndConstantSteps) {
  const AnimationTrack lin =
      track({{0, Vec3(0, 0, 0), Interpolation::Linear}, {4, Vec3(4, -8, 2), Interpolation::Linear}});
  EXPECT_LT((*lin.evaluate(2) - Vec3(2, -4, 1)).norm(), 1e-15);
  EXPECT_LT((*lin.evaluate(1) - Vec3(1, -2, 0.5)).norm(), 1e-15);
  const AnimationTrack con =
      track({{0, Vec3(1, 1, 1), Interpolation::Constant}, {4, Vec3(5, 5, 5), Interpolation::Constant}});
  EXPECT_EQ(*con.evaluate(3.999), Vec3(1, 1, 1));
  EXPECT_EQ(*con.evaluate(2), Vec3(1, 1, 1));
  EXPECT_EQ(*con.evaluate(4), Vec3(5, 5, 5));
}

TEST(AnimationTrack, SmoothIsC1AtInnerKeysAndFlatAtTheEnds) {
  // Uneven spacing on purpose.
  const AnimationTrack t = track({{0, Vec3(0, 0, 0), Interpolation::Smooth},
                                  {3, Vec3(1, 2, -1), Interpolation::Smooth},
                                  {10, Vec3(-2, 1, 0.5), Interpolation::Smooth},
                                  {12, Vec3(0, 0, 3), Interpolation::Smooth}});
  const double h = 1e-6;
  for (double f : {3.0, 10.0}) {
    const Vec3 left = (*t.evaluate(f) - *t.evaluate(f - h)) / h;
    const Vec3 right = (*t.evaluate(f + h) - *t.evaluate(f)) / h;
    EXPECT_LT((left - right).norm(), 1e-4) << "frame " << f;
    EXPECT_GT(left.norm(), 0.1);  // a real slope, not a flat join
  }
  // Catmull-Rom tangent at frame 3: (p(10) - p(0)) / 10.
  const Vec3 d3 = (*t.evaluate(3 + h) - *t.evaluate(3 - h)) / (2 * h);
  EXPECT_LT((d3 - Vec3(-0.2, 0.1, 0.05)).norm(), 1e-5);
  // Clamped ends: zero slope at the first and last key.
  EXPECT_LT(((*t.evaluate(h) - *t.evaluate(0)) / h).norm(), 1e-4);
  EXPECT_LT(((*t.evaluate(12) - *t.evaluate(12 - h)) / h).norm(), 1e-4);
  // Not linear in between.
  EXPECT_GT((*t.evaluate(1.5) - Vec3(0.5, 1, -0.5)).norm(), 1e-3);
}

TEST(AnimationTrack, OutsideTheKeysHoldsTheEndValuesAndNoKeyIsNothing) {
  const AnimationTrack t =
      track({{2, Vec3(1, 0, 0), Interpolation::Smooth}, {5, Vec3(0, 1, 0), Interpolation::Linear}});
  EXPECT_EQ(*t.evaluate(-100), Vec3(1, 0, 0));
  EXPECT_EQ(*t.evaluate(1.5), Vec3(1, 0, 0));
  EXPECT_EQ(*t.evaluate(5.5), Vec3(0, 1, 0));
  EXPECT_EQ(*t.evaluate(1e9), Vec3(0, 1, 0));
  EXPECT_FALSE(track({}).evaluate(3).has_value());
}

TEST(AnimationTrack, SetKeyKeepsOrderAndReplaces) {
  AnimationTrack t = track({});
  t.set_key({5, Vec3(5, 0, 0)});
  t.set_key({1, Vec3(1, 0, 0)});
  t.set_key({3, Vec3(3, 0, 0)});
  t.set_key({3, Vec3(3, 3, 0), Interpolation::Constant});
  ASSERT_EQ(t.keys.size(), 3u);
  EXPECT_EQ(t.keys[0].frame, 1);
  EXPECT_EQ(t.keys[1].position, Vec3(3, 3, 0));
  EXPECT_EQ(t.keys[2].frame, 5);
  EXPECT_THROW(t.set_key({NAN, Vec3::Zero()}), InvalidInput);
}

AnimationClip sample_clip() {
  AnimationClip c;
  c.fps = 30;
  c.first_frame = 0;
  c.last_frame = 12;
  AnimationTrack tip;
  tip.joint = "tip";
  tip.keys = {{0, Vec3(0, 0, 3), Interpolation::Smooth},
              {6, Vec3(0.8, 0.2, 2.8), Interpolation::Linear},
              {12, Vec3(0, 0.6, 2.9), Interpolation::Constant}};
  AnimationTrack root;
  root.joint = "root";
  root.keys = {{0, Vec3(0, 0, 0), Interpolation::Smooth}, {12, Vec3(0, 0.05, 0.05), Interpolation::Smooth}};
  c.tracks = {tip, root};
  return c;
}

TEST(AnimationJson, RoundTripIsExact) {
  AnimationClip c = sample_clip();
  c.tracks.push_back(AnimationTrack{"", 7, {{2.5, Vec3(0.1, 1.0 / 3.0, -1e-17), Interpolation::Linear}}});
  const std::string text = animation_to_json(c).dump();
  const AnimationClip back = animation_from_json(nlohmann::json::parse(text));
  EXPECT_EQ(back, c);
  EXPECT_FALSE(Project{}.animation.has_value());  // a project has no clip until one is set (or loaded)
}

std::string json_error(const std::string& text) {
  try {
    animation_from_json(nlohmann::json::parse(text), "bear.zoo");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(AnimationJson, ErrorsNameTheJsonPointer) {
  const std::string head = R"({"fps": 24, "first_frame": 0, "last_frame": 23, "tracks": )";
  EXPECT_EQ(json_error(R"({"fps": "x", "first_frame": 0, "last_frame": 1})"),
            "bear.zoo: /animation/fps: expected a number, found \"x\"");
  EXPECT_EQ(json_error(R"({"fps": 24, "last_frame": 1})"), "bear.zoo: /animation: missing \"first_frame\"");
  EXPECT_EQ(json_error(R"({"fps": -1, "first_frame": 0, "last_frame": 1})").rfind("bear.zoo: /animation/fps:", 0), 0u);
  EXPECT_EQ(
      json_error(R"({"fps": 24, "first_frame": 5, "last_frame": 1})").rfind("bear.zoo: /animation/last_frame:", 0), 0u);
  EXPECT_EQ(json_error(head + R"([{"joint": "a", "keys": [{"frame": 0, "position": [1, 2]}]}]})"),
            "bear.zoo: /animation/tracks/0/keys/0/position: expected an array of 3 numbers, found [1,2]");
  EXPECT_EQ(
      json_error(head +
                 R"([{"joint": "a", "keys": [{"frame": 0, "position": [1, 2, 3], "interpolation": "cubic"}]}]})"),
      "bear.zoo: /animation/tracks/0/keys/0/interpolation: expected \"constant\", \"linear\" or \"smooth\", found "
      "\"cubic\"");
  EXPECT_EQ(json_error(head + R"([{"joint": "a", "keys": [{"frame": 3, "position": [1, 2, 3]},
                                                          {"frame": 3, "position": [1, 2, 3]}]}]})")
                .rfind("bear.zoo: /animation/tracks/0/keys/1/frame: frame 3", 0),
            0u);
  EXPECT_EQ(json_error(head + R"([{"joint": "a", "keys": []}, {"joint": "a", "keys": []}]})"),
            "bear.zoo: /animation/tracks/1: a second track for joint 'a'");
  EXPECT_EQ(json_error(head + R"([{"keys": []}]})").rfind("bear.zoo: /animation/tracks/0: a track names no handle", 0),
            0u);
  EXPECT_EQ(json_error(head + R"([{"joint": "a", "keys": [], "extra": 1}]})"),
            "bear.zoo: /animation/tracks/0/extra: unknown key (expected joint, pseudo_vertex, keys, rotation_keys, "
            "bone_rotation_keys, bone_head_keys, extrapolation)");
  EXPECT_EQ(
      json_error(
          head +
          R"([{"pseudo_vertex": 0, "keys": [], "bone_rotation_keys": [{"frame": 0, "rotation": [0, 0, 0, 1]}]}]})"),
      "bear.zoo: /animation/tracks/0/bone_rotation_keys: rotation keys need a joint track (pseudo vertex 0 is a "
      "vertex handle)");
  EXPECT_EQ(json_error(head + R"([{"joint": "a", "keys": [], "bone_head_keys": [{"frame": 1, "position": [0, 0, 0]}, )"
                              R"({"frame": 0, "position": [0, 0, 0]}]}]})")
                .rfind("bear.zoo: /animation/tracks/0/bone_head_keys/1/frame: frame 0", 0),
            0u);
  EXPECT_EQ(json_error("[1]"), "bear.zoo: /animation: expected an object, found [1]");
}

// The kinked tube (support/tube_rig.h) rigged.
Rig tube_rig() { return Rig::build(test::kinked_tube_mesh(), test::kinked_tube_skeleton()); }

bool same_bits(const std::vector<Eigen::Isometry3d>& a, const std::vector<Eigen::Isometry3d>& b) {
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); ++k)
    if (a[k].matrix() != b[k].matrix()) return false;
  return true;
}

TEST(AnimationBake, DeterministicAndIndependentOfTheRange) {
  const AnimationClip c = sample_clip();
  Rig r1 = tube_rig(), r2 = tube_rig();
  const BakedClip a = bake(r1, c);
  const BakedClip b = bake(r2, c);
  const BakedClip again = bake(r1, c);  // the same rig, baked a second time
  ASSERT_EQ(a.frame_count(), 13);
  for (int f = 0; f < 13; ++f) {
    EXPECT_TRUE(same_bits(a.frames[f], b.frames[f])) << "frame " << f;
    EXPECT_TRUE(same_bits(a.frames[f], again.frames[f])) << "frame " << f;
  }
  // A later range poses the earlier frames first: frame 8 is the same bits.
  const BakedClip part = bake(r2, c, 7, 9, {.keep_surfaces = true});
  ASSERT_EQ(part.frame_count(), 3);
  EXPECT_EQ(part.first_frame, 7);
  EXPECT_TRUE(same_bits(part.frames[1], a.frames[8]));
  EXPECT_EQ(part.surfaces.size(), 3u);
  // The rig is left at the last frame (9): the tip handle sits on its track there.
  const int tip = r2.skeleton().find("tip");
  EXPECT_LT((r2.posed_joints().row(tip).transpose() - Vec3(0.4, 0.4, 2.85)).norm(), 1e-9);  // linear, halfway
  // The pose actually moves: frame 6 bends the chain.
  const Eigen::Isometry3d& T = a.frames[6].back();
  EXPECT_GT(Eigen::AngleAxisd(T.linear()).angle(), 0.05);
}

// Held poses (issue 15: `pose --frame N` for a large N): frames of a span of identical targets are copied once
// the solve repeats bit for bit, so the work is bounded by the keyed frames, not by N; counted in solves (never
// timed), and compared bit for bit with solving every frame.
TEST(AnimationBake, HeldPosesAreSolvedOnceNotPerFrameAndGiveTheSameBits) {
  const AnimationClip c = sample_clip();  // keys on frames 0..12
  BakeOptions every;
  every.skip_repeated_poses = false;
  Rig r1 = tube_rig(), r2 = tube_rig();
  // Frame 300, 288 frames after the last key, the same bits either way.
  const BakedClip brute = bake(r1, c, 300, 300, every);
  const BakedClip held = bake(r2, c, 300, 300);
  EXPECT_EQ(brute.solves, 301);
  EXPECT_TRUE(same_bits(held.frames[0], brute.frames[0]));
  EXPECT_TRUE(r2.pose_state().same_bits(r1.pose_state()));
  // The work does not grow with N: frame 99000 (near the bound of 100,000 frames) solves as many frames.
  const long long solved = held.solves;
  EXPECT_LT(solved, 13 + 2 * 64) << "the held pose did not repeat within the window";
  Rig r3 = tube_rig();
  const BakedClip far = bake(r3, c, 99000, 99000);
  EXPECT_EQ(far.solves, solved);
  EXPECT_TRUE(same_bits(far.frames[0], brute.frames[0]));  // long converged: the same pose
  // A whole range through a held span: every frame as solving each, surfaces too.
  Rig r4 = tube_rig(), r5 = tube_rig();
  const BakedClip all_brute = bake(r4, c, 0, 120, {.keep_surfaces = true, .skip_repeated_poses = false});
  const BakedClip all_held = bake(r5, c, 0, 120, {.keep_surfaces = true});
  ASSERT_EQ(all_held.frame_count(), 121);
  ASSERT_EQ(all_held.surfaces.size(), 121u);
  for (int f = 0; f <= 120; ++f) {
    EXPECT_TRUE(same_bits(all_held.frames[f], all_brute.frames[f])) << "frame " << f;
    EXPECT_EQ(all_held.surfaces[f], all_brute.surfaces[f]) << "frame " << f;
  }
  EXPECT_LE(all_held.solves, solved);
  // A clip whose first frame is long before its first key: the held start is not solved frame by frame either,
  // and a keyed frame after it is the same bits.
  AnimationClip early = c;
  early.first_frame = -20000;
  Rig r6 = tube_rig(), r7 = tube_rig();
  const BakedClip early_held = bake(r6, early, 6, 6);
  EXPECT_LT(early_held.solves, 13 + 2 * 64);
  Rig r8 = tube_rig();
  AnimationClip shorter = c;
  shorter.first_frame = -300;
  const BakedClip early_brute = bake(r7, shorter, 6, 6, every);
  const BakedClip shorter_held = bake(r8, shorter, 6, 6);
  EXPECT_EQ(early_brute.solves, 307);
  EXPECT_TRUE(same_bits(shorter_held.frames[0], early_brute.frames[0]));
  EXPECT_TRUE(same_bits(early_held.frames[0], early_brute.frames[0]));  // converged before the key either way
}

TEST(AnimationBake, KeyedHandlesReachTheirTargetsAndUnkeyedOnesStay) {
  Rig rig = tube_rig();
  // 'a' is a handle of the rig without a track: it must stay at its rest position.
  rig.set_handles({rig.pseudo_mesh().joint_vertex[rig.skeleton().find("a")]});
  AnimationClip c = sample_clip();
  c.tracks.pop_back();  // only the tip is keyed
  const BakedClip baked = bake(rig, c, 6, 6, {.iterations = 20, .first_iterations = 200, .keep_surfaces = false});
  ASSERT_EQ(rig.handles().size(), 2u);
  const Points& J = rig.posed_joints();
  EXPECT_LT((J.row(rig.skeleton().find("a")).transpose() - Vec3(0, 0, 1)).norm(), 1e-9);
  EXPECT_LT((J.row(rig.skeleton().find("tip")).transpose() - Vec3(0.8, 0.2, 2.8)).norm(), 1e-9);
  EXPECT_EQ(baked.frame_count(), 1);
}

TEST(AnimationBake, BadInputIsAClearError) {
  Rig rig = tube_rig();
  AnimationClip c = sample_clip();
  c.tracks[0].joint = "tail";
  try {
    bake(rig, c);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "animation: track 0: joint 'tail' is not in the rig's skeleton");
  }
  c = sample_clip();
  EXPECT_THROW(bake(rig, c, 5, 4), InvalidInput);
  c.fps = 0;
  EXPECT_THROW(bake(rig, c), InvalidInput);
  c = sample_clip();
  int calls = 0;
  EXPECT_THROW(bake(rig, c, {}, [&](double, std::string_view) { return ++calls < 3; }), Cancelled);
}

TEST(AnimationBake, CancelledExportsLeaveNoFile) {
  test::TempDir dir;
  Rig rig = tube_rig();
  const AnimationClip c = sample_clip();
  const BakedClip baked = bake(rig, c);
  const ExportScene scene = make_export_scene(rig, baked.frames, c.fps, baked.first_frame, UpAxis::Z, 0.01, "tube");
  ASSERT_EQ(scene.frame_count(), 13);
  for (const char* name : {"tube.glb", "tube.gltf", "tube.fbx"}) {
    const std::string path = dir.file(name);
    int calls = 0;
    auto cancel_late = [&](double f, std::string_view) { return ++calls < 2 || f < 0.5; };
    if (std::string(name).ends_with(".fbx")) {
      EXPECT_THROW(write_fbx(path, scene, cancel_late), Cancelled) << name;
    } else
      EXPECT_THROW(write_gltf(path, scene, cancel_late), Cancelled) << name;
    EXPECT_GT(calls, 1) << name;
    EXPECT_TRUE(std::filesystem::is_empty(dir.path())) << name << " left a file";
  }
  write_gltf(dir.file("tube.glb"), scene);  // and without Cancel it is written
  EXPECT_TRUE(std::filesystem::exists(dir.file("tube.glb")));
}

}  // namespace
}  // namespace zoo
