#pragma once
// FBX export of a baked skinned animation (an ExportScene): binary FBX 7.4 that Blender 3.4, Assimp 5.2 and
// the FBX SDK read, laid out like Blender's own exporter (io_scene_fbx/export_fbx_bin.py).
//
// What the file holds:
//   FBXHeaderExtension, FileId / CreationTime (Blender's fixed values, which the footer id belongs to), Creator,
//   GlobalSettings  UpAxis / FrontAxis / CoordAxis (+ signs) declaring the scene's up axis, UnitScaleFactor =
//                   100 * metres_per_unit (FBX units are centimetres), TimeMode / CustomFrameRate from fps,
//                   TimeSpanStart / TimeSpanStop = first / last baked frame,
//   Documents, References, Definitions (object counts + property templates like Blender's),
//   Objects         Geometry (Vertices, PolygonVertexIndex with the last index of each triangle as ~i, Edges,
//                   LayerElementNormal ByVertice, Layer 0), Model "Mesh", an armature Model "Null" when the
//                   bones have several roots (Blender's exporter writes its armature object the same way), one
//                   Model "LimbNode" + NodeAttribute "LimbNode" per bone, Pose "BindPose" (mesh, armature,
//                   bones), Deformer "Skin" + one SubDeformer "Cluster" per bone (Indexes, Weights, Transform =
//                   bind⁻¹ · mesh, TransformLink = bind, TransformAssociateModel = armature), AnimationStack,
//                   AnimationLayer, per bone three AnimationCurveNodes (T, R, S) with three AnimationCurves each
//                   (one key per baked frame: KeyTime in FBX ticks, 46186158000 per second, KeyValueFloat,
//                   linear interpolation),
//   Connections (OO / OP) and Takes.
// Coordinates are written as they are in the project (no axis or unit conversion of the data); importers
// convert using GlobalSettings. Bone models carry local transforms (parent⁻¹ · child, the root bones relative
// to the armature, which sits at the origin): Lcl Translation, Lcl Rotation as Euler XYZ in degrees
// (R = Rz · Ry · Rx), unwrapped frame to frame so that no key jumps by 360°, Lcl Scaling 1. Their static
// values are the bind pose.
//
// A bone that no vertex uses still gets a cluster (without Indexes / Weights, like Blender writes it) so that
// its bind pose travels with the skin; importers keep it as a bone of the armature.
#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "zoo/export_scene.h"
#include "zoo/progress.h"

namespace zoo {

struct FbxExportOptions {
  std::uint32_t version = 7400;  ///< 7400 (what Blender writes) or 7500 (64-bit records, for files over 4 GiB)
  bool compress_arrays = true;   ///< zlib-compress arrays over 128 bytes (as Blender and the FBX SDK do)
};

/// Writes `scene` to `path` as binary FBX. The file is built in memory and written atomically (temporary file
/// in the same folder, then renamed): on any error, and on Cancel, an existing file at `path` is untouched and
/// no partial file is left.
/// @param[in] path      output .fbx path
/// @param[in] scene     baked skinned animation; checked with validate_export_scene plus FBX limits (names
///                      without NUL bytes, at most 2^31 - 1 polygon vertices, frame times that fit FBX ticks,
///                      metres_per_unit > 0)
/// @param[in] progress  optional; reports stages, returning false cancels (throws zoo::Cancelled)
/// Throws InvalidInput naming the fault, IoError if the file cannot be written, Cancelled.
void write_fbx(const std::string& path, const ExportScene& scene, const ProgressCallback& progress = {});
void write_fbx(const std::string& path, const ExportScene& scene, const FbxExportOptions& options,
               const ProgressCallback& progress = {});

/// The bytes write_fbx would write (deterministic: the same scene gives the same bytes).
std::string fbx_bytes(const ExportScene& scene, const FbxExportOptions& options = {},
                      const ProgressCallback& progress = {});

namespace fbx {

/// FBX ticks per second (KTime).
inline constexpr std::int64_t kTicksPerSecond = 46186158000LL;

/// FBX time of a frame number at `fps` frames per second, rounded to the nearest tick.
std::int64_t frame_to_ticks(double frame, double fps);

/// Euler XYZ angles in degrees of a rotation (R = Rz(z) · Ry(y) · Rx(x), FBX's and Blender's 'XYZ'), chosen
/// among the equivalent triples (x, y, z), (x + 180, 180 - y, z + 180) and their 360° shifts as the one
/// closest to `near` (pass the previous key to unwrap a sequence). At gimbal lock (y = ±90°) x stays at near.x.
/// @param[in] R     3 by 3 rotation matrix
/// @param[in] near  3 reference angles in degrees
Eigen::Vector3d euler_xyz_degrees(const Eigen::Matrix3d& R, const Eigen::Vector3d& near = Eigen::Vector3d::Zero());

/// The rotation matrix of Euler XYZ angles in degrees (inverse of euler_xyz_degrees).
Eigen::Matrix3d rotation_from_euler_xyz_degrees(const Eigen::Vector3d& degrees);

}  // namespace fbx
}  // namespace zoo
