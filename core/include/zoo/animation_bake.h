#pragma once
// Baking an animation clip (zoo/animation_clip.h): posing the rig frame after frame into per-frame bone
// transforms (and, if asked, skinned surfaces), what the editor's playback, `zooworld-cli pose --frame N` and
// every exporter use.
//
// bake(): the rig's handle set becomes its own handles plus every tracked handle (and its rotation handles its own
// plus the joint of every track with rotation keys, posed with AnimationTrack::evaluate_rotation), the pose is reset to
// rest (the warm start forgotten) and the frames are posed one after the other from the clip's first frame (or `first`
// if earlier): the first posed frame with BakeOptions::first_iterations ARAP iterations (from rest), every later one
// with BakeOptions::iterations (20), warm-started from the previous frame. Frames before `first` are posed but not
// returned, so frame N has the same pose whatever range is exported, and the same inputs give the same bits.
//
// A looping clip (AnimationClip::loop, e.g. a generated walk cycle: frame last_frame + 1 continues into
// first_frame, up to a translation with root motion) is baked in its periodic steady state: before the frames
// are posed, the loop first_frame..last_frame is posed over and over (warm-started, BakeOptions::iterations per
// frame) until the pose after last_frame repeats from one pass to the next (BakeOptions::loop_tolerance, at most
// BakeOptions::loop_passes passes); then frame first_frame is posed from last_frame's pose, translated back by
// the loop's shift when every track moves by the same vector from first_frame to last_frame + 1 (root motion:
// Rig::translate_pose, exact since ARAP is translation-invariant). Without this, the iterative solve's memory
// of the rest pose makes frame first_frame differ from frame last_frame + 1 (a seam). The passes are
// Anderson-accelerated (BakeOptions::loop_history; core/src/animation_loop_settle.h): about half as many
// passes to the same tolerance, the last one always an actual pass (BakedClip::loop_passes counts them).
//
// Held poses cost nothing per frame: where consecutive frames have the same targets (before the first key,
// after the last one, across a constant key), each frame is the same deterministic solve from the previous
// frame's state (Rig::PoseState); as soon as a state repeats bit for bit (the solve reached its fixed point,
// or a cycle of a few frames of rounding), the remaining frames of the held span are copied from the cycle
// instead of solved (BakeOptions::skip_repeated_poses). The result is bit for bit that of solving every frame,
// so `zooworld-cli pose --frame 99000` on a 24-frame clip solves the keyed frames plus the frames the held
// pose takes to settle bit for bit (4 on the test tube, about 2,200 on the cow), not 99,000, and as many as
// `--frame 5000` (BakedClip::solves counts them). Frames inside keyed motion are still solved one after the other from
// the clip's first frame (each is warm-started from the one before); a clip holds at most 100,000 frames
// (zoo/frame_limits.h).
//
// Rigid bone motion: a clip that keys every bone's motion as a rigid skeleton motion (imports of files animated
// per bone, zoo/rig_import.h: every joint a position track, every bone rotation keys on its child joint's track,
// AnimationTrack::bone_rotation_keys, constant extrapolation, no vertex track) is played as keyed, without the
// ARAP solve: bone b = p → c at frame f is T_b(x) = p(f) + R_b(f) · (x − p_rest), exactly the file's bone
// transforms at its keys (Rig::set_bone_pose; BakedClip::solves 0). It holds only while the keys agree: at
// every integer frame of the keyed range each bone must put its child joint at that joint's keyed position and
// turn like its head joint's rotation keys (tolerances in animation_rigid_motion.h). Once an edit breaks that
// (a dragged knee, a new key at one joint), the clip is posed by ARAP from its position and rotation keys like
// any other, the bone rotation keys left aside, so the edit shows.
#include <vector>

#include <Eigen/Geometry>

#include "zoo/animation_clip.h"
#include "zoo/mesh.h"
#include "zoo/progress.h"
#include "zoo/rig.h"

namespace zoo {

/// The rig handle (pseudo-mesh vertex) of each track, in track order; -1 for a track with rotation keys and no
/// position key (it rotates its joint, zoo/rig.h's rotation handles, without holding the joint's position).
/// InvalidInput naming the track when its joint is not in the rig's skeleton or its vertex is not in the pseudo
/// mesh.
std::vector<int> track_handle_vertices(const Rig& rig, const AnimationClip& clip);

struct BakeOptions {
  int iterations = 20;         ///< ARAP iterations per frame after the first (warm-started)
  int first_iterations = 100;  ///< ARAP iterations of the first posed frame (from rest)
  bool keep_surfaces = false;  ///< also return the skinned surface of every frame
  bool keep_joints = false;    ///< also return the posed joints of every frame (the editor's onion skin)
  /// Looping clips: settle passes over the loop until the pose after the last frame moves less than
  /// loop_tolerance × the pseudo mesh's bounding-box diagonal between passes (at most loop_passes passes).
  int loop_passes = 100;
  double loop_tolerance = 1e-8;
  /// Looping clips: Anderson acceleration of the settle passes over this many earlier passes (0: plain
  /// repetition, ~15 passes for the zoo's walks; 3: about a third of them, to the same tolerance).
  int loop_history = 3;
  /// Held poses: copy the frames of a span of identical targets once the pose repeats bit for bit, instead of
  /// solving each (same result either way; false: solve every frame, for tests and timing).
  bool skip_repeated_poses = true;
};

struct BakedClip {
  int first_frame = 0;  ///< frame number of frames[0]
  double fps = 24.0;
  /// frames[k][b]: bone b's rigid transform rest -> posed at frame first_frame + k (Rig::bone_transforms()).
  std::vector<std::vector<Eigen::Isometry3d>> frames;
  /// With keep_surfaces: #V by 3 skinned surface per frame (Rig::posed_surface()).
  std::vector<Points> surfaces;
  /// With keep_joints: #J by 3 posed joints per frame (Rig::posed_joints()).
  std::vector<Points> joints;
  /// How many frames were posed by an ARAP solve (loop settling passes included); the others were copies of a
  /// held pose (see the header comment).
  long long solves = 0;
  /// Looping clips: the settle passes over the loop before the frames were posed (0: none).
  int loop_passes = 0;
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
