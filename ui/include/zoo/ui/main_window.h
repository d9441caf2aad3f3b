#pragma once
// The editor's main window: menus (File, Edit, View, Help), a toolbar, the status bar (mouse mode, axis,
// solve time / fps during a drag, mesh statistics), the viewport in the centre and the joint tree dock.
// It owns the Document; the viewport and the panels observe the document only.
//
// The rig (pseudo mesh + bone-heat weights) is built off the GUI thread by a RigBuilder after every
// skeleton change, with a progress bar and a Cancel button in the status bar; until it is installed, a
// drag moves only the control points.
//
// File ▸ Export… (Ctrl+E) exports the document's animation (Document::to_project with the rig in use, whose
// cached weights the export reuses) through an ExportDialog (export_dialog.h) and an ExportRunner off the GUI
// thread, with a progress dialog and Cancel; errors become a dialog naming the problem, success a status-bar
// message with the file and the frame count.
//
// Persistence (QSettings "ZooWorld/ZooWorld"): window geometry and dock/toolbar state, the recent files,
// the display preferences. Errors from the core (zoo::Error) become a dialog naming the problem; the
// document is left as it was.
#include <QMainWindow>
#include <QMessageBox>
#include <functional>

class QAction;
class QActionGroup;
class QLabel;
class QMenu;
class QProgressBar;
class QToolButton;
class QTimer;
class QProgressDialog;

namespace zoo {
class Rig;
struct ExportOptions;
}

class QDockWidget;

namespace zoo::ui {

class Document;
class Viewport;
class JointTreePanel;
class PseudoMeshPanel;
class RigBuilder;
class ExportDialog;
class ExportRunner;
class TimelinePanel;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  Document* document() const { return doc_; }
  Viewport* viewport() const { return viewport_; }
  JointTreePanel* joint_panel() const { return joints_; }
  /// The timeline / dope sheet in the bottom dock ("TimelineDock").
  TimelinePanel* timeline() const { return timeline_; }

  /// Opens a mesh (a new document) or imports a skeleton file (.txt, .out), by extension. On an error
  /// shows it (see set_error_handler) and returns false; the document is unchanged.
  bool open_file(const QString& path);
  /// New document from a mesh file. Asks first if there are unsaved changes.
  bool open_mesh(const QString& path);
  /// Imports a skeleton into the current document (one undo step).
  bool import_skeleton(const QString& path);

  /// The background rig builder (tests wait on its signals).
  RigBuilder* rig_builder() const { return rig_builder_; }
  /// True when the document's engine poses with a rig built for its current mesh and skeleton.
  bool has_rig() const;
  /// Starts building the rig for the document's mesh and skeleton in the background if it has none
  /// (called after every skeleton change); `force` rebuilds even when there is one.
  void build_rig(bool force = false);

  /// Opens a .zoo project (a new document; asks first about unsaved changes) and builds its rig in the
  /// background from the project's settings and cached weights. A broken file shows a dialog naming the
  /// problem and leaves the document unchanged.
  bool open_project(const QString& path);
  /// File ▸ Save: to the project's file, or Save As when it has none. Errors → dialog, nothing changes.
  bool save();
  /// File ▸ Save As: asks for a path (see set_save_path_handler), then saves there.
  bool save_as();
  bool save_to(const QString& path);
  /// Tests: answers Save As's file dialog (given the suggested path; empty = cancel).
  void set_save_path_handler(std::function<QString(const QString& suggestion)> handler);

  /// File ▸ Export…: checks there is an animation (else a dialog says so), asks with an ExportDialog (see
  /// set_export_dialog_handler) and starts the export in the background. Returns true if an export started.
  bool export_animation_dialog();
  /// Starts exporting the document's animation with `options` (no dialog). Shows a dialog naming the problem
  /// and returns false when there is nothing to export (no mesh file, no skeleton, no animation) or an export
  /// is already running.
  bool start_export(const ExportOptions& options);
  /// The background exporter (tests wait on its signals).
  ExportRunner* export_runner() const { return export_runner_; }
  /// Tests: fills in / answers the export dialog instead of exec() (true = Export, false = Cancel).
  void set_export_dialog_handler(std::function<bool(ExportDialog& dialog)> handler);

