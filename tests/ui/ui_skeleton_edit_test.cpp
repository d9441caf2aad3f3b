// Skeleton edit mode and pseudo-mesh editing without a display (offscreen):
// moving a rest joint as ONE undo step (and the rig rebuilt only after the drag, with the document's
// pseudo-mesh settings), reparenting (cycles and a second root refused with a message, one undo step, the
// joint tree's drop), exporting the skeleton, global / per-bone δ and pseudo-vertex offsets (undo / redo,
// the rig's pseudo mesh follows at once, they survive save and open), the edit-mode toggle (Tab).
// The snap-to-volume geometry itself is tested in core (tests/core/mesh_raycast_test.cpp); the mouse drag
// with snap in a real window in ui_viewport_test.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QDropEvent>
#include <QLabel>
#include <QMimeData>
#include <QTreeView>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardItem>
#include <QStandardItemModel>
#include <QTest>
#include <QUndoStack>

#include "ui_test_support.h"
#include "zoo/mesh_io.h"
#include "zoo/pseudo_mesh.h"
#include "zoo/skeleton_io.h"
#include "zoo/ui/document.h"
#include "zoo/ui/joint_tree.h"
#include "zoo/ui/main_window.h"
#include "zoo/ui/pseudo_mesh_panel.h"
#include "zoo/ui/rig_builder.h"
#include "zoo/ui/rig_controller.h"
#include "zoo/ui/viewport.h"

