#pragma once
// The rotate tool's on-screen gizmo (RotateTool, viewport_tools.h): three rings about the world X, Y and Z axes
// (red, green, blue) and a larger view ring (white) about the view direction, centred on the selected joint,
// a constant size on screen. Pure geometry: the renderer draws the rings as line loops, the tool picks the ring
// under the cursor and turns a drag into an angle.
#include <QPointF>
#include <array>
#include <optional>
#include <vector>

#include "zoo/mesh.h"
#include "zoo/ui/camera.h"
#include "zoo/ui/document.h"

namespace zoo::ui {

struct GizmoRing {
  Axis axis = Axis::None;       ///< X / Y / Z; None = the view ring
  Vec3 normal = Vec3::UnitZ();  ///< rotation axis (unit, world)
  std::vector<Vec3> points;     ///< closed loop, world coordinates
};

struct RotateGizmo {
  Vec3 centre = Vec3::Zero();
  double radius = 1;               ///< world radius of the axis rings (the view ring is 1.2 times larger)
  std::array<GizmoRing, 4> rings;  ///< X, Y, Z, view

  static constexpr double kRadiusPx = 70;  ///< on-screen radius of the axis rings
  static constexpr int kSegments = 72;

  /// The gizmo at `centre` as seen by `cam` in a w by h viewport; nullopt when the centre is behind the camera.
  static std::optional<RotateGizmo> make(const Vec3& centre, const OrbitCamera& cam, int w, int h);

  /// The ring under pixel `p` (within `tolerance_px` of its drawn line; the front half of an axis ring wins
  /// over the back half of another), or nullopt.
  std::optional<Axis> ring_at(const OrbitCamera& cam, int w, int h, const QPointF& p, double tolerance_px = 8) const;
  /// The ring's rotation axis (world).
  Vec3 axis_vector(Axis a) const;
  /// The signed rotation (radians, right-handed about axis_vector(a)) that a drag from `from` to `to` means:
  /// the angle swept about the centre's projection, signed by whether the axis faces the viewer.
  double drag_angle(Axis a, const OrbitCamera& cam, int w, int h, const QPointF& from, const QPointF& to) const;
  /// Line segments for the renderer: x y z r g b a per vertex, two vertices a segment; `active` drawn bright.
  std::vector<float> line_data(std::optional<Axis> active, std::optional<Axis> hovered) const;
};

}  // namespace zoo::ui
