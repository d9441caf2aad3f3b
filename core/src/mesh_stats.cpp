#include "zoo/mesh_stats.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

#include "zoo/cotangent.h"
#include "zoo/error.h"

namespace zoo {

namespace {

class UnionFind {
 public:
  explicit UnionFind(size_t n) : parent_(n), size_(n, 1) { std::iota(parent_.begin(), parent_.end(), 0); }
  int find(int x) {
    while (parent_[static_cast<size_t>(x)] != x) {
      parent_[static_cast<size_t>(x)] = parent_[static_cast<size_t>(parent_[static_cast<size_t>(x)])];
      x = parent_[static_cast<size_t>(x)];
    }
    return x;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (size_[static_cast<size_t>(a)] < size_[static_cast<size_t>(b)]) std::swap(a, b);
    parent_[static_cast<size_t>(b)] = a;
    size_[static_cast<size_t>(a)] += size_[static_cast<size_t>(b)];
  }

 private:
  std::vector<int> parent_;
  std::vector<int> size_;
};

struct HalfEdge {
  uint64_t key;  // (min << 32) | max
  int face;
  bool forward;  // traversed from the smaller to the larger index
};

/// Number of distinct roots among the marked elements.
int count_roots(UnionFind& uf, const std::vector<char>& marked) {
  std::vector<char> is_root(marked.size(), 0);
  int n = 0;
  for (size_t i = 0; i < marked.size(); ++i)
    if (marked[i]) {
      const int r = uf.find(static_cast<int>(i));
      if (!is_root[static_cast<size_t>(r)]) {
        is_root[static_cast<size_t>(r)] = 1;
        ++n;
      }
    }
  return n;
}

}  // namespace

MeshStats compute_mesh_stats(const Mesh& mesh) {
  const Points& V = mesh.V;
  const Triangles& F = mesh.F;
  const int nv = static_cast<int>(V.rows());
  const int nf = static_cast<int>(F.rows());
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      if (F(f, k) < 0 || F(f, k) >= nv)
        throw InvalidInput("mesh statistics: triangle " + std::to_string(f) + " refers to vertex " +
                           std::to_string(F(f, k)) + ", but there are only " + std::to_string(nv) + " vertices");
  MeshStats s;
  s.vertices = nv;
  s.faces = nf;
  if (nv > 0) {
    s.bbox_min = V.colwise().minCoeff().transpose();
    s.bbox_max = V.colwise().maxCoeff().transpose();
    s.bbox_diagonal = (s.bbox_max - s.bbox_min).norm();
  }

  auto repeats = [&](int f) { return F(f, 0) == F(f, 1) || F(f, 1) == F(f, 2) || F(f, 0) == F(f, 2); };
  auto corner_at = [&](int f, int v) {  // corner index 3f + k of vertex v in face f
    return 3 * f + (F(f, 0) == v ? 0 : F(f, 1) == v ? 1 : 2);
  };

  // Degenerate faces and isolated vertices.
  std::vector<char> used(static_cast<size_t>(nv), 0);
  for (int f = 0; f < nf; ++f) {
    const Vec3 a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const double l2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    if (repeats(f) || !((b - a).cross(c - a).norm() > 1e-12 * l2)) ++s.degenerate_faces;
    for (int k = 0; k < 3; ++k) used[static_cast<size_t>(F(f, k))] = 1;
  }
  s.isolated_vertices = static_cast<int>(std::count(used.begin(), used.end(), 0));

  // Edges by sorting half-edges: a counting sort by the smaller vertex index, then an insertion sort of each
  // (small) bucket by the larger index. Linear in F and cache-friendly.
  std::vector<int> bucket(static_cast<size_t>(nv) + 1, 0);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int u = F(f, k), w = F(f, (k + 1) % 3);
      if (u != w) ++bucket[static_cast<size_t>(std::min(u, w)) + 1];
    }
  for (int v = 0; v < nv; ++v) bucket[static_cast<size_t>(v) + 1] += bucket[static_cast<size_t>(v)];
  std::vector<HalfEdge> he(static_cast<size_t>(bucket[static_cast<size_t>(nv)]));
  {
    std::vector<int> fill(bucket.begin(), bucket.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) {
        const int u = F(f, k), w = F(f, (k + 1) % 3);
        if (u == w) continue;
        const uint64_t lo = static_cast<uint32_t>(std::min(u, w)), hi = static_cast<uint32_t>(std::max(u, w));
        he[static_cast<size_t>(fill[lo]++)] = {(lo << 32) | hi, f, u < w};
      }
  }
  for (int v = 0; v < nv; ++v) {
    const auto first = he.begin() + bucket[static_cast<size_t>(v)],
               last = he.begin() + bucket[static_cast<size_t>(v) + 1];
    for (auto it = first + (first != last); it < last; ++it)  // insertion sort by (key, face)
      for (auto jt = it;
           jt > first && (jt->key < (jt - 1)->key || (jt->key == (jt - 1)->key && jt->face < (jt - 1)->face)); --jt)
        std::iter_swap(jt, jt - 1);
  }

