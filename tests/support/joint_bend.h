#pragma once
// A 90° joint bend measured three ways (LBS, DQS, refined), for tests/core/surface_refine_test.cpp and
// tests/bench/bench_surface.cpp: every bone below `joint` turns by `angle` about the joint, about an axis
// perpendicular to the joint's child bone; the rest of the skeleton stays. Reported per surface:
//   volume_change       |V'/V − 1| of the limb: the triangles whose vertices' top bones are the joint's parent
//                       bone or a bone below it, closed by a fan from each boundary loop's centroid (so the
//                       volume is that of a closed surface: no rigid motion of the limb changes it)
//   joint_distortion    weight-free triangle distortion (deformation_metrics.h), area-weighted mean over the
//                       triangles whose rest centroid is within `radius` of the joint
//   self_intersections  edges of the limb piercing a triangle of the limb (deformation_metrics.h, on the limb's
//                       triangles alone, edges within 2 · radius of the joint): skin folded through skin at
//                       the joint, not the limb meeting the body (which is the pose's doing)
// radius: twice the joint's distance to the nearest surface vertex (the limb's radius there), at least half
// the shorter of the joint's parent bone and its (first) child bone.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "zoo/deformation_metrics.h"
#include "zoo/mesh.h"
#include "zoo/mesh_io.h"
#include "zoo/project.h"
#include "zoo/rig.h"
#include "zoo/skeleton_io.h"
#include "zoo/skeleton.h"
#include "zoo/skin_weights.h"
#include "zoo/skinning.h"
#include "zoo/surface_refine.h"

namespace zoo::test {

/// The animals the bend is measured on: the zoo bear of examples/zoo/bear_walk.zoo (Y-up, its cached
/// weights), the zoo cow with examples/zoo/cow.txt turned to Z-up ((x, y, z) -> (x, -z, y)) and the zoo
/// elephant with examples/zoo/elephant.txt (Y-up), bone-heat weights computed here. They need the zoo meshes
/// (examples/fetch_zoo.sh).
enum class BendAnimal { BearYUp, CowZUp, ElephantYUp };

inline const char* bend_animal_name(BendAnimal a) {
  return a == BendAnimal::BearYUp ? "bear (Y-up)" : a == BendAnimal::CowZUp ? "cow (Z-up)" : "elephant (Y-up)";
}

inline Rig bend_rig(BendAnimal a) {
  const std::string src = ZOO_SOURCE_DIR;
  if (a == BendAnimal::BearYUp) {
    RigFromProjectOptions o;
    o.recompute_stale_weights = false;  // the example's cached weights
    Project p = load_project(src + "/examples/zoo/bear_walk.zoo");
    p.handles.clear();
    return rig_from_project(p, {}, o);
  }
  if (a == BendAnimal::ElephantYUp)
    return Rig::build(read_mesh(src + "/examples/zoo/meshes/elephant.off"),
                      read_skeleton(src + "/examples/zoo/elephant.txt"));
  Mesh m = read_mesh(src + "/examples/zoo/meshes/cow.off");
  Skeleton sk = read_skeleton(src + "/examples/zoo/cow.txt");
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // Y-up -> Z-up
  m.V = (m.V * R.transpose()).eval();
  sk = sk.with_positions((sk.positions() * R.transpose()).eval());
  return Rig::build(std::move(m), std::move(sk));
}

struct BendQuality {
  double volume_change = 0, joint_distortion = 0;
  double volume_ratio = 1;  ///< V'/V of the limb (< 1: lost, > 1: gained)
  int self_intersections = 0;
};

struct JointBend {
  std::vector<Eigen::Isometry3d> transforms;  ///< per bone
  std::vector<char> limb_bone;                ///< the parent bone and every bone below the joint
  Vec3 centre = Vec3::Zero();
  double radius = 0;
};

inline JointBend bend_joint(const Skeleton& sk, int joint, double angle) {
  JointBend b;
  const int nb = sk.bone_count();
  b.transforms.assign(nb, Eigen::Isometry3d::Identity());
  b.limb_bone.assign(nb, 0);
  b.centre = sk.joint(joint).position;
  const int child = sk.children(joint).empty() ? -1 : sk.children(joint).front();
  Vec3 dir = child >= 0 ? Vec3(sk.joint(child).position - b.centre) : Vec3::UnitX();
  const double child_len = dir.norm();
  dir.normalize();
  Eigen::Index e = 0;
  dir.cwiseAbs().minCoeff(&e);
  const Vec3 axis = dir.cross(Vec3::Unit(e)).normalized();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(b.centre).rotate(Eigen::AngleAxisd(angle, axis)).translate(-b.centre);
  // Bones below the joint: those whose parent joint is the joint or one of its descendants.
  std::vector<char> below(sk.joint_count(), 0);
  below[joint] = 1;
  for (int j : sk.topological_order())
    if (sk.joint(j).parent >= 0 && below[sk.joint(j).parent]) below[j] = 1;
  for (int bi = 0; bi < nb; ++bi)
    if (below[sk.bone(bi).parent_joint]) b.transforms[bi] = T, b.limb_bone[bi] = 1;
  const int parent_bone = sk.bone_of_joint(joint);
  double parent_len = child_len;
  if (parent_bone >= 0) {
    b.limb_bone[parent_bone] = 1;
    parent_len = (sk.joint(sk.bone(parent_bone).parent_joint).position - b.centre).norm();
  }
  b.radius = 0.5 * std::min(parent_len, child_len);
  return b;
}

inline BendQuality measure_bend(const Mesh& rest, const Points& posed, const SkinWeights& w, JointBend b) {
  BendQuality q;
  b.radius = std::max(b.radius, 2.0 * (rest.V.rowwise() - b.centre.transpose()).rowwise().norm().minCoeff());
  const Eigen::Index n = rest.V.rows();
  double dist = 0, area = 0;
  std::vector<char> region(n, 0);
  for (Eigen::Index i = 0; i < n; ++i) region[i] = (rest.V.row(i).transpose() - b.centre).norm() < 2 * b.radius;
  std::vector<Eigen::Vector3i> limb_tris;
  for (int f = 0; f < rest.F.rows(); ++f) {
    bool limb = true;
    for (int k = 0; k < 3; ++k) limb = limb && b.limb_bone[w.bone(rest.F(f, k), 0)];
    if (limb) limb_tris.push_back(rest.F.row(f).transpose());
    const Vec3 a0 = rest.V.row(rest.F(f, 0)), b0 = rest.V.row(rest.F(f, 1)), c0 = rest.V.row(rest.F(f, 2));
    if (((a0 + b0 + c0) / 3 - b.centre).norm() > b.radius) continue;
    const double A = 0.5 * (b0 - a0).cross(c0 - a0).norm();
    dist +=
        A * triangle_distortion(a0, b0, c0, posed.row(rest.F(f, 0)), posed.row(rest.F(f, 1)), posed.row(rest.F(f, 2)));
    area += A;
  }
  // The limb closed: its triangles, and a fan from each boundary loop's centroid over the loop.
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : limb_tris)
    for (int k = 0; k < 3; ++k) edges[{t[k], t[(k + 1) % 3]}]++;
  std::vector<std::pair<int, int>> boundary;
  for (const auto& [e, count] : edges)
    if (!edges.count({e.second, e.first})) boundary.push_back(e);
  std::vector<int> loop_parent(n);
  for (Eigen::Index i = 0; i < n; ++i) loop_parent[i] = static_cast<int>(i);
  auto find = [&](int x) {
    while (loop_parent[x] != x) x = loop_parent[x] = loop_parent[loop_parent[x]];
    return x;
  };
  for (const auto& e : boundary) loop_parent[find(e.first)] = find(e.second);
  auto closed_volume = [&](const Points& P) {
    auto det = [&](const Vec3& a, const Vec3& c, const Vec3& d) { return a.dot(c.cross(d)) / 6.0; };
    auto at = [&](int i) { return Vec3(P.row(i).transpose() - b.centre); };
    double v = 0;
    for (const auto& t : limb_tris) v += det(at(t[0]), at(t[1]), at(t[2]));
    std::map<int, std::pair<Vec3, int>> centroid;
    for (const auto& e : boundary) {
      auto& c = centroid.try_emplace(find(e.first), Vec3::Zero(), 0).first->second;
      c.first += at(e.first), c.second++;
    }
    for (const auto& e : boundary) {
      const auto& c = centroid.at(find(e.first));
      v += det(c.first / c.second, at(e.second), at(e.first));
    }
    return v;
  };
  const double v0 = closed_volume(rest.V), v1 = closed_volume(posed);
  Triangles limb(static_cast<Eigen::Index>(limb_tris.size()), 3);
  for (size_t k = 0; k < limb_tris.size(); ++k) limb.row(static_cast<Eigen::Index>(k)) = limb_tris[k].transpose();
  q.volume_ratio = v0 != 0 ? v1 / v0 : 1.0;
  q.volume_change = std::abs(q.volume_ratio - 1.0);
  q.joint_distortion = area > 0 ? dist / area : 0.0;
  q.self_intersections = limb.rows() ? self_intersections(posed, limb, &region) : 0;
  return q;
}

