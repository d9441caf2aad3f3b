#include "zoo/ui/viewport.h"

#include <algorithm>

#include "zoo/mesh_raycast.h"
#include "zoo/ui/rig_pose_engine.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QWheelEvent>
#include <QtDebug>
#include <algorithm>
#include <cmath>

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

namespace {

// Colours are linear RGB (the lit shaders gamma-encode); background colours are sRGB.
const Eigen::Vector3f kClay(0.52f, 0.49f, 0.44f);
const Eigen::Vector3f kClayTransparent(0.70f, 0.74f, 0.80f);
const Eigen::Vector3f kBone(0.30f, 0.36f, 0.46f);
const Eigen::Vector3f kBoneSelected(0.95f, 0.62f, 0.16f);
const Eigen::Vector3f kJoint(0.36f, 0.62f, 1.00f);
const Eigen::Vector3f kHandle(1.00f, 0.32f, 0.04f);
const Eigen::Vector3f kSelected(1.00f, 0.86f, 0.22f);
const float kJointPx = 10.f, kHandlePx = 14.f, kSelectedPx = 16.f, kHoverExtraPx = 3.f;

Eigen::Matrix4f to_float(const Eigen::Matrix4d& m) { return m.cast<float>(); }

void set_matrix(QOpenGLShaderProgram& prog, QOpenGLFunctions_3_3_Core* gl, const char* name,
                const Eigen::Matrix4f& m) {
  gl->glUniformMatrix4fv(prog.uniformLocation(name), 1, GL_FALSE, m.data());  // Eigen is column-major
}

double nice_spacing(double approx) {
  if (!(approx > 0) || !std::isfinite(approx)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(approx)));
  const double m = approx / p;
  return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
}

}  // namespace

Viewport::Viewport(Document* doc, QWidget* parent) : QOpenGLWidget(parent), doc_(doc) {
  init_resources();
  setFormat(editor_surface_format());
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(160, 120);
  clock_.start();
  camera_.set_up_axis(doc_->up_axis());

  connect(doc_, &Document::documentReset, this, &Viewport::on_reset);
  connect(doc_, &Document::meshChanged, this, &Viewport::on_mesh_changed);
  connect(doc_, &Document::poseChanged, this, &Viewport::on_pose_changed);
  auto skeleton_dirty = [this] {
    skeleton_dirty_ = true;
    update();
  };
  connect(doc_, &Document::skeletonChanged, this, skeleton_dirty);
  connect(doc_, &Document::handlesChanged, this, skeleton_dirty);
  connect(doc_, &Document::selectionChanged, this, skeleton_dirty);
  connect(doc_, &Document::displayChanged, this, [this] { update(); });
  connect(doc_, &Document::mouseModeChanged, this, [this](MouseMode) {
    unsetCursor();
    update();
  });
  connect(doc_, &Document::axisChanged, this, [this](Axis a) {
    if (drag_joint_ >= 0 && drag_joint_ < doc_->posed_joints().rows()) {
      // Re-anchor the drag in progress where the point is now, under the new constraint.
      drag_.emplace(doc_->posed_joints().row(drag_joint_).transpose(), a, camera_, width(), height(),
                    Eigen::Vector2d(last_pos_.x(), last_pos_.y()));
    }
    update();
  });
  connect(doc_, &Document::upAxisChanged, this, [this] {
    camera_.set_up_axis(doc_->up_axis());
    ground_dirty_ = true;
    frame_all(true);
  });
  if (doc_->has_mesh() || doc_->has_skeleton()) frame_all(true);
}

Viewport::~Viewport() {
  if (context()) {
    makeCurrent();
    cleanup_gl();
    doneCurrent();
  }
}

// ---- document observers ----------------------------------------------------------------------------------

void Viewport::on_reset() {
  cancel_drag();
  edit_joint_ = edit_vertex_ = -1;  // the drag's document is gone: nothing to push
  edit_drag_.reset();
  caster_.reset();
  gesture_ = Gesture::None;
  hovered_joint_ = -1;
  camera_.set_up_axis(doc_->up_axis());
  topology_dirty_ = positions_dirty_ = skeleton_dirty_ = ground_dirty_ = true;
  frame_all(true);
}

void Viewport::on_mesh_changed() {
  caster_.reset();
  topology_dirty_ = positions_dirty_ = ground_dirty_ = true;
  update();
}

void Viewport::on_pose_changed(bool surface_changed) {
  skeleton_dirty_ = true;
  if (surface_changed) positions_dirty_ = true;
  update();
}

