#pragma once
// What the editor's background jobs share (RigBuilder, ExportRunner): a worker QThread runs a core call whose
// ProgressCallback is throttled to whole percents and cancellable, and its reports travel to the GUI thread
// as queued calls that are dropped once the job is no longer the receiver's current one.
#include <QMetaObject>
#include <QPointer>
#include <QString>
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <string_view>
#include <utility>

#include "zoo/progress.h"

namespace zoo::ui {

/// Returns `deliver(fn)`: queues `fn(receiver)` on the receiver's (GUI) thread; dropped if the receiver is
/// gone or `job` is no longer its current job (the member `current` of the receiver holds that).
template <class R, class Job>
auto queued_delivery(QPointer<R> self, std::shared_ptr<Job> job, std::shared_ptr<Job> R::*current) {
  return [self, job, current](auto fn) {
    if (!self) return;
    QMetaObject::invokeMethod(
        self.data(),
        [self, job, current, fn = std::move(fn)]() mutable {
          if (!self || (*self).*current != job) return;
          fn(*self);
        },
        Qt::QueuedConnection);
  };
}

/// A worker thread's ProgressCallback: false (cancel) once `cancelled(fraction)` is true; otherwise
/// `report(fraction, stage)` (on the worker thread) each time the whole percent changes.
inline ProgressCallback throttled_progress(std::function<bool(double)> cancelled,
                                           std::function<void(double, const QString&)> report) {
  return [cancelled = std::move(cancelled), report = std::move(report), last = -1](double f,
                                                                                   std::string_view stage) mutable {
    if (cancelled(f)) return false;
    const int percent = std::isfinite(f) ? static_cast<int>(std::clamp(f, 0.0, 1.0) * 100.0) : 0;
    if (percent != last) {
      last = percent;
      report(percent / 100.0, QString::fromUtf8(stage.data(), static_cast<qsizetype>(stage.size())));
    }
    return true;
  };
}

}  // namespace zoo::ui
