// File ▸ Export… without a display (offscreen), on a small generated rig: the pillar (a 24 x 24 cylinder, 5-joint
// skeleton) saved as a project with cached weights and a 12-frame clip, opened in the main window. The dialog is
// driven programmatically (Prompts::export_options, test::ScriptedPrompts); the export runs on the ExportRunner's
// worker thread. Checked: a .glb and a .fbx are written and read back with Assimp with the rig's vertex count and one
// key per frame, and the editor's .glb is byte for byte what `zooworld-cli export` writes for the saved project
// (zoo::export_project_animation); Cancel (at a fixed point of the export) leaves no file and an existing file
// intact; an unwritable path gives an error naming the problem and no file; no animation / no skeleton say so;
// the dialog's defaults, format → extension and Browse….
#include <gtest/gtest.h>

#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStatusBar>
#include <QTest>
#include <QTimer>
#include <filesystem>

#include <assimp/cimport.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "ui_test_support.h"
#include "zoo/export_project.h"
#include "zoo/mesh_io.h"
#include "zoo/project.h"
#include "zoo/rig.h"
#include "zoo/ui/document.h"
#include "zoo/ui/export_dialog.h"
#include "zoo/ui/main_window.h"
#include "zoo/ui/rig_builder.h"
#include "zoo/ui/rig_controller.h"