namespace zoo::ui {
namespace {

enum { kRoot = 0, kSpine = 1, kChest = 2, kHead = 3, kArm = 4 };

struct Window : test::QuietWindow {
  const Rig* rig() { return doc()->rig_controller().rig(); }
  // Waits until the background build (if any) delivered and the rig fits the document.
  void wait_rig() {
    for (int i = 0; i < 4 && w.rig_builder()->running(); ++i) {
      QSignalSpy done(w.rig_builder(), &RigBuilder::finished);
      if (!done.wait(120000)) break;
      QApplication::processEvents();
    }
    ASSERT_TRUE(w.has_rig()) << errors.join("\n").toStdString();
  }
};

Vec3 joint_pos(const Document& d, int j) { return d.skeleton().joint(j).position; }

// ---- moving joints -----------------------------------------------------------------------------------------

TEST(SkeletonEdit, AJointDragIsOneUndoStepAndClearsTheHandlesUntilUndone) {
  Document doc;
  test::load_pillar(doc);
  doc.add_handle(kHead);
  const int steps = doc.undo_stack()->count();
  const Vec3 start = joint_pos(doc, kArm);
  const int k = doc.begin_drag();
  for (int i = 1; i <= 10; ++i) EXPECT_TRUE(doc.move_joint(k, kArm, start + Vec3(0.01 * i, 0, 0.02 * i)));
  EXPECT_TRUE(doc.skeleton_drag_active());
  QSignalSpy finished(&doc, &Document::skeletonDragFinished);
  doc.end_drag();
  EXPECT_EQ(finished.count(), 1);
  EXPECT_FALSE(doc.skeleton_drag_active());
  EXPECT_EQ(doc.undo_stack()->count(), steps + 1);  // ten moves, one step
  EXPECT_TRUE(joint_pos(doc, kArm).isApprox(start + Vec3(0.1, 0, 0.2)));
  EXPECT_TRUE(doc.handle_targets().empty());  // a skeleton edit clears the handles
  EXPECT_EQ(doc.selected_joint(), kArm);
  EXPECT_TRUE(doc.undo_stack()->undoText().contains("arm")) << doc.undo_stack()->undoText().toStdString();
  // The other joints did not move.
  EXPECT_EQ(joint_pos(doc, kChest), test::pillar_skeleton().joint(kChest).position);

  doc.undo_stack()->undo();
  EXPECT_EQ(joint_pos(doc, kArm), start);
  EXPECT_TRUE(doc.is_handle(kHead));  // back with the undo
  doc.undo_stack()->redo();
  EXPECT_TRUE(joint_pos(doc, kArm).isApprox(start + Vec3(0.1, 0, 0.2)));

  // Refused: no joint, a non-finite position (nothing pushed).
  const int n = doc.undo_stack()->count();
  EXPECT_FALSE(doc.move_joint(0, 17, start));
  EXPECT_FALSE(doc.move_joint(0, kArm, Vec3(NAN, 0, 0)));
  EXPECT_EQ(doc.undo_stack()->count(), n);
}

TEST(SkeletonEdit, ADragBackToItsStartLeavesNoUndoStep) {
  Document doc;
  test::load_pillar(doc);
  const Vec3 start = joint_pos(doc, kHead);
  const int k = doc.begin_drag();
  doc.move_joint(k, kHead, start + Vec3(0.1, 0, 0));
  doc.move_joint(k, kHead, start);  // Esc puts it back
  doc.end_drag();
  EXPECT_EQ(doc.undo_stack()->count(), 0);
  EXPECT_EQ(joint_pos(doc, kHead), start);
}

TEST(SkeletonEdit, TheRigIsRebuiltAfterTheDragNotDuringItWithTheDocumentsDelta) {
  Window win;
  test::load_pillar(*win.doc());
  win.wait_rig();
  Document* d = win.doc();
  ASSERT_TRUE(d->set_pseudo_delta(0.07));
  ASSERT_TRUE(win.w.has_rig());  // rebuilt at once with the rig's weights
  EXPECT_DOUBLE_EQ(win.rig()->pseudo_mesh().delta, 0.07);

  const Vec3 start = joint_pos(*d, kArm);
  const int k = d->begin_drag();
  d->move_joint(k, kArm, start + Vec3(0.05, 0, 0));
  d->move_joint(k, kArm, start + Vec3(0.1, 0, 0));
  EXPECT_FALSE(win.w.rig_builder()->running()) << "no rebuild while dragging";
  d->end_drag();
  EXPECT_TRUE(win.w.rig_builder()->running()) << "the rebuild starts when the drag ends";
  win.wait_rig();
  // The new rig is for the moved skeleton and uses the document's δ, not the default.
  EXPECT_TRUE(win.rig()->skeleton().joint(kArm).position.isApprox(start + Vec3(0.1, 0, 0)));
  EXPECT_DOUBLE_EQ(win.rig()->pseudo_mesh().delta, 0.07);
  EXPECT_DOUBLE_EQ(win.rig()->options().pseudo.delta, 0.07);
}

// ---- reparenting -------------------------------------------------------------------------------------------

TEST(SkeletonEdit, ReparentIsOneUndoStepAndCyclesOrASecondRootAreRefused) {
  Document doc;
  test::load_pillar(doc);
  QStringList messages;
  QObject::connect(&doc, &Document::message, [&](const QString& m) { messages << m; });

  ASSERT_TRUE(doc.set_joint_parent(kArm, kSpine));
  EXPECT_EQ(doc.skeleton().joint(kArm).parent, kSpine);
  EXPECT_EQ(doc.undo_stack()->count(), 1);
  EXPECT_EQ(doc.skeleton().joint(kArm).position, test::pillar_skeleton().joint(kArm).position);  // stays put
  doc.undo_stack()->undo();
  EXPECT_EQ(doc.skeleton().joint(kArm).parent, kChest);
  doc.undo_stack()->redo();
  EXPECT_EQ(doc.skeleton().joint(kArm).parent, kSpine);

  const int n = doc.undo_stack()->count();
  // spine under head: head is below spine, a cycle.
  EXPECT_FALSE(doc.set_joint_parent(kSpine, kHead));
  ASSERT_FALSE(messages.isEmpty());
  EXPECT_TRUE(messages.back().contains("cycle")) << messages.back().toStdString();
  EXPECT_FALSE(doc.set_joint_parent(kChest, kChest));
  EXPECT_TRUE(messages.back().contains("own parent")) << messages.back().toStdString();
  // No parent: a second root.
  EXPECT_FALSE(doc.set_joint_parent(kHead, -1));
  EXPECT_TRUE(messages.back().contains("second root")) << messages.back().toStdString();
  // The root has no parent to change.
  EXPECT_FALSE(doc.set_joint_parent(kRoot, kHead));
  EXPECT_TRUE(messages.back().contains("root")) << messages.back().toStdString();
  EXPECT_EQ(doc.undo_stack()->count(), n);
  EXPECT_EQ(doc.skeleton().joint(kSpine).parent, kRoot);
}

TEST(SkeletonEdit, DroppingARowOnAnotherInTheJointTreeReparents) {
  Window win;
  test::load_pillar(*win.doc());
  JointTreePanel* tree = win.w.joint_panel();
  ASSERT_EQ(tree->item_of_joint(kArm)->parent(), tree->item_of_joint(kChest));
  EXPECT_TRUE(tree->drop_joint_on(kArm, kHead));
  EXPECT_EQ(win.doc()->skeleton().joint(kArm).parent, kHead);
  // The tree is rebuilt from the document: arm is now under head.
  ASSERT_NE(tree->item_of_joint(kArm), nullptr);
  EXPECT_EQ(tree->item_of_joint(kArm)->parent(), tree->item_of_joint(kHead));
  EXPECT_FALSE(tree->drop_joint_on(kChest, kArm));  // arm is below chest now: a cycle
  EXPECT_EQ(win.doc()->skeleton().joint(kChest).parent, kSpine);
  win.doc()->undo_stack()->undo();
  EXPECT_EQ(tree->item_of_joint(kArm)->parent(), tree->item_of_joint(kChest));
  EXPECT_NE(win.w.action("actionSetParent"), nullptr);
}

TEST(SkeletonEdit, ARealDropEventOnTheTreeReparentsAndLeavesTheModelToTheDocument) {
  Window win;
  test::load_pillar(*win.doc());
  JointTreePanel* tree = win.w.joint_panel();
  QTreeView* view = tree->view();
  view->resize(320, 400);
  view->expandAll();
  win.doc()->set_selected_joint(kArm);  // the row being dragged is the selected one
  ASSERT_EQ(tree->current_joint(), kArm);
  const QModelIndex arm = tree->item_of_joint(kArm)->index(), spine = tree->item_of_joint(kSpine)->index();
  std::unique_ptr<QMimeData> mime(tree->model()->mimeData({arm}));
  const QPoint at = view->visualRect(spine).center();
  ASSERT_TRUE(view->visualRect(spine).isValid());
  // As a real drag: enter (Qt delivers the drop to the widget that accepted the enter), move, drop.
  QDragEnterEvent enter(at, Qt::MoveAction, mime.get(), Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(view->viewport(), &enter);
  ASSERT_TRUE(enter.isAccepted());
  QDragMoveEvent move(at, Qt::MoveAction, mime.get(), Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(view->viewport(), &move);
  QDropEvent drop(QPointF(at), Qt::MoveAction, mime.get(), Qt::LeftButton, Qt::NoModifier);
  QStringList messages;
  QObject::connect(win.doc(), &Document::message, [&](const QString& m) { messages << m; });
  QApplication::sendEvent(view->viewport(), &drop);
  EXPECT_TRUE(messages.isEmpty()) << messages.join("\n").toStdString();
  EXPECT_EQ(win.doc()->skeleton().joint(kArm).parent, kSpine);
  EXPECT_EQ(win.doc()->undo_stack()->count(), 1);
  EXPECT_EQ(tree->item_of_joint(kArm)->parent(), tree->item_of_joint(kSpine));
  EXPECT_EQ(tree->model()->rowCount(), 1);  // still one root row: the model did not move rows itself
}

// ---- import / export ---------------------------------------------------------------------------------------

TEST(SkeletonEdit, ExportSkeletonWritesTheOriginalsTextFormatThatReadsBack) {
  zoo::test::TempDir dir;
  Window win;
  test::load_pillar(*win.doc());
  win.doc()->move_joint(0, kArm, Vec3(0.25, 0.05, 2.2));
  ASSERT_NE(win.w.action("actionExportSkeleton"), nullptr);
  QString suggested;
  test::scripted(win.w).on_export_skeleton_path = ([&](const QString& s) {
    suggested = s;
    return QString::fromStdString(dir.file("edited"));  // ".txt" is added
  });
  win.w.action("actionExportSkeleton")->trigger();
  EXPECT_TRUE(suggested.endsWith(".txt")) << suggested.toStdString();
  const Skeleton back = read_skeleton(dir.file("edited.txt"));
  ASSERT_EQ(back.joint_count(), 5);
  for (int j = 0; j < 5; ++j) {
    EXPECT_EQ(back.joint(j).name, win.doc()->skeleton().joint(j).name);
    EXPECT_LT((back.joint(j).position - win.doc()->skeleton().joint(j).position).norm(), 1e-6);
  }
  EXPECT_TRUE(win.errors.isEmpty());
  // Into a folder that does not exist: a dialog naming the file, nothing written.
  EXPECT_FALSE(win.w.export_skeleton(QString::fromStdString(dir.file("no/such/dir/s.txt"))));
  ASSERT_EQ(win.errors.size(), 1);
  EXPECT_TRUE(win.errors.front().contains("s.txt")) << win.errors.front().toStdString();
  // And it imports again (File ▸ Import Skeleton).
  EXPECT_TRUE(win.w.import_skeleton(QString::fromStdString(dir.file("edited.txt"))));
  EXPECT_LT((win.doc()->skeleton().joint(kArm).position - Vec3(0.25, 0.05, 2.2)).norm(), 1e-6);
}

// ---- pseudo-mesh edits -------------------------------------------------------------------------------------

TEST(PseudoEdit, DeltaBoneDeltaAndOffsetsAreUndoableSteps) {
  Document doc;
  test::load_pillar(doc);
  const int head_bone = doc.skeleton().bone_of_joint(kHead);
  EXPECT_TRUE(doc.set_pseudo_delta(0.06));
  EXPECT_FALSE(doc.set_pseudo_delta(0.06));  // unchanged: nothing pushed
  EXPECT_FALSE(doc.set_pseudo_delta(-1));
  EXPECT_TRUE(doc.set_bone_delta(head_bone, 0.12));
  EXPECT_FALSE(doc.set_bone_delta(head_bone, 0.0));  // must be > 0
  const int k = doc.begin_drag();
  for (int i = 1; i <= 5; ++i) doc.drag_pseudo_vertex(k, 7, Vec3(0.01 * i, 0, 0));
  doc.end_drag();
  EXPECT_EQ(doc.undo_stack()->count(), 3);
  EXPECT_DOUBLE_EQ(doc.pseudo_edits().delta, 0.06);
  EXPECT_DOUBLE_EQ(doc.pseudo_edits().bone_delta.at("head"), 0.12);
  EXPECT_TRUE(doc.pseudo_edits().offsets.at(7).isApprox(Vec3(0.05, 0, 0)));
  doc.undo_stack()->undo();
  EXPECT_TRUE(doc.pseudo_edits().offsets.empty());
  doc.undo_stack()->undo();
  EXPECT_TRUE(doc.pseudo_edits().bone_delta.empty());
  doc.undo_stack()->undo();
  EXPECT_DOUBLE_EQ(doc.pseudo_edits().delta, 0.0);
  doc.undo_stack()->redo();
  doc.undo_stack()->redo();
  doc.undo_stack()->redo();
  EXPECT_TRUE(doc.pseudo_edits().offsets.at(7).isApprox(Vec3(0.05, 0, 0)));
  EXPECT_TRUE(doc.set_bone_delta(head_bone, std::nullopt));  // reset
  EXPECT_TRUE(doc.pseudo_edits().bone_delta.empty());
  EXPECT_TRUE(doc.reset_pseudo_offsets());
  EXPECT_TRUE(doc.pseudo_edits().offsets.empty());
}

TEST(PseudoEdit, SkeletonEditsKeepOrDropThePseudoEditsAndUndoBringsThemBack) {
  Document doc;
  test::load_pillar(doc);
  doc.set_pseudo_delta(0.05);
  doc.set_bone_delta(doc.skeleton().bone_of_joint(kHead), 0.1);
  doc.drag_pseudo_vertex(0, 3, Vec3(0, 0.02, 0));
  // A move keeps the layout: offsets and per-bone δ stay.
  doc.move_joint(0, kHead, joint_pos(doc, kHead) + Vec3(0, 0, 0.05));
  EXPECT_EQ(doc.pseudo_edits().offsets.size(), 1u);
  EXPECT_EQ(doc.pseudo_edits().bone_delta.count("head"), 1u);
  // A rename: the per-bone δ follows the joint.
  doc.rename_joint(kHead, "skull");
  EXPECT_EQ(doc.pseudo_edits().bone_delta.count("skull"), 1u);
  EXPECT_EQ(doc.pseudo_edits().offsets.size(), 1u);
  // A new joint: another pseudo-mesh layout, the vertex offsets go; δ stays.
  doc.extrude_joint(kArm);
  EXPECT_TRUE(doc.pseudo_edits().offsets.empty());
  EXPECT_DOUBLE_EQ(doc.pseudo_edits().delta, 0.05);
  EXPECT_EQ(doc.pseudo_edits().bone_delta.count("skull"), 1u);
  doc.undo_stack()->undo();
  EXPECT_EQ(doc.pseudo_edits().offsets.size(), 1u);
}

TEST(PseudoEdit, TheRigsPseudoMeshFollowsEachEditAtOnce) {
  Window win;
  test::load_pillar(*win.doc());
  win.wait_rig();
  Document* d = win.doc();
  const Rig* before = win.rig();
  const double auto_delta = default_pseudo_delta(d->skeleton());
  EXPECT_DOUBLE_EQ(before->pseudo_mesh().delta, auto_delta);
  const SkinWeights weights = before->weights();
  const Points rest = before->pseudo_mesh().mesh.V;

  d->set_pseudo_delta(2 * auto_delta);
  ASSERT_TRUE(win.w.has_rig());
  EXPECT_DOUBLE_EQ(win.rig()->pseudo_mesh().delta, 2 * auto_delta);
  EXPECT_GT((win.rig()->pseudo_mesh().mesh.V - rest).norm(), 1e-3);
  // Same skin weights (δ does not change them): nothing was recomputed.
  EXPECT_EQ(win.rig()->weights().bone, weights.bone);
  EXPECT_FALSE(win.w.rig_builder()->running());

  const int head_bone = d->skeleton().bone_of_joint(kHead);
  d->set_bone_delta(head_bone, 0.11);
  EXPECT_DOUBLE_EQ(win.rig()->options().pseudo.bone_delta.at(head_bone), 0.11);

  const Points built = win.rig()->pseudo_mesh().mesh.V;
  const int v = 9;
  const int k = d->begin_drag();
  d->drag_pseudo_vertex(k, v, Vec3(0.02, 0, 0));
  d->drag_pseudo_vertex(k, v, Vec3(0.04, 0.01, 0));
  d->end_drag();
  EXPECT_TRUE((win.rig()->pseudo_mesh().mesh.V.row(v) - built.row(v)).transpose().isApprox(Vec3(0.04, 0.01, 0)));
  EXPECT_TRUE(win.rig()->posed_pseudo().row(v).isApprox(win.rig()->pseudo_mesh().mesh.V.row(v)));  // shown (rest pose)

  d->undo_stack()->undo();  // the offset
  EXPECT_TRUE(win.rig()->pseudo_mesh().mesh.V.row(v).isApprox(built.row(v)));
  d->undo_stack()->undo();  // the bone δ
  d->undo_stack()->undo();  // the global δ
  EXPECT_DOUBLE_EQ(win.rig()->pseudo_mesh().delta, auto_delta);
  EXPECT_TRUE(win.rig()->pseudo_mesh().mesh.V.isApprox(rest));
}

TEST(PseudoEdit, DeltaAndOffsetsSurviveSaveAndOpen) {
  zoo::test::TempDir dir;
  const std::string mesh_file = dir.file("pillar.off");
  write_mesh(mesh_file, test::pillar_mesh());
  const QString project = QString::fromStdString(dir.file("pillar.zoo"));
  Points edited_pseudo;
  {
    Window win;
    ASSERT_TRUE(win.w.open_mesh(QString::fromStdString(mesh_file)));
    win.doc()->set_up_axis(UpAxis::Z);
    win.doc()->set_skeleton(test::pillar_skeleton());
    win.wait_rig();
    Document* d = win.doc();
    d->set_pseudo_delta(0.08);
    d->set_bone_delta(d->skeleton().bone_of_joint(kArm), 0.03);
    d->drag_pseudo_vertex(0, 11, Vec3(0, 0, 0.05));
    ASSERT_TRUE(win.w.has_rig());
    edited_pseudo = win.rig()->pseudo_mesh().mesh.V;
    ASSERT_TRUE(win.w.save_to(project)) << win.errors.join("\n").toStdString();
  }
  {
    const Project p = load_project(project.toStdString());
    EXPECT_DOUBLE_EQ(p.pseudo_delta, 0.08);
    EXPECT_DOUBLE_EQ(p.bone_delta.at("arm"), 0.03);
    ASSERT_EQ(p.pseudo_offsets.size(), 1u);
    EXPECT_TRUE(p.pseudo_offsets.at(11).isApprox(Vec3(0, 0, 0.05)));
  }
  Window win;
  ASSERT_TRUE(win.w.open_project(project)) << win.errors.join("\n").toStdString();
  EXPECT_DOUBLE_EQ(win.doc()->pseudo_edits().delta, 0.08);
  EXPECT_DOUBLE_EQ(win.doc()->pseudo_edits().bone_delta.at("arm"), 0.03);
  EXPECT_TRUE(win.doc()->pseudo_edits().offsets.at(11).isApprox(Vec3(0, 0, 0.05)));
  win.wait_rig();
  EXPECT_LT((win.rig()->pseudo_mesh().mesh.V - edited_pseudo).norm(), 1e-9);
  // The panel shows them.
  PseudoMeshPanel* panel = win.w.pseudo_panel();
  EXPECT_DOUBLE_EQ(panel->global_delta_box()->value(), 0.08);
  EXPECT_TRUE(panel->reset_offsets_button()->isEnabled());
}

// ---- the panel and the edit mode ---------------------------------------------------------------------------

TEST(PseudoEdit, ThePanelEditsTheDocumentOneStepPerChange) {
  Window win;
  test::load_pillar(*win.doc());
  PseudoMeshPanel* panel = win.w.pseudo_panel();
  ASSERT_NE(panel, nullptr);
  EXPECT_EQ(panel->global_delta_box()->specialValueText(), "auto");
  EXPECT_EQ(panel->global_delta_box()->value(), 0.0);
  const int steps = win.doc()->undo_stack()->count();
  panel->global_delta_box()->setValue(0.05);
  EXPECT_DOUBLE_EQ(win.doc()->pseudo_edits().delta, 0.05);
  EXPECT_EQ(win.doc()->undo_stack()->count(), steps + 1);
  // Per-bone: disabled without a selection, then the selected joint's bone.
  EXPECT_FALSE(panel->bone_delta_box()->isEnabled());
  win.doc()->set_selected_joint(kHead);
  EXPECT_TRUE(panel->bone_delta_box()->isEnabled());
  panel->bone_delta_box()->setValue(0.09);
  EXPECT_DOUBLE_EQ(win.doc()->pseudo_edits().bone_delta.at("head"), 0.09);
  EXPECT_TRUE(panel->reset_bone_button()->isEnabled());
  panel->reset_bone_button()->click();
  EXPECT_TRUE(win.doc()->pseudo_edits().bone_delta.empty());
  EXPECT_EQ(panel->bone_delta_box()->value(), 0.0);  // "global"
  win.doc()->undo_stack()->undo();
  EXPECT_DOUBLE_EQ(panel->bone_delta_box()->value(), 0.09);  // the panel follows undo
}

TEST(SkeletonEdit, TabTogglesTheEditModeShownInTheToolbarAndStatusBar) {
  Window win;
  test::load_pillar(*win.doc());
  // Not shown (no OpenGL offscreen): the key goes straight to the viewport, as when it has the focus.
  QAction* edit = win.w.action("actionEditMode");
  ASSERT_NE(edit, nullptr);
  EXPECT_EQ(edit->shortcut(), QKeySequence(Qt::Key_Tab));
  EXPECT_FALSE(win.doc()->edit_mode());
  QTest::keyClick(win.w.viewport(), Qt::Key_Tab);
  QApplication::processEvents();
  EXPECT_TRUE(win.doc()->edit_mode());
  EXPECT_TRUE(edit->isChecked());
  const QString label = win.w.findChild<QLabel*>("editLabel")->text();
  EXPECT_TRUE(label.contains("EDIT")) << label.toStdString();
  EXPECT_TRUE(label.contains("snap")) << label.toStdString();
  win.w.action("actionSnapToVolume")->trigger();
  EXPECT_FALSE(win.doc()->snap_to_volume());
  EXPECT_FALSE(win.w.findChild<QLabel*>("editLabel")->text().contains("snap"));
  QTest::keyClick(win.w.viewport(), Qt::Key_Tab);
  QApplication::processEvents();
  EXPECT_FALSE(win.doc()->edit_mode());
  EXPECT_FALSE(edit->isChecked());
}

}  // namespace
}  // namespace zoo::ui
