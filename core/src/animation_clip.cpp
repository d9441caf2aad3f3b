#include "zoo/animation_clip.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "animation_clip_fault.h"
#include "zoo/error.h"

namespace zoo {

const char* interpolation_name(Interpolation i) {
  switch (i) {
    case Interpolation::Constant: return "constant";
    case Interpolation::Linear: return "linear";
    case Interpolation::Smooth: return "smooth";
  }
  return "smooth";
}

// ---- tracks ---------------------------------------------------------------------------------------------

void AnimationTrack::set_key(const AnimationKey& key) {
  if (!std::isfinite(key.frame) || !key.position.allFinite())
    throw InvalidInput("animation: key of " + label() + " at frame " + std::to_string(key.frame) + " is not finite");
  auto it = std::lower_bound(keys.begin(), keys.end(), key.frame,
                             [](const AnimationKey& k, double f) { return k.frame < f; });
  if (it != keys.end() && it->frame == key.frame)
    *it = key;
  else
    keys.insert(it, key);
}

std::string AnimationTrack::label() const {
  if (!joint.empty()) return "joint '" + joint + "'";
  return "pseudo vertex " + std::to_string(pseudo_vertex);
}

namespace {

/// Catmull-Rom tangent (per frame) at key k; zero at the ends (clamped).
Vec3 tangent(const std::vector<AnimationKey>& keys, size_t k) {
  if (k == 0 || k + 1 >= keys.size()) return Vec3::Zero();
  return (keys[k + 1].position - keys[k - 1].position) / (keys[k + 1].frame - keys[k - 1].frame);
}

}  // namespace

std::optional<Vec3> AnimationTrack::evaluate(double frame) const {
  if (keys.empty()) return std::nullopt;
  if (!(frame > keys.front().frame)) return keys.front().position;  // also NaN
  if (frame >= keys.back().frame) return keys.back().position;
  // Segment k: keys[k].frame <= frame < keys[k + 1].frame.
  auto it = std::upper_bound(keys.begin(), keys.end(), frame, [](double f, const AnimationKey& k) { return f < k.frame; });
  const size_t k = static_cast<size_t>(it - keys.begin()) - 1;
  const AnimationKey& a = keys[k];
  const AnimationKey& b = keys[k + 1];
  const double dt = b.frame - a.frame;
  const double s = (frame - a.frame) / dt;
  switch (a.interpolation) {
    case Interpolation::Constant: return a.position;
    case Interpolation::Linear: return Vec3((1 - s) * a.position + s * b.position);
    case Interpolation::Smooth: {
      const double s2 = s * s, s3 = s2 * s;
      const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
      return Vec3(h00 * a.position + h10 * dt * tangent(keys, k) + h01 * b.position + h11 * dt * tangent(keys, k + 1));
    }
  }
  return a.position;
}

// ---- clip -----------------------------------------------------------------------------------------------

const AnimationTrack* AnimationClip::find_joint(const std::string& joint) const {
  for (const AnimationTrack& t : tracks)
    if (!t.joint.empty() && t.joint == joint) return &t;
  return nullptr;
}
AnimationTrack* AnimationClip::find_joint(const std::string& joint) {
  return const_cast<AnimationTrack*>(static_cast<const AnimationClip&>(*this).find_joint(joint));
}

namespace detail {

/// The first fault of a clip as (JSON pointer suffix, message), or empty.
std::pair<std::string, std::string> clip_fault(const AnimationClip& c) {
  if (!std::isfinite(c.fps) || c.fps <= 0) return {"/fps", "expected a positive number, found " + std::to_string(c.fps)};
  if (c.last_frame < c.first_frame)
    return {"/last_frame", "last frame " + std::to_string(c.last_frame) + " is before the first frame " +
                               std::to_string(c.first_frame)};
  std::set<std::string> joints;
  std::set<int> vertices;
  for (size_t t = 0; t < c.tracks.size(); ++t) {
    const AnimationTrack& tr = c.tracks[t];
    const std::string tp = "/tracks/" + std::to_string(t);
    if (tr.joint.empty() && tr.pseudo_vertex < 0)
      return {tp, "a track names no handle (expected \"joint\" or a \"pseudo_vertex\" >= 0)"};
    if (!tr.joint.empty() && tr.pseudo_vertex >= 0)
      return {tp, "a track names both joint '" + tr.joint + "' and pseudo vertex " + std::to_string(tr.pseudo_vertex)};
    if (!tr.joint.empty() ? !joints.insert(tr.joint).second : !vertices.insert(tr.pseudo_vertex).second)
      return {tp, "a second track for " + tr.label()};
    for (size_t k = 0; k < tr.keys.size(); ++k) {
      const AnimationKey& key = tr.keys[k];
      const std::string kp = tp + "/keys/" + std::to_string(k);
      if (!std::isfinite(key.frame)) return {kp + "/frame", "not a finite number"};
      if (!key.position.allFinite()) return {kp + "/position", "not finite"};
      if (k > 0 && !(key.frame > tr.keys[k - 1].frame))
        return {kp + "/frame", "frame " + std::to_string(key.frame) + " of " + tr.label() +
                                   " is not after the previous key's frame " + std::to_string(tr.keys[k - 1].frame)};
    }
  }
  return {};
}

}  // namespace detail

void AnimationClip::validate() const {
  const auto [ptr, msg] = detail::clip_fault(*this);
  if (!msg.empty()) throw InvalidInput("animation: " + ptr + ": " + msg);
}

}  // namespace zoo
