// A clip's rigid bone motion (animation_rigid_motion.h; animation_bake.h, "Rigid bone motion").
#include "animation_rigid_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "zoo/frame_limits.h"

namespace zoo::detail {

namespace {

/// Positions within this fraction of the skeleton's diagonal, rotations within this many radians, agree: loose
/// enough for float32 files (a child bone's head and its parent's tail are composed from different matrices),
/// far below any edit (a dragged joint, a key set at one joint).
constexpr double kPositionTolerance = 1e-6, kRotationTolerance = 1e-5;

}  // namespace

std::optional<RigidBoneMotion> RigidBoneMotion::of(const Skeleton& sk, const AnimationClip& clip) {
  const int nj = sk.joint_count(), nb = sk.bone_count();
  if (nb == 0) return std::nullopt;
  std::vector<const AnimationTrack*> track(static_cast<size_t>(nj), nullptr);
  double lo = clip.first_frame, hi = clip.last_frame;
  for (const AnimationTrack& t : clip.tracks) {
    if (t.joint.empty() || t.extrapolation != Extrapolation::Constant) return std::nullopt;
    const int j = sk.find(t.joint);
    if (j < 0) return std::nullopt;
    track[static_cast<size_t>(j)] = &t;
    for (const auto* keys : {&t.rotation_keys, &t.bone_rotation_keys})
      if (!keys->empty()) lo = std::min(lo, keys->front().frame), hi = std::max(hi, keys->back().frame);
    if (!t.keys.empty()) lo = std::min(lo, t.keys.front().frame), hi = std::max(hi, t.keys.back().frame);
  }
  for (int j = 0; j < nj; ++j)
    if (!track[static_cast<size_t>(j)] || track[static_cast<size_t>(j)]->keys.empty()) return std::nullopt;
  RigidBoneMotion m;
  m.head_rest_.resize(static_cast<size_t>(nb));
  m.bone_.resize(static_cast<size_t>(nb));
  for (int b = 0; b < nb; ++b) {
    const AnimationTrack* child = track[static_cast<size_t>(sk.bone(b).child_joint)];
    if (child->bone_rotation_keys.empty() || child->bone_head_keys.empty()) return std::nullopt;
    m.head_rest_[static_cast<size_t>(b)] = sk.joint(sk.bone(b).parent_joint).position;
    AnimationTrack& bone = m.bone_[static_cast<size_t>(b)];
    bone.keys = child->bone_head_keys;
    bone.rotation_keys = child->bone_rotation_keys;
    lo = std::min(lo, bone.keys.front().frame), hi = std::max(hi, bone.keys.back().frame);
  }
  // Every frame at which some track changes (constant extrapolation: nothing changes outside [lo, hi]).
  const double first = std::floor(lo), last = std::ceil(hi);
  if (!(last - first < static_cast<double>(kMaxClipFrames))) return std::nullopt;
  Points rest(nj, 3);
  for (int j = 0; j < nj; ++j) rest.row(j) = sk.joint(j).position.transpose();
  const double tol = kPositionTolerance * std::max((rest.colwise().maxCoeff() - rest.colwise().minCoeff()).norm(),
                                                   std::numeric_limits<double>::min());
  const int root = sk.root();
  for (double f = first; f <= last; f += 1) {
    const std::vector<Eigen::Isometry3d> T = m.at(f);
    Vec3 root_sum = Vec3::Zero();
    for (int b = 0; b < nb; ++b) {
      const int c = sk.bone(b).child_joint, p = sk.bone(b).parent_joint;
      const Vec3 tail = T[static_cast<size_t>(b)] * sk.joint(c).position;
      if (!((tail - *track[static_cast<size_t>(c)]->evaluate(f)).norm() <= tol)) return std::nullopt;
      if (p == root) root_sum += T[static_cast<size_t>(b)] * sk.joint(p).position;
      if (const auto q = track[static_cast<size_t>(p)]->evaluate_rotation(f))
        if (!(q->angularDistance(Eigen::Quaterniond(T[static_cast<size_t>(b)].linear())) <= kRotationTolerance))
          return std::nullopt;
    }
    const Vec3 root_at = root_sum / static_cast<double>(sk.children(root).size());
    if (!((root_at - *track[static_cast<size_t>(root)]->evaluate(f)).norm() <= tol)) return std::nullopt;
  }
  return m;
}

std::vector<Eigen::Isometry3d> RigidBoneMotion::at(double frame) const {
  std::vector<Eigen::Isometry3d> T(bone_.size());
  for (size_t b = 0; b < bone_.size(); ++b)
    T[b] = Eigen::Translation3d(*bone_[b].evaluate(frame)) * *bone_[b].evaluate_rotation(frame) *
           Eigen::Translation3d(-head_rest_[b]);
  return T;
}

}  // namespace zoo::detail
