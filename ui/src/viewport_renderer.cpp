#include "zoo/ui/viewport_renderer.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QtDebug>
#include <algorithm>
#include <cmath>

namespace zoo::ui {
namespace {

// Colours are linear RGB (the lit shaders gamma-encode); background colours are sRGB.
const Eigen::Vector3f kClay(0.52f, 0.49f, 0.44f);
const Eigen::Vector3f kClayTransparent(0.70f, 0.74f, 0.80f);
const Eigen::Vector3f kBone(0.30f, 0.36f, 0.46f);
const Eigen::Vector3f kBoneSelected(0.95f, 0.62f, 0.16f);
const Eigen::Vector3f kOutside(0.92f, 0.16f, 0.14f);  // a joint / bone outside the mesh (edit mode)
const Eigen::Vector3f kJoint(0.36f, 0.62f, 1.00f);
const Eigen::Vector3f kHandle(1.00f, 0.32f, 0.04f);
const Eigen::Vector3f kSelected(1.00f, 0.86f, 0.22f);
const float kJointPx = 10.f, kHandlePx = 14.f, kSelectedPx = 16.f, kHoverExtraPx = 3.f;

double nice_spacing(double approx) {
  if (!(approx > 0) || !std::isfinite(approx)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(approx)));
  const double m = approx / p;
  return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
}

QString tr(const char* s) { return QCoreApplication::translate("zoo::ui::ViewportRenderer", s); }

bool is_handle(const SceneDescription& s, int j) { return s.handles && s.handles->count(j) > 0; }

}  // namespace

void ViewportRenderer::set_matrix(QOpenGLShaderProgram& prog, const char* name, const Eigen::Matrix4f& m) {
  glUniformMatrix4fv(prog.uniformLocation(name), 1, GL_FALSE, m.data());  // Eigen is column-major
}

// ---- set-up ----------------------------------------------------------------------------------------------

