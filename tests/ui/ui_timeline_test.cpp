// The animation model of the document and the timeline / dope sheet, without a display (offscreen): key
// insertion, deletion, moves (a drag is one step), paste and interpolation are each one undo step and undo
// exactly; scrubbing poses the clip's evaluated targets; the clip is saved in the project and read back;
// playback advances and wraps; mouse clicks and drags on the diamonds; and the frame at rest is the pose
// zoo::bake() gives (what `zooworld-cli pose --frame` and every exporter compute).
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QMenu>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>
#include <QTimer>
#include <QUndoStack>
#include <cmath>
#include <map>
#include <set>

#include "ui_test_support.h"
#include "zoo/mesh_io.h"
#include "zoo/project.h"
#include "zoo/ui/document.h"
#include "zoo/ui/main_window.h"
#include "zoo/ui/rig_controller.h"
#include "zoo/ui/timeline.h"

namespace zoo::ui {
namespace {

using test::load_pillar;

/// The pillar with control points on root and head, the head selected.
struct Scene {
  Document doc;
  int root = -1, head = -1, arm = -1;
  Scene() {
    load_pillar(doc);
    root = doc.skeleton().find("root");
    head = doc.skeleton().find("head");
    arm = doc.skeleton().find("arm");
    doc.add_handle(root);
    doc.add_handle(head);
    doc.undo_stack()->clear();
    doc.set_selected_joint(head);
  }
  Vec3 head_rest() const { return doc.skeleton().joint(head).position; }
  /// Moves the head handle to `p` (one drag) and keys it at `frame`.
  void key_head(int frame, const Vec3& p) {
    doc.set_current_frame(frame);
    const int k = doc.begin_drag();
    doc.drag_handle(k, head, p);
    doc.end_drag();
    ASSERT_TRUE(doc.insert_key(false));
  }
  const AnimationTrack* head_track() const { return doc.clip().find_joint("head"); }
};

std::vector<double> frames_of(const AnimationTrack* t) {
  std::vector<double> f;
  if (t)
    for (const AnimationKey& k : t->keys) f.push_back(k.frame);
  return f;
}

TEST(TimelineTracks, RenamingAJointRenamesItsTrackAndDeletingItDropsItOneUndoStepEach) {
  Scene s;
  s.key_head(0, s.head_rest());
  s.key_head(10, s.head_rest() + Vec3(0.3, 0, 0));
  const AnimationClip keyed = s.doc.clip();
  const int steps = s.doc.undo_stack()->count();

  ASSERT_TRUE(s.doc.rename_joint(s.head, QStringLiteral("skull")));
  EXPECT_EQ(s.doc.undo_stack()->count(), steps + 1);  // skeleton and clip in one step
  EXPECT_EQ(s.doc.clip().find_joint("head"), nullptr);
  ASSERT_NE(s.doc.clip().find_joint("skull"), nullptr);
  EXPECT_EQ(s.doc.clip().find_joint("skull")->keys, keyed.find_joint("head")->keys);
  s.doc.undo_stack()->undo();
  EXPECT_EQ(s.doc.clip(), keyed);
  EXPECT_GE(s.doc.skeleton().find("head"), 0);

  const int head = s.doc.skeleton().find("head");
  ASSERT_TRUE(s.doc.delete_joint(head));
  EXPECT_EQ(s.doc.undo_stack()->count(), steps + 1);
  EXPECT_EQ(s.doc.clip().find_joint("head"), nullptr);
  s.doc.undo_stack()->undo();
  EXPECT_EQ(s.doc.clip(), keyed);
  s.doc.undo_stack()->redo();
  EXPECT_EQ(s.doc.clip().find_joint("head"), nullptr);
}

TEST(Animation, ANewDocumentHasTheDefaultClipAtFrameZero) {
  Document doc;
  load_pillar(doc);
  EXPECT_EQ(doc.clip().fps, 24.0);
  EXPECT_EQ(doc.clip().first_frame, 0);
  EXPECT_EQ(doc.clip().last_frame, 47);
  EXPECT_TRUE(doc.clip().tracks.empty());
  EXPECT_EQ(doc.current_frame(), 0);
}

TEST(Animation, InsertingAKeyIsOneUndoStepAndUndoRemovesTheTrack) {
  Scene s;
  const AnimationClip before = s.doc.clip();
  test::ChangeSpy clip_changed(s.doc);
  s.doc.set_current_frame(7);
  EXPECT_FALSE(s.doc.is_modified());  // the current frame is view state
  const int steps = s.doc.undo_stack()->count();
  ASSERT_TRUE(s.doc.insert_key(false));
  EXPECT_EQ(s.doc.undo_stack()->count(), steps + 1);
  EXPECT_TRUE(s.doc.is_modified());
  EXPECT_GE(clip_changed.count(DocumentChange::Clip), 1);
  ASSERT_NE(s.head_track(), nullptr);
  ASSERT_EQ(s.head_track()->keys.size(), 1u);
  EXPECT_EQ(s.head_track()->keys[0].frame, 7);
  EXPECT_EQ(s.head_track()->keys[0].position, s.doc.handle_targets().at(s.head));
  EXPECT_EQ(s.doc.selected_keys().size(), 1u);  // the new key is selected
  s.doc.undo_stack()->undo();
  EXPECT_EQ(s.doc.clip(), before);
  EXPECT_TRUE(s.doc.selected_keys().empty());
  s.doc.undo_stack()->redo();
  EXPECT_NE(s.head_track(), nullptr);
}

TEST(Animation, KeyingAJointThatIsNotAControlPointSaysSoAndPushesNothing) {
  Scene s;
  QSignalSpy msg(&s.doc, &Document::message);
  s.doc.set_selected_joint(s.arm);
  const int steps = s.doc.undo_stack()->count();
  EXPECT_FALSE(s.doc.insert_key(false));
  EXPECT_EQ(s.doc.undo_stack()->count(), steps);
  ASSERT_EQ(msg.count(), 1);
  EXPECT_TRUE(msg.front().front().toString().contains("arm")) << msg.front().front().toString().toStdString();
  EXPECT_TRUE(s.doc.clip().tracks.empty());
}

TEST(Animation, ShiftIKeysEveryControlPointInOneStep) {
  Scene s;
  const int steps = s.doc.undo_stack()->count();
  ASSERT_TRUE(s.doc.insert_key(true));
  EXPECT_EQ(s.doc.undo_stack()->count(), steps + 1);
  EXPECT_EQ(s.doc.clip().tracks.size(), 2u);
  EXPECT_NE(s.doc.clip().find_joint("root"), nullptr);
  EXPECT_NE(s.doc.clip().find_joint("head"), nullptr);
  s.doc.undo_stack()->undo();
  EXPECT_TRUE(s.doc.clip().tracks.empty());
}

TEST(Animation, ScrubbingPosesTheEvaluatedTargetsAndLeavesUntrackedHandles) {
  Scene s;
  const Vec3 a = s.head_rest(), b = s.head_rest() + Vec3(0.4, 0, 0);
  s.key_head(0, a);
  s.key_head(10, b);
  // Make both keys linear.
  s.doc.set_selected_keys({{0, 0.0}, {0, 10.0}});
  ASSERT_TRUE(s.doc.set_selected_keys_interpolation(Interpolation::Linear));
  const Vec3 root_target = s.doc.handle_targets().at(s.root);
  const int steps = s.doc.undo_stack()->count();
  for (int f : {0, 3, 5, 10, 20}) {
    s.doc.set_current_frame(f, /*exact=*/false);  // scrubbing
    const Vec3 expected = *s.head_track()->evaluate(f);
    EXPECT_LT((s.doc.handle_targets().at(s.head) - expected).norm(), 1e-12) << "frame " << f;
    EXPECT_EQ(s.doc.handle_targets().at(s.root), root_target);  // untracked: stays
    EXPECT_LT((s.doc.posed_joints().row(s.head).transpose() - expected).norm(), 1e-9);
  }
  EXPECT_LT((s.doc.handle_targets().at(s.head) - b).norm(), 1e-12);  // after the last key: its value
  s.doc.set_current_frame(5);
  EXPECT_LT((s.doc.handle_targets().at(s.head) - 0.5 * (a + b)).norm(), 1e-12);  // linear: the midpoint
  EXPECT_EQ(s.doc.undo_stack()->count(), steps);                                 // scrubbing pushes nothing
  // The frame is clamped to the clip's range.
  s.doc.set_current_frame(1000);
  EXPECT_EQ(s.doc.current_frame(), 47);
}

TEST(Animation, DeletingSelectedKeysIsOneStepAndUndoBringsThemBack) {
  Scene s;
  s.key_head(0, s.head_rest());
  s.key_head(5, s.head_rest() + Vec3(0.1, 0, 0));
  s.key_head(9, s.head_rest() + Vec3(0.2, 0, 0));
  const AnimationClip before = s.doc.clip();
  s.doc.set_selected_keys({{0, 0.0}, {0, 9.0}});
  const int steps = s.doc.undo_stack()->count();
  EXPECT_EQ(s.doc.delete_selected_keys(), 2);
  EXPECT_EQ(s.doc.undo_stack()->count(), steps + 1);
  EXPECT_EQ(frames_of(s.head_track()), std::vector<double>({5}));
  s.doc.undo_stack()->undo();
  EXPECT_EQ(s.doc.clip(), before);
}

TEST(Animation, AKeyDragIsOneUndoStepRefusesCollisionsAndKeepsKeysSorted) {
  Scene s;
  s.key_head(0, s.head_rest());
  s.key_head(5, s.head_rest() + Vec3(0.1, 0, 0));
  s.key_head(9, s.head_rest() + Vec3(0.2, 0, 0));
  const AnimationClip before = s.doc.clip();
  const int steps = s.doc.undo_stack()->count();

  // Drag the key at 0 right by 1, 2, 3, 4 frames (four moves, one step).
  s.doc.set_selected_keys({{0, 0.0}});
  const int k = s.doc.begin_key_drag();
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(s.doc.move_selected_keys(1, k));
  // A fifth frame lands on the key at 5: refused, nothing changes.
  QSignalSpy msg(&s.doc, &Document::message);
  EXPECT_FALSE(s.doc.move_selected_keys(1, k));
  EXPECT_EQ(msg.count(), 1);
  s.doc.end_key_drag();
  EXPECT_EQ(s.doc.undo_stack()->count(), steps + 1);
  EXPECT_EQ(frames_of(s.head_track()), std::vector<double>({4, 5, 9}));
  EXPECT_EQ(s.doc.selected_keys(), KeySelection({{0, 4.0}}));  // the selection follows

  // Past another key (a jump, not a landing): allowed, and the keys are sorted again.
  ASSERT_TRUE(s.doc.move_selected_keys(3));
  EXPECT_EQ(frames_of(s.head_track()), std::vector<double>({5, 7, 9}));
  EXPECT_EQ(s.head_track()->keys[1].position, before.tracks[0].keys[0].position);
  EXPECT_EQ(s.doc.undo_stack()->count(), steps + 2);

  s.doc.undo_stack()->undo();
  s.doc.undo_stack()->undo();
  EXPECT_EQ(s.doc.clip(), before);
}

TEST(Animation, CopiedKeysPasteAtTheCurrentFrameInOneStep) {
  Scene s;
  s.key_head(2, s.head_rest() + Vec3(0.1, 0, 0));
  s.key_head(6, s.head_rest() + Vec3(0.3, 0, 0));
  s.doc.set_selected_keys({{0, 2.0}, {0, 6.0}});
  EXPECT_EQ(s.doc.copy_selected_keys(), 2);
  const AnimationClip before = s.doc.clip();
  s.doc.set_current_frame(20);
  const int steps = s.doc.undo_stack()->count();
  ASSERT_TRUE(s.doc.paste_keys());
  EXPECT_EQ(s.doc.undo_stack()->count(), steps + 1);
  EXPECT_EQ(frames_of(s.head_track()), std::vector<double>({2, 6, 20, 24}));
  EXPECT_EQ(s.head_track()->keys[2].position, s.head_track()->keys[0].position);
  EXPECT_EQ(s.head_track()->keys[3].position, s.head_track()->keys[1].position);
  EXPECT_EQ(s.doc.selected_keys(), KeySelection({{0, 20.0}, {0, 24.0}}));
  s.doc.undo_stack()->undo();
  EXPECT_EQ(s.doc.clip(), before);
}

TEST(Animation, InterpolationOfSelectedKeysIsOneStep) {
  Scene s;
  const Vec3 a = s.head_rest(), b = s.head_rest() + Vec3(0.4, 0, 0);
  s.key_head(0, a);
  s.key_head(10, b);
  const AnimationClip before = s.doc.clip();
  EXPECT_EQ(before.tracks[0].keys[0].interpolation, Interpolation::Smooth);  // the default
  s.doc.set_selected_keys({{0, 0.0}, {0, 10.0}});
  const int steps = s.doc.undo_stack()->count();
  ASSERT_TRUE(s.doc.set_selected_keys_interpolation(Interpolation::Constant));
  EXPECT_EQ(s.doc.undo_stack()->count(), steps + 1);
  s.doc.set_current_frame(9);
  EXPECT_LT((s.doc.handle_targets().at(s.head) - a).norm(), 1e-12);  // constant: a step at the next key
  s.doc.undo_stack()->undo();
  EXPECT_EQ(s.doc.clip(), before);
  // Undo re-poses the current frame: smooth again, between a and b.
  EXPECT_GT((s.doc.handle_targets().at(s.head) - a).norm(), 1e-6);
}

TEST(Animation, TimingEditsAreUndoableAndInvalidOnesRefused) {
  Scene s;
  s.doc.set_current_frame(40);
  ASSERT_TRUE(s.doc.set_clip_timing(30, 0, 23));
  EXPECT_EQ(s.doc.clip().fps, 30);
  EXPECT_EQ(s.doc.clip().last_frame, 23);
  EXPECT_EQ(s.doc.current_frame(), 23);  // clamped into the new range
  QSignalSpy msg(&s.doc, &Document::message);
  EXPECT_FALSE(s.doc.set_clip_timing(30, 10, 5));
  EXPECT_FALSE(s.doc.set_clip_timing(0, 0, 5));
  EXPECT_EQ(msg.count(), 2);
  s.doc.undo_stack()->undo();
  EXPECT_EQ(s.doc.clip(), default_clip());
}

TEST(Animation, TheClipIsSavedInTheProjectAndReadBack) {
  zoo::test::TempDir dir;
  const std::string mesh = dir.file("pillar.off");
  write_mesh(mesh, test::pillar_mesh());
  Document doc;
  doc.open_mesh_file(QString::fromStdString(mesh));
  doc.set_skeleton(test::pillar_skeleton());
  const int head = doc.skeleton().find("head");
  doc.add_handle(head);
  doc.set_selected_joint(head);
  ASSERT_TRUE(doc.set_clip_timing(12, 0, 20));
  doc.set_current_frame(3);
  ASSERT_TRUE(doc.insert_key(false));
  doc.set_current_frame(15);
  const int k = doc.begin_drag();
  doc.drag_handle(k, head, doc.skeleton().joint(head).position + Vec3(0.2, 0.1, 0));
  doc.end_drag();
  ASSERT_TRUE(doc.insert_key(false));
  doc.set_selected_keys({{0, 15.0}});
  ASSERT_TRUE(doc.set_selected_keys_interpolation(Interpolation::Linear));
  const AnimationClip clip = doc.clip();
  ASSERT_EQ(clip.tracks.size(), 1u);
  ASSERT_EQ(clip.tracks[0].keys.size(), 2u);

  const QString path = QString::fromStdString(dir.file("anim.zoo"));
  doc.save_project_file(path);
  EXPECT_FALSE(doc.is_modified());
  // The core reads the same clip from the file (what the CLI and the exporters use).
  const std::optional<AnimationClip> core_clip = load_project(path.toStdString()).animation;
  ASSERT_TRUE(core_clip.has_value());
  EXPECT_EQ(*core_clip, clip);

  Document again;
  again.open_project_file(path);
  EXPECT_EQ(again.clip(), clip);
  EXPECT_EQ(again.current_frame(), 0);
  EXPECT_FALSE(again.is_modified());
  again.set_current_frame(15);
  EXPECT_LT((again.handle_targets().at(head) - clip.tracks[0].keys[1].position).norm(), 1e-12);
}

TEST(Timeline, PlaybackAdvancesFramesAndWrapsWithLoop) {
  Scene s;
  ASSERT_TRUE(s.doc.set_clip_timing(60, 0, 5));  // a short clip: 6 frames, 0.1 s
  TimelinePanel panel(&s.doc);
  panel.resize(800, 200);
  std::vector<int> seen;
  QObject::connect(&s.doc, &Document::currentFrameChanged, &panel, [&](int f) { seen.push_back(f); });
  panel.set_loop(true);
  panel.play();
  EXPECT_TRUE(panel.is_playing());
  // Wait (events processed) until the frame has wrapped from the end to the start at least once.
  auto wrapped = [&] {
    for (size_t i = 1; i < seen.size(); ++i)
      if (seen[i] < seen[i - 1]) return true;
    return false;
  };
  for (int i = 0; i < 400 && !wrapped(); ++i) QTest::qWait(10);
  EXPECT_TRUE(wrapped()) << "frames seen: " << seen.size();
  EXPECT_GT(panel.frames_shown(), 1);
  for (int f : seen) {
    EXPECT_GE(f, 0);
    EXPECT_LE(f, 5);
  }
  std::printf("playback: %d frames shown, %d dropped\n", panel.frames_shown(), panel.dropped_frames());
  panel.pause();
  EXPECT_FALSE(panel.is_playing());

  // Without loop it stops at the last frame.
  panel.set_loop(false);
  s.doc.set_current_frame(0);
  panel.play();
  for (int i = 0; i < 400 && panel.is_playing(); ++i) QTest::qWait(10);
  EXPECT_FALSE(panel.is_playing());
  EXPECT_EQ(s.doc.current_frame(), 5);
}

TEST(Timeline, ClickingADiamondSelectsItAndDraggingMovesItAsOneStep) {
  Scene s;
  s.key_head(10, s.head_rest() + Vec3(0.1, 0, 0));
  s.key_head(20, s.head_rest() + Vec3(0.2, 0, 0));
  s.doc.set_selected_keys({});
  TimelinePanel panel(&s.doc);
  panel.resize(900, 220);
  panel.show();
  TimelineView* view = panel.view();
  ASSERT_EQ(view->row_of_track(0), 1);  // rows: root (no track), head
  const QPoint at10 = view->key_position(0, 10), at20 = view->key_position(0, 20);
  ASSERT_GT(at20.x(), at10.x() + 10);

  QTest::mouseClick(view, Qt::LeftButton, {}, at10);
  EXPECT_EQ(s.doc.selected_keys(), KeySelection({{0, 10.0}}));
  QTest::mouseClick(view, Qt::LeftButton, Qt::ShiftModifier, at20);
  EXPECT_EQ(s.doc.selected_keys(), KeySelection({{0, 10.0}, {0, 20.0}}));
  QTest::mouseClick(view, Qt::LeftButton, {}, at20);  // a plain click on a selected key keeps the selection
  QTest::mouseClick(view, Qt::LeftButton, {}, QPoint(at10.x() + 30, 4 + TimelineView::kRulerHeight + 2 * 20));
  EXPECT_TRUE(s.doc.selected_keys().empty());  // a click in empty space clears

  // Drag the key at 10 three frames to the right: several mouse moves, one undo step.
  const int steps = s.doc.undo_stack()->count();
  const double px = view->frame_to_x(11) - view->frame_to_x(10);
  QTest::mousePress(view, Qt::LeftButton, {}, at10);
  for (int i = 1; i <= 6; ++i)
    QTest::mouseMove(view, QPoint(at10.x() + static_cast<int>(std::lround(i * px / 2)), at10.y()));
  QTest::mouseRelease(view, Qt::LeftButton, {}, QPoint(at10.x() + static_cast<int>(std::lround(3 * px)), at10.y()));
  EXPECT_EQ(frames_of(s.head_track()), std::vector<double>({13, 20}));
  EXPECT_EQ(s.doc.undo_stack()->count(), steps + 1);
  s.doc.undo_stack()->undo();
  EXPECT_EQ(frames_of(s.head_track()), std::vector<double>({10, 20}));

  // Rubber band over both keys, then Delete with the dope sheet focused.
  QTest::mousePress(view, Qt::LeftButton, {}, QPoint(at10.x() - 15, TimelineView::kRulerHeight + 2));
  QTest::mouseMove(view, QPoint(at20.x() + 15, at20.y() + 8));
  QTest::mouseRelease(view, Qt::LeftButton, {}, QPoint(at20.x() + 15, at20.y() + 8));
  EXPECT_EQ(s.doc.selected_keys(), KeySelection({{0, 10.0}, {0, 20.0}}));
  view->setFocus();
  QTest::keyClick(view, Qt::Key_Delete);
  EXPECT_TRUE(frames_of(s.head_track()).empty());

  // Scrubbing in the ruler moves the current frame.
  QTest::mousePress(view, Qt::LeftButton, {}, QPoint(static_cast<int>(view->frame_to_x(30)), 5));
  QTest::mouseRelease(view, Qt::LeftButton, {}, QPoint(static_cast<int>(view->frame_to_x(30)), 5));
  EXPECT_EQ(s.doc.current_frame(), 30);
}

TEST(Timeline, KeysOutsideTheClipsRangeShowAsAnArrowAtThatEndOfTheRow) {
  Scene s;
  s.key_head(2, s.head_rest() + Vec3(0.1, 0, 0));
  s.key_head(30, s.head_rest() + Vec3(0.2, 0, 0));
  s.key_head(40, s.head_rest() + Vec3(0.3, 0, 0));
  ASSERT_TRUE(s.doc.set_clip_timing(24, 5, 25));  // keys 2 before, 30 and 40 after
  TimelinePanel panel(&s.doc);
  panel.resize(900, 220);
  panel.show();
  TimelineView* view = panel.view();
  const int row = view->row_of_track(0);
  ASSERT_GE(row, 0);
  const TimelineView::OutOfRange out = view->keys_outside_range(0);
  EXPECT_EQ(out.before, 1);
  EXPECT_EQ(out.after, 2);
  EXPECT_EQ(view->outside_marker_tooltip(view->outside_marker_position(row, true)),
            QStringLiteral("2 key(s) after frame 25, outside the clip's range"));
  EXPECT_EQ(view->outside_marker_tooltip(view->outside_marker_position(row, false)),
            QStringLiteral("1 key(s) before frame 5, outside the clip's range"));
  EXPECT_TRUE(view->outside_marker_tooltip(view->outside_marker_position(0, true)).isEmpty());  // root: no track
  const QImage with_arrows = view->grab().toImage();
  // Back in range (the clip grows): no arrows, and those spots are plain row again.
  ASSERT_TRUE(s.doc.set_clip_timing(24, 0, 48));
  EXPECT_EQ(view->keys_outside_range(0).before + view->keys_outside_range(0).after, 0);
  EXPECT_TRUE(view->outside_marker_tooltip(view->outside_marker_position(row, true)).isEmpty());
  const QImage without = view->grab().toImage();
  for (const bool after : {false, true}) {
    const QPoint m = view->outside_marker_position(row, after);
    EXPECT_NE(with_arrows.pixelColor(m), without.pixelColor(m)) << (after ? "after" : "before");
  }
}

TEST(Timeline, TheRightClickMenuSetsTheInterpolationOfTheKeyUnderTheMouse) {
  Scene s;
  s.key_head(10, s.head_rest() + Vec3(0.1, 0, 0));
  s.doc.set_selected_keys({});
  TimelinePanel panel(&s.doc);
  panel.resize(900, 220);
  panel.show();
  TimelineView* view = panel.view();
  const QPoint at10 = view->key_position(0, 10);
  QStringList entries;
  QTimer::singleShot(50, [&] {  // the menu is modal: pick "Constant" from inside its event loop
    auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
    if (!menu) return;
    for (QAction* a : menu->actions()) {
      entries << a->text();
      if (a->text().contains("Constant")) a->trigger();
    }
    menu->close();
  });
  QContextMenuEvent ev(QContextMenuEvent::Mouse, at10, view->mapToGlobal(at10));
  QApplication::sendEvent(view, &ev);
  ASSERT_FALSE(entries.isEmpty()) << "no context menu";
  EXPECT_EQ(s.doc.selected_keys(), KeySelection({{0, 10.0}}));  // the key under the mouse got selected
  EXPECT_EQ(s.head_track()->keys[0].interpolation, Interpolation::Constant);
}

TEST(Timeline, PanelControlsEditTheClipAndTheShortcutsExist) {
  Scene s;
  TimelinePanel panel(&s.doc);
  auto* fps = panel.findChild<QDoubleSpinBox*>("timelineFps");
  auto* last = panel.findChild<QSpinBox*>("timelineLast");
  ASSERT_NE(fps, nullptr);
  ASSERT_NE(last, nullptr);
  EXPECT_EQ(fps->value(), 24);
  const int steps = s.doc.undo_stack()->count();
  last->setValue(30);
  EXPECT_EQ(s.doc.clip().last_frame, 30);
  EXPECT_EQ(s.doc.undo_stack()->count(), steps + 1);
  s.doc.undo_stack()->undo();
  EXPECT_EQ(last->value(), 47);  // the box follows the document
  // Arrow steps of one box are one undo step until it finishes editing; then the next steps are another.
  last->stepBy(1), last->stepBy(1), last->stepBy(1);
  EXPECT_EQ(s.doc.clip().last_frame, 50);
  EXPECT_EQ(s.doc.undo_stack()->count(), steps + 1);
  Q_EMIT last->editingFinished();
  last->stepBy(-5);
  EXPECT_EQ(s.doc.clip().last_frame, 45);
  EXPECT_EQ(s.doc.undo_stack()->count(), steps + 2);
  fps->stepBy(1);  // another box: its own step
  EXPECT_EQ(s.doc.clip().fps, 25);
  EXPECT_EQ(s.doc.undo_stack()->count(), steps + 3);
  s.doc.undo_stack()->undo();
  s.doc.undo_stack()->undo();
  EXPECT_EQ(s.doc.clip().last_frame, 50);
  s.doc.undo_stack()->undo();
  EXPECT_EQ(s.doc.clip().last_frame, 47);
  EXPECT_EQ(last->value(), 47);
  for (const char* name :
       {"actionPlayPause", "actionInsertKey", "actionInsertKeyAll", "actionPreviousKey", "actionNextKey"})
    EXPECT_NE(panel.findChild<QAction*>(name), nullptr) << name;
  EXPECT_EQ(panel.findChild<QAction*>("actionInsertKey")->shortcut(), QKeySequence(Qt::Key_I));
  // I through the action keys the selected head; '.' and ',' jump between keys.
  s.doc.set_current_frame(4);
  panel.findChild<QAction*>("actionInsertKey")->trigger();
  s.doc.set_current_frame(12);
  panel.findChild<QAction*>("actionInsertKey")->trigger();
  s.doc.set_current_frame(0);
  panel.findChild<QAction*>("actionNextKey")->trigger();
  EXPECT_EQ(s.doc.current_frame(), 4);
  panel.findChild<QAction*>("actionNextKey")->trigger();
  EXPECT_EQ(s.doc.current_frame(), 12);
  panel.findChild<QAction*>("actionPreviousKey")->trigger();
  EXPECT_EQ(s.doc.current_frame(), 4);
}

TEST(Timeline, TheMainWindowDocksTheTimelineAndItsKeysDoNotClash) {
  MainWindow w;
  auto* dock = w.findChild<QDockWidget*>("TimelineDock");
  ASSERT_NE(dock, nullptr);
  EXPECT_EQ(w.dockWidgetArea(dock), Qt::BottomDockWidgetArea);
  EXPECT_EQ(dock->widget(), w.timeline());
  auto* menu = w.findChild<QMenu*>("menuAnimation");  // Edit ▸ Animation: the keys work with the dock hidden
  ASSERT_NE(menu, nullptr);
  // play, the two key actions, previous / next key, auto-key; then Generate Gait after a separator
  EXPECT_EQ(menu->actions().size(), 8);
  EXPECT_EQ(menu->actions().back()->objectName(), "actionGenerateGait");
  EXPECT_TRUE(w.actions().contains(w.timeline()->findChild<QAction*>("actionPlayPause")));
  // No two window-wide actions share a shortcut.
  std::map<QString, QString> seen;
  for (QAction* a : w.findChildren<QAction*>()) {
    std::set<QString> own;  // an action may list one sequence twice (QKeySequence::Redo contains Ctrl+Y)
    for (const QKeySequence& k : a->shortcuts()) {
      if (k.isEmpty() || a->objectName().isEmpty() || !own.insert(k.toString()).second) continue;
      auto [it, fresh] = seen.emplace(k.toString(), a->objectName());
      EXPECT_TRUE(fresh) << k.toString().toStdString() << ": " << it->second.toStdString() << " and "
                         << a->objectName().toStdString();
    }
  }
  // The timeline's keys are among them (Space, I, Shift+I, ',', '.').
  for (const char* k : {"Space", "I", "Shift+I", ",", "."}) EXPECT_TRUE(seen.count(QString::fromLatin1(k))) << k;
}

TEST(Animation, AFrameAtRestIsThePoseBakeGivesOnTheSameRig) {
  zoo::test::TempDir dir;
  const std::string mesh = dir.file("pillar.off");
  write_mesh(mesh, test::pillar_mesh());
  Document doc;
  doc.open_mesh_file(QString::fromStdString(mesh));
  doc.rig_controller().set_synchronous_builds(true);
  doc.set_skeleton(test::pillar_skeleton());
  auto* controller = &doc.rig_controller();
  ASSERT_TRUE(controller->has_rig());
  const int root = doc.skeleton().find("root"), head = doc.skeleton().find("head"), arm = doc.skeleton().find("arm");
  doc.add_handle(root);
  doc.add_handle(head);
  doc.add_handle(arm);
  // The arm is held off its rest position and never keyed (an untracked handle keeps its target).
  {
    const int k = doc.begin_drag();
    doc.drag_handle(k, arm, doc.skeleton().joint(arm).position + Vec3(0.15, 0, 0.05));
    doc.end_drag();
  }
  doc.set_selected_joint(head);
  const Vec3 head_rest = doc.skeleton().joint(head).position;
  for (auto [f, d] :
       {std::pair{0, Vec3(0, 0, 0)}, std::pair{6, Vec3(0.5, 0, -0.2)}, std::pair{12, Vec3(-0.3, 0.2, 0)}}) {
    doc.set_current_frame(f);
    const int k = doc.begin_drag();
    doc.drag_handle(k, head, head_rest + d);
    doc.end_drag();
    ASSERT_TRUE(doc.insert_key(false));
  }
  // Scrub to frame 9 (interactive), then come to rest there.
  for (int f = 0; f <= 9; ++f) doc.set_current_frame(f, /*exact=*/false);
  const Points scrubbed = doc.posed_vertices();
  doc.pose_current_frame_exactly();
  const Points rested = doc.posed_vertices();

  // What the CLI does: the saved project's rig (its cached weights), bake() of that frame.
  Project p = doc.to_project(controller->rig());
  Rig rig = rig_from_project(p);
  const std::optional<AnimationClip> clip = p.animation;
  ASSERT_TRUE(clip.has_value());
  BakeOptions bo;
  bo.keep_surfaces = true;
  const BakedClip baked = bake(rig, *clip, 9, 9, bo);
  ASSERT_EQ(baked.surfaces.size(), 1u);
  const double d = (rested - baked.surfaces[0]).cwiseAbs().maxCoeff();
  std::printf("rested frame vs bake: max |d| = %.3g; scrubbed vs bake: %.3g\n", d,
              (scrubbed - baked.surfaces[0]).cwiseAbs().maxCoeff());
  EXPECT_LE(d, 1e-12);
  EXPECT_LT((rested - doc.mesh().V).cwiseAbs().maxCoeff(), 1e3);   // finite and sane
  EXPECT_GT((rested - doc.mesh().V).cwiseAbs().maxCoeff(), 1e-3);  // it did move
  // Without a rig (none built yet) the clip frame poses the evaluated targets.
  RigController follow;
  follow.reset(doc.mesh(), &doc.skeleton());
  ASSERT_FALSE(follow.has_rig());
  Points J = doc.skeleton().positions(), S = doc.mesh().V;
  follow.solve_clip_frame(doc.clip(), 9, doc.handle_targets(), doc.handle_targets(), J, S);
  EXPECT_LT((J.row(head).transpose() - *doc.clip().find_joint("head")->evaluate(9)).norm(), 1e-12);
}

TEST(Animation, BearWalkAtRestInTheEditorIsTheFrameTheCliBakes) {
  // bear_walk.zoo has no control points: its six tracked joints are posed by the clip alone (bake() adds
  // them to the handles in track order), in the editor as in `zooworld-cli pose --frame`.
  ZOO_REQUIRE_ZOO_MESH("bear");
  const QString path = QStringLiteral(ZOO_SOURCE_DIR "/examples/zoo/bear_walk.zoo");
  Document doc;
  doc.open_project_file(path);
  ASSERT_TRUE(doc.base_project().has_value());
  ASSERT_EQ(doc.clip().tracks.size(), 6u);
  EXPECT_TRUE(doc.handle_targets().empty());
  ASSERT_TRUE(doc.rig_controller().install(std::make_shared<Rig>(rig_from_project(*doc.base_project()))));
  TimelinePanel panel(&doc);
  panel.resize(900, 260);
  EXPECT_EQ(static_cast<int>(panel.view()->rows().size()), 6);              // one row per tracked joint
  for (int f = 0; f <= 14; ++f) doc.set_current_frame(f, /*exact=*/false);  // scrub ...
  doc.pose_current_frame_exactly();                                         // ... and let go at 14
  Rig rig = rig_from_project(*doc.base_project());
  BakeOptions bo;
  bo.keep_surfaces = true;
  const BakedClip baked = bake(rig, doc.clip(), 14, 14, bo);
  const double d = (doc.posed_vertices() - baked.surfaces.at(0)).cwiseAbs().maxCoeff();
  std::printf("bear_walk frame 14: editor vs bake max |d| = %.3g\n", d);
  EXPECT_LE(d, 1e-12);
  // A tracked joint that is not a control point follows the clip while scrubbing too.
  const int foot = doc.skeleton().find("foot.L");
  doc.set_current_frame(6, /*exact=*/false);
  EXPECT_LT((doc.posed_joints().row(foot).transpose() - *doc.clip().find_joint("foot.L")->evaluate(6)).norm(), 1e-6);
}

}  // namespace
}  // namespace zoo::ui
