#pragma once
// glTF 2.0 export of a baked skinned animation (an ExportScene), written with tinygltf: a .glb (one binary file)
// or a .gltf (JSON) + .bin (buffer) pair, chosen by the extension. Made to pass the Khronos glTF-Validator with
// no errors, warnings or infos, and to play the same in Blender 3.4 and game engines.
//
// What the file holds (one scene, the mesh node first):
//   mesh      one primitive: POSITION (float, exact min / max), NORMAL (float, unit), indices (uint16 when every
//             index fits below the primitive-restart value 65535, else uint32), JOINTS_0 / WEIGHTS_0 and, when a
//             vertex has more than 4 influences, JOINTS_1 / WEIGHTS_1 (joints uint8 for up to 256 bones, else
//             uint16; weights float). Per vertex the non-zero influences are merged (a bone named twice counts
//             once), sorted by weight (largest first) and normalised in float32 after the cast: their float32 sum,
//             accumulated in the validator's order, is 1 within its tolerance (2e-7 per weight). Unused slots are
//             joint 0 with weight 0.
//   nodes     the mesh node (mesh + skin, no transform: the validator's rule for skinned meshes, and a scene root);
//             one node per bone, named from the skeleton, with its rest (bind) pose as local translation +
//             rotation (unit quaternion) relative to its parent bone; above the root bones, when there are several,
//             one armature node (identity, named "Armature", or "Armature.1" ... if that name is taken).
//   skin      joints = the bone nodes in scene order, inverseBindMatrices = (bind pose)⁻¹ as float MAT4, skeleton =
//             the common root (the single root bone, or the armature node).
//   animation one, with per bone a LINEAR translation and rotation channel (and scale, optionally) and one key per
//             baked frame at time frame / fps (or (frame − first_frame) / fps). Rotations are unit quaternions
//             whose sign is chosen continuous from frame to frame, so that interpolation takes the short way.
// Coordinates: glTF is Y-up, metres. Every position and transform is converted with y_up_metres(scene)
// (export_scene.h): Z-up scenes are rotated by −90° about X, (x, y, z) → (x, z, −y), and everything is scaled by
// metres_per_unit. Buffer views are 4-byte aligned, vertex attributes each in their own tightly packed view with
// the ARRAY_BUFFER target, indices in an ELEMENT_ARRAY_BUFFER view, no byteStride anywhere.
#include <string>
#include <vector>

#include "zoo/export_scene.h"
#include "zoo/progress.h"

namespace zoo {

struct GltfOptions {
  /// Key times (frame − first_frame) / fps, so that the clip starts at t = 0, instead of frame / fps (which keeps
  /// the frame numbers, like the FBX export and Blender's timeline; a negative first frame then needs this).
  bool times_from_zero = false;
  /// Also write a scale channel (constant 1) per bone, for engines that expect all three.
  bool scale_channels = false;
  /// .gltf only: indented JSON (the JSON chunk of a .glb is always compact).
  bool pretty_json = true;
  /// Name of the animation (Blender's NLA track / action name); empty: "clip".
  std::string animation_name;
};

/// Writes `scene` to `path` as glTF 2.0: binary .glb, or .gltf + .bin (the .bin beside it, named after the
/// .gltf's stem and a hash of its content, e.g. walk.gltf → walk.3f2ac41d09b7e6c1.bin). Built in memory and
/// written atomically: on any error and on Cancel the existing files at the target paths are untouched and no
/// partial file is left. A .gltf + .bin pair lands together (write_file_with_sidecar, atomic_file.h): the new
/// .bin never replaces the one the old .gltf uses, the .gltf is replaced in one rename, and then the old .bin of
/// this .gltf is removed, so a reader (or a kill at any moment) sees the old pair or the new one, never a mix.
/// @param[in] path      output path ending in .glb or .gltf (any case)
/// @param[in] scene     baked skinned animation; checked with validate_export_scene plus glTF's limits
///                      (metres_per_unit > 0, names valid UTF-8, at most 65536 bones, key times that stay strictly
///                      increasing in float32, no negative time unless options.times_from_zero, buffer data under
///                      2 GiB). Missing normals (scene.N empty) and zero-length given ones are computed
///                      from the mesh (vertex_normals).
/// @param[in] options   see GltfOptions
/// @param[in] progress  optional; reports stages, returning false cancels (throws zoo::Cancelled)
/// @return the files written: `path`, and for .gltf the .bin beside it (named from its content)
/// Throws InvalidInput naming the fault (also for another extension), IoError if a file cannot be written, Cancelled.
std::vector<std::string> write_gltf(const std::string& path, const ExportScene& scene, const GltfOptions& options = {},
                                    const ProgressCallback& progress = {});
std::vector<std::string> write_gltf(const std::string& path, const ExportScene& scene,
                                    const ProgressCallback& progress);

/// The bytes write_gltf writes to a .glb (deterministic: the same scene gives the same bytes).
std::string glb_bytes(const ExportScene& scene, const GltfOptions& options = {}, const ProgressCallback& progress = {});

}  // namespace zoo
