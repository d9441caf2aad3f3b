#pragma once
// The real pose engine: zoo::Rig (core/include/zoo/rig.h) behind the editor's PoseEngine seam.
//
//   handle targets (joint → position) ──► Rig::set_handles (joint centre vertices of the pseudo mesh, only
//   when the handle set changed: a refactorisation) ──► Rig::pose (ARAP on the pseudo mesh, per-bone fit,
//   skinning) ──► posed joints and surface.
//
// Building a rig (bone-heat weights) takes seconds on a big mesh, so by default rebuild() does NOT build
// one: the editor builds it off the GUI thread (RigBuilder, rig_builder.h) and installs the finished rig
// with Document::set_pose_engine(std::make_unique<RigPoseEngine>(rig)). rebuild() keeps an installed rig
// when it was built for exactly the document's mesh and skeleton and drops it otherwise; without a rig the
// engine behaves like FollowHandlesEngine (handles at their targets, the surface at rest).
//
// Warm start: during a drag (set_interactive(true)) each solve starts from the previous pose, the fast
// path. Otherwise (undo, redo, adding a handle) the solve starts from the rest pose with more iterations,
// so the same targets always give the same pose, whatever came before.
//
// Surface refinement (View ▸ Refine Surface, set_surface_refinement(N)): the skinned surface is refined by
// whole-surface ARAP (Rig::set_refine_iterations, surface_refine.h). A non-interactive solve and a clip frame
// get N iterations; a drag frame as many warm-started ones as fit in kFrameBudgetMs (measured on the frames
// before, at least 1, at most N); settle_surface() gives the converged N-iteration surface when the drag stops.
#include <chrono>
#include <memory>
#include <vector>

#include "zoo/rig.h"
#include "zoo/ui/pose_engine.h"

namespace zoo::ui {

class RigPoseEngine final : public PoseEngine {
 public:
  /// @param[in] rig               a finished rig to use, or nullptr (follow-handles until one is installed)
  /// @param[in] build_in_rebuild  true: rebuild() builds a missing rig synchronously (tests, command line);
  ///                              false (the editor): the caller builds it in the background
  explicit RigPoseEngine(std::shared_ptr<Rig> rig = nullptr, bool build_in_rebuild = false, RigOptions options = {});

  const char* name() const override;
  void rebuild(const Mesh& mesh, const Skeleton* skeleton, const ProgressCallback& progress = {}) override;
  EngineStats solve(const HandleTargets& targets, Points& joints, Points& surface) override;
  void set_interactive(bool interactive) override { interactive_ = interactive; }
  void set_surface_refinement(int iterations) override { refine_iterations_ = iterations > 0 ? iterations : 0; }
  bool settle_surface(Points& surface) override;
  /// The refinement iterations the next drag frame gets (1..N; 0 when refinement is off).
  int drag_refine_iterations() const;
  /// A drag frame's time budget (30 frames per second) that the drag's refinement iterations are fitted to.
  static constexpr double kFrameBudgetMs = 33.0;
  /// Rig::set_rotation_handles when the set of joints changed (joints without a child bone are left out),
  /// and the rotations the next pose uses.
  void set_rotations(const RotationTargets& rotations) override { rotation_targets_ = rotations; }
  std::optional<Eigen::Quaterniond> bone_rotation(int joint) const override;
  std::vector<Points> bake_joint_positions(const AnimationClip& clip, const HandleTargets& handles) override;
  /// zoo::bake(rig, clip, frame, frame) on the installed rig (its handle set: the `handles`' joints, held
  /// at their targets, then every other tracked joint in track order, as rig_from_project + bake), so the frame is
  /// bit-for-bit the one the CLI and the exporters bake; without a rig, the default (a cold solve of `targets`). The
  /// clip's tracks naming joints this skeleton lacks, and pseudo-vertex tracks outside the pseudo mesh, are left out.
  EngineStats solve_clip_frame(const AnimationClip& clip, int frame, const HandleTargets& handles,
                               const HandleTargets& targets, Points& joints, Points& surface) override;

  bool has_rig() const { return rig_ != nullptr; }
  /// The rig in use, or nullptr.
  const Rig* rig() const { return rig_.get(); }
  std::shared_ptr<Rig> shared_rig() const { return rig_; }
  /// Timings of the last Rig::pose (zeros without a rig).
  const zoo::PoseStats& last_rig_stats() const { return rig_stats_; }
  /// ARAP iterations of a cold (non-interactive) solve: options().iterations times this factor.
  static constexpr int kColdIterationFactor = 4;

 private:
  std::shared_ptr<Rig> rig_;
  bool build_in_rebuild_ = false;
  RigOptions options_;
  bool interactive_ = false;
  FollowHandlesEngine no_rig_;      // what posing does until the rig is there
  std::vector<int> handle_joints_;  // joints of rig_->handles(), same order
  Points targets_;                  // #handles by 3, reused between frames
  zoo::PoseStats rig_stats_;
  int refine_iterations_ = 0;           // N of set_surface_refinement (0: off)
  double refine_ms_per_iteration_ = 0;  // measured on the last refined frame (skinning and normals included)
  double pose_ms_ = 0;                  // the last interactive frame's time before its surface
  bool measure_refine_ = false;         // the coming surface is a drag frame's: its time updates the estimate
  /// Sets the rig's refinement count for the coming surface: N, or drag_refine_iterations() while interactive.
  void choose_refine_iterations(bool interactive);
  /// Copies the rig's posed joints and surface out (sizes permitting) and stamps the solve time.
  EngineStats finish(std::chrono::steady_clock::time_point t0, EngineStats st, Points& joints, Points& surface);

  /// Makes the rig's handles the joints of `targets` (only when they changed) and fills targets_.
  void sync_handles(const HandleTargets& targets);
  /// Makes the rig's rotation handles the joints of rotation_targets_ (only when they changed) and fills
  /// rotations_ in the rig's order.
  void sync_rotations();
  /// The clip's tracks that this rig can place (a renamed or deleted joint's track stays in the clip, unused).
  AnimationClip usable_tracks(const AnimationClip& clip) const;

  RotationTargets rotation_targets_;
  std::vector<Eigen::Quaterniond> rotations_;  // rig_->rotation_handles() order
};

}  // namespace zoo::ui
