// The weight brush (weight_brush.h): a grid of the rest vertices, one dab at a time.
#include "zoo/weight_brush.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "enum_names.h"
#include "vertex_adjacency.h"
#include "weight_row.h"
#include "zoo/error.h"

namespace zoo {

namespace {

constexpr detail::EnumName<BrushMode> kBrushModeNames[] = {{BrushMode::Add, "add"},
                                                           {BrushMode::Subtract, "subtract"},
                                                           {BrushMode::Replace, "replace"},
                                                           {BrushMode::Smooth, "smooth"},
                                                           {BrushMode::Blur, "blur"}};
constexpr detail::EnumName<BrushFalloff> kBrushFalloffNames[] = {
    {BrushFalloff::Smooth, "smooth"}, {BrushFalloff::Linear, "linear"}, {BrushFalloff::Constant, "constant"}};

constexpr int kMaxGridDim = 1024;

double falloff(BrushFalloff f, double d, double radius) {
  const double t = std::clamp(1.0 - d / radius, 0.0, 1.0);
  switch (f) {
    case BrushFalloff::Smooth: return t * t * (3 - 2 * t);
    case BrushFalloff::Linear: return t;
    case BrushFalloff::Constant: return d <= radius ? 1.0 : 0.0;
  }
  return t;
}

}  // namespace

const char* brush_mode_name(BrushMode m) { return detail::enum_name(kBrushModeNames, m); }
const char* brush_falloff_name(BrushFalloff f) { return detail::enum_name(kBrushFalloffNames, f); }
std::optional<BrushMode> brush_mode_from_name(std::string_view name) {
  return detail::enum_value(kBrushModeNames, name);
}
std::optional<BrushFalloff> brush_falloff_from_name(std::string_view name) {
  return detail::enum_value(kBrushFalloffNames, name);
}

WeightBrush::WeightBrush(const Mesh& mesh, const Skeleton& skeleton, const std::optional<SymmetryPlane>& plane)
    : V_(mesh.V), bones_(skeleton.bone_count()) {
  validate_mesh(mesh, "weight brush: mesh");
  const int nv = mesh.vertex_count();
  // Grid.
  Vec3 hi = Vec3::Zero();
  if (nv > 0) lo_ = V_.colwise().minCoeff().transpose(), hi = V_.colwise().maxCoeff().transpose();
  const double diag = (hi - lo_).norm();
  cell_ = diag > 0 ? diag / std::max(1.0, std::cbrt(nv / 2.0)) : 1.0;
  for (int a = 0; a < 3; ++a)
    dim_[a] = std::clamp(static_cast<int>(std::floor((hi[a] - lo_[a]) / cell_)) + 1, 1, kMaxGridDim);
  const size_t cells = static_cast<size_t>(dim_[0]) * dim_[1] * dim_[2];
  cell_start_.assign(cells + 1, 0);
  std::vector<int> cell_of(static_cast<size_t>(nv));
  auto coord = [&](double x, int a) {
    return std::clamp(static_cast<int>(std::floor((x - lo_[a]) / cell_)), 0, dim_[a] - 1);
  };
  for (int i = 0; i < nv; ++i) {
    const int cx = coord(V_(i, 0), 0), cy = coord(V_(i, 1), 1), cz = coord(V_(i, 2), 2);
    cell_of[i] = (cz * dim_[1] + cy) * dim_[0] + cx;
    ++cell_start_[static_cast<size_t>(cell_of[i]) + 1];
  }
  for (size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_vertex_.resize(static_cast<size_t>(nv));
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (int i = 0; i < nv; ++i) cell_vertex_[static_cast<size_t>(fill[static_cast<size_t>(cell_of[i])]++)] = i;
  // One-ring.
  detail::VertexAdjacency adj(nv, mesh.F);
  adj_start_ = std::move(adj.start);
  adj_ = std::move(adj.neighbour);
  // Mirror.
  if (plane) {
    mirror_vertex_ = mirror_vertex_map(V_, *plane);
    twin_bone_ = mirror_bone_map(skeleton, *plane);
  }
  for (int s = 0; s < 2; ++s) acc_[s].assign(static_cast<size_t>(nv), 0.0), cnt_[s].assign(static_cast<size_t>(nv), 0);
}

std::vector<int> WeightBrush::vertices_within(const Vec3& centre, double radius, std::vector<double>* distance) const {
  std::vector<int> out;
  if (distance) distance->clear();
  if (!(radius >= 0) || !centre.allFinite() || V_.rows() == 0) return out;
  int c0[3], c1[3];
  for (int a = 0; a < 3; ++a) {
    const double lo = std::floor((centre[a] - radius - lo_[a]) / cell_),
                 hi = std::floor((centre[a] + radius - lo_[a]) / cell_);
    if (hi < 0 || lo > dim_[a] - 1) return out;
    c0[a] = static_cast<int>(std::max(lo, 0.0));
    c1[a] = static_cast<int>(std::min(hi, static_cast<double>(dim_[a] - 1)));
  }
  const double r2 = radius * radius;
  std::vector<std::pair<int, double>> hits;
  for (int z = c0[2]; z <= c1[2]; ++z)
    for (int y = c0[1]; y <= c1[1]; ++y)
      for (int x = c0[0]; x <= c1[0]; ++x) {
        const size_t c = static_cast<size_t>((z * dim_[1] + y) * dim_[0] + x);
        for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
          const int i = cell_vertex_[static_cast<size_t>(k)];
          const double d2 = (V_.row(i).transpose() - centre).squaredNorm();
          if (d2 <= r2) hits.emplace_back(i, d2);
        }
      }
  std::sort(hits.begin(), hits.end());
  out.reserve(hits.size());
  if (distance) distance->reserve(hits.size());
  for (const auto& [i, d2] : hits) {
    out.push_back(i);
    if (distance) distance->push_back(std::sqrt(d2));
  }
  return out;
}

double WeightBrush::weight_of(const SkinWeights& w, int vertex, int bone) {
  if (vertex < 0 || vertex >= w.vertex_count()) return 0;
  for (int s = 0; s < w.influences; ++s)
    if (w.bone(vertex, s) == bone && w.weight(vertex, s) > 0) return w.weight(vertex, s);
  return 0;
}

const std::vector<int>& WeightBrush::dab(SkinWeights& w, const Vec3& centre, const BrushSettings& s) {
  const int nv = static_cast<int>(V_.rows());
  if (w.vertex_count() != nv || w.influences < 1 || w.influences > kMaxInfluences || w.bone.rows() != nv ||
      w.bone.cols() != w.influences || w.weight.cols() != w.influences)
    throw InvalidInput("weight brush: the weights are for " + std::to_string(w.vertex_count()) +
                       " vertices, the mesh has " + std::to_string(nv));
  if (s.bone < 0 || s.bone >= bones_)
    throw InvalidInput("weight brush: bone " + std::to_string(s.bone) + " out of range (" + std::to_string(bones_) +
                       " bones)");
  if (!(s.radius > 0) || !std::isfinite(s.radius)) throw InvalidInput("weight brush: the radius must be positive");
  if (!(s.strength >= 0 && s.strength <= 1)) throw InvalidInput("weight brush: the strength must be in [0, 1]");
  if (!(s.value >= 0 && s.value <= 1)) throw InvalidInput("weight brush: the value must be in [0, 1]");
  if (!centre.allFinite()) throw InvalidInput("weight brush: the centre is not finite");
  if (s.mirror && !can_mirror()) throw InvalidInput("weight brush: X-mirror needs a symmetry plane");
  changed_.clear();
  if (detail::is_locked(s.locked, s.bone)) return changed_;  // a locked bone is not painted
  region_ = vertices_within(centre, s.radius, &dist_);
  if (region_.empty()) return changed_;
  const int b = s.bone;
  // Blur: the falloff-weighted mean over the dab.
  double blur_mean = 0;
  if (s.mode == BrushMode::Blur) {
    double sw = 0, sx = 0;
    for (size_t k = 0; k < region_.size(); ++k) {
      const double f = falloff(s.falloff, dist_[k], s.radius);
      sw += f, sx += f * weight_of(w, region_[k], b);
    }
    blur_mean = sw > 0 ? sx / sw : 0;
  }
  // New values of bone b at the dab's vertices (slot 0), mirrored onto the twin (slot 1, or slot 0 for a
  // centre bone), from the weights before the dab.
  touched_.clear();
  const int tb = s.mirror ? twin_bone_[static_cast<size_t>(b)] : b;
  auto put = [&](int slot, int i, double x) {
    if (cnt_[0][i] == 0 && cnt_[1][i] == 0) touched_.push_back(i);
    acc_[slot][i] += x;
    ++cnt_[slot][i];
  };
  for (size_t k = 0; k < region_.size(); ++k) {
    const int i = region_[k];
    const double a = s.strength * falloff(s.falloff, dist_[k], s.radius);
    const double old = weight_of(w, i, b);
    double x = old;
    switch (s.mode) {
      case BrushMode::Add: x = std::min(1.0, old + a * s.value); break;
      case BrushMode::Subtract: x = std::max(0.0, old - a * s.value); break;
      case BrushMode::Replace: x = old + a * (s.value - old); break;
      case BrushMode::Smooth: {
        const int e0 = adj_start_[static_cast<size_t>(i)], e1 = adj_start_[static_cast<size_t>(i) + 1];
        if (e1 > e0) {
          double sum = 0;
          for (int e = e0; e < e1; ++e) sum += weight_of(w, adj_[static_cast<size_t>(e)], b);
          x = old + a * (sum / (e1 - e0) - old);
        }
        break;
      }
      case BrushMode::Blur: x = old + a * (blur_mean - old); break;
    }
    put(0, i, x);
    if (s.mirror) {
      const int j = mirror_vertex_[static_cast<size_t>(i)];
      if (j != i || tb != b) put(tb == b ? 0 : 1, j, x);
    }
  }
  // Renormalise each touched vertex (b first, then the twin), reset the scratch.
  for (int i : touched_) {
    detail::WeightRow row = detail::read_row(w, i);
    // b and its twin at once, so the result does not depend on the order (mirror symmetry).
    int bs[2], n = 0;
    double xs[2];
    if (cnt_[0][i] > 0) bs[n] = b, xs[n++] = acc_[0][i] / cnt_[0][i];
    if (cnt_[1][i] > 0) bs[n] = tb, xs[n++] = acc_[1][i] / cnt_[1][i];
    detail::set_bone_weights(row, bs, xs, n, w.influences, s.locked);
    acc_[0][i] = acc_[1][i] = 0;
    cnt_[0][i] = cnt_[1][i] = 0;
    if (detail::same_row(w, i, row)) continue;
    detail::write_row(w, i, row);
    changed_.push_back(i);
  }
  std::sort(changed_.begin(), changed_.end());
  return changed_;
}

}  // namespace zoo
