// The graph editor's view of a channel (zoo/animation_curve.h), through AnimationTrack's evaluation.
#include <algorithm>
#include <cmath>
#include <string>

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

}  // namespace

std::vector<CurveSample> sample_channel(const AnimationTrack& t, AnimationChannel c, double first, double last,
                                        int steps) {
  if (!std::isfinite(first) || !std::isfinite(last) || first > last)
    throw InvalidInput("graph: the frame range " + std::to_string(first) + ".." + std::to_string(last) + " is not valid");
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
  const bool cyclic = t.extrapolation == Extrapolation::Cyclic && kf.size() >= 2 && period > 0;
  const double m0 = cyclic ? std::floor((first - kf.front()) / period) : 0, m1 = cyclic ? std::ceil((last - kf.front()) / period) : 0;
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
  for (double f : frames) {
    const double v = *t.evaluate_channel(c, f);
    if (std::binary_search(keys_in.begin(), keys_in.end(), f) && f > first) {
      // A jump, not a slope: the change over the last ε is far more than over the ε before it.
      const double eps = 1e-7 * std::max(1.0, std::abs(f));
      const double before = *t.evaluate_channel(c, f - eps), before2 = *t.evaluate_channel(c, f - 2 * eps);
      if (std::abs(v - before) > 10 * std::abs(before - before2) + 1e-12 * std::max(1.0, std::abs(v)))
        out.push_back({f, before});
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
    out.push_back(ck);
  }
  return out;
}

}  // namespace zoo