Vec3 Viewport::scene_center(double* radius) const {
  Eigen::RowVector3d lo = Eigen::RowVector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::RowVector3d hi = -lo;
  bool any = false;
  const Points& V = doc_->posed_vertices();
  if (V.rows() > 0) {
    lo = lo.cwiseMin(V.colwise().minCoeff());
    hi = hi.cwiseMax(V.colwise().maxCoeff());
    any = true;
  }
  const Points& J = doc_->posed_joints();
  if (J.rows() > 0) {
    lo = lo.cwiseMin(J.colwise().minCoeff());
    hi = hi.cwiseMax(J.colwise().maxCoeff());
    any = true;
  }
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

int Viewport::joint_at(const QPointF& p) const {
  if (!doc_->display().show_skeleton) return -1;
  return pick_joint(doc_->posed_joints(), camera_, width(), height(), Eigen::Vector2d(p.x(), p.y()));
}

// ---- keys ------------------------------------------------------------------------------------------------

bool Viewport::handle_key(int key, Qt::KeyboardModifiers modifiers) {
  if (modifiers & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier)) return false;
  switch (key) {
    case Qt::Key_B: doc_->toggle_surface(); return true;
    case Qt::Key_T: doc_->toggle_transparent(); return true;
    case Qt::Key_C: doc_->add_handle(doc_->selected_joint()); return true;
    case Qt::Key_E: doc_->extrude_joint(doc_->selected_joint()); return true;
    case Qt::Key_Delete: doc_->delete_joint(doc_->selected_joint()); return true;
    case Qt::Key_R: doc_->remove_handle(doc_->selected_joint()); return true;
    case Qt::Key_M: doc_->toggle_mouse_mode(); return true;
    case Qt::Key_X: doc_->toggle_axis(Axis::X); return true;
    case Qt::Key_Y: doc_->toggle_axis(Axis::Y); return true;
    case Qt::Key_Z: doc_->toggle_axis(Axis::Z); return true;
    case Qt::Key_F: frame_all(false); return true;
    case Qt::Key_W: doc_->toggle_wireframe(); return true;
    case Qt::Key_K: doc_->toggle_skeleton(); return true;
    case Qt::Key_G: doc_->toggle_grid(); return true;
    case Qt::Key_H: doc_->toggle_heat_map(); return true;
    case Qt::Key_P: doc_->toggle_pseudo_mesh(); return true;
    case Qt::Key_Tab: doc_->toggle_edit_mode(); return true;
    case Qt::Key_Escape:
      if (dragging_edit())
        finish_edit_drag(true);
      else if (drag_joint_ >= 0)
        cancel_drag();
      else
        doc_->set_selected_joint(-1);
      return true;
    default: return false;
  }
}

void Viewport::keyPressEvent(QKeyEvent* e) {
  if (!e->isAutoRepeat() && handle_key(e->key(), e->modifiers())) {
    e->accept();
    return;
  }
  QOpenGLWidget::keyPressEvent(e);
}

// ---- mouse -----------------------------------------------------------------------------------------------

void Viewport::mousePressEvent(QMouseEvent* e) {
  setFocus(Qt::MouseFocusReason);
  if (gesture_ != Gesture::None) return;  // a second button during a gesture is ignored
  press_pos_ = last_pos_ = e->position();
  press_button_ = e->button();
  const bool shift = e->modifiers() & Qt::ShiftModifier;
  if (e->button() == Qt::LeftButton && !shift) {
    press_joint_ = joint_at(press_pos_);
    const int press_vertex = doc_->edit_mode() && press_joint_ < 0 && doc_->display().show_pseudo_mesh
                                 ? pseudo_vertex_at(press_pos_)
                                 : -1;
    if (doc_->edit_mode() && (press_joint_ >= 0 || press_vertex >= 0)) {
      // Edit mode: the joint's rest position (or the pseudo vertex) follows the cursor; one undo step.
      const Eigen::Vector2d px(press_pos_.x(), press_pos_.y());
      if (press_joint_ >= 0) {
        doc_->set_selected_joint(press_joint_);
        edit_joint_ = press_joint_;
        edit_start_ = doc_->skeleton().joint(edit_joint_).position;
        edit_drag_.emplace(doc_->posed_joints().row(edit_joint_).transpose(), doc_->axis(), camera_, width(),
                           height(), px);
      } else {
        const Rig* rig = current_rig();
        edit_vertex_ = press_vertex;
        auto it = doc_->pseudo_edits().offsets.find(press_vertex);
        edit_start_ = it != doc_->pseudo_edits().offsets.end() ? it->second : Vec3::Zero();
        edit_drag_.emplace(rig->posed_pseudo().row(press_vertex).transpose(), doc_->axis(), camera_, width(),
                           height(), px);
      }
      drag_key_ = doc_->begin_drag();
      gesture_ = Gesture::DragEdit;
      setCursor(Qt::ClosedHandCursor);
    } else if (doc_->mouse_mode() == MouseMode::Point && press_joint_ >= 0 && doc_->is_handle(press_joint_)) {
      doc_->set_selected_joint(press_joint_);
      drag_joint_ = press_joint_;
      drag_.emplace(doc_->posed_joints().row(drag_joint_).transpose(), doc_->axis(), camera_, width(), height(),
                    Eigen::Vector2d(press_pos_.x(), press_pos_.y()));
      drag_key_ = doc_->begin_drag();
      gesture_ = Gesture::DragPoint;
      frame_dt_ema_ms_ = 0;
      setCursor(Qt::ClosedHandCursor);
    } else {
      gesture_ = Gesture::PendingClick;
    }
  } else if (e->button() == Qt::MiddleButton || (e->button() == Qt::LeftButton && shift)) {
    gesture_ = Gesture::Pan;
    setCursor(Qt::SizeAllCursor);
  }
  e->accept();
}

void Viewport::mouseMoveEvent(QMouseEvent* e) {
  const QPointF pos = e->position();
  const QPointF d = pos - last_pos_;
  switch (gesture_) {
    case Gesture::None: {
      const int j = joint_at(pos);
      if (j != hovered_joint_) {
        hovered_joint_ = j;
        skeleton_dirty_ = true;
        update();
        Q_EMIT hoveredJointChanged(j);
      }
      if (j >= 0 && (doc_->edit_mode() || (doc_->mouse_mode() == MouseMode::Point && doc_->is_handle(j))))
        setCursor(Qt::OpenHandCursor);  // this joint can be dragged (edit mode: any joint)
      else if (j >= 0)
        setCursor(Qt::PointingHandCursor);
      else
        unsetCursor();
      break;
    }
    case Gesture::PendingClick:
      if ((pos - press_pos_).manhattanLength() > 4) {
        gesture_ = Gesture::Orbit;
        camera_.orbit(pos.x() - press_pos_.x(), pos.y() - press_pos_.y());
        update();
      }
      break;
    case Gesture::Orbit:
      camera_.orbit(d.x(), d.y());
      update();
      break;
    case Gesture::Pan:
      camera_.pan(d.x(), d.y(), height());
      update();
      break;
    case Gesture::DragEdit: edit_drag_to(pos, e->modifiers() & Qt::ShiftModifier); break;
    case Gesture::DragPoint:
      if (drag_) {
        if (auto t = drag_->target(camera_, width(), height(), Eigen::Vector2d(pos.x(), pos.y())))
          doc_->drag_handle(drag_key_, drag_joint_, *t);
      }
      break;
  }
  last_pos_ = pos;
  e->accept();
}

