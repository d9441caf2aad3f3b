// Document: skin weights as data — weight paint strokes, the Weights menu's results, imported weights — and the
// undo step they share (ChangeWeights, weight_commands.h). See document.h ("Skin weights") and docs/weights.md.
#include <QUndoStack>
#include <algorithm>
#include <cmath>

#include "zoo/error.h"
#include "zoo/project.h"
#include "zoo/rig.h"
#include "zoo/ui/document.h"
#include "zoo/ui/rig_controller.h"
#include "zoo/ui/weight_commands.h"
#include "zoo/weight_brush.h"

namespace zoo::ui {
namespace {

constexpr size_t kMaxWeightEdits = 6;  // skeletons whose edited weights are kept (undo across skeleton edits)

bool same_row(const SkinWeights& a, const SkinWeights& b, int v, double tolerance = 0) {
  for (int k = 0; k < a.influences; ++k)
    if (a.bone(v, k) != b.bone(v, k) || std::abs(a.weight(v, k) - b.weight(v, k)) > tolerance) return false;
  return true;
}

/// A tool's row that differs from the current one by rounding only (a normalisation of normalised weights) is
/// no change: the tool's step keeps the row as it is.
constexpr double kToolRounding = 1e-12;

}  // namespace

// ---- the undo step ---------------------------------------------------------------------------------------

ChangeWeights::ChangeWeights(Document* doc, const QString& text, std::vector<int> vertices, const SkinWeights& before,
                             const SkinWeights& after, bool applied)
    : QUndoCommand(text), doc_(doc), skip_redo_(applied), vertices_(std::move(vertices)) {
  const int K = after.influences, n = static_cast<int>(vertices_.size());
  bones_before_.resize(n, K);
  bones_after_.resize(n, K);
  weights_before_.resize(n, K);
  weights_after_.resize(n, K);
  for (int r = 0; r < n; ++r) {
    const int v = vertices_[static_cast<size_t>(r)];
    for (int k = 0; k < K; ++k) {
      bones_before_(r, k) = before.bone(v, k);
      weights_before_(r, k) = before.weight(v, k);
      bones_after_(r, k) = after.bone(v, k);
      weights_after_(r, k) = after.weight(v, k);
    }
  }
}

ChangeWeights::ChangeWeights(Document* doc, const QString& text, SkinWeights before, SkinWeights after, bool applied)
    : QUndoCommand(text),
      doc_(doc),
      skip_redo_(applied),
      full_before_(std::move(before)),
      full_after_(std::move(after)) {}

void ChangeWeights::redo() {
  if (skip_redo_) {
    skip_redo_ = false;
    return;
  }
  if (full_after_)
    doc_->apply_weights(*full_after_);
  else
    doc_->apply_weight_rows(vertices_, bones_after_, weights_after_);
}

void ChangeWeights::undo() {
  if (full_before_)
    doc_->apply_weights(*full_before_);
  else
    doc_->apply_weight_rows(vertices_, bones_before_, weights_before_);
}

// ---- state -----------------------------------------------------------------------------------------------

Rig* Document::writable_rig() const { return rig_->writable_rig(); }

SkinWeights* Document::edited_weights(bool create) {
  if (!skeleton_) return nullptr;
  for (auto it = weight_edits_.rbegin(); it != weight_edits_.rend(); ++it)
    if (it->skeleton == *skeleton_ && it->weights.vertex_count() == mesh_.vertex_count()) return &it->weights;
  if (!create) return nullptr;
  const Rig* rig = rig_in_use();
  if (!rig) return nullptr;
  if (weight_edits_.size() >= kMaxWeightEdits) weight_edits_.erase(weight_edits_.begin());
  weight_edits_.push_back({*skeleton_, rig->weights()});
  return &weight_edits_.back().weights;
}

const SkinWeights* Document::skin_weights() const {
  const Rig* rig = rig_in_use();
  return rig ? &rig->weights() : nullptr;
}

bool Document::weights_edited() const { return const_cast<Document*>(this)->edited_weights(false) != nullptr; }

void Document::reset_weight_edits() {
  weight_edits_.clear();
  weight_locks_.clear();
  stroke_.reset();
  brush_.reset();
  brush_mesh_ = brush_skeleton_ = ~0ull;
  ++weights_generation_;
}

void Document::add_edited_weights(Project& p) const {
  const SkinWeights* w = const_cast<Document*>(this)->edited_weights(false);
  if (!w || p.skeleton != *skeleton_) return;
  set_project_weights(p, *w, WeightsSource::Imported, mesh_);
}

void Document::sync_weights_to_rig(const std::vector<int>* vertices) {
  Rig* rig = writable_rig();
  SkinWeights* w = edited_weights(false);
  if (!rig || !w) return;
  if (vertices) {
    rig->update_weights(*w, *vertices);
    const Points& P = rig->posed_surface();
    if (rig->options().refine_iterations > 0 || rig->options().pin_fixed_bones) {
      posed_vertices_ = P;
      return;
    }
    if (posed_vertices_.rows() != P.rows()) return;
    for (int v : *vertices) posed_vertices_.row(v) = P.row(v);
    return;
  }
  const SkinWeights& r = rig->weights();
  if (r.influences == w->influences && r.bone == w->bone && r.weight == w->weight) return;
  rig->set_weights(*w);
  if (posed_vertices_.rows() == rig->posed_surface().rows()) posed_vertices_ = rig->posed_surface();
}

void Document::set_weight_paint_mode(bool on) {
  if (on == weight_paint_) return;
  if (!on && stroke_) end_weight_stroke(true);
  weight_paint_ = on;
  if (on && !display_.heat_map) toggle_heat_map();  // painting shows what it paints
  Q_EMIT weightPaintModeChanged(on);
  if (on && !rig_in_use())
    Q_EMIT message(tr("Weight paint: the rig is not built yet (its weights are what you paint)"));
  else if (on && heat_bone() < 0)
    Q_EMIT message(tr("Weight paint: click a joint — its bone's weights are painted"));
}

void Document::set_weight_paint_settings(const WeightPaintSettings& s) {
  WeightPaintSettings c = s;
  c.radius_px = std::clamp(std::isfinite(c.radius_px) ? c.radius_px : 40.0, 1.0, 1000.0);
  if (!std::isfinite(c.radius_world) || c.radius_world <= 0) c.radius_world = paint_settings_.radius_world;
  c.strength = std::clamp(std::isfinite(c.strength) ? c.strength : 0.5, 0.0, 1.0);
  c.value = std::clamp(std::isfinite(c.value) ? c.value : 1.0, 0.0, 1.0);
  if (c == paint_settings_) return;
  paint_settings_ = c;
  Q_EMIT weightPaintSettingsChanged();
}

bool Document::bone_locked(int bone) const {
  return bone >= 0 && bone < static_cast<int>(weight_locks_.size()) && weight_locks_[static_cast<size_t>(bone)] != 0;
}

void Document::set_bone_locked(int bone, bool locked) {
  if (!skeleton_ || bone < 0 || bone >= skeleton_->bone_count() || bone_locked(bone) == locked) return;
  if (weight_locks_.size() != static_cast<size_t>(skeleton_->bone_count()))
    weight_locks_.resize(static_cast<size_t>(skeleton_->bone_count()), 0);
  weight_locks_[static_cast<size_t>(bone)] = locked ? 1 : 0;
  Q_EMIT weightLocksChanged();
}

WeightBrush* Document::weight_brush() {
  if (!has_mesh() || !skeleton_ || skeleton_->bone_count() == 0) return nullptr;
  if (!brush_ || brush_mesh_ != mesh_generation_ || brush_skeleton_ != skeleton_generation_) {
    std::optional<SymmetryPlane> plane;
    if (const SymmetryPlane* sp = symmetry_plane()) plane = *sp;
    brush_ = std::make_unique<WeightBrush>(mesh_, *skeleton_, plane);
    brush_mesh_ = mesh_generation_;
    brush_skeleton_ = skeleton_generation_;
  }
  return brush_.get();
}

// ---- strokes ---------------------------------------------------------------------------------------------

bool Document::begin_weight_stroke() {
  if (stroke_) end_weight_stroke(true);
  if (!rig_in_use()) {
    Q_EMIT message(tr("Weight paint needs the rig: wait until it is built (status bar), or Edit ▸ Rebuild Rig"));
    return false;
  }
  const int bone = heat_bone();
  if (bone < 0) {
    Q_EMIT message(tr("Weight paint: click a joint first — the bone ending at it is painted"));
    return false;
  }
  const QString name = QString::fromStdString(skeleton_->joint(skeleton_->bone(bone).child_joint).name);
  if (bone_locked(bone)) {
    Q_EMIT message(tr("Bone '%1' is locked: unlock it (Weights ▸ Lock Selected Bone) to paint it").arg(name));
    return false;
  }
  SkinWeights* w = edited_weights(true);
  if (!w || !weight_brush()) return false;
  if (paint_settings_.mirror && !brush_->can_mirror())
    Q_EMIT message(tr("X-mirror: the mesh has no symmetry plane; painting without mirror"));
  Stroke s;
  s.before = *w;
  s.touched.assign(static_cast<size_t>(mesh_.vertex_count()), 0);
  s.bone = bone;
  stroke_ = std::move(s);
  return true;
}

std::vector<int> Document::weight_dab(const Vec3& rest_centre, double radius_world) {
  if (!stroke_ || !rest_centre.allFinite() || !(radius_world > 0) || !std::isfinite(radius_world)) return {};
  SkinWeights* w = edited_weights(false);
  WeightBrush* brush = weight_brush();
  if (!w || !brush) return {};
  BrushSettings s;
  s.bone = stroke_->bone;
  s.mode = paint_settings_.mode;
  s.falloff = paint_settings_.falloff;
  s.radius = radius_world;
  s.strength = paint_settings_.strength;
  s.value = paint_settings_.value;
  s.mirror = paint_settings_.mirror && brush->can_mirror();
  s.locked = weight_locks_;
  std::vector<int> dabbed = brush->dab(*w, rest_centre, s);
  if (dabbed.empty()) return dabbed;
  for (int v : dabbed)
    if (!stroke_->touched[static_cast<size_t>(v)]) {
      stroke_->touched[static_cast<size_t>(v)] = 1;
      stroke_->vertices.push_back(v);
    }
  // The rig re-skins only these vertices; the surface moved only if they did (at rest nothing moves).
  Points before(static_cast<Eigen::Index>(dabbed.size()), 3);
  const bool have = posed_vertices_.rows() == mesh_.vertex_count();
  if (have)
    for (size_t k = 0; k < dabbed.size(); ++k)
      before.row(static_cast<Eigen::Index>(k)) = posed_vertices_.row(dabbed[k]);
  sync_weights_to_rig(&dabbed);
  bool moved = !have;
  for (size_t k = 0; have && !moved && k < dabbed.size(); ++k)
    moved = before.row(static_cast<Eigen::Index>(k)) != posed_vertices_.row(dabbed[k]);
  ++weights_generation_;
  Q_EMIT changed({DocumentChange::Weights | (moved ? DocumentChange::Pose : 0u), moved, -1});
  return dabbed;
}

void Document::end_weight_stroke(bool keep) {
  if (!stroke_) return;
  Stroke s = std::move(*stroke_);
  stroke_.reset();
  SkinWeights* w = edited_weights(false);
  if (!w || s.vertices.empty()) return;
  std::sort(s.vertices.begin(), s.vertices.end());
  if (!keep) {  // Esc: the touched vertices back as they were
    const int K = s.before.influences;
    Eigen::MatrixXi b(static_cast<Eigen::Index>(s.vertices.size()), K);
    Eigen::MatrixXd x(static_cast<Eigen::Index>(s.vertices.size()), K);
    for (size_t r = 0; r < s.vertices.size(); ++r) {
      b.row(static_cast<Eigen::Index>(r)) = s.before.bone.row(s.vertices[r]);
      x.row(static_cast<Eigen::Index>(r)) = s.before.weight.row(s.vertices[r]);
    }
    apply_weight_rows(s.vertices, b, x);
    return;
  }
  std::vector<int> changed;
  for (int v : s.vertices)
    if (!same_row(s.before, *w, v)) changed.push_back(v);
  if (changed.empty()) return;
  const QString bone = QString::fromStdString(skeleton_->joint(skeleton_->bone(s.bone).child_joint).name);
  undo_->push(new ChangeWeights(this, tr("Paint weights of '%1'").arg(bone), std::move(changed), s.before, *w, true));
}

// ---- tools and imports -------------------------------------------------------------------------------------

bool Document::apply_weight_tool(const SkinWeights& result, const QString& text) {
  if (stroke_) end_weight_stroke(true);
  SkinWeights* w = edited_weights(true);
  if (!w) {
    Q_EMIT message(tr("%1: the rig is not built yet").arg(text));
    return false;
  }
  validate_skin_weights(result, mesh_.vertex_count(), skeleton_->bone_count(), text.toStdString());
  if (result.influences != w->influences) {
    undo_->push(new ChangeWeights(this, text, *w, result, false));
    return true;
  }
  std::vector<int> changed;
  for (int v = 0; v < w->vertex_count(); ++v)
    if (!same_row(*w, result, v, kToolRounding)) changed.push_back(v);
  if (changed.empty()) {
    Q_EMIT message(tr("%1: nothing to change").arg(text));
    return false;
  }
  undo_->push(new ChangeWeights(this, text, std::move(changed), *w, result, false));
  return true;
}

void Document::import_weights(SkinWeights weights, const QString& text) {
  if (!skeleton_) throw InvalidInput("weights: import a skeleton first");
  validate_skin_weights(weights, mesh_.vertex_count(), skeleton_->bone_count(), text.toStdString());
  apply_weight_tool(weights, text);
}

void Document::apply_weight_rows(const std::vector<int>& vertices, const Eigen::MatrixXi& bones,
                                 const Eigen::MatrixXd& weights) {
  SkinWeights* w = edited_weights(true);
  if (!w || bones.cols() != w->influences || bones.rows() != static_cast<Eigen::Index>(vertices.size())) return;
  for (size_t r = 0; r < vertices.size(); ++r) {
    w->bone.row(vertices[r]) = bones.row(static_cast<Eigen::Index>(r));
    w->weight.row(vertices[r]) = weights.row(static_cast<Eigen::Index>(r));
  }
  sync_weights_to_rig(&vertices);
  ++weights_generation_;
  Q_EMIT changed({DocumentChange::Weights | DocumentChange::Pose, true, -1});
}

void Document::apply_weights(const SkinWeights& weights) {
  SkinWeights* w = edited_weights(true);
  if (!w) {
    if (!skeleton_) return;
    weight_edits_.push_back({*skeleton_, weights});
  } else {
    *w = weights;
  }
  sync_weights_to_rig(nullptr);
  ++weights_generation_;
  Q_EMIT changed({DocumentChange::Weights | DocumentChange::Pose, true, -1});
}

}  // namespace zoo::ui
