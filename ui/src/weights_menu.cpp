// WeightsController (weights_controller.h): the Weights menu, File ▸ Import / Export Weights, the panel's dock.
#include <QAction>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMainWindow>
#include <QProgressDialog>
#include <QStatusBar>
#include <cmath>
#include <memory>

#include "zoo/error.h"
#include "zoo/rig.h"
#include "zoo/skin_weights.h"
#include "zoo/weight_tools.h"
#include "zoo/ui/background_job.h"
#include "zoo/ui/document.h"
#include "zoo/ui/viewport.h"
#include "zoo/ui/weight_paint_panel.h"
#include "zoo/ui/weights_controller.h"

namespace zoo::ui {
namespace {

/// What the background job hands back.
struct RecomputeResult {
  std::shared_ptr<SkinWeights> weights;
  std::shared_ptr<WeightToolReport> report;
  std::shared_ptr<BoneHeatStats> stats;
};

}  // namespace
}  // namespace zoo::ui

Q_DECLARE_METATYPE(zoo::ui::RecomputeResult)

namespace zoo::ui {

WeightsController::WeightsController(Document* doc, Viewport* view, QMainWindow* window)
    : QObject(window),
      doc_(doc),
      view_(view),
      window_(window),
      job_(new BackgroundJob(QStringLiteral("zoo bone heat"), this)) {
  panel_ = new WeightPaintPanel(doc_, window_);
  dock_ = new QDockWidget(tr("Weight Paint"), window_);
  dock_->setObjectName(QStringLiteral("WeightPaintDock"));
  dock_->setWidget(panel_);
  window_->addDockWidget(Qt::RightDockWidgetArea, dock_);
  dock_->hide();  // shown with weight paint mode
  brush_label_ = new QLabel(window_);
  brush_label_->setObjectName(QStringLiteral("brushLabel"));
  brush_label_->setContentsMargins(6, 0, 6, 0);
  window_->statusBar()->addPermanentWidget(brush_label_);
  connect(view_, &Viewport::brushStatus, brush_label_, &QLabel::setText);

  auto on = [this](const char* id, auto slot) {
    if (QAction* a = window_->findChild<QAction*>(QLatin1String(id))) connect(a, &QAction::triggered, this, slot);
  };
  on("actionWeightNormalize", [this] { normalize_all(); });
  on("actionWeightLimit", [this] { limit_total(panel_->influences()); });
  on("actionWeightClean", [this] { clean(panel_->epsilon()); });
  on("actionWeightSmooth", [this] { smooth_selected(panel_->smooth_steps()); });
  on("actionWeightMirror", [this] { mirror_all(); });
  on("actionWeightRecompute", [this] { recompute_selected(); });
  on("actionImportWeights", [this] {
    const QString path = QFileDialog::getOpenFileName(window_, tr("Import Weights"), QString(),
                                                      tr("Pinocchio weights (*.out);;All files (*)"));
    if (!path.isEmpty()) import_attachment(path);
  });
  on("actionExportWeights", [this] {
    const QString path = QFileDialog::getSaveFileName(window_, tr("Export Weights"), QStringLiteral("attachment.out"),
                                                      tr("Pinocchio weights (*.out);;All files (*)"));
    if (!path.isEmpty()) export_attachment(path);
  });
  connect(doc_, &Document::weightPaintModeChanged, this, [this](bool on_) {
    if (on_) dock_->show();
    sync();
  });
  connect(doc_, &Document::weightLocksChanged, this, [this] { sync(); });
  connect(doc_, &Document::changed, this, [this](const DocumentChange& c) {
    // (Weights: a rig installed brings its weights too.)
    if (c.any(DocumentChange::Reset | DocumentChange::Skeleton | DocumentChange::Weights)) sync();
  });
  connect(doc_, &Document::selectionChanged, this, [this] { sync(); });

  connect(job_, &BackgroundJob::progress, this, [this](double f, const QString&) {
    if (progress_) progress_->setValue(static_cast<int>(f * 100));
  });
  connect(job_, &BackgroundJob::finished, this, [this](const QVariant& v, double seconds) {
    on_job_ended();
    // Only onto the weights it was computed from (an edit meanwhile would be overwritten).
    if (doc_->rig_generation() != job_rig_ || doc_->weights_generation() != job_weights_) {
      Q_EMIT statusText(tr("%1: the weights changed meanwhile; nothing applied (run it again)").arg(job_text_), 10000);
      return;
    }
    const RecomputeResult r = v.value<RecomputeResult>();
    if (doc_->apply_weight_tool(*r.weights, job_text_))
      Q_EMIT statusText(
          tr("%1 in %2 s: %3%4")
              .arg(job_text_)
              .arg(seconds, 0, 'f', 1)
              .arg(QString::fromStdString(r.report->message))
              .arg(r.stats->message.empty() ? QString()
                                            : QStringLiteral(" — ") + QString::fromStdString(r.stats->message)),
          15000);
  });
  connect(job_, &BackgroundJob::failed, this, [this](const QString& text) {
    on_job_ended();
    Q_EMIT statusText(tr("%1 failed: %2").arg(job_text_, text), 15000);
  });
  connect(job_, &BackgroundJob::cancelled, this, [this] {
    on_job_ended();
    Q_EMIT statusText(tr("%1 cancelled; the weights are unchanged").arg(job_text_), 8000);
  });
  sync();
}

QString WeightsController::bone_name(int bone) const {
  return QString::fromStdString(doc_->skeleton().joint(doc_->skeleton().bone(bone).child_joint).name);
}

void WeightsController::sync() {
  auto* paint = window_->findChild<QAction*>(QStringLiteral("actionWeightPaint"));
  if (paint) paint->setChecked(doc_->weight_paint_mode());
  auto* lock = window_->findChild<QAction*>(QStringLiteral("actionLockBone"));
  if (lock) {
    lock->setChecked(doc_->bone_locked(doc_->heat_bone()));
    lock->setEnabled(doc_->heat_bone() >= 0);
  }
  const bool rig = doc_->skin_weights() != nullptr;
  for (const char* id : {"actionWeightNormalize", "actionWeightLimit", "actionWeightClean", "actionWeightMirror",
                         "actionImportWeights", "actionExportWeights"})
    if (QAction* a = window_->findChild<QAction*>(QLatin1String(id))) a->setEnabled(rig);
  for (const char* id : {"actionWeightSmooth", "actionWeightRecompute"})
    if (QAction* a = window_->findChild<QAction*>(QLatin1String(id))) a->setEnabled(rig && doc_->heat_bone() >= 0);
  if (!doc_->weight_paint_mode()) brush_label_->clear();
}

bool WeightsController::ready(const QString& what, bool need_bone) {
  if (!doc_->skin_weights()) {
    Q_EMIT statusText(tr("%1: the rig (and its weights) is not built yet").arg(what), 8000);
    return false;
  }
  if (need_bone && doc_->heat_bone() < 0) {
    Q_EMIT statusText(tr("%1: select a joint first (the bone ending at it)").arg(what), 8000);
    return false;
  }
  if (job_->running()) {
    Q_EMIT statusText(tr("%1: wait for %2 to finish").arg(what, job_text_), 8000);
    return false;
  }
  return true;
}

namespace {
/// Runs a tool and applies its result as one undo step; errors become the status text.
template <class Tool>
bool run_tool(Document* doc, WeightsController* c, const QString& text, Tool tool) {
  try {
    QElapsedTimer t;
    t.start();
    WeightToolReport report;
    const SkinWeights result = tool(*doc->skin_weights(), report);
    if (!doc->apply_weight_tool(result, text)) return false;
    Q_EMIT c->statusText(QObject::tr("%1 (%2 ms): %3")
                             .arg(text)
                             .arg(static_cast<double>(t.elapsed()), 0, 'f', 0)
                             .arg(QString::fromStdString(report.message)),
                         10000);
    return true;
  } catch (const zoo::Error& e) {
    Q_EMIT c->statusText(QObject::tr("%1: %2").arg(text, QString::fromStdString(e.what())), 10000);
    return false;
  }
}
}  // namespace

bool WeightsController::normalize_all() {
  const QString text = tr("Normalize all weights");
  if (!ready(text, false)) return false;
  const int bones = doc_->skeleton().bone_count();
  return run_tool(doc_, this, text, [&](const SkinWeights& w, WeightToolReport& r) {
    return normalize_weights(w, bones, doc_->weight_locks(), &r);
  });
}

bool WeightsController::limit_total(int influences) {
  const QString text = tr("Limit weights to %1 influences").arg(influences);
  if (!ready(text, false)) return false;
  const int bones = doc_->skeleton().bone_count();
  return run_tool(doc_, this, text, [&](const SkinWeights& w, WeightToolReport& r) {
    return limit_influences(w, bones, influences, doc_->weight_locks(), &r);
  });
}

bool WeightsController::clean(double epsilon) {
  const QString text = tr("Clean weights below %1").arg(epsilon);
  if (!ready(text, false)) return false;
  const int bones = doc_->skeleton().bone_count();
  return run_tool(doc_, this, text, [&](const SkinWeights& w, WeightToolReport& r) {
    return clean_weights(w, bones, epsilon, doc_->weight_locks(), &r);
  });
}

bool WeightsController::smooth_selected(int iterations, double factor) {
  if (!ready(tr("Smooth weights"), true)) return false;
  const int bone = doc_->heat_bone();
  const QString text = tr("Smooth weights of '%1'").arg(bone_name(bone));
  const int bones = doc_->skeleton().bone_count();
  return run_tool(doc_, this, text, [&](const SkinWeights& w, WeightToolReport& r) {
    return smooth_bone_weights(doc_->mesh(), w, bones, bone, iterations, factor, doc_->weight_locks(), &r);
  });
}

bool WeightsController::mirror_all() {
  const QString what = tr("Mirror weights");
  if (!ready(what, false)) return false;
  const SymmetryPlane* plane = doc_->symmetry_plane();
  if (!plane) {
    Q_EMIT statusText(tr("%1: the mesh has no left/right symmetry plane").arg(what), 10000);
    return false;
  }
  // From the side the selected joint is on; from the normal's side when it is on the plane or none is selected.
  int side = 1;
  const int j = doc_->selected_joint();
  if (j >= 0 && j < doc_->joint_count()) {
    const double d = plane->signed_distance(doc_->skeleton().joint(j).position);
    if (std::abs(d) > 1e-9) side = d > 0 ? 1 : -1;
  }
  const QString text =
      j >= 0 ? tr("Mirror weights from the side of '%1'").arg(QString::fromStdString(doc_->skeleton().joint(j).name))
             : tr("Mirror weights");
  return run_tool(doc_, this, text, [&](const SkinWeights& w, WeightToolReport& r) {
    return mirror_weights(doc_->mesh(), doc_->skeleton(), w, *plane, side, doc_->weight_locks(), -1, &r);
  });
}

bool WeightsController::recompute_selected() {
  if (!ready(tr("Recompute bone heat"), true)) return false;
  std::vector<int> bones{doc_->heat_bone()};
  QString names = bone_name(bones.front());
  if (doc_->weight_paint_settings().mirror && doc_->symmetry_plane()) {
    const std::vector<int> twin = mirror_bone_map(doc_->skeleton(), *doc_->symmetry_plane());
    if (const int t = twin[static_cast<size_t>(bones.front())]; t != bones.front()) {
      bones.push_back(t);
      names += QStringLiteral(", ") + bone_name(t);
    }
  }
  job_text_ = tr("Recompute bone heat for '%1'").arg(names);
  job_rig_ = doc_->rig_generation();
  job_weights_ = doc_->weights_generation();
  BoneHeatOptions o = doc_->rig_project().bone_heat;
  job_->start([mesh = doc_->mesh(), sk = doc_->skeleton(), w = *doc_->skin_weights(), bones, o,
               locks = doc_->weight_locks()](const ProgressCallback& cb) {
    RecomputeResult r{std::make_shared<SkinWeights>(), std::make_shared<WeightToolReport>(),
                      std::make_shared<BoneHeatStats>()};
    *r.weights = recompute_bone_heat_for(mesh, sk, w, bones, o, locks, cb, r.report.get(), r.stats.get());
    return QVariant::fromValue(r);
  });
  progress_ = new QProgressDialog(job_text_ + QStringLiteral("…"), tr("Cancel"), 0, 100, window_);
  progress_->setObjectName(QStringLiteral("boneHeatProgress"));
  progress_->setWindowTitle(tr("Bone Heat"));
  progress_->setWindowModality(Qt::NonModal);
  progress_->setAutoClose(false);
  progress_->setAutoReset(false);
  progress_->setMinimumDuration(300);  // only for a job that takes longer
  progress_->setValue(0);
  connect(progress_, &QProgressDialog::canceled, job_, &BackgroundJob::cancel);
  Q_EMIT statusText(job_text_ + tr("… in the background"), 5000);
  return true;
}

void WeightsController::on_job_ended() {
  if (!progress_) return;
  disconnect(progress_, nullptr, job_, nullptr);
  progress_->hide();
  progress_->setObjectName(QString());
  progress_->deleteLater();
  progress_ = nullptr;
}

bool WeightsController::import_attachment(const QString& path) {
  if (!ready(tr("Import weights"), false)) return false;
  try {
    const SkinWeights* cur = doc_->skin_weights();
    SkinWeights w = read_attachment(path.toStdString(), doc_->mesh().vertex_count(), doc_->skeleton().bone_count(),
                                    cur->influences);
    const QString text = tr("Import weights from %1").arg(QFileInfo(path).fileName());
    doc_->import_weights(std::move(w), text);
    Q_EMIT statusText(text, 8000);
    return true;
  } catch (const zoo::Error& e) {
    Q_EMIT statusText(tr("Weights not imported: %1").arg(QString::fromStdString(e.what())), 15000);
    return false;
  }
}

bool WeightsController::export_attachment(const QString& path) {
  if (!ready(tr("Export weights"), false)) return false;
  try {
    write_attachment(path.toStdString(), *doc_->skin_weights(), doc_->skeleton().bone_count());
    Q_EMIT statusText(
        tr("Wrote the weights of %1 vertices to %2").arg(doc_->mesh().vertex_count()).arg(QFileInfo(path).fileName()),
        8000);
    return true;
  } catch (const zoo::Error& e) {
    Q_EMIT statusText(tr("Weights not exported: %1").arg(QString::fromStdString(e.what())), 15000);
    return false;
  }
}

}  // namespace zoo::ui
