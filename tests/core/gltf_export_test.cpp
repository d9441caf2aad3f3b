// glTF export: read back with tinygltf (counts, names, accessor bounds, float32 weight sums, inverse bind
// matrices, the skinned-mesh node, animation keys and duration), the surface a client computes from the file
// against the scene's own skinning, axis / unit conversion, .gltf + .bin, and bad input leaving files untouched.
#include "zoo/gltf_export.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <set>

#include "support/export_test_scenes.h"
#include "support/test_support.h"
#include "zoo/atomic_file.h"
#include "zoo/error.h"
#include "zoo/mesh_io.h"

using zoo::ExportScene;
using zoo::test::make_tube_scene;
using zoo::test::TubeSceneOptions;

namespace {

/// The .bin a .gltf's one buffer refers to (its "uri").
std::string gltf_buffer_uri(const std::string& json) {
  return nlohmann::json::parse(json).at("buffers").at(0).at("uri").get<std::string>();
}

tinygltf::Model load(const std::string& path) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  const bool binary = path.size() > 4 && path.substr(path.size() - 4) == ".glb";
  const bool ok =
      binary ? loader.LoadBinaryFromFile(&m, &err, &warn, path) : loader.LoadASCIIFromFile(&m, &err, &warn, path);
  EXPECT_TRUE(ok) << err;
  EXPECT_TRUE(err.empty()) << err;
  EXPECT_TRUE(warn.empty()) << warn;
  return m;
}

// Elements of an accessor, tightly packed (the exporter never sets byteStride).
template <class T>
std::vector<T> data_of(const tinygltf::Model& m, int accessor, int components) {
  const tinygltf::Accessor& a = m.accessors.at(static_cast<std::size_t>(accessor));
  const tinygltf::BufferView& v = m.bufferViews.at(static_cast<std::size_t>(a.bufferView));
  EXPECT_EQ(v.byteStride, 0u);
  EXPECT_EQ((v.byteOffset + a.byteOffset) % 4, 0u) << "aligned";
  const std::vector<unsigned char>& b = m.buffers.at(static_cast<std::size_t>(v.buffer)).data;
  const std::size_t bytes = a.count * static_cast<std::size_t>(components) * sizeof(T);
  EXPECT_LE(a.byteOffset + bytes, v.byteLength);
  EXPECT_LE(v.byteOffset + v.byteLength, b.size());
  std::vector<T> out(a.count * static_cast<std::size_t>(components));
  if (v.byteOffset + a.byteOffset + bytes <= b.size())
    std::memcpy(out.data(), b.data() + v.byteOffset + a.byteOffset, bytes);
  return out;
}

std::vector<int> joints_of(const tinygltf::Model& m, int accessor) {
  const tinygltf::Accessor& a = m.accessors.at(static_cast<std::size_t>(accessor));
  std::vector<int> out;
  if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE)
    for (auto j : data_of<std::uint8_t>(m, accessor, 4)) out.push_back(j);
  else
    for (auto j : data_of<std::uint16_t>(m, accessor, 4)) out.push_back(j);
  return out;
}

int node_named(const tinygltf::Model& m, const std::string& name) {
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes[i].name == name) return static_cast<int>(i);
  return -1;
}

std::vector<int> parents_of(const tinygltf::Model& m) {
  std::vector<int> parent(m.nodes.size(), -1);
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    for (int c : m.nodes[i].children) {
      EXPECT_EQ(parent.at(static_cast<std::size_t>(c)), -1) << "node " << c << " has two parents";
      parent.at(static_cast<std::size_t>(c)) = static_cast<int>(i);
    }
  return parent;
}

Eigen::Isometry3d trs(const std::vector<double>& t, const std::vector<double>& r) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (!t.empty()) T.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  if (!r.empty()) T.linear() = Eigen::Quaterniond(r[3], r[0], r[1], r[2]).normalized().toRotationMatrix();
  return T;
}

// Global rest transform of every node from the node TRS.
std::vector<Eigen::Isometry3d> rest_globals(const tinygltf::Model& m) {
  const std::vector<int> parent = parents_of(m);
  std::vector<Eigen::Isometry3d> g(m.nodes.size());
  std::vector<bool> done(m.nodes.size(), false);
  std::function<void(std::size_t)> visit = [&](std::size_t i) {
    if (done[i]) return;
    const Eigen::Isometry3d L = trs(m.nodes[i].translation, m.nodes[i].rotation);
    if (parent[i] >= 0) {
      visit(static_cast<std::size_t>(parent[i]));
      g[i] = g[static_cast<std::size_t>(parent[i])] * L;
    } else {
      g[i] = L;
    }
    done[i] = true;
  };
  for (std::size_t i = 0; i < m.nodes.size(); ++i) visit(i);
  return g;
}

// Global transform of every node at key k of animation 0 (nodes without channels keep their rest TRS).
std::vector<Eigen::Isometry3d> animated_globals(const tinygltf::Model& m, std::size_t k) {
  tinygltf::Model a = m;
  const tinygltf::Animation& anim = m.animations.at(0);
  for (const tinygltf::AnimationChannel& ch : anim.channels) {
    const tinygltf::AnimationSampler& smp = anim.samplers.at(static_cast<std::size_t>(ch.sampler));
    tinygltf::Node& node = a.nodes.at(static_cast<std::size_t>(ch.target_node));
    if (ch.target_path == "translation") {
      const auto v = data_of<float>(m, smp.output, 3);
      node.translation = {v[3 * k], v[3 * k + 1], v[3 * k + 2]};
    } else if (ch.target_path == "rotation") {
      const auto v = data_of<float>(m, smp.output, 4);
      node.rotation = {v[4 * k], v[4 * k + 1], v[4 * k + 2], v[4 * k + 3]};
    }
  }
  return rest_globals(a);
}

