#include "bone_heat_islands.h"

#include <cmath>
#include <numbers>
#include <utility>

namespace zoo::detail {

namespace {

// Signed solid angle of triangle (a, b, c) seen from p (Van Oosterom & Strackee 1983).
double solid_angle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p) {
  const Vec3 x = a - p, y = b - p, z = c - p;
  const double lx = x.norm(), ly = y.norm(), lz = z.norm();
  const double num = x.dot(y.cross(z));
  const double den = lx * ly * lz + x.dot(y) * lz + y.dot(z) * lx + z.dot(x) * ly;
  return 2.0 * std::atan2(num, den);
}

}  // namespace

std::vector<char> islands_holding_bones(const Points& V, const Triangles& F, const std::vector<int>& comp, int ncomp,
                                        const std::vector<std::pair<Vec3, Vec3>>& bones) {
  std::vector<char> holds(static_cast<size_t>(ncomp), 0);
  if (ncomp <= 0) return holds;
  // Triangles and bounding boxes by component.
  std::vector<std::vector<int>> tris(static_cast<size_t>(ncomp));
  for (Eigen::Index f = 0; f < F.rows(); ++f) tris[static_cast<size_t>(comp[F(f, 0)])].push_back(static_cast<int>(f));
  std::vector<Vec3> lo(static_cast<size_t>(ncomp), Vec3::Constant(INFINITY)), hi(lo.size(), Vec3::Constant(-INFINITY));
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    const Vec3 p = V.row(i).transpose();
    const auto c = static_cast<size_t>(comp[i]);
    lo[c] = lo[c].cwiseMin(p), hi[c] = hi[c].cwiseMax(p);
  }
  std::vector<Vec3> samples;
  for (const auto& [a, e] : bones) {
    if ((e - a).squaredNorm() > 0)
      for (double t : {0.25, 0.5, 0.75}) samples.push_back(a + t * (e - a));
    else
      samples.push_back(a);
  }
  // (sample, component) pairs that need the winding number.
  std::vector<std::pair<int, int>> work;
  for (int s = 0; s < static_cast<int>(samples.size()); ++s)
    for (int c = 0; c < ncomp; ++c) {
      const Vec3& p = samples[static_cast<size_t>(s)];
      if (tris[static_cast<size_t>(c)].empty()) continue;
      if ((p.array() >= lo[static_cast<size_t>(c)].array()).all() &&
          (p.array() <= hi[static_cast<size_t>(c)].array()).all())
        work.emplace_back(s, c);
    }
  std::vector<char> inside(work.size(), 0);
#pragma omp parallel for schedule(dynamic, 1)
  for (int k = 0; k < static_cast<int>(work.size()); ++k) {
    const auto [s, c] = work[static_cast<size_t>(k)];
    const Vec3& p = samples[static_cast<size_t>(s)];
    double sum = 0;
    for (int f : tris[static_cast<size_t>(c)])
      sum += solid_angle(V.row(F(f, 0)).transpose(), V.row(F(f, 1)).transpose(), V.row(F(f, 2)).transpose(), p);
    const double w = sum / (4.0 * std::numbers::pi);
    inside[static_cast<size_t>(k)] = std::isfinite(w) && std::abs(w) >= 0.5;
  }
  for (size_t k = 0; k < work.size(); ++k)
    if (inside[k]) holds[static_cast<size_t>(work[k].second)] = 1;
  return holds;
}

}  // namespace zoo::detail