struct BendComparison {
  BendQuality lbs, dqs, refined, dqs_refined;
  Points lbs_surface, dqs_surface, refined_surface, dqs_refined_surface;
  int free_vertices = 0;  ///< of the refinement
};

/// LBS, DQS, LBS refined and DQS refined by `iterations` (SurfaceRefiner with `options`) of one bend.
inline BendComparison compare_bend(const Mesh& rest, const SkinWeights& w, const JointBend& b, int iterations,
                                   const SurfaceRefineOptions& options = {}) {
  BendComparison c;
  Skinner lbs(rest.V, w, nullptr, SkinningMethod::Linear), dqs(rest.V, w, nullptr, SkinningMethod::DualQuaternion);
  lbs.apply(b.transforms, c.lbs_surface);
  dqs.apply(b.transforms, c.dqs_surface);
  c.refined_surface = c.lbs_surface;
  SurfaceRefiner refiner(rest, w, options);
  refiner.refine(c.refined_surface, iterations);
  c.free_vertices = rest.vertex_count() - static_cast<int>(refiner.held().size());
  refiner.reset();
  c.dqs_refined_surface = c.dqs_surface;
  refiner.refine(c.dqs_refined_surface, iterations);
  c.lbs = measure_bend(rest, c.lbs_surface, w, b);
  c.dqs = measure_bend(rest, c.dqs_surface, w, b);
  c.refined = measure_bend(rest, c.refined_surface, w, b);
  c.dqs_refined = measure_bend(rest, c.dqs_refined_surface, w, b);
  return c;
}

}  // namespace zoo::test
