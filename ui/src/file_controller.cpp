#include "zoo/ui/file_controller.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QSettings>
#include <QStandardPaths>

#include "zoo/error.h"
#include "zoo/mesh_io.h"
#include "zoo/project.h"
#include "zoo/rig_import.h"
#include "zoo/ui/document.h"
#include "zoo/ui/prompts.h"

namespace zoo::ui {
namespace {

constexpr int kMaxRecent = 10;

QSettings settings() { return QSettings(QStringLiteral("ZooWorld"), QStringLiteral("ZooWorld")); }

QString mesh_filter() {
  return QObject::tr("Meshes (*.off *.obj *.ply *.stl *.om *.fbx *.gltf *.glb *.dae *.3ds *.blend *.x);;All files (*)");
}

QString skeleton_filter() { return QObject::tr("Skeletons (*.txt *.out *.skel);;All files (*)"); }

QString open_filter() {
  return QObject::tr(
      "Projects and meshes (*.zoo *.off *.obj *.ply *.stl *.om *.fbx *.gltf *.glb *.dae *.3ds *.blend *.x);;"
      "ZooWorld projects (*.zoo);;All files (*)");
}

/// The autosave file (one per user; the editor offers it back at start-up if it was not closed cleanly).
QString default_recovery_path() {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  QDir().mkpath(dir);
  return dir + QStringLiteral("/recovery.zoo");
}

/// Restores the cursor on every way out of a load.
struct WaitCursor {
  WaitCursor() { QApplication::setOverrideCursor(Qt::WaitCursor); }
  ~WaitCursor() { QApplication::restoreOverrideCursor(); }
};

/// The plain cursor while the user is asked something in the middle of a load.
struct NormalCursor {
  NormalCursor() { QApplication::restoreOverrideCursor(); }
  ~NormalCursor() { QApplication::setOverrideCursor(Qt::WaitCursor); }
};

}  // namespace

bool is_skeleton_file(const QString& path) {
  const QString ext = QFileInfo(path).suffix().toLower();
  return ext == QLatin1String("txt") || ext == QLatin1String("out") || ext == QLatin1String("skel");
}

bool is_mesh_file(const QString& path) {
  return can_read_mesh_extension(QFileInfo(path).suffix().toLower().toStdString());
}

bool is_project_file(const QString& path) { return QFileInfo(path).suffix().toLower() == QLatin1String("zoo"); }

FileController::FileController(Document* doc, std::function<Prompts&()> prompts, std::function<const Rig*()> rig_in_use,
                               QObject* parent)
    : QObject(parent), doc_(doc), prompts_(std::move(prompts)), rig_in_use_(std::move(rig_in_use)) {
  last_dir_ = settings().value(QStringLiteral("lastDirectory")).toString();
}

bool FileController::guarded(const QString& title, const QString& path, const std::function<void()>& load) {
  try {
    WaitCursor wait;
    load();
  } catch (const zoo::Error& e) {
    prompts_().error(title, QString::fromStdString(e.what()));
    return false;
  } catch (const std::exception& e) {
    prompts_().error(title, tr("%1: %2").arg(path, QString::fromStdString(e.what())));
    return false;
  }
  return true;
}

// ---- the unsaved-changes question --------------------------------------------------------------------------

bool FileController::confirm_discard() {
  if (!doc_->is_modified()) return true;
  const QStringList what = doc_->unsaved_changes();
  const QString text =
      tr("'%1' has unsaved changes%2.\n\nSave them first?")
          .arg(doc_->display_name(), what.isEmpty() ? QString() : tr(" (%1)").arg(what.join(QStringLiteral(", "))));
  switch (prompts_().unsaved_changes(text)) {
    case UnsavedAnswer::Save: return save();
    case UnsavedAnswer::Discard: return true;
    case UnsavedAnswer::Cancel: break;
  }
  return false;
}

bool FileController::ask_before_replace() {
  const NormalCursor normal;
  return confirm_discard();
}

// ---- open ------------------------------------------------------------------------------------------------

bool FileController::open_file(const QString& path) {
  if (is_project_file(path)) return open_project(path);
  if (is_skeleton_file(path)) return import_skeleton(path);
  if (is_rigged_import_extension(QFileInfo(path).suffix().toLower().toStdString())) return open_rigged(path);
  return open_mesh(path);
}

bool FileController::open_mesh(const QString& path) {
  QElapsedTimer t;
  t.start();
  bool replaced = false;
  // The file is read and checked first; the question comes only when it can replace the document.
  const auto ask = [this] { return ask_before_replace(); };
  if (!guarded(tr("Cannot open mesh"), path, [&] { replaced = doc_->open_mesh_file(path, ask); })) return false;
  if (!replaced) return false;
  last_dir_ = QFileInfo(path).absolutePath();
  add_recent(QFileInfo(path).absoluteFilePath());
  Q_EMIT statusText(tr("Opened %1 (%2 vertices) in %3 s — import a skeleton with Ctrl+I")
                        .arg(QFileInfo(path).fileName(), QLocale().toString(doc_->mesh().vertex_count()))
                        .arg(static_cast<double>(t.elapsed()) / 1000.0, 0, 'f', 2),
                    8000);
  return true;
}

bool FileController::open_project(const QString& path) {
  QElapsedTimer t;
  t.start();
  std::vector<std::string> warnings;
  bool replaced = false;
  const auto ask = [this] { return ask_before_replace(); };
  if (!guarded(tr("Cannot open project"), path, [&] { replaced = doc_->open_project_file(path, &warnings, ask); }))
    return false;
  if (!replaced) return false;
  last_dir_ = QFileInfo(path).absolutePath();
  add_recent(QFileInfo(path).absoluteFilePath());
  Q_EMIT projectOpened();
  QString text =
      tr("Opened %1 in %2 s").arg(QFileInfo(path).fileName()).arg(static_cast<double>(t.elapsed()) / 1000.0, 0, 'f', 2);
  if (!warnings.empty()) text += QStringLiteral(" — ") + QString::fromStdString(warnings.front());
  Q_EMIT statusText(text, 10000);
  return true;
}

bool FileController::import_skeleton(const QString& path) {
  if (!doc_->has_mesh()) {
    prompts_().error(tr("Cannot import skeleton"), tr("Open a mesh first: a skeleton is placed inside a mesh."));
    return false;
  }
  if (!guarded(tr("Cannot import skeleton"), path, [&] { doc_->import_skeleton_file(path); })) return false;
  last_dir_ = QFileInfo(path).absolutePath();
  Q_EMIT statusText(tr("Imported %1 joints from %2 — click a joint, C makes it a control point, M to move it")
                        .arg(doc_->joint_count())
                        .arg(QFileInfo(path).fileName()),
                    8000);
  return true;
}

void FileController::new_from_mesh_dialog(QWidget* parent) {
  const QString path = QFileDialog::getOpenFileName(parent, tr("New from Mesh"), last_dir_, mesh_filter());
  if (!path.isEmpty()) open_mesh(path);
}

void FileController::open_dialog(QWidget* parent) {
  const QString path = QFileDialog::getOpenFileName(parent, tr("Open"), last_dir_, open_filter());
  if (!path.isEmpty()) open_file(path);
}

void FileController::import_skeleton_dialog(QWidget* parent) {
  const QString path = QFileDialog::getOpenFileName(parent, tr("Import Skeleton"), last_dir_, skeleton_filter());
  if (!path.isEmpty()) import_skeleton(path);
}

// ---- save ------------------------------------------------------------------------------------------------

bool FileController::save() {
  if (doc_->project_path().isEmpty()) return save_as();
  return save_to(doc_->project_path());
}

bool FileController::save_as() {
  QString suggestion = doc_->project_path();
  if (suggestion.isEmpty() && !doc_->mesh_path().isEmpty())
    suggestion = QFileInfo(doc_->mesh_path()).absolutePath() + QLatin1Char('/') +
                 QFileInfo(doc_->mesh_path()).completeBaseName() + QStringLiteral(".zoo");
  QString path = prompts_().save_project_path(suggestion);
  if (path.isEmpty()) return false;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".zoo");
  return save_to(path);
}

