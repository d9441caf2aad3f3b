#pragma once
// The ZooWorld project: what a `.zoo` file holds, its weights sidecar, and the bridge to a Rig.
// The file layout is described in docs/project_format.md; in short:
//
//   bear.zoo           versioned, human-readable JSON ("format": "zooworld-project", "version": 1), pretty
//                      printed with a fixed key order: mesh path (relative to the project's folder), up axis,
//                      metres per unit, skeleton (joints by name with parent names), pseudo-mesh parameters
//                      (δ, per-bone δ by bone name) and hand edits (per pseudo-vertex offsets), how the weights
//                      were made, skinning method, ARAP settings, handles, the animation clip.
//   bear.zoo.f7073699d1e8076d.weights
//                      binary cache of the skin weights: magic, version, #V, #bones, K, a fingerprint of what
//                      they were computed for (hash of the surface's positions and triangles, hash of the
//                      skeleton, hash of the weight settings), then bone indices and weights, then a checksum,
//                      which is also in its name (older saves wrote "bear.zoo.weights"; still read).
//
// Saves are atomic and land together (zoo/atomic_file.h, write_file_with_sidecar): the sidecar is written
// under its content name (temporary, fsync, rename), which never replaces the sidecar the previous JSON uses;
// then the JSON is replaced in one rename; only then are the project's older sidecars removed. Killed at any
// point, a reader finds the previous pair or the new one, never the new weights with the old JSON or the old
// weights with the new JSON; a failed save changes nothing.
//
// Loading validates everything and names the fault with the JSON pointer, expected vs found, e.g.
//   project.zoo: /skeleton/joints/3/position: expected an array of 3 numbers, found "abc"
// Weights that do not fit (another mesh or skeleton, other settings) are "stale": rig_from_project
// recomputes them (bone heat) or refuses with a message naming what changed.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "zoo/animation_clip.h"
#include "zoo/arap_solver.h"
#include "zoo/bone_heat.h"
#include "zoo/mesh.h"
#include "zoo/progress.h"
#include "zoo/pseudo_mesh.h"
#include "zoo/rig.h"
#include "zoo/skeleton.h"
#include "zoo/skin_weights.h"
#include "zoo/skinning.h"

namespace zoo {

/// Project file format version this build writes and the newest it reads.
constexpr int kProjectFormatVersion = 1;
/// Weights sidecar format version this build writes and the newest it reads.
constexpr int kWeightsSidecarVersion = 1;

/// Where the skin weights came from.
enum class WeightsSource {
  BoneHeat,  ///< compute_bone_heat_weights with Project::bone_heat
  Imported,  ///< read from a file (Pinocchio's attachment.out), K = Project::bone_heat.influences
};

/// What a set of skin weights was computed for. Weights are usable for a rig iff its fingerprint equals
/// the one stored with them.
struct WeightsFingerprint {
  int vertex_count = 0;             ///< #V of the surface
  int bone_count = 0;               ///< bones of the skeleton
  std::uint64_t mesh_hash = 0;      ///< mesh_fingerprint_hash(surface): positions and triangles
  std::uint64_t skeleton_hash = 0;  ///< skeleton_fingerprint_hash(skeleton): joint order, names, parents, positions
  std::uint64_t settings_hash = 0;  ///< weights_settings_hash(source, options): how they were made
  bool operator==(const WeightsFingerprint&) const = default;
};

/// Skin weights together with what they were computed for (the sidecar's content).
struct CachedWeights {
  SkinWeights weights;             ///< #V by K
  WeightsFingerprint fingerprint;  ///< #V = fingerprint.vertex_count
};

/// A handle of the rig: a joint's centre vertex (named by the joint) or any other pseudo-mesh vertex.
struct ProjectHandle {
  std::string joint;           ///< joint name; empty for a non-joint handle
  int pseudo_vertex = -1;      ///< non-joint handle: pseudo-mesh vertex index (>= #joints); -1 with a joint
  std::optional<Vec3> target;  ///< saved pose: the handle's target; absent = its rest position
  bool operator==(const ProjectHandle&) const = default;
};

/// A rotation handle of the saved pose (zoo/rig.h): the joint, turning its subtree about itself.
struct ProjectRotation {
  std::string joint;
  Eigen::Vector4d rotation = Eigen::Vector4d(0, 0, 0, 1);  ///< unit quaternion x, y, z, w (rest -> posed)
  bool operator==(const ProjectRotation&) const = default;
};

/// Everything a `.zoo` project holds.
struct Project {
  /// Surface mesh file, ABSOLUTE in memory (stored relative to the project file's folder).
  std::string mesh_path;
  UpAxis up = UpAxis::Y;
  double metres_per_unit = 1.0;  ///< > 0
  /// Skeleton in mesh coordinates; joint order is significant (bone numbering, weights).
  Skeleton skeleton;

