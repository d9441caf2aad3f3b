#pragma once
// Does a skeleton lie inside its mesh? The check behind the editor's warning on import and while editing
// (joints and bones outside the body are reported and highlighted, not silently accepted) and the automatic
// skeleton's own test.
#include <string>
#include <vector>

#include "zoo/mesh_raycast.h"
#include "zoo/skeleton.h"

namespace zoo {

struct SkeletonFit {
  std::vector<int> joints_outside;  ///< joint indices whose position is outside the volume
  std::vector<int> bones_outside;   ///< bones (skeleton.h numbering) with an interior sample outside the volume
  bool ok() const { return joints_outside.empty() && bones_outside.empty(); }
  /// "3 of 27 joints lie outside the mesh (ear.L, ear.R, tail.3); 2 bones leave it (...)", or "" when ok().
  std::string summary(const Skeleton& skeleton) const;
};

/// Tests every joint and `samples_per_bone` evenly spaced interior points of every bone with inside_volume
/// (volume_snap.h: the parity of five rays, robust to small holes).
SkeletonFit check_skeleton_fit(const MeshRayCaster& caster, const Skeleton& skeleton, int samples_per_bone = 3);

}  // namespace zoo
