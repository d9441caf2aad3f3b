#pragma once
// The editor's main window: menus (File, Edit, View, Help), a toolbar, the status bar (mouse mode, axis,
// solve time / fps during a drag, mesh statistics), the viewport in the centre and the joint tree dock.
// It owns the Document; the viewport and the panels observe the document only.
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

namespace zoo::ui {

class Document;
class Viewport;
class JointTreePanel;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  Document* document() const { return doc_; }
  Viewport* viewport() const { return viewport_; }
  JointTreePanel* joint_panel() const { return joints_; }

  /// Opens a mesh (a new document) or imports a skeleton file (.txt, .out), by extension. On an error
  /// shows it (see set_error_handler) and returns false; the document is unchanged.
  bool open_file(const QString& path);
  /// New document from a mesh file. Asks first if there are unsaved changes.
  bool open_mesh(const QString& path);
  /// Imports a skeleton into the current document (one undo step).
  bool import_skeleton(const QString& path);

  QStringList recent_files() const;
  /// Action by object name ("actionShowSurface", ...), for tests and scripting.
  QAction* action(const QString& object_name) const;

  /// Where error messages go: by default a QMessageBox::critical; tests install a recorder.
  void set_error_handler(std::function<void(const QString& title, const QString& text)> handler);
  /// Answers the "unsaved changes" question: by default a QMessageBox; tests install an answer.
  void set_unsaved_changes_handler(std::function<QMessageBox::StandardButton(const QString& text)> handler);

  /// True if the document may be replaced / the window closed (asks when there are unsaved changes).
  bool confirm_discard();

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

  Document* doc_;
  Viewport* viewport_;
  JointTreePanel* joints_;
  QMenu* recent_menu_ = nullptr;
  QActionGroup* mode_group_ = nullptr;
  QActionGroup* axis_group_ = nullptr;
  QActionGroup* up_group_ = nullptr;
  QLabel* mode_label_ = nullptr;
  QLabel* axis_label_ = nullptr;
  QLabel* stats_label_ = nullptr;
  QLabel* info_label_ = nullptr;
  std::function<void(const QString&, const QString&)> error_handler_;
  std::function<QMessageBox::StandardButton(const QString&)> unsaved_handler_;
  QString last_dir_;
};

}  // namespace zoo::ui
