#pragma once
// Internal (not installed): one vertex's influences as an editable list, and the normalisation rules every
// weight tool and the weight brush share (weight_tools.h, weight_brush.h):
//   - locked bones keep their weight; only the unlocked influences are rescaled so the row sums to 1;
//   - at most K influences: the smallest unlocked ones (never the bone being edited) are dropped first;
//   - a weight that cannot go anywhere else (no other unlocked influence) stays on the edited bone.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "zoo/skin_weights.h"

namespace zoo::detail {

struct WeightRow {
  static constexpr int kCapacity = 2 * kMaxInfluences;
  int n = 0;
  std::array<int, kCapacity> bone{};
  std::array<double, kCapacity> weight{};

  int find(int b) const {
    for (int k = 0; k < n; ++k)
      if (bone[k] == b) return k;
    return -1;
  }
  double get(int b) const {
    const int k = find(b);
    return k < 0 ? 0.0 : weight[k];
  }
  void remove(int k) {
    bone[k] = bone[n - 1], weight[k] = weight[n - 1];
    --n;
  }
  /// Adds w to bone b (inserting it); false if the row is full.
  bool add(int b, double w) {
    const int k = find(b);
    if (k >= 0) return weight[k] += w, true;
    if (n == kCapacity) return false;
    bone[n] = b, weight[n] = w, ++n;
    return true;
  }
};

inline bool is_locked(const std::vector<char>& locked, int b) {
  return b >= 0 && b < static_cast<int>(locked.size()) && locked[b] != 0;
}

inline WeightRow read_row(const SkinWeights& w, int i) {
  WeightRow r;
  for (int s = 0; s < w.influences; ++s)
    if (w.weight(i, s) > 0) r.add(w.bone(i, s), w.weight(i, s));
  return r;
}

/// Writes the row sorted by descending weight (ties by bone), padded with bone 0 / weight 0. The row must
/// have at most w.influences entries.
inline void write_row(SkinWeights& w, int i, WeightRow r) {
  std::array<int, WeightRow::kCapacity> order{};
  for (int k = 0; k < r.n; ++k) order[k] = k;
  std::sort(order.begin(), order.begin() + r.n, [&r](int a, int b) {
    return r.weight[a] > r.weight[b] || (r.weight[a] == r.weight[b] && r.bone[a] < r.bone[b]);
  });
  for (int s = 0; s < w.influences; ++s) {
    w.bone(i, s) = s < r.n ? r.bone[order[s]] : 0;
    w.weight(i, s) = s < r.n ? r.weight[order[s]] : 0.0;
  }
}

inline bool same_row(const SkinWeights& w, int i, const WeightRow& r) {
  const WeightRow o = read_row(w, i);
  if (o.n != r.n) return false;
  for (int k = 0; k < r.n; ++k)
    if (o.get(r.bone[k]) != r.weight[k]) return false;
  return true;
}

/// Drops entries <= 0, then the smallest unlocked entries other than `keep` until at most K remain (locked
/// ones last, counted in *forced).
inline void enforce_limit(WeightRow& r, int K, const std::vector<char>& locked, int keep = -1, int* dropped = nullptr,
                          int* forced = nullptr, int keep2 = -1) {
  for (int k = r.n - 1; k >= 0; --k)
    if (!(r.weight[k] > 0)) r.remove(k);
  while (r.n > K) {
    int worst = -1;
    for (int pass = 0; pass < 2 && worst < 0; ++pass)
      for (int k = 0; k < r.n; ++k) {
        if (r.bone[k] == keep || r.bone[k] == keep2 || (pass == 0 && is_locked(locked, r.bone[k]))) continue;
        if (worst < 0 || r.weight[k] < r.weight[worst]) worst = k;
      }
    if (worst < 0) worst = r.find(keep2) >= 0 ? r.find(keep2) : r.find(keep);
    if (is_locked(locked, r.bone[worst]) && forced) ++*forced;
    r.remove(worst);
    if (dropped) ++*dropped;
  }
}

/// Rescales the unlocked entries so the row sums to 1, at most K entries. Where that is impossible (no
/// unlocked weight, or locked weights above 1) the locked entries are rescaled too (counted in *forced).
/// False for a row with no weight at all.
inline bool normalize_row(WeightRow& r, int K, const std::vector<char>& locked, int* dropped = nullptr,
                          int* forced = nullptr) {
  enforce_limit(r, K, locked, -1, dropped, forced);
  double L = 0, U = 0;
  for (int k = 0; k < r.n; ++k) (is_locked(locked, r.bone[k]) ? L : U) += r.weight[k];
  if (r.n == 0) return false;
  if (U > 0 && L <= 1) {
    const double s = (1 - L) / U;
    for (int k = 0; k < r.n; ++k)
      if (!is_locked(locked, r.bone[k])) r.weight[k] *= s;
  } else {
    const double s = 1 / (L + U);
    if (std::abs(L + U - 1) > 1e-12 && forced) ++*forced;
    for (int k = 0; k < r.n; ++k) r.weight[k] *= s;
  }
  enforce_limit(r, K, locked);  // entries scaled to zero
  return true;
}

/// Sets `count` distinct unlocked bones (1 or 2: a bone and its mirror twin) to their values at once, the
/// other unlocked influences absorbing the difference in proportion to their weights (locked ones untouched),
/// at most K influences (the smallest other unlocked ones dropped, their weight going to the rest). Values
/// are clamped to [0, 1]; if together they exceed 1 − locked sum they are scaled down to fit; if no other
/// unlocked influence can take the remainder, the set bones share it in proportion (equally if all are 0).
/// False (row unchanged) if a bone is locked or cannot be added (K locked influences).
inline bool set_bone_weights(WeightRow& r, const int* bones, const double* values, int count, int K,
                             const std::vector<char>& locked) {
  auto is_set = [&](int b) {
    for (int c = 0; c < count; ++c)
      if (bones[c] == b) return true;
    return false;
  };
  for (int c = 0; c < count; ++c)
    if (is_locked(locked, bones[c]) || !std::isfinite(values[c])) return false;
  WeightRow t = r;
  double L = 0;
  for (int k = 0; k < t.n; ++k)
    if (is_locked(locked, t.bone[k])) L += t.weight[k];
  const double avail = std::max(0.0, 1.0 - L);
  double v[2] = {0, 0}, S = 0;
  for (int c = 0; c < count; ++c) S += v[c] = std::clamp(values[c], 0.0, 1.0);
  if (S > avail) {
    for (int c = 0; c < count; ++c) v[c] *= avail / S;
    S = avail;
  }
  for (int c = 0; c < count; ++c) {
    const int kb = t.find(bones[c]);
    if (kb >= 0) t.remove(kb);
  }
  // The K limit first (dropping the smallest others), so that the others' rescaling below sees the survivors.
  for (int c = 0; c < count; ++c)
    if (v[c] > 0 && !t.add(bones[c], v[c])) return false;
  const int keep2 = count > 1 ? bones[1] : -1;
  enforce_limit(t, K, locked, bones[0], nullptr, nullptr, keep2);
  for (int c = 0; c < count; ++c)
    if (v[c] > 0 && t.find(bones[c]) < 0) return false;
  double O = 0;
  for (int k = 0; k < t.n; ++k)
    if (!is_set(t.bone[k]) && !is_locked(locked, t.bone[k])) O += t.weight[k];
  const double rem = avail - S;
  if (O > 0) {
    for (int k = 0; k < t.n; ++k)
      if (!is_set(t.bone[k]) && !is_locked(locked, t.bone[k])) t.weight[k] *= rem / O;
  } else if (rem > 0) {  // nothing else can take it: the set bones share it
    for (int c = 0; c < count; ++c) {
      const double share = S > 0 ? v[c] / S : 1.0 / count;
      if (t.find(bones[c]) < 0 && !t.add(bones[c], 0)) return false;
      t.weight[t.find(bones[c])] = v[c] + rem * share;
    }
  }
  enforce_limit(t, K, locked, bones[0], nullptr, nullptr, keep2);
  if (t.n == 0) return false;
  r = t;
  return true;
}

inline bool set_bone_weight(WeightRow& r, int b, double value, int K, const std::vector<char>& locked) {
  return set_bone_weights(r, &b, &value, 1, K, locked);
}

}  // namespace zoo::detail
