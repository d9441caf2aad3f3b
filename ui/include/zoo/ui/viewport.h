#pragma once
// The 3D view: a QOpenGLWidget that observes a Document (never another panel) and puts three parts
// together:
//  - a ViewportRenderer (viewport_renderer.h) draws a SceneDescription: the surface (lit, two-sided,
//    optional wireframe overlay and transparency), the skeleton (bones as octahedra, joints as shaded discs,
//    handles and the selection highlighted, parts hidden by the surface drawn faded on top), the ground grid
//    with a contact shadow, the heat map, the pseudo mesh, the axis guide;
//  - a ToolManager (viewport_tool.h) gets the mouse: camera (orbit / pan / zoom / click-select), pose drag,
//    joint edit, pseudo-vertex edit;
//  - SceneQueries (scene_queries.h): picking, snap to volume and the caches keyed on the document's
//    generation counters.
// Keys come from the key table (key_bindings.h); inside a main window its QActions take them first.
//
// Live updates: a Pose change (Document::changed) → the joints (tiny) are re-uploaded, and when the surface changed,
// its float positions and normals are recomputed (SurfaceBuffers, parallel, allocation-free) and sent with
// glBufferSubData; frame_stats() says what that cost.
#include <QElapsedTimer>
#include <QOpenGLWidget>
#include <QPointer>
#include <QSurfaceFormat>
#include <cstdint>
#include <memory>
#include <optional>

#include "zoo/ui/camera.h"
#include "zoo/ui/document.h"
#include "zoo/ui/scene_queries.h"
#include "zoo/ui/viewport_renderer.h"
#include "zoo/ui/viewport_tool.h"

namespace zoo::ui {

/// Loads the library's compiled-in resources (shaders, icon). Idempotent; Viewport and MainWindow call it.
void init_resources();

/// The surface format the editor asks for: OpenGL 3.3 core, 24-bit depth, 4× MSAA. main() calls
/// QSurfaceFormat::setDefaultFormat(editor_surface_format()) before creating the QApplication.
QSurfaceFormat editor_surface_format();

/// The onion skin's ghosts as line segments for the renderer (bones from parent to child, x y z r g b a per
/// vertex): before the current frame warm red, after it cool blue, fainter with distance.
std::vector<float> onion_line_data(const Skeleton& skeleton, const std::vector<Document::Ghost>& ghosts);

class Viewport : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit Viewport(Document* doc, QWidget* parent = nullptr);
  ~Viewport() override;

  Document* document() const { return doc_; }
  OrbitCamera& camera() { return camera_; }
  const OrbitCamera& camera() const { return camera_; }
  /// F: frames the posed surface and skeleton (three-quarter view when `reset_angles`).
  void frame_all(bool reset_angles = false);
  /// The skeleton-against-mesh check (Document::skeleton_fit) as a status message: always (Skeleton ▸ Check),
  /// or only when something lies outside (after an import or an edit).
  void report_skeleton_fit(bool always);

  /// Esc: cancels the drag in progress (it is undone), else clears the selection.
  void escape();

  /// Where joint `j` is drawn, in logical pixels (nullopt: no such joint or behind the camera).
  std::optional<QPointF> joint_screen_position(int j) const;
  /// Joint under pixel `p` (nearest within 8 px), -1 if none.
  int joint_at(const QPointF& p) const;

  // Edit mode (Document::edit_mode, Tab): see JointEditTool and PseudoVertexTool (viewport_tools.h).
  /// Where joint `j` would be placed for the cursor at `px` if snapped: nullopt when the ray misses the
  /// mesh (then the joint keeps its depth in the view plane).
  std::optional<Vec3> snap_point(const QPointF& px) const;
  /// The rig's pseudo vertex under pixel `p` (nearest within 8 px), -1 if none or no rig.
  int pseudo_vertex_at(const QPointF& p) const;
  /// True while a joint-edit or pseudo-vertex drag runs.
  bool dragging_edit() const;
  /// True while a control point is dragged (pose).
  bool dragging_point() const;

  const FrameStats& frame_stats() const { return stats_; }
  SceneQueries& scene() { return scene_; }
  ToolManager& tools() { return tools_; }
  /// Tools: a pose drag started (the fps meter restarts) / any drag ended (dragFinished, redraw).
  void drag_started() { frame_dt_ema_ms_ = 0; }
  void drag_ended();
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
  /// Weight paint mode: the painted bone's weight under the cursor and the brush ("" when off the surface).
  void brushStatus(const QString& text);

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  /// Numeric entry of the rotate tool takes digits, '.', '-', Backspace, Enter and Esc before the shortcuts.
  bool event(QEvent* e) override;
  /// Tab toggles the edit mode instead of moving the keyboard focus.
  bool focusNextPrevChild(bool next) override;
  void leaveEvent(QEvent* e) override;

 private:
  void on_context_destroyed();
  void on_reset();
  /// The scene as the renderer draws it now.
  SceneDescription describe();
  /// What to do next when there is nothing to pose (no mesh, no skeleton), drawn over the scene; "" otherwise.
  QString empty_state_hint() const;
  Vec3 scene_center(double* radius) const;
  ToolEvent tool_event(const QMouseEvent* e) const;

  Document* doc_;
  QPointer<Document> doc_alive_;  // a main window deletes its document before its viewport
  OrbitCamera camera_;
  bool camera_framed_ = false;
  mutable SceneQueries scene_;  // caches only
  ToolManager tools_;
  ViewportRenderer renderer_;
  bool gl_ready_ = false;
  bool samples_queried_ = false;
  QString gl_info_;
  int hovered_joint_ = -1;
  // what changed since the renderer's last upload (bumped on the document's signals)
  std::uint64_t topology_key_ = 1, surface_key_ = 1, skeleton_key_ = 1, ground_key_ = 1;
  std::vector<char> outside_joints_, outside_bones_;  // edit mode: what skeleton_fit() found outside
  std::vector<float> gizmo_lines_;                    // the rotate gizmo's rings (RotateTool)
  std::vector<float> ghost_lines_;                    // the onion skin's ghosts (uploaded on change only)
  std::uint64_t ghost_lines_key_ = ~0ull, ghost_key_ = 1;

  // timing
  FrameStats stats_;
  QElapsedTimer clock_;
  qint64 last_frame_ns_ = 0;
  double frame_dt_ema_ms_ = 0;
};

}  // namespace zoo::ui
