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
#include "zoo/ui/background_job.h"

namespace zoo::ui {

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
  bool running() const;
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
  BackgroundJob* job_;  // the shared worker machinery (background_job.h)
};

}  // namespace zoo::ui
