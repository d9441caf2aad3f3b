#pragma once
// Internal to the FBX exporter: the plan, everything the writer needs derived from the scene once (names,
// object ids, bind-pose locals, per-bone clusters, animation keys), before any byte is written.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "zoo/export_scene.h"
#include "zoo/progress.h"

namespace zoo::fbx::detail {

struct Keys {
  std::vector<float> v[9];  // T xyz, R xyz, S xyz
};

// Everything the writer needs, derived from the scene once.
struct Plan {
  const ExportScene& s;
  std::string mesh_name;
  std::string armature_name;
  bool has_armature_null = false;
  std::vector<Eigen::Isometry3d> bind_local;  // per bone, relative to parent bone / armature
  std::vector<Eigen::Vector3d> bind_euler;    // degrees
  std::vector<Keys> keys;                     // per bone
  std::vector<std::int64_t> key_times;
  std::vector<std::vector<std::int32_t>> cluster_index;
  std::vector<std::vector<double>> cluster_weight;

  // UIDs
  std::int64_t next = 1000;
  std::int64_t uid() { return next++; }
  std::int64_t doc_id = 0, geometry_id = 0, mesh_model_id = 0, null_model_id = 0, null_attr_id = 0, pose_id = 0,
               skin_id = 0, stack_id = 0, layer_id = 0;
  std::vector<std::int64_t> bone_model_id, bone_attr_id, cluster_id;
  std::vector<std::array<std::int64_t, 3>> curve_node_id;  // T R S
  std::vector<std::array<std::int64_t, 9>> curve_id;

  explicit Plan(const ExportScene& scene) : s(scene) {}
};

/// Throws InvalidInput for a scene FBX cannot hold (validate_export_scene, NUL bytes in names, 32-bit index
/// limits, frame times beyond int64 ticks).
void check_fbx_limits(const ExportScene& s);
/// Mesh and armature names, and whether the armature needs a Null (more than one root bone).
void plan_names(Plan& p);
/// The object ids, in the order the objects are written.
void plan_ids(Plan& p);
/// Per bone: the vertices it influences and their weights (the skin's clusters).
void plan_skin(Plan& p);
/// The bind-pose locals (the models need them) and the per-frame T / R (Euler XYZ, unwrapped) / S keys.
void plan_animation(Plan& p, const ProgressCallback& progress);
/// FBX's TimeMode for a frame rate (FBX_FRAMERATES of Blender's fbx_utils.py), 14 = custom.
std::int32_t time_mode_for(double fps);

}  // namespace zoo::fbx::detail
