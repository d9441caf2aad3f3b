#pragma once
// Surface refinement: the skinned surface made as rigid as possible where skinning is weakest, the joints.
//
// After skinning (LBS or DQS), a vertex that one bone dominates (its largest weight >= dominant_weight,
// 0.95 by default) is where skinning is exact: it moves rigidly with its bone. Those vertices are held at
// their skinned positions and whole-surface ARAP (arap_solver.h, from the rest surface) solves for the
// others — the joint regions — warm-started from the skinned surface and from the previous frame's
// rotations. The held set depends on the weights only, never on the pose: the free block of the Laplacian
// is factored once per rig and every frame reuses it (a frame costs its iterations, no factorisation).
//
// Pins (a bone that did not move) are part of the same picture: hold_pinned_bones() keeps the surface such a
// bone dominates at rest, whatever its neighbours' weights, before refinement holds it there.
#include <limits>
#include <vector>

#include "zoo/arap_solver.h"
#include "zoo/mesh.h"
#include "zoo/skin_weights.h"

#include <Eigen/Geometry>

namespace zoo {

/// Vertices whose largest weight (the first influence) is >= threshold.
std::vector<int> dominated_vertices(const SkinWeights& weights, double threshold);

/// Per vertex, its distance from the nearest weight seam in units of that seam's radius. A seam is where the
/// top bone changes (the edges whose ends have different first influences), one per pair of bones; its radius
/// is the RMS distance of its vertices from their centroid (for a limb, the limb's radius at the joint).
/// Distances are shortest paths along the mesh's edges (multi-source Dijkstra), each seam's path lengths
/// divided by its radius. Vertices no seam reaches (one bone's whole component) get infinity. Rest state only.
std::vector<double> seam_distances(const Mesh& surface, const SkinWeights& weights);

/// Pins: a bone whose transform is exactly the identity (what the rig sets for a pinned bone, rig.h; a
/// fitted transform never is bit for bit) keeps the vertices it dominates at rest. With s = smoothstep of its weight
/// from 0.5 (s = 0) to `dominant_weight` (s = 1), each vertex becomes s · rest + (1 − s) · skinned: exact at dominated
/// vertices, continuous everywhere. Does nothing when no bone, or every bone, is at the identity. Returns the number of
/// pinned bones.
int hold_pinned_bones(const std::vector<Eigen::Isometry3d>& bone_transforms, const SkinWeights& weights,
                      const Points& rest, Points& skinned, double dominant_weight = 0.95);

struct SurfaceRefineOptions {
  double dominant_weight = 0.95;  ///< vertices whose largest weight is at least this are held
  /// Half-width of the free band around each joint, in limb radii (seam_distances): vertices farther than
  /// this from every weight seam are held too, whatever their weights. Infinity (default): the weights alone
  /// decide. Measured on the 90° knee / elbow (docs/arap.md): a band narrower than the weights' blend moves
  /// the result towards LBS on all three measures, so it is off by default.
  double band = std::numeric_limits<double>::infinity();
  /// Soft pull of the free vertices towards their skinned positions (ArapSolver::set_soft_weights): vertex i
  /// gets soft_weight · r(w_i), r the smoothstep of its top weight w_i from 0.5 (0) to dominant_weight (1),
  /// so the pull fades from the held vertices into the joint. Pose-independent: the factorisation is still
  /// reused every frame. 0: none.
  double soft_weight = 0;
  ArapOptions arap = arap_options_fit_first();  ///< energy and weights of the whole-surface ARAP
};

class SurfaceRefiner {
 public:
  /// Precomputes whole-surface ARAP with the dominated vertices constrained (the expensive part: weights and
  /// the factorisation, once per surface and weights). Where no vertex is dominated, the vertex with the
  /// largest top weight is held. Throws InvalidInput as ArapSolver::precompute.
  SurfaceRefiner(const Mesh& surface, const SkinWeights& weights, const SurfaceRefineOptions& options = {});

  /// Refines a skinned surface in place: held vertices stay, the others move by `iterations` ARAP
  /// iterations warm-started from P and the previous call's rotations. Throws InvalidInput on a non-finite
  /// or wrongly sized P (P is then unchanged).
  ArapSolveStats refine(Points& P, int iterations, double tolerance = 0.0);
  /// Forget the previous frame (rotations back to identity).
  void reset() { arap_.reset_rotations(); }

  const std::vector<int>& held() const { return held_; }
  int vertex_count() const { return arap_.vertex_count(); }
  double precompute_ms() const { return arap_.precompute_ms(); }

 private:
  ArapSolver arap_;
  std::vector<int> held_;
  Points targets_;
  bool soft_ = false;
};

}  // namespace zoo
