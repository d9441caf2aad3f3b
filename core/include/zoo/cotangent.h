#pragma once
// Cotangent weights and the cotangent Laplacian, with the remedy for bad meshes (see docs/arap.md).
//
// Real meshes have obtuse triangles, so some cotangent weights w_ij = ½(cot α_ij + cot β_ij) are negative
// (the zoo cow: ~14% of its edges). Degenerate (zero-area) triangles make a cotangent infinite.
// Every function here is finite on any input: a cotangent is computed as cos/sin with sin bounded away
// from zero relative to the edge lengths (|cot| <= kMaxCot).
#include <Eigen/SparseCore>
#include <vector>

#include <string>

#include "zoo/intrinsic_delaunay.h"
#include "zoo/mesh.h"

namespace zoo {

/// Bound on |cot| of one angle: an angle of ~0.006 degrees; caps the influence of slivers.
constexpr double kMaxCot = 1e4;

/// #F by 3: C(f, k) = cot of the angle at corner k of triangle f, i.e. the angle opposite the edge
/// (F(f, k+1), F(f, k+2)) (indices mod 3). Finite, clamped to [-kMaxCot, kMaxCot] per angle (sin bounded
/// below relative to that angle's two edges).
Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> corner_cotangents(const Points& V, const Triangles& F);
/// The same cotangents with one denominator per triangle, 2A' = max(2A, Σ|e|² / (2 kMaxCot)): equal to
/// corner_cotangents except on slivers, where the per-angle bound (other edges at each corner) makes the
/// triangle's ½-cot stiffness indefinite; here it stays (A / A') times the linear-FEM Dirichlet stiffness,
/// positive semi-definite, so signed weights give a positive semi-definite Laplacian. |cot| <= kMaxCot.
Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> stiffness_cotangents(const Points& V, const Triangles& F);

/// How negative weights are treated (docs/arap.md measures them against each other and CGAL).
enum class WeightPolicy {
  Raw,                ///< signed cotangent weights as they come (the textbook operator; CGAL's spokes-and-rims)
  Clamped,            ///< each weight clamped below at a small positive floor (see clamped_weight_floor)
  Zero,               ///< an edge whose weight ½(cot α + cot β) is negative gets weight 0 (CGAL's spokes)
  PerAngle,           ///< every angle's cotangent clamped at 0 before summing: ½(max(0, cot α) + max(0, cot β))
  IntrinsicDelaunay,  ///< cotangents of the intrinsic Delaunay triangulation (intrinsic_delaunay.h): ≥ 0 on
                      ///< every flippable edge by construction; what is left negative is clamped at 0
  /// ARAP's default (arap_solver.h): Raw for spokes-and-rims — its energy is per triangle the linear-FEM
  /// Dirichlet energy of the triangle's deviation from a rotation, ≥ 0 with signed cotangents, and its
  /// Laplacian positive semi-definite (corner_cotangents) — which is CGAL's choice; Clamped for spokes, whose
  /// one-ring cells with a negative weight reward stretching. Elsewhere (a bare Laplacian) the same as Raw.
  Auto,
};

/// "raw", "clamped", "zero", "per-angle", "intrinsic-delaunay", "auto" (the CLI's --weights values).
const char* weight_policy_name(WeightPolicy p);
/// The inverse of weight_policy_name; throws InvalidInput naming `what` and the accepted values.
WeightPolicy parse_weight_policy(const std::string& name, const std::string& what = "--weights");

/// Per-triangle-corner weights after a policy: the cells of the weights (the input triangles, or for
/// IntrinsicDelaunay the intrinsic ones: same vertices, other edges) and c(f, k) = ½ cot of the angle at
/// corner k (the weight of the edge opposite it in that triangle). Merging the corners of an edge gives its
/// weight w_ij. Clamped clamps the corners (the spokes-and-rims floor); Zero zeroes both corners of an edge
/// whose merged weight is negative.
struct CornerWeights {
  Triangles F;
  CornerMatrix c;
  long flips = 0;  ///< IntrinsicDelaunay: edge flips done
};
/// Raw / Auto corners come from stiffness_cotangents (positive semi-definite per triangle), the others from
/// corner_cotangents; `per_angle_bound` gives Raw corners from corner_cotangents too (what a later clamp of
/// the merged weights starts from: the spokes' relative floor).
CornerWeights corner_weights(const Points& V, const Triangles& F, WeightPolicy policy, bool per_angle_bound = false);

/// Lower bound used by WeightPolicy::Clamped: `relative_floor` times the mean |w| of all positive weights.
constexpr double kClampRelativeFloor = 1e-3;

/// The floor of WeightPolicy::Clamped for a set of weights: kClampRelativeFloor times the mean of the
/// positive ones (1e-8 if none is positive).
double clamped_weight_floor(const std::vector<double>& weights);

/// Symmetric #V by #V cotangent Laplacian L = D − W in the positive semi-definite convention:
/// L_ij = −w_ij for edges, L_ii = Σ_j w_ij. Edge weight w_ij = ½ Σ cot of the angles opposite edge ij
/// over all triangles that contain it (boundary edges: one angle; non-manifold edges: all of them), after
/// the policy (Clamped: the floor per merged edge; IntrinsicDelaunay: the edges of that triangulation).
Eigen::SparseMatrix<double> cotangent_laplacian(const Points& V, const Triangles& F,
                                                WeightPolicy policy = WeightPolicy::Raw);

/// Share of the mesh's undirected edges whose (raw) cotangent weight is negative, in [0, 1].
double negative_cotangent_share(const Points& V, const Triangles& F);

/// Barycentric vertex areas (one third of each incident triangle's area), #V.
Eigen::VectorXd barycentric_areas(const Points& V, const Triangles& F);

}  // namespace zoo
