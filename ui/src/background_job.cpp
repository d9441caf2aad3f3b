#include "zoo/ui/background_job.h"

#include <QPointer>
#include <QThread>
#include <atomic>
#include <chrono>
#include <new>

#include "zoo/error.h"
#include "zoo/ui/worker.h"

namespace zoo::ui {

struct BackgroundJob::Job {
  std::atomic<bool> cancel{false};
};

BackgroundJob::BackgroundJob(QString thread_name, QObject* parent)
    : QObject(parent), thread_name_(std::move(thread_name)) {}

BackgroundJob::~BackgroundJob() {
  if (job_) job_->cancel = true;
  wait_for_workers();
}

void BackgroundJob::wait_for_workers() {
  for (QThread* t : threads_) {
    t->wait();
    delete t;
  }
  threads_.clear();
}

void BackgroundJob::cancel() {
  if (job_) job_->cancel = true;
}

void BackgroundJob::start(std::function<QVariant(const ProgressCallback&)> work) {
  if (job_) job_->cancel = true;                             // the previous job stops at its next progress check
  for (auto it = threads_.begin(); it != threads_.end();) {  // reap workers that already ended
    if ((*it)->isFinished()) {
      delete *it;
      it = threads_.erase(it);
    } else {
      ++it;
    }
  }
  auto job = std::make_shared<Job>();
  job_ = job;
  running_ = true;
  // Reports run on the GUI thread, and only the newest job's.
  auto deliver = queued_delivery(QPointer<BackgroundJob>(this), job, &BackgroundJob::job_);
  QThread* t = QThread::create([work = std::move(work), job, deliver, late = late_cancel_delivers_]() mutable {
    const auto t0 = std::chrono::steady_clock::now();
    const ProgressCallback cb =
        throttled_progress([job](double) { return job->cancel.load(); },
                           [&deliver](double f, const QString& stage) {
                             deliver([f, stage](BackgroundJob& b) { Q_EMIT b.progress(f, stage); });
                           });
    try {
      QVariant result = work(cb);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (job->cancel && !late) throw Cancelled();
      // cancel() runs on the GUI thread, as this delivery does: a job cancelled after it ended (its result
      // already queued) still reports cancelled, never a result the caller no longer wants (unless `late`).
      deliver([result = std::move(result), seconds, job, late](BackgroundJob& b) {
        b.running_ = false;
        if (job->cancel && !late)
          Q_EMIT b.cancelled();
        else
          Q_EMIT b.finished(result, seconds);
      });
    } catch (const Cancelled&) {
      deliver([](BackgroundJob& b) {
        b.running_ = false;
        Q_EMIT b.cancelled();
      });
    } catch (const std::bad_alloc&) {
      deliver([](BackgroundJob& b) {
        b.running_ = false;
        Q_EMIT b.failed(tr("out of memory"));
      });
    } catch (const std::exception& e) {
      deliver([msg = QString::fromStdString(e.what())](BackgroundJob& b) {
        b.running_ = false;
        Q_EMIT b.failed(msg);
      });
    }
  });
  t->setObjectName(thread_name_);
  threads_.push_back(t);
  t->start(QThread::LowPriority);
}

}  // namespace zoo::ui
