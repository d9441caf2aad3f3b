#include "zoo/gltf_export.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "zoo/atomic_file.h"
#include "zoo/error.h"
#include "zoo/mesh.h"
#include "zoo/util.h"

namespace zoo {

namespace {

// glTF-Validator 2.0: a vertex's WEIGHTS are summed in float32 (component by component, each JOINTS/WEIGHTS set
// in turn) and must be 1 within 2e-7 per non-zero weight.
constexpr double kValidatorWeightTolerance = 2e-7;
constexpr std::size_t kMaxBufferBytes = static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());

bool valid_utf8(const std::string& s) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned c = p[i];
    std::size_t len;
    std::uint32_t cp;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      len = 2;
      cp = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      len = 3;
      cp = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      len = 4;
      cp = c & 0x07;
    } else {
      return false;
    }
    if (i + len > n) return false;
    for (std::size_t k = 1; k < len; ++k) {
      if ((p[i + k] & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (p[i + k] & 0x3F);
    }
    if ((len == 2 && cp < 0x80) || (len == 3 && cp < 0x800) || (len == 4 && (cp < 0x10000 || cp > 0x10FFFF)) ||
        (cp >= 0xD800 && cp <= 0xDFFF))
      return false;
    i += len;
  }
  return true;
}

// Percent-encoding of a file name for a relative URI (RFC 3986 unreserved characters kept).
std::string uri_encode(const std::string& s) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : s) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

double key_frame(const ExportScene& s, const GltfOptions& o, int k) {
  return o.times_from_zero ? static_cast<double>(k) : static_cast<double>(s.first_frame) + k;
}

void check_gltf_limits(const ExportScene& s, const GltfOptions& o) {
  validate_export_scene(s);
  if (!(s.metres_per_unit > 0) || !std::isfinite(s.metres_per_unit))
    throw InvalidInput("glTF export: metres_per_unit must be positive and finite");
  if (!valid_utf8(s.name)) throw InvalidInput("glTF export: the mesh name is not valid UTF-8");
  for (int b = 0; b < s.bone_count(); ++b)
    if (!valid_utf8(s.bones[b].name))
      throw InvalidInput("glTF export: the name of bone " + std::to_string(b) + " is not valid UTF-8");
  if (!valid_utf8(o.animation_name)) throw InvalidInput("glTF export: the animation name is not valid UTF-8");
  if (s.bone_count() > 65536)
    throw InvalidInput("glTF export: " + std::to_string(s.bone_count()) + " bones; JOINTS hold at most 65536");
  if (!o.times_from_zero && s.first_frame < 0)
    throw InvalidInput("glTF export: first frame " + std::to_string(s.first_frame) +
                       " would give negative key times (glTF forbids them); export with times from zero");
  float prev = -1.0f;
  for (int k = 0; k < s.frame_count(); ++k) {
    const float t = static_cast<float>(key_frame(s, o, k) / s.fps);
    if (!std::isfinite(t) || !(t > prev))
      throw InvalidInput("glTF export: key time of frame " + std::to_string(s.first_frame + k) +
                         " is not finite or not after the previous one in float32 (fps " + std::to_string(s.fps) + ")");
    prev = t;
  }
  // Bytes of the buffer (upper bound) must fit the 32-bit offsets tinygltf writes.
  const double nv = static_cast<double>(s.V.rows()), nb = s.bone_count(), nf = s.frame_count();
  const double bytes = nv * (12 + 12 + 2 * (8 + 16)) + 12.0 * static_cast<double>(s.F.rows()) + 64 * nb + 4 * nf +
                       nb * nf * (12 + 16) + (o.scale_channels ? 12 * nf : 0);
  if (bytes > static_cast<double>(kMaxBufferBytes))
    throw InvalidInput("glTF export: the scene needs about " + std::to_string(static_cast<long long>(bytes / 1e6)) +
                       " MB of buffer data; the exporter writes at most 2 GiB");
}

