// Projects in the editor without a display (offscreen): Save As / Open of a .zoo round trip (skeleton,
// control points, pose, cached weights: the reopened rig poses the same), a broken project shows a dialog
// naming the problem and changes nothing, saving what cannot be a project says why, and the autosave to a
// recovery file with the offer to recover it at the next start.
#include <gtest/gtest.h>

#include <QApplication>
#include <QFile>
#include <QSignalSpy>
#include <QUndoStack>
#include <algorithm>
#include <filesystem>

#include "ui_test_support.h"
#include "zoo/ui/document.h"
#include "zoo/ui/main_window.h"
#include "zoo/ui/rig_builder.h"
#include "zoo/mesh_io.h"
#include "zoo/project.h"
#include "zoo/ui/rig_controller.h"
#include "zoo/ui/viewport.h"

namespace zoo::ui {
namespace {

const QString kCowSkeleton = QStringLiteral(ZOO_SOURCE_DIR "/examples/zoo/cow.txt");

struct Window : test::QuietWindow {};

double max_distance(const Points& a, const Points& b) { return (a - b).rowwise().norm().maxCoeff(); }

/// The cow with its skeleton, the rig built, pelvis held and the head lifted.
void posed_cow(Window& win) {
  ASSERT_TRUE(win.w.open_mesh(QString::fromStdString(zoo::test::zoo_mesh("cow"))));
  ASSERT_TRUE(win.w.import_skeleton(kCowSkeleton)) << win.errors.join("\n").toStdString();
  win.wait_rig();
  Document* d = win.doc();
  const int pelvis = d->skeleton().find("pelvis"), head = d->skeleton().find("head");
  d->add_handle(pelvis);
  d->add_handle(head);
  const int k = d->begin_drag();
  d->drag_handle(k, head, d->skeleton().joint(head).position + Vec3(0, 0.12, 0.04));
  d->end_drag();
  // The cold solve of these targets (what any reopening computes).
  d->undo_stack()->undo();
  d->undo_stack()->redo();
}

TEST(Project, SaveAsThenOpenGivesBackSkeletonHandlesAndPose) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  zoo::test::TempDir dir;
  const QString path = QString::fromStdString(dir.file("cow.zoo"));
  Points posed;
  HandleTargets targets;
  {
    Window win;
    posed_cow(win);
    ASSERT_TRUE(win.doc()->is_modified());
    QString suggested;
    test::scripted(win.w).on_save_path = ([&](const QString& s) {
      suggested = s;
      return QString::fromStdString(dir.file("cow"));  // no extension: .zoo is added
    });
    ASSERT_TRUE(win.w.save()) << win.errors.join("\n").toStdString();  // no project path yet: Save As
    EXPECT_TRUE(suggested.endsWith("cow.zoo")) << suggested.toStdString();
    EXPECT_TRUE(QFile::exists(path));
    EXPECT_EQ(weights_sidecar_files(path.toStdString()).size(), 1u);  // the rig's weights are cached beside it
    EXPECT_FALSE(win.doc()->is_modified());
    EXPECT_EQ(win.doc()->project_path(), path);
    EXPECT_TRUE(win.w.windowTitle().contains("cow.zoo")) << win.w.windowTitle().toStdString();
    EXPECT_TRUE(win.w.recent_files().front().endsWith("cow.zoo"));
    posed = win.doc()->posed_vertices();
    targets = win.doc()->handle_targets();
    // Save again (Ctrl+S): same file, no question asked.
    test::scripted(win.w).on_save_path = ([](const QString&) -> QString {
      ADD_FAILURE() << "Save asked for a path although the project has one";
      return {};
    });
    win.doc()->toggle_axis(Axis::X);  // view state: not a modification
    win.doc()->remove_handle(win.doc()->skeleton().find("pelvis"));
    win.doc()->undo_stack()->undo();
    ASSERT_TRUE(win.w.save());
    EXPECT_TRUE(win.errors.isEmpty()) << win.errors.join("\n").toStdString();
  }
  Window again;
  ASSERT_TRUE(again.w.open_file(path)) << again.errors.join("\n").toStdString();
  EXPECT_FALSE(again.doc()->is_modified());
  EXPECT_EQ(again.doc()->undo_stack()->count(), 0);
  ASSERT_TRUE(again.doc()->has_skeleton());
  EXPECT_EQ(again.doc()->joint_count(), 32);
  ASSERT_EQ(again.doc()->handle_targets().size(), targets.size());
  for (const auto& [j, p] : targets) EXPECT_LT((again.doc()->handle_targets().at(j) - p).norm(), 1e-9);
  again.wait_rig();
  EXPECT_LT(max_distance(again.doc()->posed_vertices(), posed), 1e-6);
  EXPECT_GT(max_distance(again.doc()->posed_vertices(), again.doc()->mesh().V), 0.05);
  EXPECT_TRUE(again.errors.isEmpty()) << again.errors.join("\n").toStdString();
}

// A handle on a pseudo vertex that is no joint centre (the CLI and other tools write them; the editor does
// not show them yet) survives opening and saving the project in the editor.
TEST(Project, PseudoVertexHandlesSurviveOpenAndSave) {
  zoo::test::TempDir dir;
  const std::string mesh = dir.file("pillar.off");
  write_mesh(mesh, test::pillar_mesh());
  const Rig rig = Rig::build(read_mesh(mesh), test::pillar_skeleton());
  Project p = project_from_rig(rig, mesh, UpAxis::Z);
  const int pv = p.skeleton.joint_count() + 3;
  p.handles.push_back({p.skeleton.joint(0).name, -1, std::nullopt});
  p.handles.push_back({"", pv, Vec3(0.05, -0.02, 1.4)});
  const std::string path = dir.file("pillar.zoo"), again = dir.file("again.zoo");
  save_project(path, p);

  Document doc;
  std::vector<std::string> warnings;
  doc.open_project_file(QString::fromStdString(path), &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings.front().find("pseudo-mesh vertex " + std::to_string(pv)), std::string::npos) << warnings.front();
  doc.save_project_file(QString::fromStdString(again));
  const Project q = load_project(again);
  const auto it =
      std::find_if(q.handles.begin(), q.handles.end(), [&](const ProjectHandle& h) { return h.joint.empty(); });
  ASSERT_NE(it, q.handles.end()) << "the pseudo-vertex handle was dropped on save";
  EXPECT_EQ(*it, p.handles[1]);
  EXPECT_EQ(q.handles.size(), 2u);
  EXPECT_EQ(q.handles.front().joint, p.skeleton.joint(0).name);

  // With another skeleton the vertex numbering is another one: the handle goes with the old skeleton.
  Points P = doc.skeleton().positions();
  P(1, 0) += 0.05;
  doc.set_skeleton(doc.skeleton().with_positions(P));
  doc.save_project_file(QString::fromStdString(again));
  const Project r = load_project(again);
  EXPECT_TRUE(std::none_of(r.handles.begin(), r.handles.end(), [](const ProjectHandle& h) { return h.joint.empty(); }));
}

TEST(Project, ABrokenProjectShowsTheProblemAndChangesNothing) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  zoo::test::TempDir dir;
  Window win;
  ASSERT_TRUE(win.w.open_mesh(QString::fromStdString(zoo::test::zoo_mesh("cow"))));
  ASSERT_TRUE(win.w.import_skeleton(kCowSkeleton));
  const int steps = win.doc()->undo_stack()->count();
  const std::string broken = dir.file("broken.zoo");
  zoo::test::write_file(broken, "{\"format\": \"zooworld-project\", \"version\": 1, \"mesh\": ");
  EXPECT_FALSE(win.w.open_file(QString::fromStdString(broken)));
  ASSERT_EQ(win.errors.size(), 1);
  EXPECT_EQ(win.titles.front(), "Cannot open project");
  EXPECT_TRUE(win.errors.front().contains("broken.zoo")) << win.errors.front().toStdString();
  EXPECT_TRUE(win.doc()->has_skeleton());
  EXPECT_EQ(win.doc()->undo_stack()->count(), steps);
  EXPECT_TRUE(win.doc()->mesh_path().endsWith("cow.off"));