  // --- pseudo mesh -------------------------------------------------------------------------------------
  double pseudo_delta = 0;                   ///< δ for every bone; 0 = default_pseudo_delta (stored as "auto")
  std::map<std::string, double> bone_delta;  ///< per-bone δ, by bone name (the bone's child joint)
  /// Hand edits: pseudo vertex index -> offset from its position in build_pseudo_mesh (#pseudo V, finite).
  std::map<int, Vec3> pseudo_offsets;

  // --- weights -----------------------------------------------------------------------------------------
  WeightsSource weights_source = WeightsSource::BoneHeat;
  BoneHeatOptions bone_heat;             ///< bone-heat settings; influences = K also for imported weights
  std::optional<CachedWeights> weights;  ///< the cached weights (sidecar); absent: computed when rigged

  // --- posing ------------------------------------------------------------------------------------------
  SkinningMethod skinning = SkinningMethod::Linear;
  int iterations = 10;  ///< ARAP iterations per interactive pose (>= 0)
  ArapEnergy arap_energy = ArapEnergy::SpokesAndRims;
  /// Surface refinement (surface_refine.h; "refine" in the file): when on, posed and exported surfaces are
  /// refined by refine_iterations whole-surface ARAP iterations after skinning (RigOptions::refine_iterations).
  bool refine_surface = false;
  int refine_iterations = 10;                ///< >= 1; kept while refinement is off
  std::vector<ProjectHandle> handles;        ///< in the rig's handle order
  std::vector<ProjectRotation> rotations{};  ///< the rig's rotation handles, in order ("rotations")

