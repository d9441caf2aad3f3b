#include "zoo/ui/weight_paint_tool.h"

#include <QLocale>
#include <algorithm>
#include <cmath>

#include "zoo/mesh_raycast.h"
#include "zoo/skeleton.h"
#include "zoo/ui/camera.h"
#include "zoo/ui/document.h"
#include "zoo/ui/viewport.h"
#include "zoo/weight_brush.h"

namespace zoo::ui {
namespace {

constexpr int kCircleSegments = 48;
constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxDabsPerMove = 32;  // a fast flick is spaced coarser rather than stalling the GUI

}  // namespace

WeightPaintTool::WeightPaintTool(Viewport* view) : ViewportTool(view) {}
WeightPaintTool::~WeightPaintTool() = default;

const MeshRayCaster* WeightPaintTool::caster() {
  Document* doc = view_->document();
  if (!doc->has_mesh()) return nullptr;
  if (caster_mesh_ != doc->mesh_generation()) {
    caster_mesh_ = doc->mesh_generation();
    caster_stale_ = true;
  }
  if (caster_stale_ && !painting_) {  // the surface moves under a stroke when it is posed: keep its start's
    caster_stale_ = false;
    const Points& P = doc->posed_vertices();
    posed_is_rest_ = P.rows() != doc->mesh().V.rows() || P == doc->mesh().V;
    posed_caster_.reset();
    if (!posed_is_rest_) {
      Mesh posed;
      posed.V = P;
      posed.F = doc->mesh().F;
      posed_caster_ = std::make_unique<MeshRayCaster>(posed);
    }
  }
  return posed_is_rest_ ? doc->rest_caster() : posed_caster_.get();
}

std::optional<SurfaceHit> WeightPaintTool::hit(const QPointF& p) {
  Document* doc = view_->document();
  const MeshRayCaster* c = caster();
  if (!c || !doc->display().show_surface) return std::nullopt;
  const OrbitCamera& cam = view_->camera();
  const Ray r = cam.ray(p.x(), p.y(), view_->width(), view_->height());
  const std::vector<RayHit> hits = c->all_hits(r.origin, r.direction);
  if (hits.empty()) return std::nullopt;
  const RayHit& h = hits.front();  // the visible surface: the nearest crossing, front or back face
  const Mesh& cm = c->mesh();
  if (h.triangle < 0 || h.triangle >= cm.face_count()) return std::nullopt;
  SurfaceHit out;
  out.triangle = h.triangle;
  out.posed = r.origin + h.t * r.direction;
  const Eigen::Vector3i f = doc->mesh().F.row(h.triangle).transpose();
  const Vec3 a = cm.V.row(f(0)).transpose(), b = cm.V.row(f(1)).transpose(), d = cm.V.row(f(2)).transpose();
  // Barycentric coordinates of the hit in the (posed) triangle, carried to the rest triangle.
  const Vec3 n = (b - a).cross(d - a);
  const double area2 = n.squaredNorm();
  if (!(area2 > 0)) return std::nullopt;
  const double wa = (b - out.posed).cross(d - out.posed).dot(n) / area2;
  const double wb = (d - out.posed).cross(a - out.posed).dot(n) / area2;
  const double wc = 1.0 - wa - wb;
  const Mesh& rest = doc->mesh();
  out.rest = wa * rest.V.row(f(0)).transpose() + wb * rest.V.row(f(1)).transpose() + wc * rest.V.row(f(2)).transpose();
  out.vertex = wa >= wb && wa >= wc ? f(0) : wb >= wc ? f(1) : f(2);
  out.normal = n.normalized();
  if (out.normal.dot(r.direction) > 0) out.normal = -out.normal;
  out.depth = std::max(1e-9, (out.posed - cam.eye()).dot(cam.forward()));
  const WeightPaintSettings& s = doc->weight_paint_settings();
  const double px_world =
      2.0 * out.depth * std::tan(0.5 * cam.fov_y_degrees() * kPi / 180.0) / std::max(1, view_->height());
  out.radius_world = s.world_radius ? s.radius_world : s.radius_px * px_world;
  if (!out.rest.allFinite() || !std::isfinite(out.radius_world) || out.radius_world <= 0) return std::nullopt;
  return out;
}

bool WeightPaintTool::press(const ToolEvent& e) {
  Document* doc = view_->document();
  if (!doc->weight_paint_mode() || doc->edit_mode() || e.button != Qt::LeftButton ||
      (e.modifiers & (Qt::AltModifier | Qt::ShiftModifier)))
    return false;
  if (view_->joint_at(e.pos) >= 0) return false;  // a click on a joint selects it (the camera tool)
  const std::optional<SurfaceHit> h = hit(e.pos);
  if (!h) return false;                          // off the surface: orbit as usual
  if (!doc->begin_weight_stroke()) return true;  // refused (message shown): the press is used up
  painting_ = true;
  dabs_ = 0;
  view_->drag_started();
  last_dab_ = e.pos;
  doc->weight_dab(h->rest, h->radius_world);
  ++dabs_;
  update_circle(h);
  report(h);
  return true;
}

void WeightPaintTool::dab_at(const QPointF& p) {
  const std::optional<SurfaceHit> h = hit(p);
  if (!h) return;
  view_->document()->weight_dab(h->rest, h->radius_world);
  ++dabs_;
}

void WeightPaintTool::move(const ToolEvent& e) {
  if (!painting_) return;
  Document* doc = view_->document();
  const WeightPaintSettings& s = doc->weight_paint_settings();
  // Dabs a quarter radius apart on the screen (a world radius: its size in pixels at the cursor).
  double radius_px = s.radius_px;
  if (s.world_radius)
    if (const std::optional<SurfaceHit> h = hit(e.pos); h && h->radius_world > 0)
      radius_px = s.radius_world / h->radius_world * s.radius_px;
  const double spacing = std::max(1.0, 0.25 * radius_px);
  const QPointF d = e.pos - last_dab_;
  const double len = std::hypot(d.x(), d.y());
  if (len < spacing) {
    update_circle(hit(e.pos));
    view_->update();
    return;
  }
  const int steps = std::min(kMaxDabsPerMove, static_cast<int>(len / spacing));
  for (int k = 1; k <= steps; ++k) dab_at(last_dab_ + d * (static_cast<double>(k) / steps));
  last_dab_ = e.pos;
  const std::optional<SurfaceHit> h = hit(e.pos);
  update_circle(h);
  report(h);
  view_->update();
}

void WeightPaintTool::release(const ToolEvent& e) {
  if (!painting_) return;
  painting_ = false;
  view_->document()->end_weight_stroke(true);
  caster_stale_ = true;
  hover(e.pos);
  view_->drag_ended();
}

bool WeightPaintTool::cancel() {
  if (!painting_) return false;
  painting_ = false;
  view_->document()->end_weight_stroke(false);
  caster_stale_ = true;
  view_->update();
  return true;
}

void WeightPaintTool::abandon() {
  painting_ = false;
  circle_.clear();
  posed_caster_.reset();
  caster_stale_ = true;
}

void WeightPaintTool::hover(const QPointF& p) {
  if (!view_->document()->weight_paint_mode()) {
    if (!circle_.empty()) clear_hover();
    return;
  }
  const std::optional<SurfaceHit> h = hit(p);
  update_circle(h);
  report(h);
  view_->update();
}

void WeightPaintTool::clear_hover() {
  circle_.clear();
  view_->update();
}

void WeightPaintTool::update_circle(const std::optional<SurfaceHit>& h) {
  circle_.clear();
  if (!h) return;
  // A ring on the surface's tangent plane, lifted a little towards the camera so the surface does not hide it.
  const Vec3 n = h->normal;
  const Vec3 u = (std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized(), v = n.cross(u);
  const Vec3 c = h->posed + n * (0.02 * h->radius_world);
  const bool painting = painting_;
  const float r = painting ? 1.0f : 0.95f, g = painting ? 0.55f : 0.95f, b = painting ? 0.15f : 0.95f;
  circle_.reserve(static_cast<size_t>(kCircleSegments + 1) * 14);
  auto point = [&](double angle) {
    const Vec3 p = c + h->radius_world * (std::cos(angle) * u + std::sin(angle) * v);
    circle_.insert(circle_.end(), {float(p.x()), float(p.y()), float(p.z()), r, g, b, 0.95f});
  };
  for (int k = 0; k < kCircleSegments; ++k) {
    point(2 * kPi * k / kCircleSegments);
    point(2 * kPi * (k + 1) / kCircleSegments);
  }
  // The normal: a short tick in the middle.
  const Vec3 tip = c + n * (0.3 * h->radius_world);
  circle_.insert(circle_.end(), {float(c.x()), float(c.y()), float(c.z()), r, g, b, 0.95f});
  circle_.insert(circle_.end(), {float(tip.x()), float(tip.y()), float(tip.z()), r, g, b, 0.95f});
}

void WeightPaintTool::report(const std::optional<SurfaceHit>& h) {
  Document* doc = view_->document();
  const int bone = doc->heat_bone();
  const SkinWeights* w = doc->skin_weights();
  if (!h || bone < 0 || !w || h->vertex >= w->vertex_count()) {
    Q_EMIT view_->brushStatus(QString());
    return;
  }
  const QString name = QString::fromStdString(doc->skeleton().joint(doc->skeleton().bone(bone).child_joint).name);
  const WeightPaintSettings& s = doc->weight_paint_settings();
  Q_EMIT view_->brushStatus(
      QObject::tr("%1: %2 (v%3) · %4 %5 · r %6")
          .arg(name)
          .arg(WeightBrush::weight_of(*w, h->vertex, bone), 0, 'f', 3)
          .arg(h->vertex)
          .arg(QString::fromLatin1(brush_mode_name(s.mode)))
          .arg(s.mode == BrushMode::Smooth || s.mode == BrushMode::Blur ? QString() : QString::number(s.value, 'f', 2))
          .arg(s.world_radius ? QString::number(s.radius_world, 'g', 3) : QObject::tr("%1 px").arg(s.radius_px)));
}

}  // namespace zoo::ui
