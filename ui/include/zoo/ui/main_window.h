#pragma once
// The editor's main window: menus (File, Edit, View, Help), a toolbar, the status bar (mouse mode, axis,
// solve time / fps during a drag, mesh statistics), the viewport in the centre and the joint tree dock.
// It owns the Document; the viewport and the panels observe the document only.
//
// The rig (pseudo mesh + bone-heat weights) is built off the GUI thread by the document's RigController after
// every skeleton change, with a progress bar and a Cancel button in the status bar; until it is installed, a
// drag moves only the control points.
//
// The window is thin: its actions and menus come from the key table (key_bindings.h, action_manager.h), the
// file flows (open, save, recovery, recent files) are a FileController's, File ▸ Export… an
// ExportController's, and every question to the user goes through one Prompts object (prompts.h).
//
// Persistence (QSettings "ZooWorld/ZooWorld"): window geometry and dock/toolbar state, the recent files,
// the display preferences.
#include <QMainWindow>
#include <QStringList>
#include <memory>

#include "zoo/ui/export_controller.h"
#include "zoo/ui/file_controller.h"
#include "zoo/ui/prompts.h"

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
}  // namespace zoo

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
class FileController;
class ExportController;
class SkeletonController;
class WeightsController;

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

  // ---- files (FileController, file_controller.h; these forward to it) ----
  /// Opens a project, a mesh (a new document) or imports a skeleton file (.txt, .out), by extension. On an
  /// error shows it (through prompts()) and returns false; the document is unchanged.
  bool open_file(const QString& path) { return files_->open_file(path); }
  /// New document from a mesh file: read and checked first, then the unsaved-changes question.
  bool open_mesh(const QString& path) { return files_->open_mesh(path); }
  /// Imports a skeleton into the current document (one undo step).
  bool import_skeleton(const QString& path) { return files_->import_skeleton(path); }
  /// Opens a .zoo project (a new document) and builds its rig in the background from the project's settings
  /// and cached weights. A broken file shows an error naming the problem and leaves the document unchanged.
  bool open_project(const QString& path) { return files_->open_project(path); }
  bool save() { return files_->save(); }
  bool save_as() { return files_->save_as(); }
  bool save_to(const QString& path) { return files_->save_to(path); }
  /// File ▸ Export Skeleton…: writes the skeleton in the original's text format (atomic). Errors → prompts.
  bool export_skeleton(const QString& path) { return files_->export_skeleton(path); }
  /// Autosave (every minute while modified): the document as a project in the recovery file.
  bool autosave() { return files_->autosave(); }
  /// At start-up: if a recovery file is there (the last session did not close cleanly), asks whether to
  /// recover it and opens it as modified work. Returns true if recovered.
  bool offer_recovery() { return files_->offer_recovery(); }
  bool has_recovery() const { return files_->has_recovery(); }
  void discard_recovery() { files_->discard_recovery(); }
  /// The recovery file (default: AppDataLocation/recovery.zoo); tests point it elsewhere.
  QString recovery_file() const { return files_->recovery_file(); }
  void set_recovery_file(const QString& path) { files_->set_recovery_file(path); }
  QStringList recent_files() const { return files_->recent_files(); }
  /// True if the document may be replaced / the window closed (asks when there are unsaved changes).
  bool confirm_discard() { return files_->confirm_discard(); }
  FileController* files() const { return files_; }

  // ---- export (ExportController, export_controller.h) ----
  /// File ▸ Export…: checks there is an animation, asks for the options and starts the export in the
  /// background. Returns true if an export started.
  bool export_animation_dialog() { return exports_->export_animation_dialog(); }
  /// Animation ▸ Generate Gait…: the dialog (through the prompts) with its live preview; true on OK.
  bool generate_gait_dialog();
  /// Starts exporting the document's animation with `options` (no dialog).
  bool start_export(const ExportOptions& options) { return exports_->start_export(options); }
  /// The background exporter (tests wait on its signals).
  ExportRunner* export_runner() const { return exports_->runner(); }

  // ---- the rig ----
  /// The document's background rig builder (tests wait on its signals; RigController::builder).
  RigBuilder* rig_builder() const;
  /// True when the document poses with a rig (one built for its current mesh and skeleton).
  bool has_rig() const;

  /// Every question the window asks (errors, unsaved changes, file names, recovery, the export dialog).
  /// Default: DialogPrompts (real dialogs); tests install their own. nullptr restores the dialogs.
  void set_prompts(std::unique_ptr<Prompts> prompts);
  Prompts& prompts() const { return *prompts_; }

  /// Action by object name ("actionShowSurface", ...), for tests and scripting.
  QAction* action(const QString& object_name) const;
  PseudoMeshPanel* pseudo_panel() const { return pseudo_panel_; }
  /// The Weights menu and the Weight Paint panel (weights_controller.h).
  WeightsController* weights() const { return weights_; }

 protected:
  void closeEvent(QCloseEvent* e) override;
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;

 private:
  void create_actions();
  void create_menus();
  void create_toolbar();
  void create_status_bar();
  /// View ▸ Onion Skin Settings: ghosts before / after and their spacing (turns the onion skin on).
  void onion_settings_dialog();
  void sync_from_document();
  void update_title();
  void update_mesh_info();
  void rebuild_recent_menu();
  void read_settings();
  void write_settings() const;
  void set_parent_dialog();
  void on_rig_build_started();
  QString building_message() const;
  void on_rig_progress(double fraction, const QString& stage);
  void on_rig_finished(double seconds);
  void on_rig_stopped(const QString& text);

  Document* doc_;
  Viewport* viewport_;
  JointTreePanel* joints_;
  TimelinePanel* timeline_ = nullptr;
  QDockWidget* timeline_dock_ = nullptr;
  PseudoMeshPanel* pseudo_panel_ = nullptr;
  std::unique_ptr<Prompts> prompts_;
  FileController* files_ = nullptr;
  ExportController* exports_ = nullptr;
  SkeletonController* skeletons_ = nullptr;
  WeightsController* weights_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QActionGroup* mode_group_ = nullptr;
  QActionGroup* axis_group_ = nullptr;
  QActionGroup* forward_group_ = nullptr;
  QActionGroup* up_group_ = nullptr;
  QLabel* edit_label_ = nullptr;
  QLabel* mode_label_ = nullptr;
  QLabel* axis_label_ = nullptr;
  QLabel* stats_label_ = nullptr;
  QLabel* info_label_ = nullptr;
  QProgressBar* rig_progress_ = nullptr;
  QToolButton* rig_cancel_ = nullptr;
  QTimer* autosave_timer_ = nullptr;
};

}  // namespace zoo::ui
