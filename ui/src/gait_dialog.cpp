#include "zoo/ui/gait_dialog.h"

#include "zoo/ui/commands.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTimer>
#include <QUndoStack>
#include <QVBoxLayout>

#include "zoo/ui/document.h"

namespace zoo::ui {

GaitDialog::GaitDialog(Document* doc, QWidget* parent) : QDialog(parent), doc_(doc) {
  setWindowTitle(tr("Generate Gait"));
  setObjectName(QStringLiteral("gaitDialog"));
  auto* form = new QFormLayout;
  gait_ = new QComboBox(this);
  gait_->setObjectName(QStringLiteral("gaitCombo"));
  for (Gait g : all_gaits()) gait_->addItem(QString::fromLatin1(gait_pattern(g).name), static_cast<int>(g));
  cycles_ = new QSpinBox(this);
  cycles_->setObjectName(QStringLiteral("gaitCycles"));
  cycles_->setRange(1, 64);
  stride_ = new QDoubleSpinBox(this);
  stride_->setObjectName(QStringLiteral("gaitStride"));
  stride_->setRange(0, 1e6);
  stride_->setDecimals(4);
  stride_->setSpecialValueText(tr("auto (from the leg length)"));
  speed_ = new QDoubleSpinBox(this);
  speed_->setObjectName(QStringLiteral("gaitSpeed"));
  speed_->setRange(0, 1e6);
  speed_->setDecimals(4);
  speed_->setSpecialValueText(tr("auto (the gait's Froude number)"));
  fps_ = new QDoubleSpinBox(this);
  fps_->setObjectName(QStringLiteral("gaitFps"));
  fps_->setRange(1, 240);
  in_place_ = new QCheckBox(tr("In place (the body stays at the origin, for game engines)"), this);
  in_place_->setObjectName(QStringLiteral("gaitInPlace"));
  form->addRow(tr("Gait:"), gait_);
  form->addRow(tr("Cycles:"), cycles_);
  form->addRow(tr("Stride (mesh units):"), stride_);
  form->addRow(tr("Speed (units / s):"), speed_);
  form->addRow(tr("Frames per second:"), fps_);
  form->addRow(QString(), in_place_);
  summary_ = new QLabel(this);
  summary_->setObjectName(QStringLiteral("gaitSummary"));
  summary_->setWordWrap(true);
  summary_->setMinimumWidth(420);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  QPushButton* play = buttons->addButton(tr("Play / Pause"), QDialogButtonBox::ActionRole);
  play->setObjectName(QStringLiteral("gaitPlay"));
  connect(play, &QPushButton::clicked, this, &GaitDialog::playRequested);
  connect(buttons, &QDialogButtonBox::accepted, this, &GaitDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &GaitDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(summary_);
  layout->addWidget(buttons);

  debounce_ = new QTimer(this);
  debounce_->setSingleShot(true);
  debounce_->setInterval(150);
  connect(debounce_, &QTimer::timeout, this, [this] { preview(); });
  set_options(GaitOptions{});
  fps_->setValue(doc_->clip().fps);
  auto changed = [this] { debounce_->start(); };
  connect(gait_, &QComboBox::currentIndexChanged, this, changed);
  connect(cycles_, &QSpinBox::valueChanged, this, changed);
  connect(stride_, &QDoubleSpinBox::valueChanged, this, changed);
  connect(speed_, &QDoubleSpinBox::valueChanged, this, changed);
  connect(fps_, &QDoubleSpinBox::valueChanged, this, changed);
  connect(in_place_, &QCheckBox::toggled, this, changed);

  // Every preview merges into one undo step: the macro stays open while the dialog is.
  merge_key_ = doc_->new_merge_key();
  doc_->undo_stack()->beginMacro(tr("Generate gait"));
  open_ = true;
  preview();
}

GaitDialog::~GaitDialog() {
  if (open_) finish(false);
}

GaitOptions GaitDialog::options() const {
  GaitOptions o;
  o.gait = static_cast<Gait>(gait_->currentData().toInt());
  o.cycles = cycles_->value();
  o.stride = stride_->value();
  o.speed = speed_->value();
  o.fps = fps_->value();
  o.in_place = in_place_->isChecked();
  return o;
}

void GaitDialog::set_options(const GaitOptions& o) {
  gait_->setCurrentIndex(gait_->findData(static_cast<int>(o.gait)));
  cycles_->setValue(o.cycles);
  stride_->setValue(o.stride);
  speed_->setValue(o.speed);
  fps_->setValue(o.fps);
  in_place_->setChecked(o.in_place);
}

bool GaitDialog::preview() {
  debounce_->stop();
  GaitReport report;
  QString error;
  const bool ok = doc_->apply_gait(options(), &report, &error, merge_key_);
  if (!ok) {
    summary_->setText(tr("<span style='color:#e63a2e'>%1</span>").arg(error.toHtmlEscaped()));
  } else {
    QString t = tr("%1 frames per cycle, stride %2, speed %3 units/s, duty factor %4; %5 joints keyed.")
                    .arg(report.cycle_frames)
                    .arg(report.stride, 0, 'g', 4)
                    .arg(report.speed, 0, 'g', 4)
                    .arg(report.duty, 0, 'f', 2)
                    .arg(report.keyed_joints.size());
    for (const std::string& n : report.notes) t += QStringLiteral("\n• ") + QString::fromStdString(n);
    summary_->setText(t);
  }
  if (QPushButton* okb = findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)) okb->setEnabled(ok);
  return ok;
}

QString GaitDialog::summary() const { return summary_->text(); }

void GaitDialog::finish(bool keep) {
  if (!open_) return;
  open_ = false;
  QUndoStack* stack = doc_->undo_stack();
  stack->endMacro();
  if (keep || stack->index() == 0 || stack->text(stack->index() - 1) != tr("Generate gait")) return;
  // Cancel: the macro (the newest step) is undone and dropped from the redo list.
  stack->undo();
  drop_undone_step(stack);
}

void GaitDialog::accept() {
  if (debounce_->isActive() && !preview()) return;
  finish(true);
  QDialog::accept();
}

void GaitDialog::reject() {
  finish(false);
  QDialog::reject();
}

}  // namespace zoo::ui
