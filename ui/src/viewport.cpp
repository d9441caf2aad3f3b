#include "zoo/ui/viewport.h"

#include <QPainter>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QOpenGLFunctions>
#include <QWheelEvent>
#include <QtDebug>
#include <algorithm>
#include <cmath>
#include <limits>

#include "zoo/rig.h"
#include "zoo/ui/camera_state.h"
#include "zoo/ui/key_bindings.h"
#include "zoo/ui/status_details.h"
#include "zoo/ui/view_range.h"
#include "zoo/ui/viewport_tools.h"
#include "zoo/ui/weight_paint_tool.h"

static void zoo_ui_init_resources_impl() { Q_INIT_RESOURCE(zooworld); }

namespace zoo::ui {

void init_resources() {
  static const bool done = (zoo_ui_init_resources_impl(), true);
  (void)done;
}

QSurfaceFormat editor_surface_format() {
  QSurfaceFormat f;
  f.setRenderableType(QSurfaceFormat::OpenGL);
  f.setVersion(3, 3);
  f.setProfile(QSurfaceFormat::CoreProfile);
  f.setDepthBufferSize(24);
  f.setStencilBufferSize(8);
  f.setSamples(4);
  return f;
}

Viewport::Viewport(Document* doc, QWidget* parent) : QOpenGLWidget(parent), doc_(doc), doc_alive_(doc), scene_(doc) {
  init_resources();
  setFormat(editor_surface_format());
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(160, 120);
  clock_.start();
  camera_.set_up_axis(doc_->up_axis());

  // The tools, highest priority first: edit-mode drags, then the pose drag, then the camera (which takes
  // whatever is left: click-select, orbit, pan).
  tools_.add(std::make_unique<WeightPaintTool>(this), 400);  // weight paint mode only (weight_paint_tool.h)
  tools_.add(std::make_unique<JointAddTool>(this), 350);
  tools_.add(std::make_unique<JointEditTool>(this), 300);
  tools_.add(std::make_unique<PseudoVertexTool>(this), 200);
  tools_.add(std::make_unique<RotateTool>(this), 150);
  tools_.add(std::make_unique<PoseDragTool>(this), 100);
  tools_.add(std::make_unique<CameraTool>(this), 0);

  connect(doc_, &Document::changed, this, [this](const DocumentChange& c) {
    if (c.has(DocumentChange::Reset)) on_reset();
    if (c.has(DocumentChange::Mesh)) {
      ++topology_key_;
      ++ground_key_;
    }
    if (c.any(DocumentChange::Skeleton | DocumentChange::Handles | DocumentChange::Pose)) ++skeleton_key_;
    if (c.has(DocumentChange::Pose) && c.surface) {
      ++surface_key_;
      tools_.find<WeightPaintTool>()->surface_changed();
    }
    if (c.has(DocumentChange::UpAxis) && camera_.up_axis() != doc_->up_axis()) {  // (a reset: on_reset set it)
      camera_.set_up_axis(doc_->up_axis());
      ++ground_key_;
      frame_all(true);
    }
    update();
  });
  connect(doc_, &Document::weightPaintModeChanged, this, [this](bool on) {
    if (!on) tools_.find<WeightPaintTool>()->clear_hover();
    if (!on) Q_EMIT brushStatus(QString());
    update();
  });
  connect(doc_, &Document::selectionChanged, this, [this] {
    ++skeleton_key_;
    update();
  });
  connect(doc_, &Document::displayChanged, this, [this] { update(); });
  connect(doc_, &Document::mouseModeChanged, this, [this](MouseMode) {
    unsetCursor();
    update();
  });
  connect(doc_, &Document::axisChanged, this, [this](Axis) {
    tools_.find<PoseDragTool>()->reanchor();    // the drag in progress goes on under the new constraint
    tools_.find<RotateTool>()->axis_changed();  // a typed rotation turns about the new axis
    update();
  });
  // The camera is saved with the project and restored when one is opened (camera_state.h).
  doc_->set_view_provider([this] { return nlohmann::json{{"camera", camera_to_json(camera_)}}; });
  if (doc_->has_mesh() || doc_->has_skeleton()) frame_all(true);
}

Viewport::~Viewport() {
  if (doc_alive_) doc_->set_view_provider({});
  if (context()) {
    // ~QOpenGLWidget destroys the context after this object's part is gone: its aboutToBeDestroyed must not call
    // on_context_destroyed then (a member of a destroyed Viewport; UBSan's vptr check).
    disconnect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &Viewport::on_context_destroyed);
    makeCurrent();
    renderer_.cleanup();
    doneCurrent();
  }
}

