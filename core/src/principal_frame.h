#pragma once
// Principal axes of a point set with signs that follow the shape (internal to core): what makes the automatic
// skeleton independent of the mesh's heading and up-axis convention (auto_skeleton.cpp, curve_skeleton.cpp).
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "zoo/mesh.h"

namespace zoo::detail {

/// The sign (+1 or -1) that points `axis` towards the heavier tail of the points' spread along it (positive
/// third moment about `centre`); for a distribution symmetric along it (a mirror-symmetric shape), the side
/// of the first point (in order) far out along it. A rotated copy of the points gets the rotated axis.
inline double shape_sign(const Points& V, const Vec3& centre, const Vec3& axis) {
  const Eigen::VectorXd t = (V.rowwise() - centre.transpose()) * axis;
  const double skew = t.array().cube().sum(), scale = t.array().abs().cube().sum();
  if (std::abs(skew) > 1e-9 * scale) return skew > 0 ? 1.0 : -1.0;
  const double far = 0.5 * t.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < t.size(); ++i)
    if (std::abs(t[i]) > far) return t[i] > 0 ? 1.0 : -1.0;
  return 1.0;
}

/// The principal axes (columns, ascending variance) of the points about their centroid, each signed by
/// shape_sign. Not made right-handed: a mirror image gets the mirrored axes, so in this frame it has the same
/// coordinates as the original (a right-handed frame would show it mirrored, and the flow's rounding and
/// tie-breaking would differ). Identity when degenerate.
inline Eigen::Matrix3d principal_axes(const Points& V, const Vec3& centre) {
  const Points X = V.rowwise() - centre.transpose();
  const Eigen::Matrix3d C = X.transpose() * X / static_cast<double>(std::max<Eigen::Index>(V.rows(), 1));
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  if (es.info() == Eigen::Success && es.eigenvectors().allFinite()) axes = es.eigenvectors();
  for (int a = 0; a < 3; ++a) axes.col(a) *= shape_sign(V, centre, axes.col(a));
  return axes;
}

/// Rounds every coordinate to a multiple of 2^-bits of the points' largest absolute coordinate: two copies
/// equal up to rounding error become, almost always, equal bit for bit.
inline void quantize(Points& V, int bits) {
  const double extent = std::max(V.cwiseAbs().maxCoeff(), 1e-300);
  const double q = std::ldexp(1.0, std::ilogb(extent) - bits);
  V = ((V / q).array().round() * q).matrix();
}

}  // namespace zoo::detail
