#pragma once
// Measuring a bone rotation on a posed surface: the vertices a joint's subtree dominates, and the best-fit
// rotation (rigid_fit.h) that takes them from rest to posed, compared with the rotation asked for.
#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <vector>

#include "zoo/mesh.h"
#include "zoo/rigid_fit.h"
#include "zoo/skeleton.h"
#include "zoo/skin_weights.h"

namespace zoo::test {

/// Vertices whose weights on the bones below `joint` (its subtree: every bone whose parent joint is `joint` or
/// a descendant of it) sum to at least `min_weight`.
inline std::vector<int> subtree_vertices(const Skeleton& sk, const SkinWeights& w, int joint, double min_weight) {
  std::vector<char> below(static_cast<size_t>(sk.bone_count()), 0);
  for (int b = 0; b < sk.bone_count(); ++b)
    for (int j = sk.bone(b).parent_joint; j >= 0; j = sk.joint(j).parent)
      if (j == joint) below[static_cast<size_t>(b)] = 1;
  std::vector<int> out;
  for (int v = 0; v < w.vertex_count(); ++v) {
    double s = 0;
    for (int k = 0; k < w.influences; ++k)
      if (below[static_cast<size_t>(w.bone(v, k))]) s += w.weight(v, k);
    if (s >= min_weight) out.push_back(v);
  }
  return out;
}

/// Angle in degrees between the best-fit rotation of `vertices` (rest -> posed) and `asked`.
inline double rotation_error_degrees(const Points& rest, const Points& posed, const std::vector<int>& vertices,
                                     const Eigen::Quaterniond& asked) {
  Points A(static_cast<Eigen::Index>(vertices.size()), 3), B(static_cast<Eigen::Index>(vertices.size()), 3);
  for (size_t k = 0; k < vertices.size(); ++k) {
    A.row(static_cast<Eigen::Index>(k)) = rest.row(vertices[k]);
    B.row(static_cast<Eigen::Index>(k)) = posed.row(vertices[k]);
  }
  const Eigen::Quaterniond fit(fit_rigid_transform(A, B).rotation());
  return fit.angularDistance(asked) * 180 / std::numbers::pi;
}

/// Largest displacement of `vertices` between rest and posed.
inline double max_displacement(const Points& rest, const Points& posed, const std::vector<int>& vertices) {
  double d = 0;
  for (int v : vertices) d = std::max(d, (posed.row(v) - rest.row(v)).norm());
  return d;
}

}  // namespace zoo::test
