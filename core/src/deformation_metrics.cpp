#include "zoo/deformation_metrics.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "zoo/error.h"
#include "zoo/mesh_raycast.h"
#include "zoo/rigid_fit.h"

namespace zoo {

double triangle_distortion(const Vec3& a0, const Vec3& b0, const Vec3& c0, const Vec3& a1, const Vec3& b1,
                           const Vec3& c1) {
  // Gram matrices of the edge pairs; the squared singular values λ of the Jacobian are the eigenvalues of
  // G0⁻¹ G1: λ₁ + λ₂ = tr(G0⁻¹ G1), λ₁ λ₂ = det G1 / det G0.
  const Vec3 e1 = b0 - a0, e2 = c0 - a0, f1 = b1 - a1, f2 = c1 - a1;
  const double g11 = e1.dot(e1), g12 = e1.dot(e2), g22 = e2.dot(e2);
  const double h11 = f1.dot(f1), h12 = f1.dot(f2), h22 = f2.dot(f2);
  const double det0 = g11 * g22 - g12 * g12;
  if (!(det0 > 1e-300)) return 0.0;
  const double tr = (g22 * h11 - 2 * g12 * h12 + g11 * h22) / det0;
  const double det = std::max(h11 * h22 - h12 * h12, 0.0) / det0;
  const double disc = std::sqrt(std::max(tr * tr - 4 * det, 0.0));
  const double s1 = std::sqrt(std::max(0.5 * (tr + disc), 0.0)), s2 = std::sqrt(std::max(0.5 * (tr - disc), 0.0));
  return std::sqrt(0.5 * ((s1 - 1) * (s1 - 1) + (s2 - 1) * (s2 - 1)));
}

int self_intersections(const Points& V, const Triangles& F, const std::vector<char>* region) {
  const MeshRayCaster rays(Mesh{V, F});
  std::vector<std::pair<int, int>> edges;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      if (a < b && (!region || (*region)[a] || (*region)[b])) edges.emplace_back(a, b);
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  int count = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : count)
  for (size_t e = 0; e < edges.size(); ++e) {
    const auto [a, b] = edges[e];
    const Vec3 pa = V.row(a), d = V.row(b) - V.row(a);
    const double len = d.norm();
    if (!(len > 0)) continue;
    for (const RayHit& h : rays.all_hits(pa, d)) {
      if (h.t >= len) break;
      const int t = h.triangle;
      if (F(t, 0) == a || F(t, 1) == a || F(t, 2) == a || F(t, 0) == b || F(t, 1) == b || F(t, 2) == b) continue;
      ++count;
      break;
    }
  }
  return count;
}

DeformationQuality measure_deformation(const Points& rest, const Points& deformed, const Triangles& F) {
  if (rest.rows() != deformed.rows()) throw InvalidInput("measure_deformation: vertex counts differ");
  const int n = static_cast<int>(rest.rows());
  const int nf = static_cast<int>(F.rows());
  DeformationQuality q;
  // vertex → incident triangles
  std::vector<int> start(n + 1, 0), tris;
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) ++start[F(f, k) + 1];
  for (int i = 0; i < n; ++i) start[i + 1] += start[i];
  tris.resize(start[n]);
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) tris[fill[F(f, k)]++] = f;
  }
  int flipped = 0;
  double area_sum = 0, tri_sum = 0, tri_area = 0, tri_max = 0;
  int area_count = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : flipped, area_sum, area_count, tri_sum, tri_area) \
    reduction(max : tri_max)
  for (int f = 0; f < nf; ++f) {
    const Vec3 a0 = rest.row(F(f, 0)), b0 = rest.row(F(f, 1)), c0 = rest.row(F(f, 2));
    const Vec3 a1 = deformed.row(F(f, 0)), b1 = deformed.row(F(f, 1)), c1 = deformed.row(F(f, 2));
    const Vec3 n0 = (b0 - a0).cross(c0 - a0), n1 = (b1 - a1).cross(c1 - a1);
    const double A0 = 0.5 * n0.norm(), A1 = 0.5 * n1.norm();
    if (A0 > 0) {
      area_sum += std::abs(A1 / A0 - 1.0), ++area_count;
      const double d = triangle_distortion(a0, b0, c0, a1, b1, c1);
      tri_sum += A0 * d, tri_area += A0, tri_max = std::max(tri_max, d);
    }
    if (!(A0 > 0) || !(A1 > 0)) continue;
    std::vector<int> verts;
    for (int k = 0; k < 3; ++k)
      for (int p = start[F(f, k)]; p < start[F(f, k) + 1]; ++p)
        for (int m = 0; m < 3; ++m) verts.push_back(F(tris[p], m));
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    Points A(static_cast<Eigen::Index>(verts.size()), 3), B(static_cast<Eigen::Index>(verts.size()), 3);
    for (size_t k = 0; k < verts.size(); ++k) {
      A.row(static_cast<Eigen::Index>(k)) = rest.row(verts[k]);
      B.row(static_cast<Eigen::Index>(k)) = deformed.row(verts[k]);
    }
    const Eigen::Matrix3d R = fit_rigid_transform(A, B).linear();
    if (n1.dot(R * n0) < 0) ++flipped;
  }
  q.flipped_triangles = flipped;
  q.area_distortion_mean = area_count ? area_sum / area_count : 0.0;
  q.triangle_distortion_mean = tri_area > 0 ? tri_sum / tri_area : 0.0;
  q.triangle_distortion_max = tri_max;
  double sum = 0;
  long count = 0;
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = F(f, k), j = F(f, (k + 1) % 3);
      const double l0 = (rest.row(i) - rest.row(j)).norm();
      if (!(l0 > 0)) continue;
      const double d = std::abs((deformed.row(i) - deformed.row(j)).norm() / l0 - 1.0);
      sum += d;
      ++count;
      q.edge_distortion_max = std::max(q.edge_distortion_max, d);
    }
  q.edge_distortion_mean = count ? sum / static_cast<double>(count) : 0.0;
  return q;
}

}  // namespace zoo
