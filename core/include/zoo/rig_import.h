#pragma once
// Importing a rigged asset (glTF / GLB / FBX / DAE through Assimp): the skinned mesh, its armature as a ZooWorld
// skeleton, the skin weights and the animation as joint keys, ready to become a project that poses at once.
// Described in docs/import.md; in short:
//
//   file ──► Assimp (triangulated, validated; no axis or unit conversion: the project records them)
//        ──► surface: every skinned mesh in world space at the bind pose, identical positions joined
//        ──► skeleton: one ZooWorld bone per file bone (the file's joint node, at the bone's head), its child joint
//            named by the node at the bone's tail; the root joint at the top bones' common head. Tails: the common
//            head of the node's child bones, an end node (FBX's "_end" leaf bones), ZooWorld's own
//            "zooworld_tail" property, else along the bone's local +Y (Blender's bone axis) as far as its
//            vertices reach. A child bone whose head is not its parent's tail gets a weightless connector bone.
//        ──► weights: per vertex the K largest (bone, weight) pairs, renormalised (K = options.influences)
//        ──► animation (the first one): sampled at its frame rate; every joint gets a position key per frame,
//            every joint whose child bones turn alike in every frame (chains) a rotation key, every bone its own
//            rotation and head (the bone channels of its child joint's track), linear: a rigid bone motion that
//            bake() plays exactly as the file moves (animation_bake.h), ARAP once an edit breaks it.
//
// Errors are zoo::ParseError / InvalidInput naming the file and the fault: no skin, bones of more than one
// skeleton, joints that are not a tree, weights on a node that is no joint of the armature, a non-finite
// position / matrix / weight / key, a vertex without weight with no weighted vertex to copy from, an
// animation too long to sample (frame_limits.h). Work is linear in the file's content and the sampled frames.
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "zoo/animation_clip.h"
#include "zoo/mesh.h"
#include "zoo/skeleton.h"
#include "zoo/skin_weights.h"

namespace zoo {

struct Project;

struct RigImportOptions {
  int influences = 4;     ///< K: influences kept per vertex (1..kMaxInfluences)
  bool animation = true;  ///< import the file's first animation as keys
  /// Frame rate when the file does not say and its keys do not show one (glTF has no frame rate).
  double default_fps = 24.0;
};

/// What an import found and did (for the CLI's summary and the editor's message).
struct RigImportReport {
  std::string format;           ///< Assimp's importer name ("glTF2 Importer", "Autodesk FBX Importer", ...)
  std::string generator;        ///< the file's generator when it says (e.g. "ZooWorld glTF exporter")
  int skinned_meshes = 0;       ///< meshes merged into the surface
  int ignored_meshes = 0;       ///< meshes without skin, not under a joint (left out)
  int rigid_meshes = 0;         ///< meshes without skin under a joint node: weighted 1 to that joint's bone
  int joined_vertices = 0;      ///< vertices joined with an identical position
  int file_bones = 0;           ///< bones (joint nodes) of the file
  int connector_bones = 0;      ///< weightless bones added from a parent's tail to a child's offset head
  int guessed_tails = 0;        ///< leaf tails placed along the bone's axis (no information in the file)
  int dropped_influences = 0;   ///< (vertex, bone) pairs beyond K, dropped before renormalising
  int unweighted_vertices = 0;  ///< vertices without weight, given their nearest weighted vertex's weights
  int animations = 0;           ///< animations in the file (the first is imported)
  double fps = 0;               ///< the frame rate the animation was sampled at
  std::vector<std::string> warnings;
};

/// A rigged asset as ZooWorld sees it.
struct RigImport {
  Mesh surface;                  ///< world space at the bind pose, file units
  Skeleton skeleton;             ///< rest pose in the surface's coordinates
  SkinWeights weights;           ///< #V by K, for skeleton's bones
  UpAxis up = UpAxis::Y;         ///< the file's up axis (glTF: Y; FBX: its UpAxis / UpAxisSign)
  double metres_per_unit = 1.0;  ///< the file's unit (glTF: metres; FBX: UnitScaleFactor cm)
  /// The file's animation as keys (every joint a position track, chain joints rotation keys, every bone its
  /// bone channels); absent without animation or with options.animation false.
  std::optional<AnimationClip> clip;
  /// The same animation as the file's bone motion: frames[k][b] is bone b's transform (rest → posed, surface
  /// coordinates) at frame clip->first_frame + k, for every skeleton bone (connectors move with their parent).
  /// What a client skinning the file shows: Σ w · frames[k][b] · v.
  std::vector<std::vector<Eigen::Isometry3d>> frames;
  RigImportReport report;
};

/// True for the extensions import_rigged reads ("glb", "gltf", "fbx", "dae"), any case, without the dot.
bool is_rigged_import_extension(const std::string& extension);

/// Reads a rigged asset. Throws ParseError / InvalidInput naming `path` and the fault (see above), IoError if it
/// cannot be read.
RigImport import_rigged(const std::string& path, const RigImportOptions& options = {});

/// A project of an import, posing at once: mesh_path (absolute; the caller writes `imported.surface` there),
/// up and unit, the skeleton, the weights as imported weights with K = their influences (set_project_weights),
/// the clip (bake() makes its tracks handles; no saved pose). Save it with save_project.
Project project_from_import(const RigImport& imported, const std::string& mesh_path);

}  // namespace zoo
