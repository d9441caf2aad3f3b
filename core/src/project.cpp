#include "zoo/project.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <set>
#include <unordered_map>

#include "text_file_util.h"
#include "zoo/atomic_file.h"
#include "zoo/error.h"
#include "zoo/mesh_io.h"

namespace zoo {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;
using json = nlohmann::json;

namespace {

constexpr const char* kFormatName = "zooworld-project";
constexpr char kSidecarMagic[8] = {'Z', 'O', 'O', 'W', 'G', 'H', 'T', 'S'};
constexpr size_t kSidecarHeader = 48;  // magic 8, version/#V/#bones/K 4 x u32, 3 x u64 hashes

std::function<void(std::string_view)>& save_hook() {
  static std::function<void(std::string_view)> hook;
  return hook;
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// ------------------------------------------------------------------------------------------------ hashing
// FNV-1a, 64 bit: simple, stable across platforms and builds (the fingerprint is stored in files).
struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i) {
      h ^= b[i];
      h *= 1099511628211ull;
    }
  }
  void u64(std::uint64_t v) {
    unsigned char b[8];
    for (int i = 0; i < 8; ++i) b[i] = static_cast<unsigned char>(v >> (8 * i));
    bytes(b, 8);
  }
  void i64(long long v) { u64(static_cast<std::uint64_t>(v)); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v == 0.0 ? 0.0 : v)); }  // -0 == +0
  void str(std::string_view s) {
    u64(s.size());
    bytes(s.data(), s.size());
  }
};

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

// --------------------------------------------------------------------------------------- durable writes
/// The project's durable write (zoo/atomic_file.h), with the test hook called as `step` before the rename.
void write_with_save_hook(const std::string& path, std::string_view data, std::string_view step) {
  write_file_durably(path, data, [step] {
    if (save_hook()) save_hook()(step);
  });
}

std::string read_whole_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw IoError(path + ": cannot read " + what + ": it is a folder");
  return detail::read_text_file(path, what);  // binary-safe: the weights sidecar is read with it too
}

// ------------------------------------------------------------------------------------------------ sidecar
void put_u32(std::string& s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
void put_u64(std::string& s, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
std::uint32_t get_u32(const std::string& s, size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + i])) << (8 * i);
  return v;
}
std::uint64_t get_u64(const std::string& s, size_t at) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(s[at + i])) << (8 * i);
  return v;
}
std::uint64_t checksum_of(std::string_view bytes) {
  Fnv f;
  f.bytes(bytes.data(), bytes.size());
  return f.h;
}

std::string sidecar_bytes(const CachedWeights& cw) {
  const WeightsFingerprint& fp = cw.fingerprint;
  validate_skin_weights(cw.weights, fp.vertex_count, fp.bone_count, "cached weights");
  const SkinWeights& w = cw.weights;
  const size_t n = static_cast<size_t>(w.vertex_count()) * static_cast<size_t>(w.influences);
  std::string s;
  s.reserve(kSidecarHeader + n * 12 + 8);
  s.append(kSidecarMagic, 8);
  put_u32(s, kWeightsSidecarVersion);
  put_u32(s, static_cast<std::uint32_t>(fp.vertex_count));
  put_u32(s, static_cast<std::uint32_t>(fp.bone_count));
  put_u32(s, static_cast<std::uint32_t>(w.influences));
  put_u64(s, fp.mesh_hash);
  put_u64(s, fp.skeleton_hash);
  put_u64(s, fp.settings_hash);
  for (Eigen::Index i = 0; i < w.bone.rows(); ++i)
    for (Eigen::Index k = 0; k < w.bone.cols(); ++k) put_u32(s, static_cast<std::uint32_t>(w.bone(i, k)));
  for (Eigen::Index i = 0; i < w.weight.rows(); ++i)
    for (Eigen::Index k = 0; k < w.weight.cols(); ++k) put_u64(s, std::bit_cast<std::uint64_t>(w.weight(i, k)));
  put_u64(s, checksum_of(s));
  return s;
}

