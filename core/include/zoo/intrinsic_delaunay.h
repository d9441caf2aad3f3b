#pragma once
// Intrinsic Delaunay triangulation by edge flips (Bobenko & Springborn 2007; Fisher, Springborn, Schröder &
// Bobenko 2007; Sharp, Soliman & Crane, "Navigating intrinsic triangulations", 2019).
//
// The surface's metric is kept exactly: only edge lengths are tracked, and flipping the diagonal of two
// triangles unfolded into the plane replaces it by the other diagonal of the (convex) quad they form: a
// geodesic across the surface, not a mesh edge. Flipping every non-Delaunay edge (opposite angles summing
// above π) until none is left gives cotangent weights w_ij = ½(cot α + cot β) ≥ 0 on every interior edge, by
// construction. The triangulation has the same vertices as the mesh but other edges, so a consumer that
// needs rest edge *vectors* (ARAP) uses the chords p_i − p_j of the rest embedding: they exist for any
// vertex pair and rigid motions keep them.
//
// Edges that are not flipped: boundary edges, non-manifold edges (not two triangles), edges across which
// the two triangles are oriented inconsistently, and flips that would join a vertex to itself. Their
// weights may stay negative (IntrinsicTriangulation::non_delaunay_edges counts them).
#include <Eigen/Core>

#include "zoo/mesh.h"

namespace zoo {

using CornerMatrix = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct IntrinsicTriangulation {
  Triangles F;                 ///< #F by 3 (as many triangles as the input), corners in the input's orientation
  CornerMatrix length;         ///< length(f, k): intrinsic length of the edge opposite corner k (F(f, k+1), F(f, k+2))
  long flips = 0;              ///< edge flips done
  int non_delaunay_edges = 0;  ///< interior edges left with a negative weight (could not be flipped)
};

/// Flips the mesh's triangulation to the intrinsic Delaunay one. Work is bounded (at most 64 flips per
/// edge on average; beyond that the triangulation is returned as it is, still valid).
IntrinsicTriangulation intrinsic_delaunay(const Points& V, const Triangles& F);

/// Cotangents of the corner angles of triangles given by edge lengths (as corner_cotangents, same bound).
CornerMatrix corner_cotangents_from_lengths(const CornerMatrix& length);

}  // namespace zoo
