#pragma once
// Baking an animation clip (zoo/animation_clip.h): posing the rig frame after frame into per-frame bone
// transforms (and, if asked, skinned surfaces), what the editor's playback, `zooworld-cli pose --frame N` and
// every exporter use.
//
// bake(): the rig's handle set becomes its own handles plus every tracked handle, the pose is reset to rest
// (the warm start forgotten) and the frames are posed one after the other from the clip's first frame (or
// `first` if earlier): the first posed frame with BakeOptions::first_iterations ARAP iterations (from rest),
// every later one with BakeOptions::iterations (20), warm-started from the previous frame. Frames before
// `first` are posed but not returned, so frame N has the same pose whatever range is exported, and the same
// inputs give the same bits.
#include <vector>

#include <Eigen/Geometry>

#include "zoo/animation_clip.h"
#include "zoo/mesh.h"
#include "zoo/progress.h"
#include "zoo/rig.h"

namespace zoo {

/// The rig handle (pseudo-mesh vertex) of each track, in track order. InvalidInput naming the track when its
/// joint is not in the rig's skeleton or its vertex is not in the pseudo mesh.
std::vector<int> track_handle_vertices(const Rig& rig, const AnimationClip& clip);

struct BakeOptions {
  int iterations = 20;         ///< ARAP iterations per frame after the first (warm-started)
  int first_iterations = 100;  ///< ARAP iterations of the first posed frame (from rest)
  bool keep_surfaces = false;  ///< also return the skinned surface of every frame
};

struct BakedClip {
  int first_frame = 0;  ///< frame number of frames[0]
  double fps = 24.0;
  /// frames[k][b]: bone b's rigid transform rest -> posed at frame first_frame + k (Rig::bone_transforms()).
  std::vector<std::vector<Eigen::Isometry3d>> frames;
  /// With keep_surfaces: #V by 3 skinned surface per frame (Rig::posed_surface()).
  std::vector<Points> surfaces;
  int frame_count() const { return static_cast<int>(frames.size()); }
};

/// Poses frames `first`..`last` of the clip (see the header comment). The rig is left at frame `last`, with
/// the union handle set.
/// @param[in,out] rig       posed; handles extended by the tracked ones
/// @param[in]     clip      validated
/// @param[in]     first     first frame returned (first <= last)
/// @param[in]     last      last frame returned
/// @param[in]     progress  once per posed frame; false cancels (Cancelled)
/// Throws InvalidInput (invalid clip, unknown handle, first > last), Cancelled.
BakedClip bake(Rig& rig, const AnimationClip& clip, int first, int last, const BakeOptions& options = {},
               const ProgressCallback& progress = {});
inline BakedClip bake(Rig& rig, const AnimationClip& clip, const BakeOptions& options = {},
                      const ProgressCallback& progress = {}) {
  return bake(rig, clip, clip.first_frame, clip.last_frame, options, progress);
}

}  // namespace zoo
