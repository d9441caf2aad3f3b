#include "zoo/ui/picking.h"

#include <cmath>

namespace zoo::ui {

int pick_joint(const Points& joints, const OrbitCamera& camera, int w, int h, const Eigen::Vector2d& click,
               double radius_px) {
  int best = -1;
  double best_d = radius_px, best_depth = 0;
  for (int j = 0; j < joints.rows(); ++j) {
    Eigen::Vector2d px;
    double depth = 0;
    if (!camera.project(joints.row(j).transpose(), w, h, &px, &depth)) continue;
    const double d = (px - click).norm();
    if (d > radius_px) continue;
    const bool much_nearer = d < best_d - 1.5;
    const bool same_spot_closer_to_camera = std::abs(d - best_d) <= 1.5 && depth < best_depth;
    if (best < 0 || much_nearer || same_spot_closer_to_camera) {
      best = j;
      best_d = d;
      best_depth = depth;
    }
  }
  return best;
}

DragConstraint::DragConstraint(const Vec3& anchor, Axis axis, const OrbitCamera& camera, int w, int h,
                               const Eigen::Vector2d& press)
    : anchor_(anchor), axis_(axis) {
  normal_ = camera.forward();
  dir_ = axis == Axis::X ? Vec3::UnitX() : axis == Axis::Y ? Vec3::UnitY() : Vec3::UnitZ();
  limit_ = 20.0 * std::max(camera.scene_radius(), 1e-9) + (anchor - camera.eye()).norm();
  if (auto g = hit(camera.ray(press.x(), press.y(), w, h))) {
    grab_offset_ = *g - anchor_;
    valid_ = true;
  }
}

std::optional<Vec3> DragConstraint::hit(const Ray& r) const {
  if (axis_ == Axis::None) {
    const double denom = r.direction.dot(normal_);
    if (std::abs(denom) < 1e-9) return std::nullopt;
    const double t = (anchor_ - r.origin).dot(normal_) / denom;
    if (t <= 0) return std::nullopt;
    return r.origin + t * r.direction;
  }
  // Closest point on the line anchor + s·dir to the ray origin + t·direction.
  const Vec3 w0 = anchor_ - r.origin;
  const double b = dir_.dot(r.direction), d = dir_.dot(w0), e = r.direction.dot(w0);
  const double denom = 1.0 - b * b;
  if (denom < 1e-6) return std::nullopt;  // the axis points (almost) at the camera
  const double s = (b * e - d) / denom;
  return anchor_ + s * dir_;
}

std::optional<Vec3> DragConstraint::target(const OrbitCamera& camera, int w, int h, const Eigen::Vector2d& px) const {
  if (!valid_) return std::nullopt;
  auto g = hit(camera.ray(px.x(), px.y(), w, h));
  if (!g) return std::nullopt;
  const Vec3 t = *g - grab_offset_;
  if (!t.allFinite() || (t - anchor_).norm() > limit_) return std::nullopt;
  return t;
}

}  // namespace zoo::ui
