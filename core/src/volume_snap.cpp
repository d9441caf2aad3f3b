// Inside tests and cross-section centring (volume_snap.h).
#include "zoo/volume_snap.h"

#include <cmath>
#include <limits>

namespace zoo {
namespace {

double far_distance(const MeshRayCaster& caster) {
  const Points& V = caster.mesh().V;
  const Vec3 lo = V.colwise().minCoeff().transpose(), hi = V.colwise().maxCoeff().transpose();
  return 2.0 * (hi - lo).norm() + 1.0;
}

}  // namespace

bool inside_volume(const MeshRayCaster& caster, const Vec3& p) {
  static const Vec3 dirs[5] = {Vec3(0.5773, 0.5774, 0.5775).normalized(), Vec3(-0.31, 0.82, -0.48).normalized(),
                               Vec3(0.9, -0.3, 0.31).normalized(), Vec3(-0.42, -0.61, 0.67).normalized(),
                               Vec3(0.13, -0.88, -0.46).normalized()};
  int odd = 0;
  for (const Vec3& d : dirs) odd += static_cast<int>(caster.all_hits(p, d).size() % 2);
  return odd >= 3;
}

std::optional<std::pair<double, double>> inside_interval(const MeshRayCaster& caster, const Vec3& p, const Vec3& d) {
  const double L = far_distance(caster);
  const Vec3 origin = p - L * d;
  const std::vector<RayHit> hits = caster.all_hits(origin, d);
  std::optional<std::pair<double, double>> best;
  double best_gap = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < hits.size(); i += 2) {
    const double t0 = hits[i].t - L, t1 = hits[i + 1].t - L;
    const double gap = t0 > 0 ? t0 : t1 < 0 ? -t1 : 0.0;
    if (gap < best_gap) best_gap = gap, best = std::make_pair(t0, t1);
    if (gap == 0) break;
  }
  return best;
}

Vec3 centre_in_cross_section(const MeshRayCaster& caster, const Vec3& p, const Vec3& axis, int rounds, double max_move,
                             double max_chord, const Vec3& reference) {
  Vec3 a = axis.norm() > 0 ? axis.normalized() : Vec3::UnitY();
  // Two directions perpendicular to the axis: from the reference where it is not along the axis (sin > 0.3).
  Vec3 e1 = a.cross(reference);
  if (!(reference.norm() > 0) || !(e1.norm() > 0.3 * reference.norm()))
    e1 = a.cross(std::abs(a.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY());
  e1.normalize();
  const Vec3 e2 = a.cross(e1).normalized();
  Vec3 q = p;
  for (int r = 0; r < rounds; ++r)
    for (const Vec3& d : {e1, e2})
      if (const auto iv = inside_interval(caster, q, d)) {
        const double move = 0.5 * (iv->first + iv->second);
        if (std::abs(move) <= max_move && iv->second - iv->first <= max_chord) q += move * d;
      }
  return q;
}

Vec3 snap_inside(const MeshRayCaster& caster, const Vec3& p, const Vec3& axis, double max_move, const Vec3& reference) {
  const Vec3 q =
      centre_in_cross_section(caster, p, axis, 2, max_move, std::numeric_limits<double>::infinity(), reference);
  if (inside_volume(caster, q)) return q;
  Vec3 best = p;
  double best_d = std::numeric_limits<double>::infinity();
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z) {
        if (x == 0 && y == 0 && z == 0) continue;
        const Vec3 d = Vec3(x, y, z).normalized();
        const auto iv = inside_interval(caster, q, d);
        if (!iv) continue;
        const Vec3 c = q + 0.5 * (iv->first + iv->second) * d;
        const double dist = (c - q).norm();
        if (dist < best_d && dist <= max_move && inside_volume(caster, c)) best_d = dist, best = c;
      }
  return best;
}

}  // namespace zoo
