#include "zoo/ui/export_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPointer>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QThread>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "zoo/error.h"
#include "zoo/ui/worker.h"

namespace zoo::ui {

namespace {

QSettings settings() { return QSettings(QStringLiteral("ZooWorld"), QStringLiteral("ZooWorld")); }
const QString kLastDirKey = QStringLiteral("export/lastDir");

QString ext_of(ExportFormat f) { return QString::fromLatin1(export_format_extension(f)); }

/// `path` with the format's extension: a known export extension is replaced ("walk.glb" -> "walk.fbx"), any
/// other name gets it appended ("walk" -> "walk.fbx", "walk.v2" -> "walk.v2.fbx").
QString with_extension(const QString& path, ExportFormat f) {
  if (path.isEmpty()) return path;
  const QString want = ext_of(f);
  const QString suffix = QFileInfo(path).suffix();
  if (suffix.compare(want, Qt::CaseInsensitive) == 0) return path;
  if (export_format_from_path(path.toStdString())) return path.left(path.size() - suffix.size()) + want;
  return path + QLatin1Char('.') + want;
}

}  // namespace

// ---- ExportDialog ----------------------------------------------------------------------------------------

QString ExportDialog::filter_of(ExportFormat f) {
  QString label = QString::fromLatin1(export_format_label(f));
  label = label.left(label.indexOf(QLatin1Char('('))).trimmed();
  return QStringLiteral("%1 (*.%2)").arg(label, ext_of(f));
}

ExportDialog::ExportDialog(const AnimationClip& clip, const QString& suggested_path, QWidget* parent)
    : QDialog(parent) {
  setObjectName(QStringLiteral("exportDialog"));
  setWindowTitle(tr("Export Animation"));

  format_ = new QComboBox(this);
  format_->setObjectName(QStringLiteral("formatCombo"));
  for (ExportFormat f : kExportFormats)
    format_->addItem(QString::fromLatin1(export_format_label(f)), static_cast<int>(f));
  format_->setToolTip(
      tr("glTF and FBX hold the skinned mesh with its skeleton and one key per frame;\n"
         "a sequence writes one mesh file per frame (NAME_0000.obj, NAME_0001.obj, ...)"));

  path_ = new QLineEdit(this);
  path_->setObjectName(QStringLiteral("pathEdit"));
  path_->setMinimumWidth(360);
  browse_ = new QPushButton(tr("Browse…"), this);
  browse_->setObjectName(QStringLiteral("browseButton"));
  connect(browse_, &QPushButton::clicked, this, &ExportDialog::browse);
  auto* path_row = new QHBoxLayout;
  path_row->addWidget(path_, 1);
  path_row->addWidget(browse_);

  // Any range is allowed (frames outside the clip hold its first / last pose); default the clip's.
  first_ = new QSpinBox(this);
  first_->setObjectName(QStringLiteral("firstFrame"));
  last_ = new QSpinBox(this);
  last_->setObjectName(QStringLiteral("lastFrame"));
  for (QSpinBox* s : {first_, last_}) s->setRange(-100000, 100000);
  first_->setValue(clip.first_frame);
  last_->setValue(clip.last_frame);
  auto* range_row = new QHBoxLayout;
  range_row->addWidget(first_);
  range_row->addWidget(new QLabel(tr("to"), this));
  range_row->addWidget(last_);
  range_row->addWidget(new QLabel(tr("(clip: %1 to %2)").arg(clip.first_frame).arg(clip.last_frame), this));
  range_row->addStretch(1);

  fps_ = new QDoubleSpinBox(this);
  fps_->setObjectName(QStringLiteral("fpsSpin"));
  fps_->setRange(0.01, 1000);
  fps_->setDecimals(3);
  fps_->setValue(clip.fps);
  fps_->setSuffix(tr(" fps"));

  problem_ = new QLabel(this);
  problem_->setObjectName(QStringLiteral("problemLabel"));
  problem_->setStyleSheet(QStringLiteral("color: #b00020"));
  problem_->setWordWrap(true);
  problem_->hide();
  // A complaint goes away as soon as the user changes something.
  connect(path_, &QLineEdit::textChanged, problem_, &QWidget::hide);
  connect(first_, &QSpinBox::valueChanged, problem_, &QWidget::hide);
  connect(last_, &QSpinBox::valueChanged, problem_, &QWidget::hide);

  refine_note_ = new QLabel(this);
  refine_note_->setObjectName(QStringLiteral("refineNote"));
  refine_note_->setWordWrap(true);

  auto* form = new QFormLayout;
  form->addRow(tr("&Format:"), format_);
  form->addRow(tr("File:"), path_row);  // a row of two widgets has no buddy for a mnemonic
  form->addRow(tr("Frames:"), range_row);
  form->addRow(tr("&Rate:"), fps_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
  QPushButton* ok = buttons->addButton(tr("&Export"), QDialogButtonBox::AcceptRole);
  ok->setObjectName(QStringLiteral("exportButton"));
  ok->setDefault(true);
  connect(buttons, &QDialogButtonBox::accepted, this, &ExportDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &ExportDialog::reject);
  auto* v = new QVBoxLayout(this);
  v->addLayout(form);
  v->addWidget(refine_note_);
  v->addWidget(problem_);
  v->addWidget(buttons);

  QString initial = suggested_path;
  if (initial.isEmpty()) {
    const QString dir = settings().value(kLastDirKey, QDir::homePath()).toString();
    initial = dir + QStringLiteral("/animation.glb");
  }
  if (auto f = export_format_from_path(initial.toStdString()))
    format_->setCurrentIndex(format_->findData(static_cast<int>(*f)));
  path_->setText(initial);
  // Changing the format changes the path's extension (after the initial format is set, so that stays).
  connect(format_, &QComboBox::currentIndexChanged, this, [this] {
    path_->setText(with_extension(path_->text(), format()));
    update_refine_note();
  });
  update_refine_note();
}

void ExportDialog::set_refine_iterations(int iterations) {
  refine_iterations_ = iterations > 0 ? iterations : 0;
  update_refine_note();
}

void ExportDialog::update_refine_note() {
  const bool surfaces = stores_surfaces(format());
  if (refine_iterations_ == 0)
    refine_note_->setText(surfaces ? tr("Surfaces: skinned (View ▸ Refine Surface is off).")
                                   : tr("glTF and FBX store the skinned mesh and its skeleton; the player skins it."));
  else if (surfaces)
    refine_note_->setText(tr("Surfaces: refined by %1 whole-surface ARAP iterations per frame "
                             "(View ▸ Refine Surface).")
                              .arg(refine_iterations_));
  else
    refine_note_->setText(
        tr("glTF and FBX stay skinned: they store the mesh, its skeleton and skin weights, and "
           "the player skins them, so the surface refinement (View ▸ Refine Surface) is not in "
           "them. OBJ / PLY sequences and the .pc2 point cache store refined surfaces."));
}

ExportFormat ExportDialog::format() const { return static_cast<ExportFormat>(format_->currentData().toInt()); }
void ExportDialog::set_format(ExportFormat f) { format_->setCurrentIndex(format_->findData(static_cast<int>(f))); }
QString ExportDialog::path() const { return path_->text(); }
void ExportDialog::set_path(const QString& p) { path_->setText(p); }
void ExportDialog::set_frame_range(int first, int last) {
  first_->setValue(first);
  last_->setValue(last);
}
void ExportDialog::set_fps(double fps) { fps_->setValue(fps); }

ExportOptions ExportDialog::options() const {
  ExportOptions o;
  o.format = format();
  o.path = with_extension(path_->text().trimmed(), o.format).toStdString();
  o.first_frame = first_->value();
  o.last_frame = last_->value();
  o.fps = fps_->value();
  o.refine_iterations = stores_surfaces(o.format) ? refine_iterations_ : 0;
  return o;
}

void ExportDialog::browse() {
  const ExportFormat f = format();
  QString current = path_->text().trimmed();
  if (current.isEmpty() || QFileInfo(current).isRelative())
    current = settings().value(kLastDirKey, QDir::homePath()).toString() + QLatin1Char('/') +
              (current.isEmpty() ? QStringLiteral("animation.") + ext_of(f) : current);
  const QString chosen = browse_handler_ ? browse_handler_(current)
                                         : QFileDialog::getSaveFileName(this, tr("Export To"), current, filter_of(f));
  if (chosen.isEmpty()) return;
  path_->setText(with_extension(chosen, f));
  settings().setValue(kLastDirKey, QFileInfo(chosen).absolutePath());
}

void ExportDialog::accept() {
  QString problem;
  if (path_->text().trimmed().isEmpty())
    problem = tr("Choose the file to write (Browse…).");
  else if (first_->value() > last_->value())
    problem = tr("The first frame (%1) is after the last frame (%2).").arg(first_->value()).arg(last_->value());
  if (!problem.isEmpty()) {
    problem_->setText(problem);
    problem_->show();
    return;
  }
  settings().setValue(kLastDirKey, QFileInfo(QString::fromStdString(options().path)).absolutePath());
  QDialog::accept();
}

// ---- ExportRunner ----------------------------------------------------------------------------------------

ExportRunner::ExportRunner(QObject* parent)
    : QObject(parent), job_(new BackgroundJob(QStringLiteral("zoo export"), this)) {
  // A cancel that comes after the files were renamed into place is too late: they are there, say so.
  job_->set_late_cancel_delivers(true);
  connect(job_, &BackgroundJob::progress, this, &ExportRunner::progress);
  connect(job_, &BackgroundJob::failed, this, &ExportRunner::failed);
  connect(job_, &BackgroundJob::cancelled, this, &ExportRunner::cancelled);
  connect(job_, &BackgroundJob::finished, this, [this](const QVariant& rep, double) {
    report_ = rep.value<ExportReport>();
    Q_EMIT finished();
  });
}

ExportRunner::~ExportRunner() {
  job_->cancel();
  job_->wait_for_workers();
}

bool ExportRunner::running() const { return job_->running(); }
void ExportRunner::wait_for_worker() { job_->wait_for_workers(); }

void ExportRunner::cancel() {
  if (job_->running()) job_->cancel();
}

bool ExportRunner::start(const Project& project, const QString& project_path, const ExportOptions& options) {
  if (job_->running()) return false;
  const double cancel_at = cancel_at_, hold_at = hold_at_;
  job_->start([project, path = project_path.toStdString(), options, cancel_at, hold_at](const ProgressCallback& cb) {
    // The test hooks wrap the job's callback (which returns false once cancel() was called).
    const ProgressCallback hooked = [&cb, cancel_at, hold_at](double f, std::string_view stage) {
      if (hold_at >= 0 && f >= hold_at)  // tests: wait here for the Cancel
        for (int i = 0; i < 6000; ++i) {
          if (!cb(f, stage)) return false;
          QThread::msleep(10);
        }
      if (cancel_at >= 0 && f >= cancel_at) return false;
      return cb(f, stage);
    };
    return QVariant::fromValue(export_project_animation(project, path, options, hooked));
  });
  return true;
}

}  // namespace zoo::ui