  const std::string missing_mesh = dir.file("missing.zoo");
  zoo::test::write_file(missing_mesh, "{\"format\": \"zooworld-project\", \"version\": 1, \"mesh\": \"nowhere.off\"}");
  EXPECT_FALSE(win.w.open_file(QString::fromStdString(missing_mesh)));
  ASSERT_EQ(win.errors.size(), 2);
  EXPECT_TRUE(win.errors.back().contains("missing.zoo") || win.errors.back().contains("nowhere.off"))
      << win.errors.back().toStdString();
  EXPECT_TRUE(win.doc()->mesh_path().endsWith("cow.off"));
}

TEST(Project, SavingWithoutASkeletonSaysWhyAndWritesNothing) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  zoo::test::TempDir dir;
  Window win;
  ASSERT_TRUE(win.w.open_mesh(QString::fromStdString(zoo::test::zoo_mesh("cow"))));
  const QString path = QString::fromStdString(dir.file("noskel.zoo"));
  EXPECT_FALSE(win.w.save_to(path));
  ASSERT_EQ(win.errors.size(), 1);
  EXPECT_TRUE(win.errors.front().contains("skeleton")) << win.errors.front().toStdString();
  EXPECT_FALSE(QFile::exists(path));
}

TEST(Project, AutosaveWritesARecoveryFileThatTheNextStartOffers) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  zoo::test::TempDir dir;
  const QString recovery = QString::fromStdString(dir.file("recovery.zoo"));
  HandleTargets targets;
  {
    Window win;
    win.w.set_recovery_file(recovery);
    ASSERT_TRUE(win.w.open_mesh(QString::fromStdString(zoo::test::zoo_mesh("cow"))));
    EXPECT_FALSE(win.w.autosave());  // nothing to save yet (unmodified)
    posed_cow(win);
    ASSERT_TRUE(win.w.autosave());
    EXPECT_TRUE(QFile::exists(recovery));
    EXPECT_TRUE(win.doc()->is_modified());  // an autosave is not a save
    EXPECT_TRUE(win.doc()->project_path().isEmpty());
    targets = win.doc()->handle_targets();
    // The window is destroyed without closeEvent: as after a crash, the recovery file stays.
  }
  ASSERT_TRUE(QFile::exists(recovery));
  {
    Window next;
    next.w.set_recovery_file(recovery);
    QString asked;
    test::scripted(next.w).on_recover = ([&](const QString& text) {
      asked = text;
      return true;
    });
    ASSERT_TRUE(next.w.offer_recovery());
    EXPECT_TRUE(asked.contains("Recover")) << asked.toStdString();
    EXPECT_TRUE(next.doc()->is_modified());
    EXPECT_TRUE(next.doc()->has_skeleton());
    EXPECT_EQ(next.doc()->handle_targets().size(), targets.size());
    EXPECT_TRUE(next.doc()->project_path().isEmpty());  // saving asks for a name
    // A clean close removes the recovery file.
    next.w.close();
    EXPECT_FALSE(QFile::exists(recovery));
  }
  Window third;
  third.w.set_recovery_file(recovery);
  test::scripted(third.w).on_recover = ([](const QString&) -> bool {
    ADD_FAILURE() << "asked although nothing is to be recovered";
    return false;
  });
  EXPECT_FALSE(third.w.offer_recovery());
}