void Viewport::mouseReleaseEvent(QMouseEvent* e) {
  if (e->button() != press_button_) return;
  switch (gesture_) {
    case Gesture::PendingClick: doc_->set_selected_joint(press_joint_); break;
    case Gesture::DragPoint: finish_drag(); break;
    case Gesture::DragEdit: finish_edit_drag(false); break;
    default: break;
  }
  gesture_ = Gesture::None;
  press_button_ = Qt::NoButton;
  unsetCursor();
  e->accept();
}

void Viewport::finish_drag() {
  if (drag_joint_ < 0) return;
  doc_->end_drag();
  drag_joint_ = -1;
  drag_.reset();
  drag_key_ = 0;
  Q_EMIT dragFinished();
  update();
}

void Viewport::cancel_drag() {
  if (drag_joint_ < 0) return;
  // Back to where the drag started: the merged command becomes a no-op and the stack drops it.
  if (drag_ && drag_joint_ < doc_->joint_count() && doc_->is_handle(drag_joint_))
    doc_->drag_handle(drag_key_, drag_joint_, drag_->anchor());
  gesture_ = Gesture::None;
  finish_drag();
}

// ---- edit mode (issue 4, deliverables 5 and 6) ----

bool Viewport::focusNextPrevChild(bool next) {
  return false;  // Tab reaches keyPressEvent (edit mode); the focus stays in the viewport
}

std::optional<Vec3> Viewport::snap_point(const QPointF& px) const {
  if (!doc_->has_mesh()) return std::nullopt;
  if (!caster_) {
    try {
      caster_ = std::make_unique<MeshRayCaster>(doc_->mesh());
    } catch (const std::exception& e) {
      qWarning("zooworld: snap to volume unavailable: %s", e.what());
      return std::nullopt;
    }
  }
  const Ray r = camera_.ray(px.x(), px.y(), width(), height());
  return caster_->volume_midpoint(r.origin, r.direction);
}

int Viewport::pseudo_vertex_at(const QPointF& p) const {
  const Rig* rig = current_rig();
  if (!rig) return -1;
  return pick_joint(rig->posed_pseudo(), camera_, width(), height(), Eigen::Vector2d(p.x(), p.y()));
}

void Viewport::edit_drag_to(const QPointF& pos, bool shift) {
  if (!edit_drag_) return;
  const Eigen::Vector2d px(pos.x(), pos.y());
  std::optional<Vec3> t = edit_drag_->target(camera_, width(), height(), px);
  if (edit_joint_ >= 0) {
    // Snap applies to the free drag only (an axis constraint wins) and not while Shift is held.
    if (doc_->snap_to_volume() && !shift && doc_->axis() == Axis::None)
      if (auto s = snap_point(pos)) t = s;
    if (t && edit_joint_ < doc_->joint_count()) doc_->move_joint(drag_key_, edit_joint_, *t);
  } else if (edit_vertex_ >= 0 && t) {
    doc_->drag_pseudo_vertex(drag_key_, edit_vertex_, edit_start_ + (*t - edit_drag_->anchor()));
  }
  update();
}

void Viewport::finish_edit_drag(bool cancel) {
  if (!dragging_edit()) return;
  if (cancel) {  // back to where it started (the merged command becomes a no-op)
    if (edit_joint_ >= 0 && edit_joint_ < doc_->joint_count())
      doc_->move_joint(drag_key_, edit_joint_, edit_start_);
    else if (edit_vertex_ >= 0)
      doc_->drag_pseudo_vertex(drag_key_, edit_vertex_, edit_start_);
    gesture_ = Gesture::None;
  }
  edit_joint_ = edit_vertex_ = -1;
  edit_drag_.reset();
  doc_->end_drag();  // the rig is rebuilt now (skeletonDragFinished)
  drag_key_ = 0;
  Q_EMIT dragFinished();
  update();
}

void Viewport::wheelEvent(QWheelEvent* e) {
  const double steps = e->angleDelta().y() / 120.0;
  if (steps != 0) {
    camera_.zoom(steps);
    update();
  }
  e->accept();
}

void Viewport::leaveEvent(QEvent* e) {
  if (hovered_joint_ >= 0 && gesture_ == Gesture::None) {
    hovered_joint_ = -1;
    skeleton_dirty_ = true;
    update();
    Q_EMIT hoveredJointChanged(-1);
  }
  QOpenGLWidget::leaveEvent(e);
}

// ---- OpenGL ----------------------------------------------------------------------------------------------

