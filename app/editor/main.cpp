// zooworld: the ZooWorld editor. A thin front end: everything lives in the zoo_ui library (ui/).
//
//   zooworld [FILE] [--skeleton SKELETON]
//   zooworld --screenshot OUT.png [--size WxH] [--skeleton SKELETON] [--handles NAME,NAME...]
//            [--select NAME] [--frame N] [--wireframe] [--transparent] [--no-surface] [--view YAW,PITCH]
//            [--window] FILE
//
// --screenshot renders one frame of the 3D view (or, with --window, the whole main window) into a PNG and
// exits: for tests and for the README's pictures.
#include <QApplication>
#include <QCommandLineParser>
#include <QImage>
#include <QSurfaceFormat>
#include <QTimer>
#include <cmath>
#include <cstdio>
#include <memory>

#include "zoo/error.h"
#include "zoo/ui/app_icon.h"
#include "zoo/ui/document.h"
#include "zoo/ui/main_window.h"
#include "zoo/ui/prompts.h"
#include "zoo/ui/rig_controller.h"
#include "zoo/project.h"
#include "zoo/version.h"
#include "zoo/ui/viewport.h"

namespace {

int fail(const QString& msg) {
  std::fprintf(stderr, "zooworld: error: %s\n", qPrintable(msg));
  return 1;
}

// A screenshot asks nobody: errors go to stderr, every question gets the answer that changes nothing.
struct StderrPrompts final : zoo::ui::Prompts {
  void error(const QString&, const QString& text) override { fail(text); }
  zoo::ui::UnsavedAnswer unsaved_changes(const QString&) override { return zoo::ui::UnsavedAnswer::Discard; }
  QString save_project_path(const QString&) override { return {}; }
  QString export_skeleton_path(const QString&) override { return {}; }
  bool recover(const QString&) override { return false; }
  bool export_options(zoo::ui::ExportDialog&) override { return false; }
  bool gait_options(zoo::ui::GaitDialog&) override { return false; }
};

// Joint index by name, or an error naming it.
int joint_by_name(const zoo::ui::Document& doc, const QString& name) {
  if (!doc.has_skeleton())
    throw zoo::InvalidInput("'" + name.toStdString() + "': the document has no skeleton (use --skeleton)");
  const int j = doc.skeleton().find(name.toStdString());
  if (j < 0) throw zoo::InvalidInput("skeleton has no joint '" + name.toStdString() + "'");
  return j;
}

int screenshot(const QCommandLineParser& args, const QString& out, const QString& file) {
  int w = 1280, h = 800;
  if (args.isSet("size")) {
    const QStringList wh = args.value("size").toLower().split('x');
    bool ok1 = false, ok2 = false;
    if (wh.size() == 2) {
      w = wh[0].toInt(&ok1);
      h = wh[1].toInt(&ok2);
    }
    if (!ok1 || !ok2 || w < 16 || h < 16 || w > 8192 || h > 8192)
      return fail(
          QStringLiteral("--size '%1': expected WxH with 16 <= W, H <= 8192, e.g. 1280x800").arg(args.value("size")));
  }
  std::unique_ptr<zoo::ui::MainWindow> window;
  std::unique_ptr<zoo::ui::Document> own_doc;
  zoo::ui::Document* doc_ptr = nullptr;
  if (args.isSet("window")) {
    window = std::make_unique<zoo::ui::MainWindow>();
    window->set_prompts(std::make_unique<StderrPrompts>());
    doc_ptr = window->document();
  } else {
    own_doc = std::make_unique<zoo::ui::Document>();
    doc_ptr = own_doc.get();
  }
  zoo::ui::Document& doc = *doc_ptr;
  try {
    if (file.endsWith(QStringLiteral(".zoo"), Qt::CaseInsensitive)) {
      doc.open_project_file(file);
      if (doc.base_project() && doc.has_skeleton() && doc.skeleton().bone_count() > 0)  // the posed rig, now
        doc.rig_controller().install(std::make_shared<zoo::Rig>(zoo::rig_from_project(*doc.base_project())));
    } else {
      doc.open_mesh_file(file);
    }
    if (args.isSet("skeleton")) doc.import_skeleton_file(args.value("skeleton"));
    if (args.isSet("handles"))
      for (const QString& name : args.value("handles").split(',', Qt::SkipEmptyParts))
        doc.add_handle(joint_by_name(doc, name));
    if (args.isSet("select")) doc.set_selected_joint(joint_by_name(doc, args.value("select")));
    if (args.isSet("frame")) {  // the animation's frame N, posed as bake() does (the playhead at rest)
      bool ok = false;
      const int f = args.value("frame").toInt(&ok);
      if (!ok) return fail(QStringLiteral("--frame '%1': expected a frame number").arg(args.value("frame")));
      doc.set_current_frame(f, /*exact=*/true);
    }
  } catch (const zoo::Error& e) {
    return fail(QString::fromStdString(e.what()));
  }
  zoo::ui::DisplaySettings d = doc.display();
  d.wireframe = args.isSet("wireframe");
  d.transparent = args.isSet("transparent");
  d.show_surface = !args.isSet("no-surface");
  doc.set_display(d);

  std::unique_ptr<zoo::ui::Viewport> own_view;
  zoo::ui::Viewport* view = nullptr;
  if (window) {
    window->resize(w, h);
    window->show();
    view = window->viewport();
  } else {
    own_view = std::make_unique<zoo::ui::Viewport>(&doc);
    view = own_view.get();
    view->setWindowTitle(QStringLiteral("zooworld screenshot"));
    view->resize(w, h);
    view->show();
  }
  for (int i = 0; i < 5; ++i) QCoreApplication::processEvents();
  view->frame_all(true);
  if (args.isSet("view")) {  // orbit angles in degrees about the up axis / above the horizon, then refit
    const QStringList yp = args.value("view").split(',');
    bool ok1 = false, ok2 = false;
    double yaw = 0, pitch = 0;
    if (yp.size() == 2) {
      yaw = yp[0].toDouble(&ok1);
      pitch = yp[1].toDouble(&ok2);
    }
    if (!ok1 || !ok2 || !std::isfinite(yaw) || !(std::abs(pitch) < 90))
      return fail(QStringLiteral("--view '%1': expected YAW,PITCH in degrees with |PITCH| < 90, e.g. 90,15")
                      .arg(args.value("view")));
    view->camera().set_orbit(yaw, pitch);
    view->frame_all(false);
  }
  const QImage img = window ? window->grab().toImage() : view->grabFramebuffer();
  if (!view->gl_ready()) return fail(QStringLiteral("no usable OpenGL: %1").arg(view->gl_info()));
  if (img.isNull()) return fail(QStringLiteral("rendering produced no image"));
  if (!img.save(out, "PNG")) return fail(QStringLiteral("cannot write '%1'").arg(out));
  // Why part of the scene is not drawn (also written over the picture).
  if (!doc.view_warning().isEmpty()) std::fprintf(stderr, "zooworld: warning: %s\n", qPrintable(doc.view_warning()));
  std::printf("%s: %dx%d, %d vertices, %d joints (%s)\n", qPrintable(out), img.width(), img.height(),
              doc.mesh().vertex_count(), doc.joint_count(), qPrintable(view->gl_info()));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(zoo::ui::editor_surface_format());
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("ZooWorld"));
  QApplication::setOrganizationName(QStringLiteral("ZooWorld"));
  QApplication::setApplicationVersion(QStringLiteral(ZOO_VERSION_STRING));
  QApplication::setDesktopFileName(QStringLiteral("zooworld"));

