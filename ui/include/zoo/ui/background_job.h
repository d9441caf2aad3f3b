#pragma once
// One background job of the editor at a time, off the GUI thread: the shared machinery of RigBuilder (the rig
// after a skeleton change) and the automatic skeleton (Skeleton ▸ Automatic).
//
// start() runs `work` on a worker thread with a ProgressCallback that is throttled to whole percents and
// returns false once cancel() was called (the core then throws zoo::Cancelled at its next check). progress()
// arrives on the GUI thread, then exactly one of finished() / failed() / cancelled(). A start() while a job
// runs cancels that one; only the newest job ever reports. The destructor cancels and waits.
#include <QObject>
#include <QString>
#include <QVariant>
#include <functional>
#include <memory>
#include <vector>

#include "zoo/progress.h"

class QThread;

namespace zoo::ui {

class BackgroundJob : public QObject {
  Q_OBJECT

 public:
  explicit BackgroundJob(QString thread_name, QObject* parent = nullptr);
  ~BackgroundJob() override;

  /// Runs `work` on a worker thread; it must only use what it owns (captured copies). Its result travels to
  /// finished() as a QVariant.
  void start(std::function<QVariant(const ProgressCallback&)> work);
  /// Asks the running job to stop (cancelled() follows); no-op when idle.
  void cancel();
  /// True from start() until the newest job reported.
  bool running() const { return running_; }
  /// What a cancel() that comes after `work` returned means: false (default) cancelled() — the result is no
  /// longer wanted; true finished() — the work is done and cannot be taken back (an export whose files were
  /// renamed into place).
  void set_late_cancel_delivers(bool on) { late_cancel_delivers_ = on; }
  /// Blocks until every worker thread ended (tests; the destructor).
  void wait_for_workers();

 Q_SIGNALS:
  void progress(double fraction, const QString& stage);
  void finished(const QVariant& result, double seconds);
  /// The core refused the input (the message names the problem) or ran out of memory.
  void failed(const QString& message);
  void cancelled();

 private:
  struct Job;
  std::shared_ptr<Job> job_;
  std::vector<QThread*> threads_;
  QString thread_name_;
  bool running_ = false;
  bool late_cancel_delivers_ = false;
};

}  // namespace zoo::ui