void Viewport::on_reset() {
  tools_.abandon();
  hovered_joint_ = -1;
  camera_.set_up_axis(doc_->up_axis());
  ++topology_key_;
  ++surface_key_;
  ++skeleton_key_;
  ++ground_key_;
  frame_all(true);
  const nlohmann::json& view = doc_->opened_view();
  if (view.is_object() && view.contains("camera") && camera_from_json(view["camera"], camera_)) update();
}

bool Viewport::dragging_edit() const {
  return tools_.find<JointEditTool>()->dragging() || tools_.find<PseudoVertexTool>()->dragging();
}

bool Viewport::dragging_point() const { return tools_.find<PoseDragTool>()->joint() >= 0; }

void Viewport::drag_ended() {
  Q_EMIT dragFinished();
  update();
}

// ---- scene -----------------------------------------------------------------------------------------------

Vec3 Viewport::scene_center(double* radius) const {
  Eigen::RowVector3d lo = Eigen::RowVector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::RowVector3d hi = -lo;
  bool any = false;
  // What the view can draw (zoo/ui/view_range.h): points beyond it are left out, the document says why.
  for (const Points* P : {&doc_->posed_vertices(), &doc_->posed_joints()}) any = grow_view_bounds(*P, lo, hi) || any;
  if (!any || !lo.allFinite() || !hi.allFinite()) {
    if (radius) *radius = 1.0;
    return Vec3::Zero();
  }
  if (radius) *radius = std::max(0.5 * (hi - lo).norm(), 1e-6);
  return (0.5 * (lo + hi)).transpose();
}

void Viewport::frame_all(bool reset_angles) {
  double r = 1;
  const Vec3 c = scene_center(&r);
  if (reset_angles)
    camera_.frame(c, r);
  else
    camera_.fit(c, r);
  camera_framed_ = true;
  update();
}

std::optional<QPointF> Viewport::joint_screen_position(int j) const {
  const Points& J = doc_->posed_joints();
  if (j < 0 || j >= J.rows()) return std::nullopt;
  Eigen::Vector2d px;
  if (!camera_.project(J.row(j).transpose(), width(), height(), &px)) return std::nullopt;
  return QPointF(px.x(), px.y());
}

int Viewport::joint_at(const QPointF& p) const { return scene_.joint_at(camera_, width(), height(), p); }

int Viewport::pseudo_vertex_at(const QPointF& p) const {
  return scene_.pseudo_vertex_at(camera_, width(), height(), p);
}

std::optional<Vec3> Viewport::snap_point(const QPointF& px) const {
  return scene_.volume_midpoint(camera_, width(), height(), px);
}

QString Viewport::empty_state_hint() const {
  // Why part of the scene is not drawn comes first (Document::view_warning).
  if (const QString& w = doc_->view_warning(); !w.isEmpty()) return w;
  if (!doc_->has_mesh()) return tr("Open a mesh or a project (Ctrl+O), or drop one on the window.");
  if (!doc_->has_skeleton() || doc_->skeleton().empty())
    return doc_->edit_mode()
               ? tr("Click on the mesh to place the root joint (midway into the body under the cursor).")
               : tr("No skeleton yet: Skeleton ▸ Automatic Skeleton (Ctrl+Shift+A), Skeleton ▸ New from Template, "
                    "File ▸ Import Skeleton (Ctrl+I), or Tab (edit mode) and click on the mesh to place the root "
                    "joint.");
  if (doc_->edit_mode() && doc_->skeleton().bone_count() == 0)
    return tr("Ctrl+click on the mesh adds a child of the selected joint there; E extrudes; Shift+X mirrors.");
  return {};
}

