// Writing a project's JSON: validation of what is saved, then the fixed key order of docs/project_format.md.
#include <cmath>
#include <filesystem>
#include <set>

#include "enum_names.h"
#include "fnv_hash.h"
#include "json_writer.h"
#include "project_files.h"
#include "project_json.h"
#include "zoo/animation_json.h"
#include "zoo/error.h"

namespace zoo {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;
using detail::hex64;
using detail::project_dir;
using detail::relative_to;
using detail::vec3_json;

namespace detail {

const char* weights_source_name(WeightsSource s) { return enum_name(kWeightsSourceNames, s); }
const char* arap_energy_name(ArapEnergy e) { return enum_name(kArapEnergyNames, e); }

}  // namespace detail

const char* up_axis_name(UpAxis up) { return detail::enum_name(detail::kUpAxisNames, up); }

SkinningMethod parse_skinning_method(std::string_view name) {
  if (const auto m = detail::enum_value(detail::kSkinningMethodNames, name)) return *m;
  throw InvalidInput("skinning method '" + std::string(name) + "' is not one of " +
                     detail::enum_names(detail::kSkinningMethodNames, false));
}

namespace {

int bone_by_name(const Skeleton& sk, const std::string& name) {
  const int j = sk.find(name);
  return j < 0 ? -1 : sk.bone_of_joint(j);
}

void validate_for_save(const std::string& path, const Project& p) {
  const std::string where = "save_project " + path + ": ";
  if (p.mesh_path.empty()) throw InvalidInput(where + "the project has no mesh path");
  if (p.skeleton.empty()) throw InvalidInput(where + "the project has no skeleton");
  if (!(p.metres_per_unit > 0) || !std::isfinite(p.metres_per_unit))
    throw InvalidInput(where + "metres per unit must be finite and > 0");
  if (!(p.pseudo_delta >= 0) || !std::isfinite(p.pseudo_delta))
    throw InvalidInput(where + "pseudo-mesh delta must be finite and >= 0 (0: automatic)");
  for (const auto& [name, d] : p.bone_delta) {
    if (bone_by_name(p.skeleton, name) < 0)
      throw InvalidInput(where + "per-bone delta for '" + name + "', which is no bone's end joint");
    if (!(d > 0) || !std::isfinite(d))
      throw InvalidInput(where + "per-bone delta of '" + name + "' must be finite and > 0");
  }
  for (const auto& [v, d] : p.pseudo_offsets)
    if (v < 0 || !d.allFinite()) throw InvalidInput(where + "bad hand edit of pseudo vertex " + std::to_string(v));
  const BoneHeatOptions& h = p.bone_heat;
  if (h.influences < 1 || h.influences > kMaxInfluences)
    throw InvalidInput(where + "influences must be 1.." + std::to_string(kMaxInfluences));
  if (!(h.min_weight >= 0 && h.min_weight < 1)) throw InvalidInput(where + "min weight must be in [0, 1)");
  if (!(h.heat_constant > 0) || !std::isfinite(h.heat_constant))
    throw InvalidInput(where + "heat constant must be > 0");
  if (p.iterations < 0) throw InvalidInput(where + "negative iteration count");
  int pseudo_vertices = 0;
  try {
    pseudo_vertices = pseudo_mesh_from_project(p).mesh.vertex_count();
  } catch (const InvalidInput& e) {
    throw InvalidInput(where + e.what());
  }
  std::set<int> used;
  for (size_t k = 0; k < p.handles.size(); ++k) {
    const ProjectHandle& hd = p.handles[k];
    int v = hd.pseudo_vertex;
    if (!hd.joint.empty()) {
      v = p.skeleton.find(hd.joint);
      if (v < 0) throw InvalidInput(where + "handle " + std::to_string(k) + ": no joint named '" + hd.joint + "'");
    } else if (v < p.skeleton.joint_count()) {
      throw InvalidInput(where + "handle " + std::to_string(k) + ": pseudo vertex " + std::to_string(v) +
                         (v < 0 ? " is negative" : " is a joint centre; name the joint instead"));
    } else if (v >= pseudo_vertices) {
      throw InvalidInput(where + "handle " + std::to_string(k) + ": pseudo vertex " + std::to_string(v) +
                         " does not exist (the pseudo mesh has " + std::to_string(pseudo_vertices) + " vertices)");
    }
    if (!used.insert(v).second) throw InvalidInput(where + "handle " + std::to_string(k) + " is given twice");
    if (hd.target && !hd.target->allFinite())
      throw InvalidInput(where + "handle " + std::to_string(k) + " has a non-finite target");
  }
  if (p.animation) {
    try {
      p.animation->validate();
    } catch (const InvalidInput& e) {
      throw InvalidInput(where + e.what());
    }
  }
  if (!p.extra.is_null() && !p.extra.is_object()) throw InvalidInput(where + "extra must be an object or null");
}

}  // namespace

std::string format_project_json(const std::string& path, const Project& p, std::uint64_t sidecar_checksum) {
  validate_for_save(path, p);
  ojson j;
  j["format"] = detail::kProjectFormatName;
  j["version"] = kProjectFormatVersion;
  j["mesh"] = relative_to(fs::path(p.mesh_path), project_dir(path));
  j["up"] = up_axis_name(p.up);
  j["metres_per_unit"] = p.metres_per_unit;
  ojson joints = ojson::array();
  for (const Joint& jt : p.skeleton.joints()) {
    ojson o;
    o["name"] = jt.name;
    o["position"] = vec3_json(jt.position);
    o["parent"] = jt.parent < 0 ? ojson(nullptr) : ojson(p.skeleton.joint(jt.parent).name);
    joints.push_back(std::move(o));
  }
  j["skeleton"]["joints"] = std::move(joints);
  ojson pm;
  pm["delta"] = p.pseudo_delta > 0 ? ojson(p.pseudo_delta) : ojson("auto");
  pm["bone_delta"] = ojson::object();
  for (const Joint& jt : p.skeleton.joints()) {  // in joint order, not alphabetical
    auto it = p.bone_delta.find(jt.name);
    if (it != p.bone_delta.end()) pm["bone_delta"][jt.name] = it->second;
  }
  ojson edits = ojson::array();
  for (const auto& [v, d] : p.pseudo_offsets) edits.push_back(ojson{{"vertex", v}, {"offset", vec3_json(d)}});
  pm["vertex_offsets"] = std::move(edits);
  j["pseudo_mesh"] = std::move(pm);
  ojson w;
  w["source"] = detail::weights_source_name(p.weights_source);
  w["influences"] = p.bone_heat.influences;
  w["min_weight"] = p.bone_heat.min_weight;
  w["heat_constant"] = p.bone_heat.heat_constant;
  w["visibility"] = p.bone_heat.visibility;
  if (p.weights) {
    w["cache"] = fs::path(weights_sidecar_path(path, sidecar_checksum)).filename().string();
    w["cache_checksum"] = hex64(sidecar_checksum);
  } else {
    w["cache"] = nullptr;
  }
  j["weights"] = std::move(w);
  j["skinning"] = skinning_method_name(p.skinning);
  j["arap"] = ojson{{"iterations", p.iterations}, {"energy", detail::arap_energy_name(p.arap_energy)}};
  if (p.refine_surface || p.refine_iterations != Project{}.refine_iterations)  // older files stay byte for byte
    j["refine"] = ojson{{"enabled", p.refine_surface}, {"iterations", p.refine_iterations}};
  ojson handles = ojson::array();
  for (const ProjectHandle& h : p.handles) {
    ojson o;
    if (!h.joint.empty())
      o["joint"] = h.joint;
    else
      o["pseudo_vertex"] = h.pseudo_vertex;
    if (h.target) o["target"] = vec3_json(*h.target);
    handles.push_back(std::move(o));
  }
  j["handles"] = std::move(handles);
  if (!p.rotations.empty()) {
    ojson rs = ojson::array();
    for (const ProjectRotation& r : p.rotations)
      rs.push_back(
          ojson{{"joint", r.joint}, {"rotation", {r.rotation.x(), r.rotation.y(), r.rotation.z(), r.rotation.w()}}});
    j["rotations"] = std::move(rs);
  }
  j["animation"] = p.animation ? animation_to_json(*p.animation) : ojson(nullptr);
  if (p.extra.is_object())
    for (auto it = p.extra.begin(); it != p.extra.end(); ++it)
      if (!j.contains(it.key())) j[it.key()] = ojson(it.value());
  std::string out;
  try {
    out = detail::pretty_json(j);
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput("save_project " + path + ": " + e.what() + " (names and strings must be UTF-8)");
  }
  out += "\n";
  return out;
}

}  // namespace zoo
