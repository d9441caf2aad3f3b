#pragma once
// What every animation exporter (glTF, FBX, mesh sequence) writes: a skinned mesh, its bones with their
// bind pose, and the baked pose of every bone at every frame. Built once from a rig + clip by the baking
// code, so a frame's pose is the same in the editor, the CLI and every exporter. Exporters only convert
// (up axis, units, local TRS, their file layout); they never re-solve anything.
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "zoo/mesh.h"

namespace zoo {

struct ExportBone {
  std::string name;  ///< unique, from the skeleton (the bone's child joint name)
  int parent = -1;   ///< index into ExportScene::bones, -1 for a top-level bone
  /// Bone frame at rest (bind pose) in project coordinates: origin at the bone's head (its parent joint),
  /// rotation identity unless the rig says otherwise. Its inverse is the inverse bind matrix.
  Eigen::Isometry3d bind_global = Eigen::Isometry3d::Identity();
  /// Optional, for importers (zoo/rig_import.h): the bone's parent joint name when it is the skeleton's root (a
  /// top-level bone), and the rest position of its child joint in project coordinates when that is a leaf. A
  /// file's bone nodes sit at the bones' heads, so the root's name and the leaves' tails are not in it otherwise.
  /// glTF and FBX write them as the node properties "zooworld_head_joint" and "zooworld_tail" (docs/import.md).
  std::string head_joint;
  std::optional<Eigen::Vector3d> tail;
};

struct ExportScene {
  std::string name = "animal";   ///< mesh / scene name
  UpAxis up = UpAxis::Y;         ///< up axis of every position and transform below
  double metres_per_unit = 1.0;  ///< unit scale of the project coordinates

  // The skinned mesh at rest (bind pose), project coordinates.
  Points V;     ///< #V by 3
  Triangles F;  ///< #F by 3
  Points N;     ///< #V by 3 unit normals (may be empty: exporters then compute them)

  /// Skin: #V by K bone indices and weights (K <= 8), padded with bone 0 / weight 0; each row's weights
  /// are non-negative and sum to 1.
  Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> influence_bone;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> influence_weight;

  std::vector<ExportBone> bones;

  // The baked clip. frames.size() == frame_count(); frames[k][b] is bone b's global frame (the same
  // convention as bind_global) at frame first_frame + k; the skinned vertex is then
  // Σ_b w_b · frames[k][b] · bind_global[b]⁻¹ · v (linear blend skinning).
  double fps = 24.0;
  int first_frame = 0;
  std::vector<std::vector<Eigen::Isometry3d>> frames;
  /// Optional: the skinned surface at each frame, exactly as the project computes it (for mesh sequences
  /// and for comparing what a client shows); same size as frames when present.
  std::vector<Points> baked_vertices;

  int frame_count() const { return static_cast<int>(frames.size()); }
  int bone_count() const { return static_cast<int>(bones.size()); }
};

/// Throws InvalidInput naming the first fault: empty or non-finite mesh, bad index, weights that are
/// negative / not summing to 1 (within 1e-6) / naming a missing bone, a bone with a bad parent or a cycle,
/// duplicate bone names, a frame with the wrong bone count, a non-finite or non-rigid transform, fps <= 0.
void validate_export_scene(const ExportScene& scene);

/// The skinned surface at one baked frame by linear blend skinning of the rest mesh:
/// v' = Σ_k w_k · frames[frame_index][b_k] · bind_global[b_k]⁻¹ · v. What an FBX / glTF client computes from
/// the exported skin, so exporters' interop tests compare against it.
/// @param[in] scene        a scene that passes validate_export_scene (not re-checked here)
/// @param[in] frame_index  index into scene.frames, 0 <= frame_index < frame_count() (not a frame number)
/// @return #V by 3 positions in project coordinates
/// Throws InvalidInput if frame_index is out of range, the frame has the wrong bone count or a bone index is bad.
Points skin_frame_lbs(const ExportScene& scene, int frame_index);

// ---- Helpers every exporter shares (so that glTF and FBX write the same bone hierarchy).

/// Bone b's transform relative to its parent: parent⁻¹ · child, or the global frame itself for a top-level bone
/// (relative to the armature, which sits at the origin).
/// @param[in] scene   gives the parents
/// @param[in] global  #bones global frames (bind_global of every bone, or one baked frame)
/// @param[in] b       bone index
Eigen::Isometry3d bone_local(const ExportScene& scene, const std::vector<Eigen::Isometry3d>& global, int b);

/// The "zooworld_tail" property of a bone with a tail (ExportBone::tail): the tail in the bone's own bind frame as
/// written to the file, "x y z" in the shortest form that reads back exactly. Empty without a tail.
/// @param[in] tail_in_file  the tail converted to the file's coordinates (as the exporter converts positions)
/// @param[in] bind_in_file  the bone's bind frame in the file's coordinates
std::string bone_tail_property(const Eigen::Vector3d& tail_in_file, const Eigen::Isometry3d& bind_in_file);

/// Number of top-level bones (parent -1). Exporters add an armature node above them when there are several.
int root_bone_count(const ExportScene& scene);

/// "Armature", or "Armature.1", "Armature.2", ... : the first that is neither a bone name nor `mesh_name`.
std::string unique_armature_name(const ExportScene& scene, const std::string& mesh_name);

/// The change of coordinates from the scene's (up axis, unit) to Y-up metres (glTF's frame; also offered by the
/// mesh-sequence writer): p' = scale · axes · p, where axes = rotation_to_y_up(up) (mesh.h: the identity for a
/// Y-up scene, (x, y, z) → (x, z, −y) for a Z-up one, ...) and scale = metres_per_unit.
struct YUpMetres {
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  double scale = 1.0;
  /// A position.
  Eigen::Vector3d point(const Eigen::Vector3d& p) const { return scale * (axes * p); }
  /// A direction (normal): rotated only.
  Eigen::Vector3d direction(const Eigen::Vector3d& d) const { return axes * d; }
  /// A rigid frame in the new coordinates, C · T · C⁻¹: rotation axes · R · axesᵀ, translation scale · axes · t.
  /// Skinning commutes with it: C (T B⁻¹ v) = (C T C⁻¹)(C B C⁻¹)⁻¹ (C v).
  Eigen::Isometry3d rigid(const Eigen::Isometry3d& T) const {
    Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
    out.linear() = axes * T.linear() * axes.transpose();
    out.translation() = point(T.translation());
    return out;
  }
};

/// The conversion of `scene` (its up axis and metres_per_unit) to Y-up metres.
YUpMetres y_up_metres(const ExportScene& scene);

}  // namespace zoo