void Viewport::report_skeleton_fit(bool always) {
  set_status_details(this, QString());  // a report of an earlier skeleton no longer applies
  if (!doc_->has_skeleton() || !doc_->has_mesh()) return;
  if (!doc_->rest_caster()) {
    if (always) Q_EMIT doc_->message(tr("Check: this surface cannot be ray cast, so the inside test is unavailable"));
    return;
  }
  const SkeletonFit& f = doc_->skeleton_fit();
  if (!f.ok()) {
    // One short line; which joints and bones, in the status bar's tooltip.
    QStringList parts;
    if (!f.joints_outside.empty()) parts << tr("%1 joint(s)").arg(f.joints_outside.size());
    if (!f.bones_outside.empty()) parts << tr("%1 bone(s)").arg(f.bones_outside.size());
    Q_EMIT doc_->message(
        tr("Skeleton check: %1 outside the mesh — hover for which").arg(parts.join(QStringLiteral(", "))));
    set_status_details(this, details_lines(QString::fromStdString(f.summary(doc_->skeleton()))) + QLatin1Char('\n') +
                                 tr("Shown red in edit mode (Tab); the rig is built anyway"));
  } else if (always) {
    Q_EMIT doc_->message(
        tr("Skeleton check: all %1 joints and their bones lie inside the mesh").arg(doc_->joint_count()));
  }
  update();
}

std::vector<float> onion_line_data(const Skeleton& skeleton, const std::vector<Document::Ghost>& ghosts) {
  std::vector<float> out;
  int farthest = 1;
  for (const Document::Ghost& g : ghosts) farthest = std::max(farthest, std::abs(g.offset));
  for (const Document::Ghost& g : ghosts) {
    // Before: warm red; after: cool blue (Blender's onion colours); fainter farther from the current frame.
    const float r = g.offset < 0 ? 1.0f : 0.35f, gr = g.offset < 0 ? 0.42f : 0.75f, b = g.offset < 0 ? 0.32f : 1.0f;
    const float alpha = 0.85f - 0.55f * float(std::abs(g.offset) - 1) / float(std::max(1, farthest));
    const Points& J = *g.joints;
    for (int j = 0; j < skeleton.joint_count(); ++j) {
      const int p = skeleton.joint(j).parent;
      if (p < 0) continue;
      for (int k : {p, j}) out.insert(out.end(), {float(J(k, 0)), float(J(k, 1)), float(J(k, 2)), r, gr, b, alpha});
    }
  }
  return out;
}

SceneDescription Viewport::describe() {
  SceneDescription s;
  s.display = doc_->display();
  s.up = doc_->up_axis();
  const Mesh& m = doc_->mesh();
  if (doc_->has_mesh()) {
    s.faces = &m.F;
    s.vertex_count = m.vertex_count();
  }
  s.surface = &doc_->posed_vertices();
  s.topology_key = topology_key_;
  s.surface_key = surface_key_;
  if (doc_->has_skeleton()) s.skeleton = &doc_->skeleton();
  s.joints = &doc_->posed_joints();
  s.handles = &doc_->handle_targets();
  s.selected = doc_->selected_joint();
  s.hovered = hovered_joint_;
  // Edit mode: joints and bones outside the mesh are drawn red (Document::skeleton_fit).
  std::vector<char> oj, ob;
  if (doc_->edit_mode() && s.skeleton) {
    const SkeletonFit& f = doc_->skeleton_fit();
    oj.assign(static_cast<size_t>(s.skeleton->joint_count()), 0);
    ob.assign(static_cast<size_t>(s.skeleton->bone_count()), 0);
    for (int j : f.joints_outside) oj[static_cast<size_t>(j)] = 1;
    for (int b : f.bones_outside) ob[static_cast<size_t>(b)] = 1;
  }
  if (oj != outside_joints_ || ob != outside_bones_) {
    outside_joints_ = std::move(oj);
    outside_bones_ = std::move(ob);
    ++skeleton_key_;
  }
  s.outside_joints = &outside_joints_;
  s.outside_bones = &outside_bones_;
  s.skeleton_key = skeleton_key_;
  {
    Eigen::RowVector3d lo = Eigen::RowVector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    if (grow_view_bounds(m.V, lo, hi) || grow_view_bounds(doc_->posed_joints(), lo, hi)) {
      s.bounds_lo = lo;
      s.bounds_hi = hi;
    }
  }
  s.ground_key = ground_key_;
  if (s.display.heat_map) {
    s.heat = &scene_.bone_weights(doc_->heat_bone());
    s.heat_key = scene_.weights_key();
  }
  if (s.display.show_pseudo_mesh)
    if (const Rig* rig = scene_.rig()) {
      s.pseudo_edges = &scene_.pseudo_edges();
      s.pseudo_points = &rig->posed_pseudo();
      s.joint_count = doc_->joint_count();
    }
  const int dragged = tools_.find<PoseDragTool>()->joint();
  const int j = dragged >= 0 ? dragged : doc_->selected_joint();
  if (s.display.onion_skin && s.skeleton) {
    if (const std::uint64_t key = doc_->onion_key(); key != ghost_lines_key_) {
      ghost_lines_key_ = key;
      ghost_lines_ = onion_line_data(*s.skeleton, doc_->onion_ghosts());
      ++ghost_key_;
    }
    s.ghost_lines = &ghost_lines_;
    s.ghost_key = ghost_key_;
  }
  const RotateTool* rotate = tools_.find<RotateTool>();
  if (doc_->mouse_mode() != MouseMode::Rotate && doc_->axis() != Axis::None && j >= 0 &&
      j < doc_->posed_joints().rows() && doc_->is_handle(j))
    s.axis_guide.emplace(doc_->posed_joints().row(j).transpose(), doc_->axis());
  if (const WeightPaintTool* paint = tools_.find<WeightPaintTool>();
      doc_->weight_paint_mode() && !paint->circle_lines().empty())
    s.overlay_lines = &paint->circle_lines();  // the brush circle
  if (auto g = rotate->gizmo()) {
    std::optional<Axis> active = rotate->active_ring();
    if (!active && doc_->axis() != Axis::None) active = doc_->axis();  // the constraint's ring is the one in use
    gizmo_lines_ = g->line_data(active, rotate->hovered_ring());
    s.overlay_lines = &gizmo_lines_;
  }
  return s;
}

