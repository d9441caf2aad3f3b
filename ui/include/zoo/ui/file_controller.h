#pragma once
// The editor's file flows (the Tiled DocumentManager pattern): open a mesh, a project or a skeleton (by
// extension), save / save as, the unsaved-changes question, autosave and recovery, the recent-files list,
// skeleton export. It works on the window's Document and asks the user only through Prompts (prompts.h);
// it tells the window what happened by signals (a status text, a project opened: build its rig, the recent
// list changed).
//
// The unsaved-changes question comes after the new file was read and checked (a broken file is an error
// and the document stays, no question asked), says what changed (pose, keys, skeleton, ...) and offers
// Save / Discard / Cancel.
#include <QObject>
#include <QString>
#include <QStringList>
#include <functional>

namespace zoo {
class Rig;
}

namespace zoo::ui {

class Document;
class Prompts;

/// File kinds by extension (lower-cased): .zoo projects, skeleton text files, meshes the core reads.
bool is_project_file(const QString& path);
bool is_skeleton_file(const QString& path);
bool is_mesh_file(const QString& path);

class FileController : public QObject {
  Q_OBJECT

 public:
  /// `prompts` and `rig_in_use` are asked at each use (the window may replace its prompts; the rig changes).
  FileController(Document* doc, std::function<Prompts&()> prompts, std::function<const Rig*()> rig_in_use,
                 QObject* parent = nullptr);

  bool open_file(const QString& path);
  bool open_mesh(const QString& path);
  bool open_project(const QString& path);
  /// A rigged .glb / .gltf / .fbx / .dae (file_open_rigged.cpp): zoo::import_rigged + project_from_import into an
  /// untitled project that poses at once (its weights and its animation's keys); the surface is written beside
  /// the file as NAME.imported.off (a project refers to its mesh file). A file without a skin opens as a plain
  /// mesh (open_mesh); other faults (several skeletons, joints that are no tree, ...) are an error naming them.
  bool open_rigged(const QString& path);
  bool import_skeleton(const QString& path);
  bool save();
  bool save_as();
  bool save_to(const QString& path);
  bool export_skeleton(const QString& path);

  /// Dialog flows of the File menu (a file dialog, then the function above).
  void new_from_mesh_dialog(QWidget* parent);
  void open_dialog(QWidget* parent);
  void import_skeleton_dialog(QWidget* parent);
  void export_skeleton_dialog();

  /// True if the document may be replaced or the window closed: unmodified, or the user chose Discard, or
  /// Save and the save succeeded.
  bool confirm_discard();

  bool autosave();
  bool offer_recovery();
  bool has_recovery() const;
  void discard_recovery();
  QString recovery_file() const;
  void set_recovery_file(const QString& path) { recovery_path_ = path; }

  QStringList recent_files() const;
  void forget_recent(const QString& path);
  void clear_recent();
  const QString& last_dir() const { return last_dir_; }
  void set_last_dir(const QString& dir) { last_dir_ = dir; }

 Q_SIGNALS:
  void statusText(const QString& text, int timeout_ms);
  /// A project (or recovered work) was opened: its rig is to be built from the project's settings.
  void projectOpened();
  void recentFilesChanged();

 private:
  void add_recent(const QString& path);
  /// confirm_discard() during a load (the file was read and checked), with the normal cursor.
  bool ask_before_replace();
  /// Runs `load` (which throws zoo::Error naming the problem) with a wait cursor; an error goes to the
  /// prompts under `title`. Returns whether it succeeded.
  bool guarded(const QString& title, const QString& path, const std::function<void()>& load);

  Document* doc_;
  std::function<Prompts&()> prompts_;
  std::function<const Rig*()> rig_in_use_;
  QString recovery_path_;
  QString last_dir_;
};

}  // namespace zoo::ui
