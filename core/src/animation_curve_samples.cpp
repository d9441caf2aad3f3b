// The graph editor's view of a channel (zoo/animation_curve.h), through AnimationTrack's evaluation.
#include <algorithm>
#include <cmath>
#include <string>

#include "animation_segment.h"
#include "zoo/animation_curve.h"
#include "zoo/error.h"

namespace zoo {

namespace {

std::vector<double> key_frames(const AnimationTrack& t, AnimationChannel c) {
  std::vector<double> f;
  if (c == AnimationChannel::Rotation)
    for (const RotationKey& k : t.rotation_keys) f.push_back(k.frame);
  else
    for (const AnimationKey& k : t.keys) f.push_back(k.frame);
  return f;
}

/// Evaluates one channel at increasing frames, preparing each segment once (detail::*_segment: the same values
/// as AnimationTrack::evaluate_channel, which it falls back to outside the keyed range).
class ChannelSampler {
 public:
  ChannelSampler(const AnimationTrack& t, AnimationChannel c) : t_(t), c_(c) {}
  double operator()(double frame) {
    const bool rot = c_ == AnimationChannel::Rotation;
    const double first = rot ? t_.rotation_keys.front().frame : t_.keys.front().frame;
    const double last = rot ? t_.rotation_keys.back().frame : t_.keys.back().frame;
    const double f = rot ? detail::wrap_frame(t_.rotation_keys, frame, t_.extrapolation)
                         : detail::wrap_frame(t_.keys, frame, t_.extrapolation);
    if (!(f > first) || f >= last) return *t_.evaluate_channel(c_, frame);
    const size_t n = rot ? t_.rotation_keys.size() : t_.keys.size();
    auto key_frame = [&](size_t k) { return rot ? t_.rotation_keys[k].frame : t_.keys[k].frame; };
    if (!(have_ && k_ + 1 < n && key_frame(k_) <= f && f < key_frame(k_ + 1))) {
      have_ = true;
      k_ = rot ? detail::segment_of(t_.rotation_keys, f) : detail::segment_of(t_.keys, f);
      if (rot)
        rs_ = detail::rotation_segment(t_, k_);
      else
        cs_ = detail::coord_segment(t_, k_, static_cast<int>(c_));
    }
    if (rot) return detail::rotation_angle_degrees(detail::evaluate_segment(rs_, f));
    return detail::evaluate_segment(cs_, f) +
           detail::wrap_periods(t_.keys, frame, t_.extrapolation) * detail::period_offset(t_, static_cast<int>(c_));
  }

  /// The value just before `frame` when `frame` is a key's frame (or a cyclic copy of one): the previous
  /// segment's end, which differs from the key's value only after a constant segment or across a cyclic seam.
  double left_limit(double frame, double value) const {
    const bool rot = c_ == AnimationChannel::Rotation;
    const size_t n = rot ? t_.rotation_keys.size() : t_.keys.size();
    auto key_frame = [&](size_t k) { return rot ? t_.rotation_keys[k].frame : t_.keys[k].frame; };
    auto key_value = [&](size_t k) {
      return rot ? detail::rotation_angle_degrees(t_.rotation_keys[k].rotation)
                 : t_.keys[k].position[static_cast<int>(c_)];
    };
    auto interpolation = [&](size_t k) { return rot ? t_.rotation_keys[k].interpolation : t_.keys[k].interpolation; };
    const double f = rot ? detail::wrap_frame(t_.rotation_keys, frame, t_.extrapolation)
                         : detail::wrap_frame(t_.keys, frame, t_.extrapolation);
    size_t lo = 0, hi = n;  // the key at f
    while (lo < hi) {
      const size_t mid = (lo + hi) / 2;
      if (key_frame(mid) < f)
        lo = mid + 1;
      else
        hi = mid;
    }
    if (lo >= n || key_frame(lo) != f) return value;
    // Under cyclic-offset each period's copy is shifted by its periods × the offset (position channels).
    const double m = rot ? 0.0 : detail::wrap_periods(t_.keys, frame, t_.extrapolation);
    const double offset = rot ? 0.0 : detail::period_offset(t_, static_cast<int>(c_));
    if (lo > 0)
      return (interpolation(lo - 1) == Interpolation::Constant ? key_value(lo - 1) : key_value(lo)) + m * offset;
    if (!detail::is_cyclic(t_.extrapolation) || n < 2 || frame == key_frame(0)) return value;
    // The seam: the previous period's end.
    return (interpolation(n - 2) == Interpolation::Constant ? key_value(n - 2) : key_value(n - 1)) + (m - 1) * offset;
  }

