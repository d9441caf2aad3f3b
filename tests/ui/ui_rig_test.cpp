// The rig controller without a display (offscreen): RigController on the zoo cow with its example skeleton
// (a drag moves the surface, one undo step, undo gives back the rest surface exactly, redo is repeatable),
// RigBuilder off the GUI thread (finished / cancelled, the event loop keeps running), and the main window
// building the rig after a skeleton import and swapping it in, with the status-bar progress and Cancel.
#include <gtest/gtest.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QProgressBar>
#include <QSignalSpy>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <filesystem>

#include "ui_test_support.h"
#include "zoo/mesh_io.h"
#include "zoo/skeleton_io.h"
#include "zoo/ui/document.h"
#include "zoo/ui/main_window.h"
#include "zoo/ui/rig_builder.h"
#include "zoo/ui/rig_controller.h"
#include "zoo/ui/scene_queries.h"

namespace zoo::ui {
namespace {

const QString kCowSkeleton = QStringLiteral(ZOO_SOURCE_DIR "/examples/zoo/cow.txt");
const QString kBearSkeleton = QStringLiteral(ZOO_SOURCE_DIR "/examples/zoo/bear.txt");

double diagonal(const Points& V) { return (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm(); }

/// Largest per-vertex distance between two #V by 3 surfaces.
double max_distance(const Points& a, const Points& b) { return (a - b).rowwise().norm().maxCoeff(); }

/// A document with the cow, a synchronously built rig and its example skeleton.
void load_rigged_cow(Document& doc) {
  doc.open_mesh_file(QString::fromStdString(zoo::test::zoo_mesh("cow")));
  doc.rig_controller().set_synchronous_builds(true);
  doc.import_skeleton_file(kCowSkeleton);
  doc.undo_stack()->clear();
}

TEST(RigController, ADragOnTheCowMovesTheSurfaceAsOneUndoStepAndUndoRestoresIt) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  ASSERT_TRUE(std::filesystem::exists(kCowSkeleton.toStdString()));
  Document doc;
  load_rigged_cow(doc);
  auto* controller = &doc.rig_controller();
  ASSERT_TRUE(controller->has_rig());
  EXPECT_EQ(controller->name().toStdString(), "ARAP (pseudo mesh) + skinning");

  const Skeleton& sk = doc.skeleton();
  const int pelvis = sk.find("pelvis"), head = sk.find("head");
  ASSERT_GE(pelvis, 0);
  ASSERT_GE(head, 0);
  const Points rest = doc.mesh().V;
  const double diag = diagonal(rest);
  EXPECT_LT(max_distance(doc.posed_vertices(), rest), 1e-9 * diag);

  ASSERT_TRUE(doc.add_handle(pelvis));
  ASSERT_TRUE(doc.add_handle(head));
  EXPECT_LT(max_distance(doc.posed_vertices(), rest), 1e-6 * diag);  // handles at rest: the rest pose
  const int steps_before = doc.undo_stack()->count();

  // Lift the head by a fifth of the cow's size in 20 frames, as a drag does.
  const Vec3 head_rest = sk.joint(head).position;
  const Vec3 lift(0, 0.2 * diag, 0);
  const int k = doc.begin_drag();
  for (int i = 1; i <= 20; ++i) ASSERT_TRUE(doc.drag_handle(k, head, head_rest + lift * (i / 20.0)));
  doc.end_drag();
  EXPECT_EQ(doc.undo_stack()->count(), steps_before + 1);  // the whole drag is one step

  const Points posed = doc.posed_vertices();
  ASSERT_TRUE(posed.allFinite());
  // The head joint is where it was dragged, the pelvis where it was held.
  EXPECT_LT((doc.posed_joints().row(head).transpose() - (head_rest + lift)).norm(), 0.02 * diag);
  EXPECT_LT((doc.posed_joints().row(pelvis).transpose() - sk.joint(pelvis).position).norm(), 0.02 * diag);
  // The surface moved: the snout's skin by about the lift, the hind feet hardly.
  const double moved = max_distance(posed, rest);
  EXPECT_GT(moved, 0.5 * lift.norm());
  EXPECT_LT(moved, 3.0 * lift.norm());
  const Vec3 toe = sk.joint(sk.find("toe.L")).position;
  double near_toe = 0;
  for (int v = 0; v < rest.rows(); ++v)
    if ((rest.row(v).transpose() - toe).norm() < 0.05 * diag)
      near_toe = std::max(near_toe, (posed.row(v) - rest.row(v)).norm());
  EXPECT_LT(near_toe, 0.25 * lift.norm());
  std::printf("[ rig ] cow drag: max skin displacement %.4f (lift %.4f), near the hind toe %.4f; last solve %.2f ms\n",
              moved, lift.norm(), near_toe, doc.last_pose_stats().solve_ms);

  // Undo: the exact rest surface again; redo twice gives the same pose twice (no history dependence).
  doc.undo_stack()->undo();
  EXPECT_LT(max_distance(doc.posed_vertices(), rest), 1e-6 * diag);
  doc.undo_stack()->redo();
  const Points redone = doc.posed_vertices();
  EXPECT_GT(max_distance(redone, rest), 0.5 * lift.norm());
  EXPECT_LT(max_distance(redone, posed), 0.05 * diag);  // cold and warm solves agree closely
  doc.undo_stack()->undo();
  doc.undo_stack()->redo();
  EXPECT_LT(max_distance(doc.posed_vertices(), redone), 1e-9 * diag);

  // Removing both handles: back at rest.
  ASSERT_TRUE(doc.remove_handle(head));
  ASSERT_TRUE(doc.remove_handle(pelvis));
  EXPECT_LT(max_distance(doc.posed_vertices(), rest), 1e-6 * diag);
}

TEST(RigController, WithoutARigItFollowsTheHandlesAndAStaleRigIsRefused) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  Document doc;
  load_rigged_cow(doc);
  auto* controller = &doc.rig_controller();
  ASSERT_TRUE(controller->has_rig());
  std::shared_ptr<Rig> rig = controller->shared_rig();
  // Another skeleton (a moved joint): the rig no longer fits and is not used.
  Skeleton other = doc.skeleton().with_positions(doc.skeleton().positions() * 0.99);
  EXPECT_TRUE(rig_fits(*rig, doc.mesh(), doc.skeleton()));
  EXPECT_FALSE(rig_fits(*rig, doc.mesh(), other));