void Viewport::initializeGL() {
  gl_ready_ = false;
  if (!initializeOpenGLFunctions()) {
    const QSurfaceFormat f = context()->format();
    gl_info_ = tr("OpenGL 3.3 core profile is not available (got %1.%2)").arg(f.majorVersion()).arg(f.minorVersion());
    qWarning("zooworld: %s", qPrintable(gl_info_));
    return;
  }
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &Viewport::on_context_destroyed,
          Qt::UniqueConnection);
  gl_info_ = QStringLiteral("OpenGL %1, %2")
                 .arg(reinterpret_cast<const char*>(glGetString(GL_VERSION)),
                      reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
  samples_queried_ = false;
  if (!build_programs()) return;

  surface_vao_.create();
  bones_vao_.create();
  joints_vao_.create();
  ground_vao_.create();
  lines_vao_.create();
  pseudo_vao_.create();
  empty_vao_.create();
  heat_rig_ = pseudo_rig_ = nullptr;
  heat_bone_ = -2;
  for (QOpenGLBuffer* b : {&surface_pos_, &surface_nrm_, &surface_idx_, &bones_vbo_, &joints_vbo_, &ground_vbo_,
                           &lines_vbo_, &surface_wgt_, &pseudo_vbo_}) {
    b->create();
    b->setUsagePattern(QOpenGLBuffer::DynamicDraw);
  }
  surface_idx_.setUsagePattern(QOpenGLBuffer::StaticDraw);
  surface_vertex_capacity_ = -1;
  topology_dirty_ = positions_dirty_ = skeleton_dirty_ = ground_dirty_ = true;

  // Fixed attribute layouts.
  {
    QOpenGLVertexArrayObject::Binder bind(&bones_vao_);
    bones_vbo_.bind();
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 10 * sizeof(float), reinterpret_cast<void*>(0));
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 10 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, 10 * sizeof(float), reinterpret_cast<void*>(6 * sizeof(float)));
  }
  {
    QOpenGLVertexArrayObject::Binder bind(&joints_vao_);
    joints_vbo_.bind();
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 8 * sizeof(float), reinterpret_cast<void*>(0));
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 8 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, 8 * sizeof(float), reinterpret_cast<void*>(7 * sizeof(float)));
  }
  {
    QOpenGLVertexArrayObject::Binder bind(&pseudo_vao_);
    pseudo_vbo_.bind();
    pseudo_vbo_.allocate(7 * sizeof(float));
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 7 * sizeof(float), reinterpret_cast<void*>(0));
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 7 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    pseudo_vbo_.release();
  }
  {
    QOpenGLVertexArrayObject::Binder bind(&lines_vao_);
    lines_vbo_.bind();
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 7 * sizeof(float), reinterpret_cast<void*>(0));
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 7 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  }
  {
    QOpenGLVertexArrayObject::Binder bind(&ground_vao_);
    ground_vbo_.bind();
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), reinterpret_cast<void*>(0));
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  gl_ready_ = true;
}

bool Viewport::build_programs() {
  auto make = [this](const char* name) -> std::unique_ptr<QOpenGLShaderProgram> {
    auto p = std::make_unique<QOpenGLShaderProgram>();
    const QString base = QStringLiteral(":/shaders/") + name;
    if (!p->addShaderFromSourceFile(QOpenGLShader::Vertex, base + ".vert") ||
        !p->addShaderFromSourceFile(QOpenGLShader::Fragment, base + ".frag") || !p->link()) {
      gl_info_ = tr("shader '%1' failed: %2").arg(name, p->log());
      qWarning("zooworld: %s", qPrintable(gl_info_));
      return nullptr;
    }
    return p;
  };
  surface_prog_ = make("surface");
  flat_prog_ = make("flat");
  joint_prog_ = make("joint");
  ground_prog_ = make("ground");
  background_prog_ = make("background");
  return surface_prog_ && flat_prog_ && joint_prog_ && ground_prog_ && background_prog_;
}

void Viewport::on_context_destroyed() {
  makeCurrent();
  cleanup_gl();
  doneCurrent();
}

void Viewport::cleanup_gl() {
  if (!surface_vao_.isCreated() && !surface_prog_) return;
  for (QOpenGLVertexArrayObject* v :
       {&surface_vao_, &bones_vao_, &joints_vao_, &ground_vao_, &lines_vao_, &pseudo_vao_, &empty_vao_})
    v->destroy();
  for (QOpenGLBuffer* b : {&surface_pos_, &surface_nrm_, &surface_idx_, &bones_vbo_, &joints_vbo_, &ground_vbo_,
                           &lines_vbo_, &surface_wgt_, &pseudo_vbo_})
    b->destroy();
  surface_prog_.reset();
  flat_prog_.reset();
  joint_prog_.reset();
  ground_prog_.reset();
  background_prog_.reset();
  gl_ready_ = false;
}

void Viewport::resizeGL(int, int) {}

void Viewport::upload_surface_topology() {
  const Mesh& m = doc_->mesh();
  surface_cpu_.set_topology(m.F, m.vertex_count());
  surface_index_count_ = 3 * m.face_count();
  QOpenGLVertexArrayObject::Binder bind(&surface_vao_);
  surface_idx_.bind();  // the element buffer binding is VAO state
  surface_idx_.allocate(surface_cpu_.indices().data(), static_cast<int>(surface_cpu_.indices().size() * sizeof(unsigned)));
  const int bytes = 3 * m.vertex_count() * static_cast<int>(sizeof(float));
  surface_pos_.bind();
  surface_pos_.allocate(std::max(bytes, 12));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  surface_nrm_.bind();
  surface_nrm_.allocate(std::max(bytes, 12));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glDisableVertexAttribArray(2);
  surface_wgt_.bind();
  surface_wgt_.allocate(std::max(m.vertex_count() * static_cast<int>(sizeof(float)), 4));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, 0, nullptr);
  heat_bone_ = -2;  // re-upload the weights into the new buffer
  surface_vertex_capacity_ = m.vertex_count();
  topology_dirty_ = false;
  positions_dirty_ = true;
}

