#pragma once
// Weight tools: the editor's Weights menu as pure functions on SkinWeights (skin_weights.h).
//
// Each takes weights and returns the edited copy plus a report, so the editor wraps a tool in one undo step
// and the CLI and tests call the same code. Shared rules (also those of the weight brush, weight_brush.h):
//   - Locks: `locked[b] != 0` marks bone b locked (a shorter vector leaves the rest unlocked). A locked
//     bone's weights are never changed: renormalisation rescales only the unlocked influences of a vertex so
//     that it sums to 1. Only where that is impossible (a vertex whose influences are all locked and do not
//     sum to 1, in normalize_weights) are locked weights rescaled, and the report counts it.
//   - At most K influences per vertex: the smallest unlocked influences are dropped first and their weight
//     goes to the others.
//   - Results always satisfy validate_skin_weights (rows sum to 1, sorted, at most K).
//
// Mirroring: bone twins by name (".L" ↔ ".R", mirror_name in symmetry.h), falling back to the geometric
// twin (mirror_joint_map); a bone without a twin (the spine) is its own. Vertex correspondence: each vertex's
// mirror is the vertex nearest to its reflection across the plane (a kd-tree, O(V log V)).
#include <string>
#include <vector>

#include "zoo/bone_heat.h"
#include "zoo/mesh.h"
#include "zoo/progress.h"
#include "zoo/skeleton.h"
#include "zoo/skin_weights.h"
#include "zoo/symmetry.h"

namespace zoo {

/// Per bone: non-zero = locked. May be empty or shorter than the bone count.
using BoneLocks = std::vector<char>;

/// What a weight tool did.
struct WeightToolReport {
  int vertices_changed = 0;        ///< vertices whose influences differ from the input's
  int influences_dropped = 0;      ///< influences removed (limit, clean, the K limit after an edit)
  int locked_rescaled = 0;         ///< vertices where locked weights had to be rescaled (see the top)
  int locked_skipped = 0;          ///< selected bones left alone because they are locked
  double max_mirror_distance = 0;  ///< mirror: largest distance of a reflected vertex to its match
  std::string message;             ///< one line for the status bar
};

/// Normalise all: every vertex's unlocked influences rescaled to sum to 1 with its locked ones, duplicate
/// bones merged, sorted, at most K = weights.influences. Accepts rows that do not sum to 1 (that is its
/// purpose); a row must have some positive weight.
/// Throws InvalidInput naming the vertex for a non-finite or negative weight, a bone outside [0, bone_count)
/// or a row without weight.
SkinWeights normalize_weights(const SkinWeights& weights, int bone_count, const BoneLocks& locked = {},
                              WeightToolReport* report = nullptr);

/// Limit total: at most `influences` (1..kMaxInfluences) per vertex, the smallest unlocked dropped first;
/// the result has K = influences (also when that is larger than the input's).
SkinWeights limit_influences(const SkinWeights& weights, int bone_count, int influences, const BoneLocks& locked = {},
                             WeightToolReport* report = nullptr);

/// Clean: unlocked influences below `epsilon` (in [0, 1)) dropped and the rest renormalised; a vertex's
/// largest unlocked influence is always kept (so no vertex loses all its unlocked weight).
SkinWeights clean_weights(const SkinWeights& weights, int bone_count, double epsilon = 0.01,
                          const BoneLocks& locked = {}, WeightToolReport* report = nullptr);

/// Smooth the weights of `bone` over the surface: `iterations` umbrella (Laplacian) steps
/// w_i ← (1 − factor) w_i + factor · mean of w over the one-ring of i, factor in (0, 1]; then each vertex's
/// other unlocked influences are rescaled to make room (set_bone_weight rules, see weight_brush.h). Vertices
/// in no triangle keep their weight. Throws InvalidInput for a locked or out-of-range bone.
SkinWeights smooth_bone_weights(const Mesh& mesh, const SkinWeights& weights, int bone_count, int bone,
                                int iterations = 4, double factor = 0.5, const BoneLocks& locked = {},
                                WeightToolReport* report = nullptr);

/// The mirror twin of every bone (index by bone; itself when it has none), see the top of this file.
std::vector<int> mirror_bone_map(const Skeleton& skeleton, const SymmetryPlane& plane);

/// The mirror of every vertex: the vertex nearest to its reflection across `plane`; distances to *distance.
std::vector<int> mirror_vertex_map(const Points& V, const SymmetryPlane& plane,
                                   std::vector<double>* distance = nullptr);

/// Mirror all weights across the symmetry plane: vertices on the `source_side` (+1: the normal's side, −1:
/// the other) keep their weights; every vertex on the other side takes the weights of its mirror vertex with
/// each bone replaced by its twin; vertices within `tolerance` of the plane (default −1: half the mean edge
/// length) take the average of their own and their mirrored weights, so the midline becomes symmetric.
/// Locked bones keep their weights on the receiving side (the mirrored unlocked weights are rescaled).
SkinWeights mirror_weights(const Mesh& mesh, const Skeleton& skeleton, const SkinWeights& weights,
                           const SymmetryPlane& plane, int source_side = 1, const BoneLocks& locked = {},
                           double tolerance = -1, WeightToolReport* report = nullptr);

/// Recompute bone heat for the selected bones only: bone heat (compute_bone_heat_weights with `options`,
/// whose K is overridden by weights.influences) gives the selected bones their new weights; every other
/// unlocked bone keeps its weights rescaled to make room (locked bones, selected or not, keep theirs).
/// Where the other bones cannot take the remainder (none left), the selected bones are scaled up to fill it.
/// Throws InvalidInput for an empty selection or a bone out of range; Cancelled if progress asks to stop.
SkinWeights recompute_bone_heat_for(const Mesh& mesh, const Skeleton& skeleton, const SkinWeights& weights,
                                    const std::vector<int>& bones, const BoneHeatOptions& options = {},
                                    const BoneLocks& locked = {}, const ProgressCallback& progress = {},
                                    WeightToolReport* report = nullptr, BoneHeatStats* stats = nullptr);

}  // namespace zoo