// The camera is editor state that a user expects back: saved in the project's "editor" object, restored
// when the project is opened; moving it never marks the document modified. A malformed saved camera is
// ignored (the scene is framed as for any project).
TEST(Project, TheCameraIsSavedWithTheProjectAndRestoredWhenOpened) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  zoo::test::TempDir dir;
  const QString path = QString::fromStdString(dir.file("cow.zoo"));
  const Vec3 target(0.1, 0.2, -0.3);
  {
    Window win;
    ASSERT_TRUE(win.w.open_mesh(QString::fromStdString(zoo::test::zoo_mesh("cow"))));
    ASSERT_TRUE(win.w.import_skeleton(kCowSkeleton));
    ASSERT_TRUE(win.w.save_to(path));
    ASSERT_TRUE(win.w.viewport()->camera().set_view(target, 2.5, 60.0, -20.0));
    EXPECT_FALSE(win.doc()->is_modified());  // a camera move is no edit
    ASSERT_TRUE(win.w.save_to(path));
  }
  Window next;
  ASSERT_TRUE(next.w.open_project(path)) << next.errors.join("\n").toStdString();
  const OrbitCamera& c = next.w.viewport()->camera();
  EXPECT_NEAR((c.target() - target).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.distance(), 2.5);
  EXPECT_DOUBLE_EQ(c.yaw_degrees(), 60.0);
  EXPECT_DOUBLE_EQ(c.pitch_degrees(), -20.0);

  // A camera with a negative distance (hand-edited file) is ignored: the default framing, no error.
  Project p = load_project(path.toStdString());
  p.extra["editor"]["camera"]["distance"] = -1.0;
  save_project(path.toStdString(), p);
  Window third;
  ASSERT_TRUE(third.w.open_project(path)) << third.errors.join("\n").toStdString();
  EXPECT_GT(third.w.viewport()->camera().distance(), 0.0);
  EXPECT_NE(third.w.viewport()->camera().yaw_degrees(), 60.0);
  EXPECT_TRUE(third.errors.isEmpty());
}

}  // namespace
}  // namespace zoo::ui
