#include "zoo/surface_refine.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <string>
#include <utility>

#include "zoo/error.h"

namespace zoo {

namespace {
/// 0 at w <= 0.5, 1 at w >= hi, smoothstep in between: how much one bone dominates a vertex.
double dominance_ramp(double w, double hi) {
  const double lo = 0.5;
  hi = std::max(hi, lo + 1e-6);
  if (w <= lo) return 0.0;
  const double t = std::min((w - lo) / (hi - lo), 1.0);
  return t * t * (3 - 2 * t);
}
}  // namespace

std::vector<int> dominated_vertices(const SkinWeights& weights, double threshold) {
  std::vector<int> out;
  for (int i = 0; i < weights.vertex_count(); ++i)
    if (weights.weight(i, 0) >= threshold) out.push_back(i);
  return out;
}

std::vector<double> seam_distances(const Mesh& surface, const SkinWeights& weights) {
  const int n = surface.vertex_count();
  if (weights.vertex_count() != n)
    throw InvalidInput("seam distances: " + std::to_string(weights.vertex_count()) + " weight rows for " +
                       std::to_string(n) + " vertices");
  validate_mesh(surface, "seam distances");  // indices in range, finite positions
  const Triangles& F = surface.F;
  // One-rings as CSR (each triangle's edges both ways; a repeated neighbour is harmless for Dijkstra).
  std::vector<int> start(n + 1, 0), nbr(F.rows() * 6);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) start[F(f, k) + 1] += 2;
  for (int i = 0; i < n; ++i) start[i + 1] += start[i];
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k);
      nbr[fill[a]++] = F(f, (k + 1) % 3);
      nbr[fill[a]++] = F(f, (k + 2) % 3);
    }
  auto top = [&](int i) { return weights.bone(i, 0); };
  // Seams: per unordered pair of top bones, the vertices on an edge between them; each seam's radius.
  std::map<std::pair<int, int>, int> seam_of_pair;
  std::vector<int> seam_of(n, -1);
  std::vector<Vec3> sum;
  std::vector<double> sum_sq, count;
  for (int i = 0; i < n; ++i)
    for (int e = start[i]; e < start[i + 1]; ++e) {
      const int j = nbr[e];
      if (top(i) == top(j)) continue;
      const int bi = top(i), bj = top(j);  // (std::minmax of the calls would refer to dead temporaries)
      auto [it, fresh] = seam_of_pair.try_emplace({std::min(bi, bj), std::max(bi, bj)}, static_cast<int>(sum.size()));
      if (fresh) sum.emplace_back(Vec3::Zero()), sum_sq.push_back(0), count.push_back(0);
      if (seam_of[i] >= 0) continue;  // a vertex on two seams belongs to the first
      const int s = it->second;
      seam_of[i] = s;
      const Vec3 p = surface.V.row(i).transpose();
      sum[s] += p;
      sum_sq[s] += p.squaredNorm();
      count[s] += 1;
    }
  std::vector<double> radius(sum.size());
  double mean_edge = 0;
  for (int i = 0; i < n; ++i)
    for (int e = start[i]; e < start[i + 1]; ++e) mean_edge += (surface.V.row(i) - surface.V.row(nbr[e])).norm();
  mean_edge /= std::max<double>(1.0, static_cast<double>(nbr.size()));
  for (size_t s = 0; s < sum.size(); ++s) {
    const Vec3 c = sum[s] / count[s];
    const double var = sum_sq[s] / count[s] - c.squaredNorm();
    // A seam of a vertex or two has no radius to speak of: a few edge lengths.
    radius[s] = std::max(std::sqrt(std::max(var, 0.0)), 2 * mean_edge);
  }
  // Multi-source Dijkstra, each path's length divided by the radius of the seam it started from.
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> src(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (int i = 0; i < n; ++i)
    if (seam_of[i] >= 0) {
      dist[i] = 0, src[i] = seam_of[i];
      queue.emplace(0.0, i);
    }
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > dist[i]) continue;
    const double inv_r = 1.0 / radius[src[i]];
    for (int e = start[i]; e < start[i + 1]; ++e) {
      const int j = nbr[e];
      const double dj = d + (surface.V.row(i) - surface.V.row(j)).norm() * inv_r;
      if (dj < dist[j]) {
        dist[j] = dj, src[j] = src[i];
        queue.emplace(dj, j);
      }
    }
  }
  return dist;
}

