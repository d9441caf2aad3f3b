#pragma once
// The 3D view: OpenGL 3.3 core profile, shaders from resources/shaders (compiled into the library).
// It observes a Document (never another panel): the surface (lit, two-sided, optional wireframe overlay and
// transparency), the skeleton (bones as octahedra, joints as shaded discs, handles and the selection
// highlighted, parts hidden by the surface drawn faded on top), the ground grid with a contact shadow.
// Mouse: click selects the nearest joint within 8 px; left-drag orbits (camera mode) or moves the control
// point under the cursor (point mode); middle-drag / Shift+left-drag pans; wheel zooms. Keys: see
// key_bindings.h (the original's B C M R T X Y Z, plus F, W, K, G, Esc).
//
// Live updates: poseChanged → the joints (tiny) are re-uploaded, and when the surface changed, its float
// positions and normals are recomputed (SurfaceBuffers, parallel, allocation-free) and sent with
// glBufferSubData; frame_stats() says what that cost.
#include <QElapsedTimer>
#include <QOpenGLBuffer>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <QOpenGLWidget>
#include <QSurfaceFormat>
#include <memory>
#include <optional>

#include "zoo/ui/camera.h"
#include "zoo/ui/document.h"
#include "zoo/ui/picking.h"
#include "zoo/ui/surface_buffers.h"

namespace zoo {
class Rig;
class MeshRayCaster;
}

namespace zoo::ui {

/// Loads the library's compiled-in resources (shaders, icon). Idempotent; Viewport and MainWindow call it.
void init_resources();

/// The surface format the editor asks for: OpenGL 3.3 core, 24-bit depth, 4× MSAA. main() calls
/// QSurfaceFormat::setDefaultFormat(editor_surface_format()) before creating the QApplication.
QSurfaceFormat editor_surface_format();

/// What the live path costs (the status bar and the tests read it).
struct FrameStats {
  double upload_ms = 0;   ///< last surface upload: float conversion + normals + glBufferSubData
  double prepare_ms = 0;  ///< of which the CPU part (conversion + normals)
  double draw_ms = 0;     ///< CPU time of the last paintGL (submission; the GPU runs asynchronously)
  double fps = 0;         ///< frames per second over the recent frames of a drag
  long long frames = 0;   ///< frames drawn so far
  long long surface_uploads = 0;  ///< surface re-uploads so far (glBufferSubData of positions + normals)
};

class Viewport : public QOpenGLWidget, protected QOpenGLFunctions_3_3_Core {
  Q_OBJECT

 public:
  explicit Viewport(Document* doc, QWidget* parent = nullptr);
  ~Viewport() override;

  Document* document() const { return doc_; }
  OrbitCamera& camera() { return camera_; }
  const OrbitCamera& camera() const { return camera_; }
  /// F: frames the posed surface and skeleton (three-quarter view when `reset_angles`).
  void frame_all(bool reset_angles = false);

  /// Handles one of the editor's keys (key_bindings.h). Returns false if `key` is not one of them.
  bool handle_key(int key, Qt::KeyboardModifiers modifiers = Qt::NoModifier);

  /// Where joint `j` is drawn, in logical pixels (nullopt: no such joint or behind the camera).
  std::optional<QPointF> joint_screen_position(int j) const;
  /// Joint under pixel `p` (nearest within 8 px), -1 if none.
  int joint_at(const QPointF& p) const;

  // ---- skeleton edit mode / pseudo-mesh editing (issue 4, deliverables 5 and 6) ----
  // In edit mode (Document::edit_mode, Tab) a left drag on a joint moves its rest position: in the view
  // plane through the joint (or along the X / Y / Z axis), and with snap to volume on (and no axis, and Shift
  // not held) to the midpoint of the first entry and the next exit of the view ray through the rest surface
  // (zoo/mesh_raycast.h). A left drag on a pseudo-mesh vertex (P shown, no joint under the cursor) stores a
  // hand-edit offset: the vertex's on-screen displacement in the view plane, added to its rest position
  // (exact at the rest pose, which every skeleton edit returns to). Each drag is one undo step; Esc cancels.
  /// Where joint `j` would be placed for the cursor at `px` if snapped: nullopt when the ray misses the
  /// mesh (then the joint keeps its depth in the view plane).
  std::optional<Vec3> snap_point(const QPointF& px) const;
  /// The rig's pseudo vertex under pixel `p` (nearest within 8 px), -1 if none or no rig.
  int pseudo_vertex_at(const QPointF& p) const;
  bool dragging_edit() const { return edit_joint_ >= 0 || edit_vertex_ >= 0; }

  const FrameStats& frame_stats() const { return stats_; }
  bool dragging_point() const { return drag_joint_ >= 0; }
  /// True once initializeGL succeeded with OpenGL ≥ 3.3 core and every shader compiled.
  bool gl_ready() const { return gl_ready_; }
  /// "OpenGL 4.5 (Core Profile) Mesa …, llvmpipe" once initialised, or why it failed.
  const QString& gl_info() const { return gl_info_; }

  QSize sizeHint() const override { return {960, 640}; }

