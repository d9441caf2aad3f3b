#include "zoo/cotangent.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "zoo/error.h"

namespace zoo {

namespace {
double safe_cot(const Vec3& a, const Vec3& b) {
  // cot of the angle between a and b = (a·b) / |a×b|, with |a×b| kept >= |a||b| / kMaxCot.
  const double dot = a.dot(b);
  const double cross = a.cross(b).norm();
  const double scale = a.norm() * b.norm();
  if (!(scale > 0) || !std::isfinite(scale)) return 0.0;  // zero-length edge: no angle
  const double s = std::max(cross, scale / kMaxCot);
  return std::clamp(dot / s, -kMaxCot, kMaxCot);
}

struct EdgeWeight {
  int i, j;
  double w;
};

// Undirected edge weights (i < j), merged over all triangles containing the edge.
std::vector<EdgeWeight> merge_edges(const Triangles& F, const CornerMatrix& c) {
  std::vector<EdgeWeight> e;
  e.reserve(static_cast<size_t>(F.rows()) * 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      int i = F(f, (k + 1) % 3), j = F(f, (k + 2) % 3);
      if (i > j) std::swap(i, j);
      e.push_back({i, j, c(f, k)});
    }
  std::sort(e.begin(), e.end(),
            [](const EdgeWeight& a, const EdgeWeight& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  std::vector<EdgeWeight> merged;
  merged.reserve(e.size() / 2 + 1);
  for (const EdgeWeight& x : e) {
    if (!merged.empty() && merged.back().i == x.i && merged.back().j == x.j)
      merged.back().w += x.w;
    else
      merged.push_back(x);
  }
  return merged;
}

std::vector<EdgeWeight> edge_weights(const Points& V, const Triangles& F, bool signed_weights = false) {
  return merge_edges(F, 0.5 * (signed_weights ? stiffness_cotangents(V, F) : corner_cotangents(V, F)));
}
}  // namespace

Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> corner_cotangents(const Points& V, const Triangles& F) {
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> C(F.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = V.row(F(f, k)), q = V.row(F(f, (k + 1) % 3)), r = V.row(F(f, (k + 2) % 3));
      C(f, k) = safe_cot(q - p, r - p);
    }
  return C;
}

Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> stiffness_cotangents(const Points& V, const Triangles& F) {
  // cot of the angle at corner k = (a·b) / |a×b| with a, b its two edges; |a×b| = 2A is the same for the three
  // corners. One denominator per triangle, bounded below relative to its edge lengths, 2A' = max(2A, Σ|e|² /
  // (2 kMaxCot)): then Σ_k ½ cot_k |u_i − u_j|² is (A / A') times the triangle's linear-FEM Dirichlet energy, which
  // is ≥ 0 for any u, so the cotangent Laplacian stays positive semi-definite even with slivers (a bound per
  // corner, with other edge lengths at each corner, breaks that: the triceratops' two slivers made L_ff
  // indefinite), and |cot| <= |a||b| / 2A' <= kMaxCot (|a||b| <= Σ|e|² / 2).
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> C(F.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Vec3 p[3] = {V.row(F(f, 0)), V.row(F(f, 1)), V.row(F(f, 2))};
    const double two_area = (p[1] - p[0]).cross(p[2] - p[0]).norm();
    const double ss = (p[1] - p[0]).squaredNorm() + (p[2] - p[1]).squaredNorm() + (p[0] - p[2]).squaredNorm();
    const double denom = std::max(two_area, 0.5 * ss / kMaxCot);
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
      const double c = a.dot(b) / denom;
      C(f, k) = std::isfinite(c) && denom > 0 ? std::clamp(c, -kMaxCot, kMaxCot) : 0.0;
    }
  }
  return C;
}

const char* weight_policy_name(WeightPolicy p) {
  switch (p) {
    case WeightPolicy::Raw: return "raw";
    case WeightPolicy::Clamped: return "clamped";
    case WeightPolicy::Zero: return "zero";
    case WeightPolicy::PerAngle: return "per-angle";
    case WeightPolicy::IntrinsicDelaunay: return "intrinsic-delaunay";
    case WeightPolicy::Auto: return "auto";
  }
  return "?";
}

WeightPolicy parse_weight_policy(const std::string& name, const std::string& what) {
  for (WeightPolicy p : {WeightPolicy::Raw, WeightPolicy::Clamped, WeightPolicy::Zero, WeightPolicy::PerAngle,
                         WeightPolicy::IntrinsicDelaunay, WeightPolicy::Auto})
    if (name == weight_policy_name(p)) return p;
  throw InvalidInput(what + ": '" + name + "' is not one of raw, clamped, zero, per-angle, intrinsic-delaunay, auto");
}

CornerWeights corner_weights(const Points& V, const Triangles& F, WeightPolicy policy, bool per_angle_bound) {
  CornerWeights out;
  if (policy == WeightPolicy::IntrinsicDelaunay) {
    IntrinsicTriangulation t = intrinsic_delaunay(V, F);
    out.F = std::move(t.F);
    out.c = 0.5 * corner_cotangents_from_lengths(t.length);
    out.flips = t.flips;
  } else {
    out.F = F;
    // Signed weights keep every triangle's stiffness PSD (stiffness_cotangents); the clamping policies make
    // the weights non-negative anyway and keep the per-angle bound.
    const bool signed_weights = !per_angle_bound && (policy == WeightPolicy::Raw || policy == WeightPolicy::Auto);
    out.c = 0.5 * (signed_weights ? stiffness_cotangents(V, F) : corner_cotangents(V, F));
  }
  double* c = out.c.data();
  const size_t nc = static_cast<size_t>(out.c.size());
  switch (policy) {
    case WeightPolicy::Raw:
    case WeightPolicy::Auto: break;
    case WeightPolicy::Clamped: {
      const double floor = clamped_weight_floor(std::vector<double>(c, c + nc));
      for (size_t k = 0; k < nc; ++k) c[k] = std::max(c[k], floor);
      break;
    }
    case WeightPolicy::PerAngle:
    case WeightPolicy::IntrinsicDelaunay:  // negative only where an edge could not be flipped
      for (size_t k = 0; k < nc; ++k) c[k] = std::max(c[k], 0.0);
      break;
    case WeightPolicy::Zero: {
      // Merged weight per edge, then both (all) corners of a negative edge to zero.
      std::vector<EdgeWeight> e = merge_edges(out.F, out.c);
      for (Eigen::Index f = 0; f < out.F.rows(); ++f)
        for (int k = 0; k < 3; ++k) {
          int i = out.F(f, (k + 1) % 3), j = out.F(f, (k + 2) % 3);
          if (i > j) std::swap(i, j);
          const auto at = std::lower_bound(
              e.begin(), e.end(), EdgeWeight{i, j, 0},
              [](const EdgeWeight& a, const EdgeWeight& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
          if (at->w < 0) out.c(f, k) = 0.0;
        }
      break;
    }
  }
  return out;
}

Eigen::SparseMatrix<double> cotangent_laplacian(const Points& V, const Triangles& F, WeightPolicy policy) {
  std::vector<EdgeWeight> e;
  if (policy == WeightPolicy::Clamped) {
    e = edge_weights(V, F);
    std::vector<double> w(e.size());
    for (size_t k = 0; k < e.size(); ++k) w[k] = e[k].w;
    const double floor = clamped_weight_floor(w);
    for (auto& x : e) x.w = std::max(x.w, floor);
  } else {
    const CornerWeights cw = corner_weights(V, F, policy);
    e = merge_edges(cw.F, cw.c);
  }
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(e.size() * 4);
  for (const auto& x : e) {
    t.emplace_back(x.i, x.j, -x.w);
    t.emplace_back(x.j, x.i, -x.w);
    t.emplace_back(x.i, x.i, x.w);
    t.emplace_back(x.j, x.j, x.w);
  }
  Eigen::SparseMatrix<double> L(V.rows(), V.rows());
  L.setFromTriplets(t.begin(), t.end());
  return L;
}

double clamped_weight_floor(const std::vector<double>& weights) {
  double sum = 0;
  size_t count = 0;
  for (double x : weights)
    if (x > 0) sum += x, ++count;
  return count ? kClampRelativeFloor * sum / static_cast<double>(count) : 1e-8;
}

double negative_cotangent_share(const Points& V, const Triangles& F) {
  const std::vector<EdgeWeight> e = edge_weights(V, F);
  if (e.empty()) return 0.0;
  const auto neg = std::count_if(e.begin(), e.end(), [](const EdgeWeight& x) { return x.w < 0; });
  return static_cast<double>(neg) / static_cast<double>(e.size());
}

Eigen::VectorXd barycentric_areas(const Points& V, const Triangles& F) {
  Eigen::VectorXd A = Eigen::VectorXd::Zero(V.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Vec3 a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const double area = 0.5 * (b - a).cross(c - a).norm();
    for (int k = 0; k < 3; ++k) A[F(f, k)] += area / 3.0;
  }
  return A;
}

}  // namespace zoo
