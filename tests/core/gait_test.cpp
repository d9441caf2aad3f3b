// Generated gaits, checked on the BAKED frames (ARAP on the pseudo mesh with the keyed joints as handles, then
// the per-bone fit: exactly what the editor shows and the exporters write):
//   footfall order and timing (walk: lateral sequence LH, LF, RH, RF a quarter stride apart; trot: diagonal
//   pairs together), planted feet (with root motion a stance foot moves <= 5% of the stride in world space),
//   lift (>= 3% of the leg length once per stride), root advance (stride x cycles), seamless loop (frame 0 vs
//   one cycle later: equal in place, equal up to the forward shift with root motion; within 1e-6 of the
//   diagonal), and every keyed joint exactly at its key on every baked frame (the bones on both sides of it
//   pass through it: 1e-9 of the diagonal).
// On the zoo cow, camel, elephant and bear with their example skeletons, a cow whose side labels are swapped,
// one without any names, a Z-up cow, and the elk with the skeleton scripts/make_zoo.sh gives it (Y-up and
// rotated to Z-up) and with an earlier, asymmetric automatic one. More animals:
// ZOO_GAIT_EXTRA="mesh.off:skeleton.txt:y;..." (up y|z).
#include <Eigen/Geometry>
#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "support/test_skeletons.h"
#include "support/test_support.h"
#include "zoo/animation.h"
#include "zoo/error.h"
#include "zoo/gait.h"
#include "zoo/mesh_io.h"
#include "zoo/rig.h"
#include "zoo/skeleton_io.h"

namespace {

using zoo::BodyPlan;
using zoo::Gait;
using zoo::LegId;
using zoo::Rig;
using zoo::Skeleton;
using zoo::Vec3;

constexpr LegId kLegs[] = {LegId::LeftHind, LegId::LeftFore, LegId::RightHind, LegId::RightFore};

struct Animal {
  std::string label, mesh, skeleton;
  Vec3 up = Vec3::UnitY();
  enum Variant { AsIs, SwappedSides, NoNames, ZUp } variant = AsIs;
};

void PrintTo(const Animal& a, std::ostream* os) { *os << a.label; }

std::vector<Animal> animals() {
  const std::string ex = std::string(ZOO_SOURCE_DIR) + "/examples/zoo/";
  std::vector<Animal> a;
  for (const char* n : {"cow", "camel", "elephant", "bear"})
    a.push_back({n, zoo::test::zoo_mesh(n), ex + n + ".txt", Vec3::UnitY(), Animal::AsIs});
  a.push_back({"cow (sides swapped)", zoo::test::zoo_mesh("cow"), ex + "cow.txt", Vec3::UnitY(), Animal::SwappedSides});
  a.push_back({"cow (no names)", zoo::test::zoo_mesh("cow"), ex + "cow.txt", Vec3::UnitY(), Animal::NoNames});
  a.push_back({"cow (Z-up)", zoo::test::zoo_mesh("cow"), ex + "cow.txt", Vec3::UnitZ(), Animal::ZUp});
  // The elk's skeleton as scripts/make_zoo.sh makes it (the quadruped template: zigzag legs whose bones add up
  // to 1.9 times their reach), Y-up and rotated to Z-up; and an earlier automatic skeleton of it whose legs
  // differ left to right (foot bones of 7% and 10% of the leg: a mirrored foot that kept its twin's bone
  // stretched it), tests/data/elk_auto_asymmetric.txt. On all three the per-bone fit of the box used to leave
  // the keyed feet 1-9% of the leg off their keys.
  a.push_back({"elk", zoo::test::zoo_mesh("elk"), ex + "gaits/skeletons/elk.txt", Vec3::UnitY(), Animal::AsIs});
  a.push_back({"elk (Z-up)", zoo::test::zoo_mesh("elk"), ex + "gaits/skeletons/elk.txt", Vec3::UnitZ(), Animal::ZUp});
  a.push_back({"elk (asymmetric skeleton)", zoo::test::zoo_mesh("elk"),
               std::string(ZOO_TEST_DATA_DIR) + "/elk_auto_asymmetric.txt", Vec3::UnitY(), Animal::AsIs});
  if (const char* extra = std::getenv("ZOO_GAIT_EXTRA")) {
    std::stringstream ss(extra);
    std::string item;
    while (std::getline(ss, item, ';')) {
      const auto c1 = item.find(':'), c2 = item.rfind(':');
      if (c1 == std::string::npos || c2 == c1) continue;
      const std::string up = item.substr(c2 + 1);
      a.push_back({item, item.substr(0, c1), item.substr(c1 + 1, c2 - c1 - 1),
                   up == "z" ? Vec3::UnitZ() : Vec3::UnitY(), Animal::AsIs});
    }
  }
  return a;
}

struct Built {
  Rig rig;
  Vec3 up;
};

Built build(const Animal& a) {
  zoo::Mesh mesh = zoo::read_mesh(a.mesh);
  Skeleton s = zoo::read_skeleton(a.skeleton);
  std::vector<zoo::Joint> j = s.joints();
  if (a.variant == Animal::ZUp) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()).toRotationMatrix();  // +Y -> +Z
    for (auto& joint : j) joint.position = R * joint.position;
    for (int v = 0; v < mesh.vertex_count(); ++v) mesh.V.row(v) = (R * Vec3(mesh.V.row(v).transpose())).transpose();
  }
  for (size_t k = 0; k < j.size(); ++k) {
    std::string& n = j[k].name;
    if (a.variant == Animal::NoNames) n = "joint" + std::to_string(k);
    if (a.variant == Animal::SwappedSides && n.size() > 2 && n[n.size() - 2] == '.')
      n.back() = n.back() == 'L' ? 'R' : n.back() == 'R' ? 'L' : n.back();
  }
  return {Rig::build(std::move(mesh), Skeleton(j)), a.up};
}

