#pragma once
// The curve skeleton of a triangle mesh: a graph of points along the middle of the shape (one curve per limb,
// the spine, the tail, ...), the input of the automatic skeleton (auto_skeleton.h).
//
// Method: CGAL's mean curvature flow skeletonization (Tagliasacchi et al. 2012), which needs a closed,
// connected, manifold triangle mesh, and takes seconds on a 50k-vertex mesh. So the mesh is first
//   1. repaired as a polygon soup (duplicate points merged, degenerate faces dropped, orientation made
//      consistent, non-manifold vertices split),
//   2. cut to its largest connected component (loose eyes, teeth, ... are dropped and counted),
//   3. closed: every boundary loop is filled (CGAL's hole triangulation for loops up to 300 edges, a fan
//      around the loop's centroid beyond that: a face mask becomes a closed shell),
//   4. simplified by edge collapse (shortest edge first, to its midpoint) to about `target_vertices` vertices (a curve
//   skeleton does not need every
//      vertex; the flow's own remeshing keeps the shape), or Loop-subdivided while it has fewer than half
//      of them (a coarse mesh gives the flow too few vertices to resolve thin limbs),
// then contracted by the flow until the area stops changing (progress reported per iteration, cancellable
// between iterations), and converted to a graph. Each node keeps the simplified surface's vertices that
// collapsed onto it; their mean distance to the node is the node's radius (the local thickness).
// The graph is a tree for a genus-0 shape; a handle (the elephant's trunk touching its leg) gives a cycle.
// CGAL is confined to core/src/curve_skeleton.cpp.
#include <array>
#include <vector>

#include "zoo/mesh.h"
#include "zoo/progress.h"

namespace zoo {

struct CurveSkeletonOptions {
  int target_vertices = 2500;  ///< vertices after simplification (>= 100); a smaller mesh is not simplified
  int max_iterations = 100;    ///< flow iterations at most (CGAL's default 500 is never reached in practice)
};

struct CurveSkeletonStats {
  double repair_ms = 0, close_ms = 0, simplify_ms = 0, flow_ms = 0, convert_ms = 0;
  int input_vertices = 0;
  int components_dropped = 0;   ///< connected components other than the largest
  int holes_filled = 0;         ///< boundary loops closed
  int simplified_vertices = 0;  ///< vertices the flow started from
  int iterations = 0;           ///< flow iterations run
  bool reoriented = false;      ///< the closed surface faced inwards and was turned outwards
};

struct CurveSkeleton {
  Points nodes;                           ///< #N by 3 positions
  std::vector<double> radius;             ///< per node: mean distance to its surface vertices (> 0)
  std::vector<std::array<int, 2>> edges;  ///< undirected, node indices
  std::vector<std::vector<int>> adjacency() const;
  int node_count() const { return static_cast<int>(nodes.rows()); }
};

/// The curve skeleton of `mesh` (validated; holes, extra components, non-manifold spots and any orientation
/// are handled as above). Throws InvalidInput when nothing closed is left (e.g. fewer than 4 usable
/// triangles), Cancelled through `progress`.
CurveSkeleton compute_curve_skeleton(const Mesh& mesh, const CurveSkeletonOptions& options = {},
                                     const ProgressCallback& progress = {}, CurveSkeletonStats* stats = nullptr);

}  // namespace zoo