CachedWeights parse_sidecar(const std::string& path, const std::string& s, std::uint64_t* checksum) {
  auto fail = [&](const std::string& what) -> void { throw ParseError(path, 0, what); };
  if (s.size() < 8 || std::memcmp(s.data(), kSidecarMagic, 8) != 0)
    fail(s.empty() ? "empty file, not a ZooWorld weights cache" : "not a ZooWorld weights cache (wrong magic)");
  if (s.size() < kSidecarHeader + 8)
    fail("truncated: " + std::to_string(s.size()) + " bytes, shorter than the header (" +
         std::to_string(kSidecarHeader + 8) + " bytes at least)");
  const std::uint32_t version = get_u32(s, 8);
  if (version > static_cast<std::uint32_t>(kWeightsSidecarVersion))
    fail("written by a newer ZooWorld (weights cache version " + std::to_string(version) + "; this one reads " +
         std::to_string(kWeightsSidecarVersion) + ")");
  if (version == 0) fail("corrupt header: version 0");
  const std::uint32_t nv = get_u32(s, 12), nb = get_u32(s, 16), k = get_u32(s, 20);
  if (nv == 0 || nv > 500000000u) fail("corrupt header: vertex count " + std::to_string(nv));
  if (nb == 0 || nb > 1000000u) fail("corrupt header: bone count " + std::to_string(nb));
  if (k < 1 || k > static_cast<std::uint32_t>(kMaxInfluences))
    fail("corrupt header: " + std::to_string(k) + " influences per vertex (1.." + std::to_string(kMaxInfluences) + ")");
  const size_t n = static_cast<size_t>(nv) * k;
  const size_t expected = kSidecarHeader + n * 12 + 8;
  if (s.size() < expected)
    fail("truncated: " + std::to_string(s.size()) + " bytes, expected " + std::to_string(expected) + " for " +
         std::to_string(nv) + " vertices x " + std::to_string(k) + " influences");
  if (s.size() > expected)
    fail(std::to_string(s.size() - expected) + " unexpected bytes after the end (expected " + std::to_string(expected) +
         " bytes for " + std::to_string(nv) + " vertices x " + std::to_string(k) + " influences)");
  const std::uint64_t stored = get_u64(s, expected - 8);
  const std::uint64_t actual = checksum_of(std::string_view(s).substr(0, expected - 8));
  if (stored != actual) fail("corrupt: checksum mismatch (stored " + hex64(stored) + ", content " + hex64(actual) + ")");
  CachedWeights cw;
  cw.fingerprint.vertex_count = static_cast<int>(nv);
  cw.fingerprint.bone_count = static_cast<int>(nb);
  cw.fingerprint.mesh_hash = get_u64(s, 24);
  cw.fingerprint.skeleton_hash = get_u64(s, 32);
  cw.fingerprint.settings_hash = get_u64(s, 40);
  SkinWeights& w = cw.weights;
  w.influences = static_cast<int>(k);
  w.bone.resize(nv, k);
  w.weight.resize(nv, k);
  size_t at = kSidecarHeader;
  for (std::uint32_t i = 0; i < nv; ++i)
    for (std::uint32_t j = 0; j < k; ++j, at += 4) w.bone(i, j) = static_cast<int>(get_u32(s, at));
  for (std::uint32_t i = 0; i < nv; ++i)
    for (std::uint32_t j = 0; j < k; ++j, at += 8) w.weight(i, j) = std::bit_cast<double>(get_u64(s, at));
  try {
    validate_skin_weights(w, static_cast<int>(nv), static_cast<int>(nb), "weights");
  } catch (const InvalidInput& e) {
    fail(std::string("invalid content: ") + e.what());
  }
  if (checksum) *checksum = stored;
  return cw;
}

// ------------------------------------------------------------------------------------------ JSON writing
// Pretty printing with a fixed key order (ordered_json keeps insertion order), two-space indent, and
// small flat values (vectors, joints, handles) on one line so that the file stays readable.
bool is_flat(const ojson& j, int depth) {
  if (j.is_primitive()) return true;
  if (depth == 0) return false;
  for (const auto& e : j) {
    if (!is_flat(e, depth - 1)) return false;
  }
  return true;
}

std::string inline_form(const ojson& j) {
  if (j.is_primitive()) return j.dump();
  std::string s;
  if (j.is_array()) {
    s = "[";
    bool first = true;
    for (const auto& e : j) {
      if (!first) s += ", ";
      first = false;
      s += inline_form(e);
    }
    return s + "]";
  }
  s = "{";
  bool first = true;
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (!first) s += ", ";
    first = false;
    s += ojson(it.key()).dump() + ": " + inline_form(it.value());
  }
  return s + "}";
}

void pretty(const ojson& j, std::string& out, int indent) {
  if (j.is_primitive() || j.empty()) {
    out += j.is_primitive() ? j.dump() : (j.is_array() ? "[]" : "{}");
    return;
  }
  if (is_flat(j, 2)) {
    std::string s = inline_form(j);
    if (s.size() + static_cast<size_t>(indent) <= 110) {
      out += s;
      return;
    }
  }
  const std::string pad(static_cast<size_t>(indent) + 2, ' ');
  out += j.is_array() ? "[\n" : "{\n";
  bool first = true;
  if (j.is_array()) {
    for (const auto& e : j) {
      if (!first) out += ",\n";
      first = false;
      out += pad;
      pretty(e, out, indent + 2);
    }
  } else {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (!first) out += ",\n";
      first = false;
      out += pad + ojson(it.key()).dump() + ": ";
      pretty(it.value(), out, indent + 2);
    }
  }
  out += "\n" + std::string(static_cast<size_t>(indent), ' ') + (j.is_array() ? "]" : "}");
}