bool FileController::save_to(const QString& path) {
  try {
    doc_->save_project_file(path, rig_in_use_());
  } catch (const std::exception& e) {
    prompts_().error(tr("Cannot save project"), QString::fromStdString(e.what()));
    return false;
  }
  add_recent(QFileInfo(path).absoluteFilePath());
  discard_recovery();
  Q_EMIT statusText(tr("Saved %1").arg(QFileInfo(path).fileName()), 5000);
  return true;
}

bool FileController::export_skeleton(const QString& path) {
  try {
    doc_->export_skeleton_file(path);
  } catch (const std::exception& e) {
    prompts_().error(tr("Cannot export skeleton"), QString::fromStdString(e.what()));
    return false;
  }
  Q_EMIT statusText(tr("Exported %1 joints to %2").arg(doc_->joint_count()).arg(QFileInfo(path).fileName()), 5000);
  return true;
}

void FileController::export_skeleton_dialog() {
  if (!doc_->has_skeleton()) return;
  QString suggestion = doc_->skeleton_path();
  if (suggestion.isEmpty() || !suggestion.endsWith(QStringLiteral(".txt")))
    suggestion = (last_dir_.isEmpty() ? QDir::homePath() : last_dir_) + QStringLiteral("/skeleton.txt");
  QString path = prompts_().export_skeleton_path(suggestion);
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".txt");
  export_skeleton(path);
}