void Viewport::upload_surface_positions() {
  const Points& V = doc_->posed_vertices();
  positions_dirty_ = false;
  if (V.rows() != surface_vertex_capacity_ || V.rows() == 0) return;
  QElapsedTimer t;
  t.start();
  surface_cpu_.update(V, camera_.world_up());
  stats_.prepare_ms = static_cast<double>(t.nsecsElapsed()) * 1e-6;
  const int bytes = 3 * static_cast<int>(V.rows()) * static_cast<int>(sizeof(float));
  surface_pos_.bind();
  surface_pos_.write(0, surface_cpu_.positions().data(), bytes);  // glBufferSubData
  surface_nrm_.bind();
  surface_nrm_.write(0, surface_cpu_.normals().data(), bytes);
  surface_nrm_.release();
  stats_.upload_ms = static_cast<double>(t.nsecsElapsed()) * 1e-6;
  ++stats_.surface_uploads;
}

void Viewport::rebuild_skeleton_geometry() {
  skeleton_dirty_ = false;
  bones_data_.clear();
  joints_data_.clear();
  bones_vertex_count_ = joints_count_ = 0;
  const Points& J = doc_->posed_joints();
  if (doc_->has_skeleton() && J.rows() == doc_->joint_count()) {
    const Skeleton& s = doc_->skeleton();
    const int sel = doc_->selected_joint();
    const double max_r = 0.03 * camera_.scene_radius();
    auto push = [this](const Eigen::Vector3f& p, const Eigen::Vector3f& n, const Eigen::Vector3f& c) {
      bones_data_.insert(bones_data_.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z(), c.x(), c.y(), c.z(), 1.f});
    };
    for (const Bone& b : s.bones()) {
      const Vec3 h = J.row(b.parent_joint).transpose(), t = J.row(b.child_joint).transpose();
      const Vec3 d = t - h;
      const double L = d.norm();
      if (!(L > 1e-12)) continue;
      const Vec3 a = d / L;
      const Vec3 e1 = a.cross(std::abs(a.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).normalized();
      const Vec3 e2 = a.cross(e1);
      const double r = std::min(0.1 * L, max_r);
      const Vec3 m = h + 0.2 * L * a;
      const Vec3 q[4] = {m + r * e1, m + r * e2, m - r * e1, m - r * e2};
      const Vec3 centre = h + 0.5 * d;
      const Eigen::Vector3f col = (b.child_joint == sel) ? kBoneSelected : kBone;
      auto tri = [&](Vec3 p0, Vec3 p1, Vec3 p2) {
        Vec3 n = (p1 - p0).cross(p2 - p0);
        if (n.dot(p0 - centre) < 0) {  // outward winding, so back faces can be culled
          std::swap(p1, p2);
          n = -n;
        }
        const Eigen::Vector3f nf = n.normalized().cast<float>();
        push(p0.cast<float>(), nf, col);
        push(p1.cast<float>(), nf, col);
        push(p2.cast<float>(), nf, col);
      };
      for (int i = 0; i < 4; ++i) {
        tri(h, q[(i + 1) % 4], q[i]);
        tri(t, q[i], q[(i + 1) % 4]);
      }
    }
    bones_vertex_count_ = static_cast<int>(bones_data_.size() / 10);

    // Joints: plain, handles, the selection last so it is drawn over its neighbours.
    auto joint = [this, &J](int j, const Eigen::Vector3f& c, float size) {
      joints_data_.insert(joints_data_.end(), {float(J(j, 0)), float(J(j, 1)), float(J(j, 2)), c.x(), c.y(), c.z(), 1.f,
                                               size + (j == hovered_joint_ ? kHoverExtraPx : 0.f)});
    };
    for (int j = 0; j < J.rows(); ++j)
      if (j != sel && !doc_->is_handle(j)) joint(j, kJoint, kJointPx);
    for (int j = 0; j < J.rows(); ++j)
      if (j != sel && doc_->is_handle(j)) joint(j, kHandle, kHandlePx);
    if (sel >= 0 && sel < J.rows())
      joint(sel, doc_->is_handle(sel) ? Eigen::Vector3f(1.0f, 0.62f, 0.10f) : kSelected, kSelectedPx);
    joints_count_ = static_cast<int>(joints_data_.size() / 8);
  }
  bones_vbo_.bind();
  if (!bones_data_.empty()) bones_vbo_.allocate(bones_data_.data(), static_cast<int>(bones_data_.size() * sizeof(float)));
  joints_vbo_.bind();
  if (!joints_data_.empty())
    joints_vbo_.allocate(joints_data_.data(), static_cast<int>(joints_data_.size() * sizeof(float)));
  joints_vbo_.release();
}