Eigen::Matrix4d ibm_of(const std::vector<float>& ibm, std::size_t j) {
  Eigen::Matrix4d M;
  for (int i = 0; i < 16; ++i) M.data()[i] = ibm[16 * j + static_cast<std::size_t>(i)];
  return M;
}

// What a glTF client shows at key k: LBS with the file's joints, weights, inverse bind matrices and keys.
zoo::Points client_skinning(const tinygltf::Model& m, std::size_t k) {
  const tinygltf::Primitive& p = m.meshes.at(0).primitives.at(0);
  const tinygltf::Skin& skin = m.skins.at(0);
  const auto pos = data_of<float>(m, p.attributes.at("POSITION"), 3);
  const auto ibm = data_of<float>(m, skin.inverseBindMatrices, 16);
  const auto g = animated_globals(m, k);
  std::vector<Eigen::Matrix4d> J(skin.joints.size());
  for (std::size_t j = 0; j < J.size(); ++j)
    J[j] = g[static_cast<std::size_t>(skin.joints[j])].matrix() * ibm_of(ibm, j);
  const std::size_t n = pos.size() / 3;
  zoo::Points out = zoo::Points::Zero(static_cast<Eigen::Index>(n), 3);
  for (int set = 0; p.attributes.count("JOINTS_" + std::to_string(set)); ++set) {
    const auto joints = joints_of(m, p.attributes.at("JOINTS_" + std::to_string(set)));
    const auto w = data_of<float>(m, p.attributes.at("WEIGHTS_" + std::to_string(set)), 4);
    for (std::size_t v = 0; v < n; ++v) {
      const Eigen::Vector4d x(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2], 1.0);
      for (int c = 0; c < 4; ++c) {
        const double wc = w[4 * v + static_cast<std::size_t>(c)];
        if (wc != 0)
          out.row(static_cast<Eigen::Index>(v)) +=
              wc * (J[static_cast<std::size_t>(joints[4 * v + static_cast<std::size_t>(c)])] * x).head<3>().transpose();
      }
    }
  }
  return out;
}

zoo::Points to_y_up_metres(const ExportScene& s, const zoo::Points& P) {
  const zoo::YUpMetres C = zoo::y_up_metres(s);
  zoo::Points out(P.rows(), 3);
  for (Eigen::Index v = 0; v < P.rows(); ++v) out.row(v) = C.point(P.row(v).transpose()).transpose();
  return out;
}

double diagonal(const zoo::Points& P) { return (P.colwise().maxCoeff() - P.colwise().minCoeff()).norm(); }

std::size_t files_in(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    (void)e;
    ++n;
  }
  return n;
}