/// Posed joint positions of a baked frame: bone transforms applied to the rest joints (the root through its
/// first child's bone).
std::vector<Vec3> posed_joints(const Rig& rig, const std::vector<Eigen::Isometry3d>& T) {
  const Skeleton& s = rig.skeleton();
  std::vector<Vec3> p(static_cast<size_t>(s.joint_count()));
  for (int j = 0; j < s.joint_count(); ++j) {
    int b = s.bone_of_joint(j);
    if (b < 0) b = s.bone_of_joint(s.children(j).front());
    p[static_cast<size_t>(j)] = T[static_cast<size_t>(b)] * s.joint(j).position;
  }
  return p;
}

struct BakedGait {
  zoo::GaitReport report;
  zoo::AnimationClip clip;
  std::vector<std::vector<Vec3>> joints;  // frames 0 .. (cycles + 1) * N (past the clip: the loop's continuation)
  std::vector<std::vector<Eigen::Isometry3d>> frames;  // the bone transforms of those frames
  int N = 0, cycles = 0;
  double diagonal = 0;
};

/// Generates and bakes a gait; the fps is raised (never the animal's parameters) until a cycle has >= 24 frames
/// so that phases can be read from whole frames.
BakedGait generate_and_bake(Built& b, Gait gait, int cycles, bool in_place) {
  BakedGait r;
  const BodyPlan plan = zoo::identify_body_plan(b.rig.skeleton(), b.up);
  zoo::GaitOptions o;
  o.gait = gait;
  o.cycles = cycles;
  o.in_place = in_place;
  for (int attempt = 0; attempt < 4; ++attempt) {
    r.clip = zoo::generate_gait(b.rig.skeleton(), plan, o, &r.report);
    if (r.report.cycle_frames >= 24) break;
    o.fps *= std::ceil(24.0 / r.report.cycle_frames);
  }
  r.N = r.report.cycle_frames;
  r.cycles = cycles;
  // Past the clip: the loop's continuation (the seam) and lift-offs near the clip's end; three cycles at least.
  const zoo::BakedClip baked = zoo::bake(b.rig, r.clip, 0, std::max(cycles + 1, 3) * r.N);
  for (const auto& T : baked.frames) r.joints.push_back(posed_joints(b.rig, T));
  r.frames = baked.frames;
  const zoo::Points& V = b.rig.surface().V;
  r.diagonal = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
  return r;
}

