#include "zoo/ui/scene_queries.h"

#include <QtDebug>
#include <algorithm>

#include "zoo/mesh_raycast.h"
#include "zoo/rig.h"
#include "zoo/ui/camera.h"
#include "zoo/ui/document.h"
#include "zoo/ui/picking.h"

namespace zoo::ui {

SceneQueries::SceneQueries(const Document* doc) : doc_(doc) {}
SceneQueries::~SceneQueries() = default;

const Rig* SceneQueries::rig() const { return doc_->rig_in_use(); }

const std::vector<std::pair<int, int>>& SceneQueries::pseudo_edges() {
  const std::uint64_t gen = doc_->rig_generation();
  if (gen == edges_rig_) return edges_;
  edges_rig_ = gen;
  edges_.clear();
  if (const Rig* r = rig()) {
    const Triangles& F = r->pseudo_mesh().mesh.F;
    for (int f = 0; f < F.rows(); ++f)
      for (int c = 0; c < 3; ++c) edges_.emplace_back(std::minmax(F(f, c), F(f, (c + 1) % 3)));
    std::sort(edges_.begin(), edges_.end());
    edges_.erase(std::unique(edges_.begin(), edges_.end()), edges_.end());
  }
  return edges_;
}

const std::vector<float>& SceneQueries::bone_weights(int bone) {
  const std::uint64_t gen = doc_->rig_generation(), wgen = doc_->weights_generation();
  const int n = doc_->mesh().vertex_count();
  if (gen == weights_rig_ && wgen == weights_gen_ && bone == weights_bone_ && weights_.size() == static_cast<size_t>(n))
    return weights_;
  weights_rig_ = gen;
  weights_gen_ = wgen;
  weights_bone_ = bone;
  ++weights_key_;
  weights_.assign(static_cast<size_t>(n), 0.f);
  const Rig* r = rig();
  if (r && bone >= 0) {
    const SkinWeights& w = r->weights();
    if (w.vertex_count() == n)
      for (int v = 0; v < n; ++v)
        for (int k = 0; k < w.influences; ++k)
          if (w.bone(v, k) == bone) weights_[static_cast<size_t>(v)] += static_cast<float>(w.weight(v, k));
  }
  return weights_;
}

std::optional<Vec3> SceneQueries::volume_midpoint(const OrbitCamera& camera, int w, int h, const QPointF& px) {
  if (!doc_->has_mesh()) return std::nullopt;
  const MeshRayCaster* caster = doc_->rest_caster();  // built once per mesh, shared with the skeleton check
  if (!caster) return std::nullopt;
  const Ray r = camera.ray(px.x(), px.y(), w, h);
  return caster->volume_midpoint(r.origin, r.direction);
}

int SceneQueries::joint_at(const OrbitCamera& camera, int w, int h, const QPointF& p) const {
  if (!doc_->display().show_skeleton) return -1;
  return pick_joint(doc_->posed_joints(), camera, w, h, Eigen::Vector2d(p.x(), p.y()));
}

int SceneQueries::pseudo_vertex_at(const OrbitCamera& camera, int w, int h, const QPointF& p) const {
  const Rig* r = rig();
  if (!r) return -1;
  return pick_joint(r->posed_pseudo(), camera, w, h, Eigen::Vector2d(p.x(), p.y()));
}

}  // namespace zoo::ui