// Everything the unit tests can check about a file written from `s` (the validator checks the rest).
void check_file(const tinygltf::Model& m, const ExportScene& s, const zoo::GltfOptions& o = {}) {
  const int nb = s.bone_count(), nf = s.frame_count();
  const bool multi_root = zoo::root_bone_count(s) > 1;
  ASSERT_EQ(m.meshes.size(), 1u);
  ASSERT_EQ(m.skins.size(), 1u);
  ASSERT_EQ(m.animations.size(), 1u);
  ASSERT_EQ(m.scenes.size(), 1u);
  EXPECT_EQ(m.defaultScene, 0);
  EXPECT_EQ(m.asset.version, "2.0");
  ASSERT_EQ(m.nodes.size(), static_cast<std::size_t>(1 + (multi_root ? 1 : 0) + nb));
  const std::vector<int> parent = parents_of(m);

  // The mesh node: a scene root without any transform, with the mesh and the skin.
  const tinygltf::Node& mesh_node = m.nodes[0];
  EXPECT_EQ(mesh_node.name, s.name);
  EXPECT_EQ(mesh_node.mesh, 0);
  EXPECT_EQ(mesh_node.skin, 0);
  EXPECT_TRUE(mesh_node.translation.empty() && mesh_node.rotation.empty() && mesh_node.scale.empty() &&
              mesh_node.matrix.empty())
      << "a skinned-mesh node has no transform";
  EXPECT_EQ(parent[0], -1);

  // Bones: one node each, named from the skeleton, the hierarchy of the scene.
  const tinygltf::Skin& skin = m.skins[0];
  ASSERT_EQ(skin.joints.size(), static_cast<std::size_t>(nb));
  for (int b = 0; b < nb; ++b) {
    const int node = skin.joints[static_cast<std::size_t>(b)];
    EXPECT_EQ(m.nodes.at(static_cast<std::size_t>(node)).name, s.bones[static_cast<std::size_t>(b)].name);
    EXPECT_EQ(node_named(m, s.bones[static_cast<std::size_t>(b)].name), node);
    const int pb = s.bones[static_cast<std::size_t>(b)].parent;
    if (pb >= 0) {
      EXPECT_EQ(parent[static_cast<std::size_t>(node)], skin.joints[static_cast<std::size_t>(pb)]);
    }
  }
  std::vector<int> roots = m.scenes[0].nodes;
  ASSERT_EQ(roots.size(), 2u);
  EXPECT_EQ(roots[0], 0);
  if (multi_root) {
    const int arm = roots[1];
    EXPECT_EQ(m.nodes[static_cast<std::size_t>(arm)].name, "Armature");
    EXPECT_EQ(skin.skeleton, arm);
    EXPECT_TRUE(m.nodes[static_cast<std::size_t>(arm)].translation.empty() &&
                m.nodes[static_cast<std::size_t>(arm)].rotation.empty());
    for (int b = 0; b < nb; ++b)
      if (s.bones[static_cast<std::size_t>(b)].parent < 0) {
        EXPECT_EQ(parent[static_cast<std::size_t>(skin.joints[static_cast<std::size_t>(b)])], arm);
      }
  } else {
    EXPECT_EQ(skin.skeleton, roots[1]);
    EXPECT_EQ(std::find(skin.joints.begin(), skin.joints.end(), roots[1]) - skin.joints.begin(), 0)
        << "the root bone is the skeleton";
  }

  // Inverse bind matrices × rest global = identity; the rest pose is the converted bind pose.
  const zoo::YUpMetres C = zoo::y_up_metres(s);
  const auto ibm = data_of<float>(m, skin.inverseBindMatrices, 16);
  const auto rest = rest_globals(m);
  const double tol = 2e-6 * std::max(1.0, diagonal(to_y_up_metres(s, s.V)));
  for (int b = 0; b < nb; ++b) {
    const int node = skin.joints[static_cast<std::size_t>(b)];
    const Eigen::Matrix4d I = ibm_of(ibm, static_cast<std::size_t>(b)) * rest[static_cast<std::size_t>(node)].matrix();
    EXPECT_LT((I - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff(), tol)
        << s.bones[static_cast<std::size_t>(b)].name;
    EXPECT_EQ(ibm_of(ibm, static_cast<std::size_t>(b)).row(3), Eigen::RowVector4d(0, 0, 0, 1));
    EXPECT_LT((rest[static_cast<std::size_t>(node)].matrix() -
               C.rigid(s.bones[static_cast<std::size_t>(b)].bind_global).matrix())
                  .cwiseAbs()
                  .maxCoeff(),
              tol);
  }

  // Vertices: POSITION with exact bounds, unit normals, triangles as in the scene.
  const tinygltf::Primitive& p = m.meshes[0].primitives.at(0);
  EXPECT_EQ(p.mode, TINYGLTF_MODE_TRIANGLES);
  const tinygltf::Accessor& pa = m.accessors.at(static_cast<std::size_t>(p.attributes.at("POSITION")));
  ASSERT_EQ(pa.count, static_cast<std::size_t>(s.V.rows()));
  const auto pos = data_of<float>(m, p.attributes.at("POSITION"), 3);
  ASSERT_EQ(pa.minValues.size(), 3u);
  ASSERT_EQ(pa.maxValues.size(), 3u);
  for (int c = 0; c < 3; ++c) {
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
    for (std::size_t v = 0; v < pa.count; ++v) {
      lo = std::min(lo, pos[3 * v + static_cast<std::size_t>(c)]);
      hi = std::max(hi, pos[3 * v + static_cast<std::size_t>(c)]);
    }
    EXPECT_EQ(pa.minValues[static_cast<std::size_t>(c)], static_cast<double>(lo)) << "exact min, component " << c;
    EXPECT_EQ(pa.maxValues[static_cast<std::size_t>(c)], static_cast<double>(hi)) << "exact max, component " << c;
  }
  const zoo::Points expect_pos = to_y_up_metres(s, s.V);
  for (Eigen::Index v = 0; v < s.V.rows(); ++v)
    for (int c = 0; c < 3; ++c)
      ASSERT_EQ(pos[3 * static_cast<std::size_t>(v) + static_cast<std::size_t>(c)],
                static_cast<float>(expect_pos(v, c)));
  const auto nrm = data_of<float>(m, p.attributes.at("NORMAL"), 3);
  ASSERT_EQ(nrm.size(), pos.size());
  for (std::size_t v = 0; v < pa.count; ++v)
    ASSERT_NEAR(std::sqrt(double(nrm[3 * v]) * nrm[3 * v] + double(nrm[3 * v + 1]) * nrm[3 * v + 1] +
                          double(nrm[3 * v + 2]) * nrm[3 * v + 2]),
                1.0, 1e-6);
  const tinygltf::Accessor& ia = m.accessors.at(static_cast<std::size_t>(p.indices));
  ASSERT_EQ(ia.count, 3 * static_cast<std::size_t>(s.F.rows()));
  EXPECT_EQ(m.bufferViews.at(static_cast<std::size_t>(ia.bufferView)).target, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  std::vector<std::uint32_t> idx;
  if (ia.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
    EXPECT_LE(s.V.rows(), 65535);
    for (auto i : data_of<std::uint16_t>(m, p.indices, 1)) idx.push_back(i);
  } else {
    EXPECT_EQ(ia.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
    EXPECT_GT(s.V.rows(), 65535);
    idx = data_of<std::uint32_t>(m, p.indices, 1);
  }
  for (Eigen::Index f = 0; f < s.F.rows(); ++f)
    for (int c = 0; c < 3; ++c)
      ASSERT_EQ(idx[3 * static_cast<std::size_t>(f) + static_cast<std::size_t>(c)],
                static_cast<std::uint32_t>(s.F(f, c)));

  // Skin: float32 sums as the validator computes them, no duplicate joints, zero weight <=> joint 0 padding,
  // and the scene's weights per bone.
  int sets = 0;
  while (p.attributes.count("JOINTS_" + std::to_string(sets))) ++sets;
  ASSERT_GE(sets, 1);
  ASSERT_LE(sets, 2);
  EXPECT_EQ(p.attributes.count("WEIGHTS_" + std::to_string(sets - 1)), 1u);
  EXPECT_EQ(p.attributes.count("WEIGHTS_" + std::to_string(sets)), 0u);
  std::vector<std::vector<int>> J;
  std::vector<std::vector<float>> W;
  for (int set = 0; set < sets; ++set) {
    J.push_back(joints_of(m, p.attributes.at("JOINTS_" + std::to_string(set))));
    W.push_back(data_of<float>(m, p.attributes.at("WEIGHTS_" + std::to_string(set)), 4));
  }
  int max_used = 0;
  for (std::size_t v = 0; v < pa.count; ++v) {
    float sum = 0;
    int nonzero = 0;
    std::set<int> seen;
    std::map<int, double> file_w, scene_w;
    for (int c = 0; c < 4; ++c)
      for (int set = 0; set < sets; ++set) {
        const float w = W[static_cast<std::size_t>(set)][4 * v + static_cast<std::size_t>(c)];
        const int j = J[static_cast<std::size_t>(set)][4 * v + static_cast<std::size_t>(c)];
        ASSERT_GE(w, 0.0f);
        ASSERT_LT(j, nb);
        if (w == 0) {
          ASSERT_EQ(j, 0) << "vertex " << v << ": an unused slot is joint 0";
          continue;
        }
        sum = sum + w;  // float32, in the validator's order
        ++nonzero;
        ASSERT_TRUE(seen.insert(j).second) << "vertex " << v << " names joint " << j << " twice";
        file_w[j] = w;
      }
    max_used = std::max(max_used, nonzero);
    ASSERT_LE(std::abs(static_cast<double>(sum) - 1.0), 2e-7 * nonzero) << "vertex " << v << " sums to " << sum;
    for (Eigen::Index k = 0; k < s.influence_weight.cols(); ++k)
      if (s.influence_weight(static_cast<Eigen::Index>(v), k) > 0)
        scene_w[s.influence_bone(static_cast<Eigen::Index>(v), k)] +=
            s.influence_weight(static_cast<Eigen::Index>(v), k);
    ASSERT_EQ(file_w.size(), scene_w.size()) << "vertex " << v;
    for (const auto& [b, w] : scene_w) ASSERT_NEAR(file_w[b], w, 1e-6) << "vertex " << v << " bone " << b;
  }
  EXPECT_EQ(sets, (max_used + 3) / 4) << "a second set only for more than 4 influences";

  // Animation: per bone LINEAR translation + rotation (+ scale), one key per frame at frame / fps.
  const tinygltf::Animation& anim = m.animations[0];
  const int per_bone = o.scale_channels ? 3 : 2;
  ASSERT_EQ(anim.channels.size(), static_cast<std::size_t>(per_bone * nb));
  std::map<std::pair<int, std::string>, int> targets;
  for (const auto& ch : anim.channels) {
    EXPECT_TRUE(targets.emplace(std::make_pair(ch.target_node, ch.target_path), ch.sampler).second)
        << "duplicate target";
    EXPECT_EQ(anim.samplers.at(static_cast<std::size_t>(ch.sampler)).interpolation, "LINEAR");
  }
  for (int b = 0; b < nb; ++b) {
    EXPECT_EQ(targets.count({skin.joints[static_cast<std::size_t>(b)], "translation"}), 1u);
    EXPECT_EQ(targets.count({skin.joints[static_cast<std::size_t>(b)], "rotation"}), 1u);
    EXPECT_EQ(targets.count({skin.joints[static_cast<std::size_t>(b)], "scale"}), o.scale_channels ? 1u : 0u);
  }
  const int input = anim.samplers.at(0).input;
  const auto times = data_of<float>(m, input, 1);
  ASSERT_EQ(times.size(), static_cast<std::size_t>(nf));
  const double t0 = o.times_from_zero ? 0.0 : s.first_frame / s.fps;
  for (int k = 0; k < nf; ++k) EXPECT_FLOAT_EQ(times[static_cast<std::size_t>(k)], static_cast<float>(t0 + k / s.fps));
  const tinygltf::Accessor& ta = m.accessors.at(static_cast<std::size_t>(input));
  ASSERT_EQ(ta.minValues.size(), 1u);
  EXPECT_EQ(ta.minValues[0], static_cast<double>(times.front()));
  EXPECT_EQ(ta.maxValues[0], static_cast<double>(times.back()));
  EXPECT_NEAR(ta.maxValues[0] - ta.minValues[0], (nf - 1) / s.fps, 1e-5) << "animation duration";
  for (const auto& smp : anim.samplers) {
    EXPECT_EQ(smp.input, input) << "one shared time accessor";
    EXPECT_EQ(m.accessors.at(static_cast<std::size_t>(smp.output)).count, static_cast<std::size_t>(nf));
  }
  for (int b = 0; b < nb; ++b) {
    const auto q = data_of<float>(
        m,
        anim.samplers.at(static_cast<std::size_t>(targets[{skin.joints[static_cast<std::size_t>(b)], "rotation"}]))
            .output,
        4);
    for (int k = 0; k < nf; ++k) {
      const std::size_t i = 4 * static_cast<std::size_t>(k);
      const double len = std::sqrt(double(q[i]) * q[i] + double(q[i + 1]) * q[i + 1] + double(q[i + 2]) * q[i + 2] +
                                   double(q[i + 3]) * q[i + 3]);
      ASSERT_NEAR(len, 1.0, 1e-6) << "unit quaternion";
      if (k > 0) {
        const double dot = double(q[i]) * q[i - 4] + double(q[i + 1]) * q[i - 3] + double(q[i + 2]) * q[i - 2] +
                           double(q[i + 3]) * q[i - 1];
        ASSERT_GE(dot, 0.0) << "bone " << b << " frame " << k << ": quaternion sign flips";
      }
    }
  }
  // Every key reproduces the baked bone frame (converted), through the node hierarchy.
  for (int k = 0; k < nf; ++k) {
    const auto g = animated_globals(m, static_cast<std::size_t>(k));
    for (int b = 0; b < nb; ++b)
      ASSERT_LT((g[static_cast<std::size_t>(skin.joints[static_cast<std::size_t>(b)])].matrix() -
                 C.rigid(s.frames[static_cast<std::size_t>(k)][static_cast<std::size_t>(b)]).matrix())
                    .cwiseAbs()
                    .maxCoeff(),
                tol)
          << "frame " << k << " bone " << s.bones[static_cast<std::size_t>(b)].name;
  }
}

// The surface a client computes from the file equals the scene's own LBS (converted) at some frames.
double max_client_deviation(const tinygltf::Model& m, const ExportScene& s) {
  double worst = 0;
  for (int k : {0, s.frame_count() / 3, s.frame_count() - 1}) {
    const zoo::Points want = to_y_up_metres(s, zoo::skin_frame_lbs(s, k));
    const zoo::Points got = client_skinning(m, static_cast<std::size_t>(k));
    worst = std::max(worst, (got - want).rowwise().norm().maxCoeff() / diagonal(want));
  }
  return worst;
}

}  // namespace

TEST(GltfExport, GlbStructureMatchesTheScene) {
  zoo::test::TempDir dir;
  TubeSceneOptions o;
  o.frames = 17;
  o.fps = 30;
  o.first_frame = 5;
  o.rotated_rest = true;
  const ExportScene s = make_tube_scene(o);
  const std::string path = dir.file("tube.glb");
  std::vector<double> fractions;
  zoo::write_gltf(path, s, [&](double f, std::string_view) {
    fractions.push_back(f);
    return true;
  });
  ASSERT_FALSE(fractions.empty());
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end())) << "progress never goes backwards";
  EXPECT_EQ(fractions.back(), 1.0);
  const std::string bytes = zoo::test::read_file(path);
  ASSERT_GT(bytes.size(), 20u);
  EXPECT_EQ(bytes.substr(0, 4), "glTF");
  EXPECT_EQ(bytes.size() % 4, 0u);
  EXPECT_EQ(bytes, zoo::glb_bytes(s)) << "write_gltf writes glb_bytes, deterministically";
  const tinygltf::Model m = load(path);
  check_file(m, s);
  EXPECT_EQ(m.meshes[0].primitives[0].attributes.count("JOINTS_1"), 0u);
  EXPECT_EQ(m.animations[0].name, "clip");
  EXPECT_LT(max_client_deviation(m, s), 1e-6);
  EXPECT_EQ(files_in(dir.path()), 1u);
}

