#pragma once
// Internal (not installed): the one-ring neighbours of every vertex of a triangle mesh, compressed (CSR).
#include <algorithm>
#include <vector>

#include "zoo/mesh.h"

namespace zoo::detail {

struct VertexAdjacency {
  std::vector<int> start;      // #V + 1 offsets into `neighbour`
  std::vector<int> neighbour;  // sorted, unique per vertex

  explicit VertexAdjacency(int nv, const Triangles& F) {
    std::vector<int> count(static_cast<size_t>(nv) + 1, 0);
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      for (int k = 0; k < 3; ++k) count[static_cast<size_t>(F(f, k)) + 1] += 2;
    for (int i = 0; i < nv; ++i) count[static_cast<size_t>(i) + 1] += count[static_cast<size_t>(i)];
    std::vector<int> raw(static_cast<size_t>(count[static_cast<size_t>(nv)]));
    std::vector<int> fill(count.begin(), count.end() - 1);
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = F(f, k);
        raw[static_cast<size_t>(fill[a]++)] = F(f, (k + 1) % 3);
        raw[static_cast<size_t>(fill[a]++)] = F(f, (k + 2) % 3);
      }
    start.assign(static_cast<size_t>(nv) + 1, 0);
    neighbour.reserve(raw.size() / 2);
    for (int i = 0; i < nv; ++i) {
      auto b = raw.begin() + count[i], e = raw.begin() + count[static_cast<size_t>(i) + 1];
      std::sort(b, e);
      e = std::unique(b, e);
      for (auto it = b; it != e; ++it)
        if (*it != i) neighbour.push_back(*it);
      start[static_cast<size_t>(i) + 1] = static_cast<int>(neighbour.size());
    }
  }
  int begin(int i) const { return start[static_cast<size_t>(i)]; }
  int end(int i) const { return start[static_cast<size_t>(i) + 1]; }
};

}  // namespace zoo::detail
