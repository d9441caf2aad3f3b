#pragma once
// File ▸ Export…: checks there is an animation, asks for the options (ExportDialog through Prompts), and runs
// the export off the GUI thread (ExportRunner) on a snapshot of the document (Document::to_project with the
// rig in use, whose cached weights the worker reuses), with a non-modal progress dialog and Cancel. Errors go
// to the prompts; success is a status text naming the file and the frames.
#include <QObject>
#include <QPointer>
#include <functional>

class QAction;
class QProgressDialog;
class QWidget;

namespace zoo {
class Rig;
struct ExportOptions;
}  // namespace zoo

namespace zoo::ui {

class Document;
class ExportRunner;
class Prompts;

class ExportController : public QObject {
  Q_OBJECT

 public:
  /// `window` parents the dialogs; `export_action` is disabled while an export runs.
  ExportController(Document* doc, QWidget* window, QAction* export_action, std::function<Prompts&()> prompts,
                   std::function<const Rig*()> rig_in_use);

  /// The dialog flow; true if an export started.
  bool export_animation_dialog();
  /// Starts exporting with `options` (no dialog). False (and an error shown) when there is nothing to export
  /// or an export is already running.
  bool start_export(const ExportOptions& options);
  ExportRunner* runner() const { return runner_; }

 Q_SIGNALS:
  void statusText(const QString& text, int timeout_ms);

 private:
  void on_ended();

  Document* doc_;
  QWidget* window_;
  QAction* export_action_;
  std::function<Prompts&()> prompts_;
  std::function<const Rig*()> rig_in_use_;
  ExportRunner* runner_;
  QProgressDialog* progress_ = nullptr;
};

}  // namespace zoo::ui
