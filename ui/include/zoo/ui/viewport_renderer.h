#pragma once
// The viewport's OpenGL 3.3 core renderer: draws a SceneDescription (what to show, read from the document
// and the scene queries by the viewport) with the shaders of resources/shaders. It knows nothing of the
// document, the tools or Qt widgets: the viewport calls initialize() / paint() / cleanup() with its context
// current. Buffers are re-uploaded only when a part's key changed (the viewport bumps them on the
// document's signals): topology, posed surface (glBufferSubData, SurfaceBuffers' float conversion and
// normals), skeleton, ground, heat weights.
#include <QOpenGLBuffer>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <QString>
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "zoo/mesh.h"
#include "zoo/skeleton.h"
#include "zoo/ui/camera.h"
#include "zoo/ui/document.h"
#include "zoo/ui/surface_buffers.h"

namespace zoo::ui {

/// What one frame shows. Pointers are borrowed for the paint call only.
struct SceneDescription {
  DisplaySettings display;
  UpAxis up = UpAxis::Y;
  // surface
  const Triangles* faces = nullptr;  ///< rest topology (nullptr or empty: no surface)
  int vertex_count = 0;
  const Points* surface = nullptr;  ///< #V by 3 posed surface
  std::uint64_t topology_key = 0, surface_key = 0;
  // skeleton
  const Skeleton* skeleton = nullptr;  ///< nullptr: none
  const Points* joints = nullptr;      ///< #J by 3 posed joints
  const HandleTargets* handles = nullptr;
  int selected = -1, hovered = -1;
  const std::vector<char>* outside_joints = nullptr;  ///< per joint: lies outside the mesh (drawn red)
  const std::vector<char>* outside_bones = nullptr;   ///< per bone: leaves the mesh (drawn red)
  std::uint64_t skeleton_key = 0;
  // ground: the box it lies under, and when to rebuild it
  Eigen::RowVector3d bounds_lo{-1, -1, -1}, bounds_hi{1, 1, 1};
  std::uint64_t ground_key = 0;
  // overlays
  const std::vector<float>* heat = nullptr;  ///< per-vertex weight of the heat-mapped bone
  std::uint64_t heat_key = 0;
  const std::vector<std::pair<int, int>>* pseudo_edges = nullptr;
  const Points* pseudo_points = nullptr;  ///< posed pseudo mesh; its first `joint_count` vertices are joint centres
  int joint_count = 0;
  std::optional<std::pair<Vec3, Axis>> axis_guide;  ///< a line through the point along the constraint axis
  /// The onion skin's skeleton ghosts as lines (x y z r g b a per vertex), re-uploaded only when ghost_key changes.
  const std::vector<float>* ghost_lines = nullptr;
  std::uint64_t ghost_key = 0;
  /// Lines drawn over everything (the rotate gizmo): x y z r g b a per vertex, two vertices per segment.
  const std::vector<float>* overlay_lines = nullptr;
};

/// What the live path costs (the status bar and the tests read it).
struct FrameStats {
  double upload_ms = 0;           ///< last surface upload: float conversion + normals + glBufferSubData
  double prepare_ms = 0;          ///< of which the CPU part (conversion + normals)
  double draw_ms = 0;             ///< CPU time of the last paintGL (submission; the GPU runs asynchronously)
  double fps = 0;                 ///< frames per second over the recent frames of a drag
  long long frames = 0;           ///< frames drawn so far
  long long surface_uploads = 0;  ///< surface re-uploads so far (glBufferSubData of positions + normals)
};

class ViewportRenderer : protected QOpenGLFunctions_3_3_Core {
 public:
  /// With the context current. False (and `info` says why) without OpenGL 3.3 core or a shader.
  bool initialize(QString* info);
  /// With the context current: frees every GL object (idempotent).
  void cleanup();
  bool ready() const { return ready_; }
  /// Draws `scene` seen by `camera` into the bound framebuffer of `w` by `h` logical pixels.
  void paint(const SceneDescription& scene, const OrbitCamera& camera, int w, int h, float pixel_ratio,
             FrameStats& stats);
  /// The multisample count of the bound framebuffer (query once it is bound: in paint).
  int samples();

