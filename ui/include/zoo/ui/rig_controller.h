#pragma once
// The editor's one rig controller: it owns the zoo::Rig (core/include/zoo/rig.h) of the document's rest state,
// builds it in the background, poses frames with it and hands out the posed joints and surface. The document
// owns one (Document::rig_controller()) and is the only caller of its posing functions.
//
//   rest state (Document: new mesh / skeleton) ──► reset(): keeps the installed rig only if it fits
//   build(job) ──► RigBuilder (a worker thread) ──► install(): the finished rig, if it still fits ──► rigChanged
//   handle targets (joint → position) ──► Rig::set_handles (joint centre vertices of the pseudo mesh, only
//   when the handle set changed: a refactorisation) ──► Rig::pose (ARAP on the pseudo mesh, per-bone fit,
//   skinning) ──► posed joints and surface.
//
// Without a rig (none built yet, a build failed or was cancelled, no skeleton) posing places the handle joints
// at their targets and leaves every other joint and the surface at rest, so the drag pipeline (pick → drag →
// command → solve → upload → draw → undo) runs end to end from the start.
//
// One fit check: a rig fits when it was built for exactly the document's rest mesh and skeleton
// (zoo::rig_fits). reset() drops a rig that does not fit and install() refuses one, so rig() is always either
// nullptr or a rig of the current rest state. generation() counts every change of the rig or of what it was
// built for: caches of rig data key on it, never on the rig's address (a new rig can be allocated where a freed
// one was).
//
// Warm start: during a drag (set_interactive(true)) each solve starts from the previous pose, the fast path.
// Otherwise (undo, redo, adding a handle) the solve starts from the rest pose with more iterations, so the same
// targets always give the same pose, whatever came before.
//
// Surface refinement (View ▸ Refine Surface, set_surface_refinement(N)): the skinned surface is refined by
// whole-surface ARAP (Rig::set_refine_iterations, surface_refine.h). A non-interactive solve and a clip frame
// get N iterations; a drag frame as many warm-started ones as fit in kFrameBudgetMs (measured on the frames
// before, at least 1, at most N); settle_surface() gives the converged N-iteration surface when the drag stops.
#include <QObject>
#include <QString>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "zoo/animation.h"
#include "zoo/rig.h"
#include "zoo/ui/pose_targets.h"

namespace zoo::ui {

class RigBuilder;

class RigController : public QObject {
  Q_OBJECT

 public:
  explicit RigController(QObject* parent = nullptr);
  ~RigController() override;

  // ---- the rig -------------------------------------------------------------------------------------------
  /// Short name for the About box: what poses the document, and whether the rig is there yet.
  QString name() const;
  bool has_rig() const { return rig_ != nullptr; }
  /// The rig in use (always one of the current rest state), or nullptr.
  const Rig* rig() const { return rig_.get(); }
  /// The same rig for the few writers of its data (weight edits, the pseudo-mesh panel), or nullptr.
  Rig* writable_rig() const { return rig_.get(); }
  /// The rig, shared (a copy of the pointer: the rig stays alive while the caller holds it).
  std::shared_ptr<Rig> shared_rig() const { return rig_; }
  /// Counts every change of the rig or of the rest state it is for (reset, install, set_pseudo_mesh).
  std::uint64_t generation() const { return generation_; }
  /// True when `rig` was built for exactly the current rest mesh and skeleton.
  bool fits(const Rig& rig) const;

  /// The rest state changed (a new mesh, a new or edited skeleton; `skeleton` may be nullptr): the installed
  /// rig stays only if it fits, the pose goes back to rest, and with synchronous builds a missing rig is built
  /// at once. No signal: the document that calls this poses and announces the change itself.
  void reset(const Mesh& mesh, const Skeleton* skeleton, const ProgressCallback& progress = {});
  /// Installs a finished rig if it fits the rest state (true; rigChanged follows), else leaves all as it is.
  bool install(std::shared_ptr<Rig> rig);
  /// Gives the installed rig a new pseudo mesh (its weights and skinner stay; the ARAP factor follows at the
  /// next pose); rigChanged follows. No-op without a rig.
  void set_pseudo_mesh(PseudoMesh pseudo, const PseudoMeshOptions& options);

  // ---- building ------------------------------------------------------------------------------------------
  /// Starts building a rig off the GUI thread: `make_rig` runs on a worker with the cancelling progress
  /// callback and must use only what it owns (captured copies). A newer build cancels an older one. The result
  /// is installed when it still fits (buildFinished), else dropped (buildDiscarded).
  void build(std::function<Rig(const ProgressCallback&)> make_rig);
  /// Asks a running build to stop (buildCancelled follows); no-op when idle.
  void cancel_build();
  bool building() const;
  /// The worker machinery (tests wait on its signals; the controller reacts to them first).
  RigBuilder* builder() const { return builder_; }
  /// Tests and the command line: reset() (and this call) build a missing rig synchronously with `options`.
  void set_synchronous_builds(bool on, RigOptions options = {});

  // ---- posing --------------------------------------------------------------------------------------------
  /// True while a drag runs (the document sets it before each solve): warm start from the previous pose.
  void set_interactive(bool interactive) { interactive_ = interactive; }
  /// Surface refinement: `iterations` > 0 refines the skinned surface by whole-surface ARAP; 0: off.
  void set_surface_refinement(int iterations) { refine_iterations_ = iterations > 0 ? iterations : 0; }
  /// The end of a drag: the current pose's surface refined by the full iteration count, without solving the
  /// pose again. False (surface untouched) when there is nothing to do (refinement off, no rig).
  bool settle_surface(Points& surface);
  /// The refinement iterations the next drag frame gets (1..N; 0 when refinement is off).
  int drag_refine_iterations() const;
  /// A drag frame's time budget (30 frames per second) that the drag's refinement iterations are fitted to.
  static constexpr double kFrameBudgetMs = 33.0;
  /// ARAP iterations of a cold (non-interactive) solve: the rig's iterations times this factor.
  static constexpr int kColdIterationFactor = 4;

