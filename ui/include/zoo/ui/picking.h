#pragma once
// Screen-space picking and constrained dragging (pure math, tested without a display).
#include <optional>

#include "zoo/mesh.h"
#include "zoo/ui/camera.h"
#include "zoo/ui/document.h"

namespace zoo::ui {

/// Default pick radius in logical pixels.
constexpr double kPickRadiusPx = 8.0;

/// The joint whose projection is nearest to pixel `click`, if within `radius_px`; -1 otherwise.
/// Among joints whose projections are within 1.5 px of each other, the one nearest to the camera wins.
/// @param[in] joints  #J by 3 world positions
/// @param[in] camera  view
/// @param[in] w, h    viewport size in logical pixels
/// @param[in] click   pixel (x right, y down)
int pick_joint(const Points& joints, const OrbitCamera& camera, int w, int h, const Eigen::Vector2d& click,
               double radius_px = kPickRadiusPx);

/// Where a point dragged with the mouse goes. Free (Axis::None): it stays in the plane through `anchor`
/// facing the camera. X / Y / Z: it slides on the world axis line through `anchor`.
class DragConstraint {
 public:
  /// @param[in] anchor  world position of the point when the drag starts
  /// @param[in] axis    constraint
  /// @param[in] camera  view at the start (the plane / line is fixed for the whole drag)
  /// @param[in] w, h    viewport size
  /// @param[in] press   pixel where the drag starts (the grab offset is kept, so the point does not jump)
  DragConstraint(const Vec3& anchor, Axis axis, const OrbitCamera& camera, int w, int h, const Eigen::Vector2d& press);

  /// World target for the cursor at `px`; nullopt when the constraint cannot be hit (the ray is parallel
  /// to the plane, or to the axis line, or the hit is behind the camera / absurdly far).
  std::optional<Vec3> target(const OrbitCamera& camera, int w, int h, const Eigen::Vector2d& px) const;

  Axis axis() const { return axis_; }
  const Vec3& anchor() const { return anchor_; }

 private:
  std::optional<Vec3> hit(const Ray& r) const;
  Vec3 anchor_;
  Axis axis_;
  Vec3 normal_;   // plane normal (free drag)
  Vec3 dir_;      // line direction (axis drag)
  double limit_;  // largest allowed displacement from the anchor
  Vec3 grab_offset_ = Vec3::Zero();
  bool valid_ = false;
};

}  // namespace zoo::ui
