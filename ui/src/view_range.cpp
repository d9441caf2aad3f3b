#include "zoo/ui/view_range.h"

#include <cmath>

namespace zoo::ui {
namespace {

bool row_in_range(const Points& P, int r) {
  for (int c = 0; c < P.cols(); ++c)
    if (!(std::abs(P(r, c)) <= kViewLimit)) return false;  // NaN fails too
  return true;
}

}  // namespace

ViewRangeReport view_range(const Points& P) {
  ViewRangeReport r;
  for (int i = 0; i < P.rows(); ++i) {
    if (!row_in_range(P, i)) {
      if (r.beyond++ == 0) r.first = i;
    }
    for (int c = 0; c < P.cols(); ++c)
      if (const double a = std::abs(P(i, c)); std::isfinite(a) && a > r.largest) {
        r.largest = a;
        r.largest_row = i;
      }
  }
  return r;
}

bool in_view_range(const Eigen::Vector3d& p) {
  return std::abs(p.x()) <= kViewLimit && std::abs(p.y()) <= kViewLimit && std::abs(p.z()) <= kViewLimit;
}

bool grow_view_bounds(const Points& P, Eigen::RowVector3d& lo, Eigen::RowVector3d& hi) {
  bool any = false;
  for (int i = 0; i < P.rows(); ++i)
    if (row_in_range(P, i)) {
      lo = lo.cwiseMin(P.row(i));
      hi = hi.cwiseMax(P.row(i));
      any = true;
    }
  return any;
}

}  // namespace zoo::ui
