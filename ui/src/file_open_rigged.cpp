// FileController::open_rigged (file_controller.h): File ▸ Open of a rigged glTF / FBX / Collada asset.
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QLocale>
#include <QStandardPaths>

#include "zoo/error.h"
#include "zoo/mesh_io.h"
#include "zoo/project.h"
#include "zoo/rig_import.h"
#include "zoo/ui/document.h"
#include "zoo/ui/file_controller.h"

namespace zoo::ui {
namespace {

bool same_mesh(const Mesh& a, const Mesh& b) {
  return a.V.rows() == b.V.rows() && a.F.rows() == b.F.rows() && a.V == b.V && a.F == b.F;
}

/// Where the imported surface goes: NAME.imported.off beside the asset (reused when it holds exactly this
/// surface, else NAME.imported-2.off, ...); an unwritable folder: the application's data folder.
QString imported_mesh_path(const QString& asset, const Mesh& surface) {
  const QFileInfo fi(asset);
  QStringList dirs{fi.absolutePath()};
  const QString data = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/imports");
  dirs << data;
  for (const QString& dir : dirs) {
    if (dir == data) QDir().mkpath(dir);
    if (!QFileInfo(dir).isWritable()) continue;
    for (int k = 1; k <= 100; ++k) {
      const QString name = fi.completeBaseName() +
                           (k == 1 ? QStringLiteral(".imported") : QStringLiteral(".imported-%1").arg(k)) +
                           QStringLiteral(".off");
      const QString path = dir + QLatin1Char('/') + name;
      if (!QFileInfo::exists(path)) return path;
      try {
        if (same_mesh(read_mesh(path.toStdString()), surface)) return path;
      } catch (const zoo::Error&) {
        // not ours: try the next name
      }
    }
  }
  throw IoError(asset.toStdString() + ": no writable place for its surface (NAME.imported.off beside it)");
}

}  // namespace

bool FileController::open_rigged(const QString& path) {
  QElapsedTimer t;
  t.start();
  RigImport r;
  bool no_skin = false;
  const QString title = tr("Cannot open rigged asset");
  if (!guarded(title, path, [&] {
        try {
          r = import_rigged(path.toStdString());
        } catch (const ParseError& e) {
          // A mesh without a skin is an ordinary mesh: open its geometry (rig_import's "has no skin" fault).
          if (std::string(e.what()).find("has no skin") == std::string::npos) throw;
          no_skin = true;
        }
      }))
    return false;
  if (no_skin) return open_mesh(path);

  bool replaced = false;
  std::vector<std::string> warnings = r.report.warnings;
  QString mesh_path;
  const auto ask = [this] { return ask_before_replace(); };
  if (!guarded(title, path, [&] {
        mesh_path = imported_mesh_path(path, r.surface);
        if (!QFileInfo::exists(mesh_path)) write_mesh(mesh_path.toStdString(), r.surface);
        Mesh m = read_mesh(mesh_path.toStdString());
        if (!same_mesh(m, r.surface))
          throw IoError(mesh_path.toStdString() + ": the imported surface did not read back as written");
        Project p = project_from_import(r, mesh_path.toStdString());
        replaced = doc_->open_project_data(std::move(p), std::move(m), QString(), &warnings, ask);
      }))
    return false;
  if (!replaced) return false;
  last_dir_ = QFileInfo(path).absolutePath();
  add_recent(QFileInfo(path).absoluteFilePath());
  Q_EMIT projectOpened();  // the rig: from the file's weights (no bone heat)
  const QLocale loc;
  QString text = tr("Opened rigged %1: %2 vertices, %3 joints, %4 influences")
                     .arg(QFileInfo(path).fileName(), loc.toString(doc_->mesh().vertex_count()))
                     .arg(doc_->joint_count())
                     .arg(r.weights.influences);
  if (r.clip)
    text +=
        tr(", %1 frames of animation at %2 fps").arg(r.clip->last_frame - r.clip->first_frame + 1).arg(r.report.fps);
  text += tr(" in %1 s (surface in %2)")
              .arg(static_cast<double>(t.elapsed()) / 1000.0, 0, 'f', 2)
              .arg(QFileInfo(mesh_path).fileName());
  if (!warnings.empty()) text += QStringLiteral(" — ") + QString::fromStdString(warnings.front());
  Q_EMIT statusText(text, 15000);
  return true;
}

}  // namespace zoo::ui
