#pragma once
// Topology and quality statistics of a triangle mesh (what `zooworld-cli info` prints).
//
// Definitions (an "edge" is an undirected pair {i, j} of vertices that are consecutive in some triangle):
//   - boundary edge:       in exactly 1 triangle;  non-manifold edge: in more than 2 triangles.
//   - non-manifold vertex: a vertex on a non-manifold edge, or one whose incident triangles form more than one
//                          fan (groups of triangles connected through edges at that vertex), like the tip
//                          shared by two cones. Boundary vertices of an ordinary open surface are manifold.
//   - connected component: a maximal set of triangles connected through shared vertices. Isolated vertices
//                          (used by no triangle) are not components; they are counted in isolated_vertices.
//   - euler_characteristic: V − E + F over the whole mesh, isolated vertices included
//                          (2 for a sphere, 0 for a torus, 2 − 2g for a closed connected surface of genus g).
//   - genus:               for a mesh without non-manifold edges or vertices, the sum over components of the
//                          genus g from χ = 2 − 2g − b (b = boundary loops); −1 when not defined (non-manifold).
//   - degenerate face:     zero area up to rounding: |(b − a) × (c − a)| <= 1e-12 · (longest edge)², which also
//                          covers triangles that use one vertex twice.
//   - orientation conflicts: manifold interior edges whose two triangles traverse them in the same direction
//                          (the mesh is not consistently oriented there).
//   - negative_cotangent_share: share of edges whose raw cotangent weight ½(cot α + cot β) is negative
//                          (cotangent.h), the measure of how much a raw-weight ARAP/Laplacian would suffer.
// Cost: edges by a counting sort of the half-edges, union-find for fans and components: O(F); on the 2-core
// dev machine ~30 ms CPU for the 26k-vertex armadillo, half of it in negative_cotangent_share
// (tests/bench/bench_mesh_io.cpp).
#include "zoo/mesh.h"

namespace zoo {

struct MeshStats {
  int vertices = 0;
  int faces = 0;
  Vec3 bbox_min = Vec3::Zero();         ///< component-wise minimum of V (zeros for an empty mesh)
  Vec3 bbox_max = Vec3::Zero();         ///< component-wise maximum of V
  double bbox_diagonal = 0;             ///< |bbox_max − bbox_min|
  int edges = 0;                        ///< undirected edges
  int boundary_edges = 0;               ///< edges in exactly one triangle
  int boundary_loops = 0;               ///< connected pieces of the boundary (closed loops on a manifold mesh)
  int non_manifold_edges = 0;           ///< edges in more than two triangles
  int non_manifold_vertices = 0;        ///< see above
  int orientation_conflicts = 0;        ///< see above
  int connected_components = 0;         ///< triangle-connected pieces (isolated vertices excluded)
  int euler_characteristic = 0;         ///< V − E + F
  int genus = -1;                       ///< total genus, −1 if the mesh is non-manifold
  int isolated_vertices = 0;            ///< vertices used by no triangle
  int degenerate_faces = 0;             ///< zero-area triangles (see above)
  double negative_cotangent_share = 0;  ///< in [0, 1]
};

/// Statistics of a mesh.
/// @param[in] mesh  V #V by 3, F #F by 3 with indices in [0, #V) (throws InvalidInput otherwise);
///                  degenerate, non-manifold and empty meshes are fine.
MeshStats compute_mesh_stats(const Mesh& mesh);

}  // namespace zoo
