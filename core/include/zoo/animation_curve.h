#pragma once
// What the graph editor draws for one channel of a track (zoo/animation_clip.h): the curve as a polyline and
// the keys with their handles, all computed through AnimationTrack's own evaluation (evaluate_channel,
// effective_handle), so the view shows exactly what bake() and every exporter evaluate.
#include <vector>

#include "zoo/animation_clip.h"

namespace zoo {

struct CurveSample {
  double frame = 0;
  double value = 0;
};

/// The channel's curve over [first, last] as a polyline: `steps` + 1 uniform samples, plus every key frame in
/// the range (repeated each period for cyclic extrapolation) and, where the curve jumps at a key (after a
/// constant segment, or a cyclic seam whose ends differ), the value just before it at the same frame, so steps
/// draw vertical. Sorted by frame. Empty without keys for that channel. Rotation: the angle in degrees.
/// InvalidInput if first > last, either is not finite or steps is not in 1..100000.
std::vector<CurveSample> sample_channel(const AnimationTrack& track, AnimationChannel channel, double first,
                                        double last, int steps);

/// One key of a channel as drawn: its point and, for position channels, its effective handles' absolute
/// points (frame, value); rotation keys have no handles (left = right = the key's point).
/// The curve's control points: a smooth segment from key k to key k + 1 is exactly the cubic Bézier
/// (frame, value) → curve_right of k → curve_left of k + 1 → (frame, value) of k + 1 (the handles as evaluation
/// uses them: scaled down where a segment's handles overlap in time), so a graph view can draw position curves
/// as cubics (QPainterPath::cubicTo) between the keys instead of sampling them; linear segments are lines,
/// constant ones steps; extrapolation and rotations are drawn from sample_channel.
struct CurveKey {
  size_t key = 0;  ///< index in AnimationTrack::keys (or rotation_keys)
  double frame = 0, value = 0;
  double left_frame = 0, left_value = 0, right_frame = 0, right_value = 0;
  double curve_left_frame = 0, curve_left_value = 0, curve_right_frame = 0, curve_right_value = 0;
  HandleType handle_type = HandleType::Auto;
  Interpolation interpolation = Interpolation::Smooth;
  bool has_handles = false;  ///< position channels
};

/// The keys of one channel with their handles (AnimationTrack::effective_handle).
std::vector<CurveKey> channel_keys(const AnimationTrack& track, AnimationChannel channel);

}  // namespace zoo