struct FootTrack {
  std::vector<bool> stance;  // per frame
  std::vector<int> lift_offs;
  double max_lift = 0;
};

/// Stance / swing of a leg's foot from its height above its lowest baked height, with hysteresis: stance at most
/// 0.5% of the leg's reach up, swing above 1.5%; a lift-off is the last stance frame before a swing. The reach
/// (girdle joint to foot at rest: what the generator scales the lift by) rather than the leg's length (the
/// sum of its bones): the same for a straight leg, and a zigzag leg (the elk's template skeleton: bones 1.9
/// times its reach) would otherwise count the first frames of every swing as stance.
FootTrack foot_track(const BakedGait& r, const Skeleton& s, const zoo::Leg& leg, const Vec3& up) {
  FootTrack f;
  const int joint = leg.foot();
  double ground = 1e300;
  for (const auto& P : r.joints) ground = std::min(ground, P[static_cast<size_t>(joint)].dot(up));
  const double reach = (s.joint(leg.foot()).position - s.joint(leg.girdle_joint()).position).norm();
  const double low = 0.005 * reach, high = 0.015 * reach;
  bool in_stance = true;
  int last_low = -1;
  for (size_t k = 0; k < r.joints.size(); ++k) {
    const double h = r.joints[k][static_cast<size_t>(joint)].dot(up) - ground;
    f.max_lift = std::max(f.max_lift, h);
    if (h <= low) last_low = static_cast<int>(k);
    if (in_stance && h > high) {
      in_stance = false;
      if (last_low >= 0 && k > 0 && last_low < r.N * r.cycles) f.lift_offs.push_back(last_low);
    } else if (!in_stance && h <= low) {
      in_stance = true;
    }
    f.stance.push_back(h <= low);
  }
  return f;
}

/// Largest distance, over the baked frames (past the clip too) and the keyed joints, of a joint from its key,
/// as the bones on both sides of it place it: the bone ending at it (posed_joints) and every bone starting at it.
double worst_off_key(const Rig& rig, const BakedGait& r) {
  const Skeleton& s = rig.skeleton();
  double worst = 0;
  for (const zoo::AnimationTrack& t : r.clip.tracks) {
    const int j = s.find(t.joint);
    EXPECT_GE(j, 0) << t.joint;
    if (j < 0) continue;
    for (size_t f = 0; f < r.frames.size(); ++f) {
      const Vec3 key = *t.evaluate(static_cast<double>(f));
      worst = std::max(worst, (r.joints[f][static_cast<size_t>(j)] - key).norm());
      for (int c : s.children(j))
        worst =
            std::max(worst, (r.frames[f][static_cast<size_t>(s.bone_of_joint(c))] * s.joint(j).position - key).norm());
    }
  }
  return worst;
}

double phase_diff(double a, double b) {  // a - b in [0, 1)
  double d = a - b;
  return d - std::floor(d);
}

class GaitOnAnimal : public ::testing::TestWithParam<Animal> {};

