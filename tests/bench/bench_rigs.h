#pragma once
// Rigs shared by the benchmarks: a crude 28-bone skeleton of the zoo bear (valid for bench_meshes.h's
// bear_50k() too) and its bone-heat weights, each computed once per process.
#include <map>
#include <string>
#include <vector>

#include "bench_meshes.h"
#include "zoo/bone_heat.h"
#include "zoo/skeleton.h"

namespace zoo::bench {

/// The zoo bear sits upright, Y up, facing +Z, arms and legs spread along ±X (x in [-0.67, 0.68],
/// y in [-0.73, 0.94]). 29 joints / 28 bones: spine (5), nose, ears (2 × 2), arms (2 × 4), legs (2 × 4),
/// tail. Every joint was checked to lie inside the mesh (ray-parity test) when the skeleton was made.
inline Skeleton bear_skeleton() {
  struct J {
    const char* name;
    double x, y, z;
    const char* parent;
  };
  std::vector<J> js = {
      {"pelvis", 0, -0.45, 0, ""},      {"spine1", 0, -0.2, 0, "pelvis"}, {"spine2", 0, 0.02, 0, "spine1"},
      {"chest", 0, 0.15, 0, "spine2"},  {"neck", 0, 0.3, 0, "chest"},     {"head", 0, 0.5, 0, "neck"},
      {"head_top", 0, 0.72, 0, "head"}, {"nose", 0, 0.52, 0.18, "head"},  {"tail", 0, -0.55, -0.25, "pelvis"}};
  // ".L" is +X (the bear's left when it faces +Z with Y up).
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1 : -1;
    const bool L = side == 0;
    js.push_back({L ? "ear.L" : "ear.R", 0.28 * s, 0.65, 0, "head"});
    js.push_back({L ? "ear_tip.L" : "ear_tip.R", 0.3 * s, 0.8, -0.01, L ? "ear.L" : "ear.R"});
    js.push_back({L ? "shoulder.L" : "shoulder.R", 0.18 * s, 0.17, 0, "chest"});
    js.push_back({L ? "elbow.L" : "elbow.R", 0.35 * s, 0.12, 0, L ? "shoulder.L" : "shoulder.R"});
    js.push_back({L ? "wrist.L" : "wrist.R", 0.5 * s, 0.21, 0.05, L ? "elbow.L" : "elbow.R"});
    js.push_back({L ? "hand.L" : "hand.R", 0.6 * s, 0.22, 0.06, L ? "wrist.L" : "wrist.R"});
    js.push_back({L ? "hip.L" : "hip.R", 0.13 * s, -0.5, -0.02, "pelvis"});
    js.push_back({L ? "knee.L" : "knee.R", 0.31 * s, -0.5, -0.01, L ? "hip.L" : "hip.R"});
    js.push_back({L ? "ankle.L" : "ankle.R", 0.49 * s, -0.48, 0.02, L ? "knee.L" : "knee.R"});
    js.push_back({L ? "foot.L" : "foot.R", 0.6 * s, -0.48, 0.03, L ? "ankle.L" : "ankle.R"});
  }
  std::vector<Joint> joints;
  for (const J& j : js) {
    Joint x;
    x.name = j.name;
    x.position = Vec3(j.x, j.y, j.z);
    for (size_t k = 0; k < joints.size(); ++k)
      if (joints[k].name == j.parent) x.parent = static_cast<int>(k);
    joints.push_back(x);
  }
  return Skeleton(std::move(joints));
}

/// Bone-heat weights (default options) of a bench mesh with bear_skeleton(), computed once per mesh.
inline const SkinWeights& bear_weights(const Mesh& mesh) {
  static std::map<const Mesh*, SkinWeights> cache;
  auto it = cache.find(&mesh);
  if (it == cache.end()) it = cache.emplace(&mesh, compute_bone_heat_weights(mesh, bear_skeleton())).first;
  return it->second;
}

}  // namespace zoo::bench
