#pragma once
// What the 3D view can draw. The renderer uploads positions as float32 and multiplies them on the GPU, so a
// coordinate beyond ±kViewLimit (or not finite) would be infinite there and the triangles and lines through
// it vanish. Such points are left out of the camera's framing (the camera frames what can be drawn), and the
// document says why in a warning (Document::view_warning, also shown over the view and in the status bar).
#include <Eigen/Core>

#include "zoo/mesh.h"

namespace zoo::ui {

/// Largest |coordinate| the view draws (float32 holds 3.4e38; 1e8 of headroom for the view and projection).
inline constexpr double kViewLimit = 1e30;

/// Points of a set that the view cannot draw: not finite, or a coordinate beyond ±kViewLimit.
struct ViewRangeReport {
  int beyond = 0;        ///< how many rows cannot be drawn
  int first = -1;        ///< the first of them (-1: none)
  double largest = 0;    ///< the largest finite |coordinate| of all rows (0 for an empty set)
  int largest_row = -1;  ///< the row holding it
};
ViewRangeReport view_range(const Points& P);

/// True when every coordinate of p is finite and within ±kViewLimit.
bool in_view_range(const Eigen::Vector3d& p);

/// Grows [lo, hi] by the rows of P that the view can draw; returns whether there was one.
bool grow_view_bounds(const Points& P, Eigen::RowVector3d& lo, Eigen::RowVector3d& hi);

}  // namespace zoo::ui
