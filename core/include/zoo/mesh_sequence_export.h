#pragma once
// Baked mesh sequence export: one mesh file per frame of a baked clip (an ExportScene), NAME_0000.obj,
// NAME_0001.obj, ... (or .ply / .off), for tools that play back vertex caches instead of skeletons. Each file is
// the skinned surface of one frame with the rest mesh's triangles, written by zoo::write_mesh (mesh_io.h).
#include <string>
#include <vector>

#include "zoo/export_scene.h"
#include "zoo/progress.h"

namespace zoo {

struct MeshSequenceOptions {
  /// Format when the target is a folder: "obj" (default), "ply" or "off". A target NAME.EXT sets it itself.
  std::string extension = "obj";
  /// PLY only: binary little-endian instead of ascii.
  bool binary_ply = false;
  /// Convert like the glTF export (Y-up, metres: y_up_metres(scene)) instead of the project's coordinates.
  bool y_up_metres = false;
  /// Number the files 0, 1, 2, ... instead of by frame number (first_frame, first_frame + 1, ...).
  bool number_from_zero = false;
  /// Minimum digits of the number (zero-padded; a negative frame number gets a '-' in front of its digits).
  int digits = 4;
};

/// The file of one frame: for a target "DIR/NAME.obj" it is "DIR/NAME_0007.obj"; for a folder target ("DIR/" or
/// an existing folder) "DIR/SCENE_0007.EXT" with SCENE = scene_name (characters other than letters, digits,
/// '-', '_' and '.' replaced by '_'; "mesh" if empty) and EXT = options.extension.
/// @param[in] pattern_or_dir  NAME.obj / NAME.ply / NAME.off (any case), or a folder
/// @param[in] scene_name      used for folder targets
/// @param[in] number          the number in the name (frame number or index)
/// Throws InvalidInput if the target is neither (e.g. "out/walk.fbx", or "out/walk" that is not a folder).
std::string mesh_sequence_path(const std::string& pattern_or_dir, const std::string& scene_name, int number,
                               const MeshSequenceOptions& options = {});

/// Writes every frame of `scene` as its own mesh file (names as in mesh_sequence_path). Vertices are
/// scene.baked_vertices[k] when the scene has them (the project's own surface), else skin_frame_lbs(scene, k)
/// (what a glTF / FBX client shows). All-or-nothing: every frame is written to a temporary beside its target
/// first and the temporaries are renamed only when all are complete, so on an error or Cancel no target file
/// is created or changed and no temporary is left. A folder target ending in '/' is created if missing.
/// Files of an earlier, longer sequence beyond the last frame are not removed.
/// @param[in] pattern_or_dir  see mesh_sequence_path
/// @param[in] scene           checked with validate_export_scene (metres_per_unit > 0 too with y_up_metres)
/// @param[in] options         see MeshSequenceOptions
/// @param[in] progress        optional; once per frame, returning false cancels (throws zoo::Cancelled)
/// @return the paths written, in frame order
/// Throws InvalidInput, IoError, Cancelled.
std::vector<std::string> write_mesh_sequence(const std::string& pattern_or_dir, const ExportScene& scene,
                                             const MeshSequenceOptions& options = {},
                                             const ProgressCallback& progress = {});

}  // namespace zoo
