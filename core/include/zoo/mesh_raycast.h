#pragma once
// Rays against a triangle mesh, and "snap to volume" for placing skeleton joints inside a surface.
//
// MeshRayCaster holds an Embree 3 scene of the mesh (the same scene code as the bone-heat visibility test,
// core/src/embree_scene.h) and returns EVERY crossing of a ray, nearest first, each marked as an entry
// (the ray goes against the triangle's outward normal, i.e. into the volume for a consistently oriented,
// counter-clockwise-outward mesh) or an exit. If Embree cannot start, a brute-force loop over all triangles
// (Möller–Trumbore, double precision) gives the same answer, slower.
//
// Snap to volume (the editor's skeleton edit mode): a joint dragged under the cursor lands midway between
// the front and the back surface along the view ray — the first ENTRY hit and the next EXIT hit after it.
// Nested or overlapping parts (entry, entry, exit, exit) give the first entry and the first exit after it. A ray that
// never enters (a mesh with flipped or mixed orientation) falls back to the first two crossings; fewer than two
// crossings: no snap (nullopt), the caller keeps the joint at its depth.
#include <memory>
#include <optional>
#include <vector>

#include "zoo/mesh.h"

namespace zoo {

/// One crossing of a ray with the mesh.
struct RayHit {
  double t = 0;        ///< distance along the (unit) ray direction from its origin
  int triangle = -1;   ///< row of Mesh::F
  bool entry = false;  ///< the ray goes against the triangle's normal ((v1-v0)×(v2-v0)): into the volume
};

class MeshRayCaster {
 public:
  /// Builds the acceleration structure for `mesh` (copied; validated: InvalidInput for an invalid mesh).
  explicit MeshRayCaster(const Mesh& mesh);
  ~MeshRayCaster();
  MeshRayCaster(const MeshRayCaster&) = delete;
  MeshRayCaster& operator=(const MeshRayCaster&) = delete;

  /// Every crossing of the ray origin + t·direction, t > 0, sorted by t. Crossings closer together than
  /// 1e-7 of the mesh's bounding-box diagonal count once (a ray through a shared edge hits two triangles).
  /// `direction` need not be unit length (it is normalised; t is measured in mesh units). At most 1024
  /// crossings are returned. A zero or non-finite direction gives no hit.
  std::vector<RayHit> all_hits(const Vec3& origin, const Vec3& direction) const;

  /// The snap-to-volume point of the ray (see the top of this file), or nullopt when it crosses the
  /// surface fewer than two times.
  std::optional<Vec3> volume_midpoint(const Vec3& origin, const Vec3& direction) const;

  /// True when Embree is used (false: the brute-force fallback).
  bool accelerated() const;
  const Mesh& mesh() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The snap-to-volume point for crossings already computed (all_hits' output): first entry, next exit
/// after it; no entry: the first two crossings; fewer than two: nullopt.
std::optional<Vec3> volume_midpoint(const std::vector<RayHit>& hits, const Vec3& origin, const Vec3& unit_direction);

}  // namespace zoo