  Document plain;  // no rig until one is installed
  plain.reset_to_mesh(test::pillar_mesh(), QString(), UpAxis::Z);
  plain.set_skeleton(test::pillar_skeleton());
  auto* e2 = &plain.rig_controller();
  EXPECT_FALSE(e2->has_rig());
  plain.add_handle(3);
  const int k = plain.begin_drag();
  plain.drag_handle(k, 3, Vec3(0.5, 0, 2.9));
  plain.end_drag();
  EXPECT_TRUE(plain.posed_joints().row(3).transpose().isApprox(Vec3(0.5, 0, 2.9)));
  EXPECT_TRUE(plain.posed_joints().row(2).transpose().isApprox(test::pillar_skeleton().joint(2).position));
  EXPECT_TRUE(plain.posed_vertices().isApprox(plain.mesh().V));

  // The cow's rig does not fit the pillar: refused, nothing changes.
  QSignalSpy changed(&plain.rig_controller(), &RigController::rigChanged);
  const std::uint64_t generation = plain.rig_generation();
  EXPECT_FALSE(plain.rig_controller().install(rig));
  EXPECT_FALSE(plain.rig_controller().has_rig());
  EXPECT_EQ(plain.rig_in_use(), nullptr);
  EXPECT_EQ(plain.rig_generation(), generation);
  EXPECT_EQ(changed.count(), 0);
  // Installing a rig built for exactly this mesh and skeleton: the document poses again, and the surface
  // follows the held head.
  auto pillar_rig = std::make_shared<Rig>(Rig::build(plain.mesh(), plain.skeleton()));
  EXPECT_TRUE(plain.rig_controller().install(pillar_rig));
  EXPECT_EQ(changed.count(), 1);
  EXPECT_NE(plain.rig_generation(), generation);
  EXPECT_EQ(plain.rig_in_use(), pillar_rig.get());
  auto* e3 = &plain.rig_controller();
  ASSERT_TRUE(e3->has_rig());
  EXPECT_FALSE(plain.posed_vertices().isApprox(plain.mesh().V));  // the surface follows the held head now
  EXPECT_TRUE(plain.posed_vertices().allFinite());
}

TEST(RigBuilder, BuildsOffTheGuiThreadWhileTheEventLoopRuns) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  const Mesh cow = read_mesh(zoo::test::zoo_mesh("cow"));
  const Skeleton sk = read_skeleton(kCowSkeleton.toStdString());
  RigBuilder b;
  QSignalSpy finished(&b, &RigBuilder::finished), failed(&b, &RigBuilder::failed),
      cancelled(&b, &RigBuilder::cancelled), progress(&b, &RigBuilder::progress);
  int ticks = 0;
  QTimer timer;
  QObject::connect(&timer, &QTimer::timeout, [&] { ++ticks; });
  timer.start(1);
  b.start(cow, sk);
  EXPECT_TRUE(b.running());
  ASSERT_TRUE(finished.wait(120000)) << (failed.isEmpty() ? "" : failed.front().front().toString().toStdString());
  EXPECT_FALSE(b.running());
  EXPECT_EQ(failed.count(), 0);
  EXPECT_EQ(cancelled.count(), 0);
  EXPECT_GT(progress.count(), 0);
  EXPECT_GT(ticks, 0);  // the GUI thread's timer kept firing during the build
  auto rig = finished.front().front().value<std::shared_ptr<Rig>>();
  ASSERT_NE(rig, nullptr);
  EXPECT_TRUE(rig_fits(*rig, cow, sk));
  std::printf("[ rig ] cow rig built in %.2f s off the GUI thread; %d timer ticks meanwhile, %lld progress reports\n",
              finished.front().at(1).toDouble(), ticks, static_cast<long long>(progress.count()));
}

