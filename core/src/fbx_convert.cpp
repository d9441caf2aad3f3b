// FBX's time and rotation conventions: frames to KTime ticks, Euler XYZ angles (degrees) to and from
// rotation matrices, unwrapped to stay near the previous frame's angles.
#include <cmath>
#include <numbers>

#include "zoo/fbx_export.h"

namespace zoo {

namespace fbx {

std::int64_t frame_to_ticks(double frame, double fps) {
  return std::llround(frame / fps * static_cast<double>(kTicksPerSecond));
}

Eigen::Matrix3d rotation_from_euler_xyz_degrees(const Eigen::Vector3d& d) {
  const double k = std::numbers::pi / 180.0;
  return (Eigen::AngleAxisd(d.z() * k, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(d.y() * k, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(d.x() * k, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d euler_xyz_degrees(const Eigen::Matrix3d& R, const Eigen::Vector3d& near) {
  constexpr double pi = std::numbers::pi;
  const Eigen::Vector3d prev = near * (pi / 180.0);
  // R = Rz(z) Ry(y) Rx(x): R20 = -sin y, R21 = cos y sin x, R22 = cos y cos x, R10 = sin z cos y, R00 = cos z cos y.
  const double cy = std::hypot(R(0, 0), R(1, 0));
  Eigen::Vector3d e;
  e.y() = std::atan2(-R(2, 0), cy);
  const bool gimbal = cy < 1e-9;
  if (!gimbal) {
    e.x() = std::atan2(R(2, 1), R(2, 2));
    e.z() = std::atan2(R(1, 0), R(0, 0));
  } else {
    // Only x - z (y = +90°) or x + z (y = -90°) is defined: keep x where it was.
    e.x() = prev.x();
    if (e.y() > 0)
      e.z() = e.x() - std::atan2(R(0, 1), R(1, 1));
    else
      e.z() = std::atan2(-R(0, 1), R(1, 1)) - e.x();
  }
  auto wrap_near = [&](Eigen::Vector3d c) {
    for (int i = 0; i < 3; ++i) c[i] += 2 * pi * std::round((prev[i] - c[i]) / (2 * pi));
    return c;
  };
  Eigen::Vector3d best = wrap_near(e);
  if (!gimbal) {
    const Eigen::Vector3d alt = wrap_near(Eigen::Vector3d(e.x() + pi, pi - e.y(), e.z() + pi));
    if ((alt - prev).cwiseAbs().sum() < (best - prev).cwiseAbs().sum()) best = alt;
  }
  return best * (180.0 / pi);
}

}  // namespace fbx

}  // namespace zoo
