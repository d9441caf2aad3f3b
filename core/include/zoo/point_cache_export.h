#pragma once
// Point cache export: the baked surface of every frame as one .pc2 file (the PointCache2 format of 3ds Max,
// played by Blender's built-in Mesh Cache modifier), with the rest mesh beside it as NAME.obj, for tools
// that take refined (or skinned) surfaces as a vertex cache on a mesh instead of a skeleton.
//
// .pc2: "POINTCACHE2\0" (12 bytes), int32 version 1, int32 #points, float32 start frame, float32 sample rate
// (frames per sample: 1), int32 #samples; then #samples × #points × 3 float32 (x y z), little-endian. The
// points are in the project's coordinates and vertex order, as is the OBJ beside it.
#include <string>
#include <vector>

#include "zoo/export_scene.h"
#include "zoo/progress.h"

namespace zoo {

/// The bytes of a .pc2 file for the frames (each #points by 3; all of one size, finite), first frame `start`.
/// Throws InvalidInput for no frame, differing sizes or a non-finite point.
std::string point_cache_bytes(const std::vector<Points>& frames, double start);

/// Writes NAME.pc2 (scene.baked_vertices per frame, or skin_frame_lbs when the scene has none) and the rest
/// mesh NAME.obj beside it, each atomically. `path` must end in .pc2 (any case).
/// @return the two paths written (the .obj, then the .pc2)
/// Throws InvalidInput, IoError, Cancelled (progress returning false: nothing written).
std::vector<std::string> write_point_cache(const std::string& path, const ExportScene& scene,
                                           const ProgressCallback& progress = {});

}  // namespace zoo
