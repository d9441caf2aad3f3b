#pragma once
// A static 3D kd-tree over the rows of a Points matrix: nearest neighbour queries (internal to core).
// Built by median splits on the widest axis (O(n log n)); a query visits O(log n) nodes for well-spread data.
#include <algorithm>
#include <limits>
#include <numeric>
#include <vector>

#include "zoo/mesh.h"

namespace zoo::detail {

class PointKdTree {
 public:
  explicit PointKdTree(const Points& P) : P_(P), index_(static_cast<size_t>(P.rows())) {
    std::iota(index_.begin(), index_.end(), 0);
    axis_.assign(index_.size(), 0);
    if (!index_.empty()) build(0, static_cast<int>(index_.size()));
  }

  /// Index of the point nearest q (-1 for an empty tree); `skip` is excluded (a point's own index); the
  /// squared distance goes to *d2.
  int nearest(const Vec3& q, double* d2 = nullptr, int skip = -1) const {
    int best = -1;
    double best_d2 = std::numeric_limits<double>::infinity();
    if (!index_.empty()) search(0, static_cast<int>(index_.size()), q, skip, best, best_d2);
    if (d2) *d2 = best_d2;
    return best;
  }

 private:
  const Points& P_;
  std::vector<int> index_;
  std::vector<signed char> axis_;  // split axis of the subtree whose middle is at that position

  void build(int lo, int hi) {
    if (hi - lo <= 1) return;
    Vec3 mn = Vec3::Constant(std::numeric_limits<double>::infinity()), mx = -mn;
    for (int i = lo; i < hi; ++i) {
      const Vec3 p = P_.row(index_[static_cast<size_t>(i)]).transpose();
      mn = mn.cwiseMin(p), mx = mx.cwiseMax(p);
    }
    int axis = 0;
    (mx - mn).maxCoeff(&axis);
    const int mid = (lo + hi) / 2;
    std::nth_element(index_.begin() + lo, index_.begin() + mid, index_.begin() + hi,
                     [&](int a, int b) { return P_(a, axis) < P_(b, axis); });
    axis_[static_cast<size_t>(mid)] = static_cast<signed char>(axis);
    build(lo, mid);
    build(mid + 1, hi);
  }

  void search(int lo, int hi, const Vec3& q, int skip, int& best, double& best_d2) const {
    if (hi <= lo) return;
    const int mid = (lo + hi) / 2;
    const int i = index_[static_cast<size_t>(mid)];
    if (i != skip) {
      const double d2 = (P_.row(i).transpose() - q).squaredNorm();
      if (d2 < best_d2) best_d2 = d2, best = i;
    }
    if (hi - lo == 1) return;
    const int axis = axis_[static_cast<size_t>(mid)];
    const double diff = q[axis] - P_(i, axis);
    if (diff < 0) {
      search(lo, mid, q, skip, best, best_d2);
      if (diff * diff < best_d2) search(mid + 1, hi, q, skip, best, best_d2);
    } else {
      search(mid + 1, hi, q, skip, best, best_d2);
      if (diff * diff < best_d2) search(lo, mid, q, skip, best, best_d2);
    }
  }
};

}  // namespace zoo::detail
