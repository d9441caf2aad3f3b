#pragma once
// Internal to the rigged-asset importer (rig_import.cpp reads the scene, rig_import_animation.cpp samples its
// animation): the scene's node table and the file bones' place in the ZooWorld skeleton.
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "zoo/rig_import.h"

namespace zoo::detail {

/// Assimp's row-major float matrix as a double matrix.
Eigen::Matrix4d to_eigen(const aiMatrix4x4& m);
/// The rigid part of an affine matrix: rotation by polar decomposition of its 3×3 block, its translation.
Eigen::Isometry3d rigid_part(const Eigen::Matrix4d& m);

/// Every node of the scene, parents before children.
struct NodeTable {
  std::vector<const aiNode*> node;
  std::vector<int> parent;             ///< -1 for the scene's root node
  std::vector<Eigen::Matrix4d> world;  ///< rest (node transforms) world matrix
};

/// How the skeleton's bones relate to the file's nodes (for sampling the animation).
struct RigMapping {
  /// Per skeleton bone: the node whose motion moves it (the file bone it is, or for a connector the node
  /// it is attached to), and that node's bind matrix (world, at the bind pose, with scale).
  std::vector<int> bone_node;
  std::vector<Eigen::Matrix4d> bone_bind;
};

/// Samples the scene's first animation into imported.clip and imported.frames (skeleton, surface and report
/// already set). InvalidInput / ParseError naming `path`.
void sample_animation(const std::string& path, const aiScene& scene, const NodeTable& nodes, const RigMapping& map,
                      const RigImportOptions& options, RigImport& imported);

}  // namespace zoo::detail