TEST(RigBuilder, CancelStopsTheBuildAndANewerStartWins) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  const Mesh cow = read_mesh(zoo::test::zoo_mesh("cow"));
  const Skeleton sk = read_skeleton(kCowSkeleton.toStdString());
  RigBuilder b;
  QSignalSpy finished(&b, &RigBuilder::finished), cancelled(&b, &RigBuilder::cancelled);
  b.start(cow, sk);
  b.cancel();
  ASSERT_TRUE(cancelled.wait(60000));
  EXPECT_EQ(finished.count(), 0);
  EXPECT_FALSE(b.running());

  // Two starts in a row: only the second one reports.
  b.start(cow, sk);
  const Skeleton smaller = sk.with_positions(sk.positions() * 0.98);
  b.start(cow, smaller);
  ASSERT_TRUE(finished.wait(120000));
  b.wait_for_workers();
  QApplication::processEvents();
  ASSERT_EQ(finished.count(), 1);
  EXPECT_EQ(cancelled.count(), 1);  // only the explicit cancel: the superseded build stays silent
  EXPECT_TRUE(rig_fits(*finished.front().front().value<std::shared_ptr<Rig>>(), cow, smaller));

  // A skeleton the core refuses (no bone) fails with a message instead of crashing.
  QSignalSpy failed(&b, &RigBuilder::failed);
  b.start(cow, Skeleton({Joint{"lonely", Vec3(0, 0, 0), -1}}));
  ASSERT_TRUE(failed.wait(60000));
  EXPECT_FALSE(failed.front().front().toString().isEmpty());
}

