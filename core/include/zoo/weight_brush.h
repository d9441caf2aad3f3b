#pragma once
// The weight brush: the core of the editor's weight paint mode.
//
// A WeightBrush is built once per mesh (and skeleton, for X-mirror): a uniform grid of the rest vertices
// (cell edge ≈ diagonal / ∛(#V/2), so a cell holds a handful of surface vertices), the one-ring adjacency,
// and, when a symmetry plane is given, the mirror vertex and twin bone maps (weight_tools.h). Each dab then
// costs O(cells touched + vertices inside the radius), independent of #V.
//
// One dab on the weights of `bone`, at the vertices within `radius` of `centre` (rest-space, world units;
// the caller turns a screen radius into one), each with influence a = strength · falloff(d / radius):
//   Add       w ← min(1, w + a · value)
//   Subtract  w ← max(0, w − a · value)
//   Replace   w ← w + a · (value − w)                    (Blender's "mix"/draw)
//   Smooth    w ← w + a · (mean of w over the one-ring − w)   (a Laplacian step)
//   Blur      w ← w + a · (falloff-weighted mean of w over the dab − w)   (flattens the dab's area)
// falloff: Smooth 3t² − 2t³ with t = 1 − d / radius, Linear t, Constant 1 (0 outside the radius).
// Reads for smooth / blur use the weights before the dab.
// Then each vertex is renormalised by the rules of weight_tools.h: the other unlocked influences are rescaled
// to make room (locked ones untouched), at most K influences (the smallest others dropped); a locked painted
// bone is not painted. X-mirror: the value painted at vertex i is also set on the twin bone at i's mirror
// vertex (a centre bone at a midline vertex painted from both sides takes the mean).
//
// The result lists the vertices whose influences changed (ascending): re-skin only those
// (Skinner::update_weights + Skinner::apply with a vertex list, skinning.h).
#include <optional>
#include <string_view>
#include <vector>

#include "zoo/mesh.h"
#include "zoo/skeleton.h"
#include "zoo/skin_weights.h"
#include "zoo/symmetry.h"
#include "zoo/weight_tools.h"

namespace zoo {

enum class BrushMode { Add, Subtract, Replace, Smooth, Blur };
enum class BrushFalloff { Smooth, Linear, Constant };

/// "add" / "subtract" / "replace" / "smooth" / "blur" and "smooth" / "linear" / "constant".
const char* brush_mode_name(BrushMode m);
const char* brush_falloff_name(BrushFalloff f);
/// The value of a name above, or nullopt.
std::optional<BrushMode> brush_mode_from_name(std::string_view name);
std::optional<BrushFalloff> brush_falloff_from_name(std::string_view name);

struct BrushSettings {
  int bone = -1;  ///< the painted bone (skeleton.h numbering)
  BrushMode mode = BrushMode::Add;
  BrushFalloff falloff = BrushFalloff::Smooth;
  double radius = 0.05;   ///< world units, > 0
  double strength = 0.5;  ///< [0, 1]
  double value = 1.0;     ///< the brush weight for add / subtract / replace, [0, 1]
  bool mirror = false;    ///< X-mirror onto the twin bone (needs a brush built with a plane)
  BoneLocks locked;       ///< see weight_tools.h
};

class WeightBrush {
 public:
  /// @param[in] mesh      rest mesh (validated); copied
  /// @param[in] skeleton  the rig's skeleton (bone count, and twins for mirror)
  /// @param[in] plane     the symmetry plane for X-mirror (none: mirror is refused)
  /// Throws InvalidInput for an invalid mesh.
  WeightBrush(const Mesh& mesh, const Skeleton& skeleton, const std::optional<SymmetryPlane>& plane = std::nullopt);

  /// The vertices within `radius` of `centre`, ascending; distances (same order) to *distance.
  std::vector<int> vertices_within(const Vec3& centre, double radius, std::vector<double>* distance = nullptr) const;

  /// One dab (see the top). `weights` must be valid for the mesh and skeleton (checked in O(changed) only:
  /// sizes and K; call validate_skin_weights once when the weights come in). Returns the changed vertices,
  /// ascending (a reference to storage inside the brush, valid until the next dab).
  /// Throws InvalidInput for a bone out of range, a bad radius / strength / value, weights of the wrong size,
  /// or mirror without a plane.
  const std::vector<int>& dab(SkinWeights& weights, const Vec3& centre, const BrushSettings& settings);

  /// The weight of `bone` at `vertex` (0 if it has none): the heat map's value under the cursor.
  static double weight_of(const SkinWeights& weights, int vertex, int bone);

  bool can_mirror() const { return !mirror_vertex_.empty(); }
  const std::vector<int>& mirror_vertices() const { return mirror_vertex_; }
  const std::vector<int>& twin_bones() const { return twin_bone_; }

 private:
  Points V_;
  int bones_ = 0;
  // Grid: vertices sorted by cell; cell c holds cell_vertex_[cell_start_[c] .. cell_start_[c + 1]).
  Vec3 lo_ = Vec3::Zero();
  double cell_ = 1;
  int dim_[3] = {1, 1, 1};
  std::vector<int> cell_start_, cell_vertex_;
  std::vector<int> adj_start_, adj_;  // one-ring (CSR)
  std::vector<int> mirror_vertex_, twin_bone_;
  // Per-dab scratch (sized #V once; only touched entries are reset).
  std::vector<double> acc_[2];
  std::vector<int> cnt_[2];
  std::vector<int> touched_, changed_, region_;
  std::vector<double> dist_;
};

}  // namespace zoo
