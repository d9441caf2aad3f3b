#include "zoo/primitives.h"

#include <cmath>
#include <vector>

#include "zoo/error.h"

namespace zoo {

namespace {
Mesh from_lists(const std::vector<Vec3>& v, const std::vector<Eigen::Vector3i>& f) {
  Mesh m;
  m.V.resize(static_cast<Eigen::Index>(v.size()), 3);
  m.F.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (size_t i = 0; i < v.size(); ++i) m.V.row(static_cast<Eigen::Index>(i)) = v[i].transpose();
  for (size_t i = 0; i < f.size(); ++i) m.F.row(static_cast<Eigen::Index>(i)) = f[i].transpose();
  return m;
}
}  // namespace

Mesh make_box(const Vec3& size, int n) {
  if (n < 1) throw InvalidInput("make_box: n must be >= 1");
  std::vector<Vec3> v;
  std::vector<Eigen::Vector3i> f;
  // Build each of the 6 faces as a grid, then weld coincident vertices by exact lattice key.
  const Vec3 h = 0.5 * size;
  auto key = [n](const Eigen::Vector3i& g) { return (g.x() * (n + 1) + g.y()) * (n + 1) + g.z(); };
  std::vector<int> index_of((n + 1) * (n + 1) * (n + 1), -1);
  auto vertex = [&](const Eigen::Vector3i& g) {
    int& idx = index_of[key(g)];
    if (idx < 0) {
      idx = static_cast<int>(v.size());
      v.push_back(Vec3(-h.x() + size.x() * g.x() / n, -h.y() + size.y() * g.y() / n, -h.z() + size.z() * g.z() / n));
    }
    return idx;
  };
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      for (int a = 0; a < n; ++a) {
        for (int b = 0; b < n; ++b) {
          int q[4];
          const int du[4] = {0, 1, 1, 0}, dw[4] = {0, 0, 1, 1};
          for (int k = 0; k < 4; ++k) {
            Eigen::Vector3i g;
            g[axis] = side * n;
            g[u] = a + du[k];
            g[w] = b + dw[k];
            q[k] = vertex(g);
          }
          // Outward orientation: (u, w, axis) is right-handed, so CCW in (u, w) faces +axis.
          if (side == 1) {
            f.emplace_back(q[0], q[1], q[2]);
            f.emplace_back(q[0], q[2], q[3]);
          } else {
            f.emplace_back(q[0], q[2], q[1]);
            f.emplace_back(q[0], q[3], q[2]);
          }
        }
      }
    }
  }
  return from_lists(v, f);
}

Mesh make_cylinder(double radius, double length, int rings, int segments) {
  if (rings < 1 || segments < 3) throw InvalidInput("make_cylinder: need rings >= 1 and segments >= 3");
  std::vector<Vec3> v;
  std::vector<Eigen::Vector3i> f;
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const double t = 2.0 * M_PI * s / segments;
      v.emplace_back(radius * std::cos(t), radius * std::sin(t), length * r / rings);
    }
  const int bottom = static_cast<int>(v.size());
  v.emplace_back(0, 0, 0);
  const int top = static_cast<int>(v.size());
  v.emplace_back(0, 0, length);
  auto id = [segments](int r, int s) { return r * segments + (s % segments); };
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      f.emplace_back(id(r, s), id(r, s + 1), id(r + 1, s + 1));
      f.emplace_back(id(r, s), id(r + 1, s + 1), id(r + 1, s));
    }
  for (int s = 0; s < segments; ++s) {
    f.emplace_back(bottom, id(0, s + 1), id(0, s));
    f.emplace_back(top, id(rings, s), id(rings, s + 1));
  }
  return from_lists(v, f);
}

Mesh make_sphere(double radius, int stacks, int slices) {
  if (stacks < 2 || slices < 3) throw InvalidInput("make_sphere: need stacks >= 2 and slices >= 3");
  std::vector<Vec3> v;
  std::vector<Eigen::Vector3i> f;
  v.emplace_back(0, 0, -radius);
  for (int i = 1; i < stacks; ++i) {
    const double phi = M_PI * i / stacks - M_PI / 2;
    for (int j = 0; j < slices; ++j) {
      const double t = 2.0 * M_PI * j / slices;
      v.emplace_back(radius * std::cos(phi) * std::cos(t), radius * std::cos(phi) * std::sin(t),
                     radius * std::sin(phi));
    }
  }
  v.emplace_back(0, 0, radius);
  const int north = static_cast<int>(v.size()) - 1;
  auto id = [slices](int i, int j) { return 1 + (i - 1) * slices + (j % slices); };
  for (int j = 0; j < slices; ++j) f.emplace_back(0, id(1, j + 1), id(1, j));
  for (int i = 1; i < stacks - 1; ++i)
    for (int j = 0; j < slices; ++j) {
      f.emplace_back(id(i, j), id(i, j + 1), id(i + 1, j + 1));
      f.emplace_back(id(i, j), id(i + 1, j + 1), id(i + 1, j));
    }
  for (int j = 0; j < slices; ++j) f.emplace_back(north, id(stacks - 1, j), id(stacks - 1, j + 1));
  return from_lists(v, f);
}

}  // namespace zoo