TEST(MainWindowRig, ImportingASkeletonBuildsTheRigInTheBackgroundAndSwapsItIn) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  MainWindow w;
  QStringList errors;
  test::scripted(w).on_error = ([&](const QString&, const QString& m) { errors << m; });
  test::scripted(w).on_unsaved = ([](const QString&) { return UnsavedAnswer::Discard; });
  ASSERT_TRUE(w.open_mesh(QString::fromStdString(zoo::test::zoo_mesh("cow"))));
  QSignalSpy finished(w.rig_builder(), &RigBuilder::finished);
  ASSERT_TRUE(w.import_skeleton(kCowSkeleton)) << errors.join("\n").toStdString();
  EXPECT_TRUE(w.rig_builder()->running());
  EXPECT_FALSE(w.has_rig());
  auto* bar = w.findChild<QProgressBar*>("rigProgress");
  ASSERT_NE(bar, nullptr);
  EXPECT_FALSE(bar->isHidden());
  ASSERT_TRUE(finished.wait(120000));
  QApplication::processEvents();
  EXPECT_TRUE(w.has_rig());
  EXPECT_TRUE(bar->isHidden());
  EXPECT_EQ(w.document()->undo_stack()->count(), 1);  // only the import: installing the rig is no edit

  // Posing now deforms the surface; undo restores it.
  Document* doc = w.document();
  const int head = doc->skeleton().find("head"), pelvis = doc->skeleton().find("pelvis");
  doc->add_handle(pelvis);
  doc->add_handle(head);
  const Points rest = doc->mesh().V;
  const int k = doc->begin_drag();
  doc->drag_handle(k, head, doc->skeleton().joint(head).position + Vec3(0, 0.1, 0.05));
  doc->end_drag();
  EXPECT_GT(max_distance(doc->posed_vertices(), rest), 0.05);
  doc->undo_stack()->undo();
  EXPECT_LT(max_distance(doc->posed_vertices(), rest), 1e-6);

  // Undoing the import drops the rig (no skeleton); redoing builds it again.
  doc->undo_stack()->undo();
  doc->undo_stack()->undo();
  doc->undo_stack()->undo();
  EXPECT_FALSE(doc->has_skeleton());
  EXPECT_FALSE(w.has_rig());
  doc->undo_stack()->redo();
  EXPECT_TRUE(w.rig_builder()->running());
  ASSERT_TRUE(finished.wait(120000));
  EXPECT_TRUE(w.has_rig());
  EXPECT_TRUE(errors.isEmpty()) << errors.join("\n").toStdString();
}

TEST(MainWindowRig, TheCancelButtonStopsABigBuildAndTheWindowStaysUsable) {
  ZOO_REQUIRE_ZOO_MESH("bear");
  MainWindow w;
  QStringList errors;
  test::scripted(w).on_error = ([&](const QString&, const QString& m) { errors << m; });
  ASSERT_TRUE(w.open_mesh(QString::fromStdString(zoo::test::zoo_mesh("bear"))));
  QSignalSpy cancelled(w.rig_builder(), &RigBuilder::cancelled);
  ASSERT_TRUE(w.import_skeleton(kBearSkeleton)) << errors.join("\n").toStdString();
  ASSERT_TRUE(w.rig_builder()->running());
  // The GUI thread keeps working meanwhile: selection, display toggles.
  QElapsedTimer t;
  t.start();
  w.document()->set_selected_joint(1);
  w.document()->toggle_wireframe();
  QApplication::processEvents();
  EXPECT_LT(t.elapsed(), 1000);
  EXPECT_EQ(w.document()->selected_joint(), 1);
  auto* cancel = w.findChild<QToolButton*>("rigCancel");
  ASSERT_NE(cancel, nullptr);
  EXPECT_FALSE(cancel->isHidden());
  cancel->click();
  ASSERT_TRUE(cancelled.wait(60000));
  EXPECT_FALSE(w.has_rig());
  EXPECT_TRUE(cancel->isHidden());
  EXPECT_TRUE(w.findChild<QProgressBar*>("rigProgress")->isHidden());
  EXPECT_TRUE(errors.isEmpty()) << errors.join("\n").toStdString();
}

}  // namespace
}  // namespace zoo::ui

