#pragma once
// Internal: one segment of a track's channel prepared for evaluation (AnimationTrack::evaluate's own formulas,
// animation_curve.cpp), so that the graph editor's dense sampling (animation_curve_samples.cpp) prepares each
// segment once instead of once per sample. The values are exactly evaluate()'s.
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <vector>

#include "zoo/animation_clip.h"

namespace zoo::detail {

/// Cyclic or cyclic-offset extrapolation: the keys repeat.
inline bool is_cyclic(Extrapolation ex) { return ex == Extrapolation::Cyclic || ex == Extrapolation::CyclicOffset; }

/// The frame mapped into the keyed range by cyclic extrapolation (unchanged otherwise).
template <class Key>
inline double wrap_frame(const std::vector<Key>& keys, double frame, Extrapolation ex) {
  if (!is_cyclic(ex) || keys.size() < 2) return frame;
  const double t0 = keys.front().frame, period = keys.back().frame - t0;
  if (frame >= t0 && frame <= keys.back().frame) return frame;
  double r = std::fmod(frame - t0, period);
  if (r < 0) r += period;
  return t0 + r;
}

/// How many whole periods `frame` lies after its wrapped frame (wrap_frame; negative before the keys, 0 inside).
template <class Key>
inline double wrap_periods(const std::vector<Key>& keys, double frame, Extrapolation ex) {
  if (!is_cyclic(ex) || keys.size() < 2) return 0.0;
  const double period = keys.back().frame - keys.front().frame;
  if (!(period > 0)) return 0.0;
  return std::round((frame - wrap_frame(keys, frame, ex)) / period);
}

/// Cyclic-offset extrapolation's shift of coordinate c per period (last key − first key); 0 otherwise.
inline double period_offset(const AnimationTrack& t, int c) {
  if (t.extrapolation != Extrapolation::CyclicOffset || t.keys.size() < 2) return 0.0;
  return t.keys.back().position[c] - t.keys.front().position[c];
}

/// The segment k with keys[k].frame <= frame < keys[k + 1].frame (frame strictly inside the keyed range).
template <class Key>
inline size_t segment_of(const std::vector<Key>& keys, double frame) {
  auto it = std::upper_bound(keys.begin(), keys.end(), frame, [](double f, const Key& k) { return f < k.frame; });
  return static_cast<size_t>(it - keys.begin()) - 1;
}

/// Coordinate c of position segment k -> k + 1.
struct CoordSegment {
  double ta = 0, tb = 0, va = 0, vb = 0;
  Interpolation interpolation = Interpolation::Smooth;
  bool hermite = false;  ///< both handles auto: the Catmull-Rom Hermite with slopes ma, mb
  double ma = 0, mb = 0;
  Eigen::Vector2d ra = Eigen::Vector2d::Zero(), lb = Eigen::Vector2d::Zero();  ///< Bézier handles, scaled to fit
};
CoordSegment coord_segment(const AnimationTrack& t, size_t k, int c);
/// The segment's value at a frame in [ta, tb].
double evaluate_segment(const CoordSegment& g, double frame);

/// Rotation segment k -> k + 1: slerp log, and squad's inner points' log for smooth segments.
struct RotationSegment {
  double ta = 0, tb = 0;
  Interpolation interpolation = Interpolation::Smooth;
  Eigen::Quaterniond a = Eigen::Quaterniond::Identity(), sa = Eigen::Quaterniond::Identity();
  Vec3 log_ab = Vec3::Zero(), log_s = Vec3::Zero();
};
RotationSegment rotation_segment(const AnimationTrack& t, size_t k);
Eigen::Quaterniond evaluate_segment(const RotationSegment& g, double frame);

/// The rotation channel's value: the angle in degrees (0..180).
double rotation_angle_degrees(const Eigen::Quaterniond& q);

}  // namespace zoo::detail