TEST_P(GaitOnAnimal, WalkFootfallsPlantedFeetLoop) {
  const Animal a = GetParam();
  ASSERT_TRUE(std::filesystem::exists(a.mesh)) << a.mesh << " missing: run scripts/setup.sh";
  Built b = build(a);
  const int cycles = 2;
  const BakedGait r = generate_and_bake(b, Gait::Walk, cycles, false);
  const BodyPlan& plan = r.report.plan;
  const double stride = r.report.stride;
  ASSERT_GT(stride, 0);

  // Footfalls: one lift-off per stride per foot, in lateral sequence a quarter stride apart.
  std::array<double, 4> lift_phase{};
  for (LegId id : kLegs) {
    const auto& leg = plan.leg(id);
    const FootTrack f = foot_track(r, b.rig.skeleton(), leg, plan.up);
    ASSERT_EQ(f.lift_offs.size(), static_cast<size_t>(cycles)) << zoo::leg_long_name(id);
    EXPECT_EQ(f.lift_offs[1] - f.lift_offs[0], r.N) << zoo::leg_long_name(id);
    EXPECT_GE(f.max_lift, 0.03 * leg.length) << zoo::leg_long_name(id);
    lift_phase[static_cast<size_t>(id)] = static_cast<double>(f.lift_offs[0]) / r.N;

    // Planted: every stance frame within 5% of the stride of where the stance began (world space).
    size_t start = 0;
    double worst = 0;
    for (size_t k = 0; k < f.stance.size(); ++k) {
      if (!f.stance[k]) continue;
      if (k == 0 || !f.stance[k - 1]) start = k;
      worst = std::max(
          worst,
          (r.joints[k][static_cast<size_t>(leg.foot())] - r.joints[start][static_cast<size_t>(leg.foot())]).norm());
    }
    EXPECT_LE(worst, 0.05 * stride) << zoo::leg_long_name(id);
  }
  const double tol = std::max(0.05, 1.0 / r.N);
  const double lh = lift_phase[0];
  EXPECT_NEAR(phase_diff(lift_phase[1], lh), 0.25, tol) << "LF after LH";
  EXPECT_NEAR(phase_diff(lift_phase[2], lh), 0.50, tol) << "RH after LH";
  EXPECT_NEAR(phase_diff(lift_phase[3], lh), 0.75, tol) << "RF after LH";

  // Root advance and seamless loop (frame 0 vs frame N, N vs 2N, and 2N — past the clip, where the tracks'
  // cyclic-offset extrapolation continues the walk — vs 3N).
  const Skeleton& s = b.rig.skeleton();
  const int root = s.root();
  const Vec3 advance =
      r.joints[static_cast<size_t>(cycles * r.N)][static_cast<size_t>(root)] - r.joints[0][static_cast<size_t>(root)];
  EXPECT_NEAR(advance.dot(plan.forward), stride * cycles, 0.01 * stride);
  double worst = 0;
  for (int j = 0; j < s.joint_count(); ++j)
    for (int c = 0; c + 1 <= cycles + 1; ++c) {
      const Vec3 d = r.joints[static_cast<size_t>((c + 1) * r.N)][static_cast<size_t>(j)] -
                     r.joints[static_cast<size_t>(c * r.N)][static_cast<size_t>(j)] - plan.forward * stride;
      worst = std::max(worst, d.norm());
    }
  EXPECT_LE(worst, 1e-6 * r.diagonal) << "loop seam " << worst / r.diagonal << " of the diagonal";
  // Held joints: the feet, the girdles, the head and the tail tip exactly where their keys put them.
  const double off = worst_off_key(b.rig, r);
  EXPECT_LE(off, 1e-9 * r.diagonal) << "a keyed joint " << off / r.diagonal << " of the diagonal off its key";
}

