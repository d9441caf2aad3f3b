#pragma once
// Every question the editor asks the user, behind one interface: the main window and its controllers ask
// through a Prompts object, never a QMessageBox or a QFileDialog directly. DialogPrompts asks with the real
// dialogs; tests install their own answers (tests/ui/ui_test_support.h, ScriptedPrompts).
#include <QString>

class QWidget;

namespace zoo::ui {

class ExportDialog;
class GaitDialog;

/// The answer to "the document has unsaved changes".
enum class UnsavedAnswer { Save, Discard, Cancel };

class Prompts {
 public:
  virtual ~Prompts() = default;
  /// An error the user must see (a file that cannot be read, an export that failed): title and message.
  virtual void error(const QString& title, const QString& text) = 0;
  /// The document has unsaved changes (`text` says which): save them first, discard them, or cancel.
  virtual UnsavedAnswer unsaved_changes(const QString& text) = 0;
  /// Where to save the project (Save As); empty: cancelled.
  virtual QString save_project_path(const QString& suggestion) = 0;
  /// Where to write the skeleton (File ▸ Export Skeleton); empty: cancelled.
  virtual QString export_skeleton_path(const QString& suggestion) = 0;
  /// Recover the autosaved work `text` describes?
  virtual bool recover(const QString& text) = 0;
  /// Shows the export dialog (filled with defaults); true: Export, false: Cancel.
  virtual bool export_options(ExportDialog& dialog) = 0;
  /// Shows the gait dialog (it previews on the document while open); true: OK, false: Cancel.
  virtual bool gait_options(GaitDialog& dialog) = 0;
};

/// The real dialogs, parented to `parent`.
class DialogPrompts final : public Prompts {
 public:
  explicit DialogPrompts(QWidget* parent) : parent_(parent) {}
  void error(const QString& title, const QString& text) override;
  UnsavedAnswer unsaved_changes(const QString& text) override;
  QString save_project_path(const QString& suggestion) override;
  QString export_skeleton_path(const QString& suggestion) override;
  bool recover(const QString& text) override;
  bool export_options(ExportDialog& dialog) override;
  bool gait_options(GaitDialog& dialog) override;

 private:
  QWidget* parent_;
};

}  // namespace zoo::ui
