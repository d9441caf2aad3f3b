#include "zoo/ui/rotate_gizmo.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace zoo::ui {
namespace {

/// Two unit vectors spanning the plane perpendicular to n.
std::pair<Vec3, Vec3> basis(const Vec3& n) {
  const Vec3 a = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 u = n.cross(a).normalized();
  return {u, n.cross(u)};
}

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

std::optional<RotateGizmo> RotateGizmo::make(const Vec3& centre, const OrbitCamera& cam, int w, int h) {
  Eigen::Vector2d c;
  double depth = 0;
  if (!cam.project(centre, w, h, &c, &depth) || !(depth > 0)) return std::nullopt;
  // World size of kRadiusPx pixels at the centre's depth.
  const double pixels_per_unit = (h / 2.0) / std::tan(cam.fov_y_degrees() * std::numbers::pi / 360.0) / depth;
  RotateGizmo g;
  g.centre = centre;
  g.radius = kRadiusPx / pixels_per_unit;
  const Vec3 normals[4] = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ(), -cam.forward().normalized()};
  const Axis axes[4] = {Axis::X, Axis::Y, Axis::Z, Axis::None};
  for (int r = 0; r < 4; ++r) {
    GizmoRing& ring = g.rings[static_cast<size_t>(r)];
    ring.axis = axes[r];
    ring.normal = normals[r];
    const double radius = r == 3 ? 1.2 * g.radius : g.radius;
    const auto [u, v] = basis(ring.normal);
    ring.points.resize(kSegments);
    for (int k = 0; k < kSegments; ++k) {
      const double t = 2.0 * std::numbers::pi * k / kSegments;
      ring.points[static_cast<size_t>(k)] = centre + radius * (std::cos(t) * u + std::sin(t) * v);
    }
  }
  return g;
}

Vec3 RotateGizmo::axis_vector(Axis a) const {
  switch (a) {
    case Axis::X: return rings[0].normal;
    case Axis::Y: return rings[1].normal;
    case Axis::Z: return rings[2].normal;
    case Axis::None: break;
  }
  return rings[3].normal;
}

std::optional<Axis> RotateGizmo::ring_at(const OrbitCamera& cam, int w, int h, const QPointF& p,
                                         double tolerance_px) const {
  const Eigen::Vector2d q(p.x(), p.y());
  Eigen::Vector2d cpx;
  double cdepth = 0;
  cam.project(centre, w, h, &cpx, &cdepth);
  // Nearest drawn segment; a segment on the far half of an axis ring counts a few pixels farther, so where
  // rings cross, the one in front wins.
  std::optional<Axis> best;
  double best_score = 1e300;
  for (const GizmoRing& ring : rings) {
    const size_t n = ring.points.size();
    for (size_t k = 0; k < n; ++k) {
      Eigen::Vector2d a, b;
      double da = 0, db = 0;
      if (!cam.project(ring.points[k], w, h, &a, &da) || !cam.project(ring.points[(k + 1) % n], w, h, &b, &db))
        continue;
      const double d = distance_to_segment(q, a, b);
      if (d > tolerance_px) continue;
      const bool back = ring.axis != Axis::None && 0.5 * (da + db) > cdepth;
      const double score = d + (back ? 4.0 : 0.0);
      if (score < best_score) {
        best_score = score;
        best = ring.axis;
      }
    }
  }
  return best;
}

double RotateGizmo::drag_angle(Axis a, const OrbitCamera& cam, int w, int h, const QPointF& from,
                               const QPointF& to) const {
  Eigen::Vector2d c;
  if (!cam.project(centre, w, h, &c)) return 0;
  const Eigen::Vector2d u = Eigen::Vector2d(from.x(), from.y()) - c, v = Eigen::Vector2d(to.x(), to.y()) - c;
  if (u.norm() < 1e-6 || v.norm() < 1e-6) return 0;
  // Angle from u to v in pixel coordinates (y down): positive is clockwise as seen on the screen.
  const double clockwise = std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
  // A right-handed rotation about an axis that points at the viewer looks counter-clockwise.
  const bool towards_viewer = axis_vector(a).dot(-cam.forward()) >= 0;
  return towards_viewer ? -clockwise : clockwise;
}

std::vector<float> RotateGizmo::line_data(std::optional<Axis> active, std::optional<Axis> hovered) const {
  std::vector<float> out;
  out.reserve(4 * kSegments * 14);
  for (const GizmoRing& ring : rings) {
    Eigen::Vector3f c = ring.axis == Axis::X   ? Eigen::Vector3f(0.95f, 0.3f, 0.3f)
                        : ring.axis == Axis::Y ? Eigen::Vector3f(0.45f, 0.85f, 0.35f)
                        : ring.axis == Axis::Z ? Eigen::Vector3f(0.35f, 0.55f, 1.0f)
                                               : Eigen::Vector3f(0.9f, 0.9f, 0.9f);
    float alpha = 0.75f;
    if (active && *active == ring.axis) {
      c = Eigen::Vector3f(1.0f, 0.85f, 0.2f);  // the ring in use: yellow
      alpha = 1.0f;
    } else if (hovered && *hovered == ring.axis) {
      c = c.cwiseMin(Eigen::Vector3f::Ones()) * 0.5f + Eigen::Vector3f::Constant(0.5f);
      alpha = 1.0f;
    }
    const size_t n = ring.points.size();
    for (size_t k = 0; k < n; ++k)
      for (const Vec3& p : {ring.points[k], ring.points[(k + 1) % n]})
        out.insert(out.end(), {float(p.x()), float(p.y()), float(p.z()), c.x(), c.y(), c.z(), alpha});
  }
  return out;
}

}  // namespace zoo::ui
