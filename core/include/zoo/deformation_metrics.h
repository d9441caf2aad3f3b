#pragma once
// How good a deformation is: flips and distortion, measured the same way for every solver (ours, CGAL's).
#include <vector>

#include "zoo/mesh.h"

namespace zoo {

struct DeformationQuality {
  /// Triangles turned inside out: the deformed normal points against the rest normal carried along by the
  /// best rigid motion (Kabsch) of the triangle's neighbourhood (the one-rings of its three vertices).
  /// Invariant under rigid motions, so a bent or rotated limb is not counted, a fold is.
  int flipped_triangles = 0;
  double edge_distortion_mean = 0;  ///< mean |l'/l − 1| over edges (of non-zero rest length)
  double edge_distortion_max = 0;   ///< max  |l'/l − 1|
  double area_distortion_mean = 0;  ///< mean |A'/A − 1| over triangles of non-zero rest area
  /// Weight-free triangle distortion (no cotangent weight involved, so it compares any two solvers): per
  /// triangle, with σ₁, σ₂ the singular values of the affine map rest → deformed (its Jacobian, 3 × 2),
  /// d = √(((σ₁ − 1)² + (σ₂ − 1)²) / 2), the RMS stretch away from a rotation (0 iff the triangle moved
  /// rigidly). Mean weighted by rest area, and the max, over triangles of non-zero rest area.
  double triangle_distortion_mean = 0;
  double triangle_distortion_max = 0;
};

/// @param[in] rest      #V by 3
/// @param[in] deformed  #V by 3 (same connectivity)
/// @param[in] F         #F by 3
DeformationQuality measure_deformation(const Points& rest, const Points& deformed, const Triangles& F);

/// Self-intersections: edges of the mesh that pierce one of its triangles not incident to them (0 for an
/// embedded surface; a collapsed joint folds skin through skin). Rays of MeshRayCaster (Embree).
/// @param[in] region  optional #V mask: only edges with an endpoint in it are tested (nullptr: all)
int self_intersections(const Points& V, const Triangles& F, const std::vector<char>* region = nullptr);

/// The weight-free distortion d of one triangle (rest a0 b0 c0 → deformed a1 b1 c1), as above; 0 for a
/// triangle of zero rest area.
double triangle_distortion(const Vec3& a0, const Vec3& b0, const Vec3& c0, const Vec3& a1, const Vec3& b1,
                           const Vec3& c1);

}  // namespace zoo