TEST_P(GaitOnAnimal, TrotDiagonalPairsAndInPlaceLoop) {
  const Animal a = GetParam();
  ASSERT_TRUE(std::filesystem::exists(a.mesh)) << a.mesh << " missing: run scripts/setup.sh";
  Built b = build(a);
  const BakedGait r = generate_and_bake(b, Gait::Trot, 2, true);
  const BodyPlan& plan = r.report.plan;
  std::array<double, 4> lift_phase{};
  for (LegId id : kLegs) {
    const auto& leg = plan.leg(id);
    const FootTrack f = foot_track(r, b.rig.skeleton(), leg, plan.up);
    ASSERT_EQ(f.lift_offs.size(), 2u) << zoo::leg_long_name(id);
    EXPECT_GE(f.max_lift, 0.03 * leg.length) << zoo::leg_long_name(id);
    lift_phase[static_cast<size_t>(id)] = static_cast<double>(f.lift_offs[0]) / r.N;
  }
  auto circ = [](double d) { return std::min(d, 1 - d); };
  EXPECT_LE(circ(phase_diff(lift_phase[0], lift_phase[3])), 0.05) << "LH with RF";
  EXPECT_LE(circ(phase_diff(lift_phase[1], lift_phase[2])), 0.05) << "LF with RH";
  EXPECT_NEAR(phase_diff(lift_phase[1], lift_phase[0]), 0.5, std::max(0.05, 1.0 / r.N)) << "pairs half a stride apart";

  // In place: the body stays (root back where it was), frame N equals frame 0, and so do 2N and 3N (past the
  // clip: the tracks' cyclic extrapolation).
  const Skeleton& s = b.rig.skeleton();
  double worst = 0;
  for (int c = 1; c <= 3; ++c)
    for (int j = 0; j < s.joint_count(); ++j)
      worst = std::max(
          worst, (r.joints[static_cast<size_t>(c * r.N)][static_cast<size_t>(j)] - r.joints[0][static_cast<size_t>(j)])
                     .norm());
  EXPECT_LE(worst, 1e-6 * r.diagonal) << "loop seam " << worst / r.diagonal << " of the diagonal";
  const double off = worst_off_key(b.rig, r);
  EXPECT_LE(off, 1e-9 * r.diagonal) << "a keyed joint " << off / r.diagonal << " of the diagonal off its key";
  // Stance feet slide back at body speed: the foot's forward speed is -stride / N per frame in stance.
  const auto& lh = plan.leg(LegId::LeftHind);
  const FootTrack f = foot_track(r, b.rig.skeleton(), lh, plan.up);
  // Well inside a stance: m frames of stance on either side (m: 3% of a stride, at least 2), since the first
  // frames of a swing leave the ground slowly (h grows as t² from the lift-off key) and the height test still
  // counts them as stance: ~3% of the stride below 0.5% of the reach, 2 frames at the elk's 114 per stride.
  const size_t m = static_cast<size_t>(std::max(2, static_cast<int>(std::ceil(0.03 * r.N))));
  for (size_t k = m; k + m < f.stance.size(); ++k)
    if (std::all_of(f.stance.begin() + static_cast<std::ptrdiff_t>(k - m),
                    f.stance.begin() + static_cast<std::ptrdiff_t>(k + m + 1), [](bool st) { return st; })) {
      const double v = (r.joints[k][static_cast<size_t>(lh.foot())] - r.joints[k - 1][static_cast<size_t>(lh.foot())])
                           .dot(plan.forward);
      EXPECT_NEAR(v, -r.report.stride / r.N, 0.05 * r.report.stride / r.N) << "frame " << k;
    }
}

std::string param_name(const ::testing::TestParamInfo<Animal>& info) {
  std::string n;
  for (char c : info.param.label) n += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return n + "_" + std::to_string(info.index);
}
INSTANTIATE_TEST_SUITE_P(Zoo, GaitOnAnimal, ::testing::ValuesIn(animals()), param_name);

TEST(Gait, EveryGaitBakesOnTheTestQuadruped) {
  const Animal cow{"cow", zoo::test::zoo_mesh("cow"), std::string(ZOO_SOURCE_DIR) + "/examples/zoo/cow.txt"};
  ZOO_REQUIRE_ZOO_MESH("cow");
  Built b = build(cow);
  for (Gait g : zoo::all_gaits()) {
    SCOPED_TRACE(zoo::gait_pattern(g).name);
    const BakedGait r = generate_and_bake(b, g, 1, false);
    for (LegId id : kLegs) {
      const auto& leg = r.report.plan.leg(id);
      const FootTrack f = foot_track(r, b.rig.skeleton(), leg, r.report.plan.up);
      EXPECT_EQ(f.lift_offs.size(), 1u) << zoo::leg_long_name(id);
      EXPECT_GE(f.max_lift, 0.03 * leg.length);
    }
  }
}

