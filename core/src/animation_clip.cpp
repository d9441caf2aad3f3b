#include "zoo/animation_clip.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <utility>

#include "animation_clip_fault.h"
#include "enum_names.h"
#include "zoo/error.h"
#include "zoo/frame_limits.h"

namespace zoo {

const char* interpolation_name(Interpolation i) { return detail::enum_name(detail::kInterpolationNames, i); }
const char* handle_type_name(HandleType t) { return detail::enum_name(detail::kHandleTypeNames, t); }
const char* extrapolation_name(Extrapolation e) { return detail::enum_name(detail::kExtrapolationNames, e); }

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

void AnimationTrack::set_rotation_key(const RotationKey& key) {
  const double n = key.rotation.norm();
  if (!std::isfinite(key.frame) || !key.rotation.coeffs().allFinite() || !(n > 1e-12))
    throw InvalidInput("animation: rotation key of " + label() + " at frame " + std::to_string(key.frame) +
                       " is not a finite non-zero quaternion");
  RotationKey k = key;
  k.rotation.normalize();
  auto it = std::lower_bound(rotation_keys.begin(), rotation_keys.end(), k.frame,
                             [](const RotationKey& r, double f) { return r.frame < f; });
  if (it != rotation_keys.end() && it->frame == k.frame)
    *it = k;
  else
    rotation_keys.insert(it, k);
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
  if (!std::isfinite(c.fps) || c.fps <= 0)
    return {"/fps", "expected a positive number, found " + std::to_string(c.fps)};
  if (c.last_frame < c.first_frame)
    return {"/last_frame", "last frame " + std::to_string(c.last_frame) + " is before the first frame " +
                               std::to_string(c.first_frame)};
  try {  // zoo/frame_limits.h: a clip that baking could not finish in bounded time and memory
    check_frame_number(c.first_frame, "first frame");
    check_frame_number(c.last_frame, "last frame");
    check_frame_range(c.first_frame, c.last_frame, "the clip");
  } catch (const InvalidInput& e) {
    return {std::abs(static_cast<long long>(c.first_frame)) > kMaxFrameNumber ? "/first_frame" : "/last_frame",
            e.what()};
  }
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
    if (!tr.bone_head_keys.empty() && tr.joint.empty())
      return {tp + "/bone_head_keys", "bone keys need a joint track (" + tr.label() + " is a vertex handle)"};
    for (const auto& [name, list] : {std::pair{"keys", &tr.keys}, std::pair{"bone_head_keys", &tr.bone_head_keys}}) {
      const std::vector<AnimationKey>& keys = *list;
      for (size_t k = 0; k < keys.size(); ++k) {
        const AnimationKey& key = keys[k];
        const std::string kp = tp + "/" + name + "/" + std::to_string(k);
        if (!std::isfinite(key.frame)) return {kp + "/frame", "not a finite number"};
        if (std::abs(key.frame) > static_cast<double>(kMaxFrameNumber))
          return {kp + "/frame",
                  "frame " + std::to_string(key.frame) + " is beyond ±" + std::to_string(kMaxFrameNumber)};
        if (!key.position.allFinite()) return {kp + "/position", "not finite"};
        if (k > 0 && !(key.frame > keys[k - 1].frame))
          return {kp + "/frame", "frame " + std::to_string(key.frame) + " of " + tr.label() +
                                     " is not after the previous key's frame " + std::to_string(keys[k - 1].frame)};
      }
      for (size_t k = 0; k < keys.size(); ++k)
        for (int c3 = 0; c3 < 3; ++c3) {
          const BezierHandle& h = keys[k].handles[static_cast<size_t>(c3)];
          const std::string hp = tp + "/" + name + "/" + std::to_string(k) + "/handles/" + std::to_string(c3);
          if (!h.left.allFinite() || !h.right.allFinite()) return {hp, "a handle is not finite"};
          if (h.left.x() > 0) return {hp + "/left", "the left handle points forward in time (frames must be <= 0)"};
          if (h.right.x() < 0) return {hp + "/right", "the right handle points back in time (frames must be >= 0)"};
        }
    }
    for (const auto& [name, list] :
         {std::pair{"rotation_keys", &tr.rotation_keys}, std::pair{"bone_rotation_keys", &tr.bone_rotation_keys}}) {
      const std::vector<RotationKey>& rotation_keys = *list;
      if (!rotation_keys.empty() && tr.joint.empty())
        return {tp + "/" + name, "rotation keys need a joint track (" + tr.label() + " is a vertex handle)"};
      for (size_t k = 0; k < rotation_keys.size(); ++k) {
        const RotationKey& key = rotation_keys[k];
        const std::string kp = tp + "/" + name + "/" + std::to_string(k);
        if (!std::isfinite(key.frame)) return {kp + "/frame", "not a finite number"};
        if (std::abs(key.frame) > static_cast<double>(kMaxFrameNumber))
          return {kp + "/frame",
                  "frame " + std::to_string(key.frame) + " is beyond ±" + std::to_string(kMaxFrameNumber)};
        if (!key.rotation.coeffs().allFinite() || std::abs(key.rotation.norm() - 1) > 1e-6)
          return {kp + "/rotation", "not a finite unit quaternion"};
        if (k > 0 && !(key.frame > rotation_keys[k - 1].frame))
          return {kp + "/frame", "frame " + std::to_string(key.frame) + " of " + tr.label() +
                                     " is not after the previous rotation key's frame " +
                                     std::to_string(rotation_keys[k - 1].frame)};
      }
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