// Appends 4-byte aligned buffer views to the model's one buffer and makes accessors on them.
class BufferBuilder {
 public:
  explicit BufferBuilder(tinygltf::Model& m, std::size_t reserve) : m_(m) {
    m_.buffers.resize(1);
    m_.buffers[0].data.reserve(reserve);
  }

  template <class T>
  int view(const std::vector<T>& data, int target) {
    std::vector<unsigned char>& buf = m_.buffers[0].data;
    buf.resize((buf.size() + 3) / 4 * 4, 0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = buf.size();
    v.byteLength = data.size() * sizeof(T);
    v.target = target;
    const std::size_t at = buf.size();
    buf.resize(at + v.byteLength);
    if (v.byteLength > 0) std::memcpy(buf.data() + at, data.data(), v.byteLength);  // (no null pointer)
    m_.bufferViews.push_back(std::move(v));
    return static_cast<int>(m_.bufferViews.size()) - 1;
  }

  int accessor(int view, std::size_t byte_offset, int component_type, int type, std::size_t count,
               std::vector<double> min = {}, std::vector<double> max = {}) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.byteOffset = byte_offset;
    a.componentType = component_type;
    a.type = type;
    a.count = count;
    a.minValues = std::move(min);
    a.maxValues = std::move(max);
    m_.accessors.push_back(std::move(a));
    return static_cast<int>(m_.accessors.size()) - 1;
  }

 private:
  tinygltf::Model& m_;
};

// Exact per-component bounds of float data with `dim` components per element (what the validator recomputes).
void float_bounds(const float* data, std::size_t count, int dim, std::vector<double>& lo, std::vector<double>& hi) {
  lo.assign(static_cast<std::size_t>(dim), std::numeric_limits<double>::infinity());
  hi.assign(static_cast<std::size_t>(dim), -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < count; ++i)
    for (int c = 0; c < dim; ++c) {
      const double x = data[i * static_cast<std::size_t>(dim) + static_cast<std::size_t>(c)];
      lo[static_cast<std::size_t>(c)] = std::min(lo[static_cast<std::size_t>(c)], x);
      hi[static_cast<std::size_t>(c)] = std::max(hi[static_cast<std::size_t>(c)], x);
    }
}

// The float32 sum the validator computes for one vertex: component c of every set, then c + 1, ...
float validator_weight_sum(const float* w, int used, int sets, int* nonzero) {
  float acc = 0.0f;
  int n = 0;
  for (int c = 0; c < 4; ++c)
    for (int set = 0; set < sets; ++set) {
      const int slot = set * 4 + c;
      if (slot < used && w[slot] != 0.0f) {
        acc = acc + w[slot];
        ++n;
      }
    }
  *nonzero = n;
  return acc;
}