 private:
  const AnimationTrack& t_;
  AnimationChannel c_;
  bool have_ = false;
  size_t k_ = 0;
  detail::CoordSegment cs_;
  detail::RotationSegment rs_;
};

}  // namespace

std::vector<CurveSample> sample_channel(const AnimationTrack& t, AnimationChannel c, double first, double last,
                                        int steps) {
  if (!std::isfinite(first) || !std::isfinite(last) || first > last)
    throw InvalidInput("graph: the frame range " + std::to_string(first) + ".." + std::to_string(last) +
                       " is not valid");
  if (steps < 1 || steps > 100000) throw InvalidInput("graph: " + std::to_string(steps) + " steps (1..100000)");
  std::vector<CurveSample> out;
  const std::vector<double> kf = key_frames(t, c);
  if (kf.empty()) return out;
  std::vector<double> frames;
  frames.reserve(static_cast<size_t>(steps) + 1 + kf.size());
  for (int i = 0; i <= steps; ++i) frames.push_back(first + (last - first) * i / steps);
  // Key frames in the range (with their cyclic copies, at most a few per sample so the work stays bounded).
  std::vector<double> keys_in;
  const double period = kf.back() - kf.front();
  const bool cyclic = detail::is_cyclic(t.extrapolation) && kf.size() >= 2 && period > 0;
  const double m0 = cyclic ? std::floor((first - kf.front()) / period) : 0,
               m1 = cyclic ? std::ceil((last - kf.front()) / period) : 0;
  if ((m1 - m0 + 1) * static_cast<double>(kf.size()) <= 4.0 * steps + 64)
    for (double m = m0; m <= m1; ++m)
      for (double k : kf) {
        const double f = k + m * period;
        if (f >= first && f <= last) keys_in.push_back(f);
      }
  frames.insert(frames.end(), keys_in.begin(), keys_in.end());
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  std::sort(keys_in.begin(), keys_in.end());
  out.reserve(frames.size() + keys_in.size());
  ChannelSampler value(t, c);
  for (double f : frames) {
    const double v = value(f);
    if (std::binary_search(keys_in.begin(), keys_in.end(), f) && f > first) {
      const double before = value.left_limit(f, v);
      if (before != v) out.push_back({f, before});
    }
    out.push_back({f, v});
  }
  return out;
}

std::vector<CurveKey> channel_keys(const AnimationTrack& t, AnimationChannel c) {
  std::vector<CurveKey> out;
  if (c == AnimationChannel::Rotation) {
    for (size_t k = 0; k < t.rotation_keys.size(); ++k) {
      CurveKey ck;
      ck.key = k;
      ck.frame = ck.left_frame = ck.right_frame = t.rotation_keys[k].frame;
      ck.value = ck.left_value = ck.right_value = *t.evaluate_channel(c, ck.frame);
      ck.interpolation = t.rotation_keys[k].interpolation;
      out.push_back(ck);
    }
    return out;
  }
  const int coord = static_cast<int>(c);
  for (size_t k = 0; k < t.keys.size(); ++k) {
    const BezierHandle h = t.effective_handle(k, coord);
    CurveKey ck;
    ck.key = k;
    ck.frame = t.keys[k].frame;
    ck.value = t.keys[k].position[coord];
    ck.left_frame = ck.frame + h.left.x();
    ck.left_value = ck.value + h.left.y();
    ck.right_frame = ck.frame + h.right.x();
    ck.right_value = ck.value + h.right.y();
    ck.handle_type = h.type;
    ck.interpolation = t.keys[k].interpolation;
    ck.has_handles = true;
    // The control points evaluation uses (Hermite segments as their equivalent Bézier).
    ck.curve_left_frame = ck.curve_right_frame = ck.frame;
    ck.curve_left_value = ck.curve_right_value = ck.value;
    auto controls = [](const detail::CoordSegment& g, Eigen::Vector2d& ra, Eigen::Vector2d& lb) {
      if (!g.hermite) {
        ra = g.ra, lb = g.lb;
        return;
      }
      const double third = (g.tb - g.ta) / 3;
      ra = Eigen::Vector2d(third, g.ma * third);
      lb = Eigen::Vector2d(-third, -g.mb * third);
    };
    Eigen::Vector2d ra, lb;
    if (k > 0 && t.keys[k - 1].interpolation == Interpolation::Smooth) {
      controls(detail::coord_segment(t, k - 1, coord), ra, lb);
      ck.curve_left_frame = ck.frame + lb.x(), ck.curve_left_value = ck.value + lb.y();
    }
    if (k + 1 < t.keys.size() && t.keys[k].interpolation == Interpolation::Smooth) {
      controls(detail::coord_segment(t, k, coord), ra, lb);
      ck.curve_right_frame = ck.frame + ra.x(), ck.curve_right_value = ck.value + ra.y();
    }
    out.push_back(ck);
  }
  return out;
}

}  // namespace zoo