namespace zoo::ui {
namespace {

TEST(SkeletonEditing, ExtrudeDeleteRenameAreUndoableAndRebuildTheRig) {
  MainWindow w;
  QStringList errors;
  test::scripted(w).on_error = ([&](const QString&, const QString& m) { errors << m; });
  Document* doc = w.document();
  QSignalSpy built(w.rig_builder(), &RigBuilder::finished);
  test::load_pillar(*doc);
  ASSERT_TRUE(built.wait(60000));
  ASSERT_TRUE(w.has_rig());
  const Skeleton rest = test::pillar_skeleton();

  // E on the head: a child along spine → head, selected; one undo step; the rig is rebuilt for it.
  doc->set_selected_joint(3);
  doc->add_handle(3);
  w.action("actionExtrudeJoint")->trigger();
  ASSERT_EQ(doc->joint_count(), 6);
  EXPECT_EQ(doc->selected_joint(), 5);
  EXPECT_EQ(doc->skeleton().joint(5).name, "head.child");
  EXPECT_EQ(doc->skeleton().joint(5).parent, 3);
  EXPECT_TRUE(doc->skeleton().joint(5).position.isApprox(Vec3(0, 0, 2.9 + 0.45)));
  EXPECT_TRUE(doc->handle_targets().empty());  // handles are cleared with a skeleton edit
  EXPECT_FALSE(w.has_rig());
  ASSERT_TRUE(built.wait(60000));
  EXPECT_TRUE(w.has_rig());
  EXPECT_EQ(doc->undo_stack()->undoText(), "Add joint 'head.child'");

  // Delete the chest: head and arm go to the spine, indices shift down.
  ASSERT_TRUE(doc->delete_joint(2));
  ASSERT_EQ(doc->joint_count(), 5);
  EXPECT_EQ(doc->skeleton().find("chest"), -1);
  const int head = doc->skeleton().find("head"), arm = doc->skeleton().find("arm"),
            spine = doc->skeleton().find("spine");
  EXPECT_EQ(doc->skeleton().joint(head).parent, spine);
  EXPECT_EQ(doc->skeleton().joint(arm).parent, spine);
  EXPECT_EQ(doc->skeleton().joint(doc->skeleton().find("head.child")).parent, head);
  EXPECT_EQ(doc->selected_joint(), spine);

  // Rename; a used or empty name is refused without an undo step.
  const int steps = doc->undo_stack()->count();
  EXPECT_FALSE(doc->rename_joint(head, "spine"));
  EXPECT_FALSE(doc->rename_joint(head, "  "));
  EXPECT_EQ(doc->undo_stack()->count(), steps);
  ASSERT_TRUE(doc->rename_joint(head, "skull"));
  EXPECT_EQ(doc->skeleton().joint(head).name, "skull");
  // Delete without a selected joint does nothing.
  EXPECT_FALSE(doc->delete_joint(-1));

  // Undo everything: the pillar's skeleton and the handle come back.
  doc->undo_stack()->undo();
  doc->undo_stack()->undo();
  doc->undo_stack()->undo();
  ASSERT_EQ(doc->joint_count(), 5);
  for (int j = 0; j < 5; ++j) {
    EXPECT_EQ(doc->skeleton().joint(j).name, rest.joint(j).name);
    EXPECT_EQ(doc->skeleton().joint(j).parent, rest.joint(j).parent);
  }
  EXPECT_TRUE(doc->is_handle(3));
  ASSERT_TRUE(built.wait(60000));  // rebuilt for the restored skeleton
  EXPECT_TRUE(w.has_rig());
  EXPECT_TRUE(errors.isEmpty()) << errors.join("\n").toStdString();
}

}  // namespace
}  // namespace zoo::ui

