#include "zoo/ui/export_controller.h"

#include <QAction>
#include <QDir>
#include <QFileInfo>
#include <QProgressDialog>
#include <QSettings>

#include "zoo/export_project.h"
#include "zoo/ui/document.h"
#include "zoo/ui/export_dialog.h"
#include "zoo/ui/prompts.h"

namespace zoo::ui {
namespace {

const QString kExportFormatKey = QStringLiteral("export/format");
const QString kExportDirKey = QStringLiteral("export/lastDir");

QSettings settings() { return QSettings(QStringLiteral("ZooWorld"), QStringLiteral("ZooWorld")); }

/// A clip "is an animation" when some track has a key; the document always has a clip (an empty one until the
/// first key), and exporting its rest pose 24 times is not what anybody wants.
bool has_keys(const AnimationClip& clip) {
  for (const AnimationTrack& t : clip.tracks)
    if (!t.keys.empty()) return true;
  return false;
}

}  // namespace

ExportController::ExportController(Document* doc, QWidget* window, QAction* export_action,
                                   std::function<Prompts&()> prompts, std::function<const Rig*()> rig_in_use)
    : QObject(window),
      doc_(doc),
      window_(window),
      export_action_(export_action),
      prompts_(std::move(prompts)),
      rig_in_use_(std::move(rig_in_use)),
      runner_(new ExportRunner(this)) {
  connect(runner_, &ExportRunner::progress, this, [this](double f, const QString& stage) {
    if (!progress_) return;
    progress_->setValue(static_cast<int>(f * 100));
    progress_->setLabelText(tr("Exporting: %1").arg(stage));
  });
  connect(runner_, &ExportRunner::finished, this, [this] {
    on_ended();
    const ExportReport& r = runner_->last_report();
    const QString first = QString::fromStdString(r.files.empty() ? std::string() : r.files.front());
    QString where = QDir::toNativeSeparators(first);
    if (r.files.size() > 2)  // a sequence
      where = tr("%1 … %2").arg(where, QFileInfo(QString::fromStdString(r.files.back())).fileName());
    const QString frames = r.frame_count == 1 ? tr("1 frame") : tr("%1 frames").arg(r.frame_count);
    QString text = tr("Exported %1 (%2 to %3) to %4").arg(frames).arg(r.first_frame).arg(r.last_frame).arg(where);
    if (r.weights_recomputed) text += tr(" — skin weights recomputed: %1").arg(QString::fromStdString(r.stale_reason));
    Q_EMIT statusText(text, 15000);
  });
  connect(runner_, &ExportRunner::failed, this, [this](const QString& text) {
    on_ended();
    prompts_().error(tr("Export failed"), tr("The animation was not exported (no file was written):\n%1").arg(text));
  });
  connect(runner_, &ExportRunner::cancelled, this, [this] {
    on_ended();
    Q_EMIT statusText(tr("Export cancelled — no file was written"), 8000);
  });
}

bool ExportController::export_animation_dialog() {
  if (runner_->running()) {
    prompts_().error(tr("Export"), tr("An export is already running; wait for it or cancel it first."));
    return false;
  }
  // The clip for the dialog's defaults; start_export takes its own snapshot (the same project).
  std::optional<AnimationClip> clip;
  try {
    const Project p = doc_->to_project(rig_in_use_());
    clip = p.animation;
  } catch (const std::exception& e) {
    prompts_().error(tr("Cannot export"), QString::fromStdString(e.what()));
    return false;
  }
  if (!clip || !has_keys(*clip)) {
    prompts_().error(tr("Nothing to export"),
                     tr("The document has no animation to export: no key on the timeline.\nKey a pose first (I keys "
                        "the selected control point at the current frame), or open a project that has an animation."));
    return false;
  }
  // Suggested file: the last export folder (else the project's or the mesh's), the document's name, the last
  // format's extension.
  QSettings s = settings();
  const QString source = !doc_->project_path().isEmpty() ? doc_->project_path() : doc_->mesh_path();
  const QString dir = s.value(kExportDirKey, QFileInfo(source).absolutePath()).toString();
  const QString ext = s.value(kExportFormatKey, QStringLiteral("glb")).toString();
  const QString name = QFileInfo(source).completeBaseName().isEmpty() ? QStringLiteral("animation")
                                                                      : QFileInfo(source).completeBaseName();
  ExportDialog dialog(*clip, dir + QLatin1Char('/') + name + QLatin1Char('.') + ext, window_);
  dialog.set_refine_iterations(doc_->refine_surface() ? doc_->refine_iterations() : 0);
  if (!prompts_().export_options(dialog)) return false;
  const ExportOptions o = dialog.options();
  s.setValue(kExportFormatKey, QString::fromLatin1(export_format_extension(o.format)));
  s.setValue(kExportDirKey, QFileInfo(QString::fromStdString(o.path)).absolutePath());
  return start_export(o);
}

bool ExportController::start_export(const ExportOptions& options) {
  if (runner_->running()) {
    prompts_().error(tr("Export"), tr("An export is already running; wait for it or cancel it first."));
    return false;
  }
  Project p;
  try {
    // The project as it would be saved now: skeleton, handles, the animation, and the rig in use's weights
    // (so the worker rebuilds the rig from them without bone heat).
    p = doc_->to_project(rig_in_use_());
    const std::optional<AnimationClip> clip = p.animation;
    if (!clip || !has_keys(*clip)) {
      prompts_().error(tr("Nothing to export"),
                       tr("The document has no animation to export: no key on the timeline.\nKey a pose first (I "
                          "keys the selected control point at the current frame), or open a project that has an "
                          "animation."));
      return false;
    }
  } catch (const std::exception& e) {
    prompts_().error(tr("Cannot export"), QString::fromStdString(e.what()));
    return false;
  }
  if (!runner_->start(p, doc_->project_path(), options)) return false;
  export_action_->setEnabled(false);
  // Not modal: the window stays usable while the export runs (it works on a snapshot of the document).
  progress_ = new QProgressDialog(tr("Exporting %1…").arg(QFileInfo(QString::fromStdString(options.path)).fileName()),
                                  tr("Cancel"), 0, 100, window_);
  progress_->setObjectName(QStringLiteral("exportProgress"));
  progress_->setWindowTitle(tr("Export"));
  progress_->setWindowModality(Qt::NonModal);
  progress_->setAutoClose(false);
  progress_->setAutoReset(false);
  progress_->setMinimumDuration(300);  // quick exports never show it
  progress_->setValue(0);
  connect(progress_, &QProgressDialog::canceled, runner_, &ExportRunner::cancel);
  Q_EMIT statusText(tr("Exporting to %1…").arg(QDir::toNativeSeparators(QString::fromStdString(options.path))), 0);
  return true;
}

void ExportController::on_ended() {
  export_action_->setEnabled(true);
  if (progress_) {
    progress_->disconnect(this);
    disconnect(progress_, nullptr, runner_, nullptr);
    progress_->hide();
    progress_->setObjectName(QString());  // findChild("exportProgress") finds only a live one
    progress_->deleteLater();
    progress_ = nullptr;
  }
}

}  // namespace zoo::ui
