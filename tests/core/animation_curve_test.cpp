// The animation model's curves (zoo/animation_clip.h, zoo/animation_curve.h): Bézier handles, extrapolation,
// the rotation channel, their JSON, the graph editor's samples, and bake() applying rotations.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/test_support.h"
#include "support/tube_rig.h"
#include "zoo/animation.h"
#include "zoo/animation_curve.h"
#include "zoo/error.h"

namespace zoo {
namespace {

AnimationTrack track(std::vector<AnimationKey> keys, Extrapolation ex = Extrapolation::Constant) {
  AnimationTrack t;
  t.joint = "tip";
  t.keys = std::move(keys);
  t.extrapolation = ex;
  return t;
}

AnimationKey key(double f, double x, Interpolation i = Interpolation::Smooth) { return {f, Vec3(x, -x, 2 * x), i}; }

double x_at(const AnimationTrack& t, double f) { return (*t.evaluate(f)).x(); }
double slope_at(const AnimationTrack& t, double f, double h = 1e-6) {
  return (x_at(t, f + h) - x_at(t, f - h)) / (2 * h);
}

Eigen::Quaterniond deg(double d, const Vec3& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(d * std::numbers::pi / 180, axis.normalized()));
}

TEST(AnimationCurve, SmoothWithoutHandlesIsTheCatmullRomHermiteAsBefore) {
  const AnimationTrack t = track({key(0, 0), key(3, 1), key(10, -2), key(12, 0)});
  // Segment 3..10: Hermite with m3 = (-2 - 0) / 10, m10 = (0 - 1) / 9.
  const double m3 = -0.2, m10 = -1.0 / 9, dt = 7;
  for (double f : {3.5, 6.0, 9.9}) {
    const double s = (f - 3) / dt, s2 = s * s, s3 = s2 * s;
    const double v =
        (2 * s3 - 3 * s2 + 1) * 1 + (s3 - 2 * s2 + s) * dt * m3 + (-2 * s3 + 3 * s2) * -2 + (s3 - s2) * dt * m10;
    EXPECT_DOUBLE_EQ(x_at(t, f), v);
  }
  // No handle is written for such a track: the JSON of old files is unchanged.
  AnimationClip c;
  c.tracks = {t};
  EXPECT_FALSE(animation_to_json(c)["tracks"][0]["keys"][0].contains("handles"));
  EXPECT_FALSE(animation_to_json(c)["tracks"][0].contains("extrapolation"));
  EXPECT_FALSE(animation_to_json(c)["tracks"][0].contains("rotation_keys"));
}

TEST(AnimationCurve, FrozenAutoHandlesGiveTheSameCurveThroughTheBezierSolve) {
  AnimationTrack t = track({key(0, 0), key(3, 1), key(10, -2), key(12, 0.5)});
  const AnimationTrack before = t;
  for (size_t k = 0; k < t.keys.size(); ++k)
    for (int c = 0; c < 3; ++c) t.set_handle_type(k, c, HandleType::Free);
  EXPECT_EQ(t.keys[1].handles[0].type, HandleType::Free);
  for (double f = -1; f <= 13; f += 0.37) EXPECT_NEAR(x_at(t, f), x_at(before, f), 1e-9) << f;
}

TEST(AnimationCurve, AutoClampedDoesNotOvershootAndIsFlatAtExtrema) {
  AnimationTrack t = track({key(0, 0), key(2, 1), key(3, 1.05), key(8, 3), key(10, 0)});
  for (size_t k = 0; k < t.keys.size(); ++k)
    for (int c = 0; c < 3; ++c) t.set_handle_type(k, c, HandleType::AutoClamped);
  for (size_t k = 0; k + 1 < t.keys.size(); ++k) {
    const double a = t.keys[k].position.x(), b = t.keys[k + 1].position.x();
    for (double f = t.keys[k].frame; f <= t.keys[k + 1].frame; f += 0.05) {
      EXPECT_GE(x_at(t, f), std::min(a, b) - 1e-12) << f;
      EXPECT_LE(x_at(t, f), std::max(a, b) + 1e-12) << f;
    }
  }
  EXPECT_NEAR(slope_at(t, 8), 0, 1e-5);  // the maximum
  // Plain auto (= smooth) overshoots here: the clamping is what changed.
  const AnimationTrack plain = track({key(0, 0), key(2, 1), key(3, 1.05), key(8, 3), key(10, 0)});
  double highest = 0;
  for (double f = 3; f <= 10; f += 0.05) highest = std::max(highest, x_at(plain, f));
  EXPECT_GT(highest, 3.0);
}

TEST(AnimationCurve, VectorHandlesMakeStraightSegmentsAndAlignedStaysCollinear) {
  AnimationTrack t = track({key(0, 0), key(4, 2), key(10, -1)});
  for (size_t k = 0; k < 3; ++k) t.set_handle_type(k, 0, HandleType::Vector);
  EXPECT_NEAR(x_at(t, 1), 0.5, 1e-9);
  EXPECT_NEAR(x_at(t, 7), 0.5, 1e-9);
  // Moving an auto handle makes it aligned: the other side turns to stay collinear, its length kept.
  AnimationTrack a = track({key(0, 0), key(4, 2), key(10, -1)});
  const BezierHandle before = a.effective_handle(1, 0);
  a.set_handle(1, 0, true, Eigen::Vector2d(1.5, 2.0));
  const BezierHandle h = a.keys[1].handles[0];
  EXPECT_EQ(h.type, HandleType::Aligned);
  EXPECT_EQ(h.right, Eigen::Vector2d(1.5, 2.0));
  EXPECT_NEAR(h.left.norm(), before.left.norm(), 1e-12);
  EXPECT_NEAR(h.left.normalized().dot(h.right.normalized()), -1, 1e-12);
  // The curve follows: steeper leaving key 1.
  EXPECT_NEAR(slope_at(a, 4 + 1e-4, 1e-5), 2.0 / 1.5, 1e-3);
  // A handle dragged across its key stays on its side (frames clamped) and the curve is still a function.
  a.set_handle(1, 0, false, Eigen::Vector2d(3.0, 1.0));
  EXPECT_LE(a.keys[1].handles[0].left.x(), 0.0);
  a.set_handle(0, 0, true, Eigen::Vector2d(50, 10));  // reaches beyond the next key: scaled down when evaluated
  for (double f = 0; f <= 4; f += 0.1) EXPECT_TRUE(std::isfinite(x_at(a, f)));
  EXPECT_THROW(a.set_handle(9, 0, true, Eigen::Vector2d(1, 1)), InvalidInput);
  EXPECT_THROW(a.set_handle(0, 0, true, Eigen::Vector2d(std::nan(""), 1)), InvalidInput);
}

TEST(AnimationCurve, CyclicRepeatsWithoutASeamAndLinearContinues) {
  // A walk-cycle-like curve: the last key repeats the first.
  const AnimationTrack c = track({key(0, 0), key(6, 1), key(12, 0.2), key(18, -1), key(24, 0)}, Extrapolation::Cyclic);
  for (double f : {-30.0, -5.5, 0.0, 3.3, 23.9}) {
    EXPECT_NEAR(x_at(c, f + 24), x_at(c, f), 1e-12) << f;
    EXPECT_NEAR(x_at(c, f + 48), x_at(c, f), 1e-12) << f;
  }
  // C1 across the seam (the smooth ends see the wrapped neighbours), and not flat there.
  const double left = (x_at(c, 24) - x_at(c, 24 - 1e-5)) / 1e-5, right = (x_at(c, 24 + 1e-5) - x_at(c, 24)) / 1e-5;
  EXPECT_NEAR(left, right, 1e-4);
  EXPECT_GT(std::abs(left), 0.05);
  // Constant extrapolation holds; linear continues along the end secant (smooth ends) or the line.
  const AnimationTrack hold = track({key(0, 0), key(10, 1)});
  EXPECT_EQ(x_at(hold, 20), 1.0);
  const AnimationTrack lin = track({key(0, 0), key(10, 1)}, Extrapolation::Linear);
  EXPECT_NEAR(x_at(lin, 20), 2.0, 1e-12);
  EXPECT_NEAR(x_at(lin, -10), -1.0, 1e-12);
  EXPECT_NEAR(slope_at(lin, 10), 0.1, 1e-6);  // C1 into the line
  const AnimationTrack step =
      track({key(0, 0, Interpolation::Constant), key(10, 1, Interpolation::Constant)}, Extrapolation::Linear);
  EXPECT_EQ(x_at(step, 15), 1.0);
}

TEST(AnimationCurve, CyclicOffsetRepeatsShiftedWithoutASeam) {
  // Root motion: a curve that rises 3 per period and wiggles (a walking body's forward coordinate).
  AnimationTrack c =
      track({key(0, 0), key(6, 1.5), key(12, 1.2), key(18, 2.6), key(24, 3)}, Extrapolation::CyclicOffset);
  for (double f : {-30.0, -5.5, 0.0, 3.3, 23.9}) {
    EXPECT_NEAR(x_at(c, f + 24), x_at(c, f) + 3, 1e-12) << f;
    EXPECT_NEAR(x_at(c, f + 48), x_at(c, f) + 6, 1e-12) << f;
    EXPECT_NEAR((*c.evaluate(f + 24)).y(), (*c.evaluate(f)).y() - 3, 1e-12) << f;  // every coordinate: y = -x
  }
  // C1 across the seam: the end tangents see the shifted neighbours (the same slope as the endless sequence).
  const double left = (x_at(c, 24) - x_at(c, 24 - 1e-5)) / 1e-5, right = (x_at(c, 24 + 1e-5) - x_at(c, 24)) / 1e-5;
  EXPECT_NEAR(left, right, 1e-4);
  EXPECT_NEAR(right, (1.5 + 3 - 2.6) / 12, 1e-4);  // Catmull-Rom through the neighbours 18 and 24 + 6
  // The graph editor draws it as evaluate() gives it, with no step at the copies of the keys.
  const std::vector<CurveSample> s = sample_channel(c, AnimationChannel::X, -24, 72, 96);
  for (size_t k = 0; k < s.size(); ++k) {
    EXPECT_NEAR(s[k].value, x_at(c, s[k].frame), 1e-12) << s[k].frame;
    if (k > 0) {
      EXPECT_GT(s[k].frame, s[k - 1].frame) << "a vertical step at " << s[k].frame;
    }
  }
  // Cyclic-offset round-trips in JSON; with equal end keys it is plain cyclic.
  AnimationClip clip;
  clip.last_frame = 24;
  clip.tracks = {c};
  EXPECT_EQ(
      animation_from_json(nlohmann::json::parse(animation_to_json(clip).dump()), "t.zoo").tracks.front().extrapolation,
      Extrapolation::CyclicOffset);
  c.keys.back().position = c.keys.front().position;
  AnimationTrack plain = c;
  plain.extrapolation = Extrapolation::Cyclic;
  for (double f : {-7.0, 30.5, 50.0}) EXPECT_EQ(x_at(c, f), x_at(plain, f)) << f;
}

TEST(AnimationCurve, RotationKeysSlerpSquadAndStep) {
  AnimationTrack t;
  t.joint = "b";
  const Vec3 up(0, 0, 1);
  t.set_rotation_key({0, deg(0, up), Interpolation::Linear});
  t.set_rotation_key({10, deg(90, up), Interpolation::Constant});
  t.set_rotation_key({20, deg(90, Vec3(1, 0, 0)), Interpolation::Smooth});
  t.set_rotation_key({30, deg(-40, Vec3(0, 1, 1)), Interpolation::Smooth});
  t.set_rotation_key({40, deg(10, up), Interpolation::Smooth});
  EXPECT_LT(t.evaluate_rotation(5)->angularDistance(deg(45, up)), 1e-12);     // slerp
  EXPECT_LT(t.evaluate_rotation(19.9)->angularDistance(deg(90, up)), 1e-12);  // step
  for (const RotationKey& k : t.rotation_keys)
    EXPECT_LT(t.evaluate_rotation(k.frame)->angularDistance(k.rotation), 1e-9);
  // Squad is continuous and its angular velocity has no kink at the inner smooth key.
  for (double f = 20; f < 40; f += 0.25)
    EXPECT_LT(t.evaluate_rotation(f)->angularDistance(*t.evaluate_rotation(f + 0.01)), 0.02) << f;
  auto omega = [&](double f, double h) {
    const Eigen::AngleAxisd d(t.evaluate_rotation(f + h)->conjugate() * (*t.evaluate_rotation(f)));
    return Vec3(d.axis() * d.angle() / h);
  };
  EXPECT_LT((omega(30 - 1e-4, 1e-5) - omega(30 + 1e-4, -1e-5)).norm(), 0.05 * omega(30 - 1e-4, 1e-5).norm());
  EXPECT_EQ(t.evaluate_rotation(-5)->coeffs(), t.rotation_keys[0].rotation.coeffs());  // held (constant)
  EXPECT_NEAR(*t.evaluate_channel(AnimationChannel::Rotation, 5), 45, 1e-9);
  // Cyclic rotations repeat; a track without rotation keys has none.
  t.extrapolation = Extrapolation::Cyclic;
  EXPECT_LT(t.evaluate_rotation(45)->angularDistance(*t.evaluate_rotation(5)), 1e-12);
  EXPECT_FALSE(track({key(0, 0)}).evaluate_rotation(0));
  EXPECT_THROW(t.set_rotation_key({1, Eigen::Quaterniond(0, 0, 0, 0), Interpolation::Linear}), InvalidInput);
}

TEST(AnimationCurve, JsonRoundTripOfHandlesRotationsAndExtrapolation) {
  AnimationClip c;
  c.last_frame = 40;
  AnimationTrack t = track({key(0, 0), key(4, 2), key(10, -1, Interpolation::Linear)}, Extrapolation::Cyclic);
  t.set_handle(1, 0, true, Eigen::Vector2d(1.5, 2.0));
  t.set_handle_type(1, 1, HandleType::Vector);
  t.set_handle_type(2, 2, HandleType::Free);
  t.set_rotation_key({0, deg(30, Vec3(0, 1, 0)), Interpolation::Smooth});
  t.set_rotation_key({12, deg(-20, Vec3(1, 1, 0)), Interpolation::Constant});
  AnimationTrack v;
  v.pseudo_vertex = 7;
  v.keys = {key(0, 1)};
  v.extrapolation = Extrapolation::Linear;
  c.tracks = {t, v};
  const AnimationClip back = animation_from_json(nlohmann::json::parse(animation_to_json(c).dump()));
  EXPECT_EQ(back, c);
  EXPECT_EQ(animation_to_json(back).dump(), animation_to_json(c).dump());
  auto fails = [](const std::string& text, const std::string& expect) {
    const std::string m =
        test::message_of<ParseError>([&] { animation_from_json(nlohmann::json::parse(text), "a.zoo"); });
    EXPECT_NE(m.find(expect), std::string::npos) << m;
  };
  const std::string head = R"({"fps": 24, "first_frame": 0, "last_frame": 10, "tracks": [)";
  fails(head + R"({"joint": "a", "keys": [], "extrapolation": "loop"}]})", "/animation/tracks/0/extrapolation");
  fails(head + R"({"joint": "a", "keys": [{"frame": 0, "position": [0,0,0], "handles": [{"type": "auto"}]}]}]})",
        "/animation/tracks/0/keys/0/handles");
  fails(head + R"({"joint": "a", "keys": [{"frame": 0, "position": [0,0,0], "handles": [{"type": "free",
        "left": [1, 0], "right": [1, 0]}, {"type": "auto"}, {"type": "auto"}]}]}]})",
        "/handles/0/left");
  fails(head + R"({"joint": "a", "keys": [{"frame": 0, "position": [0,0,0], "handles": [{"type": "smooth"},
        {"type": "auto"}, {"type": "auto"}]}]}]})",
        "/handles/0/type");
  fails(head + R"({"joint": "a", "keys": [], "rotation_keys": [{"frame": 0, "rotation": [0, 0, 0, 0]}]}]})",
        "/animation/tracks/0/rotation_keys/0/rotation");
  fails(head + R"({"joint": "a", "keys": [], "rotation_keys": [{"frame": 0, "rotation": [0, 0, 1]}]}]})",
        "[x, y, z, w]");
  fails(head + R"({"pseudo_vertex": 3, "keys": [], "rotation_keys": [{"frame": 0, "rotation": [0, 0, 0, 1]}]}]})",
        "rotation keys need a joint track");
  fails(head + R"({"joint": "a", "keys": [], "rotation_keys": [{"frame": 2, "rotation": [0, 0, 0, 1]},
        {"frame": 1, "rotation": [0, 0, 0, 1]}]}]})",
        "rotation_keys/1/frame");
}

