#include "zoo/ui/skeleton_controller.h"

#include <QAction>
#include <QProgressDialog>

#include "zoo/auto_skeleton.h"
#include "zoo/ui/background_job.h"
#include "zoo/ui/document.h"
#include "zoo/ui/status_details.h"
#include "zoo/ui/viewport.h"

Q_DECLARE_METATYPE(zoo::AutoSkeletonResult)

namespace zoo::ui {

SkeletonController::SkeletonController(Document* doc, Viewport* view, QWidget* window, QAction* auto_action)
    : QObject(window),
      doc_(doc),
      view_(view),
      window_(window),
      auto_action_(auto_action),
      job_(new BackgroundJob(QStringLiteral("zoo auto skeleton"), this)) {
  connect(auto_action_, &QAction::triggered, this, [this] { start_auto_skeleton(); });
  connect(job_, &BackgroundJob::progress, this, [this](double f, const QString& stage) {
    if (!progress_) return;
    progress_->setValue(static_cast<int>(f * 100));
    if (!stage.isEmpty()) progress_->setLabelText(tr("Automatic skeleton: %1…").arg(stage));
  });
  connect(job_, &BackgroundJob::finished, this, [this](const QVariant& v, double seconds) {
    on_ended();
    if (doc_->mesh_generation() != mesh_generation_) return;  // the mesh changed meanwhile
    const AutoSkeletonResult r = v.value<AutoSkeletonResult>();
    doc_->replace_skeleton(r.skeleton, tr("Automatic skeleton (%1)").arg(QString::fromLatin1(body_plan_name(r.kind))));
    // One short line (the status bar has room for no more); the method's full report in its tooltip.
    const int joints = r.skeleton.joint_count();
    QString text = r.kind == BodyPlanKind::Template
                       ? tr("No body plan found: a template fitted (%1 joints)").arg(joints)
                       : tr("Auto skeleton: %1, %2 joints")
                             .arg(r.kind == BodyPlanKind::Upright ? tr("sitting quadruped") : tr("quadruped"))
                             .arg(joints);
    QString details = tr("Automatic skeleton in %1 s").arg(seconds, 0, 'f', 1) + QLatin1Char('\n') +
                      details_lines(QString::fromStdString(r.message));
    if (r.suggested_up) text += tr(", up %1 suggested").arg(QString::fromStdString(axis_name(*r.suggested_up)));
    if (doc_->rest_caster()) {
      const SkeletonFit& fit = doc_->skeleton_fit();
      if (!fit.ok()) {
        text += tr(", %1 outside").arg(fit.joints_outside.size() + fit.bones_outside.size());
        details +=
            QLatin1Char('\n') +
            tr("Skeleton check: %1 (red in edit mode, Tab)").arg(QString::fromStdString(fit.summary(doc_->skeleton())));
      }
    }
    text += tr(" — hover for more");
    Q_EMIT statusText(text, 15000);
    set_status_details(window_, details);
  });
  connect(job_, &BackgroundJob::failed, this, [this](const QString& text) {
    on_ended();
    Q_EMIT statusText(tr("No automatic skeleton — try Skeleton ▸ New from Template; hover for why"), 15000);
    set_status_details(window_, details_lines(text));
  });
  connect(job_, &BackgroundJob::cancelled, this, [this] {
    on_ended();
    Q_EMIT statusText(tr("Automatic skeleton cancelled; the skeleton is unchanged"), 8000);
  });
  // After every skeleton change (not during a drag): what lies outside the mesh.
  connect(doc_, &Document::changed, this, [this](const DocumentChange& c) {
    if (c.has(DocumentChange::Skeleton) && !doc_->skeleton_drag_active()) view_->report_skeleton_fit(false);
  });
  connect(doc_, &Document::skeletonDragFinished, this, [this] { view_->report_skeleton_fit(false); });
}

bool SkeletonController::start_auto_skeleton() {
  if (!doc_->has_mesh()) {
    Q_EMIT statusText(tr("Open a mesh first: the automatic skeleton is built from its shape"), 8000);
    return false;
  }
  if (job_->running()) return false;
  AutoSkeletonOptions o;
  o.up = doc_->up_direction();
  mesh_generation_ = doc_->mesh_generation();
  job_->start([mesh = doc_->mesh(), o](const ProgressCallback& cb) {
    try {
      return QVariant::fromValue(auto_skeleton(mesh, o, cb));
    } catch (const NoBodyPlan&) {
      // Nothing limb-like was found: the user asked for a skeleton to correct, so fit the quadruped template
      // (the result's message says that no body plan was found and which template was fitted).
      AutoSkeletonOptions q = o;
      q.fallback = SkeletonTemplate::Quadruped;
      return QVariant::fromValue(auto_skeleton(mesh, q, cb));
    }
  });
  auto_action_->setEnabled(false);
  progress_ = new QProgressDialog(tr("Automatic skeleton…"), tr("Cancel"), 0, 100, window_);
  progress_->setObjectName(QStringLiteral("autoSkeletonProgress"));
  progress_->setWindowTitle(tr("Automatic Skeleton"));
  progress_->setWindowModality(Qt::NonModal);
  progress_->setAutoClose(false);
  progress_->setAutoReset(false);
  progress_->setMinimumDuration(300);
  progress_->setValue(0);
  connect(progress_, &QProgressDialog::canceled, job_, &BackgroundJob::cancel);
  Q_EMIT statusText(tr("Building an automatic skeleton in the background…"), 0);
  return true;
}

void SkeletonController::on_ended() {
  auto_action_->setEnabled(true);
  if (progress_) {
    disconnect(progress_, nullptr, job_, nullptr);
    progress_->hide();
    progress_->setObjectName(QString());
    progress_->deleteLater();
    progress_ = nullptr;
  }
}

}  // namespace zoo::ui