// One vertex's influences for glTF: merged per bone, largest first, float32 weights whose validator sum is 1.
// Returns the number of used slots (>= 1); bone[i], weight[i] for i < used.
int float_influences(const ExportScene& s, Eigen::Index v, int sets, std::array<int, 8>& bone,
                     std::array<float, 8>& weight) {
  std::array<std::pair<double, int>, 8> inf;
  int used = 0;
  for (Eigen::Index k = 0; k < s.influence_weight.cols(); ++k) {
    const double w = s.influence_weight(v, k);
    if (!(w > 0)) continue;
    const int b = s.influence_bone(v, k);
    int i = 0;
    while (i < used && inf[static_cast<std::size_t>(i)].second != b) ++i;
    if (i < used)
      inf[static_cast<std::size_t>(i)].first += w;
    else
      inf[static_cast<std::size_t>(used++)] = {w, b};
  }
  for (int i = 1; i < used; ++i)  // insertion sort: largest weight first, then lower bone index
    for (int j = i; j > 0; --j) {
      auto& a = inf[static_cast<std::size_t>(j - 1)];
      auto& b = inf[static_cast<std::size_t>(j)];
      if (b.first > a.first || (b.first == a.first && b.second < a.second))
        std::swap(a, b);
      else
        break;
    }
  double sum = 0;
  for (int i = 0; i < used; ++i) sum += inf[static_cast<std::size_t>(i)].first;
  int kept = 0;
  for (int i = 0; i < used; ++i) {
    const float f = static_cast<float>(inf[static_cast<std::size_t>(i)].first / sum);
    if (f == 0.0f) continue;  // vanishes in float32 (sorted: only the smallest can)
    bone[static_cast<std::size_t>(kept)] = inf[static_cast<std::size_t>(i)].second;
    weight[static_cast<std::size_t>(kept)] = f;
    ++kept;
  }
  if (kept == 0) {  // cannot happen for weights summing to 1; keep the file valid anyway
    bone[0] = inf[0].second;
    weight[0] = 1.0f;
    return 1;
  }
  // Renormalise after the cast: the largest weight takes up the rounding of the others.
  double rest = 0;
  for (int i = 1; i < kept; ++i) rest += weight[static_cast<std::size_t>(i)];
  weight[0] = static_cast<float>(1.0 - rest);
  int nonzero = 0;
  for (int step = 0; step < 16; ++step) {
    const float acc = validator_weight_sum(weight.data(), kept, sets, &nonzero);
    if (std::abs(static_cast<double>(acc) - 1.0) <= 0.5 * kValidatorWeightTolerance * nonzero) return kept;
    weight[0] = std::nextafter(weight[0], acc > 1.0f ? 0.0f : 2.0f);
  }
  const float acc = validator_weight_sum(weight.data(), kept, sets, &nonzero);
  if (std::abs(static_cast<double>(acc) - 1.0) <= 0.99 * kValidatorWeightTolerance * nonzero) return kept;
  throw InvalidInput("glTF export: the weights of vertex " + std::to_string(v) + " cannot be normalised in float32");
}

Eigen::Vector4d quaternion_xyzw(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  return Eigen::Vector4d(q.x(), q.y(), q.z(), q.w());
}

