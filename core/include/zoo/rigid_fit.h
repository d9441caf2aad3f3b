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

/// A bone's rigid transform from its posed points with its joints honoured: the rigid T that takes the segment
/// a0 -> a1 (the bone's rest joints) onto the line b0 -> b1 (its posed joints), the direction exactly, and turns
/// about that line to minimise Σ_k w_k ‖T a_k − b_k‖² (the twist; closed form, no SVD). Along the line a length
/// change e = ‖b1 − b0‖ − ‖a1 − a0‖ (a rigid T cannot follow it) is left at the ends as `tail_share` says:
/// T a0 = b0 + tail_share · e · dir and T a1 = b1 − (1 − tail_share) · e · dir, so 0 puts a0 exactly on b0, 1 puts
/// a1 exactly on b1, ½ leaves half the difference at each. Where either pair of joints (nearly) coincides
/// (‖b1 − b0‖ ≤ 1e-9 ‖a1 − a0‖, or a0 == a1: no direction), it is fit_rigid_transform(A, B, w) moved so that
/// its point a0 + tail_share (a1 − a0) lands on b0 + tail_share (b1 − b0).
/// Unlike fit_rigid_transform, which puts the points' centroid right and leaves the joints wherever the
/// deformed points make them, this keeps a chain of bones passing through its posed joints.
/// @param[in] A, B, w     as fit_rigid_transform (the bone's rest and posed points)
/// @param[in] a0, a1      rest joints; b0, b1 posed joints
/// @param[in] tail_share  in [0, 1]
/// Throws InvalidInput as fit_rigid_transform, and on a non-finite joint or tail_share outside [0, 1].
Eigen::Isometry3d fit_rigid_transform_through(const Points& A, const Points& B, const Vec3& a0, const Vec3& a1,
                                              const Vec3& b0, const Vec3& b1, double tail_share,
                                              const Eigen::VectorXd& w = Eigen::VectorXd());

}  // namespace zoo
