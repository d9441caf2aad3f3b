// Weight tools (weight_tools.h): normalise, limit, clean, smooth one bone, recompute bone heat for some bones.
// Mirroring is in weight_mirror.cpp; the per-vertex rules in weight_row.h.
#include "zoo/weight_tools.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "vertex_adjacency.h"
#include "weight_row.h"
#include "zoo/error.h"

namespace zoo {

namespace {

using detail::WeightRow;

void check_bone(int bone, int bone_count, const BoneLocks& locked, const char* what) {
  if (bone < 0 || bone >= bone_count)
    throw InvalidInput(std::string(what) + ": bone " + std::to_string(bone) + " out of range (" +
                       std::to_string(bone_count) + " bones)");
  if (detail::is_locked(locked, bone))
    throw InvalidInput(std::string(what) + ": bone " + std::to_string(bone) + " is locked");
}

SkinWeights empty_like(const SkinWeights& w, int K) {
  SkinWeights out;
  out.influences = K;
  out.bone.setZero(w.vertex_count(), K);
  out.weight.setZero(w.vertex_count(), K);
  return out;
}

void finish(WeightToolReport* report, WeightToolReport& r, const std::string& what) {
  r.message = what + ": " + std::to_string(r.vertices_changed) + " vertices changed";
  if (r.influences_dropped) r.message += ", " + std::to_string(r.influences_dropped) + " influences dropped";
  if (r.locked_rescaled)
    r.message += ", " + std::to_string(r.locked_rescaled) + " vertices had only locked influences (rescaled)";
  if (r.locked_skipped) r.message += ", " + std::to_string(r.locked_skipped) + " locked bones left alone";
  if (report) *report = r;
}

// The common loop: each row edited by `edit`, written back, counted.
template <typename Edit>
SkinWeights per_row(const SkinWeights& w, int K, WeightToolReport& r, Edit&& edit) {
  SkinWeights out = empty_like(w, K);
  for (int i = 0; i < w.vertex_count(); ++i) {
    WeightRow row = detail::read_row(w, i);
    edit(i, row);
    detail::write_row(out, i, row);
    r.vertices_changed += !detail::same_row(w, i, row);
  }
  return out;
}

}  // namespace

SkinWeights normalize_weights(const SkinWeights& w, int bone_count, const BoneLocks& locked, WeightToolReport* report) {
  const int K = w.influences;
  if (K < 1 || K > kMaxInfluences || w.bone.rows() != w.weight.rows() || w.bone.cols() != K || w.weight.cols() != K)
    throw InvalidInput("normalise weights: malformed weights (K = " + std::to_string(K) + ")");
  WeightToolReport r;
  SkinWeights out = empty_like(w, K);
  for (int i = 0; i < w.vertex_count(); ++i) {
    WeightRow row;
    for (int s = 0; s < K; ++s) {
      const double x = w.weight(i, s);
      const int b = w.bone(i, s);
      if (!std::isfinite(x) || x < 0)
        throw InvalidInput("normalise weights: vertex " + std::to_string(i) + " has a negative or non-finite weight");
      if (x == 0) continue;
      if (b < 0 || b >= bone_count)
        throw InvalidInput("normalise weights: vertex " + std::to_string(i) + " uses bone " + std::to_string(b) +
                           ", outside 0.." + std::to_string(bone_count - 1));
      row.add(b, x);
    }
    if (!detail::normalize_row(row, K, locked, &r.influences_dropped, &r.locked_rescaled))
      throw InvalidInput("normalise weights: vertex " + std::to_string(i) + " has no weight");
    detail::write_row(out, i, row);
    bool same = true;
    for (int s = 0; s < K; ++s) same = same && out.bone(i, s) == w.bone(i, s) && out.weight(i, s) == w.weight(i, s);
    r.vertices_changed += !same;
  }
  finish(report, r, "normalise all");
  return out;
}

SkinWeights limit_influences(const SkinWeights& w, int bone_count, int K, const BoneLocks& locked,
                             WeightToolReport* report) {
  validate_skin_weights(w, w.vertex_count(), bone_count, "limit total: weights");
  if (K < 1 || K > kMaxInfluences)
    throw InvalidInput("limit total: influences must be 1.." + std::to_string(kMaxInfluences) + ", got " +
                       std::to_string(K));
  WeightToolReport r;
  SkinWeights out = per_row(w, K, r, [&](int, WeightRow& row) {
    if (row.n > K) detail::normalize_row(row, K, locked, &r.influences_dropped, &r.locked_rescaled);
  });
  finish(report, r, "limit total to " + std::to_string(K));
  return out;
}

SkinWeights clean_weights(const SkinWeights& w, int bone_count, double epsilon, const BoneLocks& locked,
                          WeightToolReport* report) {
  validate_skin_weights(w, w.vertex_count(), bone_count, "clean: weights");
  if (!(epsilon >= 0 && epsilon < 1)) throw InvalidInput("clean: epsilon must be in [0, 1)");
  WeightToolReport r;
  SkinWeights out = per_row(w, w.influences, r, [&](int, WeightRow& row) {
    int largest = -1;
    for (int k = 0; k < row.n; ++k)
      if (!detail::is_locked(locked, row.bone[k]) && (largest < 0 || row.weight[k] > row.weight[largest])) largest = k;
    if (largest < 0) return;
    const int keep = row.bone[largest];
    bool dropped = false;
    for (int k = row.n - 1; k >= 0; --k)
      if (row.bone[k] != keep && !detail::is_locked(locked, row.bone[k]) && row.weight[k] < epsilon) {
        row.remove(k);
        ++r.influences_dropped;
        dropped = true;
      }
    if (dropped) detail::normalize_row(row, w.influences, locked, nullptr, &r.locked_rescaled);
  });
  finish(report, r, "clean below " + std::to_string(epsilon));
  return out;
}

SkinWeights smooth_bone_weights(const Mesh& mesh, const SkinWeights& w, int bone_count, int bone, int iterations,
                                double factor, const BoneLocks& locked, WeightToolReport* report) {
  validate_mesh(mesh, "smooth weights: mesh");
  validate_skin_weights(w, mesh.vertex_count(), bone_count, "smooth weights: weights");
  check_bone(bone, bone_count, locked, "smooth weights");
  if (iterations < 1 || iterations > 1000) throw InvalidInput("smooth weights: iterations must be 1..1000");
  if (!(factor > 0 && factor <= 1)) throw InvalidInput("smooth weights: factor must be in (0, 1]");
  const int nv = mesh.vertex_count();
  const detail::VertexAdjacency adj(nv, mesh.F);
  std::vector<double> x(static_cast<size_t>(nv)), y(static_cast<size_t>(nv));
  for (int i = 0; i < nv; ++i) x[i] = detail::read_row(w, i).get(bone);
  for (int it = 0; it < iterations; ++it) {
#pragma omp parallel for schedule(static) if (nv > 8192)
    for (int i = 0; i < nv; ++i) {
      const int b = adj.begin(i), e = adj.end(i);
      if (b == e) {
        y[i] = x[i];
        continue;
      }
      double sum = 0;
      for (int k = b; k < e; ++k) sum += x[static_cast<size_t>(adj.neighbour[static_cast<size_t>(k)])];
      y[i] = (1 - factor) * x[i] + factor * sum / (e - b);
    }
    x.swap(y);
  }
  WeightToolReport r;
  SkinWeights out = per_row(w, w.influences, r, [&](int i, WeightRow& row) {
    if (x[i] != row.get(bone)) detail::set_bone_weight(row, bone, x[i], w.influences, locked);
  });
  finish(report, r, "smooth bone " + std::to_string(bone));
  return out;
}

SkinWeights recompute_bone_heat_for(const Mesh& mesh, const Skeleton& skeleton, const SkinWeights& w,
                                    const std::vector<int>& bones, const BoneHeatOptions& options,
                                    const BoneLocks& locked, const ProgressCallback& progress, WeightToolReport* report,
                                    BoneHeatStats* stats) {
  const int nb = skeleton.bone_count();
  validate_skin_weights(w, mesh.vertex_count(), nb, "recompute bone heat: weights");
  if (bones.empty()) throw InvalidInput("recompute bone heat: no bone selected");
  WeightToolReport r;
  std::vector<char> selected(static_cast<size_t>(nb), 0);
  for (int b : bones) {
    if (b < 0 || b >= nb)
      throw InvalidInput("recompute bone heat: bone " + std::to_string(b) + " out of range (" + std::to_string(nb) +
                         " bones)");
    if (detail::is_locked(locked, b))
      r.locked_skipped += !selected[b];
    else
      selected[b] = 1;
  }
  if (std::find(selected.begin(), selected.end(), 1) == selected.end())
    throw InvalidInput("recompute bone heat: every selected bone is locked");
  BoneHeatOptions opt = options;
  opt.influences = w.influences;
  const SkinWeights heat = compute_bone_heat_weights(mesh, skeleton, opt, progress, stats);
  const int K = w.influences;
  SkinWeights out = per_row(w, K, r, [&](int i, WeightRow& row) {
    const WeightRow h = detail::read_row(heat, i);
    WeightRow t;  // the others (old weights), then the selected (new)
    double L = 0, S = 0, O = 0;
    for (int k = 0; k < row.n; ++k) {
      const int b = row.bone[k];
      if (selected[b]) continue;
      t.add(b, row.weight[k]);
      (detail::is_locked(locked, b) ? L : O) += row.weight[k];
    }
    for (int k = 0; k < h.n; ++k)
      if (selected[h.bone[k]]) t.add(h.bone[k], h.weight[k]), S += h.weight[k];
    const double avail = std::max(0.0, 1 - L);
    if (O > 0 && S <= avail) {  // the others make room
      for (int k = 0; k < t.n; ++k)
        if (!selected[t.bone[k]] && !detail::is_locked(locked, t.bone[k])) t.weight[k] *= (avail - S) / O;
    } else if (S > 0) {  // the selected bones fill what is left
      for (int k = 0; k < t.n; ++k)
        if (selected[t.bone[k]])
          t.weight[k] *= avail / S;
        else if (!detail::is_locked(locked, t.bone[k]))
          t.weight[k] = 0;
    } else {
      return;  // neither old others nor new selected weights here: keep the row
    }
    detail::enforce_limit(t, K, locked, -1, &r.influences_dropped);
    detail::normalize_row(t, K, locked, nullptr, &r.locked_rescaled);
    row = t;
  });
  finish(report, r, "recompute bone heat for " + std::to_string(bones.size()) + " bones");
  if (stats && !stats->message.empty()) r.message += "; " + stats->message;
  if (report) *report = r;
  return out;
}

}  // namespace zoo