  /// The animation (zoo/animation_clip.h; "animation" in the file, zoo/animation_json.h); absent when there is
  /// none (null in the file).
  std::optional<AnimationClip> animation;
  /// Top-level keys this version does not know, kept verbatim so that load -> save loses nothing (an object
  /// or null).
  nlohmann::json extra;
};

struct ProjectLoadOptions {
  /// Throw IoError if the mesh file does not exist (false: only the path is resolved).
  bool require_mesh_file = true;
  /// A damaged (corrupt, truncated, unreadable) weights sidecar is a warning and the weights are dropped,
  /// instead of an error.
  bool ignore_damaged_weights = false;
};

struct ProjectLoadReport {
  /// Things the loader tolerated, one sentence each naming the file: sidecar missing, sidecar from another
  /// save, stale weights, ...
  std::vector<std::string> warnings;
};

/// Reads and validates a project and its weights sidecar.
/// @param[in]  path     the .zoo file
/// @param[in]  options  see ProjectLoadOptions
/// @param[out] report   optional: warnings (also when weights are dropped)
/// @return the project, mesh_path absolute
/// @throws IoError (file unreadable, mesh file missing: names the resolved path), ParseError "PATH: /json/pointer:
///         expected ..., found ..." (wrong types, missing fields, bad values, unknown joints), "PATH:LINE: column C:
///         not valid JSON ..." (syntax, truncation), wrong or missing format/version ("written by a newer
///         ZooWorld (version 7; this one reads 1)"), ParseError naming the sidecar for a damaged sidecar.
/// A missing sidecar, one written by another save, or weights whose skeleton/settings no longer match are
/// not errors: the weights are dropped (or kept and flagged stale), with a warning in the report.
Project load_project(const std::string& path, const ProjectLoadOptions& options = {},
                     ProjectLoadReport* report = nullptr);

/// Writes the project so that the JSON and its sidecar land together (see the top of this header): the sidecar
/// (if the project has weights, under weights_sidecar_path(path, checksum); not rewritten if the same bytes are
/// there), then the JSON; each via temporary file + fsync + rename; then the project's other sidecars
/// (weights_sidecar_files) and the temporaries of killed saves of them are removed.
/// @param[in] path     the .zoo file to write; the sidecar goes beside it
/// @param[in] project  validated first (InvalidInput naming the fault; nothing is written then)
/// @return the sidecar written (or kept), "" when the project has no weights
/// @throws InvalidInput, IoError (names the file; the previous files stay intact)
std::string save_project(const std::string& path, const Project& project);

/// The project as the JSON text save_project writes (without touching any file). `sidecar_checksum` is the
/// checksum recorded for the weights cache (0 when the project has no weights).
/// @throws InvalidInput (invalid project, e.g. a string that is not UTF-8)
std::string format_project_json(const std::string& path, const Project& project, std::uint64_t sidecar_checksum);

/// The sidecar of a project file for weights with this checksum: PATH + "." + 16 hex digits + ".weights"
/// ("bear.zoo" -> "bear.zoo.f7073699d1e8076d.weights"), the name save_project writes.
std::string weights_sidecar_path(const std::string& project_path, std::uint64_t checksum);
/// The name older saves gave the sidecar, PATH + ".weights" ("bear.zoo" -> "bear.zoo.weights"): still read
/// when a project names it, removed by the project's next save.
std::string weights_sidecar_path(const std::string& project_path);
/// Every sidecar of the project file that exists beside it: weights_sidecar_path(path, any checksum) and the
/// older name, sorted (what save_project may replace or remove; what to copy or delete with the project).
std::vector<std::string> weights_sidecar_files(const std::string& project_path);

/// Writes a weights sidecar atomically (temporary file + fsync + rename). Returns the file's checksum.
/// @throws InvalidInput (weights invalid for the fingerprint's #V / #bones), IoError
std::uint64_t write_weights_sidecar(const std::string& path, const CachedWeights& weights);
/// Reads a weights sidecar; ParseError naming the file for a wrong magic, a newer version, truncation, extra
/// bytes, a checksum mismatch or invalid weights; IoError if unreadable.
/// @param[out] checksum  optional: the file's checksum (what the project JSON records)
CachedWeights read_weights_sidecar(const std::string& path, std::uint64_t* checksum = nullptr);

/// Hash of a surface for the fingerprint (vertex and face counts, positions bit for bit, triangles).
std::uint64_t mesh_fingerprint_hash(const Mesh& surface);
/// Hash of a skeleton for the fingerprint (joint order, names, parents, positions bit for bit).
std::uint64_t skeleton_fingerprint_hash(const Skeleton& skeleton);
/// Hash of how weights are made (the source; K; for bone heat also min weight, heat constant, visibility).
std::uint64_t weights_settings_hash(WeightsSource source, const BoneHeatOptions& options);
/// The full fingerprint of weights made from `surface` and `skeleton` in this way.
WeightsFingerprint weights_fingerprint(const Mesh& surface, const Skeleton& skeleton, WeightsSource source,
                                       const BoneHeatOptions& options);

/// Why the project's cached weights cannot be used with `surface`, or "" if they can: none cached, another
/// vertex count, the mesh changed, the skeleton changed, the settings changed.
/// @param[in] project  its skeleton, weight settings and cached weights
/// @param[in] surface  the mesh read from project.mesh_path
std::string stale_weights_reason(const Project& project, const Mesh& surface);

/// Stores weights in the project with their fingerprint (source and K recorded in the project).
/// @param[in,out] project  weights, weights_source and bone_heat.influences are set
/// @param[in]     weights  #V by K, valid for surface and project.skeleton (InvalidInput otherwise)
/// @param[in]     surface  the mesh they belong to
void set_project_weights(Project& project, SkinWeights weights, WeightsSource source, const Mesh& surface);

/// RigOptions of a project (per-bone δ by name -> bone index; InvalidInput naming an unknown joint).
RigOptions rig_options_from_project(const Project& project);
/// The pseudo mesh of a project: build_pseudo_mesh with its parameters, then the hand edits added.
/// @throws InvalidInput (bad parameters, an edit of a vertex the pseudo mesh does not have)
PseudoMesh pseudo_mesh_from_project(const Project& project);

struct RigFromProjectOptions {
  /// Missing or stale cached weights are recomputed by bone heat; false: InvalidInput naming the reason.
  bool recompute_stale_weights = true;
  /// ARAP iterations used to reach the saved handle targets (from the rest pose).
  int restore_iterations = 100;
};

struct RigFromProjectReport {
  bool weights_recomputed = false;
  std::string stale_reason;  ///< why they were recomputed (stale_weights_reason)
  BoneHeatStats bone_heat;   ///< filled when recomputed
  double read_ms = 0, pseudo_ms = 0, weights_ms = 0, assemble_ms = 0, pose_ms = 0;
};

/// The rig of a project: reads the mesh, builds the pseudo mesh with the stored parameters and hand edits,
/// uses the cached weights if their fingerprint matches (else bone heat, see options), assembles the rig,
/// sets the handles and, if targets are saved, poses it there. The one way from a project to a rig (the CLI,
/// the exporters and the editor's rig builder).
/// @param[in]  project   a loaded (or built) project
/// @param[in]  progress  reported while weights are computed; returning false cancels (Cancelled)
/// @param[out] report    optional: whether weights were recomputed, timings
/// @throws errors of read_mesh, InvalidInput (stale weights with recompute_stale_weights false, parts that do
///         not fit), Cancelled
Rig rig_from_project(const Project& project, const ProgressCallback& progress = {},
                     const RigFromProjectOptions& options = {}, RigFromProjectReport* report = nullptr);
/// Same, for the project's surface already in memory (project.mesh_path is not read; report->read_ms = 0).
/// @param[in] surface  the mesh the project is about (the cached weights are used only if they fit it)
Rig rig_from_project(const Project& project, Mesh surface, const ProgressCallback& progress = {},
                     const RigFromProjectOptions& options = {}, RigFromProjectReport* report = nullptr);

/// A project holding a rig: mesh_path (made absolute), up axis, unit, then update_project_from_rig.
Project project_from_rig(const Rig& rig, const std::string& mesh_path, UpAxis up = UpAxis::Y,
                         double metres_per_unit = 1.0, WeightsSource source = WeightsSource::BoneHeat);

/// Updates everything a rig determines: skeleton, pseudo-mesh parameters and hand edits (the rig's pseudo
/// vertices minus build_pseudo_mesh's), weight settings and weights (with their fingerprint, source
/// project.weights_source), skinning, ARAP settings, handles (joint centres by joint name, others by vertex
/// index; targets where the current pose moved them). mesh_path, up, units, animation and extra are kept.
/// @throws InvalidInput if the rig's pseudo mesh is not build_pseudo_mesh's (other vertex/triangle layout)
void update_project_from_rig(Project& project, const Rig& rig);

/// "lbs" / "dqs" -> method; InvalidInput naming the value otherwise.
SkinningMethod parse_skinning_method(std::string_view name);
/// "Y" / "Z" for an up axis.
const char* up_axis_name(UpAxis up);

}  // namespace zoo
