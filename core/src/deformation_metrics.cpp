#include "zoo/deformation_metrics.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "zoo/error.h"
#include "zoo/rigid_fit.h"

namespace zoo {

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
  double area_sum = 0;
  int area_count = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : flipped, area_sum, area_count)
  for (int f = 0; f < nf; ++f) {
    const Vec3 a0 = rest.row(F(f, 0)), b0 = rest.row(F(f, 1)), c0 = rest.row(F(f, 2));
    const Vec3 a1 = deformed.row(F(f, 0)), b1 = deformed.row(F(f, 1)), c1 = deformed.row(F(f, 2));
    const Vec3 n0 = (b0 - a0).cross(c0 - a0), n1 = (b1 - a1).cross(c1 - a1);
    const double A0 = 0.5 * n0.norm(), A1 = 0.5 * n1.norm();
    if (A0 > 0) area_sum += std::abs(A1 / A0 - 1.0), ++area_count;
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