bool ViewportRenderer::initialize(QString* info) {
  ready_ = false;
  if (!initializeOpenGLFunctions()) {
    *info = tr("OpenGL 3.3 core profile is not available");
    return false;
  }
  *info = QStringLiteral("OpenGL %1, %2")
              .arg(reinterpret_cast<const char*>(glGetString(GL_VERSION)),
                   reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
  if (!build_programs(info)) return false;
  for (QOpenGLVertexArrayObject* v :
       {&surface_vao_, &bones_vao_, &joints_vao_, &ground_vao_, &lines_vao_, &pseudo_vao_, &empty_vao_, &ghost_vao_})
    v->create();
  for (QOpenGLBuffer* b : {&surface_pos_, &surface_nrm_, &surface_idx_, &bones_vbo_, &joints_vbo_, &ground_vbo_,
                           &lines_vbo_, &surface_wgt_, &pseudo_vbo_, &ghost_vbo_}) {
    b->create();
    b->setUsagePattern(QOpenGLBuffer::DynamicDraw);
  }
  surface_idx_.setUsagePattern(QOpenGLBuffer::StaticDraw);
  surface_vertex_capacity_ = -1;
  topology_key_ = surface_key_ = skeleton_key_ = ground_key_ = heat_key_ = ghost_key_ = ~0ull;

  // Fixed attribute layouts: (location, components, offset in floats) per VAO.
  auto layout = [this](QOpenGLVertexArrayObject& vao, QOpenGLBuffer& vbo, int stride,
                       std::initializer_list<std::pair<int, int>> attrs) {
    QOpenGLVertexArrayObject::Binder bind(&vao);
    vbo.bind();
    int offset = 0;
    for (auto [location, size] : attrs) {
      glEnableVertexAttribArray(static_cast<GLuint>(location));
      glVertexAttribPointer(static_cast<GLuint>(location), size, GL_FLOAT, GL_FALSE,
                            stride * static_cast<GLsizei>(sizeof(float)),
                            reinterpret_cast<void*>(static_cast<size_t>(offset) * sizeof(float)));
      offset += size;
    }
  };
  layout(bones_vao_, bones_vbo_, 10, {{0, 3}, {1, 3}, {2, 4}});   // position, normal, colour
  layout(joints_vao_, joints_vbo_, 8, {{0, 3}, {1, 4}, {2, 1}});  // position, colour, size
  pseudo_vbo_.bind();
  pseudo_vbo_.allocate(7 * sizeof(float));
  layout(pseudo_vao_, pseudo_vbo_, 7, {{0, 3}, {1, 4}});  // position, colour
  layout(lines_vao_, lines_vbo_, 7, {{0, 3}, {1, 4}});
  ghost_vbo_.bind();
  ghost_vbo_.allocate(7 * sizeof(float));
  layout(ghost_vao_, ghost_vbo_, 7, {{0, 3}, {1, 4}});
  layout(ground_vao_, ground_vbo_, 3, {{0, 3}});
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  ready_ = true;
  return true;
}

bool ViewportRenderer::build_programs(QString* info) {
  auto make = [info](const char* name) -> std::unique_ptr<QOpenGLShaderProgram> {
    auto p = std::make_unique<QOpenGLShaderProgram>();
    const QString base = QStringLiteral(":/shaders/") + QLatin1String(name);
    if (!p->addShaderFromSourceFile(QOpenGLShader::Vertex, base + QStringLiteral(".vert")) ||
        !p->addShaderFromSourceFile(QOpenGLShader::Fragment, base + QStringLiteral(".frag")) || !p->link()) {
      *info = tr("shader '%1' failed: %2").arg(QLatin1String(name), p->log());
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

void ViewportRenderer::cleanup() {
  if (!surface_vao_.isCreated() && !surface_prog_) return;
  for (QOpenGLVertexArrayObject* v :
       {&surface_vao_, &bones_vao_, &joints_vao_, &ground_vao_, &lines_vao_, &pseudo_vao_, &empty_vao_, &ghost_vao_})
    v->destroy();
  for (QOpenGLBuffer* b : {&surface_pos_, &surface_nrm_, &surface_idx_, &bones_vbo_, &joints_vbo_, &ground_vbo_,
                           &lines_vbo_, &surface_wgt_, &pseudo_vbo_, &ghost_vbo_})
    b->destroy();
  surface_prog_.reset();
  flat_prog_.reset();
  joint_prog_.reset();
  ground_prog_.reset();
  background_prog_.reset();
  ready_ = false;
}

int ViewportRenderer::samples() {
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLES, &samples);
  return samples;
}

// ---- uploads ---------------------------------------------------------------------------------------------

void ViewportRenderer::upload_topology(const SceneDescription& s) {
  static const Triangles kNone(0, 3);
  const Triangles& F = s.faces ? *s.faces : kNone;
  const int n = s.faces ? s.vertex_count : 0;
  surface_cpu_.set_topology(F, n);
  surface_index_count_ = 3 * static_cast<int>(F.rows());
  QOpenGLVertexArrayObject::Binder bind(&surface_vao_);
  surface_idx_.bind();  // the element buffer binding is VAO state
  surface_idx_.allocate(surface_cpu_.indices().data(),
                        static_cast<int>(surface_cpu_.indices().size() * sizeof(unsigned)));
  const int bytes = 3 * n * static_cast<int>(sizeof(float));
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
  surface_wgt_.allocate(std::max(n * static_cast<int>(sizeof(float)), 4));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, 0, nullptr);
  surface_vertex_capacity_ = n;
  topology_key_ = s.topology_key;
  surface_key_ = heat_key_ = ~0ull;  // the new buffers need the positions and the weights again
}

void ViewportRenderer::upload_positions(const SceneDescription& s, const OrbitCamera& cam, FrameStats& stats) {
  surface_key_ = s.surface_key;
  if (!s.surface || s.surface->rows() != surface_vertex_capacity_ || s.surface->rows() == 0) return;
  const Points& V = *s.surface;
  QElapsedTimer t;
  t.start();
  surface_cpu_.update(V, cam.world_up());
  stats.prepare_ms = static_cast<double>(t.nsecsElapsed()) * 1e-6;
  const int bytes = 3 * static_cast<int>(V.rows()) * static_cast<int>(sizeof(float));
  surface_pos_.bind();
  surface_pos_.write(0, surface_cpu_.positions().data(), bytes);  // glBufferSubData
  surface_nrm_.bind();
  surface_nrm_.write(0, surface_cpu_.normals().data(), bytes);
  surface_nrm_.release();
  stats.upload_ms = static_cast<double>(t.nsecsElapsed()) * 1e-6;
  ++stats.surface_uploads;
}

void ViewportRenderer::rebuild_skeleton(const SceneDescription& s, const OrbitCamera& cam) {
  skeleton_key_ = s.skeleton_key;
  bones_data_.clear();
  joints_data_.clear();
  bones_vertex_count_ = joints_count_ = 0;
  if (s.skeleton && s.joints && s.joints->rows() == s.skeleton->joint_count()) {
    const Points& J = *s.joints;
    const int sel = s.selected;
    const double max_r = 0.03 * cam.scene_radius();
    auto push = [this](const Eigen::Vector3f& p, const Eigen::Vector3f& n, const Eigen::Vector3f& c) {
      bones_data_.insert(bones_data_.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z(), c.x(), c.y(), c.z(), 1.f});
    };
    for (const Bone& b : s.skeleton->bones()) {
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
      const int bi = s.skeleton->bone_of_joint(b.child_joint);
      const bool out = s.outside_bones && bi >= 0 && bi < static_cast<int>(s.outside_bones->size()) &&
                       (*s.outside_bones)[static_cast<size_t>(bi)];
      const Eigen::Vector3f col = (b.child_joint == sel) ? kBoneSelected : out ? kOutside : kBone;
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
    auto joint = [this, &J, &s](int j, const Eigen::Vector3f& c, float size) {
      joints_data_.insert(joints_data_.end(), {float(J(j, 0)), float(J(j, 1)), float(J(j, 2)), c.x(), c.y(), c.z(), 1.f,
                                               size + (j == s.hovered ? kHoverExtraPx : 0.f)});
    };
    auto outside = [&s](int j) {
      return s.outside_joints && j < static_cast<int>(s.outside_joints->size()) &&
             (*s.outside_joints)[static_cast<size_t>(j)];
    };
    for (int j = 0; j < J.rows(); ++j)
      if (j != sel && !is_handle(s, j)) joint(j, outside(j) ? kOutside : kJoint, kJointPx);
    for (int j = 0; j < J.rows(); ++j)
      if (j != sel && is_handle(s, j)) joint(j, kHandle, kHandlePx);
    if (sel >= 0 && sel < J.rows())
      joint(sel, is_handle(s, sel) ? Eigen::Vector3f(1.0f, 0.62f, 0.10f) : kSelected, kSelectedPx);
    joints_count_ = static_cast<int>(joints_data_.size() / 8);
  }
  bones_vbo_.bind();
  if (!bones_data_.empty())
    bones_vbo_.allocate(bones_data_.data(), static_cast<int>(bones_data_.size() * sizeof(float)));
  joints_vbo_.bind();
  if (!joints_data_.empty())
    joints_vbo_.allocate(joints_data_.data(), static_cast<int>(joints_data_.size() * sizeof(float)));
  joints_vbo_.release();
}

void ViewportRenderer::rebuild_ground(const SceneDescription& s) {
  ground_key_ = s.ground_key;
  // The plane perpendicular to the up axis (any signed axis) under the model: at its lowest point along up.
  const Vec3 upv = up_vector(s.up);
  int up = 0;
  upv.cwiseAbs().maxCoeff(&up);
  const int u = up == 0 ? 1 : 0, v = up == 2 ? 1 : 2;
  const Eigen::RowVector3d lo = s.bounds_lo, hi = s.bounds_hi;
  const double diag = std::max((hi - lo).norm(), 1e-6);
  const double level = upv(up) > 0 ? lo(up) - 1e-4 * diag : hi(up) + 1e-4 * diag;
  ground_center_ = Eigen::Vector2f(float(0.5 * (lo(u) + hi(u))), float(0.5 * (lo(v) + hi(v))));
  shadow_radius_ = Eigen::Vector2f(float(std::max(0.5 * (hi(u) - lo(u)), 0.05 * diag)) * 1.2f,
                                   float(std::max(0.5 * (hi(v) - lo(v)), 0.05 * diag)) * 1.2f);
  ground_extent_ = float(1.6 * diag);
  ground_spacing_ = float(nice_spacing(diag / 12.0));
  const float E = ground_extent_;
  const float cu = ground_center_.x(), cv = ground_center_.y(), g = float(level);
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

void ViewportRenderer::upload_heat(const SceneDescription& s) {
  heat_key_ = s.heat_key;
  const int n = surface_vertex_capacity_;
  if (n <= 0 || !s.heat || s.heat->size() != static_cast<size_t>(n)) return;
  surface_wgt_.bind();
  surface_wgt_.write(0, s.heat->data(), n * static_cast<int>(sizeof(float)));
  surface_wgt_.release();
}

// ---- drawing ---------------------------------------------------------------------------------------------

void ViewportRenderer::draw_background() {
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

void ViewportRenderer::draw_ground(const SceneDescription& s, const Eigen::Matrix4f& V, const Eigen::Matrix4f& P) {
  ground_prog_->bind();
  set_matrix(*ground_prog_, "uView", V);
  set_matrix(*ground_prog_, "uProjection", P);
  {
    int up = 0;
    up_vector(s.up).cwiseAbs().maxCoeff(&up);
    ground_prog_->setUniformValue("uUpAxis", up);
  }
  ground_prog_->setUniformValue("uSpacing", ground_spacing_);
  ground_prog_->setUniformValue("uCenter", QVector2D(ground_center_.x(), ground_center_.y()));
  ground_prog_->setUniformValue("uExtent", ground_extent_);
  ground_prog_->setUniformValue("uShadowRadius", QVector2D(shadow_radius_.x(), shadow_radius_.y()));
  const bool surface = s.display.show_surface && surface_index_count_ > 0;
  ground_prog_->setUniformValue("uShadow", surface ? (s.display.transparent ? 0.4f : 1.0f) : 0.0f);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);  // alpha stays 1
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  QOpenGLVertexArrayObject::Binder bind(&ground_vao_);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

void ViewportRenderer::bind_lit_surface_program(const OrbitCamera& cam, const Eigen::Matrix4f& V,
                                                const Eigen::Matrix4f& P) {
  surface_prog_->bind();
  set_matrix(*surface_prog_, "uView", V);
  set_matrix(*surface_prog_, "uProjection", P);
  const Eigen::Vector3f up = (V.block<3, 3>(0, 0) * cam.world_up().cast<float>()).normalized();
  surface_prog_->setUniformValue("uUpView", QVector3D(up.x(), up.y(), up.z()));
  surface_prog_->setUniformValue("uLit", 1.0f);
}

void ViewportRenderer::draw_surface(const SceneDescription& s, const OrbitCamera& cam, const Eigen::Matrix4f& V,
                                    const Eigen::Matrix4f& P, bool transparent) {
  if (surface_index_count_ == 0) return;
  bind_lit_surface_program(cam, V, P);
  // No colour array on the mesh: white.
  QOpenGLContext::currentContext()->functions()->glVertexAttrib4f(2, 1.f, 1.f, 1.f, 1.f);
  const bool heat = s.display.heat_map;
  surface_prog_->setUniformValue("uHeat", heat ? 1.0f : 0.0f);
  QOpenGLVertexArrayObject::Binder bind(&surface_vao_);
  if (!transparent) {
    surface_prog_->setUniformValue(
        "uColor", heat ? QVector4D(1.f, 1.f, 1.f, 1.f) : QVector4D(kClay.x(), kClay.y(), kClay.z(), 1.f));
    surface_prog_->setUniformValue("uSpecular", 0.18f);
    if (s.display.wireframe) {
      glEnable(GL_POLYGON_OFFSET_FILL);
      glPolygonOffset(1.f, 1.f);
    }
    glDisable(GL_CULL_FACE);
    glDrawElements(GL_TRIANGLES, surface_index_count_, GL_UNSIGNED_INT, nullptr);
    glDisable(GL_POLYGON_OFFSET_FILL);
    return;
  }
  // See-through: back faces, then front faces, blended, without depth writes (what is inside stays visible).
  surface_prog_->setUniformValue(
      "uColor", heat ? QVector4D(1.f, 1.f, 1.f, 0.35f)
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

void ViewportRenderer::draw_wireframe(const SceneDescription& s, const Eigen::Matrix4f& V, const Eigen::Matrix4f& P) {
  if (surface_index_count_ == 0) return;
  surface_prog_->bind();
  set_matrix(*surface_prog_, "uView", V);
  set_matrix(*surface_prog_, "uProjection", P);
  surface_prog_->setUniformValue("uLit", 0.0f);
  surface_prog_->setUniformValue("uHeat", 0.0f);
  surface_prog_->setUniformValue(
      "uColor", s.display.transparent ? QVector4D(0.55f, 0.65f, 0.8f, 0.25f) : QVector4D(0.05f, 0.06f, 0.08f, 0.45f));
  QOpenGLContext::currentContext()->functions()->glVertexAttrib4f(2, 1.f, 1.f, 1.f, 1.f);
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

void ViewportRenderer::draw_skeleton(const OrbitCamera& cam, int h, float pixel_ratio, const Eigen::Matrix4f& V,
                                     const Eigen::Matrix4f& P, bool hidden_pass) {
  const float alpha = hidden_pass ? 0.55f : 1.0f;
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);  // alpha stays 1
  glDepthFunc(hidden_pass ? GL_GREATER : GL_LEQUAL);
  glDepthMask(hidden_pass ? GL_FALSE : GL_TRUE);
  if (bones_vertex_count_ > 0) {
    bind_lit_surface_program(cam, V, P);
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
    set_matrix(*joint_prog_, "uView", V);
    set_matrix(*joint_prog_, "uProjection", P);
    joint_prog_->setUniformValue("uPixelRatio", pixel_ratio);
    joint_prog_->setUniformValue("uAlpha", alpha);
    // World size of a pixel at unit depth: the sprite's depth is pulled towards the camera by its own
    // radius, so bones meeting at the joint do not cut into its disc.
    joint_prog_->setUniformValue("uWorldPerPixel",
                                 float(2.0 * std::tan(0.5 * cam.fov_y_degrees() * M_PI / 180.0) / std::max(1, h)));
    glEnable(GL_PROGRAM_POINT_SIZE);
    QOpenGLVertexArrayObject::Binder bind(&joints_vao_);
    glDrawArrays(GL_POINTS, 0, joints_count_);
  }
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

void ViewportRenderer::draw_lines(QOpenGLVertexArrayObject& vao, QOpenGLBuffer& vbo, const std::vector<float>& data,
                                  const Eigen::Matrix4f& V, const Eigen::Matrix4f& P) {
  vbo.bind();
  vbo.allocate(data.data(), static_cast<int>(data.size() * sizeof(float)));
  vbo.release();
  flat_prog_->bind();
  set_matrix(*flat_prog_, "uView", V);
  set_matrix(*flat_prog_, "uProjection", P);
  flat_prog_->setUniformValue("uAlpha", 1.0f);
  glDisable(GL_DEPTH_TEST);  // guides and the pseudo mesh (inside the surface) are drawn over it
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);  // alpha stays 1
  QOpenGLVertexArrayObject::Binder bind(&vao);
  glDrawArrays(GL_LINES, 0, static_cast<int>(data.size() / 7));
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
}

void ViewportRenderer::draw_axis_guide(const SceneDescription& s, const OrbitCamera& cam, const Eigen::Matrix4f& V,
                                       const Eigen::Matrix4f& P) {
  if (!s.axis_guide || s.axis_guide->second == Axis::None) return;
  const auto& [p, a] = *s.axis_guide;
  const Vec3 dir = a == Axis::X ? Vec3::UnitX() : a == Axis::Y ? Vec3::UnitY() : Vec3::UnitZ();
  const Eigen::Vector3f c = a == Axis::X   ? Eigen::Vector3f(0.95f, 0.3f, 0.3f)
                            : a == Axis::Y ? Eigen::Vector3f(0.45f, 0.85f, 0.35f)
                                           : Eigen::Vector3f(0.35f, 0.55f, 1.0f);
  const double L = 1.5 * cam.scene_radius();
  const Vec3 p0 = p - L * dir, p1 = p + L * dir;
  lines_data_ = {float(p0.x()), float(p0.y()), float(p0.z()), c.x(), c.y(), c.z(), 0.9f,
                 float(p1.x()), float(p1.y()), float(p1.z()), c.x(), c.y(), c.z(), 0.9f};
  draw_lines(lines_vao_, lines_vbo_, lines_data_, V, P);
}

void ViewportRenderer::draw_pseudo_mesh(const SceneDescription& s, const Eigen::Matrix4f& V, const Eigen::Matrix4f& P) {
  if (!s.pseudo_edges || !s.pseudo_points || s.pseudo_edges->empty()) return;
  const Points& X = *s.pseudo_points;
  pseudo_data_.resize(s.pseudo_edges->size() * 14);
  float* out = pseudo_data_.data();
  for (const auto& [a, b] : *s.pseudo_edges) {
    for (const int v : {a, b}) {
      const bool centre = v < s.joint_count;  // joint centre vertices (the handles' candidates) in orange
      *out++ = float(X(v, 0));
      *out++ = float(X(v, 1));
      *out++ = float(X(v, 2));
      *out++ = centre ? 1.0f : 0.35f;
      *out++ = centre ? 0.55f : 0.85f;
      *out++ = centre ? 0.12f : 1.0f;
      *out++ = 0.85f;
    }
  }
  draw_lines(pseudo_vao_, pseudo_vbo_, pseudo_data_, V, P);
}

void ViewportRenderer::paint(const SceneDescription& s, const OrbitCamera& cam, int w, int h, float pixel_ratio,
                             FrameStats& stats) {
  if (s.topology_key != topology_key_) upload_topology(s);
  if (s.surface_key != surface_key_) upload_positions(s, cam, stats);
  if (s.skeleton_key != skeleton_key_) rebuild_skeleton(s, cam);
  if (s.ground_key != ground_key_) rebuild_ground(s);
  if (s.display.heat_map && s.heat_key != heat_key_) upload_heat(s);

  glClearColor(0.f, 0.f, 0.f, 1.f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  draw_background();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_MULTISAMPLE);

  const double aspect = double(std::max(1, w)) / std::max(1, h);
  const Eigen::Matrix4f V = cam.view().cast<float>(), P = cam.projection(aspect).cast<float>();
  const DisplaySettings& d = s.display;
  const bool surface = d.show_surface && surface_index_count_ > 0;
  const bool skeleton = d.show_skeleton && s.skeleton;

  if (surface && !d.transparent) draw_surface(s, cam, V, P, false);
  if (d.show_grid) draw_ground(s, V, P);
  if (surface && d.transparent) {
    if (skeleton) draw_skeleton(cam, h, pixel_ratio, V, P, false);  // inside first, then the see-through skin
    draw_surface(s, cam, V, P, true);
  }
  if (surface && d.wireframe) draw_wireframe(s, V, P);
  if (skeleton && !(surface && d.transparent)) {
    draw_skeleton(cam, h, pixel_ratio, V, P, false);
    if (surface && d.skeleton_in_front) draw_skeleton(cam, h, pixel_ratio, V, P, true);
  }
  if (d.show_pseudo_mesh) draw_pseudo_mesh(s, V, P);
  draw_ghosts(s, V, P);
  draw_axis_guide(s, cam, V, P);
  draw_overlay(s, V, P);
}

void ViewportRenderer::draw_ghosts(const SceneDescription& s, const Eigen::Matrix4f& V, const Eigen::Matrix4f& P) {
  if (!s.ghost_lines) return;
  if (s.ghost_key != ghost_key_) {  // uploaded once per change of the ghosts; drawn from the GPU every frame
    ghost_key_ = s.ghost_key;
    ghost_vertex_count_ = static_cast<int>(s.ghost_lines->size() / 7);
    ghost_vbo_.bind();
    ghost_vbo_.allocate(s.ghost_lines->data(), static_cast<int>(s.ghost_lines->size() * sizeof(float)));
    ghost_vbo_.release();
  }
  if (ghost_vertex_count_ == 0) return;
  flat_prog_->bind();
  set_matrix(*flat_prog_, "uView", V);
  set_matrix(*flat_prog_, "uProjection", P);
  flat_prog_->setUniformValue("uAlpha", 1.0f);
  glDisable(GL_DEPTH_TEST);  // ghosts of a skeleton inside the body are drawn over the surface
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  QOpenGLVertexArrayObject::Binder bind(&ghost_vao_);
  glDrawArrays(GL_LINES, 0, ghost_vertex_count_);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
}

void ViewportRenderer::draw_overlay(const SceneDescription& s, const Eigen::Matrix4f& V, const Eigen::Matrix4f& P) {
  if (!s.overlay_lines || s.overlay_lines->empty()) return;
  draw_lines(lines_vao_, lines_vbo_, *s.overlay_lines, V, P);
}

}  // namespace zoo::ui