namespace zoo::ui {
namespace {

namespace fs = std::filesystem;

/// 12 frames: the head sways, the arm lifts and comes back.
AnimationClip pillar_clip(const Skeleton& sk) {
  AnimationClip c;
  c.fps = 24;
  c.first_frame = 0;
  c.last_frame = 11;
  AnimationTrack head;
  head.joint = "head";
  const Vec3 h = sk.joint(sk.find("head")).position;
  head.keys = {{0, h, Interpolation::Smooth},
               {6, h + Vec3(0.4, 0.1, -0.1), Interpolation::Smooth},
               {11, h, Interpolation::Smooth}};
  AnimationTrack root;
  root.joint = "root";
  root.keys = {{0, sk.joint(sk.find("root")).position, Interpolation::Constant}};
  c.tracks = {head, root};
  return c;
}

/// The pillar as a project on disk: mesh file, skeleton, cached bone-heat weights, and (optionally) the clip.
struct PillarProject {
  zoo::test::TempDir dir;
  std::string mesh = dir.file("pillar.off");
  std::string project = dir.file("pillar.zoo");
  int vertices = 0;
  explicit PillarProject(bool with_animation = true) {
    const Mesh m = test::pillar_mesh();
    vertices = static_cast<int>(m.V.rows());
    write_mesh(mesh, m);
    Rig rig = Rig::build(read_mesh(mesh), test::pillar_skeleton());
    Project p = project_from_rig(rig, mesh, UpAxis::Z, 0.01);
    if (with_animation) p.animation = pillar_clip(p.skeleton);
    save_project(project, p);
  }
};

/// The main window with the project opened and its rig built (from the cached weights, in the background).
struct Window : test::QuietWindow {
  void open(const std::string& project) {
    ASSERT_TRUE(w.open_project(QString::fromStdString(project))) << errors.join("\n").toStdString();
    if (!w.has_rig()) {
      QSignalSpy done(w.rig_builder(), &RigBuilder::finished);
      ASSERT_TRUE(done.wait(120000));
    }
    ASSERT_TRUE(w.has_rig());
  }
  /// Runs File ▸ Export… with the dialog set to `format` / `path` and waits for the export to end.
  /// Returns the signal that ended it: "finished", "failed" or "cancelled" ("" if none started).
  QString export_via_dialog(ExportFormat format, const std::string& path) {
    test::scripted(w).on_export = ([&](ExportDialog& d) {
      d.set_format(format);
      d.set_path(QString::fromStdString(path));
      return true;
    });
    QSignalSpy fin(w.export_runner(), &ExportRunner::finished), fail(w.export_runner(), &ExportRunner::failed),
        canc(w.export_runner(), &ExportRunner::cancelled);
    QElapsedTimer t;
    t.start();
    if (!w.export_animation_dialog()) return QString();
    // The export runs off the GUI thread: the event loop keeps going (this timer fires while it runs).
    int ticks = 0;
    QTimer tick;
    QObject::connect(&tick, &QTimer::timeout, [&] { ++ticks; });
    tick.start(1);
    while (fin.isEmpty() && fail.isEmpty() && canc.isEmpty() && t.elapsed() < 120000) QTest::qWait(5);
    // An export that ends within a few milliseconds (a refused path) may report before the timer's first
    // tick; one that takes longer must have let the GUI's event loop run.
    if (t.elapsed() > 50) {
      EXPECT_GT(ticks, 0) << path << ": the GUI's event loop did not run during the export";
    }
    EXPECT_FALSE(w.export_runner()->running());
    EXPECT_TRUE(w.action("actionExport")->isEnabled());  // again, once it ended
    return !fin.isEmpty()    ? QStringLiteral("finished")
           : !fail.isEmpty() ? QStringLiteral("failed")
           : !canc.isEmpty() ? QStringLiteral("cancelled")
                             : QStringLiteral("timeout");
  }
};

struct AssimpScene {
  const aiScene* scene = nullptr;
  explicit AssimpScene(const std::string& path) : scene(aiImportFile(path.c_str(), aiProcess_JoinIdenticalVertices)) {}
  ~AssimpScene() { aiReleaseImport(scene); }
};

/// Vertex count of the file's mesh and the number of position keys of its first animation channel.
std::pair<int, int> read_back(const std::string& path) {
  AssimpScene imp(path);
  if (!imp.scene) {
    ADD_FAILURE() << path << ": " << aiGetErrorString();
    return {-1, -1};
  }
  const aiScene& s = *imp.scene;
  EXPECT_EQ(s.mNumMeshes, 1u) << path;
  EXPECT_EQ(s.mNumAnimations, 1u) << path;
  if (s.mNumMeshes < 1 || s.mNumAnimations < 1 || s.mAnimations[0]->mNumChannels < 1) return {-1, -1};
  return {static_cast<int>(s.mMeshes[0]->mNumVertices),
          static_cast<int>(s.mAnimations[0]->mChannels[0]->mNumPositionKeys)};
}

/// Files in a folder (names), sorted.
std::vector<std::string> listing(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(EditorExport, GlbAndFbxAreWrittenWithTheRigsVerticesAndEveryFrame) {
  PillarProject pp;
  Window win;
  win.open(pp.project);
  const std::string out = pp.dir.file("out");
  fs::create_directory(out);

  ASSERT_EQ(win.export_via_dialog(ExportFormat::Glb, out + "/walk.glb"), "finished")
      << win.errors.join("\n").toStdString();
  EXPECT_TRUE(win.errors.isEmpty()) << win.errors.join("\n").toStdString();
  const ExportReport& r = win.w.export_runner()->last_report();
  EXPECT_EQ(r.frame_count, 12);
  EXPECT_FALSE(r.weights_recomputed) << r.stale_reason << " (the live rig's weights should be reused)";
  const QString status = win.w.statusBar()->currentMessage();
  EXPECT_TRUE(status.contains("12 frames")) << status.toStdString();
  EXPECT_TRUE(status.contains("walk.glb")) << status.toStdString();
  auto [nv, keys] = read_back(out + "/walk.glb");
  EXPECT_EQ(nv, pp.vertices);
  EXPECT_EQ(keys, 12);

  ASSERT_EQ(win.export_via_dialog(ExportFormat::Fbx, out + "/walk.fbx"), "finished")
      << win.errors.join("\n").toStdString();
  std::tie(nv, keys) = read_back(out + "/walk.fbx");
  EXPECT_EQ(nv, pp.vertices);
  EXPECT_EQ(keys, 12);
  EXPECT_EQ(zoo::test::read_file(out + "/walk.fbx").substr(0, 18), "Kaydara FBX Binary");
  EXPECT_EQ(listing(out), (std::vector<std::string>{"walk.fbx", "walk.glb"}));  // no temporaries left

  // The editor's export is the CLI's: the same project exported by the core gives the same bytes.
  ExportOptions o;
  o.format = ExportFormat::Glb;
  o.path = pp.dir.file("core.glb");
  export_project_animation(load_project(pp.project), pp.project, o);
  EXPECT_TRUE(zoo::test::read_file(o.path) == zoo::test::read_file(out + "/walk.glb"))
      << "editor and core exports differ";
}

// The bear walk example (13.8k vertices, 24 frames) exported from the editor: every frame, the live rig's
// cached weights reused (what each stage costs is measured by zoo_ui_bench, BM_BearWalk*). Then the progress
// dialog's Cancel stops the next export: the worker is held at its first progress report until the click
// (set_hold_at_for_testing), so the Cancel always comes while it runs; cancelled, the earlier file untouched.
TEST(EditorExport, BearWalkExampleExportsAndCancelStopsIt) {
  ZOO_REQUIRE_ZOO_MESH("bear");
  zoo::test::TempDir dir;
  Window win;
  win.open(ZOO_SOURCE_DIR "/examples/zoo/bear_walk.zoo");
  QSignalSpy fin(win.w.export_runner(), &ExportRunner::finished);
  ExportOptions o;
  o.format = ExportFormat::Glb;
  o.path = dir.file("bear_walk.glb");
  ASSERT_TRUE(win.w.start_export(o)) << win.errors.join("\n").toStdString();
  ASSERT_TRUE(fin.wait(120000)) << win.errors.join("\n").toStdString();
  const ExportReport& r = win.w.export_runner()->last_report();
  EXPECT_EQ(r.frame_count, 24);
  EXPECT_FALSE(r.weights_recomputed) << r.stale_reason;
  EXPECT_EQ(read_back(o.path).second, 24);

  const std::string before = zoo::test::read_file(o.path);
  QSignalSpy canc(win.w.export_runner(), &ExportRunner::cancelled);
  win.w.export_runner()->set_hold_at_for_testing(0.0);
  ASSERT_TRUE(win.w.start_export(o));
  auto* progress = win.w.findChild<QProgressDialog*>("exportProgress");
  ASSERT_NE(progress, nullptr);
  auto* cancel_button = progress->findChild<QPushButton*>();
  ASSERT_NE(cancel_button, nullptr);
  EXPECT_TRUE(win.w.export_runner()->running());
  cancel_button->click();  // what pressing Cancel does (QProgressDialog::cancel() alone does not tell the runner)
  QElapsedTimer wait;
  wait.start();
  while (canc.isEmpty() && fin.size() < 2 && wait.elapsed() < 120000) QTest::qWait(5);
  EXPECT_EQ(fin.size(), 1) << "the export finished despite Cancel";
  ASSERT_EQ(canc.size(), 1);
  EXPECT_TRUE(zoo::test::read_file(o.path) == before);
  EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"bear_walk.glb"});
  QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
  EXPECT_EQ(win.w.findChild<QProgressDialog*>("exportProgress"), nullptr);  // gone once the export ended
}

// Keys set on the timeline (Document's clip, written by to_project) are what gets exported.
TEST(EditorExport, KeysFromTheTimelineAreExported) {
  PillarProject pp(/*with_animation=*/false);
  Window win;
  win.open(pp.project);
  Document* d = win.w.document();
  const int head = d->skeleton().find("head"), root = d->skeleton().find("root");
  ASSERT_TRUE(d->add_handle(root));
  ASSERT_TRUE(d->add_handle(head));
  d->set_current_frame(0);
  ASSERT_TRUE(d->insert_key(/*all_handles=*/true));
  d->set_current_frame(10);
  const int k = d->begin_drag();
  ASSERT_TRUE(d->drag_handle(k, head, d->skeleton().joint(head).position + Vec3(0.5, 0, -0.1)));
  d->end_drag();
  ASSERT_TRUE(d->insert_key(true));
  ASSERT_TRUE(d->set_clip_timing(24, 0, 10));
  ASSERT_EQ(win.export_via_dialog(ExportFormat::Glb, pp.dir.file("keyed.glb")), "finished")
      << win.errors.join("\n").toStdString();
  EXPECT_EQ(win.w.export_runner()->last_report().frame_count, 11);
  EXPECT_EQ(read_back(pp.dir.file("keyed.glb")).second, 11);
  // Frame 10 of the export is the pose the editor shows there: the bake's frame 10 from the same project.
  ExportOptions o;
  o.format = ExportFormat::ObjSequence;
  o.path = pp.dir.file("f.obj");
  o.first_frame = 10;
  o.last_frame = 10;
  const ExportReport r = export_project_animation(d->to_project(), "", o);
  const Points exported = read_mesh(r.files.front()).V;
  EXPECT_GT((exported - d->mesh().V).cwiseAbs().maxCoeff(), 0.05) << "frame 10 is not the rest pose";
}

TEST(EditorExport, FrameRangeAndFpsFromTheDialogAndASequence) {
  PillarProject pp;
  Window win;
  win.open(pp.project);
  test::scripted(win.w).on_export = ([&](ExportDialog& d) {
    EXPECT_EQ(d.findChild<QSpinBox*>("firstFrame")->value(), 0);  // the clip's range and rate by default
    EXPECT_EQ(d.findChild<QSpinBox*>("lastFrame")->value(), 11);
    EXPECT_DOUBLE_EQ(d.findChild<QDoubleSpinBox*>("fpsSpin")->value(), 24.0);
    d.set_format(ExportFormat::ObjSequence);
    d.set_path(QString::fromStdString(pp.dir.file("seq")));  // no extension: .obj is added
    d.set_frame_range(3, 5);
    d.set_fps(30);
    return true;
  });
  QSignalSpy fin(win.w.export_runner(), &ExportRunner::finished);
  ASSERT_TRUE(win.w.export_animation_dialog()) << win.errors.join("\n").toStdString();
  ASSERT_TRUE(fin.wait(120000)) << win.errors.join("\n").toStdString();
  const ExportReport& r = win.w.export_runner()->last_report();
  EXPECT_EQ(r.frame_count, 3);
  EXPECT_EQ(r.fps, 30);
  for (int f = 3; f <= 5; ++f) {
    const std::string file = pp.dir.file("seq_000" + std::to_string(f) + ".obj");
    ASSERT_TRUE(fs::exists(file)) << file;
    EXPECT_EQ(read_mesh(file).V.rows(), pp.vertices);
  }
  EXPECT_FALSE(fs::exists(pp.dir.file("seq_0002.obj")));
  EXPECT_FALSE(fs::exists(pp.dir.file("seq_0006.obj")));
}

TEST(EditorExport, CancelLeavesNoFileAndAnExistingFileIntact) {
  PillarProject pp;
  Window win;
  win.open(pp.project);
  const std::string out = pp.dir.file("out");
  fs::create_directory(out);
  // Cancelled while baking (40 %) and while writing (90 %), for both formats.
  for (double at : {0.4, 0.9}) {
    win.w.export_runner()->set_cancel_at_for_testing(at);
    EXPECT_EQ(win.export_via_dialog(ExportFormat::Glb, out + "/new.glb"), "cancelled") << at;
    EXPECT_TRUE(fs::is_empty(out)) << "cancel at " << at << " left a file";
    zoo::test::write_file(out + "/old.fbx", "the previous export");
    EXPECT_EQ(win.export_via_dialog(ExportFormat::Fbx, out + "/old.fbx"), "cancelled") << at;
    EXPECT_EQ(zoo::test::read_file(out + "/old.fbx"), "the previous export");
    EXPECT_EQ(listing(out), std::vector<std::string>{"old.fbx"});
    fs::remove(out + "/old.fbx");
  }
  EXPECT_TRUE(win.errors.isEmpty()) << win.errors.join("\n").toStdString();  // a cancel is no error
  EXPECT_TRUE(win.w.statusBar()->currentMessage().contains("cancelled"))
      << win.w.statusBar()->currentMessage().toStdString();
}

TEST(EditorExport, AnUnwritablePathIsAnErrorNamingItAndNoFile) {
  PillarProject pp;
  Window win;
  win.open(pp.project);
  zoo::test::write_file(pp.dir.file("a_file"), "x");
  // A "folder" that is a file, and a folder that does not exist.
  EXPECT_EQ(win.export_via_dialog(ExportFormat::Glb, pp.dir.file("a_file") + "/walk.glb"), "failed");
  ASSERT_EQ(win.errors.size(), 1);
  EXPECT_EQ(win.titles.front(), "Export failed");
  EXPECT_TRUE(win.errors.front().contains("a_file/walk.glb")) << win.errors.front().toStdString();
  EXPECT_EQ(win.export_via_dialog(ExportFormat::Fbx, pp.dir.file("missing") + "/walk.fbx"), "failed");
  ASSERT_EQ(win.errors.size(), 2);
  EXPECT_TRUE(win.errors.back().contains("missing/walk.fbx")) << win.errors.back().toStdString();
  EXPECT_FALSE(fs::exists(pp.dir.file("missing")));
  std::vector<std::string> files = listing(pp.dir.path());
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(std::vector<std::string>(files.begin(), files.begin() + 3),
            (std::vector<std::string>{"a_file", "pillar.off", "pillar.zoo"}));
  EXPECT_EQ(files[3],
            fs::path(weights_sidecar_files(pp.project).at(0)).filename().string());  // only the project's own files
}

TEST(EditorExport, NoAnimationOrNoSkeletonSaysSo) {
  PillarProject pp(/*with_animation=*/false);
  Window win;
  win.open(pp.project);
  bool asked = false;
  test::scripted(win.w).on_export = ([&](ExportDialog&) { return asked = true; });
  EXPECT_FALSE(win.w.export_animation_dialog());
  EXPECT_FALSE(asked);  // no dialog: there is nothing to export
  ASSERT_EQ(win.errors.size(), 1);
  EXPECT_EQ(win.titles.front(), "Nothing to export");
  EXPECT_TRUE(win.errors.front().contains("no animation")) << win.errors.front().toStdString();
  ExportOptions bad_path;
  bad_path.format = ExportFormat::Glb;
  bad_path.path = pp.dir.file("x.glb");
  EXPECT_FALSE(win.w.start_export(bad_path));
  EXPECT_FALSE(fs::exists(pp.dir.file("x.glb")));

  // A mesh without a skeleton.
  Window bare;
  ASSERT_TRUE(bare.w.open_mesh(QString::fromStdString(pp.mesh)));
  EXPECT_FALSE(bare.w.export_animation_dialog());
  ASSERT_EQ(bare.errors.size(), 1);
  EXPECT_TRUE(bare.errors.front().contains("skeleton")) << bare.errors.front().toStdString();
}

TEST(ExportDialogTest, DefaultsFormatExtensionAndBrowse) {
  AnimationClip c;
  c.fps = 30;
  c.first_frame = -2;
  c.last_frame = 40;
  ExportDialog d(c, "/tmp/zoo/walk.fbx");
  EXPECT_EQ(d.format(), ExportFormat::Fbx);  // from the suggested path
  ExportOptions o = d.options();
  EXPECT_EQ(o.path, "/tmp/zoo/walk.fbx");
  EXPECT_EQ(o.first_frame, -2);
  EXPECT_EQ(o.last_frame, 40);
  EXPECT_EQ(o.fps, 30.0);
  d.set_format(ExportFormat::Gltf);
  EXPECT_EQ(d.path(), "/tmp/zoo/walk.gltf");
  d.set_format(ExportFormat::PlySequence);
  EXPECT_EQ(d.path(), "/tmp/zoo/walk.ply");
  d.set_path("/tmp/zoo/run.v2");
  EXPECT_EQ(d.options().path, "/tmp/zoo/run.v2.ply");
  EXPECT_EQ(d.findChild<QComboBox*>("formatCombo")->count(), 6);
  EXPECT_EQ(ExportDialog::filter_of(ExportFormat::Glb), "glTF binary (*.glb)");

  // Browse…: the file dialog gets the current path; the answer gets the format's extension; its folder is
  // remembered.
  d.set_format(ExportFormat::Glb);
  QString asked;
  d.set_browse_handler([&](const QString& current) {
    asked = current;
    return QStringLiteral("/tmp/elsewhere/bear");
  });
  d.browse();
  EXPECT_EQ(asked, "/tmp/zoo/run.v2.glb");
  EXPECT_EQ(d.path(), "/tmp/elsewhere/bear.glb");
  EXPECT_EQ(QSettings("ZooWorld", "ZooWorld").value("export/lastDir").toString(), "/tmp/elsewhere");

  // Export with an empty path or a reversed range says why and stays open.
  d.set_path("");
  d.show();
  d.accept();
  EXPECT_TRUE(d.isVisible());
  d.set_path("/tmp/zoo/a.glb");
  d.set_frame_range(5, 3);
  d.accept();
  EXPECT_TRUE(d.isVisible());
  EXPECT_FALSE(d.findChild<QLabel*>("problemLabel")->isHidden());
  d.set_frame_range(3, 5);
  EXPECT_TRUE(d.findChild<QLabel*>("problemLabel")->isHidden());  // fixed: the complaint goes
  d.grab().save("/tmp/zoo_export_dialog.png");
  d.accept();
  EXPECT_FALSE(d.isVisible());
}

}  // namespace
}  // namespace zoo::ui
