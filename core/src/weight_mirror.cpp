// Mirroring skin weights across the symmetry plane (weight_tools.h): bone twins, vertex mirrors, Mirror All.
#include <algorithm>
#include <cmath>
#include <string>

#include "point_kd_tree.h"
#include "weight_row.h"
#include "zoo/error.h"
#include "zoo/weight_tools.h"

namespace zoo {

std::vector<int> mirror_bone_map(const Skeleton& skeleton, const SymmetryPlane& plane) {
  const std::vector<int> twin = mirror_joint_map(skeleton, plane);
  std::vector<int> out(static_cast<size_t>(skeleton.bone_count()));
  for (int b = 0; b < skeleton.bone_count(); ++b) {
    const int j = twin[static_cast<size_t>(skeleton.bone(b).child_joint)];
    const int tb = j >= 0 ? skeleton.bone_of_joint(j) : -1;
    out[b] = tb >= 0 ? tb : b;
  }
  // A twin map must be an involution: where a geometric match is one-sided, keep the bone its own twin.
  for (int b = 0; b < skeleton.bone_count(); ++b)
    if (out[static_cast<size_t>(out[b])] != b) out[b] = b;
  return out;
}

std::vector<int> mirror_vertex_map(const Points& V, const SymmetryPlane& plane, std::vector<double>* distance) {
  const detail::PointKdTree tree(V);
  const int nv = static_cast<int>(V.rows());
  std::vector<int> out(static_cast<size_t>(nv));
  if (distance) distance->assign(static_cast<size_t>(nv), 0.0);
#pragma omp parallel for schedule(static) if (nv > 8192)
  for (int i = 0; i < nv; ++i) {
    double d2 = 0;
    out[i] = tree.nearest(plane.reflect(V.row(i).transpose()), &d2);
    if (distance) (*distance)[i] = std::sqrt(d2);
  }
  return out;
}

SkinWeights mirror_weights(const Mesh& mesh, const Skeleton& skeleton, const SkinWeights& w, const SymmetryPlane& plane,
                           int source_side, const BoneLocks& locked, double tolerance, WeightToolReport* report) {
  validate_mesh(mesh, "mirror weights: mesh");
  const int nb = skeleton.bone_count(), nv = mesh.vertex_count(), K = w.influences;
  validate_skin_weights(w, nv, nb, "mirror weights: weights");
  if (source_side != 1 && source_side != -1) throw InvalidInput("mirror weights: source side must be +1 or -1");
  if (!plane.normal.allFinite() || std::abs(plane.normal.norm() - 1) > 1e-6 || !plane.point.allFinite())
    throw InvalidInput("mirror weights: the symmetry plane is not valid (unit normal, finite point)");
  if (tolerance < 0) {  // half the mean edge length
    double sum = 0;
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) sum += (mesh.V.row(mesh.F(f, k)) - mesh.V.row(mesh.F(f, (k + 1) % 3))).norm();
    tolerance = mesh.F.rows() > 0 ? 0.5 * sum / (3.0 * static_cast<double>(mesh.F.rows())) : 0.0;
  }
  const std::vector<int> twin = mirror_bone_map(skeleton, plane);
  std::vector<double> dist;
  const std::vector<int> mirror = mirror_vertex_map(mesh.V, plane, &dist);
  WeightToolReport r;
  SkinWeights out = w;
  for (int i = 0; i < nv; ++i) {
    const double side = source_side * plane.signed_distance(mesh.V.row(i).transpose());
    if (side > tolerance) continue;  // a source vertex
    const bool midline = side >= -tolerance;
    r.max_mirror_distance = std::max(r.max_mirror_distance, dist[i]);
    const detail::WeightRow own = detail::read_row(w, i), src = detail::read_row(w, mirror[i]);
    detail::WeightRow t;
    double L = 0;
    for (int k = 0; k < own.n; ++k)
      if (detail::is_locked(locked, own.bone[k])) t.add(own.bone[k], own.weight[k]), L += own.weight[k];
    const double share = midline ? 0.5 : 1.0;
    double U = 0;
    for (int k = 0; k < src.n; ++k) {
      const int b = twin[static_cast<size_t>(src.bone[k])];
      if (!detail::is_locked(locked, b)) t.add(b, share * src.weight[k]), U += share * src.weight[k];
    }
    if (midline)
      for (int k = 0; k < own.n; ++k)
        if (!detail::is_locked(locked, own.bone[k])) t.add(own.bone[k], 0.5 * own.weight[k]), U += 0.5 * own.weight[k];
    if (!(U > 0)) continue;  // nothing unlocked to mirror onto this vertex: keep it
    // On the midline the K limit drops a bone together with its twin (their weights are equal there), so
    // that the row stays symmetric.
    while (midline && t.n > K) {
      int worst = -1;
      for (int k = 0; k < t.n; ++k)
        if (!detail::is_locked(locked, t.bone[k]) && (worst < 0 || t.weight[k] < t.weight[worst])) worst = k;
      if (worst < 0) break;
      const int pair = twin[static_cast<size_t>(t.bone[worst])];
      t.remove(worst);
      ++r.influences_dropped;
      const int k2 = t.find(pair);
      if (k2 >= 0 && t.n > 1 && !detail::is_locked(locked, pair)) t.remove(k2), ++r.influences_dropped;
    }
    detail::normalize_row(t, K, locked, &r.influences_dropped, &r.locked_rescaled);
    if (detail::same_row(w, i, t)) continue;
    detail::write_row(out, i, t);
    ++r.vertices_changed;
  }
  r.message = "mirror weights: " + std::to_string(r.vertices_changed) + " vertices changed (from the " +
              (source_side > 0 ? "+" : "-") + " side), largest mirror mismatch " +
              std::to_string(r.max_mirror_distance);
  if (r.influences_dropped) r.message += ", " + std::to_string(r.influences_dropped) + " influences dropped";
  if (report) *report = r;
  return out;
}

}  // namespace zoo
