// AnimationTrack's evaluation (zoo/animation_clip.h): interpolation between keys (constant, linear, smooth
// with its Bézier handle types; slerp / squad for rotations) and extrapolation (constant, linear, cyclic,
// cyclic-offset). The one place a track's value at a frame is computed.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "zoo/animation_clip.h"
#include "animation_segment.h"
#include "zoo/error.h"

namespace zoo {

using detail::segment_of;
using detail::wrap_frame;

namespace {

using Vec2 = Eigen::Vector2d;

/// A key's place as a neighbour: its frame (shifted by whole periods for cyclic wraps) and index.
struct Neighbour {
  double frame;
  size_t index;
  int wraps = 0;  ///< -1 / +1: one period before / after (its value shifted under cyclic-offset extrapolation)
};

/// The key before (dir -1) or after (dir +1) key k, wrapping around a cycle: with cyclic extrapolation the
/// key before the first is the last-but-one one period earlier (the last key closes the cycle on the first).
template <class Key>
std::optional<Neighbour> neighbour(const std::vector<Key>& keys, size_t k, int dir, Extrapolation ex) {
  const size_t n = keys.size();
  if (dir < 0 && k > 0) return Neighbour{keys[k - 1].frame, k - 1};
  if (dir > 0 && k + 1 < n) return Neighbour{keys[k + 1].frame, k + 1};
  if (!detail::is_cyclic(ex) || n < 3) return std::nullopt;
  const double period = keys.back().frame - keys.front().frame;
  if (dir < 0) return Neighbour{keys[n - 2].frame - period, n - 2, -1};
  return Neighbour{keys[1].frame + period, 1, +1};
}

double coord(const AnimationKey& k, int c) { return k.position[c]; }

/// Coordinate c of a neighbouring key, shifted by the period offset when it lies across the seam.
double coord(const AnimationTrack& t, const Neighbour& nb, int c) {
  return coord(t.keys[nb.index], c) + nb.wraps * detail::period_offset(t, c);
}

/// The automatic slope (value per frame) of coordinate c at key k: Catmull-Rom; with clamping (auto-clamped)
/// flat at a local extremum and at most 3 × the smaller neighbouring secant (no overshoot). At an end without a
/// neighbour: flat, or the end secant under linear extrapolation.
double auto_slope(const AnimationTrack& t, size_t k, int c, bool clamped) {
  const auto& keys = t.keys;
  const auto p = neighbour(keys, k, -1, t.extrapolation), n = neighbour(keys, k, +1, t.extrapolation);
  const double v = coord(keys[k], c), f = keys[k].frame;
  if (p && n) {
    const double vp = coord(t, *p, c), vn = coord(t, *n, c);
    double m = (vn - vp) / (n->frame - p->frame);
    if (clamped) {
      const double dl = (v - vp) / (f - p->frame), dr = (vn - v) / (n->frame - f);
      if (dl * dr <= 0) return 0.0;
      const double limit = 3 * std::min(std::abs(dl), std::abs(dr));
      m = std::clamp(m, -limit, limit);
    }
    return m;
  }
  if (t.extrapolation == Extrapolation::Linear && (p || n)) {
    const Neighbour& o = p ? *p : *n;
    return (coord(t, o, c) - v) / (o.frame - f);
  }
  return 0.0;
}

/// Value of the 2D Bézier segment from key a (right handle ra) to key b (left handle lb) at `frame` (handles
/// already scaled to the segment: coord_segment).
double bezier_value(double ta, double va, const Vec2& ra, double tb, double vb, const Vec2& lb, double frame) {
  const double dt = tb - ta;
  const double x0 = ta, x1 = ta + ra.x(), x2 = tb + lb.x(), x3 = tb;
  const double y0 = va, y1 = va + ra.y(), y2 = vb + lb.y(), y3 = vb;
  auto bez = [](double p0, double p1, double p2, double p3, double u) {
    const double w = 1 - u;
    return w * w * w * p0 + 3 * w * w * u * p1 + 3 * w * u * u * p2 + u * u * u * p3;
  };
  auto dbez = [](double p0, double p1, double p2, double p3, double u) {
    const double w = 1 - u;
    return 3 * w * w * (p1 - p0) + 6 * w * u * (p2 - p1) + 3 * u * u * (p3 - p2);
  };
  // x(u) = frame: Newton safeguarded by bisection on [0, 1] (x is non-decreasing: control x's are ordered).
  double lo = 0, hi = 1, u = (frame - ta) / dt;
  const double tol = 1e-12 * std::max(1.0, std::abs(dt));
  for (int it = 0; it < 60; ++it) {
    const double x = bez(x0, x1, x2, x3, u) - frame;
    if (std::abs(x) <= tol) break;
    if (x < 0)
      lo = u;
    else
      hi = u;
    const double d = dbez(x0, x1, x2, x3, u);
    double next = d > 0 ? u - x / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    u = next;
  }
  return bez(y0, y1, y2, y3, u);
}

/// Slope of coordinate c leaving key k forwards (dir +1) or arriving at key k from before (dir -1), for linear
/// extrapolation: the derivative of the end segment at its end.
double end_slope(const AnimationTrack& t, size_t a, size_t b, int c, bool at_start) {
  const AnimationKey& ka = t.keys[a];
  const AnimationKey& kb = t.keys[b];
  const double secant = (coord(kb, c) - coord(ka, c)) / (kb.frame - ka.frame);
  switch (ka.interpolation) {
    case Interpolation::Constant: return 0.0;
    case Interpolation::Linear: return secant;
    case Interpolation::Smooth: {
      const BezierHandle h = t.effective_handle(at_start ? a : b, c);
      const Vec2& v = at_start ? h.right : h.left;
      return std::abs(v.x()) > 0 ? v.y() / v.x() : secant;
    }
  }
  return 0.0;
}

double evaluate_coord(const AnimationTrack& t, int c, double frame) {
  const auto& keys = t.keys;
  const size_t n = keys.size();
  if (n == 1) return coord(keys[0], c);
  if (!(frame > keys.front().frame)) {  // also NaN
    if (t.extrapolation == Extrapolation::Linear && frame < keys.front().frame)
      return coord(keys[0], c) + (frame - keys[0].frame) * end_slope(t, 0, 1, c, true);
    return coord(keys.front(), c);
  }
  if (frame >= keys.back().frame) {
    if (t.extrapolation == Extrapolation::Linear && frame > keys.back().frame)
      return coord(keys[n - 1], c) + (frame - keys[n - 1].frame) * end_slope(t, n - 2, n - 1, c, false);
    return coord(keys.back(), c);
  }
  return detail::evaluate_segment(detail::coord_segment(t, segment_of(keys, frame), c), frame);
}

// ---- rotations ----------------------------------------------------------------------------------------------

/// log of a unit quaternion: half the rotation vector.
Vec3 qlog(const Eigen::Quaterniond& q) {
  const Vec3 v = q.vec();
  const double s = v.norm();
  if (s < 1e-15) return Vec3::Zero();
  return v * (std::atan2(s, q.w()) / s);
}

Eigen::Quaterniond qexp(const Vec3& v) {
  const double a = v.norm();
  if (a < 1e-15) return Eigen::Quaterniond::Identity();
  const Vec3 u = v * (std::sin(a) / a);
  return Eigen::Quaterniond(std::cos(a), u.x(), u.y(), u.z());
}

/// q in the hemisphere of `ref` (the same rotation, the shorter way from ref).
Eigen::Quaterniond near(const Eigen::Quaterniond& q, const Eigen::Quaterniond& ref) {
  return q.dot(ref) < 0 ? Eigen::Quaterniond(-q.coeffs()) : q;
}

/// q · (q⁻¹ r)^s: slerp from q to r by s (s outside [0, 1] extrapolates).
Eigen::Quaterniond qpow_toward(const Eigen::Quaterniond& q, const Eigen::Quaterniond& r, double s) {
  const Eigen::Quaterniond d = q.conjugate() * near(r, q);
  return (q * qexp(s * qlog(d))).normalized();
}

/// Squad's inner point at rotation key k (Shoemake): q_k exp(−(log(q_k⁻¹ q_{k+1}) + log(q_k⁻¹ q_{k−1})) / 4); the key
/// itself at an end without a neighbour.
Eigen::Quaterniond squad_inner(const AnimationTrack& t, size_t k) {
  const auto& keys = t.rotation_keys;
  const auto p = neighbour(keys, k, -1, t.extrapolation), n = neighbour(keys, k, +1, t.extrapolation);
  const Eigen::Quaterniond& q = keys[k].rotation;
  if (!p || !n) return q;
  const Vec3 lp = qlog(q.conjugate() * near(keys[p->index].rotation, q));
  const Vec3 ln = qlog(q.conjugate() * near(keys[n->index].rotation, q));
  return (q * qexp(-(lp + ln) / 4)).normalized();
}

}  // namespace

namespace detail {

CoordSegment coord_segment(const AnimationTrack& t, size_t k, int c) {
  const AnimationKey& a = t.keys[k];
  const AnimationKey& b = t.keys[k + 1];
  CoordSegment g;
  g.ta = a.frame, g.tb = b.frame, g.va = coord(a, c), g.vb = coord(b, c);
  g.interpolation = a.interpolation;
  if (a.interpolation != Interpolation::Smooth) return g;
  if (a.handles[static_cast<size_t>(c)].type == HandleType::Auto &&
      b.handles[static_cast<size_t>(c)].type == HandleType::Auto) {
    // Auto handles: the Bézier is the Hermite with Catmull-Rom tangents (its frames move linearly).
    g.hermite = true;
    g.ma = auto_slope(t, k, c, false);
    g.mb = auto_slope(t, k + 1, c, false);
    return g;
  }
  g.ra = t.effective_handle(k, c).right;
  g.lb = t.effective_handle(k + 1, c).left;
  const double reach = g.ra.x() - g.lb.x(), dt = g.tb - g.ta;
  if (reach > dt) {  // handles overlapping in time: scale both down so x(u) is monotone
    g.ra *= dt / reach;
    g.lb *= dt / reach;
  }
  return g;
}

double evaluate_segment(const CoordSegment& g, double frame) {
  const double dt = g.tb - g.ta;
  const double s = (frame - g.ta) / dt;
  switch (g.interpolation) {
    case Interpolation::Constant: return g.va;
    case Interpolation::Linear: return (1 - s) * g.va + s * g.vb;
    case Interpolation::Smooth: {
      if (!g.hermite) return bezier_value(g.ta, g.va, g.ra, g.tb, g.vb, g.lb, frame);
      const double s2 = s * s, s3 = s2 * s;
      const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
      return h00 * g.va + h10 * dt * g.ma + h01 * g.vb + h11 * dt * g.mb;
    }
  }
  return g.va;
}

RotationSegment rotation_segment(const AnimationTrack& t, size_t k) {
  const RotationKey& a = t.rotation_keys[k];
  const RotationKey& b = t.rotation_keys[k + 1];
  RotationSegment g;
  g.ta = a.frame, g.tb = b.frame;
  g.interpolation = a.interpolation;
  g.a = a.rotation;
  const Eigen::Quaterniond qb = near(b.rotation, a.rotation);
  g.log_ab = qlog(a.rotation.conjugate() * qb);
  if (a.interpolation == Interpolation::Smooth) {
    g.sa = near(squad_inner(t, k), a.rotation);
    const Eigen::Quaterniond sb = near(squad_inner(t, k + 1), qb);
    g.log_s = qlog(g.sa.conjugate() * near(sb, g.sa));
  }
  return g;
}

Eigen::Quaterniond evaluate_segment(const RotationSegment& g, double frame) {
  const double s = (frame - g.ta) / (g.tb - g.ta);
  switch (g.interpolation) {
    case Interpolation::Constant: return g.a;
    case Interpolation::Linear: return (g.a * qexp(s * g.log_ab)).normalized();  // slerp
    case Interpolation::Smooth: {                                                // squad
      const Eigen::Quaterniond outer = (g.a * qexp(s * g.log_ab)).normalized();
      const Eigen::Quaterniond inner = (g.sa * qexp(s * g.log_s)).normalized();
      return qpow_toward(outer, inner, 2 * s * (1 - s));
    }
  }
  return g.a;
}

double rotation_angle_degrees(const Eigen::Quaterniond& q) {
  return 2 * std::atan2(q.vec().norm(), std::abs(q.w())) * 180 / std::numbers::pi;
}

}  // namespace detail

BezierHandle AnimationTrack::effective_handle(size_t key, int c) const {
  if (key >= keys.size() || c < 0 || c > 2)
    throw InvalidInput("animation: " + label() + " has no key " + std::to_string(key) + " / coordinate " +
                       std::to_string(c));
  BezierHandle h = keys[key].handles[static_cast<size_t>(c)];
  if (h.type == HandleType::Aligned || h.type == HandleType::Free) return h;
  const auto p = neighbour(keys, key, -1, extrapolation), n = neighbour(keys, key, +1, extrapolation);
  const double f = keys[key].frame, v = coord(keys[key], c);
  if (h.type == HandleType::Vector) {
    h.left = p ? Vec2((p->frame - f) / 3, (coord(*this, *p, c) - v) / 3) : Vec2::Zero();
    h.right = n ? Vec2((n->frame - f) / 3, (coord(*this, *n, c) - v) / 3) : Vec2::Zero();
    return h;
  }
  const double m = auto_slope(*this, key, c, h.type == HandleType::AutoClamped);
  const double dl = p ? (f - p->frame) / 3 : (n ? (n->frame - f) / 3 : 0.0);
  const double dr = n ? (n->frame - f) / 3 : dl;
  h.left = Vec2(-dl, -m * dl);
  h.right = Vec2(dr, m * dr);
  return h;
}

void AnimationTrack::set_handle(size_t key, int c, bool right_side, const Eigen::Vector2d& offset) {
  if (!offset.allFinite()) throw InvalidInput("animation: handle of " + label() + " is not finite");
  BezierHandle h = effective_handle(key, c);  // throws on a bad index
  if (h.type == HandleType::Auto || h.type == HandleType::AutoClamped) h.type = HandleType::Aligned;
  if (h.type == HandleType::Vector) h.type = HandleType::Free;
  Vec2 o = offset;
  if (right_side)
    o.x() = std::max(o.x(), 0.0);
  else
    o.x() = std::min(o.x(), 0.0);
  (right_side ? h.right : h.left) = o;
  if (h.type == HandleType::Aligned && o.norm() > 0) {
    Vec2& other = right_side ? h.left : h.right;
    other = -o.normalized() * other.norm();
  }
  keys[key].handles[static_cast<size_t>(c)] = h;
}

void AnimationTrack::set_handle_type(size_t key, int c, HandleType type) {
  BezierHandle h = effective_handle(key, c);  // throws on a bad index
  if (type == HandleType::Aligned || type == HandleType::Free) {
    h.type = type;
  } else {
    h = BezierHandle{type, Vec2::Zero(), Vec2::Zero()};
  }
  if (type == HandleType::Aligned && h.right.norm() > 0 && h.left.norm() > 0)
    h.left = -h.right.normalized() * h.left.norm();
  keys[key].handles[static_cast<size_t>(c)] = h;
}

std::optional<Vec3> AnimationTrack::evaluate(double frame) const {
  if (keys.empty()) return std::nullopt;
  const double f = wrap_frame(keys, frame, extrapolation), m = detail::wrap_periods(keys, frame, extrapolation);
  Vec3 v;
  for (int c = 0; c < 3; ++c) v[c] = evaluate_coord(*this, c, f) + m * detail::period_offset(*this, c);
  return v;
}

std::optional<Eigen::Quaterniond> AnimationTrack::evaluate_rotation(double frame) const {
  const auto& rk = rotation_keys;
  if (rk.empty()) return std::nullopt;
  const size_t n = rk.size();
  if (n == 1) return rk[0].rotation;
  frame = wrap_frame(rk, frame, extrapolation);
  if (!(frame > rk.front().frame)) {
    if (extrapolation == Extrapolation::Linear && frame < rk[0].frame && rk[0].interpolation != Interpolation::Constant)
      return qpow_toward(rk[0].rotation, rk[1].rotation, (frame - rk[0].frame) / (rk[1].frame - rk[0].frame));
    return rk.front().rotation;
  }
  if (frame >= rk.back().frame) {
    if (extrapolation == Extrapolation::Linear && frame > rk[n - 1].frame &&
        rk[n - 2].interpolation != Interpolation::Constant)
      return qpow_toward(rk[n - 1].rotation, rk[n - 2].rotation,
                         -(frame - rk[n - 1].frame) / (rk[n - 1].frame - rk[n - 2].frame));
    return rk.back().rotation;
  }
  return detail::evaluate_segment(detail::rotation_segment(*this, segment_of(rk, frame)), frame);
}

std::optional<double> AnimationTrack::evaluate_channel(AnimationChannel channel, double frame) const {
  if (channel == AnimationChannel::Rotation) {
    const auto q = evaluate_rotation(frame);
    if (!q) return std::nullopt;
    return detail::rotation_angle_degrees(*q);
  }
  if (keys.empty()) return std::nullopt;
  const int c = static_cast<int>(channel);
  return evaluate_coord(*this, c, wrap_frame(keys, frame, extrapolation)) +
         detail::wrap_periods(keys, frame, extrapolation) * detail::period_offset(*this, c);
}

}  // namespace zoo
