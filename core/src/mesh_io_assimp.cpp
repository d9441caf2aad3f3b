// Every other format through Assimp (mesh_io.h), merged in world space.
#include <assimp/Importer.hpp>
#include <assimp/importerdesc.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Dense>

#include "mesh_io_detail.h"

namespace zoo::detail {

const aiScene* read_assimp_scene(Assimp::Importer& importer, const std::string& path, unsigned flags) {
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(path, flags);
  } catch (const std::bad_alloc&) {
    throw ParseError(path, 0, "Assimp ran out of memory reading it (corrupt counts?)");
  } catch (const std::exception& e) {
    throw ParseError(path, 0, "Assimp failed: " + shown(e.what(), 200));
  }
  if (!scene) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "unreadable";
    throw ParseError(path, 0, "cannot read it: " + shown(why, 200));
  }
  if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) throw ParseError(path, 0, "the file holds an incomplete scene");
  if (!scene->mRootNode) throw ParseError(path, 0, "the scene has no node tree");
  return scene;
}

Mesh read_assimp(const std::string& path, MeshReadReport& report) {
  Assimp::Importer importer;
  const aiScene* scene = read_assimp_scene(
      importer, path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_ValidateDataStructure);
  const int fmt = importer.GetPropertyInteger("importerIndex", -1);
  const auto* desc = fmt >= 0 ? importer.GetImporterInfo(static_cast<size_t>(fmt)) : nullptr;
  report.format = std::string("Assimp: ") + (desc && desc->mName ? desc->mName : zoo::mesh_file_extension(path));
  report.source_meshes = 0;

  std::vector<double> xyz;
  PositionWelder welder(xyz);
  FaceSink faces(report);
  std::vector<int> remap;
  int raw_vertices = 0;
  // Depth-first walk with the accumulated world transform.
  std::vector<std::pair<const aiNode*, Eigen::Matrix4d>> stack;
  stack.emplace_back(scene->mRootNode, Eigen::Matrix4d::Identity());
  while (!stack.empty()) {
    auto [node, parent] = stack.back();
    stack.pop_back();
    Eigen::Matrix4d local;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) local(r, c) = node->mTransformation[r][c];
    const Eigen::Matrix4d world = parent * local;
    for (unsigned m = 0; m < node->mNumMeshes; ++m) {
      if (node->mMeshes[m] >= scene->mNumMeshes) continue;
      const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
      if (!mesh || !mesh->mVertices) continue;
      ++report.source_meshes;
      remap.assign(mesh->mNumVertices, -1);
      for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        const aiFace& face = mesh->mFaces[f];
        if (face.mNumIndices != 3) {
          if (face.mNumIndices < 3) ++report.ignored_primitives;
          continue;
        }
        int idx[3];
        for (int k = 0; k < 3; ++k) {
          const unsigned v = face.mIndices[k];
          if (v >= mesh->mNumVertices)
            throw ParseError(
                path, 0,
                "mesh '" + shown(mesh->mName.C_Str()) + "' face " + std::to_string(f) + " refers to a missing vertex");
          if (remap[v] < 0) {
            const aiVector3D& p = mesh->mVertices[v];
            const Eigen::Vector3d q =
                world.topLeftCorner<3, 3>() * Eigen::Vector3d(p.x, p.y, p.z) + world.topRightCorner<3, 1>();
            if (!q.allFinite())
              throw ParseError(path, 0,
                               "mesh '" + shown(mesh->mName.C_Str()) + "' vertex " + std::to_string(v) +
                                   " has a non-finite coordinate (in world space)");
            ++raw_vertices;
            remap[v] = welder.index(q.x(), q.y(), q.z());
          }
          idx[k] = remap[v];
        }
        faces.add(idx, 3);
      }
    }
    for (unsigned c = node->mNumChildren; c-- > 0;)
      if (node->mChildren[c]) stack.emplace_back(node->mChildren[c], world);
  }
  report.joined_vertices = raw_vertices - static_cast<int>(xyz.size() / 3);
  if (xyz.empty()) throw ParseError(path, 0, "the scene contains no triangles");
  require_faces(path, faces, report);
  return Mesh{to_points(xyz), faces.take()};
}

bool assimp_can_read(const std::string& ext) {
  if (ext.empty()) return false;
  Assimp::Importer importer;
  return importer.IsExtensionSupported("." + ext);
}

}  // namespace zoo::detail
