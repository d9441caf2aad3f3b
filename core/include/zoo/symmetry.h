#pragma once
// The left/right symmetry plane of an animal mesh, and mirroring of skeleton joints across it.
//
// find_symmetry_plane: the plane that best maps the SURFACE onto itself.
//   1. The surface is sampled uniformly by area (`samples` points, a fixed seed: the result is repeatable and
//      does not depend on how densely each part is meshed; holes only remove samples).
//   2. Candidate normals: the three principal axes of the samples, the coordinate axes, and, when `up` is
//      given, the principal axes of the samples projected onto the plane perpendicular to up. Every candidate
//      plane goes through the samples' centroid.
//   3. Each candidate is scored by reflecting the samples and measuring each reflected sample's distance to
//      the nearest sample (a kd-tree); the score is the mean of the smallest `inlier_share` of those distances,
//      so a head turned or a leg lifted (a pose that is not symmetric) spoils only part of the samples.
//   4. The best candidates are refined by reflective ICP: matched pairs (sample, nearest neighbour of its
//      reflection) give the plane (normal along the pair differences, through their midpoints), inliers only.
//      With `up` given the normal is kept perpendicular to up (an animal's up lies in its symmetry plane).
//   Confidence: the score is compared with the samples' own spacing s (the same trimmed mean of each sample's
//   distance to its nearest other sample): ratio r = score / s is about 1 for an exactly symmetric surface
//   and grows with asymmetry; confidence = clamp((3 − r) / 2, 0, 1) (1 for r <= 1, 0 for r >= 3).
//   Cost: O(candidates · samples · log samples); ~10 ms for the default 1500 samples on an idle core.
//
// Mirror map of joints: `.L` ↔ `.R` by name where both exist (mirror_name), otherwise by geometry (the joint
// nearest the reflected position, within `tolerance`); joints on the plane are their own twins.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "zoo/mesh.h"
#include "zoo/skeleton.h"

namespace zoo {

struct SymmetryPlane {
  Vec3 point = Vec3::Zero();    ///< a point on the plane (the surface samples' centroid, refined)
  Vec3 normal = Vec3::UnitX();  ///< unit normal
  double error = 0;             ///< trimmed mean distance of reflected samples to the surface samples
  double spacing = 0;           ///< the samples' own trimmed mean nearest-neighbour distance
  double confidence = 0;        ///< in [0, 1], see the top of this file

  /// Signed distance of p from the plane (positive on the normal's side).
  double signed_distance(const Vec3& p) const { return (p - point).dot(normal); }
  /// Mirror image of p.
  Vec3 reflect(const Vec3& p) const { return p - 2.0 * signed_distance(p) * normal; }
};

struct SymmetryOptions {
  std::optional<Vec3> up;     ///< if set: the plane contains this direction (normal ⟂ up)
  int samples = 1500;         ///< surface samples (>= 100)
  double inlier_share = 0.5;  ///< share of samples the score and the refinement use, in (0, 1]
  int refine_iterations = 6;  ///< reflective ICP steps per refined candidate
};

/// The symmetry plane of `mesh` (validated; must have positive area). Throws InvalidInput.
SymmetryPlane find_symmetry_plane(const Mesh& mesh, const SymmetryOptions& options = {});

/// Area-uniform samples of a surface (a fixed seed; `count` >= 1). Throws InvalidInput for zero area.
Points sample_surface(const Mesh& mesh, int count, unsigned seed = 1);

/// The name of the mirror twin: a trailing ".L" / ".R" / "_L" / "_R" / ".l" / ".r" swapped (so "foot.L" ↔
/// "foot.R"), or the name itself when it has no side suffix.
std::string mirror_name(std::string_view name);

/// True when the name carries a side suffix (see mirror_name).
bool has_side_suffix(std::string_view name);

/// For every joint, the index of its mirror twin: by name when the twin name exists, else the joint nearest
/// the reflected position within `tolerance` (default: 5% of the skeleton's scale) — the joint itself when
/// it lies within tolerance of the plane — else -1.
std::vector<int> mirror_joint_map(const Skeleton& skeleton, const SymmetryPlane& plane, double tolerance = -1);

}  // namespace zoo