std::vector<double> to_vector(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
std::vector<double> to_vector(const Eigen::Vector4d& v) { return {v.x(), v.y(), v.z(), v.w()}; }

template <class J>
void fill_joints(const std::vector<std::array<int, 8>>& bone, const std::vector<int>& used, int set,
                 std::vector<J>& out) {
  const std::size_t n = bone.size();
  out.assign(4 * n, J(0));
  for (std::size_t v = 0; v < n; ++v)
    for (int c = 0; c < 4; ++c) {
      const int slot = set * 4 + c;
      if (slot < used[v])
        out[4 * v + static_cast<std::size_t>(c)] = static_cast<J>(bone[v][static_cast<std::size_t>(slot)]);
    }
}

/// What the stages of build_model share: the scene in glTF's frame (Y-up, metres), the model being built and
/// its one buffer, and the node layout (mesh node, [armature node], bone nodes).
struct ModelBuild {
  ModelBuild(const ExportScene& scene, const GltfOptions& options)
      : s(scene),
        o(options),
        C(y_up_metres(scene)),
        n(static_cast<std::size_t>(scene.V.rows())),
        nb(scene.bone_count()),
        nf(scene.frame_count()),
        mesh_name(scene.name.empty() ? std::string("mesh") : scene.name),
        armature_name(unique_armature_name(scene, mesh_name)),
        armature_node(root_bone_count(scene) > 1),
        B(m, n * 72 + static_cast<std::size_t>(scene.F.rows()) * 12 +
                 static_cast<std::size_t>(nb) * (64 + static_cast<std::size_t>(nf) * 28) + 4 * nf + 64) {}
  const ExportScene& s;
  const GltfOptions& o;
  const YUpMetres C;
  const std::size_t n;  ///< vertices
  const int nb, nf;     ///< bones, frames
  const std::string mesh_name;
  const std::string armature_name;
  const bool armature_node;  ///< more than one root bone: a node above them
  tinygltf::Model m;
  BufferBuilder B;
  // add_nodes:
  int mesh_node = 0, arm_node = -1, first_bone = 1, root_bone = -1;
  std::vector<Eigen::Isometry3d> bind;  ///< per bone: the bind pose in glTF's frame
  std::vector<Eigen::Vector4d> rest_q;  ///< per bone: the rest rotation (x, y, z, w), w >= 0
};

/// POSITION and NORMAL (given normals of zero length replaced by computed ones).
void add_vertices(ModelBuild& mb, tinygltf::Primitive& prim, const ProgressCallback& progress) {
  const ExportScene& s = mb.s;
  const YUpMetres& C = mb.C;
  BufferBuilder& B = mb.B;
  const std::size_t n = mb.n;
  report_progress(progress, 0.05, "vertices");
  std::vector<float> pos(3 * n), nrm(3 * n);
  const Points computed = s.N.rows() == 0 ? vertex_normals(s.V, s.F) : Points();
  Points fallback;  // computed normals for given normals of zero length
  const Points& N = s.N.rows() == 0 ? computed : s.N;
  for (std::size_t v = 0; v < n; ++v) {
    const Eigen::Index i = static_cast<Eigen::Index>(v);
    const Eigen::Vector3d p = C.point(s.V.row(i).transpose());
    Eigen::Vector3d d = C.direction(N.row(i).transpose());
    if (!(d.norm() > 1e-30)) {
      if (fallback.rows() == 0) fallback = vertex_normals(s.V, s.F);
      d = C.direction(fallback.row(i).transpose());
    }
    d.normalize();
    for (int c = 0; c < 3; ++c) {
      pos[3 * v + static_cast<std::size_t>(c)] = static_cast<float>(p[c]);
      nrm[3 * v + static_cast<std::size_t>(c)] = static_cast<float>(d[c]);
    }
  }
  std::vector<double> lo, hi;
  float_bounds(pos.data(), n, 3, lo, hi);
  prim.attributes["POSITION"] = B.accessor(B.view(pos, TINYGLTF_TARGET_ARRAY_BUFFER), 0, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                           TINYGLTF_TYPE_VEC3, n, lo, hi);
  prim.attributes["NORMAL"] =
      B.accessor(B.view(nrm, TINYGLTF_TARGET_ARRAY_BUFFER), 0, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
}

/// The indices: uint16 only while the primitive-restart value 65535 cannot occur.
void add_indices(ModelBuild& mb, tinygltf::Primitive& prim) {
  const ExportScene& s = mb.s;
  BufferBuilder& B = mb.B;
  const std::size_t n = mb.n;
  const std::size_t ni = 3 * static_cast<std::size_t>(s.F.rows());
  if (n <= 65535) {
    std::vector<std::uint16_t> idx(ni);
    for (std::size_t i = 0; i < ni; ++i)
      idx[i] = static_cast<std::uint16_t>(s.F(static_cast<Eigen::Index>(i / 3), static_cast<Eigen::Index>(i % 3)));
    prim.indices = B.accessor(B.view(idx, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER), 0,
                              TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, ni);
  } else {
    std::vector<std::uint32_t> idx(ni);
    for (std::size_t i = 0; i < ni; ++i)
      idx[i] = static_cast<std::uint32_t>(s.F(static_cast<Eigen::Index>(i / 3), static_cast<Eigen::Index>(i % 3)));
    prim.indices = B.accessor(B.view(idx, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER), 0,
                              TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, ni);
  }
}

/// JOINTS_k / WEIGHTS_k sets of four (one or two), weights summing to 1 in float32 as the validator checks.
void add_skin_weights(ModelBuild& mb, tinygltf::Primitive& prim, const ProgressCallback& progress) {
  const ExportScene& s = mb.s;
  BufferBuilder& B = mb.B;
  const std::size_t n = mb.n;
  const int nb = mb.nb;
  report_progress(progress, 0.25, "skin weights");
  int max_used = 1;
  for (Eigen::Index v = 0; v < s.V.rows(); ++v) {
    int c = 0;
    for (Eigen::Index k = 0; k < s.influence_weight.cols(); ++k) {
      if (!(s.influence_weight(v, k) > 0)) continue;
      bool dup = false;
      for (Eigen::Index j = 0; j < k; ++j)
        dup |= s.influence_weight(v, j) > 0 && s.influence_bone(v, j) == s.influence_bone(v, k);
      c += dup ? 0 : 1;
    }
    max_used = std::max(max_used, c);
  }
  const int sets = (max_used + 3) / 4;  // K <= 8: one or two sets
  std::vector<std::array<int, 8>> bone(n);
  std::vector<std::array<float, 8>> weight(n);
  std::vector<int> used(n);
  for (std::size_t v = 0; v < n; ++v) {
    bone[v].fill(0);
    weight[v].fill(0.0f);
    used[v] = float_influences(s, static_cast<Eigen::Index>(v), sets, bone[v], weight[v]);
  }
  for (int set = 0; set < sets; ++set) {
    int joints_view;
    if (nb <= 256) {
      std::vector<std::uint8_t> j;
      fill_joints(bone, used, set, j);
      joints_view = B.view(j, TINYGLTF_TARGET_ARRAY_BUFFER);
    } else {
      std::vector<std::uint16_t> j;
      fill_joints(bone, used, set, j);
      joints_view = B.view(j, TINYGLTF_TARGET_ARRAY_BUFFER);
    }
    std::vector<float> w(4 * n, 0.0f);
    for (std::size_t v = 0; v < n; ++v)
      for (int c = 0; c < 4; ++c)
        if (set * 4 + c < used[v])
          w[4 * v + static_cast<std::size_t>(c)] = weight[v][static_cast<std::size_t>(set * 4 + c)];
    const std::string k = std::to_string(set);
    prim.attributes["JOINTS_" + k] = B.accessor(
        joints_view, 0, nb <= 256 ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE : TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
        TINYGLTF_TYPE_VEC4, n);
    prim.attributes["WEIGHTS_" + k] =
        B.accessor(B.view(w, TINYGLTF_TARGET_ARRAY_BUFFER), 0, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, n);
  }
}

/// The nodes (mesh without transform, [armature], bones with their rest locals) and the scene.
void add_nodes(ModelBuild& mb) {
  const ExportScene& s = mb.s;
  const YUpMetres& C = mb.C;
  tinygltf::Model& m = mb.m;
  const int nb = mb.nb;
  const bool armature_node = mb.armature_node;
  const std::string& mesh_name = mb.mesh_name;
  const std::string& armature_name = mb.armature_name;
  std::vector<Eigen::Isometry3d>& bind = mb.bind;
  bind.resize(static_cast<std::size_t>(nb));
  for (int b = 0; b < nb; ++b)
    bind[static_cast<std::size_t>(b)] = C.rigid(s.bones[static_cast<std::size_t>(b)].bind_global);
  const int mesh_node = mb.mesh_node;
  const int arm_node = mb.arm_node = armature_node ? 1 : -1;
  const int first_bone = mb.first_bone = armature_node ? 2 : 1;
  m.nodes.resize(static_cast<std::size_t>(first_bone + nb));
  m.nodes[mesh_node].name = mesh_name;
  m.nodes[mesh_node].mesh = 0;
  m.nodes[mesh_node].skin = 0;
  if (armature_node) m.nodes[static_cast<std::size_t>(arm_node)].name = armature_name;
  std::vector<Eigen::Vector4d>& rest_q = mb.rest_q;
  rest_q.resize(static_cast<std::size_t>(nb));
  int& root_bone = mb.root_bone;
  for (int b = 0; b < nb; ++b) {
    tinygltf::Node& node = m.nodes[static_cast<std::size_t>(first_bone + b)];
    node.name = s.bones[static_cast<std::size_t>(b)].name;
    const Eigen::Isometry3d L = bone_local(s, bind, b);
    rest_q[static_cast<std::size_t>(b)] = quaternion_xyzw(L.linear());
    if (rest_q[static_cast<std::size_t>(b)].w() < 0)
      rest_q[static_cast<std::size_t>(b)] = -rest_q[static_cast<std::size_t>(b)];
    if (!L.translation().isZero(0)) node.translation = to_vector(Eigen::Vector3d(L.translation()));
    if (rest_q[static_cast<std::size_t>(b)] != Eigen::Vector4d(0, 0, 0, 1))
      node.rotation = to_vector(rest_q[static_cast<std::size_t>(b)]);
    const ExportBone& eb = s.bones[static_cast<std::size_t>(b)];
    tinygltf::Value::Object extras;  // what an importer needs to rebuild the skeleton (rig_import.h)
    if (!eb.head_joint.empty()) extras["zooworld_head_joint"] = tinygltf::Value(eb.head_joint);
    if (eb.tail)
      extras["zooworld_tail"] =
          tinygltf::Value(bone_tail_property(C.point(*eb.tail), bind[static_cast<std::size_t>(b)]));
    if (!extras.empty()) node.extras = tinygltf::Value(std::move(extras));
    const int parent = eb.parent;
    if (parent >= 0)
      m.nodes[static_cast<std::size_t>(first_bone + parent)].children.push_back(first_bone + b);
    else if (armature_node)
      m.nodes[static_cast<std::size_t>(arm_node)].children.push_back(first_bone + b);
    else
      root_bone = first_bone + b;
  }
  tinygltf::Scene scene;
  scene.name = mesh_name;
  scene.nodes = {mesh_node, armature_node ? arm_node : root_bone};
  m.scenes.push_back(std::move(scene));
  m.defaultScene = 0;
}

/// The skin: inverse bind matrices and the joints.
void add_skin(ModelBuild& mb) {
  tinygltf::Model& m = mb.m;
  BufferBuilder& B = mb.B;
  const int nb = mb.nb, first_bone = mb.first_bone;
  const std::vector<Eigen::Isometry3d>& bind = mb.bind;
  const std::string& armature_name = mb.armature_name;
  const int arm_node = mb.arm_node, root_bone = mb.root_bone;
  const bool armature_node = mb.armature_node;
  std::vector<float> ibm(16 * static_cast<std::size_t>(nb));
  for (int b = 0; b < nb; ++b) {
    Eigen::Matrix4d M = bind[static_cast<std::size_t>(b)].inverse().matrix();
    M.row(3) << 0, 0, 0, 1;
    for (int i = 0; i < 16; ++i)
      ibm[16 * static_cast<std::size_t>(b) + static_cast<std::size_t>(i)] =
          static_cast<float>(M.data()[i]);  // column-major
  }
  tinygltf::Skin skin;
  skin.name = armature_name;
  skin.inverseBindMatrices =
      B.accessor(B.view(ibm, 0), 0, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, static_cast<std::size_t>(nb));
  for (int b = 0; b < nb; ++b) skin.joints.push_back(first_bone + b);
  skin.skeleton = armature_node ? arm_node : root_bone;
  m.skins.push_back(std::move(skin));
}

/// The animation: one key per frame, LINEAR; translation and rotation (sign-continuous quaternions) per bone,
/// and constant scale channels if asked.
void add_animation(ModelBuild& mb, const ProgressCallback& progress) {
  const ExportScene& s = mb.s;
  const GltfOptions& o = mb.o;
  const YUpMetres& C = mb.C;
  BufferBuilder& B = mb.B;
  const int nb = mb.nb, nf = mb.nf, first_bone = mb.first_bone;
  std::vector<double> lo, hi;
  report_progress(progress, 0.45, "animation");
  std::vector<float> times(static_cast<std::size_t>(nf));
  for (int k = 0; k < nf; ++k) times[static_cast<std::size_t>(k)] = static_cast<float>(key_frame(s, o, k) / s.fps);
  const std::size_t nbf = static_cast<std::size_t>(nb) * static_cast<std::size_t>(nf);
  std::vector<float> trans(3 * nbf), rot(4 * nbf);
  std::vector<Eigen::Vector4d> prev = mb.rest_q;
  std::vector<Eigen::Isometry3d> g(static_cast<std::size_t>(nb));
  for (int k = 0; k < nf; ++k) {
    if (k % 32 == 0) report_progress(progress, 0.45 + 0.3 * k / nf, "animation");
    for (int b = 0; b < nb; ++b)
      g[static_cast<std::size_t>(b)] = C.rigid(s.frames[static_cast<std::size_t>(k)][static_cast<std::size_t>(b)]);
    for (int b = 0; b < nb; ++b) {
      const Eigen::Isometry3d L = bone_local(s, g, b);
      Eigen::Vector4d q = quaternion_xyzw(L.linear());
      if (q.dot(prev[static_cast<std::size_t>(b)]) < 0) q = -q;  // sign continuity: interpolate the short way
      prev[static_cast<std::size_t>(b)] = q;
      const std::size_t at = static_cast<std::size_t>(b) * static_cast<std::size_t>(nf) + static_cast<std::size_t>(k);
      for (int c = 0; c < 3; ++c) trans[3 * at + static_cast<std::size_t>(c)] = static_cast<float>(L.translation()[c]);
      for (int c = 0; c < 4; ++c) rot[4 * at + static_cast<std::size_t>(c)] = static_cast<float>(q[c]);
    }
  }
  float_bounds(times.data(), times.size(), 1, lo, hi);
  const int time_acc = B.accessor(B.view(times, 0), 0, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR,
                                  static_cast<std::size_t>(nf), lo, hi);
  const int trans_view = B.view(trans, 0);
  const int rot_view = B.view(rot, 0);
  int scale_acc = -1;
  if (o.scale_channels) {
    const std::vector<float> ones(3 * static_cast<std::size_t>(nf), 1.0f);
    scale_acc =
        B.accessor(B.view(ones, 0), 0, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, static_cast<std::size_t>(nf));
  }
  tinygltf::Animation anim;
  anim.name = o.animation_name.empty() ? std::string("clip") : o.animation_name;
  auto channel = [&](int node, const char* path, int output) {
    tinygltf::AnimationSampler smp;
    smp.input = time_acc;
    smp.output = output;
    smp.interpolation = "LINEAR";
    anim.samplers.push_back(std::move(smp));
    tinygltf::AnimationChannel ch;
    ch.sampler = static_cast<int>(anim.samplers.size()) - 1;
    ch.target_node = node;
    ch.target_path = path;
    anim.channels.push_back(std::move(ch));
  };
  for (int b = 0; b < nb; ++b) {
    const std::size_t off = static_cast<std::size_t>(b) * static_cast<std::size_t>(nf);
    channel(first_bone + b, "translation",
            B.accessor(trans_view, 12 * off, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                       static_cast<std::size_t>(nf)));
    channel(first_bone + b, "rotation",
            B.accessor(rot_view, 16 * off, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4,
                       static_cast<std::size_t>(nf)));
    if (o.scale_channels) channel(first_bone + b, "scale", scale_acc);
  }
  mb.m.animations.push_back(std::move(anim));
}

tinygltf::Model build_model(const ExportScene& s, const GltfOptions& o, const ProgressCallback& progress) {
  ModelBuild mb(s, o);
  tinygltf::Model& m = mb.m;
  m.asset.version = "2.0";
  m.asset.generator = "ZooWorld glTF exporter (tinygltf)";
  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  add_vertices(mb, prim, progress);
  add_indices(mb, prim);
  add_skin_weights(mb, prim, progress);
  tinygltf::Mesh mesh;
  mesh.name = mb.mesh_name;
  mesh.primitives.push_back(std::move(prim));
  m.meshes.push_back(std::move(mesh));
  add_nodes(mb);
  add_skin(mb);
  add_animation(mb, progress);
  if (m.buffers[0].data.size() > kMaxBufferBytes) throw InvalidInput("glTF export: the buffer data exceeds 2 GiB");
  return std::move(mb.m);
}

// tinygltf serialises with nlohmann::json, which throws on bad input; every failure becomes a zoo::Error.
std::string serialise(tinygltf::Model& m, bool binary, bool pretty) {
  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  bool ok = false;
  try {
    ok = writer.WriteGltfSceneToStream(&m, out, pretty, binary);
  } catch (const std::exception& e) {
    throw InvalidInput(std::string("glTF export: tinygltf cannot serialise the scene: ") + e.what());
  }
  if (!ok || !out) throw InvalidInput("glTF export: tinygltf failed to serialise the scene");
  return std::move(out).str();
}

struct GltfPair {
  std::string json;
  std::vector<unsigned char> bin;
};

// JSON + separate buffer: tinygltf's stream writer would embed the buffer as base64, so the model is serialised
// without buffers and the one buffer entry (byteLength + uri of the .bin) is added to its JSON.
GltfPair gltf_pair(tinygltf::Model m, const std::string& bin_uri, bool pretty) {
  GltfPair out;
  out.bin = std::move(m.buffers[0].data);
  m.buffers.clear();
  const std::string text = serialise(m, false, false);
  try {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
    nlohmann::ordered_json buffer;
    buffer["byteLength"] = out.bin.size();
    buffer["uri"] = bin_uri;
    j["buffers"] = nlohmann::ordered_json::array({buffer});
    out.json = j.dump(pretty ? 2 : -1);
    out.json += '\n';
  } catch (const std::exception& e) {
    throw InvalidInput(std::string("glTF export: cannot write the glTF JSON: ") + e.what());
  }
  return out;
}

}  // namespace

std::string glb_bytes(const ExportScene& scene, const GltfOptions& options, const ProgressCallback& progress) {
  report_progress(progress, 0.0, "checking");
  check_gltf_limits(scene, options);
  tinygltf::Model m = build_model(scene, options, progress);
  report_progress(progress, 0.8, "encoding");
  return serialise(m, true, false);
}

std::vector<std::string> write_gltf(const std::string& path, const ExportScene& scene, const GltfOptions& options,
                                    const ProgressCallback& progress) {
  const std::filesystem::path p(path);
  std::vector<std::string> files{path};
  const std::string ext = ascii_lower(p.extension().string());
  if (ext == ".glb") {
    const std::string bytes = glb_bytes(scene, options, progress);
    report_progress(progress, 0.95, "writing");
    write_file_atomically(path, bytes);
  } else if (ext == ".gltf") {
    report_progress(progress, 0.0, "checking");
    check_gltf_limits(scene, options);
    tinygltf::Model m = build_model(scene, options, progress);
    report_progress(progress, 0.8, "encoding");
    // The .bin under a name made from its content (walk.3f2a...c1.bin), which the .gltf refers to: a reader
    // of the old .gltf keeps finding the old .bin until the new .gltf replaces it (atomic_file.h).
    const std::string_view bin(reinterpret_cast<const char*>(m.buffers[0].data.data()), m.buffers[0].data.size());
    const std::string bin_name = content_name(p.stem().string() + ".", bin, ".bin");
    const GltfPair pair = gltf_pair(std::move(m), uri_encode(bin_name), options.pretty_json);
    report_progress(progress, 0.95, "writing");
    const std::string bin_path = (p.parent_path() / bin_name).string();
    write_file_with_sidecar(path, pair.json, bin_path,
                            std::string_view(reinterpret_cast<const char*>(pair.bin.data()), pair.bin.size()),
                            p.stem().string() + ".", ".bin");
    files.push_back(bin_path);
  } else {
    throw InvalidInput(path + ": glTF export writes .glb or .gltf, not '" + p.extension().string() + "'");
  }
  if (progress) progress(1.0, "done");  // the files are in place: a late "cancel" changes nothing
  return files;
}

std::vector<std::string> write_gltf(const std::string& path, const ExportScene& scene,
                                    const ProgressCallback& progress) {
  return write_gltf(path, scene, GltfOptions{}, progress);
}

}  // namespace zoo
