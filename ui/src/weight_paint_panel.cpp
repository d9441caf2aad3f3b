#include "zoo/ui/weight_paint_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSpinBox>

#include "zoo/skeleton.h"
#include "zoo/ui/document.h"

namespace zoo::ui {

WeightPaintPanel::WeightPaintPanel(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  setObjectName(QStringLiteral("weightPaintPanel"));
  auto* form = new QFormLayout(this);
  auto named = [](QWidget* w, const char* name) {
    w->setObjectName(QLatin1String(name));
    return w;
  };
  mode_ = new QComboBox(this);
  named(mode_, "brushMode");
  for (BrushMode m : {BrushMode::Add, BrushMode::Subtract, BrushMode::Replace, BrushMode::Smooth, BrushMode::Blur})
    mode_->addItem(QString::fromLatin1(brush_mode_name(m)), static_cast<int>(m));
  mode_->setToolTip(
      tr("add / subtract the value, replace by it (mix), smooth (one-ring Laplacian), blur (the dab's mean)"));
  form->addRow(tr("Mode"), mode_);
  falloff_ = new QComboBox(this);
  named(falloff_, "brushFalloff");
  for (BrushFalloff f : {BrushFalloff::Smooth, BrushFalloff::Linear, BrushFalloff::Constant})
    falloff_->addItem(QString::fromLatin1(brush_falloff_name(f)), static_cast<int>(f));
  form->addRow(tr("Falloff"), falloff_);
  radius_ = new QDoubleSpinBox(this);
  named(radius_, "brushRadius");
  radius_->setDecimals(4);
  radius_->setRange(0.0001, 1000);
  unit_ = new QComboBox(this);
  named(unit_, "brushRadiusUnit");
  unit_->addItem(tr("pixels"));
  unit_->addItem(tr("world"));
  unit_->setToolTip(tr("pixels: the brush keeps its size on the screen; world: a fixed size on the mesh"));
  auto* row = new QWidget(this);
  auto* h = new QHBoxLayout(row);
  h->setContentsMargins(0, 0, 0, 0);
  h->addWidget(radius_, 1);
  h->addWidget(unit_);
  form->addRow(tr("Radius ([ / ])"), row);
  strength_ = new QDoubleSpinBox(this);
  named(strength_, "brushStrength");
  strength_->setRange(0, 1);
  strength_->setSingleStep(0.05);
  form->addRow(tr("Strength"), strength_);
  value_ = new QDoubleSpinBox(this);
  named(value_, "brushValue");
  value_->setRange(0, 1);
  value_->setSingleStep(0.05);
  value_->setToolTip(tr("The weight add / subtract / replace paint with"));
  form->addRow(tr("Weight"), value_);
  mirror_ = new QCheckBox(tr("X-mirror (.L ↔ .R)"), this);
  named(mirror_, "brushMirror");
  form->addRow(mirror_);
  bone_ = new QLabel(this);
  bone_->setObjectName(QStringLiteral("paintedBone"));
  bone_->setWordWrap(true);
  form->addRow(tr("Bone"), bone_);
  lock_ = new QCheckBox(tr("Locked (L)"), this);
  named(lock_, "boneLock");
  form->addRow(lock_);
  influences_ = new QSpinBox(this);
  named(influences_, "limitInfluences");
  influences_->setRange(1, kMaxInfluences);
  influences_->setValue(4);
  form->addRow(tr("Limit total K"), influences_);
  epsilon_ = new QDoubleSpinBox(this);
  named(epsilon_, "cleanEpsilon");
  epsilon_->setDecimals(3);
  epsilon_->setRange(0.0, 0.5);
  epsilon_->setSingleStep(0.005);
  epsilon_->setValue(0.01);
  form->addRow(tr("Clean ε"), epsilon_);
  steps_ = new QSpinBox(this);
  named(steps_, "smoothSteps");
  steps_->setRange(1, 100);
  steps_->setValue(4);
  form->addRow(tr("Smooth steps"), steps_);

  for (QComboBox* c : {mode_, falloff_, unit_})
    connect(c, &QComboBox::currentIndexChanged, this, [this] { to_document(); });
  for (QDoubleSpinBox* s : {radius_, strength_, value_})
    connect(s, &QDoubleSpinBox::valueChanged, this, [this] { to_document(); });
  connect(mirror_, &QCheckBox::toggled, this, [this] { to_document(); });
  connect(lock_, &QCheckBox::toggled, this, [this](bool on) {
    if (!syncing_) doc_->set_bone_locked(doc_->heat_bone(), on);
  });
  for (auto signal : {&Document::weightPaintSettingsChanged, &Document::weightLocksChanged})
    connect(doc_, signal, this, [this] { from_document(); });
  connect(doc_, &Document::changed, this, [this](const DocumentChange& c) {
    if (c.any(DocumentChange::Reset | DocumentChange::Skeleton | DocumentChange::Weights)) from_document();
  });
  connect(doc_, &Document::selectionChanged, this, [this] { from_document(); });
  from_document();
}

int WeightPaintPanel::influences() const { return influences_->value(); }
double WeightPaintPanel::epsilon() const { return epsilon_->value(); }
int WeightPaintPanel::smooth_steps() const { return steps_->value(); }
void WeightPaintPanel::set_influences(int k) { influences_->setValue(k); }
void WeightPaintPanel::set_epsilon(double e) { epsilon_->setValue(e); }

void WeightPaintPanel::from_document() {
  syncing_ = true;
  const WeightPaintSettings& s = doc_->weight_paint_settings();
  mode_->setCurrentIndex(mode_->findData(static_cast<int>(s.mode)));
  falloff_->setCurrentIndex(falloff_->findData(static_cast<int>(s.falloff)));
  unit_->setCurrentIndex(s.world_radius ? 1 : 0);
  radius_->setValue(s.world_radius ? s.radius_world : s.radius_px);
  strength_->setValue(s.strength);
  value_->setValue(s.value);
  value_->setEnabled(s.mode != BrushMode::Smooth && s.mode != BrushMode::Blur);
  mirror_->setChecked(s.mirror);
  const int b = doc_->heat_bone();
  bone_->setText(b < 0 ? tr("none: click a joint")
                       : QString::fromStdString(doc_->skeleton().joint(doc_->skeleton().bone(b).child_joint).name));
  lock_->setEnabled(b >= 0);
  lock_->setChecked(doc_->bone_locked(b));
  syncing_ = false;
}

void WeightPaintPanel::to_document() {
  if (syncing_) return;
  WeightPaintSettings s = doc_->weight_paint_settings();
  s.mode = static_cast<BrushMode>(mode_->currentData().toInt());
  s.falloff = static_cast<BrushFalloff>(falloff_->currentData().toInt());
  const bool world = unit_->currentIndex() == 1;
  if (world != s.world_radius) {
    s.world_radius = world;  // the spin box shows the other unit's value now
  } else if (world) {
    s.radius_world = radius_->value();
  } else {
    s.radius_px = radius_->value();
  }
  s.strength = strength_->value();
  s.value = value_->value();
  s.mirror = mirror_->isChecked();
  doc_->set_weight_paint_settings(s);
  from_document();
}

}  // namespace zoo::ui
