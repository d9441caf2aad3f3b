#pragma once
// File ▸ Export… (Ctrl+E): the dialog that asks how to export the document's animation, and the runner that
// exports it off the GUI thread.
//
// ExportDialog: format (glTF binary, glTF + .bin, FBX, OBJ / PLY sequence), output path with Browse… (a
// QFileDialog filtered to the format; its folder is remembered in QSettings "export/lastDir"), frame range
// (default: the clip's) and fps (default: the clip's). Changing the format changes the path's extension;
// options() appends the format's extension when the path has another one.
//
// ExportRunner: runs zoo::export_project_animation (zoo/export_project.h, the same export as `zooworld-cli
// export`) on a worker thread for a project snapshot (Document::to_project, taken on the GUI thread, so later
// edits do not race with the export). progress() arrives on the GUI thread (whole percents), then exactly one of
// finished() / failed() / cancelled(). cancel() makes the export's ProgressCallback return false, so the core
// throws zoo::Cancelled at its next check (every baked frame, the writers' stages); the writers are atomic, so a
// cancelled or failed export leaves no file and an existing file at the path untouched. The destructor cancels
// and waits. The rig is rebuilt in the worker from the project's cached weights (the live rig's, put in the
// project by to_project(rig)): the mesh is read again and no bone heat runs; the editor's rig is never touched
// from the worker.
#include <QDialog>

#include "zoo/ui/background_job.h"
#include <QObject>
#include <QString>
#include <atomic>
#include <functional>
#include <memory>

#include "zoo/animation.h"
#include "zoo/export_project.h"
#include "zoo/project.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QThread;

namespace zoo::ui {

class ExportDialog : public QDialog {
  Q_OBJECT

 public:
  /// @param[in] clip            the animation to export (frame range and fps defaults)
  /// @param[in] suggested_path  initial output path (its extension picks the initial format if it is one;
  ///                            empty: the last export folder + "animation.glb")
  ExportDialog(const AnimationClip& clip, const QString& suggested_path, QWidget* parent = nullptr);

  /// What the user chose (path with the format's extension).
  ExportOptions options() const;

  ExportFormat format() const;
  void set_format(ExportFormat format);
  QString path() const;
  void set_path(const QString& path);
  void set_frame_range(int first, int last);
  void set_fps(double fps);
  /// The project's surface refinement (0: off): options() refines the stored surfaces of OBJ / PLY sequences
  /// and the .pc2 point cache by this many iterations per frame; the dialog says that glTF / FBX stay skinned.
  void set_refine_iterations(int iterations);

  /// Tests: answers Browse…'s file dialog (given the current path; empty = cancel).
  void set_browse_handler(std::function<QString(const QString& current)> handler) {
    browse_handler_ = std::move(handler);
  }
  /// Browse…: asks for the output file and remembers its folder.
  void browse();

  /// The file-dialog filter of a format ("glTF binary (*.glb)").
  static QString filter_of(ExportFormat format);

  /// Export: closes the dialog, or (empty path, first frame after the last) says why and stays open.
  void accept() override;

 private:
  QComboBox* format_ = nullptr;
  QLineEdit* path_ = nullptr;
  QPushButton* browse_ = nullptr;
  QSpinBox* first_ = nullptr;
  QSpinBox* last_ = nullptr;
  QDoubleSpinBox* fps_ = nullptr;
  QLabel* problem_ = nullptr;
  QLabel* refine_note_ = nullptr;
  int refine_iterations_ = 0;
  void update_refine_note();
  std::function<QString(const QString&)> browse_handler_;
};

class ExportRunner : public QObject {
  Q_OBJECT

 public:
  explicit ExportRunner(QObject* parent = nullptr);
  ~ExportRunner() override;

  /// Starts exporting `project` (copied) with `options`; `project_path` names it in messages and gives the
  /// default scene name. Ignored (returns false) while an export runs.
  bool start(const Project& project, const QString& project_path, const ExportOptions& options);
  /// Asks the running export to stop (cancelled() follows unless it already finished); no-op when idle.
  void cancel();
  bool running() const;
  /// The report of the last finished export.
  const ExportReport& last_report() const { return report_; }
  /// Blocks until the worker thread ended (tests; the destructor).
  void wait_for_worker();
  /// Tests: the worker's progress callback returns false (cancels) once the export reaches `fraction`
  /// (deterministic, unlike a cancel() racing the worker). Negative: off.
  void set_cancel_at_for_testing(double fraction) { cancel_at_ = fraction; }
  /// Tests: the worker waits at its first progress report at or beyond `fraction` until cancel() is called
  /// (at most a minute), so a test's Cancel always comes while the export runs. Negative: off.
  void set_hold_at_for_testing(double fraction) { hold_at_ = fraction; }

 Q_SIGNALS:
  void progress(double fraction, const QString& stage);
  /// last_report() holds what was written.
  void finished();
  /// The message names the problem (no animation, an unknown joint, a folder that does not exist, ...).
  void failed(const QString& message);
  void cancelled();

 private:
  BackgroundJob* job_;  // the shared worker machinery (background_job.h)
  double cancel_at_ = -1;
  double hold_at_ = -1;
  ExportReport report_;
};

}  // namespace zoo::ui
