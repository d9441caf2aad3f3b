// Reading a project's JSON in stages, one per part of the file (docs/project_format.md): format and version,
// mesh, up axis and unit, skeleton, pseudo mesh, weight settings, posing, handles, animation and unknown keys.
// Every fault is a ParseError naming the file and the JSON pointer, expected vs found.
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>
#include <unordered_map>

#include "enum_names.h"
#include "json_reader.h"
#include "project_files.h"
#include "project_json.h"
#include "zoo/animation_json.h"
#include "zoo/error.h"

namespace zoo::detail {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using Reader = JsonReader;

/// A string naming a value of an enum's table (docs/project_format.md), else "expected \"a\" or \"b\"".
template <class E, std::size_t N>
E read_enum(const Reader& r, const json& v, const std::string& ptr, const EnumName<E> (&table)[N]) {
  const std::string expected = enum_names(table);
  const std::optional<E> e = enum_value(table, r.string(v, ptr, expected.c_str()));
  if (!e) r.fail(ptr, "expected " + expected + ", found " + found(v));
  return *e;
}

void read_format(const Reader& r, const json& root) {
  if (!root.is_object()) r.fail("", "expected a ZooWorld project (a JSON object), found " + found(root));
  const json* fmt = r.optional(root, "format");
  if (!fmt) r.fail("", "not a ZooWorld project: missing field \"format\" (expected \"zooworld-project\")");
  if (!fmt->is_string() || fmt->get<std::string>() != kProjectFormatName)
    r.fail("/format", std::string("expected \"") + kProjectFormatName + "\", found " + found(*fmt));
  const json& ver = r.field(root, "", "version");
  const long long version = r.integer(ver, "/version", 1, 1000000000);
  if (version > kProjectFormatVersion)
    r.fail("/version", "written by a newer ZooWorld (version " + std::to_string(version) + "; this one reads " +
                           std::to_string(kProjectFormatVersion) + ")");
}

void read_mesh_path(const Reader& r, const json& root, const std::string& path, const ProjectLoadOptions& options,
                    Project& p) {
  const std::string mesh_rel = r.string(r.field(root, "", "mesh"), "/mesh", "a mesh file path");
  if (mesh_rel.empty()) r.fail("/mesh", "expected a mesh file path, found \"\"");
  fs::path mp(mesh_rel);
  if (mp.is_relative()) mp = project_dir(path) / mp;
  p.mesh_path = mp.lexically_normal().string();
  if (options.require_mesh_file) {
    std::error_code ec;
    if (!fs::is_regular_file(p.mesh_path, ec))
      throw IoError(path + ": /mesh: the mesh file " + p.mesh_path + " does not exist" +
                    (fs::path(mesh_rel).is_relative() ? " (\"" + mesh_rel + "\" is relative to the project's folder)"
                                                      : std::string()));
  }
}

void read_units(const Reader& r, const json& root, Project& p) {
  const json& up = r.field(root, "", "up");
  // Lower case ("y", "-z") is accepted too (hand-written files).
  json upper = up;
  if (up.is_string() && up.get_ref<const std::string&>().size() <= 2) {
    std::string u = up.get<std::string>();
    for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    upper = u;
  }
  p.up = read_enum(r, upper, "/up", kUpAxisNames);
  p.metres_per_unit = r.positive(r.field(root, "", "metres_per_unit"), "/metres_per_unit");
}

Skeleton read_skeleton(const Reader& r, const json& root) {
  const json& sk = r.object(r.field(root, "", "skeleton"), "/skeleton");
  const json& joints = r.array(r.field(sk, "/skeleton", "joints"), "/skeleton/joints", "an array of joints");
  if (joints.empty()) r.fail("/skeleton/joints", "the skeleton has no joint");
  std::vector<Joint> js(joints.size());
  std::vector<std::string> parents(joints.size());
  std::vector<bool> has_parent(joints.size(), false);
  std::unordered_map<std::string, int> by_name;
  for (size_t i = 0; i < joints.size(); ++i) {
    const std::string p = "/skeleton/joints/" + std::to_string(i);
    const json& j = r.object(joints[i], p, "a joint object");
    js[i].name = r.string(r.field(j, p, "name"), p + "/name");
    if (js[i].name.empty()) r.fail(p + "/name", "expected a non-empty joint name, found \"\"");
    const auto [it, fresh] = by_name.emplace(js[i].name, static_cast<int>(i));
    if (!fresh)
      r.fail(p + "/name", "joint name \"" + js[i].name + "\" is used twice (also /skeleton/joints/" +
                              std::to_string(it->second) + ")");
    js[i].position = r.vec3(r.field(j, p, "position"), p + "/position");
    const json& par = r.field(j, p, "parent");
    if (!par.is_null()) {
      parents[i] = r.string(par, p + "/parent", "a joint name or null (the root)");
      has_parent[i] = true;
    }
  }
  for (size_t i = 0; i < joints.size(); ++i) {
    if (!has_parent[i]) continue;
    const auto it = by_name.find(parents[i]);
    const std::string p = "/skeleton/joints/" + std::to_string(i) + "/parent";
    if (it == by_name.end()) r.fail(p, "no joint is named \"" + parents[i] + "\"");
    if (it->second == static_cast<int>(i)) r.fail(p, "joint \"" + js[i].name + "\" is its own parent");
    js[i].parent = it->second;
  }
  try {
    return Skeleton(std::move(js));
  } catch (const InvalidInput& e) {
    r.fail("/skeleton", e.what());
  }
}

void read_pseudo_mesh(const Reader& r, const json& root, Project& p) {
  const json& pm = r.object(r.field(root, "", "pseudo_mesh"), "/pseudo_mesh");
  const json& d = r.field(pm, "/pseudo_mesh", "delta");
  if (d.is_string() && d.get<std::string>() == "auto")
    p.pseudo_delta = 0;
  else if (d.is_number())
    p.pseudo_delta = r.positive(d, "/pseudo_mesh/delta");
  else
    r.fail("/pseudo_mesh/delta", "expected a positive number or \"auto\", found " + found(d));
  if (const json* bd = r.optional(pm, "bone_delta")) {
    r.object(*bd, "/pseudo_mesh/bone_delta", "an object {\"joint name\": delta}");
    for (auto it = bd->begin(); it != bd->end(); ++it) {
      const std::string ptr = "/pseudo_mesh/bone_delta/" + escape_pointer(it.key());
      const int j = p.skeleton.find(it.key());
      if (j < 0) r.fail(ptr, "no joint is named \"" + it.key() + "\"");
      if (p.skeleton.bone_of_joint(j) < 0) r.fail(ptr, "\"" + it.key() + "\" is the root: no bone ends there");
      p.bone_delta[it.key()] = r.positive(it.value(), ptr);
    }
  }
  if (const json* vo = r.optional(pm, "vertex_offsets")) {
    r.array(*vo, "/pseudo_mesh/vertex_offsets");
    for (size_t i = 0; i < vo->size(); ++i) {
      const std::string ptr = "/pseudo_mesh/vertex_offsets/" + std::to_string(i);
      const json& e = r.object((*vo)[i], ptr, "an object {\"vertex\": index, \"offset\": [x, y, z]}");
      const int v = static_cast<int>(r.integer(r.field(e, ptr, "vertex"), ptr + "/vertex", 0, 100000000));
      if (p.pseudo_offsets.count(v)) r.fail(ptr + "/vertex", "pseudo vertex " + std::to_string(v) + " is edited twice");
      p.pseudo_offsets[v] = r.vec3(r.field(e, ptr, "offset"), ptr + "/offset");
    }
  }
}

/// The pseudo mesh itself: the parameters must build one, and the hand edits must name its vertices.
/// Returns its vertex count (what the handles may name).
int check_pseudo_mesh(const Reader& r, const json& root, const Project& p) {
  int pseudo_vertices = 0;
  try {
    pseudo_vertices = build_pseudo_mesh(p.skeleton, rig_options_from_project(p).pseudo).mesh.vertex_count();
  } catch (const InvalidInput& e) {
    r.fail("/pseudo_mesh", std::string("cannot build the pseudo mesh: ") + e.what());
  }
  for (const auto& [v, d] : p.pseudo_offsets) {
    if (v < pseudo_vertices) continue;
    // Find the entry's index for the message.
    const json& vo = root["pseudo_mesh"]["vertex_offsets"];
    size_t i = 0;
    for (; i < vo.size(); ++i)
      if (vo[i]["vertex"].get<double>() == v) break;
    r.fail("/pseudo_mesh/vertex_offsets/" + std::to_string(i) + "/vertex",
           "pseudo vertex " + std::to_string(v) + " does not exist (the pseudo mesh has " +
               std::to_string(pseudo_vertices) + " vertices)");
  }
  return pseudo_vertices;
}

void read_weight_settings(const Reader& r, const json& root, ProjectJson& out) {
  Project& p = out.project;
  const json& w = r.object(r.field(root, "", "weights"), "/weights");
  p.weights_source = read_enum(r, r.field(w, "/weights", "source"), "/weights/source", kWeightsSourceNames);
  p.bone_heat.influences =
      static_cast<int>(r.integer(r.field(w, "/weights", "influences"), "/weights/influences", 1, kMaxInfluences));
  if (const json* x = r.optional(w, "min_weight")) {
    p.bone_heat.min_weight = r.number(*x, "/weights/min_weight", "a number in [0, 1)");
    if (!(p.bone_heat.min_weight >= 0 && p.bone_heat.min_weight < 1))
      r.fail("/weights/min_weight", "expected a number in [0, 1), found " + found(*x));
  }
  if (const json* x = r.optional(w, "heat_constant"))
    p.bone_heat.heat_constant = r.positive(*x, "/weights/heat_constant");
  if (const json* x = r.optional(w, "visibility")) p.bone_heat.visibility = r.boolean(*x, "/weights/visibility");
  if (const json* c = r.optional(w, "cache"); c && !c->is_null()) {
    out.cache_name = r.string(*c, "/weights/cache", "a file name or null");
    const std::string& name = out.cache_name;
    if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..")
      r.fail("/weights/cache", "expected a file name beside the project (no folder), found " + found(*c));
    if (const json* cs = r.optional(w, "cache_checksum")) {
      out.cache_checksum = r.string(*cs, "/weights/cache_checksum", "16 hexadecimal digits");
      if (out.cache_checksum.size() != 16 ||
          out.cache_checksum.find_first_not_of("0123456789abcdef") != std::string::npos)
        r.fail("/weights/cache_checksum", "expected 16 hexadecimal digits, found " + found(*cs));
    }
  }
}

void read_posing_settings(const Reader& r, const json& root, Project& p) {
  p.skinning = read_enum(r, r.field(root, "", "skinning"), "/skinning", kSkinningMethodNames);
  if (const json* a = r.optional(root, "arap")) {
    r.object(*a, "/arap");
    if (const json* it = r.optional(*a, "iterations"))
      p.iterations = static_cast<int>(r.integer(*it, "/arap/iterations", 0, 1000000));
    if (const json* e = r.optional(*a, "energy")) p.arap_energy = read_enum(r, *e, "/arap/energy", kArapEnergyNames);
  }
  if (const json* f = r.optional(root, "refine")) {
    r.object(*f, "/refine");
    if (const json* on = r.optional(*f, "enabled")) p.refine_surface = r.boolean(*on, "/refine/enabled");
    if (const json* it = r.optional(*f, "iterations"))
      p.refine_iterations = static_cast<int>(r.integer(*it, "/refine/iterations", 1, 100000));
  }
}

/// The handles: joints by name, other pseudo vertices by index (< pseudo_vertices, not a joint centre).
void read_handles(const Reader& r, const json& root, int pseudo_vertices, Project& p) {
  const json* hs = r.optional(root, "handles");
  if (!hs) return;
  r.array(*hs, "/handles");
  std::unordered_map<int, size_t> used;
  for (size_t i = 0; i < hs->size(); ++i) {
    const std::string ptr = "/handles/" + std::to_string(i);
    const json& h = r.object((*hs)[i], ptr, "a handle object {\"joint\": name} or {\"pseudo_vertex\": index}");
    ProjectHandle hd;
    const json* jn = r.optional(h, "joint");
    const json* pv = r.optional(h, "pseudo_vertex");
    if ((jn != nullptr) == (pv != nullptr))
      r.fail(ptr, "expected exactly one of \"joint\" and \"pseudo_vertex\", found " + found(h));
    int v = -1;
    if (jn) {
      hd.joint = r.string(*jn, ptr + "/joint", "a joint name");
      v = p.skeleton.find(hd.joint);
      if (v < 0) r.fail(ptr + "/joint", "no joint is named \"" + hd.joint + "\"");
    } else {
      hd.pseudo_vertex = static_cast<int>(r.integer(*pv, ptr + "/pseudo_vertex", 0, 100000000));
      v = hd.pseudo_vertex;
      if (v >= pseudo_vertices)
        r.fail(ptr + "/pseudo_vertex", "pseudo vertex " + std::to_string(v) + " does not exist (the pseudo mesh has " +
                                           std::to_string(pseudo_vertices) + " vertices)");
      if (v < p.skeleton.joint_count())
        r.fail(ptr + "/pseudo_vertex", "pseudo vertex " + std::to_string(v) + " is the centre of joint \"" +
                                           p.skeleton.joint(v).name + "\"; name the joint instead");
    }
    if (const auto [it, fresh] = used.emplace(v, i); !fresh)
      r.fail(ptr, "the same handle as /handles/" + std::to_string(it->second));
    if (const json* t = r.optional(h, "target"); t && !t->is_null()) hd.target = r.vec3(*t, ptr + "/target");
    p.handles.push_back(std::move(hd));
  }
}

/// The saved pose's rotation handles: joints by name (not leaves, each once), unit quaternions [x, y, z, w].
void read_rotations(const Reader& r, const json& root, Project& p) {
  const json* rs = r.optional(root, "rotations");
  if (!rs) return;
  r.array(*rs, "/rotations");
  std::set<std::string> seen;
  for (size_t i = 0; i < rs->size(); ++i) {
    const std::string ptr = "/rotations/" + std::to_string(i);
    const json& o = r.object((*rs)[i], ptr, "a rotation {\"joint\": name, \"rotation\": [x, y, z, w]}");
    ProjectRotation pr;
    const json* jn = r.optional(o, "joint");
    if (!jn) r.fail(ptr, "missing \"joint\"");
    pr.joint = r.string(*jn, ptr + "/joint", "a joint name");
    const int j = p.skeleton.find(pr.joint);
    if (j < 0) r.fail(ptr + "/joint", "no joint is named \"" + pr.joint + "\"");
    if (p.skeleton.children(j).empty())
      r.fail(ptr + "/joint", "joint \"" + pr.joint + "\" is a leaf: no bone to rotate");
    if (!seen.insert(pr.joint).second) r.fail(ptr + "/joint", "joint \"" + pr.joint + "\" is rotated twice");
    const json* q = r.optional(o, "rotation");
    if (!q) r.fail(ptr, "missing \"rotation\"");
    const json& a = r.array(*q, ptr + "/rotation", "a quaternion [x, y, z, w]");
    if (a.size() != 4) r.fail(ptr + "/rotation", "expected a quaternion [x, y, z, w], found " + found(a));
    for (int c = 0; c < 4; ++c)
      pr.rotation[c] = r.number(a[static_cast<size_t>(c)], ptr + "/rotation/" + std::to_string(c));
    const double n = pr.rotation.norm();
    if (!std::isfinite(n) || !(n > 1e-12)) r.fail(ptr + "/rotation", "not a rotation (zero or not finite)");
    if (std::abs(n - 1) > 1e-12) pr.rotation /= n;
    for (auto it = o.begin(); it != o.end(); ++it)
      if (it.key() != "joint" && it.key() != "rotation")
        r.fail(ptr + "/" + it.key(), "unknown key (expected joint, rotation)");
    p.rotations.push_back(std::move(pr));
  }
}

/// The animation clip (null: none) and the top-level keys this version does not know (kept for the next save).
void read_animation_and_extra(const Reader& r, const json& root, Project& p) {
  if (const json* a = r.optional(root, "animation"); a && !a->is_null())
    p.animation = animation_from_json(*a, r.file(), "/animation");
  static const std::set<std::string> known = {"format",   "version",     "mesh",      "up",       "metres_per_unit",
                                              "skeleton", "pseudo_mesh", "weights",   "skinning", "arap",
                                              "refine",   "handles",     "rotations", "animation"};
  for (auto it = root.begin(); it != root.end(); ++it)
    if (!known.count(it.key())) p.extra[it.key()] = it.value();
}

}  // namespace

ProjectJson project_from_json(const json& root, const std::string& path, const ProjectLoadOptions& options) {
  const Reader r(path);
  read_format(r, root);
  ProjectJson out;
  Project& p = out.project;
  read_mesh_path(r, root, path, options, p);
  read_units(r, root, p);
  p.skeleton = read_skeleton(r, root);
  read_pseudo_mesh(r, root, p);
  const int pseudo_vertices = check_pseudo_mesh(r, root, p);
  read_weight_settings(r, root, out);
  read_posing_settings(r, root, p);
  read_handles(r, root, pseudo_vertices, p);
  read_rotations(r, root, p);
  read_animation_and_extra(r, root, p);
  return out;
}

}  // namespace zoo::detail