// ---- autosave and recovery -------------------------------------------------------------------------------

QString FileController::recovery_file() const {
  return recovery_path_.isEmpty() ? default_recovery_path() : recovery_path_;
}

bool FileController::autosave() {
  if (!doc_->is_modified() || !doc_->has_skeleton() || doc_->mesh_path().isEmpty()) return false;
  try {
    doc_->write_project_copy(recovery_file(), rig_in_use_());
  } catch (const std::exception& e) {
    Q_EMIT statusText(tr("Autosave failed: %1").arg(QString::fromStdString(e.what())), 8000);
    return false;
  }
  settings().setValue(QStringLiteral("recovery/project"), doc_->project_path());
  return true;
}

void FileController::discard_recovery() {
  const QString f = recovery_file();
  QFile::remove(f);
  for (const std::string& sidecar : weights_sidecar_files(f.toStdString()))
    QFile::remove(QString::fromStdString(sidecar));
}

bool FileController::has_recovery() const { return QFileInfo::exists(recovery_file()); }

bool FileController::offer_recovery() {
  if (!has_recovery()) return false;
  const QString original = settings().value(QStringLiteral("recovery/project")).toString();
  const QString text = tr("ZooWorld did not close cleanly last time. Recover the autosaved work%1?")
                           .arg(original.isEmpty() ? QString() : tr(" on %1").arg(QFileInfo(original).fileName()));
  if (!prompts_().recover(text)) {
    discard_recovery();
    return false;
  }
  if (!guarded(tr("Cannot recover"), recovery_file(), [&] { doc_->open_project_file(recovery_file()); })) {
    discard_recovery();
    return false;
  }
  doc_->set_project_path(original);  // Save writes where the work came from (or asks for a name)
  doc_->mark_modified();
  Q_EMIT projectOpened();
  Q_EMIT statusText(tr("Recovered the autosaved work — save it to keep it"), 8000);
  return true;
}

// ---- recent files ----------------------------------------------------------------------------------------

QStringList FileController::recent_files() const {
  return settings().value(QStringLiteral("recentFiles")).toStringList();
}

void FileController::add_recent(const QString& path) {
  QSettings s = settings();
  QStringList list = s.value(QStringLiteral("recentFiles")).toStringList();
  list.removeAll(path);
  list.prepend(path);
  while (list.size() > kMaxRecent) list.removeLast();
  s.setValue(QStringLiteral("recentFiles"), list);
  s.setValue(QStringLiteral("lastDirectory"), last_dir_);
  Q_EMIT recentFilesChanged();
}

void FileController::forget_recent(const QString& path) {
  QSettings s = settings();
  QStringList l = s.value(QStringLiteral("recentFiles")).toStringList();
  l.removeAll(path);
  s.setValue(QStringLiteral("recentFiles"), l);
  Q_EMIT recentFilesChanged();
}

void FileController::clear_recent() {
  settings().remove(QStringLiteral("recentFiles"));
  Q_EMIT recentFilesChanged();
}

}  // namespace zoo::ui
