#include "zoo/ui/viewport_tools.h"

#include <cmath>

#include "zoo/mesh_raycast.h"
#include "zoo/rig.h"
#include "zoo/symmetry.h"
#include "zoo/ui/document.h"
#include "zoo/ui/scene_queries.h"
#include "zoo/ui/viewport.h"

namespace zoo::ui {
namespace {

Eigen::Vector2d px(const QPointF& p) { return {p.x(), p.y()}; }

/// A drag constraint anchored at `anchor` under the document's axis, from the press at `p`.
DragConstraint constraint(const Viewport& v, const Vec3& anchor, const QPointF& p) {
  return DragConstraint(anchor, v.document()->axis(), v.camera(), v.width(), v.height(), px(p));
}

bool plain_left(const ToolEvent& e) { return e.button == Qt::LeftButton && !e.shift(); }

// Mirror editing: a child of a centre joint clicked on a part across the symmetry plane (the head or the back
// seen from the side: the ray's way through the volume crosses the plane) is a centre joint, on the plane
// where the ray crosses it. The middle of that way lies off the plane wherever the ray leaves through the top
// or the snout rather than the far side (rays off the view's centre are oblique), and would make a .L/.R pair.
std::optional<Vec3> on_midline(const Document& doc, const Ray& ray) {
  const SymmetryPlane* plane = doc.x_mirror() ? doc.symmetry_plane() : nullptr;
  const int parent = doc.selected_joint();
  if (!plane || !doc.has_skeleton() || parent < 0 || parent >= doc.joint_count() ||
      has_side_suffix(doc.skeleton().joint(parent).name))
    return std::nullopt;
  const MeshRayCaster* caster = doc.rest_caster();
  if (!caster || !(ray.direction.norm() > 0)) return std::nullopt;
  const Vec3 d = ray.direction.normalized();
  const std::vector<RayHit> hits = caster->all_hits(ray.origin, d);
  // The first way through the volume, as volume_midpoint takes it.
  for (size_t i = 0; i < hits.size(); ++i) {
    if (!hits[i].entry) continue;
    for (size_t k = i + 1; k < hits.size(); ++k) {
      if (hits[k].entry) continue;
      const double s0 = plane->signed_distance(ray.origin + hits[i].t * d);
      const double s1 = plane->signed_distance(ray.origin + hits[k].t * d);
      if (!(s0 * s1 < 0)) return std::nullopt;
      return ray.origin + (hits[i].t + (hits[k].t - hits[i].t) * s0 / (s0 - s1)) * d;
    }
    break;
  }
  return std::nullopt;
}

}  // namespace

// ---- camera ----------------------------------------------------------------------------------------------

bool CameraTool::press(const ToolEvent& e) {
  press_pos_ = last_pos_ = e.pos;
  if (plain_left(e)) {
    mode_ = Mode::PendingClick;
    press_joint_ = view_->joint_at(e.pos);
    return true;
  }
  if (e.button == Qt::MiddleButton || (e.button == Qt::LeftButton && e.shift())) {
    mode_ = Mode::Pan;
    view_->setCursor(Qt::SizeAllCursor);
    return true;
  }
  return false;
}

void CameraTool::move(const ToolEvent& e) {
  OrbitCamera& cam = view_->camera();
  switch (mode_) {
    case Mode::PendingClick:
      if ((e.pos - press_pos_).manhattanLength() <= 4) break;
      mode_ = Mode::Orbit;
      cam.orbit(e.pos.x() - press_pos_.x(), e.pos.y() - press_pos_.y());
      view_->update();
      break;
    case Mode::Orbit:
      cam.orbit(e.pos.x() - last_pos_.x(), e.pos.y() - last_pos_.y());
      view_->update();
      break;
    case Mode::Pan:
      cam.pan(e.pos.x() - last_pos_.x(), e.pos.y() - last_pos_.y(), view_->height());
      view_->update();
      break;
  }
  last_pos_ = e.pos;
}

void CameraTool::release(const ToolEvent&) {
  if (mode_ == Mode::PendingClick) view_->document()->set_selected_joint(press_joint_);
  view_->unsetCursor();
}

bool CameraTool::wheel(double steps) {
  if (steps == 0) return false;
  view_->camera().zoom(steps);
  view_->update();
  return true;
}

// ---- pose drag -------------------------------------------------------------------------------------------

bool PoseDragTool::press(const ToolEvent& e) {
  Document* doc = view_->document();
  if (!plain_left(e) || doc->mouse_mode() != MouseMode::Point) return false;
  const int j = view_->joint_at(e.pos);
  if (j < 0) return false;
  doc->set_selected_joint(j);
  joint_ = j;
  press_pos_ = last_pos_ = e.pos;
  key_ = 0;  // the gesture starts once the mouse moved: a click only selects
  return true;
}

void PoseDragTool::move(const ToolEvent& e) {
  last_pos_ = e.pos;
  Document* doc = view_->document();
  if (joint_ < 0) return;
  if (key_ == 0) {
    if ((e.pos - press_pos_).manhattanLength() <= 3) return;
    const QString name = QString::fromStdString(doc->skeleton().joint(joint_).name);
    key_ = doc->begin_pose_gesture(joint_, QObject::tr("Move control point '%1'").arg(name));
    drag_.emplace(constraint(*view_, doc->posed_joints().row(joint_).transpose(), press_pos_));
    view_->drag_started();
    view_->setCursor(Qt::ClosedHandCursor);
  }
  if (auto t = drag_->target(view_->camera(), view_->width(), view_->height(), px(e.pos)))
    doc->drag_handle(key_, joint_, *t);
}

void PoseDragTool::reanchor() {
  Document* doc = view_->document();
  if (joint_ < 0 || key_ == 0 || joint_ >= doc->posed_joints().rows()) return;
  drag_.emplace(constraint(*view_, doc->posed_joints().row(joint_).transpose(), last_pos_));
}

void PoseDragTool::release(const ToolEvent&) {
  finish(true);
  view_->unsetCursor();
}

bool PoseDragTool::cancel() {
  if (joint_ < 0 || key_ == 0) {
    joint_ = -1;
    return false;
  }
  finish(false);  // the gesture is undone: back to where the drag started, no step left
  view_->unsetCursor();
  return true;
}

void PoseDragTool::finish(bool keep) {
  if (joint_ < 0) return;
  const bool moved = key_ != 0;
  if (moved) view_->document()->end_pose_gesture(keep);
  joint_ = -1;
  drag_.reset();
  key_ = 0;
  if (moved) view_->drag_ended();
}

// ---- rotate ----------------------------------------------------------------------------------------------

std::optional<RotateGizmo> RotateTool::gizmo() const {
  const Document* doc = view_->document();
  const int j = joint_ >= 0 ? joint_ : doc->selected_joint();
  if (doc->mouse_mode() != MouseMode::Rotate || doc->edit_mode() || !doc->can_rotate(j)) return std::nullopt;
  return RotateGizmo::make(doc->posed_joints().row(j).transpose(), view_->camera(), view_->width(), view_->height());
}

void RotateTool::hover(const QPointF& p) {
  std::optional<Axis> h;
  if (auto g = gizmo()) h = g->ring_at(view_->camera(), view_->width(), view_->height(), p);
  if (h != hovered_) {
    hovered_ = h;
    view_->update();
  }
}

bool RotateTool::begin(int joint, Axis ring) {
  Document* doc = view_->document();
  QString why;
  if (!doc->can_rotate(joint, &why)) {
    Q_EMIT doc->message(why);
    return false;
  }
  joint_ = joint;
  active_ = ring;
  start_ = doc->current_rotation(joint);
  key_ = doc->begin_pose_gesture(
      joint, QObject::tr("Rotate '%1'").arg(QString::fromStdString(doc->skeleton().joint(joint).name)));
  view_->drag_started();
  view_->update();
  return true;
}

void RotateTool::apply_angle(double radians) {
  const auto g = gizmo();
  if (!g || joint_ < 0 || !active_ || !std::isfinite(radians)) return;
  const Eigen::Quaterniond delta(Eigen::AngleAxisd(radians, g->axis_vector(*active_)));
  view_->document()->rotate_joint(key_, joint_, delta * start_);
}

bool RotateTool::press(const ToolEvent& e) {
  Document* doc = view_->document();
  if (!plain_left(e) || doc->mouse_mode() != MouseMode::Rotate || doc->edit_mode()) return false;
  if (typing_) {  // a click confirms a typed rotation, as Enter does
    finish(true);
    return true;
  }
  if (auto g = gizmo())
    if (auto ring = g->ring_at(view_->camera(), view_->width(), view_->height(), e.pos)) {
      press_pos_ = e.pos;
      return begin(doc->selected_joint(), *ring);
    }
  const int j = view_->joint_at(e.pos);
  if (j < 0) return false;  // the camera orbits
  doc->set_selected_joint(j);
  QString why;
  if (!doc->can_rotate(j, &why)) Q_EMIT doc->message(why);
  view_->update();
  return true;
}

void RotateTool::move(const ToolEvent& e) {
  if (joint_ < 0 || typing_) return;
  const auto g = gizmo();
  if (!g || !active_) return;
  apply_angle(g->drag_angle(*active_, view_->camera(), view_->width(), view_->height(), press_pos_, e.pos));
}

bool RotateTool::cancel() {
  if (joint_ < 0) return false;
  finish(false);
  return true;
}

void RotateTool::abandon() {
  joint_ = -1;
  key_ = 0;
  active_.reset();
  typing_ = false;
  typed_.clear();
}

void RotateTool::finish(bool keep) {
  if (joint_ < 0) return;
  view_->document()->end_pose_gesture(keep);
  abandon();
  view_->drag_ended();
  view_->update();
}

bool RotateTool::key(int k, const QString& text) {
  Document* doc = view_->document();
  if (doc->mouse_mode() != MouseMode::Rotate || doc->edit_mode()) return false;
  const bool digit =
      text.size() == 1 && (text[0].isDigit() || text[0] == QLatin1Char('.') || text[0] == QLatin1Char('-'));
  if (!typing_) {
    if (!digit || joint_ >= 0) return false;
    if (!begin(doc->selected_joint(), doc->axis())) return true;  // it said why
    typing_ = true;
    typed_.clear();
  }
  if (k == Qt::Key_Return || k == Qt::Key_Enter) {
    finish(true);
    return true;
  }
  if (k == Qt::Key_Escape) {
    finish(false);
    return true;
  }
  if (k == Qt::Key_Backspace) {
    typed_.chop(1);
  } else if (text == QLatin1String("-")) {
    typed_ = typed_.startsWith(QLatin1Char('-')) ? typed_.mid(1) : QLatin1Char('-') + typed_;  // toggles the sign
  } else if (digit) {
    if (text == QLatin1String(".") && typed_.contains(QLatin1Char('.'))) return true;
    if (typed_.size() < 12) typed_ += text;
  } else {
    return false;  // other keys (X / Y / Z: the axis) go on to their actions
  }
  update_typed();
  return true;
}

void RotateTool::axis_changed() {
  if (!typing_) return;
  active_ = view_->document()->axis();
  update_typed();
}

void RotateTool::update_typed() {
  bool ok = false;
  const double degrees = typed_.toDouble(&ok);
  apply_angle(ok ? degrees * M_PI / 180.0 : 0.0);
  Document* doc = view_->document();
  const QString axis = *active_ == Axis::None ? QObject::tr("the view axis") : to_string(*active_);
  Q_EMIT doc->message(QObject::tr("Rotate '%1' about %2: %3°   (X / Y / Z: axis, Enter: apply, Esc: cancel)")
                          .arg(QString::fromStdString(doc->skeleton().joint(joint_).name), axis,
                               typed_.isEmpty() ? QStringLiteral("0") : typed_));
  view_->update();
}

// ---- joint edit ------------------------------------------------------------------------------------------

// ---- add joint ---------------------------------------------------------------------------------------------

bool JointAddTool::press(const ToolEvent& e) {
  Document* doc = view_->document();
  if (!doc->edit_mode() || e.button != Qt::LeftButton || !doc->has_mesh() || e.shift()) return false;
  const bool ctrl = e.modifiers & Qt::ControlModifier;
  const bool bare = !doc->has_skeleton() || doc->skeleton().empty();
  if (!ctrl && !bare) return false;  // a plain click selects / drags (the other tools)
  std::optional<Vec3> p = view_->scene().volume_midpoint(view_->camera(), view_->width(), view_->height(), e.pos);
  if (p && !bare)
    if (const std::optional<Vec3> m =
            on_midline(*doc, view_->camera().ray(e.pos.x(), e.pos.y(), view_->width(), view_->height())))
      p = m;
  if (!p && !bare && doc->selected_joint() >= 0) {
    // Off the mesh: in the view plane through the selected joint.
    const Ray r = view_->camera().ray(e.pos.x(), e.pos.y(), view_->width(), view_->height());
    const Vec3 anchor = doc->skeleton().joint(doc->selected_joint()).position;
    const Vec3 n =
        view_->camera().ray(view_->width() / 2.0, view_->height() / 2.0, view_->width(), view_->height()).direction;
    const double dn = r.direction.dot(n);
    if (std::abs(dn) > 1e-9) p = r.origin + ((anchor - r.origin).dot(n) / dn) * r.direction;
  }
  if (!p) {
    Q_EMIT doc->message(bare ? QObject::tr("Click on the mesh to place the root joint.")
                             : QObject::tr("Ctrl+click on the mesh to add a joint there."));
    return true;
  }
  doc->add_joint_at(*p);
  view_->update();
  return true;
}

// ---- joint edit --------------------------------------------------------------------------------------------

bool JointEditTool::press(const ToolEvent& e) {
  Document* doc = view_->document();
  if (!plain_left(e) || !doc->edit_mode()) return false;
  const int j = view_->joint_at(e.pos);
  if (j < 0) return false;
  doc->set_selected_joint(j);
  joint_ = j;
  start_ = doc->skeleton().joint(j).position;
  drag_.emplace(constraint(*view_, doc->posed_joints().row(j).transpose(), e.pos));
  key_ = doc->begin_drag();
  view_->setCursor(Qt::ClosedHandCursor);
  return true;
}

void JointEditTool::move(const ToolEvent& e) {
  if (!drag_) return;
  Document* doc = view_->document();
  std::optional<Vec3> t = drag_->target(view_->camera(), view_->width(), view_->height(), px(e.pos));
  // Snap applies to the free drag only (an axis constraint wins) and not while Shift is held.
  if (doc->snap_to_volume() && !e.shift() && doc->axis() == Axis::None)
    if (auto s = view_->scene().volume_midpoint(view_->camera(), view_->width(), view_->height(), e.pos)) t = s;
  if (t && joint_ < doc->joint_count()) doc->move_joint(key_, joint_, *t);
  view_->update();
}

bool JointEditTool::finish(bool cancel) {
  if (joint_ < 0) return false;
  Document* doc = view_->document();
  if (cancel && joint_ < doc->joint_count()) doc->move_joint(key_, joint_, start_);  // the step becomes a no-op
  joint_ = -1;
  drag_.reset();
  doc->end_drag();  // the rig is rebuilt now (skeletonDragFinished)
  key_ = 0;
  view_->unsetCursor();
  view_->drag_ended();
  return true;
}

void JointEditTool::abandon() {  // the drag's document is gone: nothing to push
  joint_ = -1;
  drag_.reset();
}

// ---- pseudo-vertex edit ----------------------------------------------------------------------------------

bool PseudoVertexTool::press(const ToolEvent& e) {
  Document* doc = view_->document();
  if (!plain_left(e) || !doc->edit_mode() || !doc->display().show_pseudo_mesh) return false;
  if (view_->joint_at(e.pos) >= 0) return false;
  const int v = view_->pseudo_vertex_at(e.pos);
  const Rig* rig = view_->scene().rig();
  if (v < 0 || !rig) return false;
  vertex_ = v;
  auto it = doc->pseudo_edits().offsets.find(v);
  start_ = it != doc->pseudo_edits().offsets.end() ? it->second : Vec3::Zero();
  drag_.emplace(constraint(*view_, rig->posed_pseudo().row(v).transpose(), e.pos));
  key_ = doc->begin_drag();
  view_->setCursor(Qt::ClosedHandCursor);
  return true;
}

void PseudoVertexTool::move(const ToolEvent& e) {
  if (!drag_) return;
  if (auto t = drag_->target(view_->camera(), view_->width(), view_->height(), px(e.pos)))
    view_->document()->drag_pseudo_vertex(key_, vertex_, start_ + (*t - drag_->anchor()));
  view_->update();
}

bool PseudoVertexTool::finish(bool cancel) {
  if (vertex_ < 0) return false;
  Document* doc = view_->document();
  if (cancel) doc->drag_pseudo_vertex(key_, vertex_, start_);
  vertex_ = -1;
  drag_.reset();
  doc->end_drag();
  key_ = 0;
  view_->unsetCursor();
  view_->drag_ended();
  return true;
}

void PseudoVertexTool::abandon() {
  vertex_ = -1;
  drag_.reset();
}

}  // namespace zoo::ui