TEST(GltfExport, ZUpMillimetresBecomeYUpMetres) {
  zoo::test::TempDir dir;
  TubeSceneOptions o;
  o.up = zoo::UpAxis::Z;
  o.metres_per_unit = 0.001;
  o.length = 3000;
  o.radius = 200;
  o.rotated_rest = true;
  o.spin = true;
  const ExportScene s = make_tube_scene(o);
  zoo::write_gltf(dir.file("z.glb"), s);
  const tinygltf::Model m = load(dir.file("z.glb"));
  check_file(m, s);
  // Independently of y_up_metres: Z-up (x, y, z) in mm is glTF (x, z, -y) / 1000.
  const auto pos = data_of<float>(m, m.meshes[0].primitives[0].attributes.at("POSITION"), 3);
  for (Eigen::Index v = 0; v < s.V.rows(); v += 7) {
    const std::size_t i = 3 * static_cast<std::size_t>(v);
    EXPECT_NEAR(pos[i], s.V(v, 0) / 1000, 1e-6);
    EXPECT_NEAR(pos[i + 1], s.V(v, 2) / 1000, 1e-6);
    EXPECT_NEAR(pos[i + 2], -s.V(v, 1) / 1000, 1e-6);
  }
  const auto& pa = m.accessors.at(static_cast<std::size_t>(m.meshes[0].primitives[0].attributes.at("POSITION")));
  EXPECT_NEAR(pa.maxValues[1] - pa.minValues[1], 3.0, 1e-6) << "the 3000 mm tube along +Z stands 3 m tall along +Y";
  EXPECT_LT(max_client_deviation(m, s), 1e-6);
}