TEST(AnimationCurve, GraphSamplesAreTheTrackValuesWithStepsAndKeys) {
  AnimationTrack t =
      track({key(0, 0, Interpolation::Constant), key(5, 1), key(12, -1, Interpolation::Linear), key(20, 2)});
  const std::vector<CurveSample> s = sample_channel(t, AnimationChannel::Y, -5, 25, 60);
  for (size_t i = 1; i < s.size(); ++i) EXPECT_LE(s[i - 1].frame, s[i].frame);
  int at_five = 0;
  for (const CurveSample& p : s) {
    if (p.frame == 5)
      ++at_five;
    else
      EXPECT_EQ(p.value, (*t.evaluate(p.frame)).y()) << p.frame;
  }
  EXPECT_EQ(at_five, 2);  // the constant segment's step: its value, then the next key's
  for (const AnimationKey& k : t.keys) {
    bool found = false;
    for (const CurveSample& p : s) found = found || (p.frame == k.frame && p.value == k.position.y());
    EXPECT_TRUE(found) << k.frame;
  }
  const std::vector<CurveKey> keys = channel_keys(t, AnimationChannel::Z);
  ASSERT_EQ(keys.size(), 4u);
  const BezierHandle h = t.effective_handle(1, 2);
  EXPECT_EQ(keys[1].right_frame, 5 + h.right.x());
  EXPECT_EQ(keys[1].right_value, 2.0 + h.right.y());
  // The cubic through the curve control points is the evaluated curve (auto and hand-moved handles alike).
  t.set_handle(2, 2, true, Eigen::Vector2d(30, 4));  // reaches past the next key: scaled
  t.keys[2].interpolation = Interpolation::Smooth;
  const std::vector<CurveKey> ck = channel_keys(t, AnimationChannel::Z);
  for (size_t k = 1; k + 1 < ck.size(); ++k) {
    const double p[4][2] = {{ck[k].frame, ck[k].value},
                            {ck[k].curve_right_frame, ck[k].curve_right_value},
                            {ck[k + 1].curve_left_frame, ck[k + 1].curve_left_value},
                            {ck[k + 1].frame, ck[k + 1].value}};
    for (double u = 0.05; u < 1; u += 0.1) {
      double xy[2];
      for (int d = 0; d < 2; ++d)
        xy[d] = (1 - u) * (1 - u) * (1 - u) * p[0][d] + 3 * (1 - u) * (1 - u) * u * p[1][d] +
                3 * (1 - u) * u * u * p[2][d] + u * u * u * p[3][d];
      EXPECT_NEAR(xy[1], (*t.evaluate(xy[0])).z(), 1e-9) << k << " " << u;
    }
  }
  EXPECT_TRUE(sample_channel(t, AnimationChannel::Rotation, 0, 10, 10).empty());
  EXPECT_THROW(sample_channel(t, AnimationChannel::X, 5, 1, 10), InvalidInput);
  EXPECT_THROW(sample_channel(t, AnimationChannel::X, 0, 1, 0), InvalidInput);
  t.extrapolation = Extrapolation::Cyclic;  // key frames repeat each period: each appears in the samples
  const std::vector<CurveSample> cyc = sample_channel(t, AnimationChannel::X, 0, 60, 7);
  int copies = 0;
  for (const CurveSample& p : cyc) copies += p.frame == 45 ? 1 : 0;  // 5 + 2 × 20
  EXPECT_GE(copies, 1);
}

