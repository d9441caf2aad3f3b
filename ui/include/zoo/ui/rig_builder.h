#pragma once
// Builds a zoo::Rig (pseudo mesh, bone-heat weights: seconds on a big mesh) off the GUI thread.
//
// start() copies the mesh and the skeleton and runs Rig::build on a worker thread; progress() arrives on
// the GUI thread (throttled to whole percents), then exactly one of finished() / failed() / cancelled().
// cancel() makes the build's ProgressCallback return false, so the core throws zoo::Cancelled at its next
// check. A start() while a build runs cancels that one; only the newest build ever reports. The destructor
// cancels and waits, so nothing outlives the builder.
#include <QObject>
#include <QString>
#include <functional>
#include <memory>
#include <vector>

#include "zoo/project.h"
#include "zoo/rig.h"

class QThread;

namespace zoo::ui {

// ---- skeleton edit mode / pseudo-mesh editing ----
/// The rig of `project` (Document::rig_project(): settings, skeleton, pseudo edits) for `mesh`, without
/// reading any file: pseudo mesh from the project's δ, per-bone δ and hand edits (pseudo_mesh_from_project),
/// options from rig_options_from_project, and the project's cached weights if they are still valid for
/// `mesh`, else bone heat (progress reported, cancellable). Throws InvalidInput / Cancelled. (A pseudo-mesh
/// edit keeps the rig and its weights: Rig::set_pseudo_mesh.)
Rig build_rig_for_project(const Project& project, const Mesh& mesh, const ProgressCallback& progress = {});

class RigBuilder : public QObject {
  Q_OBJECT

 public:
  explicit RigBuilder(QObject* parent = nullptr);
  ~RigBuilder() override;

  /// Starts building the rig of `mesh` and `skeleton` (both copied) with `options`.
  void start(const Mesh& mesh, const Skeleton& skeleton, const RigOptions& options = {});
  /// Same, for any way of making a rig (e.g. zoo::rig_from_project): `make_rig` runs on the worker thread
  /// with the cancelling progress callback and must only use what it owns (captured copies).
  void start_job(std::function<Rig(const ProgressCallback&)> make_rig);
  /// Asks the running build to stop (cancelled() follows); no-op when idle.
  void cancel();
  /// True from start() until the newest build reported.
  bool running() const { return running_; }
  /// Blocks until every worker thread ended (tests; the destructor). Reports queued on the GUI thread are
  /// delivered by the event loop afterwards.
  void wait_for_workers();

 Q_SIGNALS:
  /// `fraction` in [0, 1]; `stage` from the core ("bone heat", ...).
  void progress(double fraction, const QString& stage);
  /// The finished rig and how long the build took.
  void finished(std::shared_ptr<zoo::Rig> rig, double seconds);
  /// The core refused the input (message names the problem) or ran out of memory.
  void failed(const QString& message);
  void cancelled();

 private:
  struct Job;
  std::shared_ptr<Job> job_;  // newest build
  std::vector<QThread*> threads_;
  bool running_ = false;
  int generation_ = 0;
};

}  // namespace zoo::ui
