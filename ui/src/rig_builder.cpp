#include "zoo/ui/rig_builder.h"

namespace zoo::ui {

RigBuilder::RigBuilder(QObject* parent)
    : QObject(parent), job_(new BackgroundJob(QStringLiteral("zoo rig builder"), this)) {
  qRegisterMetaType<std::shared_ptr<zoo::Rig>>();
  connect(job_, &BackgroundJob::progress, this, &RigBuilder::progress);
  connect(job_, &BackgroundJob::failed, this, &RigBuilder::failed);
  connect(job_, &BackgroundJob::cancelled, this, &RigBuilder::cancelled);
  connect(job_, &BackgroundJob::finished, this,
          [this](const QVariant& rig, double seconds) { Q_EMIT finished(rig.value<std::shared_ptr<Rig>>(), seconds); });
}

RigBuilder::~RigBuilder() {
  job_->cancel();
  job_->wait_for_workers();
}

bool RigBuilder::running() const { return job_->running(); }
void RigBuilder::wait_for_workers() { job_->wait_for_workers(); }
void RigBuilder::cancel() { job_->cancel(); }

void RigBuilder::start(const Mesh& mesh, const Skeleton& skeleton, const RigOptions& options) {
  start_job([mesh, skeleton, options](const ProgressCallback& cb) mutable {
    return Rig::build(std::move(mesh), std::move(skeleton), options, cb);
  });
}

void RigBuilder::start_job(std::function<Rig(const ProgressCallback&)> make_rig) {
  job_->start([make_rig = std::move(make_rig)](const ProgressCallback& cb) {
    return QVariant::fromValue(std::make_shared<Rig>(make_rig(cb)));
  });
}

}  // namespace zoo::ui
