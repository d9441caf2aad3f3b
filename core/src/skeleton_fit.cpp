#include "zoo/skeleton_fit.h"

#include "zoo/volume_snap.h"

namespace zoo {

namespace {
std::string name_list(const std::vector<std::string>& names) {
  std::string out;
  const size_t shown = std::min<size_t>(names.size(), 6);
  for (size_t i = 0; i < shown; ++i) out += (i ? ", " : "") + names[i];
  if (names.size() > shown) out += ", … " + std::to_string(names.size() - shown) + " more";
  return out;
}
}  // namespace

std::string SkeletonFit::summary(const Skeleton& skeleton) const {
  if (ok()) return {};
  std::string out;
  if (!joints_outside.empty()) {
    std::vector<std::string> names;
    for (int j : joints_outside) names.push_back(skeleton.joint(j).name);
    out = std::to_string(joints_outside.size()) + " of " + std::to_string(skeleton.joint_count()) +
          (joints_outside.size() == 1 ? " joint lies" : " joints lie") + " outside the mesh (" + name_list(names) + ")";
  }
  if (!bones_outside.empty()) {
    std::vector<std::string> names;
    for (int b : bones_outside) names.push_back(skeleton.joint(skeleton.bone(b).child_joint).name);
    out += (out.empty() ? "" : "; ") + std::to_string(bones_outside.size()) +
           (bones_outside.size() == 1 ? " bone leaves" : " bones leave") + " it (" + name_list(names) + ")";
  }
  return out;
}

SkeletonFit check_skeleton_fit(const MeshRayCaster& caster, const Skeleton& skeleton, int samples_per_bone) {
  SkeletonFit fit;
  for (int j = 0; j < skeleton.joint_count(); ++j)
    if (!inside_volume(caster, skeleton.joint(j).position)) fit.joints_outside.push_back(j);
  for (int b = 0; b < skeleton.bone_count(); ++b) {
    const Vec3 a = skeleton.joint(skeleton.bone(b).parent_joint).position;
    const Vec3 c = skeleton.joint(skeleton.bone(b).child_joint).position;
    for (int k = 1; k <= samples_per_bone; ++k) {
      const double t = static_cast<double>(k) / (samples_per_bone + 1);
      if (!inside_volume(caster, a + t * (c - a))) {
        fit.bones_outside.push_back(b);
        break;
      }
    }
  }
  return fit;
}

}  // namespace zoo