TEST(GltfExport, GivenNormalsAreRotatedAndZeroOnesComputed) {
  zoo::test::TempDir dir;
  TubeSceneOptions o;
  o.up = zoo::UpAxis::Z;
  ExportScene s = make_tube_scene(o);
  const zoo::Points computed = zoo::vertex_normals(s.V, s.F);
  s.N = zoo::Points::Zero(s.V.rows(), 3);
  s.N.col(0).setConstant(2.0);  // not unit: normalised on export
  s.N.row(4).setZero();         // unusable: the computed normal instead
  zoo::write_gltf(dir.file("n.glb"), s);
  const tinygltf::Model m = load(dir.file("n.glb"));
  const auto nrm = data_of<float>(m, m.meshes[0].primitives[0].attributes.at("NORMAL"), 3);
  EXPECT_EQ(nrm[0], 1.0f);
  EXPECT_EQ(nrm[1], 0.0f);
  EXPECT_EQ(nrm[2], 0.0f);
  // Z-up (x, y, z) -> Y-up (x, z, -y).
  EXPECT_NEAR(nrm[12], computed(4, 0), 1e-6);
  EXPECT_NEAR(nrm[13], computed(4, 2), 1e-6);
  EXPECT_NEAR(nrm[14], -computed(4, 1), 1e-6);
}

