#pragma once
// Animation ▸ Generate Gait…: the parameters of zoo::generate_gait (gait, cycles, stride, speed, fps, in place),
// with a live preview: every change regenerates the keys on the document's timeline at once (the viewport
// poses the current frame; Play plays them). The whole dialog is ONE undo step: it opens an undo macro, the
// previews merge inside it, OK closes it, Cancel closes it and undoes it away (nothing left to redo).
#include <QDialog>

#include "zoo/gait.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class QTimer;

namespace zoo::ui {

class Document;

class GaitDialog : public QDialog {
  Q_OBJECT

 public:
  GaitDialog(Document* doc, QWidget* parent = nullptr);
  ~GaitDialog() override;

  GaitOptions options() const;
  void set_options(const GaitOptions& o);
  /// Regenerates now (the widgets wait a moment after each change); false when the document refused.
  bool preview();
  /// What the last preview said (stride, speed, frames, notes) or why it failed.
  QString summary() const;

  void accept() override;
  void reject() override;

 Q_SIGNALS:
  /// Play / pause the timeline (the main window connects its Play action).
  void playRequested();

 private:
  void finish(bool keep);

  Document* doc_;
  QComboBox* gait_;
  QSpinBox* cycles_;
  QDoubleSpinBox* stride_;
  QDoubleSpinBox* speed_;
  QDoubleSpinBox* fps_;
  QCheckBox* in_place_;
  QLabel* summary_;
  QTimer* debounce_;
  int merge_key_ = 0;
  bool open_ = false;  // the undo macro is open
};

}  // namespace zoo::ui