void Viewport::rebuild_ground() {
  ground_dirty_ = false;
  const Mesh& m = doc_->mesh();
  const bool z_up = doc_->up_axis() == UpAxis::Z;
  const int up = z_up ? 2 : 1, u = 0, v = z_up ? 1 : 2;
  Eigen::RowVector3d lo(-1, -1, -1), hi(1, 1, 1);
  if (m.vertex_count() > 0) {
    lo = m.V.colwise().minCoeff();
    hi = m.V.colwise().maxCoeff();
  } else if (doc_->posed_joints().rows() > 0) {
    lo = doc_->posed_joints().colwise().minCoeff();
    hi = doc_->posed_joints().colwise().maxCoeff();
  }
  const double diag = std::max((hi - lo).norm(), 1e-6);
  ground_level_ = lo(up) - 1e-4 * diag;
  ground_center_ = Eigen::Vector2f(float(0.5 * (lo(u) + hi(u))), float(0.5 * (lo(v) + hi(v))));
  shadow_radius_ = Eigen::Vector2f(float(std::max(0.5 * (hi(u) - lo(u)), 0.05 * diag)) * 1.2f,
                                   float(std::max(0.5 * (hi(v) - lo(v)), 0.05 * diag)) * 1.2f);
  ground_extent_ = float(1.6 * diag);
  ground_spacing_ = float(nice_spacing(diag / 12.0));
  const float E = ground_extent_;
  const float cu = ground_center_.x(), cv = ground_center_.y(), g = float(ground_level_);
  float corners[4][3];
  const float uv[4][2] = {{cu - E, cv - E}, {cu + E, cv - E}, {cu - E, cv + E}, {cu + E, cv + E}};
  for (int k = 0; k < 4; ++k) {
    corners[k][u] = uv[k][0];
    corners[k][v] = uv[k][1];
    corners[k][up] = g;
  }
  ground_vbo_.bind();
  ground_vbo_.allocate(corners, sizeof(corners));
  ground_vbo_.release();
}

void Viewport::draw_background() {
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  background_prog_->bind();
  background_prog_->setUniformValue("uTop", QVector3D(0.235f, 0.255f, 0.29f));
  background_prog_->setUniformValue("uBottom", QVector3D(0.115f, 0.122f, 0.135f));
  QOpenGLVertexArrayObject::Binder bind(&empty_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthMask(GL_TRUE);
  glEnable(GL_DEPTH_TEST);
}

void Viewport::draw_ground(const Eigen::Matrix4f& V, const Eigen::Matrix4f& P) {
  ground_prog_->bind();
  set_matrix(*ground_prog_, this, "uView", V);
  set_matrix(*ground_prog_, this, "uProjection", P);
  ground_prog_->setUniformValue("uUpZ", doc_->up_axis() == UpAxis::Z ? 1 : 0);
  ground_prog_->setUniformValue("uSpacing", ground_spacing_);
  ground_prog_->setUniformValue("uCenter", QVector2D(ground_center_.x(), ground_center_.y()));
  ground_prog_->setUniformValue("uExtent", ground_extent_);
  ground_prog_->setUniformValue("uShadowRadius", QVector2D(shadow_radius_.x(), shadow_radius_.y()));
  const bool surface = doc_->display().show_surface && doc_->has_mesh();
  ground_prog_->setUniformValue("uShadow", surface ? (doc_->display().transparent ? 0.4f : 1.0f) : 0.0f);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);  // alpha stays 1
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  QOpenGLVertexArrayObject::Binder bind(&ground_vao_);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

void Viewport::draw_surface(const Eigen::Matrix4f& V, const Eigen::Matrix4f& P, bool transparent) {
  if (surface_index_count_ == 0) return;
  surface_prog_->bind();
  set_matrix(*surface_prog_, this, "uView", V);
  set_matrix(*surface_prog_, this, "uProjection", P);
  const Eigen::Vector3f up = (V.block<3, 3>(0, 0) * camera_.world_up().cast<float>()).normalized();
  surface_prog_->setUniformValue("uUpView", QVector3D(up.x(), up.y(), up.z()));
  surface_prog_->setUniformValue("uLit", 1.0f);
  context()->functions()->glVertexAttrib4f(2, 1.f, 1.f, 1.f, 1.f);  // no colour array on the mesh: white
  const bool heat = doc_->display().heat_map;
  surface_prog_->setUniformValue("uHeat", heat ? 1.0f : 0.0f);
  QOpenGLVertexArrayObject::Binder bind(&surface_vao_);
  if (!transparent) {
    surface_prog_->setUniformValue("uColor", heat ? QVector4D(1.f, 1.f, 1.f, 1.f)
                                                  : QVector4D(kClay.x(), kClay.y(), kClay.z(), 1.f));
    surface_prog_->setUniformValue("uSpecular", 0.18f);
    if (doc_->display().wireframe) {
      glEnable(GL_POLYGON_OFFSET_FILL);
      glPolygonOffset(1.f, 1.f);
    }
    glDisable(GL_CULL_FACE);
    glDrawElements(GL_TRIANGLES, surface_index_count_, GL_UNSIGNED_INT, nullptr);
    glDisable(GL_POLYGON_OFFSET_FILL);
    return;
  }
  // See-through: back faces, then front faces, blended, without depth writes (what is inside stays visible).
  surface_prog_->setUniformValue("uColor", heat ? QVector4D(1.f, 1.f, 1.f, 0.35f)
                                                : QVector4D(kClayTransparent.x(), kClayTransparent.y(), kClayTransparent.z(), 0.22f));
  surface_prog_->setUniformValue("uSpecular", 0.35f);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);  // alpha stays 1
  glDepthMask(GL_FALSE);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT);
  glDrawElements(GL_TRIANGLES, surface_index_count_, GL_UNSIGNED_INT, nullptr);
  glCullFace(GL_BACK);
  glDrawElements(GL_TRIANGLES, surface_index_count_, GL_UNSIGNED_INT, nullptr);
  glDisable(GL_CULL_FACE);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

