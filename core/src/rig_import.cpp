// Importing a rigged asset through Assimp (zoo/rig_import.h, docs/import.md): mesh, skeleton and skin weights.
#include "zoo/rig_import.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/importerdesc.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <unordered_map>

#include "mesh_io_detail.h"
#include "point_kd_tree.h"
#include "rig_import_detail.h"
#include "text_file_util.h"
#include "zoo/error.h"
#include "zoo/mesh_io.h"
#include "zoo/project.h"

namespace zoo {

namespace detail {

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out(r, c) = m[static_cast<unsigned>(r)][static_cast<unsigned>(c)];
  return out;
}

Eigen::Isometry3d rigid_part(const Eigen::Matrix4d& m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const Eigen::Matrix3d A = m.topLeftCorner<3, 3>();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d U = svd.matrixU();
  if ((U * svd.matrixV().transpose()).determinant() < 0) U.col(2) = -U.col(2);
  T.linear() = U * svd.matrixV().transpose();
  T.translation() = m.topRightCorner<3, 1>();
  return T;
}

}  // namespace detail

namespace {

using detail::NodeTable;
using detail::rigid_part;
using detail::RigMapping;
using detail::shown;
using detail::to_eigen;

/// Limits on a hostile file's structure (far beyond any rig; Assimp has already read it into memory).
constexpr size_t kMaxNodes = 1'000'000;
constexpr int kMaxJoints = 10'000;

std::string name_of(const aiNode* n) { return n->mName.length ? std::string(n->mName.C_Str()) : std::string(); }

std::string meta_string(const aiMetadata* meta, const char* key) {
  aiString s;
  if (meta && meta->Get(key, s)) return s.C_Str();
  return {};
}

/// A number of the scene's metadata, whatever type Assimp gave it.
std::optional<double> meta_number(const aiMetadata* meta, const char* key) {
  if (!meta) return std::nullopt;
  for (unsigned i = 0; i < meta->mNumProperties; ++i) {
    if (std::string_view(meta->mKeys[i].C_Str()) != key) continue;
    const aiMetadataEntry& e = meta->mValues[i];
    if (!e.mData) return std::nullopt;
    switch (e.mType) {
      case AI_INT32: return *static_cast<const int32_t*>(e.mData);
      case AI_UINT64: return static_cast<double>(*static_cast<const uint64_t*>(e.mData));
      case AI_FLOAT: return *static_cast<const float*>(e.mData);
      case AI_DOUBLE: return *static_cast<const double*>(e.mData);
      default: return std::nullopt;
    }
  }
  return std::nullopt;
}

/// "x y z" (bone_tail_property, export_scene.h) as a vector; nullopt if it is not three finite numbers.
std::optional<Eigen::Vector3d> parse_vec3(const std::string& s) {
  Eigen::Vector3d v;
  const char* p = s.data();
  const char* end = s.data() + s.size();
  for (int i = 0; i < 3; ++i) {
    while (p < end && *p == ' ') ++p;
    const auto r = std::from_chars(p, end, v[i]);
    if (r.ec != std::errc() || !std::isfinite(v[i])) return std::nullopt;
    p = r.ptr;
  }
  while (p < end && *p == ' ') ++p;
  if (p != end) return std::nullopt;
  return v;
}

NodeTable walk_nodes(const std::string& path, const aiScene& scene) {
  NodeTable t;
  std::set<const aiNode*> seen;
  std::vector<std::pair<const aiNode*, int>> stack{{scene.mRootNode, -1}};
  while (!stack.empty()) {
    const auto [n, parent] = stack.back();
    stack.pop_back();
    if (!seen.insert(n).second)
      throw ParseError(path, 0, "the joints do not form a tree: node '" + shown(name_of(n)) + "' is reached twice");
    if (t.node.size() >= kMaxNodes) throw ParseError(path, 0, "more than 1,000,000 nodes");
    const Eigen::Matrix4d local = to_eigen(n->mTransformation);
    if (!local.allFinite()) throw ParseError(path, 0, "node '" + shown(name_of(n)) + "' has a non-finite transform");
    const int i = static_cast<int>(t.node.size());
    t.node.push_back(n);
    t.parent.push_back(parent);
    t.world.push_back(parent < 0 ? local : Eigen::Matrix4d(t.world[static_cast<size_t>(parent)] * local));
    if (!t.world.back().allFinite())
      throw ParseError(path, 0, "node '" + shown(name_of(n)) + "' has a non-finite transform (in world space)");
    for (unsigned c = n->mNumChildren; c-- > 0;)
      if (n->mChildren && n->mChildren[c]) stack.emplace_back(n->mChildren[c], i);
  }
  return t;
}

struct MeshRef {
  const aiMesh* mesh;
  int node;  ///< the node holding it
};

/// The ZooWorld skeleton built from the file's joint nodes (see the header comment of rig_import.h).
struct SkeletonBuild {
  std::vector<Joint> joints;
  std::vector<int> joint_of_node;       ///< per table node: its joint (at its tail), or -1
  std::vector<int> bone_node_of_joint;  ///< per joint: the node moving the bone ending there (-1: root)
};

}  // namespace

