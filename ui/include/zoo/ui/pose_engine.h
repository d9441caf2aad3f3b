#pragma once
// The editor's seam to the posing pipeline. The document owns one PoseEngine; every change of the handle
// targets (a drag, C, R, undo) calls solve(), and the viewport draws what it wrote.
//
// The real engine is RigPoseEngine (rig_pose_engine.h: ARAP on the pseudo mesh → rigid fit per bone →
// skinning). Until its rig is built (in the background), it poses like FollowHandlesEngine: the handle joints
// at their targets, the surface at rest, so the drag pipeline (pick → drag → command → solve → upload → draw →
// undo) runs end to end from the start. Tests plug in engines of their own.
#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "zoo/animation.h"
#include "zoo/mesh.h"
#include "zoo/progress.h"
#include "zoo/skeleton.h"

namespace zoo::ui {

/// Handle targets: joint index → where that joint is held (mesh coordinates). The keys are the handle set
/// (the original's "control points").
using HandleTargets = std::map<int, Vec3>;
/// Rotation handles: joint index → absolute rotation (rest → posed, unit, mesh coordinates) of the bones
/// starting at that joint, about the joint: the rig's rotation handles (zoo/rig.h), the rotate tool's data.
using RotationTargets = std::map<int, Eigen::Quaterniond>;
/// Equal joints and bit-identical quaternions (Eigen has no operator== for quaternions).
bool same_rotations(const RotationTargets& a, const RotationTargets& b);

/// What one engine solve cost and did (the rig's own breakdown of a pose is zoo::PoseStats).
struct EngineStats {
  double solve_ms = 0.0;         ///< wall time of solve()
  int iterations = 0;            ///< solver iterations (0 for engines that do not iterate)
  bool surface_changed = false;  ///< false: the posed surface is the same as before (no re-upload needed)
  int refine_iterations = 0;     ///< whole-surface ARAP iterations of the surface refinement (0: none)
};

class PoseEngine {
 public:
  virtual ~PoseEngine() = default;

  /// Short name shown in the status bar and the About box, e.g. "follow handles", "ARAP (pseudo mesh)".
  virtual const char* name() const = 0;

  /// Expensive part, once per rest state: called when the mesh or the skeleton changes.
  /// @param[in] mesh      rest surface (#V by 3 positions, #F by 3 triangles); may be empty
  /// @param[in] skeleton  rest skeleton, or nullptr when the document has none
  /// @param[in] progress  optional progress / cancel callback (throws zoo::Cancelled when it returns false)
  virtual void rebuild(const Mesh& mesh, const Skeleton* skeleton, const ProgressCallback& progress = {}) = 0;

  /// Cheap part, once per frame of a drag. Must not allocate when the sizes did not change.
  /// @param[in]  targets  handle joint → target position; every key is a valid joint index
  /// @param[out] joints   #J by 3 posed joint positions (already sized #J by 3 by the caller)
  /// @param[out] surface  #V by 3 posed surface (already sized #V by 3 by the caller); left untouched and
  ///                      stats.surface_changed = false when the engine does not deform it
  virtual EngineStats solve(const HandleTargets& targets, Points& joints, Points& surface) = 0;

  /// True while a drag runs (the document sets it before each solve): an engine may then start from the
  /// previous pose (warm start); false (undo, redo, new handles) asks for a pose that depends on the targets
  /// only, not on what was solved before.
  virtual void set_interactive(bool interactive) {}

  /// Surface refinement (surface_refine.h; View ▸ Refine Surface): `iterations` > 0 refines the skinned surface
  /// by whole-surface ARAP — `iterations` per non-interactive solve (converged), and while interactive as many
  /// warm-started iterations as fit in a frame; 0: off. Engines without a skinned surface ignore it.
  virtual void set_surface_refinement(int iterations) {}
  /// The end of a drag: the current pose's surface refined by the full iteration count, without solving the
  /// pose again. False (surface untouched) when there is nothing to do (refinement off, no rig).
  virtual bool settle_surface(Points& surface) { return false; }

  /// The rotation handles of the next solve() / solve_clip_frame() (the document sets them before each):
  /// joints whose subtree is turned about the joint. Engines without rotations ignore them (the default).
  virtual void set_rotations(const RotationTargets& rotations) {}
  /// The current posed rotation (rest → posed) of the bones starting at `joint` (its first child bone), where
  /// a rotate drag starts from; nullopt when the engine does not know (no rig) or the joint has no child bone.
  virtual std::optional<Eigen::Quaterniond> bone_rotation(int joint) const { return std::nullopt; }

  /// The posed joints (#J by 3) of every frame first_frame..last_frame of `clip`, as bake() poses them (the
  /// onion skin's ghosts), with `handles` held as in solve_clip_frame. Leaves the engine's pose undefined: the
  /// caller poses its frame again. Empty when the engine cannot bake (no rig).
  virtual std::vector<Points> bake_joint_positions(const AnimationClip& clip, const HandleTargets& handles) {
    return {};
  }

  /// Poses frame `frame` of `clip` exactly as zoo::bake() does (the same pose as `zooworld-cli pose --frame`
  /// and every exporter): called when the timeline's playhead comes to rest, never during a drag (it may
  /// pose every frame from the clip's first one).
  /// @param[in]  clip     the document's clip (tracks naming joints the engine does not know are ignored)
  /// @param[in]  frame    the frame to pose
  /// @param[in]  handles  the document's handles and their targets at that frame (tracked ones evaluated):
  ///                      the project's handle set, where the untracked handles are held
  /// @param[in]  targets  `handles` plus the tracked joints that are not handles, at the clip's values:
  ///                      what solve() gets for this frame
  /// @param[out] joints, surface  as solve()
  /// The default (engines without a baking pipeline) solves `targets` from scratch (non-interactive).
  virtual EngineStats solve_clip_frame(const AnimationClip& clip, int frame, const HandleTargets& handles,
                                       const HandleTargets& targets, Points& joints, Points& surface) {
    set_interactive(false);
    return solve(targets, joints, surface);
  }
};

/// The stand-in engine: handles sit at their targets, every other joint at rest, the surface at rest.
class FollowHandlesEngine final : public PoseEngine {
 public:
  const char* name() const override { return "follow handles (no surface deformation)"; }
  void rebuild(const Mesh& mesh, const Skeleton* skeleton, const ProgressCallback& progress = {}) override;
  EngineStats solve(const HandleTargets& targets, Points& joints, Points& surface) override;

 private:
  Points rest_joints_;   // #J by 3
  Points rest_surface_;  // #V by 3
  bool surface_dirty_ = true;
};

/// Creates the engine a new document uses: a RigPoseEngine without a rig (rig_pose_engine.h); the editor
/// builds the rig in the background and installs it.
std::unique_ptr<PoseEngine> make_default_pose_engine();

}  // namespace zoo::ui
