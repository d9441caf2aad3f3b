#pragma once
// Internal to bake() (animation_bake.h, "Rigid bone motion"): a clip whose tracks key a rigid motion of every bone
// of the skeleton, played directly instead of by the ARAP solve.
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "zoo/animation_clip.h"
#include "zoo/skeleton.h"

namespace zoo::detail {

class RigidBoneMotion {
 public:
  /// The clip's rigid bone motion, or nullopt unless all of these hold: every track is a joint track with
  /// constant extrapolation; every joint of `skeleton` has a track with position keys; every bone has bone
  /// rotation and head keys on its child joint's track; and at every integer frame from the first key (or the
  /// clip's first frame, if earlier) to the last key (or the clip's last frame, if later) the keys agree: each
  /// bone (at its keyed head, turned by its keyed rotation) puts its child joint at that joint's keyed position,
  /// the root is keyed at the mean of its bones' heads (within 1e-6 of the skeleton's diagonal), and every
  /// joint's rotation keys turn like each bone starting at it (within 1e-5 rad). Cost: that many frames times
  /// the bones; nullopt beyond kMaxClipFrames frames.
  static std::optional<RigidBoneMotion> of(const Skeleton& skeleton, const AnimationClip& clip);
  /// Every bone's transform (rest → posed) at a frame: T_b(x) = head_b(f) + R_b(f) · (x − head_rest).
  std::vector<Eigen::Isometry3d> at(double frame) const;

 private:
  RigidBoneMotion() = default;
  std::vector<Vec3> head_rest_;       // per bone: its head joint at rest
  std::vector<AnimationTrack> bone_;  // per bone: its head keys as position keys, its rotation keys
};

}  // namespace zoo::detail