bool is_rigged_import_extension(const std::string& extension) {
  const std::string e = ascii_lower(extension);
  return e == "glb" || e == "gltf" || e == "fbx" || e == "dae";
}

RigImport import_rigged(const std::string& path, const RigImportOptions& options) {
  if (options.influences < 1 || options.influences > kMaxInfluences)
    throw InvalidInput("import: influences must be 1.." + std::to_string(kMaxInfluences) + ", not " +
                       std::to_string(options.influences));
  if (!is_rigged_import_extension(mesh_file_extension(path)))
    throw InvalidInput(path + ": not a rigged asset ZooWorld imports (.glb, .gltf, .fbx or .dae)");
  detail::require_regular_file(path, "rigged asset");
  {
    std::error_code ec;
    if (std::filesystem::file_size(path, ec) == 0 && !ec) throw ParseError(path, 0, "empty file");
  }
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);  // no $AssimpFbx$ helper nodes
  const aiScene* scene =
      detail::read_assimp_scene(importer, path, aiProcess_Triangulate | aiProcess_ValidateDataStructure);

  RigImport out;
  RigImportReport& rep = out.report;
  {
    const int fmt = importer.GetPropertyInteger("importerIndex", -1);
    const auto* desc = fmt >= 0 ? importer.GetImporterInfo(static_cast<size_t>(fmt)) : nullptr;
    rep.format = desc && desc->mName ? desc->mName : mesh_file_extension(path);
    rep.generator = meta_string(scene->mMetaData, "SourceAsset_Generator");
  }
  const NodeTable nodes = walk_nodes(path, *scene);
  const size_t nn = nodes.node.size();
  std::unordered_multimap<std::string, int> by_name;
  for (size_t i = 0; i < nn; ++i) by_name.emplace(name_of(nodes.node[i]), static_cast<int>(i));

  // --- the meshes: skinned ones, and unskinned ones under a joint (found once the joints are known)
  std::vector<MeshRef> skinned, unskinned;
  for (size_t i = 0; i < nn; ++i) {
    const aiNode* n = nodes.node[i];
    for (unsigned m = 0; m < n->mNumMeshes; ++m) {
      if (!n->mMeshes || n->mMeshes[m] >= scene->mNumMeshes) continue;
      const aiMesh* mesh = scene->mMeshes[n->mMeshes[m]];
      if (!mesh || !mesh->mVertices || mesh->mNumFaces == 0) continue;
      (mesh->mNumBones > 0 ? skinned : unskinned).push_back({mesh, static_cast<int>(i)});
    }
  }
  if (skinned.empty())
    throw ParseError(path, 0,
                     "has no skin: no mesh is weighted to bones (for a mesh without a rig, use `zooworld-cli "
                     "rig` or the editor's automatic skeleton)");

  // glTF skins ignore the transform of the skinned mesh's node (glTF 2.0 §3.7.3.3); FBX and Collada apply it.
  const std::string ext = ascii_lower(mesh_file_extension(path));
  const bool gltf = ext == "gltf" || ext == "glb";
  auto mesh_world = [&](int node) -> Eigen::Matrix4d {
    return gltf ? Eigen::Matrix4d::Identity() : nodes.world[static_cast<size_t>(node)];
  };

  // --- joint nodes: every node a bone names, and the nodes between them
  std::vector<char> is_joint(nn, 0);
  std::vector<Eigen::Matrix4d> bind(nn, Eigen::Matrix4d::Zero());
  std::vector<char> has_bind(nn, 0);
  std::vector<int> bone_order;  // joint nodes in the order the files' bones list them
  for (const MeshRef& r : skinned) {
    const std::string mesh_name = shown(r.mesh->mName.C_Str());
    for (unsigned b = 0; b < r.mesh->mNumBones; ++b) {
      const aiBone* bone = r.mesh->mBones[b];
      if (!bone) continue;
      const std::string bname = bone->mName.C_Str();
      const auto range = by_name.equal_range(bname);
      if (range.first == range.second)
        throw ParseError(path, 0,
                         "mesh '" + mesh_name + "' has weights on '" + shown(bname) +
                             "', which is no node of the scene (not a joint)");
      if (std::next(range.first) != range.second)
        throw ParseError(path, 0, "the joints do not form a tree: bone '" + shown(bname) + "' names several nodes");
      const int node = range.first->second;
      if (nodes.node[static_cast<size_t>(node)]->mNumMeshes > 0)
        throw ParseError(
            path, 0,
            "mesh '" + mesh_name + "' has weights on '" + shown(bname) + "', a node holding a mesh, not a joint");
      const Eigen::Matrix4d offset = to_eigen(bone->mOffsetMatrix);
      const Eigen::Matrix4d B = mesh_world(r.node) * offset.inverse();
      if (!offset.allFinite() || !B.allFinite() || std::abs(offset.topLeftCorner<3, 3>().determinant()) < 1e-30)
        throw ParseError(path, 0, "bone '" + shown(bname) + "' has a non-finite or singular inverse bind matrix");
      if (!has_bind[static_cast<size_t>(node)]) {
        has_bind[static_cast<size_t>(node)] = 1;
        bind[static_cast<size_t>(node)] = B;
        bone_order.push_back(node);
      }
      is_joint[static_cast<size_t>(node)] = 1;
    }
  }
  if (bone_order.empty()) throw ParseError(path, 0, "has no skin: its meshes' bone lists are empty");
  // Nodes between two joints are joints (a bone without weights in the middle of a chain).
  for (size_t i = 0; i < nn; ++i) {
    if (!is_joint[i] || !has_bind[i]) continue;
    std::vector<int> chain;
    for (int p = nodes.parent[i]; p >= 0; p = nodes.parent[static_cast<size_t>(p)]) {
      if (is_joint[static_cast<size_t>(p)]) {
        for (int c : chain) is_joint[static_cast<size_t>(c)] = 1;
        break;
      }
      chain.push_back(p);
    }
  }
  // Bind matrices of joints without a bone: their parent joint's bind times their rest local transform
  // (parents come first in the table).
  for (size_t i = 0; i < nn; ++i)
    if (is_joint[i] && !has_bind[i]) {
      const int p = nodes.parent[i];
      const Eigen::Matrix4d local = to_eigen(nodes.node[i]->mTransformation);
      bind[i] = bind[static_cast<size_t>(p)] * local;
      has_bind[i] = 1;
      bone_order.push_back(static_cast<int>(i));
    }
  rep.file_bones = static_cast<int>(bone_order.size());
  if (rep.file_bones > kMaxJoints) throw ParseError(path, 0, "more than 10,000 bones");
  std::vector<int> tops;  // joints without a joint above them
  for (size_t i = 0; i < nn; ++i)
    if (is_joint[i] && (nodes.parent[i] < 0 || !is_joint[static_cast<size_t>(nodes.parent[i])]))
      tops.push_back(static_cast<int>(i));
  for (int t : tops)
    if (nodes.parent[static_cast<size_t>(t)] != nodes.parent[static_cast<size_t>(tops[0])])
      throw ParseError(path, 0,
                       "has bones of more than one skeleton: '" +
                           shown(name_of(nodes.node[static_cast<size_t>(tops[0])])) + "' and '" +
                           shown(name_of(nodes.node[static_cast<size_t>(t)])) + "' are under different nodes");

  // --- the surface (world space at the bind pose) and the raw weights per welded vertex
  std::vector<double> xyz;
  detail::PositionWelder welder(xyz);
  MeshReadReport mesh_report;
  detail::FaceSink faces(mesh_report);
  std::vector<std::vector<std::pair<int, double>>> raw;  // per welded vertex: (node, weight)
  int raw_vertices = 0;
  auto add_mesh = [&](const aiMesh* mesh, int node, int rigid_joint) {
    const std::string mesh_name = shown(mesh->mName.C_Str());
    const Eigen::Matrix4d W = rigid_joint < 0 ? mesh_world(node) : nodes.world[static_cast<size_t>(node)];
    std::vector<int> remap(mesh->mNumVertices);
    std::vector<char> first(mesh->mNumVertices, 0);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      const Eigen::Vector3d q = W.topLeftCorner<3, 3>() * Eigen::Vector3d(p.x, p.y, p.z) + W.topRightCorner<3, 1>();
      if (!q.allFinite())
        throw ParseError(path, 0,
                         "mesh '" + mesh_name + "' vertex " + std::to_string(v) + " has a non-finite coordinate");
      const size_t before = xyz.size();
      remap[v] = welder.index(q.x(), q.y(), q.z());
      ++raw_vertices;
      if (xyz.size() != before) {
        raw.emplace_back();
        first[v] = 1;
        if (rigid_joint >= 0) raw.back().emplace_back(rigid_joint, 1.0);
      }
    }
    for (unsigned b = 0; b < mesh->mNumBones && rigid_joint < 0; ++b) {
      const aiBone* bone = mesh->mBones[b];
      if (!bone) continue;
      const int jn = by_name.find(bone->mName.C_Str())->second;
      for (unsigned k = 0; k < bone->mNumWeights; ++k) {
        const aiVertexWeight& w = bone->mWeights[k];
        if (w.mVertexId >= mesh->mNumVertices)
          throw ParseError(path, 0,
                           "bone '" + shown(bone->mName.C_Str()) + "' weights vertex " + std::to_string(w.mVertexId) +
                               ", which mesh '" + mesh_name + "' does not have");
        if (!std::isfinite(w.mWeight) || w.mWeight < 0)
          throw ParseError(path, 0,
                           "bone '" + shown(bone->mName.C_Str()) +
                               "' has a negative or non-finite weight on "
                               "vertex " +
                               std::to_string(w.mVertexId) + " of mesh '" + mesh_name + "'");
        if (first[w.mVertexId] && w.mWeight > 0)
          raw[static_cast<size_t>(remap[w.mVertexId])].emplace_back(jn, static_cast<double>(w.mWeight));
      }
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines
      int idx[3];
      for (int k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= mesh->mNumVertices)
          throw ParseError(path, 0,
                           "mesh '" + mesh_name + "' face " + std::to_string(f) + " refers to a missing vertex");
        idx[k] = remap[face.mIndices[k]];
      }
      faces.add(idx, 3);
    }
  };
  for (const MeshRef& r : skinned) add_mesh(r.mesh, r.node, -1);
  rep.skinned_meshes = static_cast<int>(skinned.size());
  for (const MeshRef& r : unskinned) {
    int j = r.node;
    while (j >= 0 && !is_joint[static_cast<size_t>(j)]) j = nodes.parent[static_cast<size_t>(j)];
    if (j < 0) {
      ++rep.ignored_meshes;
      continue;
    }
    add_mesh(r.mesh, r.node, j);
    ++rep.rigid_meshes;
  }
  if (rep.ignored_meshes > 0)
    rep.warnings.push_back(std::to_string(rep.ignored_meshes) +
                           " mesh(es) without skin and not under a joint were left out");
  rep.joined_vertices = raw_vertices - static_cast<int>(xyz.size() / 3);
  detail::require_faces(path, faces, mesh_report);
  out.surface = Mesh{detail::to_points(xyz), faces.take()};
  const Points& V = out.surface.V;
  const double diag = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
  const double eps = 1e-6 * std::max(diag, 1e-30);

  // --- tails, joints, connectors
  auto head = [&](int n) -> Eigen::Vector3d { return bind[static_cast<size_t>(n)].topRightCorner<3, 1>(); };
  std::vector<std::vector<int>> kids(nn);
  for (size_t i = 0; i < nn; ++i)
    if (is_joint[i] && nodes.parent[i] >= 0 && is_joint[static_cast<size_t>(nodes.parent[i])])
      kids[static_cast<size_t>(nodes.parent[i])].push_back(static_cast<int>(i));
  std::vector<Eigen::Vector3d> tail(nn, Eigen::Vector3d::Zero());
  std::vector<int> connected(nn, -1);  // the child whose head is the node's tail
  std::vector<Eigen::Isometry3d> rigid_bind(nn, Eigen::Isometry3d::Identity());
  for (size_t i = 0; i < nn; ++i)
    if (is_joint[i]) rigid_bind[i] = rigid_part(bind[i]);
  std::vector<double> reach(nn, 0.0);  // vertices' reach along each joint node's +Y (for guessed tails)
  for (size_t v = 0; v < raw.size(); ++v)
    for (const auto& [n, w] : raw[v])
      if (w >= 0.5) {
        const Eigen::Isometry3d& B = rigid_bind[static_cast<size_t>(n)];
        const double along = (V.row(static_cast<Eigen::Index>(v)).transpose() - B.translation()).dot(B.linear().col(1));
        reach[static_cast<size_t>(n)] = std::max(reach[static_cast<size_t>(n)], along);
      }
  for (size_t i = 0; i < nn; ++i) {
    if (!is_joint[i]) continue;
    const int n = static_cast<int>(i);
    const Eigen::Isometry3d& B = rigid_bind[i];
    if (!kids[i].empty()) {
      // The child on the bone's axis (least off it, ahead of the head) is the connected one.
      double best = std::numeric_limits<double>::infinity();
      for (int c : kids[i]) {
        const Eigen::Vector3d d = head(c) - B.translation();
        const double along = d.dot(B.linear().col(1));
        const double off = (d - along * B.linear().col(1)).norm() + (along < 0 ? -along : 0.0);
        if (off < best) best = off, connected[i] = c;
      }
      // All children at one point (ZooWorld's own exports, a fork): the first child's head.
      bool together = true;
      for (int c : kids[i]) together = together && (head(c) - head(kids[i][0])).norm() <= eps;
      if (together) connected[i] = kids[i][0];
      tail[i] = head(connected[i]);
      if ((tail[i] - B.translation()).norm() > eps) continue;
      connected[i] = -1;  // a child at the head itself: give the bone a tail of its own below
    }
    const aiNode* node = nodes.node[i];
    if (const auto t = parse_vec3(meta_string(node->mMetaData, "zooworld_tail"))) {
      tail[i] = B * *t;
      continue;
    }
    bool found = false;  // an end node (FBX's "_end" leaf bones): a child without mesh or children
    for (unsigned c = 0; c < node->mNumChildren && !found; ++c) {
      const aiNode* e = node->mChildren[c];
      if (!e || e->mNumMeshes || e->mNumChildren) continue;
      const Eigen::Vector4d p = bind[i] * to_eigen(e->mTransformation).col(3);
      if (p.allFinite() && (p.head<3>() - B.translation()).norm() > eps) tail[i] = p.head<3>(), found = true;
    }
    if (found) continue;
    double len = reach[i];
    const int p = nodes.parent[i];
    if (!(len > 10 * eps) && p >= 0 && is_joint[static_cast<size_t>(p)]) len = (head(n) - head(p)).norm();
    if (!(len > 10 * eps)) len = 0.1 * diag;
    tail[i] = B.translation() + len * B.linear().col(1);
    ++rep.guessed_tails;
  }

  SkeletonBuild sb;
  sb.joint_of_node.assign(nn, -1);
  std::set<std::string> used;
  auto unique_name = [&](std::string name) {
    if (name.empty()) name = "joint";
    std::string n = name;
    for (int k = 1; !used.insert(n).second; ++k) {
      char buf[16];
      std::snprintf(buf, sizeof buf, ".%03d", k);
      n = name + buf;
    }
    return n;
  };
  // Root joint: the top bones' common head, named by ZooWorld's property, by the armature node, or "root".
  std::string root_name;
  for (int t : tops) {
    root_name = meta_string(nodes.node[static_cast<size_t>(t)]->mMetaData, "zooworld_head_joint");
    if (!root_name.empty()) break;
  }
  const int arm = nodes.parent[static_cast<size_t>(tops[0])];
  if (root_name.empty() && arm > 0) root_name = name_of(nodes.node[static_cast<size_t>(arm)]);
  if (root_name.empty()) root_name = "root";
  Eigen::Vector3d root_pos = head(tops[0]);
  bool tops_together = true;
  for (int t : tops) tops_together = tops_together && (head(t) - root_pos).norm() <= eps;
  if (!tops_together)
    root_pos = arm >= 0 ? Eigen::Vector3d(nodes.world[static_cast<size_t>(arm)].topRightCorner<3, 1>())
                        : Eigen::Vector3d::Zero();
  // Names of the file's joints first (a connector never takes a joint's name).
  for (int n : bone_order) used.insert(name_of(nodes.node[static_cast<size_t>(n)]));
  if (used.count(root_name)) root_name = root_name + ".root";
  used.insert(root_name);
  sb.joints.push_back(Joint{root_name, root_pos, -1});
  sb.bone_node_of_joint.push_back(-1);
  // Joints in the files' bone order; a joint's parent is found through its node's parent (placed on demand).
  std::function<int(int)> place = [&](int n) -> int {
    if (sb.joint_of_node[static_cast<size_t>(n)] >= 0) return sb.joint_of_node[static_cast<size_t>(n)];
    const int p = nodes.parent[static_cast<size_t>(n)];
    const bool top = p < 0 || !is_joint[static_cast<size_t>(p)];
    int parent_joint = top ? 0 : place(p);
    const bool at_parent =
        top ? (head(n) - root_pos).norm() <= eps
            : connected[static_cast<size_t>(p)] == n || (head(n) - tail[static_cast<size_t>(p)]).norm() <= eps;
    if (!at_parent) {  // a weightless connector from the parent's tail to this bone's head
      sb.joints.push_back(
          Joint{unique_name(name_of(nodes.node[static_cast<size_t>(n)]) + ".head"), head(n), parent_joint});
      sb.bone_node_of_joint.push_back(top ? n : p);
      ++rep.connector_bones;
      parent_joint = static_cast<int>(sb.joints.size()) - 1;
    }
    sb.joints.push_back(Joint{name_of(nodes.node[static_cast<size_t>(n)]), tail[static_cast<size_t>(n)], parent_joint});
    if (sb.joints.back().name.empty()) sb.joints.back().name = unique_name("joint");
    sb.bone_node_of_joint.push_back(n);
    sb.joint_of_node[static_cast<size_t>(n)] = static_cast<int>(sb.joints.size()) - 1;
    return sb.joint_of_node[static_cast<size_t>(n)];
  };
  for (int n : bone_order) place(n);
  for (const Joint& j : sb.joints)
    if (!j.position.allFinite()) throw ParseError(path, 0, "joint '" + shown(j.name) + "' has a non-finite position");
  try {
    out.skeleton = Skeleton(sb.joints);
  } catch (const InvalidInput& e) {
    throw ParseError(path, 0, std::string("its armature is not a valid skeleton: ") + e.what());
  }
  const Skeleton& sk = out.skeleton;
  RigMapping map;
  for (int b = 0; b < sk.bone_count(); ++b) {
    const int node = sb.bone_node_of_joint[static_cast<size_t>(sk.bone(b).child_joint)];
    map.bone_node.push_back(node);
    map.bone_bind.push_back(bind[static_cast<size_t>(node)]);
  }

  // --- weights: the K largest per vertex, renormalised; vertices without weight copy their nearest weighted one
  const int K = options.influences;
  const Eigen::Index nv = V.rows();
  SkinWeights& W = out.weights;
  W.influences = K;
  W.bone.setZero(nv, K);
  W.weight.setZero(nv, K);
  std::vector<char> has(static_cast<size_t>(nv), 0);
  std::map<int, double> sum;
  std::vector<std::pair<double, int>> row;
  for (Eigen::Index v = 0; v < nv; ++v) {
    sum.clear();
    for (const auto& [n, w] : raw[static_cast<size_t>(v)])
      sum[sk.bone_of_joint(sb.joint_of_node[static_cast<size_t>(n)])] += w;
    row.clear();
    for (const auto& [b, w] : sum)
      if (w > 0) row.emplace_back(w, b);
    if (row.empty()) continue;
    std::sort(row.begin(), row.end(), [](const auto& a, const auto& b) {
      return a.first > b.first || (a.first == b.first && a.second < b.second);
    });
    if (static_cast<int>(row.size()) > K) rep.dropped_influences += static_cast<int>(row.size()) - K;
    row.resize(std::min<size_t>(row.size(), static_cast<size_t>(K)));
    double total = 0;
    for (const auto& e : row) total += e.first;
    for (size_t k = 0; k < row.size(); ++k) {
      W.bone(v, static_cast<Eigen::Index>(k)) = row[k].second;
      W.weight(v, static_cast<Eigen::Index>(k)) = row[k].first / total;
    }
    has[static_cast<size_t>(v)] = 1;
  }
  std::vector<int> weighted;
  for (Eigen::Index v = 0; v < nv; ++v)
    if (has[static_cast<size_t>(v)]) weighted.push_back(static_cast<int>(v));
  if (weighted.empty()) throw ParseError(path, 0, "has no skin: no vertex has a positive weight");
  if (static_cast<Eigen::Index>(weighted.size()) < nv) {
    Points P(static_cast<Eigen::Index>(weighted.size()), 3);
    for (size_t i = 0; i < weighted.size(); ++i) P.row(static_cast<Eigen::Index>(i)) = V.row(weighted[i]);
    const detail::PointKdTree tree(P);
    for (Eigen::Index v = 0; v < nv; ++v) {
      if (has[static_cast<size_t>(v)]) continue;
      const int src = weighted[static_cast<size_t>(tree.nearest(V.row(v).transpose()))];
      W.bone.row(v) = W.bone.row(src);
      W.weight.row(v) = W.weight.row(src);
      ++rep.unweighted_vertices;
    }
    rep.warnings.push_back(std::to_string(rep.unweighted_vertices) +
                           " vertices had no weight; they took the weights of their nearest weighted vertex");
  }
  validate_skin_weights(W, static_cast<int>(nv), sk.bone_count(), path + ": imported weights");

  // --- up axis and unit: glTF is Y-up metres; FBX says (Assimp converts neither, the project records them)
  if (const auto up = meta_number(scene->mMetaData, "UpAxis")) {
    const double sign = meta_number(scene->mMetaData, "UpAxisSign").value_or(1.0) < 0 ? -1.0 : 1.0;
    const int axis = static_cast<int>(*up);
    if (axis == 0)
      out.up = sign > 0 ? UpAxis::X : UpAxis::NegX;
    else if (axis == 2)
      out.up = sign > 0 ? UpAxis::Z : UpAxis::NegZ;
    else
      out.up = sign > 0 ? UpAxis::Y : UpAxis::NegY;
  }
  if (const auto cm = meta_number(scene->mMetaData, "UnitScaleFactor"))
    if (std::isfinite(*cm) && *cm > 0) out.metres_per_unit = *cm / 100.0;

  if (options.animation) detail::sample_animation(path, *scene, nodes, map, options, out);
  return out;
}

Project project_from_import(const RigImport& imported, const std::string& mesh_path) {
  Project p;
  p.mesh_path = std::filesystem::absolute(std::filesystem::path(mesh_path)).lexically_normal().string();
  p.up = imported.up;
  p.metres_per_unit = imported.metres_per_unit;
  p.skeleton = imported.skeleton;
  p.bone_heat.influences = imported.weights.influences;
  set_project_weights(p, imported.weights, WeightsSource::Imported, imported.surface);
  p.animation = imported.clip;
  return p;
}

}  // namespace zoo
