#include "zoo/ui/pseudo_mesh_panel.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <algorithm>

#include "zoo/pseudo_mesh.h"
#include "zoo/ui/document.h"

namespace zoo::ui {

PseudoMeshPanel::PseudoMeshPanel(Document* doc, QWidget* parent) : QDockWidget(tr("Pseudo Mesh"), parent), doc_(doc) {
  setObjectName(QStringLiteral("PseudoMeshDock"));
  auto* w = new QWidget(this);
  auto* form = new QFormLayout;

  global_ = new QDoubleSpinBox(w);
  global_->setObjectName(QStringLiteral("globalDelta"));
  global_->setDecimals(4);
  global_->setSpecialValueText(tr("auto"));  // shown at the minimum, 0
  global_->setKeyboardTracking(false);
  global_->setToolTip(
      tr("δ: half-diagonal of every bone's box in the pseudo mesh ARAP deforms (0 = auto: a quarter "
         "of the mean bone length)"));
  auto_label_ = new QLabel(w);
  auto* grow = new QHBoxLayout;
  grow->addWidget(global_, 1);
  grow->addWidget(auto_label_);
  form->addRow(tr("Global δ:"), grow);

  bone_label_ = new QLabel(w);
  bone_label_->setObjectName(QStringLiteral("boneLabel"));
  form->addRow(tr("Bone:"), bone_label_);
  bone_ = new QDoubleSpinBox(w);
  bone_->setObjectName(QStringLiteral("boneDelta"));
  bone_->setDecimals(4);
  bone_->setSpecialValueText(tr("global"));  // 0: no override
  bone_->setKeyboardTracking(false);
  bone_->setToolTip(tr("This bone's own δ (\"global\": uses the global δ)"));
  reset_bone_ = new QPushButton(tr("Reset"), w);
  reset_bone_->setObjectName(QStringLiteral("resetBoneDelta"));
  reset_bone_->setToolTip(tr("Use the global δ for this bone again"));
  auto* brow = new QHBoxLayout;
  brow->addWidget(bone_, 1);
  brow->addWidget(reset_bone_);
  form->addRow(tr("Bone δ:"), brow);

  offsets_label_ = new QLabel(w);
  offsets_label_->setObjectName(QStringLiteral("offsetsLabel"));
  reset_offsets_ = new QPushButton(tr("Reset"), w);
  reset_offsets_->setObjectName(QStringLiteral("resetOffsets"));
  reset_offsets_->setToolTip(tr("Put every hand-moved pseudo vertex back where the pseudo mesh builds it"));
  auto* orow = new QHBoxLayout;
  orow->addWidget(offsets_label_, 1);
  orow->addWidget(reset_offsets_);
  form->addRow(tr("Moved vertices:"), orow);

  auto* hint = new QLabel(tr("<small>P shows the pseudo mesh. In edit mode (Tab), drag a pseudo vertex to move it "
                             "by hand.</small>"),
                          w);
  hint->setWordWrap(true);
  auto* v = new QVBoxLayout(w);
  v->addLayout(form);
  v->addWidget(hint);
  v->addStretch(1);
  setWidget(w);

  connect(global_, &QDoubleSpinBox::valueChanged, this, [this](double d) {
    if (!syncing_) doc_->set_pseudo_delta(d);
  });
  connect(bone_, &QDoubleSpinBox::valueChanged, this, [this](double d) {
    if (syncing_) return;
    const int b = current_bone();
    if (b >= 0) doc_->set_bone_delta(b, d > 0 ? std::optional<double>(d) : std::nullopt);
  });
  connect(reset_bone_, &QPushButton::clicked, this, [this] {
    const int b = current_bone();
    if (b >= 0) doc_->set_bone_delta(b, std::nullopt);
  });
  connect(reset_offsets_, &QPushButton::clicked, this, [this] { doc_->reset_pseudo_offsets(); });
  connect(doc_, &Document::changed, this, [this](const DocumentChange& c) {
    if (c.any(DocumentChange::PseudoEdits | DocumentChange::Skeleton | DocumentChange::Reset)) refresh();
  });
  connect(doc_, &Document::selectionChanged, this, &PseudoMeshPanel::refresh);
  refresh();
}

int PseudoMeshPanel::current_bone() const { return doc_->heat_bone(); }

void PseudoMeshPanel::refresh() {
  syncing_ = true;
  const PseudoEdits& e = doc_->pseudo_edits();
  const bool rigged = doc_->has_skeleton() && doc_->skeleton().bone_count() > 0;
  double auto_delta = 0;
  if (rigged) {
    try {
      auto_delta = default_pseudo_delta(doc_->skeleton());
    } catch (const std::exception&) {
      auto_delta = 0;
    }
  }
  // Ranges follow the skeleton's size so the arrows take useful steps.
  const double scale = rigged ? std::max(doc_->skeleton().scale(), 1e-6) : 1.0;
  const double step = auto_delta > 0 ? auto_delta / 10 : scale / 100;
  for (QDoubleSpinBox* s : {global_, bone_}) {
    s->setRange(0, std::max({scale, 4 * e.delta, 1e-3}));
    s->setSingleStep(step);
  }
  global_->setEnabled(rigged);
  global_->setValue(e.delta);
  auto_label_->setText(auto_delta > 0 ? tr("auto = %1").arg(auto_delta, 0, 'g', 3) : QString());

  const int b = rigged ? current_bone() : -1;
  bone_->setEnabled(b >= 0);
  reset_bone_->setEnabled(false);
  if (b >= 0) {
    const std::string name = doc_->skeleton().joint(doc_->skeleton().bone(b).child_joint).name;
    bone_label_->setText(QStringLiteral("'%1'").arg(QString::fromStdString(name)));
    auto it = e.bone_delta.find(name);
    bone_->setValue(it != e.bone_delta.end() ? it->second : 0.0);
    reset_bone_->setEnabled(it != e.bone_delta.end());
  } else {
    bone_label_->setText(tr("<i>select a joint</i>"));
    bone_->setValue(0);
  }
  offsets_label_->setText(QString::number(e.offsets.size()));
  reset_offsets_->setEnabled(!e.offsets.empty());
  syncing_ = false;
}

}  // namespace zoo::ui
