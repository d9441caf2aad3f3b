// Quadruped gait generation (see gait.h and docs/gaits.md).
#include "zoo/gait.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include "zoo/error.h"
#include "zoo/project.h"

namespace zoo {

namespace {

// Footfall phases in LegId order (LH, LF, RH, RF). See docs/gaits.md for the sources of these numbers.
const std::vector<GaitPattern>& table() {
  static const std::vector<GaitPattern> t = {
      {Gait::Walk, "walk", 0.70, {0.00, 0.25, 0.50, 0.75}, 0.20, 0.10, true},
      {Gait::Amble, "amble", 0.45, {0.00, 0.25, 0.50, 0.75}, 0.60, 0.12, true},
      {Gait::Trot, "trot", 0.45, {0.00, 0.50, 0.50, 0.00}, 1.00, 0.14, true},
      {Gait::Pace, "pace", 0.45, {0.00, 0.00, 0.50, 0.50}, 1.00, 0.14, true},
      {Gait::Canter, "canter", 0.40, {0.00, 0.30, 0.30, 0.60}, 1.80, 0.16, false},
      {Gait::Gallop, "gallop", 0.30, {0.00, 0.50, 0.12, 0.62}, 3.50, 0.18, false},
      {Gait::Bound, "bound", 0.30, {0.00, 0.40, 0.00, 0.40}, 3.00, 0.18, false},
  };
  return t;
}

constexpr double kPi = 3.14159265358979323846;
/// Leg excursion either side of vertical during stance for the default stride.
constexpr double kStanceHalfAngle = 20.0 * kPi / 180.0;
constexpr int kBodySamplesPerCycle = 12;

double frac(double x) { return x - std::floor(x); }

struct LegMotion {
  int end = -1, ankle = -1;         // keyed joints (ankle -1 for a 2-joint leg)
  Vec3 end_neutral, ankle_neutral;  // standing positions
  Vec3 hip;                         // rest girdle joint
  double reach = 0, lift = 0, phase = 0;
  bool fore = false;
};

}  // namespace

const GaitPattern& gait_pattern(Gait gait) { return table().at(static_cast<size_t>(gait)); }

const std::vector<Gait>& all_gaits() {
  static const std::vector<Gait> g = {Gait::Walk,   Gait::Amble,  Gait::Trot, Gait::Pace,
                                      Gait::Canter, Gait::Gallop, Gait::Bound};
  return g;
}

Gait parse_gait(std::string_view name) {
  std::string l(name);
  for (char& c : l) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::string list;
  for (const GaitPattern& p : table()) {
    if (l == p.name) return p.gait;
    list += (list.empty() ? "" : ", ") + std::string(p.name);
  }
  throw InvalidInput("gait '" + std::string(name) + "' is not one of " + list);
}

AnimationClip generate_gait(const Skeleton& s, const BodyPlan& plan, const GaitOptions& o, GaitReport* report) {
  if (o.cycles < 1 || o.cycles > 1000)
    throw InvalidInput("gait: cycles must be 1..1000, got " + std::to_string(o.cycles));
  if (!std::isfinite(o.fps) || o.fps <= 0 || o.fps > 1000) throw InvalidInput("gait: fps must be in (0, 1000]");
  if (!std::isfinite(o.stride) || o.stride < 0) throw InvalidInput("gait: the stride must be a positive length");
  if (!std::isfinite(o.speed) || o.speed < 0) throw InvalidInput("gait: the speed must be positive");
  if (!std::isfinite(o.metres_per_unit) || o.metres_per_unit <= 0)
    throw InvalidInput("gait: metres per unit must be > 0");
  for (const Leg& leg : plan.legs)
    if (leg.joints.size() < 2 || leg.foot() >= s.joint_count())
      throw InvalidInput("gait: the body plan does not belong to this skeleton");
  const GaitPattern& g = gait_pattern(o.gait);
  const Vec3 up = plan.up, fwd = plan.forward, left = plan.left;
  auto pos = [&](int j) -> const Vec3& { return s.joint(j).position; };
  std::vector<std::string> notes = plan.notes;

  // Standing legs: per pair, the leg whose foot is lower is the template; the other mirrors it.
  std::array<LegMotion, 4> legs;
  for (bool fore : {false, true}) {
    const Leg& l = plan.leg(fore ? LegId::LeftFore : LegId::LeftHind);
    const Leg& r = plan.leg(fore ? LegId::RightFore : LegId::RightHind);
    const double mid = (pos(l.girdle_joint()) + pos(r.girdle_joint())).dot(left) / 2;
    const Leg& t = pos(l.foot()).dot(up) <= pos(r.foot()).dot(up) ? l : r;
    for (const Leg* leg : {&l, &r}) {
      LegMotion& m = legs[static_cast<size_t>(leg->fore ? (leg->left ? LegId::LeftFore : LegId::RightFore)
                                                        : (leg->left ? LegId::LeftHind : LegId::RightHind))];
      m.fore = fore;
      m.hip = pos(leg->girdle_joint());
      m.end = leg->foot();
      m.ankle = leg->joints.size() >= 3 ? leg->joints[leg->joints.size() - 2] : -1;
      const double shift = (m.hip - pos(t.girdle_joint())).dot(fwd);
      auto place = [&](int tj) {
        Vec3 p = pos(tj) + fwd * shift;
        if (leg != &t) p -= 2 * (p.dot(left) - mid) * left;
        return p;
      };
      m.end_neutral = place(t.foot());
      m.ankle_neutral = m.end_neutral;
      if (m.ankle >= 0) {
        // The foot bone (ankle -> end: both held) turned like the template's, at this leg's own length: a
        // mirrored template ankle would stretch or squash the bone of a leg whose foot differs from its twin's
        // (an asymmetric automatic skeleton, the elephant's lifted leg), which no rigid bone can follow.
        const Vec3 d = place(t.joints[t.joints.size() - 2]) - m.end_neutral;
        const double own = (pos(m.ankle) - pos(m.end)).norm();
        m.ankle_neutral = d.norm() > 0 ? Vec3(m.end_neutral + d.normalized() * own) : Vec3(m.end_neutral + up * own);
      }
      m.reach = (m.end_neutral - m.hip).norm();
      if (leg != &t && (m.end_neutral - pos(m.end)).norm() > 0.05 * leg->length)
        notes.push_back("the " + std::string(fore ? "fore" : "hind") + " foot '" + s.joint(m.end).name +
                        "' is not in a standing position at rest: it walks mirroring '" + s.joint(t.foot()).name + "'");
    }
  }
  double reach = 0;
  for (size_t k = 0; k < 4; ++k) {
    legs[k].phase = g.footfall[k];
    reach += legs[k].reach / 4;
  }
  if (!(reach > 0)) throw InvalidInput("gait: the legs have zero length");
  for (LegMotion& m : legs) m.lift = g.lift * m.reach;

  const double stride = o.stride > 0 ? o.stride : 2 * reach * std::sin(kStanceHalfAngle) / g.duty;
  const double sweep = stride * g.duty;  // distance a stance foot travels relative to the body
  if (sweep > 1.2 * reach)
    notes.push_back("the stride asks each stance foot to sweep " + std::to_string(sweep) + " (legs reach " +
                    std::to_string(reach) + "): the legs will stretch");
  const double default_speed = std::sqrt(g.froude * 9.81 * reach * o.metres_per_unit) / o.metres_per_unit;
  const double speed_asked = o.speed > 0 ? o.speed : default_speed;
  const double cycle_s = stride / speed_asked;
  const double n_real = cycle_s * o.fps;
  if (!(n_real >= 3.5))
    throw InvalidInput("gait: a stride takes " + std::to_string(n_real) + " frames at " + std::to_string(o.fps) +
                       " fps (at least 4 are needed): lower the speed or raise the fps");
  if (n_real > 100000) throw InvalidInput("gait: a stride takes more than 100000 frames: raise the speed");
  const int N = static_cast<int>(std::lround(n_real));
  const double Nd = N;
  const double travel_per_frame = o.in_place ? 0.0 : stride / Nd;
  const double beta = g.duty;

  // Relative forward offset of a foot (w.r.t. its neutral standing spot, body frame) and its lift, at frame t.
  auto foot_offset = [&](const LegMotion& m, double t, double* lift) {
    const double p = frac(t / Nd - m.phase);
    if (p < beta) {
      if (lift) *lift = 0;
      return sweep * (0.5 - p / beta);
    }
    const double w = (p - beta) / (1 - beta);
    if (lift) *lift = m.lift * std::sin(kPi * w);
    return sweep * (w - 0.5);
  };
  // Girdle bob: the highest the girdle can be while every planted foot of it stays within the leg's reach.
  auto raw_bob = [&](bool fore, double t) {
    double z = 0;
    for (const LegMotion& m : legs) {
      if (m.fore != fore || frac(t / Nd - m.phase) >= beta) continue;
      const Vec3 r = m.end_neutral + fwd * foot_offset(m, t, nullptr) - m.hip;
      const double v0 = -r.dot(up);
      const double a2 = (r + up * v0).squaredNorm();
      const double allowed = std::sqrt(std::max(m.reach * m.reach - a2, 0.0)) - v0;
      z = std::min(z, std::max(allowed, -0.2 * m.reach));
    }
    return z;
  };
  auto bob = [&](bool fore, double t) {  // box filter over a twelfth of the cycle
    double z = 0;
    for (int k = 0; k < 5; ++k) z += raw_bob(fore, t + (k / 4.0 - 0.5) * Nd / 12);
    return z / 5;
  };

  AnimationClip clip;
  clip.fps = o.fps;
  clip.first_frame = o.first_frame;
  clip.last_frame = o.first_frame + o.cycles * N - 1;
  clip.loop = true;
  // Every track is keyed over exactly one loop (cycles strides, its last key closing on its first) and repeats
  // beyond it: cyclic in place, cyclic-offset with root motion (each loop shifted by stride × cycles), so the walk
  // goes on past the clip (the editor's playback, pose --frame) and the keys' smooth tangents at both ends see
  // the wrapped neighbours: the curve inside is that of the endless periodic key sequence.
  const Extrapolation extrapolation = o.in_place ? Extrapolation::Cyclic : Extrapolation::CyclicOffset;
  auto add_key = [&](AnimationTrack& tr, double f, const Vec3& p, Interpolation i) {
    tr.keys.push_back({f + o.first_frame, p, i});
  };

  // Feet: touch-down (linear: stance), lift-off (smooth), mid-swing (smooth).
  for (const LegMotion& m : legs) {
    for (int which = 0; which < 2; ++which) {
      const int joint = which == 0 ? m.ankle : m.end;
      if (joint < 0) continue;
      const Vec3 neutral = which == 0 ? m.ankle_neutral : m.end_neutral;
      AnimationTrack tr;
      tr.joint = s.joint(joint).name;
      tr.extrapolation = extrapolation;
      for (int c = 0; c <= o.cycles; ++c) {
        const double td = (c + m.phase) * Nd, lo_f = td + beta * Nd, apex = lo_f + (1 - beta) * Nd / 2;
        for (const auto& [f, interp] : {std::pair{td, Interpolation::Linear}, std::pair{lo_f, Interpolation::Smooth},
                                        std::pair{apex, Interpolation::Smooth}}) {
          if (c == o.cycles && f != td) continue;  // the loop's last key: the first touch-down one loop later
          double lift = 0;
          const double off = foot_offset(m, f + 1e-9 * Nd, &lift);
          const double x = f * travel_per_frame + (f == td ? sweep / 2 : f == lo_f ? -sweep / 2 : off);
          add_key(tr, f, neutral + fwd * x + up * (f == apex ? m.lift : 0.0), interp);
        }
      }
      std::sort(tr.keys.begin(), tr.keys.end(),
                [](const AnimationKey& a, const AnimationKey& b) { return a.frame < b.frame; });
      clip.tracks.push_back(std::move(tr));
    }
  }

  // Body: girdles, head, tail tip, sampled kBodySamplesPerCycle times per cycle (smooth).
  std::map<int, int> body_track;  // joint -> track index
  auto body_key = [&](int joint, double f, const Vec3& p) {
    auto it = body_track.find(joint);
    if (it == body_track.end()) {
      AnimationTrack tr;
      tr.joint = s.joint(joint).name;
      tr.extrapolation = extrapolation;
      clip.tracks.push_back(std::move(tr));
      it = body_track.emplace(joint, static_cast<int>(clip.tracks.size()) - 1).first;
    }
    add_key(clip.tracks[static_cast<size_t>(it->second)], f, p, Interpolation::Smooth);
  };
  const int S = std::min(N, kBodySamplesPerCycle);
  const double tail_lag = 0.15 * Nd;
  double tail_length = 0;
  for (size_t k = 0; k < plan.tail_chain.size(); ++k)
    tail_length += (pos(plan.tail_chain[k]) - pos(k == 0 ? plan.hind_girdle : plan.tail_chain[k - 1])).norm();
  for (int k = 0; k <= o.cycles * S; ++k) {
    const double f = k * Nd / S;
    const Vec3 travel = fwd * (f * travel_per_frame);
    const double zh = bob(false, f), zf = bob(true, f);
    body_key(plan.hind_girdle, f, pos(plan.hind_girdle) + travel + up * zh);
    if (plan.fore_girdle != plan.hind_girdle) body_key(plan.fore_girdle, f, pos(plan.fore_girdle) + travel + up * zf);
    if (plan.head >= 0) body_key(plan.head, f, pos(plan.head) + travel - up * (0.5 * zf));
    if (!plan.tail_chain.empty()) {
      const double sway = 0.08 * tail_length * std::sin(2 * kPi * (f - tail_lag) / Nd);
      body_key(plan.tail_chain.back(), f,
               pos(plan.tail_chain.back()) + travel + up * (1.5 * bob(false, f - tail_lag)) + left * sway);
    }
  }
  clip.validate();

  if (report) {
    report->plan = plan;
    report->leg_reach = reach;
    report->stride = stride;
    report->speed = stride * o.fps / Nd;
    report->cycle_frames = N;
    report->duty = beta;
    report->keyed_joints.clear();
    for (const AnimationTrack& tr : clip.tracks) report->keyed_joints.push_back(tr.joint);
    report->notes = notes;
  }
  return clip;
}

GaitReport apply_gait(Project& project, GaitOptions options) {
  options.metres_per_unit = project.metres_per_unit;
  GaitReport report;
  const BodyPlan plan = identify_body_plan(project.skeleton, up_direction(project.up));
  const AnimationClip clip = generate_gait(project.skeleton, plan, options, &report);
  std::vector<ProjectHandle> handles;
  for (const AnimationTrack& tr : clip.tracks) handles.push_back({tr.joint, -1, std::nullopt});
  int dropped = 0;
  for (const ProjectHandle& h : project.handles)
    if (std::none_of(handles.begin(), handles.end(),
                     [&](const ProjectHandle& k) { return !h.joint.empty() && k.joint == h.joint; }))
      ++dropped;
  if (dropped > 0)
    report.notes.push_back(std::to_string(dropped) +
                           " control point(s) that the gait does not key were removed (they would pin the body)");
  project.handles = std::move(handles);
  project.animation = clip;
  return report;
}

}  // namespace zoo
