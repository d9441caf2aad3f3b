// Document: projects (open, save, the autosave copy, what is unsaved).
#include <QFileInfo>
#include <QUndoStack>
#include <algorithm>

#include "zoo/error.h"
#include "zoo/mesh_io.h"
#include "zoo/project.h"
#include "zoo/ui/commands.h"
#include "zoo/ui/document.h"
#include "zoo/ui/rig_controller.h"
#include "zoo/ui/weight_commands.h"

namespace zoo::ui {

// ---- projects --------------------------------------------------------------------------------------------

bool Document::open_project_file(const QString& path, std::vector<std::string>* warnings,
                                 const std::function<bool()>& before_replace) {
  // Everything is read and checked before anything changes.
  ProjectLoadReport report;
  Project p = load_project(path.toStdString(), {}, &report);
  Mesh m = read_mesh(p.mesh_path);
  if (warnings) *warnings = report.warnings;
  return open_project_data(std::move(p), std::move(m), QFileInfo(path).absoluteFilePath(), warnings, before_replace);
}

bool Document::open_project_data(Project p, Mesh m, const QString& path, std::vector<std::string>* warnings,
                                 const std::function<bool()>& before_replace) {
  ProjectLoadReport report;
  if (warnings) report.warnings = *warnings;
  const std::string where = path.isEmpty() ? p.mesh_path : path.toStdString();
  validate_mesh(m, p.mesh_path);
  // The project's skeleton must fit its mesh (a rig cannot be built otherwise).
  if (const int j = joint_far_outside(p.skeleton, m.V); j >= 0)
    throw InvalidInput(where + ": /skeleton: joint '" + p.skeleton.joint(j).name + "' lies far outside the mesh " +
                       p.mesh_path + " (is it the skeleton of another mesh?)");
  HandleTargets targets;
  for (const ProjectHandle& h : p.handles) {
    if (h.joint.empty()) {
      report.warnings.push_back(where + ": a handle on pseudo-mesh vertex " + std::to_string(h.pseudo_vertex) +
                                " is not shown by the editor yet (kept as saved)");
      continue;
    }
    const int j = p.skeleton.find(h.joint);
    if (j < 0) continue;  // load_project already refused unknown joints
    targets[j] = h.target ? *h.target : p.skeleton.joint(j).position;
  }
  RotationTargets rotations;
  for (const ProjectRotation& r : p.rotations)
    if (const int j = p.skeleton.find(r.joint); j >= 0)
      rotations[j] = Eigen::Quaterniond(r.rotation.w(), r.rotation.x(), r.rotation.y(), r.rotation.z()).normalized();
  std::optional<AnimationClip> clip = p.animation;  // load_project validated it
  if (warnings) *warnings = report.warnings;
  if (before_replace && !before_replace()) return false;

  // One reset: the rig controller is reset and the views told once, with the project's data in place.
  reset_data(std::move(m), QString::fromStdString(p.mesh_path), p.up);
  project_path_ = path;  // empty for an imported asset: Save asks for a name
  if (p.skeleton.joint_count() > 0) skeleton_ = p.skeleton;
  targets_ = std::move(targets);
  rotations_ = std::move(rotations);
  pseudo_.delta = p.pseudo_delta;
  pseudo_.bone_delta = p.bone_delta;
  pseudo_.offsets = p.pseudo_offsets;
  if (p.extra.is_object() && p.extra.contains("editor")) opened_view_ = p.extra["editor"];
  refine_surface_ = p.refine_surface;
  refine_iterations_ = std::max(p.refine_iterations, 1);
  project_ = std::move(p);
  reset_animation(std::move(clip));
  evaluate_tracked_targets();
  finish_reset();
  return true;
}

Project Document::to_project(const Rig* rig) const {
  if (!has_mesh()) throw InvalidInput("project: there is no mesh to save");
  if (mesh_path_.isEmpty())
    throw InvalidInput("project: the mesh was not read from a file (a project refers to its mesh file)");
  if (!skeleton_) throw InvalidInput("project: import a skeleton first (a project is a rigged mesh)");
  Project p = project_ ? *project_ : Project{};
  p.mesh_path = mesh_path_.toStdString();
  // The editor's view (the camera) rides in the project's "editor" object (camera_state.h).
  if (nlohmann::json view = view_provider_ ? view_provider_() : opened_view_; view.is_object()) {
    if (!p.extra.is_object()) p.extra = nlohmann::json::object();
    p.extra["editor"] = std::move(view);
  }
  p.up = up_;
  p.refine_surface = refine_surface_;
  p.refine_iterations = refine_iterations_;
  if (rig && rig_->fits(*rig)) {
    update_project_from_rig(p, *rig);
  } else {
    if (p.skeleton != *skeleton_) {
      p.bone_delta.clear();  // per-bone settings and hand edits belonged to the other skeleton
      p.pseudo_offsets.clear();
    }
    p.skeleton = *skeleton_;
    if (!stale_weights_reason(p, mesh_).empty()) p.weights.reset();
  }
  add_edited_weights(p);  // painted / tool-edited weights of this skeleton (document_weights.cpp)
  // The document's pseudo edits win over what a (possibly older) rig says: they are what the user sees.
  {
    const Project r = rig_project();
    p.pseudo_delta = r.pseudo_delta;
    p.bone_delta = r.bone_delta;
    p.pseudo_offsets = r.pseudo_offsets;
  }
  p.handles.clear();
  for (const auto& [j, target] : targets_) {
    ProjectHandle h;
    h.joint = skeleton_->joint(j).name;
    if ((target - skeleton_->joint(j).position).norm() > 0) h.target = target;
    p.handles.push_back(std::move(h));
  }
  keep_pseudo_vertex_handles(p);
  p.rotations.clear();
  for (const auto& [j, q] : rotations_)
    p.rotations.push_back({skeleton_->joint(j).name, Eigen::Vector4d(q.x(), q.y(), q.z(), q.w())});
  clip_.validate();
  p.animation = clip_;
  return p;
}

void Document::keep_pseudo_vertex_handles(Project& p) const {
  // Handles on pseudo-mesh vertices other than joint centres are not shown by the editor yet; they stay as the
  // opened project has them while the pseudo mesh they number has the same layout (same skeleton, same
  // vertex and triangle numbering), else they are dropped with the other pseudo-mesh data of that skeleton.
  if (!project_ || !skeleton_ || project_->skeleton != *skeleton_) return;
  bool any = false;
  for (const ProjectHandle& h : project_->handles) any = any || h.joint.empty();
  if (!any) return;
  try {
    const Triangles saved = pseudo_mesh_from_project(*project_).mesh.F, now = pseudo_mesh_from_project(p).mesh.F;
    if (saved.rows() != now.rows() || saved != now) return;
  } catch (const InvalidInput&) {
    return;
  }
  for (const ProjectHandle& h : project_->handles)
    if (h.joint.empty()) p.handles.push_back(h);
}

void Document::write_project_copy(const QString& path, const Rig* rig) const {
  save_project(path.toStdString(), to_project(rig));
}

void Document::save_project_file(const QString& path, const Rig* rig) {
  Project p = to_project(rig);
  save_project(path.toStdString(), p);  // atomic; throws before anything here changes
  project_ = std::move(p);
  set_project_path(QFileInfo(path).absoluteFilePath());
  undo_->setClean();
  unsaved_without_steps_ = false;
  Q_EMIT modifiedChanged(false);
}

void Document::set_project_path(const QString& path) {
  if (path == project_path_) return;
  project_path_ = path;
  Q_EMIT projectPathChanged(project_path_);
}

QStringList Document::unsaved_changes() const {
  if (!is_modified()) return {};
  // The steps between the clean state and now (either way: undone steps are changes too).
  const int clean = undo_->cleanIndex(), now = undo_->index();
  bool pose = false, keys = false, skeleton = false, pseudo = false, up = false, weights = false, refine = false;
  const int lo = clean < 0 ? 0 : std::min(clean, now), hi = clean < 0 ? undo_->count() : std::max(clean, now);
  // A step may be a macro (a pose gesture, a paste): its children say what it changed.
  std::function<void(const QUndoCommand*)> visit = [&](const QUndoCommand* c) {
    pose |=
        dynamic_cast<const ChangeHandleTargets*>(c) != nullptr || dynamic_cast<const ChangeRotations*>(c) != nullptr;
    keys |= dynamic_cast<const ChangeClip*>(c) != nullptr;
    skeleton |= dynamic_cast<const SetSkeleton*>(c) != nullptr;
    pseudo |= dynamic_cast<const ChangePseudoEdits*>(c) != nullptr;
    up |= dynamic_cast<const ChangeUpAxis*>(c) != nullptr;
    weights |= dynamic_cast<const ChangeWeights*>(c) != nullptr;
    refine |= dynamic_cast<const ChangeRefineSurface*>(c) != nullptr;
    for (int k = 0; k < c->childCount(); ++k) visit(c->child(k));
  };
  for (int i = lo; i < hi; ++i) visit(undo_->command(i));
  QStringList out;
  if (pose) out << tr("pose");
  if (keys) out << tr("keys");
  if (skeleton) out << tr("skeleton");
  if (pseudo) out << tr("pseudo mesh");
  if (up) out << tr("up axis");
  if (weights) out << tr("weights");
  if (refine) out << tr("surface refinement");
  if (unsaved_without_steps_) out << tr("recovered work");
  return out;
}

void Document::mark_modified() {
  // Unsaved work without an undo step (a recovered autosave): nothing to undo, modified until saved.
  if (unsaved_without_steps_) return;
  unsaved_without_steps_ = true;
  Q_EMIT modifiedChanged(true);
}

}  // namespace zoo::ui