 private:
  bool build_programs(QString* info);
  /// The surface program bound with the view, projection and lighting uniforms (surface and bones share it).
  void bind_lit_surface_program(const OrbitCamera& cam, const Eigen::Matrix4f& V, const Eigen::Matrix4f& P);
  void upload_topology(const SceneDescription& s);
  void upload_positions(const SceneDescription& s, const OrbitCamera& cam, FrameStats& stats);
  void rebuild_skeleton(const SceneDescription& s, const OrbitCamera& cam);
  void rebuild_ground(const SceneDescription& s);
  void upload_heat(const SceneDescription& s);
  void draw_background();
  void draw_ground(const SceneDescription& s, const Eigen::Matrix4f& V, const Eigen::Matrix4f& P);
  void draw_surface(const SceneDescription& s, const OrbitCamera& cam, const Eigen::Matrix4f& V,
                    const Eigen::Matrix4f& P, bool transparent);
  void draw_wireframe(const SceneDescription& s, const Eigen::Matrix4f& V, const Eigen::Matrix4f& P);
  void draw_skeleton(const OrbitCamera& cam, int h, float pixel_ratio, const Eigen::Matrix4f& V,
                     const Eigen::Matrix4f& P, bool hidden_pass);
  void draw_lines(QOpenGLVertexArrayObject& vao, QOpenGLBuffer& vbo, const std::vector<float>& data,
                  const Eigen::Matrix4f& V, const Eigen::Matrix4f& P);
  void draw_axis_guide(const SceneDescription& s, const OrbitCamera& cam, const Eigen::Matrix4f& V,
                       const Eigen::Matrix4f& P);
  void draw_overlay(const SceneDescription& s, const Eigen::Matrix4f& V, const Eigen::Matrix4f& P);
  void draw_ghosts(const SceneDescription& s, const Eigen::Matrix4f& V, const Eigen::Matrix4f& P);
  void draw_pseudo_mesh(const SceneDescription& s, const Eigen::Matrix4f& V, const Eigen::Matrix4f& P);
  void set_matrix(QOpenGLShaderProgram& prog, const char* name, const Eigen::Matrix4f& m);

  bool ready_ = false;
  std::unique_ptr<QOpenGLShaderProgram> surface_prog_, flat_prog_, joint_prog_, ground_prog_, background_prog_;
  QOpenGLVertexArrayObject surface_vao_, bones_vao_, joints_vao_, ground_vao_, lines_vao_, pseudo_vao_, empty_vao_;
  QOpenGLBuffer surface_pos_{QOpenGLBuffer::VertexBuffer}, surface_nrm_{QOpenGLBuffer::VertexBuffer},
      surface_idx_{QOpenGLBuffer::IndexBuffer}, bones_vbo_{QOpenGLBuffer::VertexBuffer},
      joints_vbo_{QOpenGLBuffer::VertexBuffer}, ground_vbo_{QOpenGLBuffer::VertexBuffer},
      lines_vbo_{QOpenGLBuffer::VertexBuffer}, surface_wgt_{QOpenGLBuffer::VertexBuffer},
      pseudo_vbo_{QOpenGLBuffer::VertexBuffer}, ghost_vbo_{QOpenGLBuffer::VertexBuffer};
  QOpenGLVertexArrayObject ghost_vao_;
  int ghost_vertex_count_ = 0;
  std::uint64_t ghost_key_ = ~0ull;
  int surface_index_count_ = 0;
  int surface_vertex_capacity_ = 0;
  int bones_vertex_count_ = 0;
  int joints_count_ = 0;
  // the keys of what the buffers hold (~0: nothing yet)
  std::uint64_t topology_key_ = ~0ull, surface_key_ = ~0ull, skeleton_key_ = ~0ull, ground_key_ = ~0ull,
                heat_key_ = ~0ull;
  SurfaceBuffers surface_cpu_;
  std::vector<float> bones_data_, joints_data_, lines_data_, pseudo_data_;
  float ground_spacing_ = 0.1f, ground_extent_ = 1.f;
  Eigen::Vector2f ground_center_{0, 0}, shadow_radius_{1, 1};
};

}  // namespace zoo::ui