int hold_pinned_bones(const std::vector<Eigen::Isometry3d>& T, const SkinWeights& weights, const Points& rest,
                      Points& skinned, double dominant_weight) {
  std::vector<char> pinned(T.size(), 0);
  int count = 0;
  for (size_t b = 0; b < T.size(); ++b) {
    // Exactly the identity, as the rig sets a pinned bone's transform; a fitted transform never is.
    const bool still = T[b].matrix() == Eigen::Matrix4d::Identity();
    pinned[b] = still;
    count += still;
  }
  if (count == 0 || count == static_cast<int>(T.size())) return 0;
  const int n = static_cast<int>(skinned.rows()), K = weights.influences;
#pragma omp parallel for schedule(static) if (n > 20000)
  for (int i = 0; i < n; ++i) {
    double w = 0;
    for (int k = 0; k < K; ++k) {
      const int b = weights.bone(i, k);
      if (weights.weight(i, k) > 0 && b < static_cast<int>(pinned.size()) && pinned[b])
        w = std::max(w, weights.weight(i, k));
    }
    const double s = dominance_ramp(w, dominant_weight);
    if (s == 0) continue;
    skinned.row(i) = s * rest.row(i) + (1 - s) * skinned.row(i);
  }
  return count;
}

SurfaceRefiner::SurfaceRefiner(const Mesh& surface, const SkinWeights& weights, const SurfaceRefineOptions& options) {
  if (weights.vertex_count() != surface.vertex_count())
    throw InvalidInput("surface refinement: " + std::to_string(weights.vertex_count()) + " weight rows for " +
                       std::to_string(surface.vertex_count()) + " vertices");
  if (!(options.band > 0)) throw InvalidInput("surface refinement: the free band's width must be > 0");
  if (std::isinf(options.band)) {
    held_ = dominated_vertices(weights, options.dominant_weight);
  } else {
    const std::vector<double> d = seam_distances(surface, weights);
    for (int i = 0; i < weights.vertex_count(); ++i)
      if (weights.weight(i, 0) >= options.dominant_weight || d[static_cast<size_t>(i)] >= options.band)
        held_.push_back(i);
  }
  if (held_.empty() && weights.vertex_count() > 0) {
    int best = 0;
    for (int i = 1; i < weights.vertex_count(); ++i)
      if (weights.weight(i, 0) > weights.weight(best, 0)) best = i;
    held_.push_back(best);
  }
  arap_.precompute(surface.V, surface.F, held_, options.arap);
  if (!(options.soft_weight >= 0 && std::isfinite(options.soft_weight)))
    throw InvalidInput("surface refinement: the soft weight must be a finite number >= 0");
  if (options.soft_weight > 0) {
    std::vector<double> s(static_cast<size_t>(weights.vertex_count()));
    for (int i = 0; i < weights.vertex_count(); ++i)
      s[i] = options.soft_weight * dominance_ramp(weights.weight(i, 0), options.dominant_weight);
    arap_.set_soft_weights(s);
    soft_ = true;
  }
  targets_.resize(static_cast<Eigen::Index>(held_.size()), 3);
}

ArapSolveStats SurfaceRefiner::refine(Points& P, int iterations, double tolerance) {
  if (P.rows() != arap_.vertex_count())
    throw InvalidInput("surface refinement: " + std::to_string(P.rows()) + " positions for " +
                       std::to_string(arap_.vertex_count()) + " vertices");
  for (size_t k = 0; k < held_.size(); ++k) targets_.row(static_cast<Eigen::Index>(k)) = P.row(held_[k]);
  if (soft_) arap_.set_soft_targets(P);  // the skinned surface
  return arap_.solve(targets_, P, iterations, tolerance);
}

}  // namespace zoo
