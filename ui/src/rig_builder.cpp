#include "zoo/ui/rig_builder.h"

#include <QPointer>
#include <QThread>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>

#include "zoo/error.h"
#include "zoo/ui/worker.h"

namespace zoo::ui {

// ---- skeleton edit mode / pseudo-mesh editing ----
Rig build_rig_for_project(const Project& project, const Mesh& mesh, const ProgressCallback& progress) {
  const RigOptions options = rig_options_from_project(project);
  PseudoMesh pseudo = pseudo_mesh_from_project(project);
  SkinWeights weights;
  if (project.weights && stale_weights_reason(project, mesh).empty())
    weights = project.weights->weights;
  else
    weights = compute_bone_heat_weights(mesh, project.skeleton, options.weights, progress);
  return Rig::assemble(mesh, project.skeleton, std::move(pseudo), std::move(weights), options);
}

struct RigBuilder::Job {
  std::atomic<bool> cancel{false};
  int generation = 0;
};

RigBuilder::RigBuilder(QObject* parent) : QObject(parent) { qRegisterMetaType<std::shared_ptr<zoo::Rig>>(); }

RigBuilder::~RigBuilder() {
  if (job_) job_->cancel = true;
  wait_for_workers();
}

void RigBuilder::wait_for_workers() {
  for (QThread* t : threads_) {
    t->wait();
    delete t;
  }
  threads_.clear();
}

void RigBuilder::cancel() {
  if (job_) job_->cancel = true;
}

void RigBuilder::start(const Mesh& mesh, const Skeleton& skeleton, const RigOptions& options) {
  start_job([mesh, skeleton, options](const ProgressCallback& cb) mutable {
    return Rig::build(std::move(mesh), std::move(skeleton), options, cb);
  });
}

void RigBuilder::start_job(std::function<Rig(const ProgressCallback&)> make_rig) {
  if (job_) job_->cancel = true;  // the previous build stops at its next progress check
  // Reap workers that already ended.
  for (auto it = threads_.begin(); it != threads_.end();) {
    if ((*it)->isFinished()) {
      delete *it;
      it = threads_.erase(it);
    } else {
      ++it;
    }
  }
  auto job = std::make_shared<Job>();
  job->generation = ++generation_;
  job_ = job;
  running_ = true;

  // Reports run on the GUI thread, and only the newest job's.
  auto deliver = queued_delivery(QPointer<RigBuilder>(this), job, &RigBuilder::job_);

  QThread* t = QThread::create([make_rig = std::move(make_rig), job, deliver]() mutable {
    const auto t0 = std::chrono::steady_clock::now();
    const ProgressCallback cb = throttled_progress([job](double) { return job->cancel.load(); },
                                                   [&deliver](double f, const QString& stage) {
                                                     deliver([f, stage](RigBuilder& b) { Q_EMIT b.progress(f, stage); });
                                                   });
    try {
      auto rig = std::make_shared<Rig>(make_rig(cb));
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (job->cancel) throw Cancelled();
      // cancel() runs on the GUI thread, as this delivery does: a build cancelled after it ended (its
      // result already queued) still reports cancelled, never a rig the caller no longer wants.
      deliver([rig, seconds, job](RigBuilder& b) {
        b.running_ = false;
        if (job->cancel)
          Q_EMIT b.cancelled();
        else
          Q_EMIT b.finished(rig, seconds);
      });
    } catch (const Cancelled&) {
      deliver([](RigBuilder& b) {
        b.running_ = false;
        Q_EMIT b.cancelled();
      });
    } catch (const std::exception& e) {
      deliver([msg = QString::fromStdString(e.what())](RigBuilder& b) {
        b.running_ = false;
        Q_EMIT b.failed(msg);
      });
    }
  });
  t->setObjectName(QStringLiteral("zoo rig builder"));
  threads_.push_back(t);
  t->start(QThread::LowPriority);
}

}  // namespace zoo::ui
