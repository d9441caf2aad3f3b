#pragma once
// Internal to bake() (animation_bake.cpp): settling a looping clip into its periodic steady state.
#include <functional>
#include <string>

#include "zoo/mesh.h"
#include "zoo/progress.h"
#include "zoo/rig.h"

namespace zoo::detail {

struct LoopSettleOptions {
  int max_passes = 100;       ///< at most this many passes over the loop
  double tolerance = 1e-8;    ///< converged when a pass moves the pseudo mesh by <= tolerance (absolute, max-norm)
  int history = 3;            ///< Anderson acceleration depth (0: plain repetition of the passes)
  Vec3 shift = Vec3::Zero();  ///< the loop's translation: frame last + 1 = frame first + shift
};

struct LoopSettleResult {
  int passes = 0;
  long long solves = 0;
  double last_change = 0;  ///< max-norm pseudo-mesh change of the last pass (<= tolerance when converged)
};

/// Finds the state the loop's first frame is posed from in the steady state: the fixed point of one pass
/// (pose every frame of the loop, warm-started, then translate back by -shift). `pose_frame(f, pass)` poses
/// frame f of the loop on `rig` (one solve; `pass` 0 is the first pass). Each pass starts from a state, the
/// rig's pose state (Rig::PoseState: ARAP's rotations, which are what the next solve starts from, and the
/// pseudo mesh), and ends in another; it stops when the pseudo mesh at the end of a pass is within the tolerance
/// of the one it started from. Plain repetition converges linearly (a pass keeps a fixed fraction of the
/// start's memory, ~0.4 for the zoo's walks, so ~15 passes to 1e-8 of the diagonal); Anderson acceleration
/// (Walker & Ni, SIAM J. Numer. Anal. 49 (2011) 1715–1735) starts each pass from the combination of the last
/// few passes' results that best cancels their changes (rotations projected back onto SO(3)), and falls back
/// to the plain pass whenever the change grows. The rig is left in the state at the end of the last pass: an
/// actual pass's result (never a combination), within the tolerance of its start. Throws InvalidInput when a
/// pass ends in a non-finite pose; progress may cancel (Cancelled).
LoopSettleResult settle_loop(Rig& rig, int first_frame, int last_frame, const LoopSettleOptions& options,
                             const std::function<void(int frame, int pass)>& pose_frame,
                             const ProgressCallback& progress);

}  // namespace zoo::detail