// ---- keys ------------------------------------------------------------------------------------------------

void Viewport::escape() {
  if (!tools_.cancel()) doc_->set_selected_joint(-1);
}

namespace {
/// Keys of the rotate tool's numeric entry: digits, '.', '-' (no modifier but the keypad's), and, while typing,
/// Backspace, Enter and Esc.
bool numeric_entry_key(const QKeyEvent* e, bool typing) {
  if (e->modifiers() & ~(Qt::KeypadModifier | Qt::ShiftModifier)) return false;
  const QString t = e->text();
  if (t.size() == 1 && (t[0].isDigit() || t[0] == QLatin1Char('.') || t[0] == QLatin1Char('-'))) return true;
  return typing && (e->key() == Qt::Key_Backspace || e->key() == Qt::Key_Return || e->key() == Qt::Key_Enter ||
                    e->key() == Qt::Key_Escape);
}
}  // namespace

bool Viewport::event(QEvent* e) {
  if (e->type() == QEvent::ShortcutOverride && doc_->mouse_mode() == MouseMode::Rotate) {
    auto* k = static_cast<QKeyEvent*>(e);
    const RotateTool* rotate = tools_.find<RotateTool>();
    if (numeric_entry_key(k, rotate->typing()) && (rotate->typing() || doc_->can_rotate(doc_->selected_joint()))) {
      e->accept();  // keyPressEvent gets it, not the window's shortcut for the same key ('.', ',' …)
      return true;
    }
  }
  return QOpenGLWidget::event(e);
}

void Viewport::keyPressEvent(QKeyEvent* e) {
  if (doc_->mouse_mode() == MouseMode::Rotate && numeric_entry_key(e, tools_.find<RotateTool>()->typing()) &&
      tools_.find<RotateTool>()->key(e->key(), e->text())) {
    e->accept();
    return;
  }
  // In a main window its QActions take these keys first; a viewport on its own runs them from the table.
  const QKeySequence key(e->keyCombination().toCombined() & ~int(Qt::KeypadModifier));
  if (const ActionSpec* a = e->isAutoRepeat() ? nullptr : viewport_action_for_key(key)) {
    a->run(*this);
    e->accept();
    return;
  }
  QOpenGLWidget::keyPressEvent(e);
}

bool Viewport::focusNextPrevChild(bool) {
  return false;  // Tab reaches keyPressEvent (edit mode); the focus stays in the viewport
}

// ---- mouse: to the tools ---------------------------------------------------------------------------------

ToolEvent Viewport::tool_event(const QMouseEvent* e) const { return {e->position(), e->button(), e->modifiers()}; }

void Viewport::mousePressEvent(QMouseEvent* e) {
  setFocus(Qt::MouseFocusReason);
  tools_.press(tool_event(e));
  e->accept();
}