 Q_SIGNALS:
  /// During a point drag, after each frame: the status bar shows solve time and fps.
  void dragStats(double solve_ms, double fps);
  void dragFinished();
  /// The joint under the cursor changed (-1: none); for the status bar.
  void hoveredJointChanged(int joint);

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  /// Tab toggles the edit mode instead of moving the keyboard focus.
  bool focusNextPrevChild(bool next) override;
  void leaveEvent(QEvent* e) override;

 private Q_SLOTS:
  void on_context_destroyed();

 private:
  enum class Gesture { None, PendingClick, Orbit, Pan, DragPoint, DragEdit };

  void on_reset();
  void on_mesh_changed();
  void on_pose_changed(bool surface_changed);
  void cleanup_gl();
  bool build_programs();
  void upload_surface_topology();
  void upload_surface_positions();
  void rebuild_skeleton_geometry();
  void rebuild_ground();
  void draw_background();
  void draw_ground(const Eigen::Matrix4f& V, const Eigen::Matrix4f& P);
  void draw_surface(const Eigen::Matrix4f& V, const Eigen::Matrix4f& P, bool transparent);
  void draw_wireframe(const Eigen::Matrix4f& V, const Eigen::Matrix4f& P);
  void draw_skeleton(const Eigen::Matrix4f& V, const Eigen::Matrix4f& P, bool hidden_pass);
  void draw_axis_guide(const Eigen::Matrix4f& V, const Eigen::Matrix4f& P);
  void draw_pseudo_mesh(const Eigen::Matrix4f& V, const Eigen::Matrix4f& P);
  void upload_heat_weights();
  /// The rig the document poses with, if it fits the current mesh and skeleton; nullptr otherwise.
  const Rig* current_rig() const;
  void cancel_drag();
  void finish_drag();
  Vec3 scene_center(double* radius) const;

  Document* doc_;
  OrbitCamera camera_;
  bool camera_framed_ = false;

  // GL state
  bool gl_ready_ = false;
  bool samples_queried_ = false;
  QString gl_info_;
  std::unique_ptr<QOpenGLShaderProgram> surface_prog_, flat_prog_, joint_prog_, ground_prog_, background_prog_;
  QOpenGLVertexArrayObject surface_vao_, bones_vao_, joints_vao_, ground_vao_, lines_vao_, empty_vao_;
  QOpenGLBuffer surface_pos_{QOpenGLBuffer::VertexBuffer}, surface_nrm_{QOpenGLBuffer::VertexBuffer},
      surface_idx_{QOpenGLBuffer::IndexBuffer}, bones_vbo_{QOpenGLBuffer::VertexBuffer},
      joints_vbo_{QOpenGLBuffer::VertexBuffer}, ground_vbo_{QOpenGLBuffer::VertexBuffer},
      lines_vbo_{QOpenGLBuffer::VertexBuffer}, surface_wgt_{QOpenGLBuffer::VertexBuffer},
      pseudo_vbo_{QOpenGLBuffer::VertexBuffer};
  QOpenGLVertexArrayObject pseudo_vao_;
  int surface_index_count_ = 0;
  int surface_vertex_capacity_ = 0;
  int bones_vertex_count_ = 0;
  int joints_count_ = 0;
  int lines_vertex_count_ = 0;

  // CPU mirrors
  SurfaceBuffers surface_cpu_;
  bool topology_dirty_ = true, positions_dirty_ = true, skeleton_dirty_ = true, ground_dirty_ = true;
  std::vector<float> bones_data_, joints_data_, lines_data_;
  // heat map: the weights uploaded are those of (rig, bone); recomputed when either changes
  std::vector<float> heat_data_;
  const void* heat_rig_ = nullptr;
  int heat_bone_ = -2;
  // pseudo mesh wireframe: unique edges of the rig's pseudo mesh, (pos, colour) per line end
  std::vector<std::pair<int, int>> pseudo_edges_;
  const void* pseudo_rig_ = nullptr;
  std::vector<float> pseudo_data_;
  // ground parameters
  float ground_spacing_ = 0.1f, ground_extent_ = 1.f;
  Eigen::Vector2f ground_center_{0, 0}, shadow_radius_{1, 1};
  double ground_level_ = 0;

  // interaction
  Gesture gesture_ = Gesture::None;
  QPointF press_pos_, last_pos_;
  Qt::MouseButton press_button_ = Qt::NoButton;
  int press_joint_ = -1;
  int hovered_joint_ = -1;
  int drag_joint_ = -1;
  int drag_key_ = 0;
  std::optional<DragConstraint> drag_;
  // edit-mode drags (a joint's rest position or a pseudo vertex's offset)
  void edit_drag_to(const QPointF& pos, bool shift);
  void finish_edit_drag(bool cancel);
  int edit_joint_ = -1;
  int edit_vertex_ = -1;
  Vec3 edit_start_ = Vec3::Zero();         // joint: rest position at the press; vertex: its offset then
  std::optional<DragConstraint> edit_drag_;
  mutable std::unique_ptr<MeshRayCaster> caster_;  // of the rest mesh, built on the first snap

  // timing
  FrameStats stats_;
  QElapsedTimer clock_;
  qint64 last_frame_ns_ = 0;
  double frame_dt_ema_ms_ = 0;
};

}  // namespace zoo::ui