TEST(Gait, EveryFootBoneIsKeyedAtItsOwnLength) {
  // The foot end and the joint above it are both keyed (both held): their keys must keep the bone between them
  // at its rest length, or no rigid bone can follow them. A leg that walks mirroring its twin (the elephant's
  // lifted leg; every leg of the elk, whose automatic skeleton differs left to right) takes its twin's foot
  // direction at its own length.
  const std::string ex = std::string(ZOO_SOURCE_DIR) + "/examples/zoo/";
  for (const std::string& path : {ex + "elephant.txt", std::string(ZOO_TEST_DATA_DIR) + "/elk_auto_asymmetric.txt",
                                  ex + "gaits/skeletons/elk.txt", ex + "bear.txt"}) {
    SCOPED_TRACE(path);
    const Skeleton s = zoo::read_skeleton(path);
    const BodyPlan plan = zoo::identify_body_plan(s, Vec3::UnitY());
    const zoo::AnimationClip clip = zoo::generate_gait(s, plan, zoo::GaitOptions{});
    int checked = 0;
    for (LegId id : kLegs) {
      const auto& leg = plan.leg(id);
      const int end = leg.foot(), ankle = leg.joints[leg.joints.size() - 2];
      const double rest = (s.joint(end).position - s.joint(ankle).position).norm();
      const zoo::AnimationTrack *te = nullptr, *ta = nullptr;
      for (const zoo::AnimationTrack& t : clip.tracks) {
        if (t.joint == s.joint(end).name) te = &t;
        if (t.joint == s.joint(ankle).name) ta = &t;
      }
      ASSERT_TRUE(te && ta) << zoo::leg_long_name(id);
      for (double f = clip.first_frame; f <= clip.last_frame + 1; f += 0.5, ++checked)
        EXPECT_NEAR((*te->evaluate(f) - *ta->evaluate(f)).norm(), rest, 1e-9 * rest) << zoo::leg_long_name(id) << f;
    }
    EXPECT_GT(checked, 0);
  }
}

TEST(Gait, TracksRepeatPastTheClip) {
  // Every generated track is keyed over one loop and extrapolated cyclically: in place the value one loop later
  // (past the clip's end, or before its start) is the same; with root motion it is shifted by stride × cycles
  // along forward. Checked on the tracks themselves (what the editor's playback and pose --frame evaluate).
  const Skeleton skeleton = zoo::read_skeleton(std::string(ZOO_SOURCE_DIR) + "/examples/zoo/cow.txt");
  const BodyPlan plan = zoo::identify_body_plan(skeleton, Vec3::UnitY());
  for (const bool in_place : {true, false}) {
    zoo::GaitOptions o;
    o.cycles = 2;
    o.in_place = in_place;
    zoo::GaitReport rep;
    const zoo::AnimationClip clip = zoo::generate_gait(skeleton, plan, o, &rep);
    const double loop = clip.last_frame - clip.first_frame + 1;
    EXPECT_EQ(loop, o.cycles * rep.cycle_frames);
    const Vec3 shift = in_place ? Vec3::Zero() : Vec3(plan.forward * (rep.stride * o.cycles));
    for (const zoo::AnimationTrack& t : clip.tracks) {
      EXPECT_EQ(t.extrapolation, in_place ? zoo::Extrapolation::Cyclic : zoo::Extrapolation::CyclicOffset) << t.joint;
      // One loop of keys, starting within the first stride (a foot's at its first touch-down).
      EXPECT_GE(t.keys.front().frame, clip.first_frame) << t.joint;
      EXPECT_LT(t.keys.front().frame, clip.first_frame + rep.cycle_frames) << t.joint;
      EXPECT_DOUBLE_EQ(t.keys.back().frame - t.keys.front().frame, loop) << t.joint;
      double worst = 0;
      for (double f = clip.first_frame; f <= clip.last_frame + 1; f += 0.37) {
        const Vec3 v = *t.evaluate(f);
        worst = std::max(worst, (*t.evaluate(f + loop) - v - shift).norm());
        worst = std::max(worst, (*t.evaluate(f + 3 * loop) - v - 3 * shift).norm());
        worst = std::max(worst, (*t.evaluate(f - loop) - v + shift).norm());
      }
      EXPECT_LE(worst, 1e-9 * rep.stride) << t.joint << (in_place ? " in place" : " root motion");
      // C1 across the seam where the track is smooth (the body's tracks; a foot's touch-down is a corner by
      // design, the start of its straight stance): the slope just before the loop's end is the one just after.
      if (std::any_of(t.keys.begin(), t.keys.end(),
                      [](const zoo::AnimationKey& k) { return k.interpolation != zoo::Interpolation::Smooth; }))
        continue;
      const double h = 1e-4, e = t.keys.back().frame;
      const Vec3 before = (*t.evaluate(e) - *t.evaluate(e - h)) / h, after = (*t.evaluate(e + h) - *t.evaluate(e)) / h;
      EXPECT_LE((before - after).norm(), 1e-2 * (before.norm() + after.norm() + rep.stride / rep.cycle_frames))
          << t.joint;
    }
  }
}