namespace zoo::ui {
namespace {

TEST(RigController, DragFramesOnTheZooBear) {
  // The zoo bear (~14k vertices): what one drag frame's solve costs (ARAP + fit + skinning), printed, not asserted.
  ZOO_REQUIRE_ZOO_MESH("bear");
  Document doc;
  doc.open_mesh_file(QString::fromStdString(zoo::test::zoo_mesh("bear")));
  doc.rig_controller().set_synchronous_builds(true);
  QElapsedTimer build;
  build.start();
  doc.import_skeleton_file(kBearSkeleton);
  const double build_s = static_cast<double>(build.elapsed()) / 1000.0;
  auto* controller = &doc.rig_controller();
  ASSERT_TRUE(controller->has_rig());
  const int root = doc.skeleton().root();
  int leaf = -1;
  for (int j = 0; j < doc.joint_count(); ++j)
    if (doc.skeleton().children(j).empty()) leaf = j;
  ASSERT_GE(leaf, 0);
  doc.add_handle(root);
  doc.add_handle(leaf);
  const Vec3 p = doc.skeleton().joint(leaf).position;
  const double diag = (doc.mesh().V.colwise().maxCoeff() - doc.mesh().V.colwise().minCoeff()).norm();
  const int frames = 30;
  double solve = 0, arap = 0, fit = 0, skin = 0;
  const int k = doc.begin_drag();
  for (int i = 1; i <= frames; ++i) {
    ASSERT_TRUE(doc.drag_handle(k, leaf, p + Vec3(0.1 * diag * i / frames, 0, 0)));
    solve += doc.last_pose_stats().solve_ms;
    arap += controller->last_rig_stats().arap_ms;
    fit += controller->last_rig_stats().fit_ms;
    skin += controller->last_rig_stats().skin_ms;
  }
  doc.end_drag();
  ASSERT_TRUE(doc.posed_vertices().allFinite());
  EXPECT_GT((doc.posed_vertices() - doc.mesh().V).rowwise().norm().maxCoeff(), 0.02 * diag);
  std::printf(
      "[ rig ] bear %d vertices, %d joints: rig built in %.2f s; drag frame solve %.2f ms "
      "(ARAP %.2f, fit %.2f, skin %.2f) over %d frames\n",
      doc.mesh().vertex_count(), doc.joint_count(), build_s, solve / frames, arap / frames, fit / frames, skin / frames,
      frames);
}

// The viewport's caches (SceneQueries) key on the document's rig generation, not on the rig's address: a
// new rig built where the old one lived (here the same std::optional's storage, as an allocator may do
// after a free) must not be served the old rig's heat-map weights or pseudo-mesh edges.
TEST(SceneQueries, ANewRigAtTheOldRigsAddressIsNotServedTheOldCaches) {
  Document doc;
  test::load_pillar(doc);
  std::optional<Rig> slot;
  auto install = [&] {
    slot.reset();
    slot.emplace(Rig::build(doc.mesh(), doc.skeleton()));
    ASSERT_TRUE(doc.rig_controller().install(std::shared_ptr<Rig>(&*slot, [](Rig*) {})));
  };
  auto weights_of = [](const Rig& rig, int bone) {
    std::vector<float> w(static_cast<size_t>(rig.surface().vertex_count()), 0.f);
    const SkinWeights& sw = rig.weights();
    for (int v = 0; v < sw.vertex_count(); ++v)
      for (int k = 0; k < sw.influences; ++k)
        if (sw.bone(v, k) == bone) w[static_cast<size_t>(v)] += static_cast<float>(sw.weight(v, k));
    return w;
  };
  install();
  const Rig* first = &*slot;
  SceneQueries q(&doc);
  ASSERT_EQ(q.rig(), first);
  const std::vector<float> before = q.bone_weights(1);
  EXPECT_EQ(before, weights_of(*slot, 1));
  ASSERT_FALSE(q.pseudo_edges().empty());

  // The chest moves down by half a unit: other weights, the same joint count, a new rig at the same address.
  std::vector<Joint> joints = doc.skeleton().joints();
  joints[2].position.z() -= 0.5;
  doc.set_skeleton(Skeleton(joints));
  install();
  ASSERT_EQ(&*slot, first);
  ASSERT_EQ(q.rig(), first);
  const std::vector<float> after = q.bone_weights(1);
  EXPECT_EQ(after, weights_of(*slot, 1));
  EXPECT_NE(after, before);
  std::vector<std::pair<int, int>> edges;
  const Triangles& F = slot->pseudo_mesh().mesh.F;
  for (int f = 0; f < F.rows(); ++f)
    for (int c = 0; c < 3; ++c) edges.emplace_back(std::minmax(F(f, c), F(f, (c + 1) % 3)));
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  EXPECT_EQ(q.pseudo_edges(), edges);
  doc.clear();  // the rig controller lets go of the rig before `slot` ends
  EXPECT_EQ(doc.rig_in_use(), nullptr);
}

}  // namespace
}  // namespace zoo::ui