  /// The rotation handles of the next solve() / solve_clip_frame(): joints whose subtree is turned about the
  /// joint (Rig::set_rotation_handles when the set changed; joints without a child bone are left out).
  void set_rotations(const RotationTargets& rotations) { rotation_targets_ = rotations; }
  /// The current posed rotation (rest → posed) of the bones starting at `joint` (its first child bone), where
  /// a rotate drag starts from; nullopt without a rig or when the joint has no child bone.
  std::optional<Eigen::Quaterniond> bone_rotation(int joint) const;

  /// Once per frame of a drag; allocates nothing when the sizes did not change.
  /// @param[in]  targets  handle joint → target position; every key is a valid joint index
  /// @param[out] joints   #J by 3 posed joint positions (already sized #J by 3 by the caller)
  /// @param[out] surface  #V by 3 posed surface (already sized #V by 3 by the caller); left untouched and
  ///                      surface_changed = false when nothing deformed it (no rig)
  SolveStats solve(const HandleTargets& targets, Points& joints, Points& surface);
  /// Poses frame `frame` of `clip` exactly as zoo::bake() does (the same pose as `zooworld-cli pose --frame`
  /// and every exporter): zoo::bake(rig, clip, frame, frame) with the rig's handle set the `handles`' joints,
  /// held at their targets, then every other tracked joint in track order (as rig_from_project + bake). The
  /// clip's tracks naming joints this skeleton lacks, and pseudo-vertex tracks outside the pseudo mesh, are left
  /// out. Called when the timeline's playhead comes to rest, never during a drag. Without a rig: a cold solve of
  /// `targets` (the handles plus the tracked joints at the clip's values).
  SolveStats solve_clip_frame(const AnimationClip& clip, int frame, const HandleTargets& handles,
                              const HandleTargets& targets, Points& joints, Points& surface);
  /// The posed joints (#J by 3) of every frame first_frame..last_frame of `clip`, as bake() poses them (the
  /// onion skin's ghosts), with `handles` held as in solve_clip_frame; the rig's pose is put back afterwards.
  /// Empty without a rig.
  std::vector<Points> bake_joint_positions(const AnimationClip& clip, const HandleTargets& handles);
  /// Timings of the last Rig::pose (zeros without a rig).
  const zoo::PoseStats& last_rig_stats() const { return rig_stats_; }

 Q_SIGNALS:
  /// A rig was installed or its pseudo mesh replaced: the document poses again.
  void rigChanged();
  /// build() started a background build (the status bar shows its progress and a Cancel button).
  void buildStarted();
  void buildProgress(double fraction, const QString& stage);
  /// A background build finished and its rig is installed (after rigChanged).
  void buildFinished(double seconds);
  /// A background build refused its input (the message names the problem) or ran out of memory.
  void buildFailed(const QString& message);
  void buildCancelled();
  /// A background build finished with a rig that no longer fits (a newer edit starts a newer build anyway).
  void buildDiscarded();

 private:
  /// Makes the rig's handles the joints of `targets` (only when they changed) and fills targets_.
  void sync_handles(const HandleTargets& targets);
  /// Makes the rig's rotation handles the joints of rotation_targets_ (only when they changed) and fills
  /// rotations_ in the rig's order.
  void sync_rotations();
  /// The clip's tracks that this rig can place (a renamed or deleted joint's track stays in the clip, unused).
  AnimationClip usable_tracks(const AnimationClip& clip) const;
  /// Sets the rig's refinement count for the coming surface: N, or drag_refine_iterations() while interactive.
  void choose_refine_iterations(bool interactive);
  /// Copies the rig's posed joints and surface out (sizes permitting) and stamps the solve time.
  SolveStats finish(std::chrono::steady_clock::time_point t0, SolveStats st, Points& joints, Points& surface);
  /// Without a rig: the handle joints at their targets, the rest at rest (the surface once after a reset).
  SolveStats follow_handles(const HandleTargets& targets, Points& joints, Points& surface);
  /// With synchronous builds: builds the missing rig of the rest state now.
  void build_now(const ProgressCallback& progress = {});
  /// The next solve starts from the rest pose with a new handle set (after a reset or a new rig).
  void start_from_rest();

  RigBuilder* builder_;
  std::shared_ptr<Rig> rig_;
  std::uint64_t generation_ = 0;
  Mesh rest_mesh_;  // the rest state the rig must fit
  std::optional<Skeleton> rest_skeleton_;
  Points rest_joints_;                // #J by 3 (no skeleton: 0 rows)
  bool rest_surface_pending_ = true;  // follow_handles has not yet written the rest surface since the reset
  bool synchronous_ = false;
  RigOptions sync_options_;

  bool interactive_ = false;
  std::vector<int> handle_joints_;  // joints of rig_->handles(), same order
  Points targets_;                  // #handles by 3, reused between frames
  zoo::PoseStats rig_stats_;
  int refine_iterations_ = 0;           // N of set_surface_refinement (0: off)
  double refine_ms_per_iteration_ = 0;  // measured on the last refined frame (skinning and normals included)
  double pose_ms_ = 0;                  // the last interactive frame's time before its surface
  bool measure_refine_ = false;         // the coming surface is a drag frame's: its time updates the estimate
  RotationTargets rotation_targets_;
  std::vector<Eigen::Quaterniond> rotations_;  // rig_->rotation_handles() order
};

}  // namespace zoo::ui
