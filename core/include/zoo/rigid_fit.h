#pragma once
// Least-squares rigid fits (Kabsch / Procrustes with the reflection fix).
#include <Eigen/Geometry>

#include "zoo/mesh.h"

namespace zoo {

/// The rigid transform T (rotation with det +1, plus translation) minimising Σ_k w_k ‖T a_k − b_k‖².
/// @param[in] A  #K by 3 source points
/// @param[in] B  #K by 3 target points (same order)
/// @param[in] w  #K non-negative weights, or empty for all ones
/// With fewer than 3 non-collinear points the rotation about the degenerate axis is the one closest to the
/// identity; with one point the result is a pure translation. Throws InvalidInput on size mismatch, no
/// points, zero total weight or non-finite input.
Eigen::Isometry3d fit_rigid_transform(const Points& A, const Points& B, const Eigen::VectorXd& w = Eigen::VectorXd());

}  // namespace zoo
