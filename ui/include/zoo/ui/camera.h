#pragma once
// The viewport's orbit camera: pure math (no OpenGL), so it is tested without a display.
// Pixel coordinates are the widget's logical pixels, x to the right, y down, origin top-left.
#include <Eigen/Core>

#include "zoo/mesh.h"

namespace zoo::ui {

struct Ray {
  Vec3 origin = Vec3::Zero();
  Vec3 direction = Vec3::UnitZ();  ///< unit length
};

class OrbitCamera {
 public:
  /// World up (Y or Z); the orbit turns around it and the default view looks at the model's front.
  void set_up_axis(UpAxis up);
  UpAxis up_axis() const { return up_; }

  /// Frames a bounding sphere: the default three-quarter view from slightly above, the sphere filling the
  /// view with a margin. `radius` <= 0 is treated as 1.
  void frame(const Vec3& center, double radius);
  /// Like frame() but keeps the current orbit angles.
  void fit(const Vec3& center, double radius);

  /// Left-drag: turns by 0.35 degrees per pixel (pitch clamped to ±89°).
  void orbit(double dx_px, double dy_px);
  /// Middle-drag / Shift+left-drag: the point under the cursor at the target's depth follows the cursor.
  void pan(double dx_px, double dy_px, int viewport_height_px);
  /// Wheel: `steps` > 0 zooms in (each step 15% closer), clamped to [0.02, 50] scene radii.
  void zoom(double steps);

  const Vec3& target() const { return target_; }
  double distance() const { return distance_; }
  double yaw_degrees() const { return yaw_; }
  double pitch_degrees() const { return pitch_; }
  double fov_y_degrees() const { return fov_y_; }
  double scene_radius() const { return radius_; }
  void set_orbit(double yaw_degrees, double pitch_degrees);
  /// Sets the whole view (a saved camera). False, and nothing changes, unless every value is finite and
  /// `distance` > 0; the pitch is clamped to ±89°.
  bool set_view(const Vec3& target, double distance, double yaw_degrees, double pitch_degrees);

  Vec3 eye() const;
  /// Unit vectors of the camera frame in world coordinates.
  Vec3 forward() const;
  Vec3 right() const;
  Vec3 up() const;
  Vec3 world_up() const;
  double near_plane() const;
  double far_plane() const;

  /// 4 by 4 world → eye transform (right-handed, looking down −Z).
  Eigen::Matrix4d view() const;
  /// 4 by 4 OpenGL perspective projection for `aspect` = width / height.
  Eigen::Matrix4d projection(double aspect) const;

  /// World-space ray through pixel (x, y) of a w by h viewport.
  Ray ray(double x, double y, int w, int h) const;
  /// Projects world point `p` into a w by h viewport. Returns false if it is behind the camera.
  /// @param[out] px     pixel position (x right, y down)
  /// @param[out] depth  distance along the view direction (optional)
  bool project(const Vec3& p, int w, int h, Eigen::Vector2d* px, double* depth = nullptr) const;

 private:
  UpAxis up_ = UpAxis::Y;
  Vec3 target_ = Vec3::Zero();
  double distance_ = 4.0;
  double radius_ = 1.0;
  double yaw_ = 35.0;    // degrees, around world up, 0 = looking at the model's front
  double pitch_ = 18.0;  // degrees above the horizon
  double fov_y_ = 35.0;  // degrees
};

}  // namespace zoo::ui