  QCommandLineParser args;
  args.setApplicationDescription(QStringLiteral("ZooWorld: pose animal meshes with skeleton-based ARAP."));
  args.addHelpOption();
  args.addVersionOption();
  args.addPositionalArgument(QStringLiteral("file"),
                             QStringLiteral("Mesh to open (OFF, OBJ, PLY, STL, glTF, FBX, ...)."));
  args.addOptions({
      {QStringLiteral("screenshot"), QStringLiteral("Render FILE once into the PNG <out> and exit."),
       QStringLiteral("out")},
      {QStringLiteral("size"), QStringLiteral("Screenshot size (default 1280x800)."), QStringLiteral("WxH")},
      {QStringLiteral("skeleton"), QStringLiteral("Skeleton file to import after opening FILE."),
       QStringLiteral("skeleton")},
      {QStringLiteral("wireframe"), QStringLiteral("Screenshot: wireframe overlay.")},
      {QStringLiteral("transparent"), QStringLiteral("Screenshot: transparent surface.")},
      {QStringLiteral("no-surface"), QStringLiteral("Screenshot: skeleton only.")},
      {QStringLiteral("handles"), QStringLiteral("Screenshot: make these joints control points."),
       QStringLiteral("names")},
      {QStringLiteral("select"), QStringLiteral("Screenshot: select this joint."), QStringLiteral("name")},
      {QStringLiteral("window"), QStringLiteral("Screenshot: the whole main window instead of the 3D view.")},
      {QStringLiteral("view"),
       QStringLiteral("Screenshot: camera orbit angles in degrees (yaw about the up axis, pitch)."),
       QStringLiteral("yaw,pitch")},
      {QStringLiteral("frame"), QStringLiteral("Screenshot: show this frame of the project's animation."),
       QStringLiteral("N")},
  });
  args.process(app);
  const QStringList pos = args.positionalArguments();
  if (pos.size() > 1) return fail(QStringLiteral("expected at most one FILE, got %1").arg(pos.size()));

  if (args.isSet("screenshot")) {
    if (pos.isEmpty()) return fail(QStringLiteral("--screenshot needs a FILE to open"));
    return screenshot(args, args.value("screenshot"), pos.front());
  }

  QApplication::setWindowIcon(zoo::ui::app_icon());
  zoo::ui::MainWindow window;
  window.show();
  if (pos.isEmpty()) {
    // The last session did not close cleanly: offer its autosave.
    QTimer::singleShot(0, &window, [&window] { window.offer_recovery(); });
  } else {
    const QString file = pos.front(), skeleton = args.value("skeleton");
    QTimer::singleShot(0, &window, [&window, file, skeleton] {
      if (window.open_file(file) && !skeleton.isEmpty()) window.import_skeleton(skeleton);
    });
  }
  return app.exec();
}
