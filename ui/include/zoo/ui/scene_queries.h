#pragma once
// What the viewport's tools and renderer ask about the scene, with the answers that cost something cached:
// the rig in use (if it fits the document), its pseudo mesh's unique edges, a bone's per-vertex weights for
// the heat map, and snap to volume (through the document's ray caster of the rest surface).
//
// Every cache is keyed on the document's generation counters (Document::rig_generation /
// mesh_generation), never on an object's address: a new Rig may be allocated where a freed one was, and a
// pointer key would then serve the old rig's arrays for the new one.
#include <QPointF>
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "zoo/mesh.h"

namespace zoo {
class Rig;
class MeshRayCaster;
}  // namespace zoo

namespace zoo::ui {

class Document;
class OrbitCamera;

class SceneQueries {
 public:
  explicit SceneQueries(const Document* doc);
  ~SceneQueries();

  /// The rig the document poses with, if it was built for the current mesh and skeleton; nullptr otherwise.
  const Rig* rig() const;
  /// Unique edges (a < b) of the rig's pseudo mesh; empty without a rig.
  const std::vector<std::pair<int, int>>& pseudo_edges();
  /// Per-vertex weight of `bone` in the rig's skin weights (#V entries; zeros without a rig or for bone -1).
  const std::vector<float>& bone_weights(int bone);
  /// Where the view ray through pixel `px` enters and next leaves the rest surface, midway; nullopt when it
  /// misses (or the surface cannot be ray cast).
  std::optional<Vec3> volume_midpoint(const OrbitCamera& camera, int w, int h, const QPointF& px);

  /// Joint under pixel `p` (nearest within the pick radius), -1 if none or the skeleton is hidden.
  int joint_at(const OrbitCamera& camera, int w, int h, const QPointF& p) const;
  /// The rig's pseudo vertex under pixel `p`, -1 if none or no rig.
  int pseudo_vertex_at(const OrbitCamera& camera, int w, int h, const QPointF& p) const;

  /// Key of the current bone_weights() answer (changes whenever its contents may have).
  std::uint64_t weights_key() const { return weights_key_; }

 private:
  const Document* doc_;
  std::uint64_t edges_rig_ = ~0ull;
  std::vector<std::pair<int, int>> edges_;
  std::uint64_t weights_rig_ = ~0ull;
  std::uint64_t weights_gen_ = ~0ull;  // Document::weights_generation (painted weights)
  int weights_bone_ = -2;
  std::uint64_t weights_key_ = 0;
  std::vector<float> weights_;
};

}  // namespace zoo::ui