void Viewport::draw_wireframe(const Eigen::Matrix4f& V, const Eigen::Matrix4f& P) {
  if (surface_index_count_ == 0) return;
  surface_prog_->bind();
  set_matrix(*surface_prog_, this, "uView", V);
  set_matrix(*surface_prog_, this, "uProjection", P);
  surface_prog_->setUniformValue("uLit", 0.0f);
  surface_prog_->setUniformValue("uHeat", 0.0f);
  const bool transparent = doc_->display().transparent;
  surface_prog_->setUniformValue("uColor", transparent ? QVector4D(0.55f, 0.65f, 0.8f, 0.25f)
                                                       : QVector4D(0.05f, 0.06f, 0.08f, 0.45f));
  context()->functions()->glVertexAttrib4f(2, 1.f, 1.f, 1.f, 1.f);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);  // alpha stays 1
  glDepthMask(GL_FALSE);
  glDepthFunc(GL_LEQUAL);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  QOpenGLVertexArrayObject::Binder bind(&surface_vao_);
  glDrawElements(GL_TRIANGLES, surface_index_count_, GL_UNSIGNED_INT, nullptr);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

void Viewport::draw_skeleton(const Eigen::Matrix4f& V, const Eigen::Matrix4f& P, bool hidden_pass) {
  const float alpha = hidden_pass ? 0.55f : 1.0f;
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);  // alpha stays 1
  glDepthFunc(hidden_pass ? GL_GREATER : GL_LEQUAL);
  glDepthMask(hidden_pass ? GL_FALSE : GL_TRUE);
  if (bones_vertex_count_ > 0) {
    surface_prog_->bind();
    set_matrix(*surface_prog_, this, "uView", V);
    set_matrix(*surface_prog_, this, "uProjection", P);
    const Eigen::Vector3f up = (V.block<3, 3>(0, 0) * camera_.world_up().cast<float>()).normalized();
    surface_prog_->setUniformValue("uUpView", QVector3D(up.x(), up.y(), up.z()));
    surface_prog_->setUniformValue("uLit", 1.0f);
    surface_prog_->setUniformValue("uColor", QVector4D(1.f, 1.f, 1.f, alpha));
    surface_prog_->setUniformValue("uSpecular", 0.25f);
    surface_prog_->setUniformValue("uHeat", 0.0f);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    QOpenGLVertexArrayObject::Binder bind(&bones_vao_);
    glDrawArrays(GL_TRIANGLES, 0, bones_vertex_count_);
    glDisable(GL_CULL_FACE);
  }
  if (joints_count_ > 0) {
    joint_prog_->bind();
    set_matrix(*joint_prog_, this, "uView", V);
    set_matrix(*joint_prog_, this, "uProjection", P);
    joint_prog_->setUniformValue("uPixelRatio", float(devicePixelRatioF()));
    joint_prog_->setUniformValue("uAlpha", alpha);
    // World size of a pixel at unit depth: the sprite's depth is pulled towards the camera by its own
    // radius, so bones meeting at the joint do not cut into its disc.
    joint_prog_->setUniformValue("uWorldPerPixel",
                                 float(2.0 * std::tan(0.5 * camera_.fov_y_degrees() * M_PI / 180.0) / std::max(1, height())));
    glEnable(GL_PROGRAM_POINT_SIZE);
    QOpenGLVertexArrayObject::Binder bind(&joints_vao_);
    glDrawArrays(GL_POINTS, 0, joints_count_);
  }
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

void Viewport::draw_axis_guide(const Eigen::Matrix4f& V, const Eigen::Matrix4f& P) {
  const Axis a = doc_->axis();
  const int j = drag_joint_ >= 0 ? drag_joint_ : doc_->selected_joint();
  if (a == Axis::None || j < 0 || j >= doc_->posed_joints().rows() || !doc_->is_handle(j)) return;
  const Vec3 p = doc_->posed_joints().row(j).transpose();
  const Vec3 dir = a == Axis::X ? Vec3::UnitX() : a == Axis::Y ? Vec3::UnitY() : Vec3::UnitZ();
  const Eigen::Vector3f c = a == Axis::X ? Eigen::Vector3f(0.95f, 0.3f, 0.3f)
                            : a == Axis::Y ? Eigen::Vector3f(0.45f, 0.85f, 0.35f)
                                           : Eigen::Vector3f(0.35f, 0.55f, 1.0f);
  const double L = 1.5 * camera_.scene_radius();
  const Vec3 p0 = p - L * dir, p1 = p + L * dir;
  lines_data_ = {float(p0.x()), float(p0.y()), float(p0.z()), c.x(), c.y(), c.z(), 0.9f,
                 float(p1.x()), float(p1.y()), float(p1.z()), c.x(), c.y(), c.z(), 0.9f};
  lines_vbo_.bind();
  lines_vbo_.allocate(lines_data_.data(), static_cast<int>(lines_data_.size() * sizeof(float)));
  lines_vbo_.release();
  flat_prog_->bind();
  set_matrix(*flat_prog_, this, "uView", V);
  set_matrix(*flat_prog_, this, "uProjection", P);
  flat_prog_->setUniformValue("uAlpha", 1.0f);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);  // alpha stays 1
  QOpenGLVertexArrayObject::Binder bind(&lines_vao_);
  glDrawArrays(GL_LINES, 0, 2);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
}

const Rig* Viewport::current_rig() const {
  const auto* e = dynamic_cast<const RigPoseEngine*>(&doc_->pose_engine());
  const Rig* rig = e ? e->rig() : nullptr;
  if (!rig || rig->surface().vertex_count() != doc_->mesh().vertex_count() ||
      rig->skeleton().joint_count() != doc_->joint_count())
    return nullptr;
  return rig;
}

