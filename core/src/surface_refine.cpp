#include "zoo/surface_refine.h"

#include <algorithm>
#include <cmath>
#include <string>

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
  held_ = dominated_vertices(weights, options.dominant_weight);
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