TEST(GltfExport, SeveralRootsGetAnArmatureNodeAndUnusedBonesStay) {
  zoo::test::TempDir dir;
  TubeSceneOptions o;
  o.bones = 5;
  o.multi_root = true;
  o.unused_bone = true;
  o.rotated_rest = true;
  ExportScene s = make_tube_scene(o);
  s.name = "Armature";  // the armature node takes a name that neither the mesh nor a bone uses
  zoo::write_gltf(dir.file("multi.glb"), s);
  tinygltf::Model m = load(dir.file("multi.glb"));
  EXPECT_EQ(m.nodes.at(static_cast<std::size_t>(m.scenes[0].nodes[1])).name, "Armature.1");
  s.name = "tube";
  zoo::write_gltf(dir.file("multi.glb"), s);
  m = load(dir.file("multi.glb"));
  check_file(m, s);
  EXPECT_GE(node_named(m, "unused"), 0);
  EXPECT_LT(max_client_deviation(m, s), 1e-6);
}

TEST(GltfExport, EightInfluencesUseASecondSet) {
  zoo::test::TempDir dir;
  TubeSceneOptions o;
  o.bones = 9;
  o.influences = 8;
  o.spread = 8;
  o.rings = 30;
  const ExportScene s = make_tube_scene(o);
  int most = 0;
  for (Eigen::Index v = 0; v < s.V.rows(); ++v)
    most = std::max(most, static_cast<int>((s.influence_weight.row(v).array() > 0).count()));
  ASSERT_EQ(most, 8) << "the test scene really has 8 influences";
  zoo::write_gltf(dir.file("eight.glb"), s);
  const tinygltf::Model m = load(dir.file("eight.glb"));
  check_file(m, s);
  EXPECT_EQ(m.meshes[0].primitives[0].attributes.count("JOINTS_1"), 1u);
  EXPECT_EQ(m.meshes[0].primitives[0].attributes.count("WEIGHTS_1"), 1u);
  EXPECT_LT(max_client_deviation(m, s), 1e-6);

  // Eight columns of which only two are used: one set.
  TubeSceneOptions padded;
  padded.influences = 8;
  const ExportScene p = make_tube_scene(padded);
  zoo::write_gltf(dir.file("padded.glb"), p);
  const tinygltf::Model mp = load(dir.file("padded.glb"));
  check_file(mp, p);
  EXPECT_EQ(mp.meshes[0].primitives[0].attributes.count("JOINTS_1"), 0u);
}

TEST(GltfExport, DuplicateBonesInARowAreMergedAndTinyWeightsKeepTheSum) {
  zoo::test::TempDir dir;
  TubeSceneOptions o;
  o.influences = 5;
  ExportScene s = make_tube_scene(o);
  // Vertex 0: bone 1 twice; vertex 1: awkward float32 values; vertex 2: a weight that vanishes in float32.
  s.influence_bone.row(0) << 1, 2, 1, 0, 0;
  s.influence_weight.row(0) << 0.25, 0.5, 0.25, 0, 0;
  s.influence_bone.row(1) << 0, 1, 2, 0, 0;
  s.influence_weight.row(1) << 0.1, 0.2, 0.7, 0, 0;
  s.influence_bone.row(2) << 2, 1, 0, 0, 0;
  s.influence_weight.row(2) << 1.0 - 1e-50, 1e-50, 0, 0, 0;
  s.influence_bone.row(3) << 0, 1, 2, 0, 0;
  s.influence_weight.row(3) << 1.0 / 3, 1.0 / 3, 1.0 / 3, 0, 0;
  zoo::write_gltf(dir.file("dup.glb"), s);
  const tinygltf::Model m = load(dir.file("dup.glb"));
  const auto& p = m.meshes[0].primitives[0];
  const auto J = joints_of(m, p.attributes.at("JOINTS_0"));
  const auto W = data_of<float>(m, p.attributes.at("WEIGHTS_0"), 4);
  EXPECT_EQ(std::vector<int>(J.begin(), J.begin() + 4), (std::vector<int>{1, 2, 0, 0})) << "bone 1 once, largest first";
  EXPECT_EQ(W[0], 0.5f);
  EXPECT_EQ(W[1], 0.5f);
  EXPECT_EQ(std::vector<int>(J.begin() + 8, J.begin() + 12), (std::vector<int>{2, 0, 0, 0})) << "1e-50 is 0 in float32";
  EXPECT_EQ(W[8], 1.0f);
  EXPECT_EQ(p.attributes.count("JOINTS_1"), 0u) << "5 columns, at most 3 bones per vertex";
  // check_file also compares with the scene, whose vertex 2 keeps 1e-50 for bone 1: drop it there.
  ExportScene same = s;
  same.influence_weight(2, 1) = 0;
  same.influence_weight(2, 0) = 1;
  check_file(m, same);
}

