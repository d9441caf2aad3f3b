#include "fbx_plan.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "zoo/error.h"
#include "zoo/fbx_export.h"

namespace zoo::fbx::detail {

namespace {

void check_name(const std::string& name, const std::string& what) {
  const auto nul = name.find('\0');
  if (nul != std::string::npos)
    throw InvalidInput("FBX export: " + what + " '" + name.substr(0, nul) + "\\0...' contains a NUL byte");
}

// Local transform of bone b given every bone's global frame (the armature sits at the origin).
Eigen::Isometry3d local_of(const ExportScene& s, const std::vector<Eigen::Isometry3d>& global, int b) {
  return bone_local(s, global, b);  // shared with the glTF exporter (export_scene.h)
}

}  // namespace

// FBX_FRAMERATES of Blender's fbx_utils.py (first match wins), else 14 = custom.
std::int32_t time_mode_for(double fps) {
  static const std::pair<double, int> table[] = {
      {120.0, 1}, {100.0, 2}, {60.0, 3},          {50.0, 4},  {48.0, 5},  {30.0, 6},          {30.0 / 1.001, 9},
      {25.0, 10}, {24.0, 11}, {24.0 / 1.001, 13}, {96.0, 15}, {72.0, 16}, {60.0 / 1.001, 17}, {120.0 / 1.001, 18}};
  for (const auto& [ref, mode] : table)
    if (std::abs(fps - ref) <= 1e-6 * std::max(fps, ref)) return mode;
  return 14;
}

void check_fbx_limits(const ExportScene& s) {
  validate_export_scene(s);
  check_name(s.name, "mesh name");
  for (int b = 0; b < s.bone_count(); ++b) check_name(s.bones[b].name, "name of bone " + std::to_string(b));
  if (!(s.metres_per_unit > 0) || !std::isfinite(s.metres_per_unit))
    throw InvalidInput("FBX export: metres_per_unit must be positive and finite");
  constexpr auto kMax = static_cast<Eigen::Index>(std::numeric_limits<std::int32_t>::max());
  if (s.V.rows() >= kMax || s.F.rows() >= kMax / 3)
    throw InvalidInput("FBX export: mesh '" + s.name + "' is too large for FBX's 32-bit indices");
  const double last = static_cast<double>(s.first_frame) + s.frame_count() - 1;
  const double limit = 9.0e18 / static_cast<double>(fbx::kTicksPerSecond);  // seconds that fit int64 ticks
  if (std::abs(static_cast<double>(s.first_frame)) / s.fps > limit || std::abs(last) / s.fps > limit)
    throw InvalidInput("FBX export: frame times do not fit FBX ticks (first frame " + std::to_string(s.first_frame) +
                       ", fps " + std::to_string(s.fps) + ")");
}

void plan_names(Plan& p) {
  const ExportScene& s = p.s;
  p.mesh_name = s.name.empty() ? std::string("mesh") : s.name;
  p.has_armature_null = root_bone_count(s) > 1;
  p.armature_name = unique_armature_name(s, p.mesh_name);
}

void plan_ids(Plan& p) {
  const int nb = p.s.bone_count();
  p.doc_id = p.uid();
  p.geometry_id = p.uid();
  p.mesh_model_id = p.uid();
  if (p.has_armature_null) {
    p.null_model_id = p.uid();
    p.null_attr_id = p.uid();
  }
  p.pose_id = p.uid();
  p.skin_id = p.uid();
  p.stack_id = p.uid();
  p.layer_id = p.uid();
  p.bone_model_id.resize(nb);
  p.bone_attr_id.resize(nb);
  p.cluster_id.resize(nb);
  p.curve_node_id.resize(nb);
  p.curve_id.resize(nb);
  for (int b = 0; b < nb; ++b) {
    p.bone_model_id[b] = p.uid();
    p.bone_attr_id[b] = p.uid();
    p.cluster_id[b] = p.uid();
    for (auto& id : p.curve_node_id[b]) id = p.uid();
    for (auto& id : p.curve_id[b]) id = p.uid();
  }
}

void plan_skin(Plan& p) {
  const ExportScene& s = p.s;
  const int nb = s.bone_count();
  p.cluster_index.assign(nb, {});
  p.cluster_weight.assign(nb, {});
  const Eigen::Index n = s.V.rows(), K = s.influence_weight.cols();
  std::vector<std::size_t> count(nb, 0);
  for (Eigen::Index v = 0; v < n; ++v)
    for (Eigen::Index k = 0; k < K; ++k)
      if (s.influence_weight(v, k) > 0) ++count[s.influence_bone(v, k)];
  for (int b = 0; b < nb; ++b) {
    p.cluster_index[b].reserve(count[b]);
    p.cluster_weight[b].reserve(count[b]);
  }
  for (Eigen::Index v = 0; v < n; ++v) {
    for (Eigen::Index k = 0; k < K; ++k) {
      const double w = s.influence_weight(v, k);
      if (!(w > 0)) continue;
      const int b = s.influence_bone(v, k);
      // The same bone twice in one row (allowed by ExportScene): one cluster entry with the summed weight.
      auto& idx = p.cluster_index[b];
      if (!idx.empty() && idx.back() == static_cast<std::int32_t>(v))
        p.cluster_weight[b].back() += w;
      else {
        idx.push_back(static_cast<std::int32_t>(v));
        p.cluster_weight[b].push_back(w);
      }
    }
  }
}

void plan_animation(Plan& p, const ProgressCallback& progress) {
  const ExportScene& s = p.s;
  const int nb = s.bone_count(), nf = s.frame_count();
  p.bind_local.resize(nb);
  p.bind_euler.resize(nb);
  std::vector<Eigen::Isometry3d> bind_global(nb);
  for (int b = 0; b < nb; ++b) bind_global[b] = s.bones[b].bind_global;
  for (int b = 0; b < nb; ++b) {
    p.bind_local[b] = local_of(s, bind_global, b);
    p.bind_euler[b] = fbx::euler_xyz_degrees(p.bind_local[b].linear());
  }
  p.key_times.resize(nf);
  for (int k = 0; k < nf; ++k) p.key_times[k] = fbx::frame_to_ticks(static_cast<double>(s.first_frame) + k, s.fps);
  p.keys.assign(nb, {});
  for (auto& kb : p.keys)
    for (auto& c : kb.v) c.resize(nf);
  std::vector<Eigen::Vector3d> prev = p.bind_euler;
  for (int k = 0; k < nf; ++k) {
    if (k % 16 == 0) report_progress(progress, 0.05 + 0.25 * k / nf, "animation");
    const std::vector<Eigen::Isometry3d>& g = s.frames[k];
    for (int b = 0; b < nb; ++b) {
      const Eigen::Isometry3d L = local_of(s, g, b);
      const Eigen::Vector3d t = L.translation();
      const Eigen::Vector3d r = fbx::euler_xyz_degrees(L.linear(), prev[b]);
      prev[b] = r;
      Keys& kb = p.keys[b];
      for (int i = 0; i < 3; ++i) {
        kb.v[i][k] = static_cast<float>(t[i]);
        kb.v[3 + i][k] = static_cast<float>(r[i]);
        kb.v[6 + i][k] = 1.0f;
      }
    }
  }
}

}  // namespace zoo::fbx::detail
