#include "zoo/ui/camera.h"

#include <algorithm>
#include <cmath>

namespace zoo::ui {
namespace {

constexpr double kDeg = M_PI / 180.0;

// World frame of the orbit: u = up, f = where the viewer is at yaw 0, s = where the viewer goes for yaw 90°.
// Y up: the zoo meshes (armadillo, bear, ...) face −Z, so the "front" viewer stands at −Z. Z up: Blender's
// front view, from −Y. Positive yaw moves the viewer towards +X in both.
void basis(UpAxis up, Vec3& u, Vec3& f, Vec3& s) {
  if (up == UpAxis::Z) {
    u = Vec3::UnitZ();
    f = -Vec3::UnitY();
  } else {
    u = Vec3::UnitY();
    f = -Vec3::UnitZ();
  }
  s = Vec3::UnitX();
}

}  // namespace

void OrbitCamera::set_up_axis(UpAxis up) { up_ = up; }

void OrbitCamera::frame(const Vec3& center, double radius) {
  yaw_ = 35.0;
  pitch_ = 18.0;
  fit(center, radius);
}

void OrbitCamera::fit(const Vec3& center, double radius) {
  radius_ = (radius > 0 && std::isfinite(radius)) ? radius : 1.0;
  target_ = center.allFinite() ? center : Vec3::Zero();
  // The sphere touches the narrower half-angle of the view (the vertical one for landscape windows), with
  // a 12% margin.
  distance_ = 1.12 * radius_ / std::sin(0.5 * fov_y_ * kDeg);
}

bool OrbitCamera::set_view(const Vec3& target, double distance, double yaw_degrees, double pitch_degrees) {
  if (!target.allFinite() || !std::isfinite(distance) || !(distance > 0) || !std::isfinite(yaw_degrees) ||
      !std::isfinite(pitch_degrees))
    return false;
  target_ = target;
  distance_ = distance;
  yaw_ = std::remainder(yaw_degrees, 360.0);
  pitch_ = std::clamp(pitch_degrees, -89.0, 89.0);
  return true;
}

void OrbitCamera::orbit(double dx_px, double dy_px) {
  yaw_ += 0.35 * dx_px;  // drag right: the camera goes left around the model, which turns to the right
  yaw_ = std::remainder(yaw_, 360.0);
  pitch_ = std::clamp(pitch_ + 0.35 * dy_px, -89.0, 89.0);
}

void OrbitCamera::pan(double dx_px, double dy_px, int viewport_height_px) {
  const double h = std::max(1, viewport_height_px);
  const double world_per_px = 2.0 * distance_ * std::tan(0.5 * fov_y_ * kDeg) / h;
  target_ += (-dx_px * right() + dy_px * up()) * world_per_px;
}

void OrbitCamera::zoom(double steps) {
  distance_ = std::clamp(distance_ * std::pow(0.85, steps), 0.02 * radius_, 50.0 * radius_);
}

void OrbitCamera::set_orbit(double yaw_degrees, double pitch_degrees) {
  yaw_ = std::remainder(yaw_degrees, 360.0);
  pitch_ = std::clamp(pitch_degrees, -89.0, 89.0);
}

Vec3 OrbitCamera::world_up() const { return up_ == UpAxis::Z ? Vec3::UnitZ() : Vec3::UnitY(); }

Vec3 OrbitCamera::eye() const {
  Vec3 u, f, s;
  basis(up_, u, f, s);
  const double y = yaw_ * kDeg, p = pitch_ * kDeg;
  const Vec3 dir = std::cos(p) * (std::cos(y) * f + std::sin(y) * s) + std::sin(p) * u;
  return target_ + distance_ * dir;
}

Vec3 OrbitCamera::forward() const { return (target_ - eye()).normalized(); }

Vec3 OrbitCamera::right() const {
  // Pitch is clamped below 90°, so forward is never parallel to world up.
  return forward().cross(world_up()).normalized();
}

Vec3 OrbitCamera::up() const { return right().cross(forward()); }

double OrbitCamera::near_plane() const { return std::max(distance_ - 4.0 * radius_, 0.01 * distance_); }
double OrbitCamera::far_plane() const { return distance_ + 6.0 * radius_; }

Eigen::Matrix4d OrbitCamera::view() const {
  const Vec3 f = forward(), r = right(), u = up(), e = eye();
  Eigen::Matrix4d V = Eigen::Matrix4d::Identity();
  V.block<1, 3>(0, 0) = r.transpose();
  V.block<1, 3>(1, 0) = u.transpose();
  V.block<1, 3>(2, 0) = -f.transpose();
  V(0, 3) = -r.dot(e);
  V(1, 3) = -u.dot(e);
  V(2, 3) = f.dot(e);
  return V;
}

Eigen::Matrix4d OrbitCamera::projection(double aspect) const {
  if (!(aspect > 0) || !std::isfinite(aspect)) aspect = 1.0;
  const double n = near_plane(), fa = far_plane();
  const double t = 1.0 / std::tan(0.5 * fov_y_ * kDeg);
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = t / aspect;
  P(1, 1) = t;
  P(2, 2) = (fa + n) / (n - fa);
  P(2, 3) = 2.0 * fa * n / (n - fa);
  P(3, 2) = -1.0;
  return P;
}

Ray OrbitCamera::ray(double x, double y, int w, int h) const {
  w = std::max(1, w);
  h = std::max(1, h);
  const double t = std::tan(0.5 * fov_y_ * kDeg);
  const double ndc_x = 2.0 * x / w - 1.0, ndc_y = 1.0 - 2.0 * y / h;
  const double aspect = double(w) / h;
  Ray r;
  r.origin = eye();
  r.direction = (forward() + ndc_x * t * aspect * right() + ndc_y * t * up()).normalized();
  return r;
}

bool OrbitCamera::project(const Vec3& p, int w, int h, Eigen::Vector2d* px, double* depth) const {
  w = std::max(1, w);
  h = std::max(1, h);
  const Vec3 d = p - eye();
  const double z = d.dot(forward());
  if (depth) *depth = z;
  if (z <= 1e-12) return false;
  const double t = std::tan(0.5 * fov_y_ * kDeg);
  const double aspect = double(w) / h;
  const double ndc_x = d.dot(right()) / (z * t * aspect), ndc_y = d.dot(up()) / (z * t);
  if (px) *px = Eigen::Vector2d((ndc_x + 1.0) * 0.5 * w, (1.0 - ndc_y) * 0.5 * h);
  return true;
}

}  // namespace zoo::ui