TEST(GltfExport, GltfAndBinHoldTheSameData) {
  zoo::test::TempDir dir;
  TubeSceneOptions o;
  o.bones = 4;
  o.frames = 9;
  o.first_frame = 2;
  const ExportScene s = make_tube_scene(o);
  zoo::GltfOptions opt;
  opt.scale_channels = true;
  opt.times_from_zero = true;
  opt.animation_name = "walk";
  zoo::write_gltf(dir.file("Tube.GLTF"), s, opt);
  EXPECT_EQ(files_in(dir.path()), 2u);
  const std::string json = zoo::test::read_file(dir.file("Tube.GLTF"));
  const std::string bin_name = gltf_buffer_uri(json);
  EXPECT_TRUE(bin_name.rfind("Tube.", 0) == 0 && bin_name.size() == 5 + 16 + 4) << bin_name << ": Tube.<hash>.bin";
  EXPECT_TRUE(std::filesystem::exists(dir.file(bin_name)));
  EXPECT_EQ(json.find("data:"), std::string::npos) << "no embedded base64 buffer";
  const tinygltf::Model m = load(dir.file("Tube.GLTF"));
  ASSERT_EQ(m.buffers.size(), 1u);
  EXPECT_EQ(m.buffers[0].data.size(), std::filesystem::file_size(dir.file(bin_name)));
  // The name is the content's: the same scene again writes the same two files, nothing else.
  zoo::write_gltf(dir.file("Tube.GLTF"), s, opt);
  EXPECT_EQ(zoo::test::read_file(dir.file("Tube.GLTF")), json);
  EXPECT_EQ(files_in(dir.path()), 2u);
  check_file(m, s, opt);
  EXPECT_EQ(m.animations[0].name, "walk");
  // The same model as a .glb: the same buffer bytes.
  zoo::write_gltf(dir.file("tube.glb"), s, opt);
  const tinygltf::Model g = load(dir.file("tube.glb"));
  EXPECT_EQ(g.buffers.at(0).data, m.buffers[0].data);
  EXPECT_EQ(g.accessors.size(), m.accessors.size());

  // A name that needs percent-encoding in the URI.
  zoo::write_gltf(dir.file("my tube#1.gltf"), s);
  const std::string uri = gltf_buffer_uri(zoo::test::read_file(dir.file("my tube#1.gltf")));
  EXPECT_EQ(uri.rfind("my%20tube%231.", 0), 0u) << uri;
  EXPECT_TRUE(std::filesystem::exists(dir.file("my tube#1." + uri.substr(14)))) << uri;
}