  UnionFind corners(3 * static_cast<size_t>(nf));  // corners connected across edges, per vertex: the fans
  UnionFind boundary(static_cast<size_t>(nv));
  std::vector<char> on_boundary(static_cast<size_t>(nv), 0), non_manifold(static_cast<size_t>(nv), 0);
  for (size_t i = 0; i < he.size();) {
    size_t j = i + 1;
    while (j < he.size() && he[j].key == he[i].key) ++j;
    const int count = static_cast<int>(j - i);
    const int a = static_cast<int>(he[i].key >> 32), b = static_cast<int>(he[i].key & 0xffffffffu);
    ++s.edges;
    if (count == 1) {
      ++s.boundary_edges;
      on_boundary[static_cast<size_t>(a)] = on_boundary[static_cast<size_t>(b)] = 1;
      boundary.unite(a, b);
    } else if (count > 2) {
      ++s.non_manifold_edges;
      non_manifold[static_cast<size_t>(a)] = non_manifold[static_cast<size_t>(b)] = 1;
    } else if (he[i].forward == he[i + 1].forward) {
      ++s.orientation_conflicts;
    }
    if (count >= 2) {
      const int f0 = he[i].face;
      if (!repeats(f0))
        for (size_t k = i + 1; k < j; ++k) {
          const int fk = he[k].face;
          if (repeats(fk) || fk == f0) continue;
          corners.unite(corner_at(f0, a), corner_at(fk, a));
          corners.unite(corner_at(f0, b), corner_at(fk, b));
        }
    }
    i = j;
  }
  s.boundary_loops = count_roots(boundary, on_boundary);

  // Fans per vertex.
  std::vector<int> first_fan(static_cast<size_t>(nv), -1);
  for (int f = 0; f < nf; ++f) {
    if (repeats(f)) continue;
    for (int k = 0; k < 3; ++k) {
      const size_t v = static_cast<size_t>(F(f, k));
      const int r = corners.find(3 * f + k);
      if (first_fan[v] < 0)
        first_fan[v] = r;
      else if (first_fan[v] != r)
        non_manifold[v] = 1;
    }
  }
  s.non_manifold_vertices = static_cast<int>(std::count(non_manifold.begin(), non_manifold.end(), 1));

  // Components through shared vertices.
  UnionFind comp(static_cast<size_t>(nv));
  for (int f = 0; f < nf; ++f) {
    comp.unite(F(f, 0), F(f, 1));
    comp.unite(F(f, 0), F(f, 2));
  }
  s.connected_components = count_roots(comp, used);

  s.euler_characteristic = nv - s.edges + nf;
  if (s.non_manifold_edges == 0 && s.non_manifold_vertices == 0 && nf > 0) {
    const int twice = 2 * s.connected_components - (s.euler_characteristic - s.isolated_vertices) - s.boundary_loops;
    s.genus = twice >= 0 && twice % 2 == 0 ? twice / 2 : -1;
  }
  s.negative_cotangent_share = nf > 0 ? negative_cotangent_share(V, F) : 0.0;
  return s;
}

}  // namespace zoo
