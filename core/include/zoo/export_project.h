#pragma once
// Exporting a project's animation: the one function behind `zooworld-cli export` and the editor's
// File ▸ Export…, so both write the same bits for the same project.
//
//   project ──► rig_from_project (cached weights; bone heat only if they are stale)
//           ──► bake (zoo/animation.h: bones only, no skinning unless a mesh sequence needs the surfaces)
//           ──► make_export_scene ──► write_gltf / write_fbx / write_mesh_sequence
//
// Every writer is atomic (zoo/atomic_file.h; a mesh sequence renames all its frames only once all are
// written), so a failed or cancelled export leaves no file behind and does not touch an existing file at the
// target path. Cancel: the ProgressCallback returns false; the export then throws zoo::Cancelled at its next
// check (once per baked frame, and between the writers' stages).
#include <optional>
#include <string>
#include <vector>

#include "zoo/animation.h"
#include "zoo/mesh.h"
#include "zoo/progress.h"

namespace zoo {

struct Project;
class Rig;

enum class ExportFormat {
  Glb,          ///< glTF 2.0 binary, one .glb file
  Gltf,         ///< glTF 2.0 JSON .gltf + its .bin beside it
  Fbx,          ///< binary FBX 7.4
  ObjSequence,  ///< one .obj per frame: NAME_0000.obj, NAME_0001.obj, ... (numbered by frame)
  PlySequence,  ///< one .ply per frame, named like the OBJ sequence
  PointCache,   ///< NAME.pc2 point cache (Blender's Mesh Cache modifier) + the rest mesh NAME.obj beside it
};

/// All formats, in menu order.
inline constexpr ExportFormat kExportFormats[] = {ExportFormat::Glb,         ExportFormat::Gltf,
                                                  ExportFormat::Fbx,         ExportFormat::ObjSequence,
                                                  ExportFormat::PlySequence, ExportFormat::PointCache};

/// "glb", "gltf", "fbx", "obj", "ply": the extension of the file (or of each file of a sequence).
const char* export_format_extension(ExportFormat format);
/// "glTF binary (.glb)", "glTF (.gltf + .bin)", "FBX (.fbx)", "OBJ sequence (.obj per frame)", ...
const char* export_format_label(ExportFormat format);
/// The format of an output path by its extension (any case), or nullopt for another extension.
std::optional<ExportFormat> export_format_from_path(const std::string& path);
/// True for the OBJ / PLY sequences (one file per frame).
inline bool is_mesh_sequence(ExportFormat f) {
  return f == ExportFormat::ObjSequence || f == ExportFormat::PlySequence;
}
/// True for the formats that store the surface of every frame (mesh sequences, point cache), which surface
/// refinement changes; glTF and FBX store the skeleton and their clients skin.
inline bool stores_surfaces(ExportFormat f) { return is_mesh_sequence(f) || f == ExportFormat::PointCache; }

struct ExportOptions {
  ExportFormat format = ExportFormat::Glb;
  /// Output file: NAME.glb / NAME.gltf / NAME.fbx, or for a sequence the pattern NAME.obj / NAME.ply (the
  /// frames are NAME_0000.obj, ...). Its extension must match the format (InvalidInput otherwise).
  std::string path;
  std::optional<double> fps;       ///< playback rate; default the clip's (> 0)
  std::optional<int> first_frame;  ///< default the clip's first frame
  std::optional<int> last_frame;   ///< default the clip's last frame (>= first)
  /// Mesh / scene name in the file; empty: the project file's stem ("bear_walk"), or "animal".
  std::string name;
  /// Surface refinement (surface_refine.h) of the stored surfaces: ARAP iterations per frame, warm-started
  /// frame to frame; 0: skinned surfaces. Only formats that store surfaces (stores_surfaces) use it: a
  /// glTF / FBX stays skinned.
  int refine_iterations = 0;
};

/// What an export wrote.
struct ExportReport {
  std::vector<std::string> files;  ///< the files written (one, the .gltf and its .bin, or one per frame)
  int first_frame = 0, last_frame = 0;
  int frame_count = 0;
  double fps = 24.0;
  int bone_count = 0;
  int vertex_count = 0;
  bool weights_recomputed = false;  ///< the project's cached weights were stale (bone heat ran)
  std::string stale_reason;         ///< why (with weights_recomputed)
  double rig_ms = 0, bake_ms = 0, scene_ms = 0, write_ms = 0;  ///< timings of the stages
};

/// Checks the options against a clip before anything runs: format vs. extension, fps, frame range.
/// Throws InvalidInput naming the fault.
void check_export_options(const ExportOptions& options, const AnimationClip& clip);

/// Bakes `clip` on `rig` and writes it (the stages after the rig; see the header comment).
/// @param[in,out] rig      posed by the bake (left at the last frame, see zoo::bake)
/// @param[in]     clip     the animation (validated)
/// @param[in]     up       the project's up axis (glTF converts to Y-up, FBX declares it)
/// @param[in]     metres_per_unit  the project's unit (> 0)
/// @param[in]     options  see ExportOptions (options.name empty: "animal")
/// @param[in]     progress optional: bake 0..0.8, scene 0.8..0.85, write 0.85..1; false cancels (Cancelled)
/// Throws InvalidInput (bad options, clip or scene), IoError (cannot write), Cancelled; no file is left then.
ExportReport export_animation(Rig& rig, const AnimationClip& clip, UpAxis up, double metres_per_unit,
                              const ExportOptions& options, const ProgressCallback& progress = {});

/// The whole export of a project: its animation (InvalidInput "... has no animation to export" when
/// project.animation is null), its rig (rig_from_project: the mesh file is read, the cached weights used when
/// they fit), then export_animation.
/// @param[in] project       a loaded project (mesh_path absolute) or Document::to_project()
/// @param[in] project_path  for messages and the default name (may be empty)
/// @param[in] progress      optional: rig 0..0.1 (bone heat only when weights are stale), then as
///                          export_animation scaled into 0.1..1; false cancels (Cancelled)
ExportReport export_project_animation(const Project& project, const std::string& project_path,
                                      const ExportOptions& options, const ProgressCallback& progress = {});

}  // namespace zoo