TEST(GltfExport, LargeMeshesUse32BitIndicesAndManyBonesUint16Joints) {
  zoo::test::TempDir dir;
  TubeSceneOptions o;
  o.rings = 520;
  o.segments = 128;  // 521 x 128 + 2 = 66 690 vertices
  o.frames = 3;
  o.bones = 300;
  o.length = 30;
  o.bend_degrees = 2;
  const ExportScene s = make_tube_scene(o);
  ASSERT_GT(s.V.rows(), 65535);
  zoo::write_gltf(dir.file("big.glb"), s);
  const tinygltf::Model m = load(dir.file("big.glb"));
  const auto& p = m.meshes[0].primitives[0];
  EXPECT_EQ(m.accessors.at(static_cast<std::size_t>(p.indices)).componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
  EXPECT_EQ(m.accessors.at(static_cast<std::size_t>(p.attributes.at("JOINTS_0"))).componentType,
            TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  check_file(m, s);
}

TEST(GltfExport, AZooAnimal) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  zoo::test::TempDir dir;
  TubeSceneOptions o;
  o.bones = 5;
  o.frames = 12;
  const ExportScene s = zoo::test::make_mesh_rig_scene(zoo::read_mesh(zoo::test::zoo_mesh("cow")), "cow", o);
  zoo::write_gltf(dir.file("cow.glb"), s);
  const tinygltf::Model m = load(dir.file("cow.glb"));
  check_file(m, s);
  EXPECT_LT(max_client_deviation(m, s), 1e-6);
}

// ------------------------------------------------------------------------------------------------ bad input

TEST(GltfExport, BadInputIsAClearErrorAndLeavesTheFilesUntouched) {
  zoo::test::TempDir dir;
  const std::string glb = dir.file("keep.glb"), gltf = dir.file("keep.gltf"), bin = dir.file("keep.bin");
  zoo::test::write_file(glb, "previous glb");
  zoo::test::write_file(gltf, "previous gltf");
  zoo::test::write_file(bin, "previous bin");
  const ExportScene good = make_tube_scene({});

  auto expect_rejected = [&](const ExportScene& bad, const std::string& needle, const zoo::GltfOptions& o = {}) {
    for (const std::string& path : {glb, gltf}) {
      try {
        zoo::write_gltf(path, bad, o);
        ADD_FAILURE() << "accepted a scene with " << needle;
      } catch (const zoo::InvalidInput& e) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      }
    }
    EXPECT_EQ(zoo::test::read_file(glb), "previous glb");
    EXPECT_EQ(zoo::test::read_file(gltf), "previous gltf");
    EXPECT_EQ(zoo::test::read_file(bin), "previous bin");
    EXPECT_EQ(files_in(dir.path()), 3u) << "no temporary file left";
  };
  for (const auto& [needle, bad] : zoo::test::malformed_scenes(good)) expect_rejected(bad, needle);
  ExportScene nan_normal = good;
  nan_normal.N = zoo::vertex_normals(good.V, good.F);
  nan_normal.N(3, 0) = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(nan_normal, "normals");
  ExportScene utf8 = good;
  utf8.bones[1].name = "bone\xff";
  expect_rejected(utf8, "bone 1 is not valid UTF-8");
  ExportScene negative = good;
  negative.first_frame = -3;
  expect_rejected(negative, "negative key times");
  zoo::GltfOptions from_zero;
  from_zero.times_from_zero = true;
  zoo::write_gltf(dir.file("negative.glb"), negative, from_zero);  // fine when times start at zero
  check_file(load(dir.file("negative.glb")), negative, from_zero);
  std::filesystem::remove(dir.file("negative.glb"));
  ExportScene fast = good;
  fast.first_frame = 100000000;  // 1e8 / 24 s: consecutive frames round to the same float32 time
  expect_rejected(fast, "not after the previous one in float32");

  EXPECT_THROW(zoo::write_gltf(dir.file("x.fbx"), good), zoo::InvalidInput);
  EXPECT_THROW(zoo::write_gltf(dir.file("no/such/dir.glb"), good), zoo::IoError);
  EXPECT_THROW(zoo::write_gltf(dir.file("no/such/dir.gltf"), good), zoo::IoError);
  EXPECT_EQ(files_in(dir.path()), 3u);
}

TEST(GltfExport, CancelLeavesNoFile) {
  zoo::test::TempDir dir;
  const ExportScene s = make_tube_scene({});
  for (const std::string ext : {".glb", ".gltf"}) {
    const std::string fresh = dir.file("fresh" + ext);
    for (double stop_at : {0.0, 0.2, 0.5, 0.9}) {
      EXPECT_THROW(zoo::write_gltf(fresh, s, [&](double f, std::string_view) { return f < stop_at; }), zoo::Cancelled);
      EXPECT_FALSE(std::filesystem::exists(fresh)) << stop_at;
      EXPECT_EQ(files_in(dir.path()), 0u);
    }
  }
  zoo::write_gltf(dir.file("old.gltf"), s);
  const std::string old_bin = dir.file(gltf_buffer_uri(zoo::test::read_file(dir.file("old.gltf"))));
  const std::string before = zoo::test::read_file(dir.file("old.gltf")), before_bin = zoo::test::read_file(old_bin);
  TubeSceneOptions other;
  other.frames = 5;
  EXPECT_THROW(
      zoo::write_gltf(dir.file("old.gltf"), make_tube_scene(other), [](double f, std::string_view) { return f < 0.9; }),
      zoo::Cancelled);
  EXPECT_EQ(zoo::test::read_file(dir.file("old.gltf")), before);
  EXPECT_EQ(zoo::test::read_file(old_bin), before_bin);
  EXPECT_EQ(files_in(dir.path()), 2u);
}

TEST(AtomicFile, GroupIsAllOrNothing) {
  zoo::test::TempDir dir;
  zoo::write_file_atomically(dir.file("a"), "first");
  EXPECT_EQ(zoo::test::read_file(dir.file("a")), "first");
  zoo::write_files_atomically({{dir.file("a"), "A"}, {dir.file("b"), "B"}});
  EXPECT_EQ(zoo::test::read_file(dir.file("a")), "A");
  EXPECT_EQ(zoo::test::read_file(dir.file("b")), "B");
  // The second file cannot be created: the first is not touched either.
  EXPECT_THROW(zoo::write_files_atomically({{dir.file("a"), "new"}, {dir.file("missing/b"), "x"}}), zoo::IoError);
  EXPECT_EQ(zoo::test::read_file(dir.file("a")), "A");
  std::filesystem::create_directory(dir.file("folder"));
  EXPECT_THROW(zoo::write_files_atomically({{dir.file("a"), "new"}, {dir.file("folder"), "x"}}), zoo::IoError);
  EXPECT_EQ(zoo::test::read_file(dir.file("a")), "A");
  EXPECT_EQ(files_in(dir.path()), 3u) << "no temporaries left";
}
