#pragma once
// The pseudo-mesh panel (a dock): the global δ (0 shows "auto", i.e.
// default_pseudo_delta), the selected bone's δ override with a reset, and the count of hand-moved pseudo
// vertices with a reset. It reads the Document and calls its edit functions (each change one undo step);
// the editor rebuilds the rig's pseudo mesh right away (MainWindow), so the P wireframe follows live.
// Spin boxes commit on Enter, focus-out or an arrow step (no keyboard tracking): typing "0.05" is one step.
#include <QDockWidget>

class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace zoo::ui {

class Document;

class PseudoMeshPanel : public QDockWidget {
  Q_OBJECT

 public:
  explicit PseudoMeshPanel(Document* doc, QWidget* parent = nullptr);

  QDoubleSpinBox* global_delta_box() const { return global_; }
  QDoubleSpinBox* bone_delta_box() const { return bone_; }
  QPushButton* reset_bone_button() const { return reset_bone_; }
  QPushButton* reset_offsets_button() const { return reset_offsets_; }
  /// The bone the per-bone row edits: the bone ending at the selected joint (for the root: its first
  /// child's bone); -1 for none.
  int current_bone() const;

 private:
  void refresh();

  Document* doc_;
  QDoubleSpinBox* global_;
  QLabel* auto_label_;
  QLabel* bone_label_;
  QDoubleSpinBox* bone_;
  QPushButton* reset_bone_;
  QLabel* offsets_label_;
  QPushButton* reset_offsets_;
  bool syncing_ = false;
};

}  // namespace zoo::ui