TEST(AnimationCurve, BakeAppliesRotationKeys) {
  Rig rig = Rig::build(test::kinked_tube_mesh(), test::kinked_tube_skeleton());
  AnimationClip c;
  c.first_frame = 0;
  c.last_frame = 10;
  AnimationTrack root;
  root.joint = "root";
  root.keys = {{0, Vec3(0, 0, 0), Interpolation::Constant}};
  AnimationTrack a;
  a.joint = "a";
  a.keys = {{0, Vec3(0, 0, 1), Interpolation::Constant}};
  AnimationTrack b;
  b.joint = "b";  // rotation keys only: b turns its bone, its position is not held
  b.set_rotation_key({0, Eigen::Quaterniond::Identity(), Interpolation::Linear});
  b.set_rotation_key({10, deg(60, Vec3(1, 0, 0)), Interpolation::Linear});
  c.tracks = {root, a, b};
  const BakedClip baked = bake(rig, c);
  ASSERT_EQ(baked.frame_count(), 11);
  const Skeleton& sk = rig.skeleton();
  const int bone = sk.bone_of_joint(sk.find("tip"));
  for (int f : {0, 5, 10}) {
    const Eigen::Quaterniond q(baked.frames[static_cast<size_t>(f)][static_cast<size_t>(bone)].rotation());
    EXPECT_LT(q.angularDistance(*b.evaluate_rotation(f)), 1e-6) << f;
  }
  EXPECT_EQ(track_handle_vertices(rig, c)[2], -1);
  EXPECT_EQ(rig.rotation_handles(), std::vector<int>{sk.find("b")});
  // A leaf joint cannot carry rotation keys.
  AnimationTrack tip;
  tip.joint = "tip";
  tip.set_rotation_key({0, deg(10, Vec3(1, 0, 0)), Interpolation::Linear});
  c.tracks.push_back(tip);
  EXPECT_NE(test::message_of<InvalidInput>([&] { bake(rig, c); }).find("no child bone"), std::string::npos);
}

}  // namespace
}  // namespace zoo
