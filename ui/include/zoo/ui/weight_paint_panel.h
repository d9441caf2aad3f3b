#pragma once
// The Weight Paint panel (a dock): the brush (mode, falloff, radius in pixels or world units, strength, value,
// X-mirror), the painted bone with its lock, and the Weights menu's parameters (K, ε, smoothing steps). It reads
// and writes the document's view state only (weight_paint_settings, locks); the tools are WeightsController's.
#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;

namespace zoo::ui {

class Document;

class WeightPaintPanel : public QWidget {
  Q_OBJECT

 public:
  explicit WeightPaintPanel(Document* doc, QWidget* parent = nullptr);

  int influences() const;    ///< K for Limit Total
  double epsilon() const;    ///< ε for Clean
  int smooth_steps() const;  ///< Laplacian steps of Smooth Selected Bone
  void set_influences(int k);
  void set_epsilon(double e);

  // the widgets (tests drive them)
  QComboBox* mode_box() const { return mode_; }
  QComboBox* falloff_box() const { return falloff_; }
  QComboBox* radius_unit_box() const { return unit_; }
  QDoubleSpinBox* radius_box() const { return radius_; }
  QDoubleSpinBox* strength_box() const { return strength_; }
  QDoubleSpinBox* value_box() const { return value_; }
  QCheckBox* mirror_box() const { return mirror_; }
  QCheckBox* lock_box() const { return lock_; }

 private:
  void from_document();
  void to_document();

  Document* doc_;
  bool syncing_ = false;
  QComboBox *mode_, *falloff_, *unit_;
  QDoubleSpinBox *radius_, *strength_, *value_, *epsilon_;
  QSpinBox *influences_, *steps_;
  QCheckBox *mirror_, *lock_;
  QLabel* bone_;
};

}  // namespace zoo::ui
