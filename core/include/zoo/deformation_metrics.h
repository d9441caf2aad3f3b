#pragma once
// How good a deformation is: flips and distortion, measured the same way for every solver (ours, CGAL's).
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
};

/// @param[in] rest      #V by 3
/// @param[in] deformed  #V by 3 (same connectivity)
/// @param[in] F         #F by 3
DeformationQuality measure_deformation(const Points& rest, const Points& deformed, const Triangles& F);

}  // namespace zoo