  /// Autosave (every minute while modified): the document as a project in the recovery file. Returns
  /// whether it wrote one.
  bool autosave();
  /// At start-up: if a recovery file is there (the last session did not close cleanly), asks whether to
  /// recover it (see set_recovery_handler) and opens it as modified work. Returns true if recovered.
  bool offer_recovery();
  bool has_recovery() const;
  void discard_recovery();
  /// The recovery file (default: AppDataLocation/recovery.zoo); tests point it elsewhere.
  QString recovery_file() const;
  void set_recovery_file(const QString& path);
  void set_recovery_handler(std::function<bool(const QString& text)> handler);

  QStringList recent_files() const;
  /// Action by object name ("actionShowSurface", ...), for tests and scripting.
  QAction* action(const QString& object_name) const;

  /// Where error messages go: by default a QMessageBox::critical; tests install a recorder.
  void set_error_handler(std::function<void(const QString& title, const QString& text)> handler);
  /// Answers the "unsaved changes" question: by default a QMessageBox; tests install an answer.
  void set_unsaved_changes_handler(std::function<QMessageBox::StandardButton(const QString& text)> handler);

  /// True if the document may be replaced / the window closed (asks when there are unsaved changes).
  bool confirm_discard();

  // ---- skeleton edit mode / pseudo-mesh editing (issue 4, deliverables 5 and 6) ----
  PseudoMeshPanel* pseudo_panel() const { return pseudo_panel_; }
  /// File ▸ Export Skeleton…: writes the skeleton in the original's text format (atomic). Errors → dialog.
  bool export_skeleton(const QString& path);
  /// Tests: answers Export Skeleton's file dialog (given the suggestion; empty = cancel).
  void set_export_skeleton_path_handler(std::function<QString(const QString& suggestion)> handler);
  /// After a pseudo edit (δ, per-bone δ, vertex offset): rebuilds the rig's pseudo mesh at once with the
  /// current rig's weights (milliseconds: shown live), or the whole rig in the background if there is none.
  void refresh_pseudo_mesh();

 protected:
  void closeEvent(QCloseEvent* e) override;
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;

 private:
  void create_actions();
  void create_menus();
  void create_toolbar();
  void create_status_bar();
  void sync_from_document();
  void update_title();
  void update_mesh_info();
  void add_recent(const QString& path);
  void rebuild_recent_menu();
  void read_settings();
  void write_settings() const;
  void show_error(const QString& title, const QString& text);
  void show_shortcuts();
  void show_about();
  void new_from_mesh_dialog();
  void open_dialog();
  void import_skeleton_dialog();
  void build_project_rig();
  const Rig* current_rig() const;
  void on_rig_progress(double fraction, const QString& stage);
  void on_rig_finished(double seconds);
  void on_rig_stopped(const QString& text);
  void on_export_ended();

  Document* doc_;
  Viewport* viewport_;
  JointTreePanel* joints_;
  TimelinePanel* timeline_ = nullptr;
  QDockWidget* timeline_dock_ = nullptr;
  PseudoMeshPanel* pseudo_panel_ = nullptr;
  QLabel* edit_label_ = nullptr;
  std::function<QString(const QString&)> export_skeleton_path_handler_;
  void export_skeleton_dialog();
  void set_parent_dialog();
  QMenu* recent_menu_ = nullptr;
  QActionGroup* mode_group_ = nullptr;
  QActionGroup* axis_group_ = nullptr;
  QActionGroup* up_group_ = nullptr;
  QLabel* mode_label_ = nullptr;
  QLabel* axis_label_ = nullptr;
  QLabel* stats_label_ = nullptr;
  QLabel* info_label_ = nullptr;
  RigBuilder* rig_builder_ = nullptr;
  QProgressBar* rig_progress_ = nullptr;
  QToolButton* rig_cancel_ = nullptr;
  std::function<void(const QString&, const QString&)> error_handler_;
  std::function<QMessageBox::StandardButton(const QString&)> unsaved_handler_;
  std::function<QString(const QString&)> save_path_handler_;
  std::function<bool(const QString&)> recovery_handler_;
  QString recovery_path_;
  QTimer* autosave_timer_ = nullptr;
  QString last_dir_;
  ExportRunner* export_runner_ = nullptr;
  QProgressDialog* export_progress_ = nullptr;
  std::function<bool(ExportDialog&)> export_dialog_handler_;
};

}  // namespace zoo::ui
