#include "zoo/ui/document.h"

#include <QFileInfo>
#include <QUndoStack>
#include <cmath>

#include "zoo/error.h"
#include "zoo/mesh_io.h"
#include "zoo/project.h"
#include "zoo/skeleton_io.h"
#include "zoo/ui/commands.h"
#include "zoo/ui/rig_controller.h"

namespace zoo::ui {

QString to_string(MouseMode m) {
  return m == MouseMode::Camera  ? QStringLiteral("Camera")
         : m == MouseMode::Point ? QStringLiteral("Point")
                                 : QStringLiteral("Rotate");
}

QString to_string(Axis a) {
  switch (a) {
    case Axis::X: return QStringLiteral("X");
    case Axis::Y: return QStringLiteral("Y");
    case Axis::Z: return QStringLiteral("Z");
    case Axis::None: break;
  }
  return QStringLiteral("Free");
}

Document::Document(QObject* parent) : QObject(parent), undo_(new QUndoStack(this)), rig_(new RigController(this)) {
  connect(undo_, &QUndoStack::cleanChanged, this, [this] { Q_EMIT modifiedChanged(is_modified()); });
  connect(rig_, &RigController::rigChanged, this, &Document::on_rig_changed);
}

Document::~Document() = default;

QString Document::display_name() const {
  if (!project_path_.isEmpty()) return QFileInfo(project_path_).fileName();
  if (!mesh_path_.isEmpty()) return QFileInfo(mesh_path_).fileName();
  return has_mesh() ? QStringLiteral("untitled") : QString();
}

bool Document::is_modified() const { return !undo_->isClean() || unsaved_without_steps_; }

// ---- loading ---------------------------------------------------------------------------------------------

void Document::reset_to_mesh(Mesh mesh, const QString& path, UpAxis up) {
  validate_mesh(mesh, path.isEmpty() ? std::string("mesh") : QFileInfo(path).fileName().toStdString());
  reset_data(std::move(mesh), path, up);
  finish_reset();
}

bool Document::open_mesh_file(const QString& path, const std::function<bool()>& before_replace) {
  Mesh m = read_mesh(path.toStdString());  // throws zoo::Error naming the file; nothing changed yet
  validate_mesh(m, QFileInfo(path).fileName().toStdString());
  if (before_replace && !before_replace()) return false;
  reset_to_mesh(std::move(m), QFileInfo(path).absoluteFilePath(), up_);
  return true;
}

void Document::clear() {
  reset_data(Mesh{}, QString(), up_);
  finish_reset();
}

void Document::reset_data(Mesh mesh, const QString& path, UpAxis up) {
  undo_->clear();
  reset_weight_edits();
  mesh_ = std::move(mesh);
  ++mesh_generation_;
  mesh_path_ = path;
  view_warning_.clear();
  project_path_.clear();
  project_.reset();
  opened_view_ = nullptr;
  up_ = up;
  refine_surface_ = false;
  refine_iterations_ = Project{}.refine_iterations;
  skeleton_.reset();
  skeleton_path_.clear();
  targets_.clear();
  rotations_.clear();
  auto_key_ = false;
  single_point_hinted_ = -1;
  pseudo_ = {};
  skeleton_drag_moved_ = false;
  selected_ = -1;
  current_drag_ = 0;
  reset_animation(std::nullopt);
}

void Document::finish_reset() {
  ++skeleton_generation_;
  reset_rig();
  solve_pose();
  undo_->setClean();
  unsaved_without_steps_ = false;
  Q_EMIT changed({DocumentChange::kEverything, true, -1});
  Q_EMIT selectionChanged(selected_);
  Q_EMIT currentFrameChanged(frame_);
  Q_EMIT keySelectionChanged();
  Q_EMIT projectPathChanged(project_path_);
  Q_EMIT modifiedChanged(false);
}

// ---- edits -----------------------------------------------------------------------------------------------

bool Document::add_handle(int joint) {
  if (joint < 0 || joint >= joint_count()) {
    Q_EMIT message(tr("Select a joint first (click it), then press C to make it a control point."));
    return false;
  }
  if (is_handle(joint)) {
    Q_EMIT message(
        tr("Joint '%1' is already a control point.").arg(QString::fromStdString(skeleton_->joint(joint).name)));
    return false;
  }
  HandleTargets t = targets_;
  t[joint] = posed_joints_.row(joint).transpose();
  change_handle_targets(std::move(t),
                        tr("Add control point '%1'").arg(QString::fromStdString(skeleton_->joint(joint).name)));
  return true;
}

bool Document::remove_handle(int joint) {
  if (!is_handle(joint)) {
    if (joint >= 0 && joint < joint_count())
      Q_EMIT message(
          tr("Joint '%1' is not a control point.").arg(QString::fromStdString(skeleton_->joint(joint).name)));
    else
      Q_EMIT message(tr("Select a control point first, then press R to remove it."));
    return false;
  }
  HandleTargets t = targets_;
  t.erase(joint);
  change_handle_targets(std::move(t),
                        tr("Remove control point '%1'").arg(QString::fromStdString(skeleton_->joint(joint).name)));
  return true;
}

int Document::begin_drag() {
  current_drag_ = next_drag_key_++;
  return current_drag_;
}

bool Document::drag_handle(int drag_key, int joint, const Vec3& target) {
  if (!is_handle(joint) || !target.allFinite()) return false;
  HandleTargets t = targets_;
  t[joint] = target;
  change_handle_targets(
      std::move(t), tr("Move control point '%1'").arg(QString::fromStdString(skeleton_->joint(joint).name)), drag_key);
  return true;
}

void Document::end_drag() {
  current_drag_ = 0;
  // Surface refinement: a drag's frames got as many iterations as fit in a frame; now the converged surface.
  if (refine_surface_ && rig_->settle_surface(posed_vertices_)) {
    if (!posed_vertices_.allFinite()) posed_vertices_ = mesh_.V;
    Q_EMIT changed({DocumentChange::Pose, true, -1});
  }
  if (skeleton_drag_moved_) {
    skeleton_drag_moved_ = false;
    Q_EMIT skeletonDragFinished();
  }
}

void Document::change_handle_targets(HandleTargets targets, const QString& text, int merge_key) {
  undo_->push(new ChangeHandleTargets(this, text, std::move(targets), merge_key));
}

void Document::set_up_axis(UpAxis up) {
  if (up == up_) return;
  undo_->push(new ChangeUpAxis(this, up));
}

// ---- view state ------------------------------------------------------------------------------------------

void Document::set_selected_joint(int joint) {
  if (joint < -1 || joint >= joint_count()) joint = -1;
  if (joint == selected_) return;
  selected_ = joint;
  Q_EMIT selectionChanged(selected_);
}

void Document::set_display(const DisplaySettings& d) {
  if (d == display_) return;
  display_ = d;
  Q_EMIT displayChanged();
}

void Document::toggle_surface() {
  DisplaySettings d = display_;
  d.show_surface = !d.show_surface;
  set_display(d);
}
void Document::toggle_transparent() {
  DisplaySettings d = display_;
  d.transparent = !d.transparent;
  if (d.transparent) d.show_surface = true;  // T on a hidden surface shows it, see-through
  set_display(d);
}
void Document::toggle_wireframe() {
  DisplaySettings d = display_;
  d.wireframe = !d.wireframe;
  set_display(d);
}
void Document::toggle_skeleton() {
  DisplaySettings d = display_;
  d.show_skeleton = !d.show_skeleton;
  set_display(d);
}
void Document::toggle_grid() {
  DisplaySettings d = display_;
  d.show_grid = !d.show_grid;
  set_display(d);
}

void Document::toggle_heat_map() {
  DisplaySettings d = display_;
  d.heat_map = !d.heat_map;
  if (d.heat_map) d.show_surface = true;
  set_display(d);
}
void Document::toggle_onion_skin() {
  DisplaySettings d = display_;
  d.onion_skin = !d.onion_skin;
  set_display(d);
}

void Document::toggle_pseudo_mesh() {
  DisplaySettings d = display_;
  d.show_pseudo_mesh = !d.show_pseudo_mesh;
  set_display(d);
}

int Document::heat_bone() const {
  if (!skeleton_ || selected_ < 0 || selected_ >= skeleton_->joint_count()) return -1;
  int b = skeleton_->bone_of_joint(selected_);
  if (b < 0 && !skeleton_->children(selected_).empty())
    b = skeleton_->bone_of_joint(skeleton_->children(selected_).front());
  return b;
}

void Document::set_mouse_mode(MouseMode m) {
  if (m == mouse_mode_) return;
  mouse_mode_ = m;
  Q_EMIT mouseModeChanged(m);
}

void Document::toggle_mouse_mode() {
  set_mouse_mode(mouse_mode_ == MouseMode::Camera ? MouseMode::Point : MouseMode::Camera);
}

void Document::set_axis(Axis a) {
  if (a == axis_) return;
  axis_ = a;
  Q_EMIT axisChanged(a);
}

void Document::toggle_axis(Axis a) { set_axis(axis_ == a ? Axis::None : a); }

// ==== skeleton edit mode and pseudo-mesh editing =========================

void Document::set_edit_mode(bool on) {
  if (on == edit_mode_) return;
  edit_mode_ = on;
  Q_EMIT editModeChanged(on);
}

void Document::toggle_edit_mode() { set_edit_mode(!edit_mode_); }

void Document::set_snap_to_volume(bool on) {
  if (on == snap_) return;
  snap_ = on;
  Q_EMIT snapToVolumeChanged(on);
}

bool Document::set_pseudo_delta(double delta) {
  if (!(delta >= 0) || !std::isfinite(delta)) {
    Q_EMIT message(tr("The pseudo-mesh δ must be a finite number ≥ 0 (0: automatic)."));
    return false;
  }
  if (delta == pseudo_.delta) return false;
  PseudoEdits e = pseudo_;
  e.delta = delta;
  change_pseudo_edits(std::move(e),
                      delta == 0 ? tr("Set pseudo-mesh δ to auto") : tr("Set pseudo-mesh δ to %1").arg(delta));
  return true;
}

bool Document::set_bone_delta(int bone, std::optional<double> delta) {
  if (!skeleton_ || bone < 0 || bone >= skeleton_->bone_count()) {
    Q_EMIT message(tr("Select a joint that ends a bone to set the bone's δ."));
    return false;
  }
  if (delta && (!(*delta > 0) || !std::isfinite(*delta))) {
    Q_EMIT message(tr("A bone's δ must be a finite number > 0."));
    return false;
  }
  const std::string name = skeleton_->joint(skeleton_->bone(bone).child_joint).name;
  PseudoEdits e = pseudo_;
  if (delta)
    e.bone_delta[name] = *delta;
  else
    e.bone_delta.erase(name);
  if (e == pseudo_) return false;
  change_pseudo_edits(std::move(e), delta ? tr("Set δ of bone '%1' to %2").arg(QString::fromStdString(name)).arg(*delta)
                                          : tr("Reset δ of bone '%1'").arg(QString::fromStdString(name)));
  return true;
}

bool Document::drag_pseudo_vertex(int drag_key, int vertex, const Vec3& offset) {
  if (vertex < 0 || !offset.allFinite()) return false;
  PseudoEdits e = pseudo_;
  if (offset.isZero())
    e.offsets.erase(vertex);
  else
    e.offsets[vertex] = offset;
  change_pseudo_edits(std::move(e), tr("Move pseudo-mesh vertex %1").arg(vertex), drag_key);
  return true;
}

bool Document::reset_pseudo_offsets() {
  if (pseudo_.offsets.empty()) return false;
  PseudoEdits e = pseudo_;
  e.offsets.clear();
  change_pseudo_edits(std::move(e), tr("Reset pseudo-mesh vertex offsets"));
  return true;
}

void Document::change_pseudo_edits(PseudoEdits edits, const QString& text, int merge_key) {
  undo_->push(new ChangePseudoEdits(this, text, std::move(edits), merge_key));
}

void Document::apply_pseudo_edits(const PseudoEdits& edits, bool notify) {
  pseudo_ = edits;
  if (notify) Q_EMIT changed({DocumentChange::PseudoEdits, false, -1});
}

Project Document::rig_project() const {
  Project p = project_ ? *project_ : Project{};
  p.mesh_path = mesh_path_.toStdString();
  p.up = up_;
  p.handles.clear();
  p.skeleton = skeleton_ ? *skeleton_ : Skeleton{};
  p.pseudo_delta = pseudo_.delta;
  p.bone_delta.clear();
  for (const auto& [name, d] : pseudo_.bone_delta) {
    const int j = skeleton_ ? skeleton_->find(name) : -1;
    if (j >= 0 && skeleton_->bone_of_joint(j) >= 0) p.bone_delta[name] = d;
  }
  p.pseudo_offsets = pseudo_.offsets;
  if (p.weights && (!skeleton_ || !stale_weights_reason(p, mesh_).empty())) p.weights.reset();
  add_edited_weights(p);  // painted / tool-edited weights of this skeleton (document_weights.cpp)
  return p;
}

// ---- raw writers (undo commands only) --------------------------------------------------------------------

void Document::apply_handle_targets(const HandleTargets& targets) {
  bool keys_changed = targets.size() != targets_.size();
  if (!keys_changed) {
    for (auto a = targets.cbegin(), b = targets_.cbegin(); a != targets.cend(); ++a, ++b)
      if (a->first != b->first) {
        keys_changed = true;
        break;
      }
  }
  const int joint = only_changed_joint(targets_, targets, [](const Vec3& x, const Vec3& y) { return x == y; });
  targets_.clear();
  for (const auto& [j, p] : targets)
    if (j >= 0 && j < joint_count() && p.allFinite()) targets_.emplace(j, p);
  ++pose_data_generation_;
  solve_pose();
  Q_EMIT changed(
      {DocumentChange::Pose | (keys_changed ? DocumentChange::Handles : 0u), last_stats_.surface_changed, joint});
}

void Document::apply_skeleton(const std::optional<Skeleton>& skeleton, const QString& source_path,
                              const HandleTargets& targets, const RotationTargets& rotations) {
  skeleton_ = skeleton;
  ++skeleton_generation_;
  skeleton_path_ = source_path;
  targets_.clear();
  for (const auto& [j, p] : targets)
    if (j >= 0 && j < joint_count()) targets_.emplace(j, p);
  rotations_.clear();
  for (const auto& [j, q] : rotations)
    if (j >= 0 && j < joint_count()) rotations_.emplace(j, q);
  ++pose_data_generation_;
  selected_ = -1;  // joint indices of another skeleton mean other joints
  reset_rig();
  solve_pose();
  Q_EMIT changed({DocumentChange::Skeleton | DocumentChange::Handles | DocumentChange::Pose, true, -1});
  Q_EMIT selectionChanged(selected_);
}

void Document::apply_up_axis(UpAxis up) {
  up_ = up;
  Q_EMIT changed({DocumentChange::UpAxis, false, -1});
}

void Document::set_refine_surface(bool on) {
  if (on == refine_surface_) return;
  undo_->push(new ChangeRefineSurface(this, on));
}

void Document::apply_refine_surface(bool on) {
  refine_surface_ = on;
  rig_->set_surface_refinement(on ? refine_iterations_ : 0);
  solve_current(!clip_.tracks.empty());  // the pose as it is, its surface refined or skinned
  Q_EMIT changed({DocumentChange::RefineSurface | DocumentChange::Pose, true, -1});
}

void Document::reset_rig() {
  posed_vertices_ = mesh_.V;
  posed_joints_ = skeleton_ ? skeleton_->positions() : Points(0, 3);
  rig_->set_surface_refinement(refine_surface_ ? refine_iterations_ : 0);
  rig_->reset(mesh_, skeleton_ ? &*skeleton_ : nullptr);
}

void Document::solve_pose() {
  if (posed_joints_.rows() != joint_count()) posed_joints_.resize(joint_count(), 3);
  if (posed_vertices_.rows() != mesh_.vertex_count()) posed_vertices_ = mesh_.V;
  rig_->set_interactive(current_drag_ != 0);  // warm start only inside a drag
  rig_->set_rotations(clip_.tracks.empty() ? rotations_ : posing_rotations());
  last_stats_ = rig_->solve(clip_.tracks.empty() ? targets_ : posing_targets(), posed_joints_, posed_vertices_);
  // No NaN reaches the screen: a pose that overflowed (huge targets) is reset to rest for that part.
  if (!posed_joints_.allFinite()) posed_joints_ = skeleton_ ? skeleton_->positions() : Points(0, 3);
  if (last_stats_.surface_changed && !posed_vertices_.allFinite()) posed_vertices_ = mesh_.V;
  check_view_range();
}

}  // namespace zoo::ui