void Viewport::mouseMoveEvent(QMouseEvent* e) {
  if (!tools_.move(tool_event(e))) {  // hover feedback while no gesture runs
    tools_.find<RotateTool>()->hover(e->position());
    tools_.find<WeightPaintTool>()->hover(e->position());
    const int j = joint_at(e->position());
    if (j != hovered_joint_) {
      hovered_joint_ = j;
      ++skeleton_key_;
      update();
      Q_EMIT hoveredJointChanged(j);
    }
    if (j >= 0 && (doc_->edit_mode() || (doc_->mouse_mode() == MouseMode::Point && doc_->is_handle(j))))
      setCursor(Qt::OpenHandCursor);  // this joint can be dragged (edit mode: any joint)
    else if (j >= 0)
      setCursor(Qt::PointingHandCursor);
    else
      unsetCursor();
  }
  e->accept();
}

void Viewport::mouseReleaseEvent(QMouseEvent* e) {
  tools_.release(tool_event(e));
  e->accept();
}

void Viewport::wheelEvent(QWheelEvent* e) {
  tools_.wheel(e->angleDelta().y() / 120.0);
  e->accept();
}

void Viewport::leaveEvent(QEvent* e) {
  if (!tools_.active()) tools_.find<WeightPaintTool>()->clear_hover();
  if (hovered_joint_ >= 0 && !tools_.active()) {
    hovered_joint_ = -1;
    ++skeleton_key_;
    update();
    Q_EMIT hoveredJointChanged(-1);
  }
  QOpenGLWidget::leaveEvent(e);
}

// ---- OpenGL ----------------------------------------------------------------------------------------------

void Viewport::initializeGL() {
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &Viewport::on_context_destroyed, Qt::UniqueConnection);
  samples_queried_ = false;
  gl_ready_ = renderer_.initialize(&gl_info_);
  if (!gl_ready_) {
    const QSurfaceFormat f = context()->format();
    gl_info_ += tr(" (context %1.%2)").arg(f.majorVersion()).arg(f.minorVersion());
    qWarning("zooworld: %s", qPrintable(gl_info_));
  }
}

void Viewport::on_context_destroyed() {
  makeCurrent();
  renderer_.cleanup();
  gl_ready_ = false;
  doneCurrent();
}

void Viewport::resizeGL(int, int) {}

void Viewport::paintGL() {
  QElapsedTimer t;
  t.start();
  if (!gl_ready_) {
    auto* f = context()->functions();
    f->glClearColor(0.15f, 0.15f, 0.17f, 1.f);
    f->glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    return;
  }
  if (!samples_queried_) {  // the widget's framebuffer is bound only here
    gl_info_ += QStringLiteral(", %1× MSAA").arg(renderer_.samples());
    samples_queried_ = true;
  }
  if (!camera_framed_) frame_all(true);
  renderer_.paint(describe(), camera_, width(), height(), float(devicePixelRatioF()), stats_);
  if (const QString hint = empty_state_hint(); !hint.isEmpty()) {
    // How to go on from an empty state, over the scene (QPainter after the GL calls of this frame, with the
    // state the renderer leaves reset: depth test and culling off, no program, no vertex array).
    auto* gl = context()->extraFunctions();
    gl->glDisable(GL_DEPTH_TEST);
    gl->glDisable(GL_CULL_FACE);
    gl->glUseProgram(0);
    gl->glBindVertexArray(0);
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    QFont f = painter.font();
    f.setPointSizeF(f.pointSizeF() * 1.1);
    painter.setFont(f);
    const QRect box(16, height() - 16 - 96, std::min(width() - 32, 640), 96);
    const QRect text = painter.boundingRect(box.adjusted(12, 8, -12, -8), Qt::TextWordWrap | Qt::AlignBottom, hint);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(20, 22, 26, 200));
    painter.drawRoundedRect(text.adjusted(-12, -8, 12, 8), 6, 6);
    painter.setPen(QColor(235, 235, 235));
    painter.drawText(text, Qt::TextWordWrap | Qt::AlignBottom, hint);
  }

  stats_.draw_ms = static_cast<double>(t.nsecsElapsed()) * 1e-6;
  ++stats_.frames;
  const qint64 now = clock_.nsecsElapsed();
  if (last_frame_ns_ > 0 && dragging_point()) {
    const double dt = static_cast<double>(now - last_frame_ns_) * 1e-6;
    frame_dt_ema_ms_ = frame_dt_ema_ms_ > 0 ? 0.8 * frame_dt_ema_ms_ + 0.2 * dt : dt;
    stats_.fps = frame_dt_ema_ms_ > 0 ? 1000.0 / frame_dt_ema_ms_ : 0;
    Q_EMIT dragStats(doc_->last_pose_stats().solve_ms, stats_.fps);
  }
  last_frame_ns_ = now;
}

}  // namespace zoo::ui