TEST(Gait, AcceleratedLoopSettleGivesThePlainRepetitionsPose) {
  // bake() settles a looping clip with Anderson-accelerated passes (BakeOptions::loop_history); the frames must
  // be those of plain repetition (loop_history 0) to well within the seam tolerance, in fewer passes.
  const Animal cow{"cow", zoo::test::zoo_mesh("cow"), std::string(ZOO_SOURCE_DIR) + "/examples/zoo/cow.txt"};
  ZOO_REQUIRE_ZOO_MESH("cow");
  Built b = build(cow);
  const zoo::Points& V = b.rig.surface().V;
  const double diagonal = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
  for (const bool in_place : {false, true}) {
    SCOPED_TRACE(in_place ? "in place" : "root motion");
    zoo::GaitOptions o;
    o.cycles = 2;
    o.in_place = in_place;
    const zoo::AnimationClip clip =
        zoo::generate_gait(b.rig.skeleton(), zoo::identify_body_plan(b.rig.skeleton(), b.up), o);
    zoo::BakeOptions plain;
    plain.loop_history = 0;
    const zoo::BakedClip p = zoo::bake(b.rig, clip, plain);
    const zoo::BakedClip a = zoo::bake(b.rig, clip);
    ASSERT_EQ(p.frame_count(), a.frame_count());
    EXPECT_GT(p.loop_passes, 1);
    EXPECT_LT(a.loop_passes, p.loop_passes);
    EXPECT_LT(a.solves, p.solves);
    double worst = 0;
    for (int f = 0; f < p.frame_count(); ++f) {
      const std::vector<Vec3> jp = posed_joints(b.rig, p.frames[static_cast<size_t>(f)]);
      const std::vector<Vec3> ja = posed_joints(b.rig, a.frames[static_cast<size_t>(f)]);
      for (size_t j = 0; j < jp.size(); ++j) worst = std::max(worst, (jp[j] - ja[j]).norm());
    }
    EXPECT_LE(worst, 1e-7 * diagonal) << worst / diagonal << " of the diagonal; passes " << a.loop_passes << " vs "
                                      << p.loop_passes;
  }
}

TEST(Gait, ParseAndOptionErrors) {
  EXPECT_EQ(zoo::parse_gait("Gallop"), Gait::Gallop);
  try {
    zoo::parse_gait("moonwalk");
    FAIL();
  } catch (const zoo::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("walk, amble, trot, pace, canter, gallop, bound"), std::string::npos);
  }
  const Skeleton q = zoo::test::quadruped();
  const BodyPlan p = zoo::identify_body_plan(q, Vec3::UnitZ());
  zoo::GaitOptions o;
  o.cycles = 0;
  EXPECT_THROW(zoo::generate_gait(q, p, o), zoo::InvalidInput);
  o.cycles = 1;
  o.speed = 1e6;  // a cycle of less than one frame
  EXPECT_THROW(zoo::generate_gait(q, p, o), zoo::InvalidInput);
  o.speed = 0;
  o.fps = -1;
  EXPECT_THROW(zoo::generate_gait(q, p, o), zoo::InvalidInput);
  o.fps = 24;
  o.stride = NAN;
  EXPECT_THROW(zoo::generate_gait(q, p, o), zoo::InvalidInput);
  o.stride = 0.9;
  zoo::GaitReport rep;
  const zoo::AnimationClip clip = zoo::generate_gait(q, p, o, &rep);
  EXPECT_DOUBLE_EQ(rep.stride, 0.9);
  EXPECT_EQ(clip.last_frame - clip.first_frame + 1, rep.cycle_frames);
  // A generated clip loops; the flag survives the project's JSON.
  EXPECT_TRUE(clip.loop);
  EXPECT_EQ(zoo::animation_from_json(nlohmann::json::parse(zoo::animation_to_json(clip).dump())), clip);
  auto j = zoo::animation_to_json(clip);
  j["loop"] = "yes";
  EXPECT_THROW(zoo::animation_from_json(nlohmann::json::parse(j.dump())), zoo::ParseError);
}

}  // namespace