void Viewport::upload_heat_weights() {
  const Rig* rig = current_rig();
  const int bone = doc_->heat_bone();
  if (rig == heat_rig_ && bone == heat_bone_) return;
  heat_rig_ = rig;
  heat_bone_ = bone;
  const int n = surface_vertex_capacity_;
  if (n <= 0) return;
  heat_data_.assign(static_cast<size_t>(n), 0.f);
  if (rig && bone >= 0) {
    const SkinWeights& w = rig->weights();
    if (w.vertex_count() == n)
      for (int v = 0; v < n; ++v)
        for (int k = 0; k < w.influences; ++k)
          if (w.bone(v, k) == bone) heat_data_[static_cast<size_t>(v)] += static_cast<float>(w.weight(v, k));
  }
  surface_wgt_.bind();
  surface_wgt_.write(0, heat_data_.data(), n * static_cast<int>(sizeof(float)));
  surface_wgt_.release();
}

void Viewport::draw_pseudo_mesh(const Eigen::Matrix4f& V, const Eigen::Matrix4f& P) {
  const Rig* rig = current_rig();
  if (!rig) return;
  if (rig != pseudo_rig_) {  // unique edges, once per rig
    pseudo_rig_ = rig;
    pseudo_edges_.clear();
    const Triangles& F = rig->pseudo_mesh().mesh.F;
    for (int f = 0; f < F.rows(); ++f)
      for (int c = 0; c < 3; ++c) {
        int a = F(f, c), b = F(f, (c + 1) % 3);
        if (a > b) std::swap(a, b);
        pseudo_edges_.emplace_back(a, b);
      }
    std::sort(pseudo_edges_.begin(), pseudo_edges_.end());
    pseudo_edges_.erase(std::unique(pseudo_edges_.begin(), pseudo_edges_.end()), pseudo_edges_.end());
  }
  const Points& X = rig->posed_pseudo();
  const int joints = doc_->joint_count();
  pseudo_data_.resize(pseudo_edges_.size() * 14);
  float* out = pseudo_data_.data();
  for (const auto& [a, b] : pseudo_edges_) {
    for (const int v : {a, b}) {
      const bool centre = v < joints;  // joint centre vertices (the handles' candidates) in orange
      *out++ = float(X(v, 0));
      *out++ = float(X(v, 1));
      *out++ = float(X(v, 2));
      *out++ = centre ? 1.0f : 0.35f;
      *out++ = centre ? 0.55f : 0.85f;
      *out++ = centre ? 0.12f : 1.0f;
      *out++ = 0.85f;
    }
  }
  pseudo_vbo_.bind();
  pseudo_vbo_.allocate(pseudo_data_.data(), static_cast<int>(pseudo_data_.size() * sizeof(float)));
  pseudo_vbo_.release();
  flat_prog_->bind();
  set_matrix(*flat_prog_, this, "uView", V);
  set_matrix(*flat_prog_, this, "uProjection", P);
  flat_prog_->setUniformValue("uAlpha", 1.0f);
  glDisable(GL_DEPTH_TEST);  // the pseudo mesh lies inside the surface: drawn over it
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);  // alpha stays 1
  QOpenGLVertexArrayObject::Binder bind(&pseudo_vao_);
  glDrawArrays(GL_LINES, 0, static_cast<int>(2 * pseudo_edges_.size()));
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
}

void Viewport::paintGL() {
  QElapsedTimer t;
  t.start();
  if (!gl_ready_) {
    glClearColor(0.15f, 0.15f, 0.17f, 1.f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    return;
  }
  if (!samples_queried_) {  // the widget's framebuffer is bound only here
    GLint samples = 0;
    glGetIntegerv(GL_SAMPLES, &samples);
    gl_info_ += QStringLiteral(", %1× MSAA").arg(samples);
    samples_queried_ = true;
  }
  if (!camera_framed_) frame_all(true);
  if (topology_dirty_) upload_surface_topology();
  if (positions_dirty_) upload_surface_positions();
  if (skeleton_dirty_) rebuild_skeleton_geometry();
  if (ground_dirty_) rebuild_ground();
  if (doc_->display().heat_map) upload_heat_weights();

  glClearColor(0.f, 0.f, 0.f, 1.f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  draw_background();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_MULTISAMPLE);

  const double aspect = double(std::max(1, width())) / std::max(1, height());
  const Eigen::Matrix4f V = to_float(camera_.view()), P = to_float(camera_.projection(aspect));
  const DisplaySettings& d = doc_->display();
  const bool surface = d.show_surface && doc_->has_mesh();
  const bool skeleton = d.show_skeleton && doc_->has_skeleton();

  if (surface && !d.transparent) draw_surface(V, P, false);
  if (d.show_grid) draw_ground(V, P);
  if (surface && d.transparent) {
    if (skeleton) draw_skeleton(V, P, false);  // inside first, then the see-through skin over it
    draw_surface(V, P, true);
  }
  if (surface && d.wireframe) draw_wireframe(V, P);
  if (skeleton && !(surface && d.transparent)) {
    draw_skeleton(V, P, false);
    if (surface && d.skeleton_in_front) draw_skeleton(V, P, true);
  }
  if (d.show_pseudo_mesh) draw_pseudo_mesh(V, P);
  draw_axis_guide(V, P);

  stats_.draw_ms = static_cast<double>(t.nsecsElapsed()) * 1e-6;
  ++stats_.frames;
  const qint64 now = clock_.nsecsElapsed();
  if (last_frame_ns_ > 0 && drag_joint_ >= 0) {
    const double dt = static_cast<double>(now - last_frame_ns_) * 1e-6;
    frame_dt_ema_ms_ = frame_dt_ema_ms_ > 0 ? 0.8 * frame_dt_ema_ms_ + 0.2 * dt : dt;
    stats_.fps = frame_dt_ema_ms_ > 0 ? 1000.0 / frame_dt_ema_ms_ : 0;
    Q_EMIT dragStats(doc_->last_pose_stats().solve_ms, stats_.fps);
  }
  last_frame_ns_ = now;
}

}  // namespace zoo::ui