ojson vec3_json(const Vec3& v) { return ojson::array({v.x(), v.y(), v.z()}); }

const char* source_name(WeightsSource s) { return s == WeightsSource::BoneHeat ? "bone-heat" : "imported"; }
const char* energy_name(ArapEnergy e) { return e == ArapEnergy::Spokes ? "spokes" : "spokes-and-rims"; }

// Relative path of `file` seen from `dir` (both made absolute lexically), generic separators.
std::string relative_to(const fs::path& file, const fs::path& dir) {
  const fs::path f = fs::absolute(file).lexically_normal();
  const fs::path d = fs::absolute(dir).lexically_normal();
  const fs::path rel = f.lexically_relative(d);
  return rel.empty() ? f.generic_string() : rel.generic_string();
}

fs::path project_dir(const std::string& project_path) {
  return fs::absolute(fs::path(project_path)).lexically_normal().parent_path();
}

// --------------------------------------------------------------------------------------- JSON reading
std::string escape_pointer(const std::string& key) {
  std::string s;
  for (char c : key) {
    if (c == '~')
      s += "~0";
    else if (c == '/')
      s += "~1";
    else
      s += c;
  }
  return s;
}

std::string found(const json& v) {
  std::string s = v.dump(-1, ' ', false, json::error_handler_t::replace);
  if (v.is_object() && s.size() > 40) return "an object";
  if (v.is_array() && s.size() > 40) return "an array of " + std::to_string(v.size());
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

/// Validating accessors that name the JSON pointer of the value at fault.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}
  [[noreturn]] void fail(const std::string& ptr, const std::string& what) const {
    throw ParseError(file_, 0, (ptr.empty() ? std::string("/") : ptr) + ": " + what);
  }
  const json& object(const json& v, const std::string& ptr, const char* what = "an object") const {
    if (!v.is_object()) fail(ptr, std::string("expected ") + what + ", found " + found(v));
    return v;
  }
  const json& array(const json& v, const std::string& ptr, const char* what = "an array") const {
    if (!v.is_array()) fail(ptr, std::string("expected ") + what + ", found " + found(v));
    return v;
  }
  const json& field(const json& obj, const std::string& ptr, const char* key) const {
    auto it = obj.find(key);
    if (it == obj.end()) fail(ptr, std::string("missing field \"") + key + "\"");
    return *it;
  }
  const json* optional(const json& obj, const char* key) const {
    auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
  }
  double number(const json& v, const std::string& ptr, const char* what = "a number") const {
    if (!v.is_number()) fail(ptr, std::string("expected ") + what + ", found " + found(v));
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(ptr, std::string("expected ") + what + ", found " + found(v));
    return x;
  }
  double positive(const json& v, const std::string& ptr) const {
    const double x = number(v, ptr, "a positive number");
    if (!(x > 0)) fail(ptr, "expected a positive number, found " + found(v));
    return x;
  }
  long long integer(const json& v, const std::string& ptr, long long lo, long long hi) const {
    const std::string what = "a whole number in " + std::to_string(lo) + ".." + std::to_string(hi);
    if (!v.is_number()) fail(ptr, "expected " + what + ", found " + found(v));
    const double x = v.get<double>();
    if (!(std::floor(x) == x) || x < static_cast<double>(lo) || x > static_cast<double>(hi))
      fail(ptr, "expected " + what + ", found " + found(v));
    return v.is_number_integer() ? v.get<long long>() : static_cast<long long>(x);
  }
  std::string string(const json& v, const std::string& ptr, const char* what = "a string") const {
    if (!v.is_string()) fail(ptr, std::string("expected ") + what + ", found " + found(v));
    return v.get<std::string>();
  }
  bool boolean(const json& v, const std::string& ptr) const {
    if (!v.is_boolean()) fail(ptr, "expected true or false, found " + found(v));
    return v.get<bool>();
  }
  Vec3 vec3(const json& v, const std::string& ptr) const {
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
      fail(ptr, "expected an array of 3 numbers, found " + found(v));
    Vec3 p(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
    if (!p.allFinite()) fail(ptr, "expected an array of 3 finite numbers, found " + found(v));
    return p;
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

/// nlohmann's parse error -> "FILE:LINE: column C: not valid JSON: ...".
[[noreturn]] void throw_json_syntax(const std::string& path, const std::string& text, const json::parse_error& e) {
  const size_t byte = e.byte == 0 ? 0 : e.byte - 1;  // e.byte is 1-based
  int line = 1, col = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  std::string what = e.what();
  const auto at = what.find("column ");
  if (at != std::string::npos) {
    const auto colon = what.find(": ", at);
    if (colon != std::string::npos) what = what.substr(colon + 2);
  }
  std::string msg = "column " + std::to_string(col) + ": not valid JSON: " + what;
  if (e.byte >= text.size()) msg += " (the file ends early: truncated?)";
  throw ParseError(path, line, msg);
}

Skeleton read_skeleton_json(const Reader& r, const json& root) {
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

int bone_by_name(const Skeleton& sk, const std::string& name) {
  const int j = sk.find(name);
  return j < 0 ? -1 : sk.bone_of_joint(j);
}

}  // namespace

// ===================================================================================================== API

const char* up_axis_name(UpAxis up) { return up == UpAxis::Y ? "Y" : "Z"; }

SkinningMethod parse_skinning_method(std::string_view name) {
  if (name == "lbs") return SkinningMethod::Linear;
  if (name == "dqs") return SkinningMethod::DualQuaternion;
  throw InvalidInput("skinning method '" + std::string(name) + "' is not one of lbs, dqs");
}

std::string weights_sidecar_path(const std::string& project_path) { return project_path + ".weights"; }

void set_project_save_hook_for_testing(std::function<void(std::string_view step)> hook) { save_hook() = std::move(hook); }

std::uint64_t mesh_fingerprint_hash(const Mesh& m) {
  Fnv f;
  f.str("mesh");
  f.i64(m.V.rows());
  f.i64(m.F.rows());
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    for (int c = 0; c < 3; ++c) f.f64(m.V(i, c));
  for (Eigen::Index i = 0; i < m.F.rows(); ++i)
    for (int c = 0; c < 3; ++c) f.i64(m.F(i, c));
  return f.h;
}

std::uint64_t skeleton_fingerprint_hash(const Skeleton& s) {
  Fnv f;
  f.str("skeleton");
  f.i64(s.joint_count());
  for (const Joint& j : s.joints()) {
    f.str(j.name);
    f.i64(j.parent);
    for (int c = 0; c < 3; ++c) f.f64(j.position[c]);
  }
  return f.h;
}

std::uint64_t weights_settings_hash(WeightsSource source, const BoneHeatOptions& o) {
  Fnv f;
  f.str(source_name(source));
  f.i64(o.influences);
  if (source == WeightsSource::BoneHeat) {
    f.f64(o.min_weight);
    f.f64(o.heat_constant);
    f.i64(o.visibility ? 1 : 0);
  }
  return f.h;
}

WeightsFingerprint weights_fingerprint(const Mesh& surface, const Skeleton& skeleton, WeightsSource source,
                                       const BoneHeatOptions& options) {
  WeightsFingerprint fp;
  fp.vertex_count = surface.vertex_count();
  fp.bone_count = skeleton.bone_count();
  fp.mesh_hash = mesh_fingerprint_hash(surface);
  fp.skeleton_hash = skeleton_fingerprint_hash(skeleton);
  fp.settings_hash = weights_settings_hash(source, options);
  return fp;
}

std::uint64_t write_weights_sidecar(const std::string& path, const CachedWeights& weights) {
  const std::string bytes = sidecar_bytes(weights);
  write_with_save_hook(path, bytes, "weights");
  return get_u64(bytes, bytes.size() - 8);
}

CachedWeights read_weights_sidecar(const std::string& path, std::uint64_t* checksum) {
  return parse_sidecar(path, read_whole_file(path, "weights cache"), checksum);
}

std::string stale_weights_reason(const Project& p, const Mesh& surface) {
  if (!p.weights) return "no weights are cached";
  const WeightsFingerprint& fp = p.weights->fingerprint;
  if (fp.vertex_count != surface.vertex_count())
    return "the cached weights are for " + std::to_string(fp.vertex_count) + " vertices, the mesh has " +
           std::to_string(surface.vertex_count());
  if (fp.bone_count != p.skeleton.bone_count())
    return "the cached weights are for " + std::to_string(fp.bone_count) + " bones, the skeleton has " +
           std::to_string(p.skeleton.bone_count());
  if (fp.mesh_hash != mesh_fingerprint_hash(surface))
    return "the mesh " + p.mesh_path + " changed since the weights were computed";
  if (fp.skeleton_hash != skeleton_fingerprint_hash(p.skeleton))
    return "the skeleton changed since the weights were computed";
  if (fp.settings_hash != weights_settings_hash(p.weights_source, p.bone_heat))
    return "the weight settings (source, influences, bone-heat options) changed since the weights were computed";
  if (p.weights->weights.influences != p.bone_heat.influences)
    return "the cached weights have " + std::to_string(p.weights->weights.influences) +
           " influences per vertex, the project asks for " + std::to_string(p.bone_heat.influences);
  return "";
}

void set_project_weights(Project& p, SkinWeights weights, WeightsSource source, const Mesh& surface) {
  validate_skin_weights(weights, surface.vertex_count(), p.skeleton.bone_count(), "project weights");
  p.weights_source = source;
  p.bone_heat.influences = weights.influences;
  CachedWeights cw;
  cw.fingerprint = weights_fingerprint(surface, p.skeleton, source, p.bone_heat);
  cw.weights = std::move(weights);
  p.weights = std::move(cw);
}

RigOptions rig_options_from_project(const Project& p) {
  RigOptions o;
  o.pseudo.delta = p.pseudo_delta;
  for (const auto& [name, d] : p.bone_delta) {
    const int j = p.skeleton.find(name);
    if (j < 0) throw InvalidInput("project: per-bone delta for an unknown joint '" + name + "'");
    const int b = p.skeleton.bone_of_joint(j);
    if (b < 0) throw InvalidInput("project: per-bone delta for the root joint '" + name + "' (no bone ends there)");
    o.pseudo.bone_delta[b] = d;
  }
  o.weights = p.bone_heat;
  o.skinning = p.skinning;
  o.iterations = p.iterations;
  o.arap.energy = p.arap_energy;
  return o;
}

PseudoMesh pseudo_mesh_from_project(const Project& p) {
  PseudoMesh pm = build_pseudo_mesh(p.skeleton, rig_options_from_project(p).pseudo);
  const int n = pm.mesh.vertex_count();
  for (const auto& [v, d] : p.pseudo_offsets) {
    if (v < 0 || v >= n)
      throw InvalidInput("project: hand edit of pseudo-mesh vertex " + std::to_string(v) + ", but the pseudo mesh has " +
                         std::to_string(n) + " vertices");
    if (!d.allFinite()) throw InvalidInput("project: hand edit of pseudo-mesh vertex " + std::to_string(v) + " is not finite");
    pm.mesh.V.row(v) += d.transpose();
  }
  return pm;
}

// ------------------------------------------------------------------------------------------------- save

namespace {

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
    if (!(d > 0) || !std::isfinite(d)) throw InvalidInput(where + "per-bone delta of '" + name + "' must be finite and > 0");
  }
  for (const auto& [v, d] : p.pseudo_offsets)
    if (v < 0 || !d.allFinite()) throw InvalidInput(where + "bad hand edit of pseudo vertex " + std::to_string(v));
  const BoneHeatOptions& h = p.bone_heat;
  if (h.influences < 1 || h.influences > kMaxInfluences)
    throw InvalidInput(where + "influences must be 1.." + std::to_string(kMaxInfluences));
  if (!(h.min_weight >= 0 && h.min_weight < 1)) throw InvalidInput(where + "min weight must be in [0, 1)");
  if (!(h.heat_constant > 0) || !std::isfinite(h.heat_constant)) throw InvalidInput(where + "heat constant must be > 0");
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
  if (!p.extra.is_null() && !p.extra.is_object()) throw InvalidInput(where + "extra must be an object or null");
}

}  // namespace

std::string format_project_json(const std::string& path, const Project& p, std::uint64_t sidecar_checksum) {
  validate_for_save(path, p);
  ojson j;
  j["format"] = kFormatName;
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
  w["source"] = source_name(p.weights_source);
  w["influences"] = p.bone_heat.influences;
  w["min_weight"] = p.bone_heat.min_weight;
  w["heat_constant"] = p.bone_heat.heat_constant;
  w["visibility"] = p.bone_heat.visibility;
  if (p.weights) {
    w["cache"] = fs::path(weights_sidecar_path(path)).filename().string();
    w["cache_checksum"] = hex64(sidecar_checksum);
  } else {
    w["cache"] = nullptr;
  }
  j["weights"] = std::move(w);
  j["skinning"] = skinning_method_name(p.skinning);
  j["arap"] = ojson{{"iterations", p.iterations}, {"energy", energy_name(p.arap_energy)}};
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
  j["animation"] = ojson(p.animation);
  if (p.extra.is_object())
    for (auto it = p.extra.begin(); it != p.extra.end(); ++it)
      if (!j.contains(it.key())) j[it.key()] = ojson(it.value());
  std::string out;
  try {
    pretty(j, out, 0);
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput("save_project " + path + ": " + e.what() + " (names and strings must be UTF-8)");
  }
  out += "\n";
  return out;
}

void save_project(const std::string& path, const Project& p) {
  // Everything that can fail on the data is done before any file is touched.
  std::string sidecar;
  std::uint64_t checksum = 0;
  if (p.weights) {
    if (p.weights->fingerprint.bone_count != p.skeleton.bone_count())
      throw InvalidInput("save_project " + path + ": the cached weights are for " +
                         std::to_string(p.weights->fingerprint.bone_count) + " bones, the skeleton has " +
                         std::to_string(p.skeleton.bone_count()));
    sidecar = sidecar_bytes(*p.weights);
    checksum = get_u64(sidecar, sidecar.size() - 8);
  }
  const std::string text = format_project_json(path, p, checksum);
  if (p.weights) {
    const std::string sp = weights_sidecar_path(path);
    // Unchanged weights are not rewritten (most saves: pose, animation, settings).
    bool same = false;
    std::error_code ec;
    if (fs::is_regular_file(sp, ec) && fs::file_size(sp, ec) == sidecar.size()) {
      try {
        same = read_whole_file(sp, "weights cache") == sidecar;
      } catch (const Error&) {
        same = false;
      }
    }
    if (!same) {
      write_with_save_hook(sp, sidecar, "weights");
      if (save_hook()) save_hook()("weights renamed");
    }
  }
  write_with_save_hook(path, text, "project");
}

// ------------------------------------------------------------------------------------------------- load

Project load_project(const std::string& path, const ProjectLoadOptions& options, ProjectLoadReport* report) {
  const std::string text = read_whole_file(path, "project");
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw ParseError(path, 0, "empty file, not a ZooWorld project");
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    throw_json_syntax(path, text, e);
  }
  const Reader r(path);
  if (!root.is_object()) r.fail("", "expected a ZooWorld project (a JSON object), found " + found(root));
  const json* fmt = r.optional(root, "format");
  if (!fmt) r.fail("", "not a ZooWorld project: missing field \"format\" (expected \"zooworld-project\")");
  if (!fmt->is_string() || fmt->get<std::string>() != kFormatName)
    r.fail("/format", std::string("expected \"") + kFormatName + "\", found " + found(*fmt));
  const json& ver = r.field(root, "", "version");
  const long long version = r.integer(ver, "/version", 1, 1000000000);
  if (version > kProjectFormatVersion)
    r.fail("/version", "written by a newer ZooWorld (version " + std::to_string(version) + "; this one reads " +
                           std::to_string(kProjectFormatVersion) + ")");

  Project p;
  // mesh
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
  // up, units
  const json& up_json = r.field(root, "", "up");
  const std::string up = r.string(up_json, "/up", "\"Y\" or \"Z\"");
  if (up == "Y" || up == "y")
    p.up = UpAxis::Y;
  else if (up == "Z" || up == "z")
    p.up = UpAxis::Z;
  else
    r.fail("/up", "expected \"Y\" or \"Z\", found " + found(up_json));
  p.metres_per_unit = r.positive(r.field(root, "", "metres_per_unit"), "/metres_per_unit");
  // skeleton
  p.skeleton = read_skeleton_json(r, root);
  // pseudo mesh
  const json& pm = r.object(r.field(root, "", "pseudo_mesh"), "/pseudo_mesh");
  {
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
  // The pseudo mesh itself: the parameters must build one, and edits/handles must name its vertices.
  int pseudo_vertices = 0;
  try {
    pseudo_vertices = build_pseudo_mesh(p.skeleton, rig_options_from_project(p).pseudo).mesh.vertex_count();
  } catch (const InvalidInput& e) {
    r.fail("/pseudo_mesh", std::string("cannot build the pseudo mesh: ") + e.what());
  }
  {
    size_t i = 0;
    for (const auto& [v, d] : p.pseudo_offsets) {
      if (v >= pseudo_vertices) {
        // Find the entry's index for the message.
        const json& vo = pm["vertex_offsets"];
        for (i = 0; i < vo.size(); ++i)
          if (vo[i]["vertex"].get<double>() == v) break;
        r.fail("/pseudo_mesh/vertex_offsets/" + std::to_string(i) + "/vertex",
               "pseudo vertex " + std::to_string(v) + " does not exist (the pseudo mesh has " +
                   std::to_string(pseudo_vertices) + " vertices)");
      }
    }
  }
  // weights settings
  const json& w = r.object(r.field(root, "", "weights"), "/weights");
  const json& src_json = r.field(w, "/weights", "source");
  const std::string src = r.string(src_json, "/weights/source", "\"bone-heat\" or \"imported\"");
  if (src == "bone-heat")
    p.weights_source = WeightsSource::BoneHeat;
  else if (src == "imported")
    p.weights_source = WeightsSource::Imported;
  else
    r.fail("/weights/source", "expected \"bone-heat\" or \"imported\", found " + found(src_json));
  p.bone_heat.influences = static_cast<int>(r.integer(r.field(w, "/weights", "influences"), "/weights/influences", 1, kMaxInfluences));
  if (const json* x = r.optional(w, "min_weight")) {
    p.bone_heat.min_weight = r.number(*x, "/weights/min_weight", "a number in [0, 1)");
    if (!(p.bone_heat.min_weight >= 0 && p.bone_heat.min_weight < 1))
      r.fail("/weights/min_weight", "expected a number in [0, 1), found " + found(*x));
  }
  if (const json* x = r.optional(w, "heat_constant")) p.bone_heat.heat_constant = r.positive(*x, "/weights/heat_constant");
  if (const json* x = r.optional(w, "visibility")) p.bone_heat.visibility = r.boolean(*x, "/weights/visibility");
  std::string cache_name;
  std::string cache_checksum;
  if (const json* c = r.optional(w, "cache"); c && !c->is_null()) {
    cache_name = r.string(*c, "/weights/cache", "a file name or null");
    if (cache_name.empty() || cache_name.find('/') != std::string::npos || cache_name == "." || cache_name == "..")
      r.fail("/weights/cache", "expected a file name beside the project (no folder), found " + found(*c));
    if (const json* cs = r.optional(w, "cache_checksum")) {
      cache_checksum = r.string(*cs, "/weights/cache_checksum", "16 hexadecimal digits");
      if (cache_checksum.size() != 16 || cache_checksum.find_first_not_of("0123456789abcdef") != std::string::npos)
        r.fail("/weights/cache_checksum", "expected 16 hexadecimal digits, found " + found(*cs));
    }
  }
  // posing
  p.skinning = SkinningMethod::Linear;
  {
    const json& s = r.field(root, "", "skinning");
    const std::string m = r.string(s, "/skinning", "\"lbs\" or \"dqs\"");
    if (m == "lbs")
      p.skinning = SkinningMethod::Linear;
    else if (m == "dqs")
      p.skinning = SkinningMethod::DualQuaternion;
    else
      r.fail("/skinning", "expected \"lbs\" or \"dqs\", found " + found(s));
  }
  if (const json* a = r.optional(root, "arap")) {
    r.object(*a, "/arap");
    if (const json* it = r.optional(*a, "iterations"))
      p.iterations = static_cast<int>(r.integer(*it, "/arap/iterations", 0, 1000000));
    if (const json* e = r.optional(*a, "energy")) {
      const std::string en = r.string(*e, "/arap/energy", "\"spokes\" or \"spokes-and-rims\"");
      if (en == "spokes")
        p.arap_energy = ArapEnergy::Spokes;
      else if (en == "spokes-and-rims")
        p.arap_energy = ArapEnergy::SpokesAndRims;
      else
        r.fail("/arap/energy", "expected \"spokes\" or \"spokes-and-rims\", found " + found(*e));
    }
  }
  if (const json* hs = r.optional(root, "handles")) {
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
  if (const json* a = r.optional(root, "animation")) p.animation = *a;
  static const std::set<std::string> known = {"format", "version",  "mesh",      "up",   "metres_per_unit",
                                              "skeleton", "pseudo_mesh", "weights", "skinning", "arap",
                                              "handles", "animation"};
  for (auto it = root.begin(); it != root.end(); ++it)
    if (!known.count(it.key())) p.extra[it.key()] = it.value();

  // The weights cache.
  auto warn = [&](const std::string& s) {
    if (report) report->warnings.push_back(s);
  };
  if (!cache_name.empty()) {
    const std::string sp = (project_dir(path) / cache_name).string();
    std::error_code ec;
    if (!fs::exists(sp, ec)) {
      warn(sp + ": the weights cache is missing; the weights will be recomputed");
    } else {
      std::optional<CachedWeights> cw;
      std::uint64_t checksum = 0;
      try {
        cw = read_weights_sidecar(sp, &checksum);
      } catch (const Error& e) {
        if (!options.ignore_damaged_weights) throw;
        warn(std::string(e.what()) + "; the weights will be recomputed");
      }
      if (cw) {
        if (!cache_checksum.empty() && hex64(checksum) != cache_checksum) {
          warn(sp + ": the weights cache belongs to another save of the project (checksum " + hex64(checksum) +
               ", the project expects " + cache_checksum + "; an interrupted save?); it is ignored and the weights "
               "will be recomputed");
        } else {
          p.weights = std::move(*cw);
          if (p.weights->fingerprint.bone_count != p.skeleton.bone_count() ||
              p.weights->fingerprint.skeleton_hash != skeleton_fingerprint_hash(p.skeleton))
            warn(sp + ": the cached weights are stale: the skeleton changed since they were computed");
          else if (p.weights->fingerprint.settings_hash != weights_settings_hash(p.weights_source, p.bone_heat))
            warn(sp + ": the cached weights are stale: the weight settings changed since they were computed");
        }
      }
    }
  }
  return p;
}

// ---------------------------------------------------------------------------------------------- rig bridge

Rig rig_from_project(const Project& p, const ProgressCallback& progress, const RigFromProjectOptions& options,
                     RigFromProjectReport* report) {
  RigFromProjectReport local;
  RigFromProjectReport& rep = report ? *report : local;
  rep = RigFromProjectReport{};
  auto t = std::chrono::steady_clock::now();
  Mesh surface = read_mesh(p.mesh_path);
  rep.read_ms = ms_since(t);

  t = std::chrono::steady_clock::now();
  const RigOptions ro = rig_options_from_project(p);
  PseudoMesh pm = pseudo_mesh_from_project(p);
  rep.pseudo_ms = ms_since(t);

  t = std::chrono::steady_clock::now();
  SkinWeights w;
  const std::string stale = stale_weights_reason(p, surface);
  if (stale.empty()) {
    w = p.weights->weights;
  } else {
    rep.stale_reason = stale;
    if (!options.recompute_stale_weights)
      throw InvalidInput("project weights cannot be used: " + stale + " (recompute them, e.g. with `zooworld-cli rig`)");
    w = compute_bone_heat_weights(surface, p.skeleton, p.bone_heat, progress, &rep.bone_heat);
    rep.weights_recomputed = true;
  }
  rep.weights_ms = ms_since(t);

  t = std::chrono::steady_clock::now();
  Rig rig = Rig::assemble(std::move(surface), p.skeleton, std::move(pm), std::move(w), ro);
  std::vector<int> hv;
  bool any_target = false;
  for (const ProjectHandle& h : p.handles) {
    if (!h.joint.empty()) {
      const int j = p.skeleton.find(h.joint);
      if (j < 0) throw InvalidInput("project: handle joint '" + h.joint + "' is not in the skeleton");
      hv.push_back(rig.pseudo_mesh().joint_vertex[j]);
    } else {
      hv.push_back(h.pseudo_vertex);
    }
    any_target = any_target || h.target.has_value();
  }
  rig.set_handles(hv);
  rep.assemble_ms = ms_since(t);
  if (any_target) {
    t = std::chrono::steady_clock::now();
    Points targets = rig.handle_positions();
    for (size_t k = 0; k < p.handles.size(); ++k)
      if (p.handles[k].target) targets.row(static_cast<Eigen::Index>(k)) = p.handles[k].target->transpose();
    rig.pose(targets, options.restore_iterations);
    rep.pose_ms = ms_since(t);
  }
  return rig;
}

void update_project_from_rig(Project& p, const Rig& rig) {
  const Skeleton& sk = rig.skeleton();
  const RigOptions& ro = rig.options();
  const PseudoMesh& pm = rig.pseudo_mesh();
  const PseudoMesh built = build_pseudo_mesh(sk, ro.pseudo);
  if (built.mesh.V.rows() != pm.mesh.V.rows() || built.mesh.F.rows() != pm.mesh.F.rows() || built.mesh.F != pm.mesh.F)
    throw InvalidInput("project: the rig's pseudo mesh was not built from its skeleton (" +
                       std::to_string(pm.mesh.vertex_count()) + " vertices; build_pseudo_mesh gives " +
                       std::to_string(built.mesh.vertex_count()) + "); a project stores only built pseudo meshes");
  p.skeleton = sk;
  p.pseudo_delta = ro.pseudo.delta;
  p.bone_delta.clear();
  for (const auto& [b, d] : ro.pseudo.bone_delta) p.bone_delta[sk.joint(sk.bone(b).child_joint).name] = d;
  p.pseudo_offsets.clear();
  for (Eigen::Index v = 0; v < pm.mesh.V.rows(); ++v) {
    const Vec3 d = (pm.mesh.V.row(v) - built.mesh.V.row(v)).transpose();
    if (d != Vec3::Zero()) p.pseudo_offsets[static_cast<int>(v)] = d;
  }
  p.bone_heat = ro.weights;
  p.bone_heat.influences = rig.weights().influences;
  p.skinning = ro.skinning;
  p.iterations = ro.iterations;
  p.arap_energy = ro.arap.energy;
  CachedWeights cw;
  cw.weights = rig.weights();
  cw.fingerprint = weights_fingerprint(rig.surface(), sk, p.weights_source, p.bone_heat);
  p.weights = std::move(cw);
  p.handles.clear();
  const Points targets = rig.handle_positions();
  const std::vector<int>& hv = rig.handles();
  for (size_t k = 0; k < hv.size(); ++k) {
    ProjectHandle h;
    const int v = hv[k];
    int joint = -1;
    for (int j = 0; j < sk.joint_count(); ++j)
      if (pm.joint_vertex[j] == v) joint = j;
    if (joint >= 0)
      h.joint = sk.joint(joint).name;
    else
      h.pseudo_vertex = v;
    const Vec3 target = targets.row(static_cast<Eigen::Index>(k)).transpose();
    if (target != pm.mesh.V.row(v).transpose()) h.target = target;
    p.handles.push_back(std::move(h));
  }
}

Project project_from_rig(const Rig& rig, const std::string& mesh_path, UpAxis up, double metres_per_unit,
                         WeightsSource source) {
  Project p;
  p.mesh_path = fs::absolute(fs::path(mesh_path)).lexically_normal().string();
  p.up = up;
  p.metres_per_unit = metres_per_unit;
  p.weights_source = source;
  update_project_from_rig(p, rig);
  return p;
}

}  // namespace zoo
