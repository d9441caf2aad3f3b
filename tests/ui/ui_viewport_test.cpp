// The viewport in a real window (X display or Xvfb; OpenGL 3.3 core): the picture shows the mesh, a click
// on a projected joint selects it, the original's keys do what Table 1 says, a mouse drag moves the handle
// (and, with the rig, the surface) as ONE undo step, and undo restores it. Also the
// `zooworld --screenshot` command end to end, and what one live frame costs on a ~50k-vertex surface.
#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QImage>
#include <QLabel>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTest>
#include <QToolButton>
#include <QUndoStack>
#include <cstdio>

#include "ui_test_support.h"
#include "zoo/mesh_io.h"
#include "zoo/mesh_raycast.h"
#include "zoo/pseudo_mesh.h"
#include "zoo/skeleton_io.h"
#include "zoo/symmetry.h"
#include "zoo/ui/background_job.h"
#include "zoo/ui/document.h"
#include "zoo/ui/joint_tree.h"
#include "zoo/ui/key_bindings.h"
#include "zoo/ui/main_window.h"
#include "zoo/ui/rig_builder.h"
#include "zoo/ui/rig_controller.h"
#include "zoo/ui/skeleton_controller.h"
#include "zoo/ui/viewport.h"
#include "zoo/ui/viewport_tools.h"

namespace zoo::ui {
namespace {

using test::coverage;

constexpr double kPi = 3.14159265358979323846;

// Mouse events sent straight to the widget (deterministic under any window manager).
void send_mouse(QWidget* w, QEvent::Type type, QPointF pos, Qt::MouseButton button, Qt::MouseButtons buttons,
                Qt::KeyboardModifiers mods = Qt::NoModifier) {
  QMouseEvent e(type, pos, w->mapToGlobal(pos), button, buttons, mods);
  QApplication::sendEvent(w, &e);
}

void drag(QWidget* w, QPointF from, QPointF to, int steps = 12) {
  send_mouse(w, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
  for (int i = 1; i <= steps; ++i) {
    send_mouse(w, QEvent::MouseMove, from + (to - from) * (double(i) / steps), Qt::NoButton, Qt::LeftButton);
    QApplication::processEvents();
  }
  send_mouse(w, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
}

class ViewportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window_ = std::make_unique<MainWindow>();
    test::scripted(*window_).on_error = ([this](const QString&, const QString& m) { errors_ << m; });
    test::scripted(*window_).on_unsaved = ([](const QString&) { return UnsavedAnswer::Discard; });
    window_->resize(1100, 760);
    QSignalSpy rig_ready(window_->rig_builder(), &RigBuilder::finished);
    test::load_pillar(*doc());
    // The skeleton starts the background rig build; the tests pose with the real rig.
    if (window_->rig_builder()->running()) {
      ASSERT_TRUE(rig_ready.wait(60000));
    }
    ASSERT_TRUE(window_->has_rig());
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    view()->frame_all(true);
    view()->activateWindow();
    view()->setFocus();
    QApplication::processEvents();
    render();
    ASSERT_TRUE(view()->gl_ready()) << view()->gl_info().toStdString();
  }
  void TearDown() override { EXPECT_TRUE(errors_.isEmpty()) << errors_.join("\n").toStdString(); }

  Document* doc() { return window_->document(); }
  Viewport* view() { return window_->viewport(); }
  QImage render() { return view()->grabFramebuffer(); }
  QPointF joint_px(int j) {
    auto p = view()->joint_screen_position(j);
    EXPECT_TRUE(p.has_value());
    return p.value_or(QPointF());
  }
  void key(int k) {
    QTest::keyClick(view(), static_cast<Qt::Key>(k));
    QApplication::processEvents();
  }

  std::unique_ptr<MainWindow> window_;
  QStringList errors_;
};

TEST_F(ViewportTest, TheScreenshotShowsTheMesh) {
  std::printf("[ viewport ] %s\n", qPrintable(view()->gl_info()));
  const QImage with = render();
  ASSERT_FALSE(with.isNull());
  DisplaySettings d = doc()->display();
  d.show_surface = d.show_skeleton = d.show_grid = false;
  doc()->set_display(d);
  const QImage empty = render();
  const double c = coverage(with, empty);
  std::printf("[ viewport ] pillar covers %.1f%% of the view\n", 100 * c);
  EXPECT_GT(c, 0.04);
  EXPECT_LT(c, 0.9);
  // The pixel where the middle of the pillar projects is lit clay: bright and nearly grey.
  const auto mid = view()->joint_screen_position(1);
  ASSERT_TRUE(mid);
  const double s = with.width() / double(view()->width());
  const QRgb px = with.pixel(int(mid->x() * s) + 6, int(mid->y() * s));
  EXPECT_GT(qGray(px), 90) << qRed(px) << " " << qGreen(px) << " " << qBlue(px);
  EXPECT_LT(std::abs(qRed(px) - qBlue(px)), 60);
}

TEST_F(ViewportTest, ClickingAProjectedJointSelectsItAndTheTreeFollows) {
  for (int j : {3, 0, 4}) {
    const QPointF p = joint_px(j) + QPointF(2, -2);
    QTest::mouseClick(view(), Qt::LeftButton, Qt::NoModifier, p.toPoint());
    EXPECT_EQ(doc()->selected_joint(), j);
    EXPECT_EQ(window_->joint_panel()->current_joint(), j);
  }
  QTest::mouseClick(view(), Qt::LeftButton, Qt::NoModifier, QPoint(5, 5));  // empty space
  EXPECT_EQ(doc()->selected_joint(), -1);
  EXPECT_EQ(window_->joint_panel()->current_joint(), -1);
}

TEST_F(ViewportTest, TheOriginalsKeysToggleWhatTheyShould) {
  key(Qt::Key_B);
  EXPECT_FALSE(doc()->display().show_surface);
  key(Qt::Key_B);
  EXPECT_TRUE(doc()->display().show_surface);
  key(Qt::Key_T);
  EXPECT_TRUE(doc()->display().transparent);
  const QImage transparent = render();
  key(Qt::Key_T);
  EXPECT_FALSE(doc()->display().transparent);
  EXPECT_NE(transparent, render());

  doc()->set_selected_joint(3);
  key(Qt::Key_C);
  EXPECT_TRUE(doc()->is_handle(3));
  EXPECT_EQ(doc()->undo_stack()->count(), 1);
  key(Qt::Key_R);
  EXPECT_FALSE(doc()->is_handle(3));
  EXPECT_EQ(doc()->undo_stack()->count(), 2);
  doc()->undo_stack()->undo();
  EXPECT_TRUE(doc()->is_handle(3));

  key(Qt::Key_M);
  EXPECT_EQ(doc()->mouse_mode(), MouseMode::Point);
  key(Qt::Key_M);
  EXPECT_EQ(doc()->mouse_mode(), MouseMode::Camera);
  key(Qt::Key_X);
  EXPECT_EQ(doc()->axis(), Axis::X);
  key(Qt::Key_Z);
  EXPECT_EQ(doc()->axis(), Axis::Z);
  key(Qt::Key_Z);
  EXPECT_EQ(doc()->axis(), Axis::None);
  key(Qt::Key_Y);
  EXPECT_EQ(doc()->axis(), Axis::Y);
  key(Qt::Key_Y);
  EXPECT_EQ(doc()->axis(), Axis::None);
}

// The key table's promise (key_bindings.h): every key it declares, pressed in the viewport, triggers its
// action. What each action does is tested elsewhere (dialogs would block here): its handlers are cut off.
TEST_F(ViewportTest, EveryKeyOfTheTableTriggersItsAction) {
  doc()->set_selected_joint(3);
  int keys = 0;
  for (const ActionSpec& spec : action_table()) {
    QAction* a = window_->action(QLatin1String(spec.id));
    ASSERT_NE(a, nullptr) << spec.id;
    EXPECT_EQ(a->shortcuts(), QList<QKeySequence>(spec.keys.begin(), spec.keys.end())) << spec.id;
    QObject::disconnect(a, &QAction::triggered, nullptr, nullptr);
    a->setEnabled(true);
    for (const QKeySequence& k : spec.keys) {
      QSignalSpy spy(a, &QAction::triggered);
      QTest::keySequence(view(), k);
      QApplication::processEvents();
      EXPECT_EQ(spy.count(), 1) << spec.id << " " << k.toString().toStdString();
      ++keys;
    }
  }
  EXPECT_GE(keys, 30);
}

// Without a main window (no menu shortcuts) the viewport handles the keys itself.
TEST(StandaloneViewport, HandlesTheKeysItself) {
  Document d;
  test::load_pillar(d);
  Viewport v(&d);
  v.resize(400, 300);
  v.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&v));
  QTest::keyClick(&v, Qt::Key_B);
  EXPECT_FALSE(d.display().show_surface);
  d.set_selected_joint(2);
  QTest::keyClick(&v, Qt::Key_C);
  EXPECT_TRUE(d.is_handle(2));
  QTest::keyClick(&v, Qt::Key_M);
  EXPECT_EQ(d.mouse_mode(), MouseMode::Point);
  QTest::keyClick(&v, Qt::Key_X);
  EXPECT_EQ(d.axis(), Axis::X);
}

TEST_F(ViewportTest, ADragMovesTheHandleAsOneUndoStepAndUndoRestoresIt) {
  doc()->set_selected_joint(3);
  key(Qt::Key_C);
  key(Qt::Key_M);
  ASSERT_EQ(doc()->mouse_mode(), MouseMode::Point);
  const int steps = doc()->undo_stack()->count();
  const Vec3 rest = doc()->posed_joints().row(3).transpose();
  const QPointF from = joint_px(3);
  drag(view(), from, from + QPointF(80, 30));
  EXPECT_FALSE(view()->dragging_point());
  const Vec3 moved = doc()->posed_joints().row(3).transpose();
  EXPECT_GT((moved - rest).norm(), 0.1);
  EXPECT_EQ(doc()->undo_stack()->count(), steps + 1);
  // The joint follows the cursor on screen (free drag in the view plane).
  EXPECT_LT(QLineF(joint_px(3), from + QPointF(80, 30)).length(), 1.5);
  EXPECT_NEAR((moved - rest).dot(view()->camera().forward()), 0.0, 1e-9);
  // One control point: the rig moves the whole skeleton rigidly with it (ARAP with a single constraint).
  EXPECT_LT(
      (doc()->posed_joints().row(2) - test::pillar_skeleton().positions().row(2) - (moved - rest).transpose()).norm(),
      1e-3 * (moved - rest).norm());
  // The status bar showed the solve time and the frame rate of the drag.
  const QString stats = window_->findChild<QLabel*>("statsLabel")->text();
  EXPECT_TRUE(stats.contains("solve") && stats.contains("fps")) << stats.toStdString();

  doc()->undo_stack()->undo();
  EXPECT_TRUE(doc()->posed_joints().row(3).transpose().isApprox(rest));
  doc()->undo_stack()->redo();
  EXPECT_TRUE(doc()->posed_joints().row(3).transpose().isApprox(moved));
}

// Rotate mode (Shift+R): a drag along the view ring of the gizmo turns the chest's subtree about the view axis
// by the angle swept on screen, as one undo step; the picture shows the gizmo.
TEST_F(ViewportTest, TheRotateGizmoTurnsTheSelectedJointAboutTheDraggedRing) {
  const int root = 0, chest = 2, head = 3;
  doc()->set_selected_joint(root);
  key(Qt::Key_C);  // pin the root
  doc()->set_selected_joint(chest);
  QTest::keyClick(view(), Qt::Key_R, Qt::ShiftModifier);
  QApplication::processEvents();
  ASSERT_EQ(doc()->mouse_mode(), MouseMode::Rotate);
  const auto gizmo = view()->tools().find<RotateTool>()->gizmo();
  ASSERT_TRUE(gizmo.has_value());
  const QImage before = render();
  // The view ring: drag a quarter of the way round it, counter-clockwise on the screen.
  Eigen::Vector2d c, a;
  ASSERT_TRUE(view()->camera().project(gizmo->centre, view()->width(), view()->height(), &c));
  const double r = 1.2 * RotateGizmo::kRadiusPx;
  const QPointF from(c.x() + r, c.y()), to(c.x(), c.y() - r);
  ASSERT_EQ(gizmo->ring_at(view()->camera(), view()->width(), view()->height(), from), Axis::None);
  const int steps = doc()->undo_stack()->count();
  const Vec3 head0 = doc()->posed_joints().row(head).transpose(), chest0 = doc()->posed_joints().row(chest).transpose();
  send_mouse(view(), QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
  for (int i = 1; i <= 12; ++i) {
    const double t = (kPi / 2) * i / 12;
    send_mouse(view(), QEvent::MouseMove, QPointF(c.x() + r * std::cos(t), c.y() - r * std::sin(t)), Qt::NoButton,
               Qt::LeftButton);
    QApplication::processEvents();
  }
  const QImage during = render();
  send_mouse(view(), QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
  QApplication::processEvents();
  EXPECT_EQ(doc()->undo_stack()->count(), steps + 1);
  ASSERT_TRUE(doc()->has_rotation(chest));
  const Eigen::AngleAxisd aa(doc()->rotations().at(chest));
  EXPECT_NEAR(aa.angle(), kPi / 2, 2 * kPi / 180);
  // Counter-clockwise on the screen = right-handed about the axis that points at the viewer.
  EXPECT_GT(aa.axis().dot(-view()->camera().forward()), 0.99);
  // On screen, the head went a quarter turn counter-clockwise round the chest.
  Eigen::Vector2d h0, h1, cc;
  view()->camera().project(head0, view()->width(), view()->height(), &h0);
  view()->camera().project(chest0, view()->width(), view()->height(), &cc);
  h1 = Eigen::Vector2d(joint_px(head).x(), joint_px(head).y());
  const Eigen::Vector2d u = h0 - cc, w = h1 - cc;
  EXPECT_NEAR(std::atan2(u.x() * w.y() - u.y() * w.x(), u.dot(w)), -kPi / 2, 0.1);
  // The gizmo is drawn (the rings change the picture around the joint).
  EXPECT_GT(coverage(during, before), 0.001);
  during.save(QDir::temp().filePath(QStringLiteral("zooworld_rotate_gizmo.png")));
  doc()->undo_stack()->undo();
  EXPECT_FALSE(doc()->has_rotation(chest));
}

// Numeric entry like Blender's R X 90: Shift+R, X, 4 5, Enter turns the chest by 45° about X.
TEST_F(ViewportTest, TypingAnAngleInRotateModeTurnsAboutTheAxisKey) {
  doc()->set_selected_joint(2);
  QTest::keyClick(view(), Qt::Key_R, Qt::ShiftModifier);
  key(Qt::Key_X);
  ASSERT_EQ(doc()->axis(), Axis::X);
  const Eigen::Quaterniond start = doc()->current_rotation(2);
  QTest::keyClicks(view(), QStringLiteral("45"));
  QApplication::processEvents();
  EXPECT_TRUE(view()->tools().find<RotateTool>()->typing());
  EXPECT_EQ(view()->tools().find<RotateTool>()->typed(), QStringLiteral("45"));
  key(Qt::Key_Return);
  EXPECT_FALSE(view()->tools().find<RotateTool>()->typing());
  ASSERT_TRUE(doc()->has_rotation(2));
  const Eigen::Quaterniond expected = Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 4, Vec3::UnitX())) * start;
  EXPECT_LT(doc()->rotations().at(2).angularDistance(expected), 1e-9);
  // '-' toggles the sign, Esc cancels: nothing changes.
  const int steps = doc()->undo_stack()->count();
  QTest::keyClicks(view(), QStringLiteral("-30"));
  key(Qt::Key_Escape);
  EXPECT_EQ(doc()->undo_stack()->count(), steps);
  EXPECT_LT(doc()->rotations().at(2).angularDistance(expected), 1e-9);
}

// Auto-key through the timeline's record button (●): on, a drag keys the joint at the current frame in the
// same undo step; off, a drag is not keyed and the track is marked unkeyed (orange in the dope sheet).
TEST_F(ViewportTest, TheTimelinesRecordButtonAutoKeysADragAndOffLeavesItMarked) {
  auto* record = window_->findChild<QToolButton*>(QStringLiteral("timelineAutoKey"));
  ASSERT_NE(record, nullptr);
  ASSERT_TRUE(record->isVisible());
  ASSERT_FALSE(doc()->auto_key());
  QTest::mouseClick(record, Qt::LeftButton);
  EXPECT_TRUE(doc()->auto_key());
  doc()->set_current_frame(6);
  view()->setFocus();
  key(Qt::Key_M);
  const int head = 3, steps = doc()->undo_stack()->count();
  const QPointF from = joint_px(head);
  drag(view(), from, from + QPointF(60, -10));
  EXPECT_EQ(doc()->undo_stack()->count(), steps + 1);  // the pose and its key: one step
  const int t = doc()->track_of_joint(head);
  ASSERT_GE(t, 0);
  ASSERT_EQ(doc()->clip().tracks[size_t(t)].keys.size(), 1u);
  EXPECT_EQ(doc()->clip().tracks[size_t(t)].keys[0].frame, 6);
  EXPECT_TRUE(doc()->unkeyed_tracks().empty());
  QApplication::processEvents();
  window_->grab().save(QDir::temp().filePath(QStringLiteral("zooworld_auto_key_on.png")));

  // Off: the next drag changes the pose, not the key; the track is marked.
  QTest::mouseClick(record, Qt::LeftButton);
  EXPECT_FALSE(doc()->auto_key());
  EXPECT_FALSE(record->isChecked());
  view()->setFocus();
  const Vec3 keyed = doc()->clip().tracks[size_t(t)].keys[0].position;
  drag(view(), joint_px(head), joint_px(head) + QPointF(0, 40));
  EXPECT_EQ(doc()->clip().tracks[size_t(t)].keys[0].position, keyed);
  EXPECT_EQ(doc()->unkeyed_tracks(), std::set<int>{t});
  QApplication::processEvents();
  window_->grab().save(QDir::temp().filePath(QStringLiteral("zooworld_auto_key_off_unkeyed.png")));
  // The N key toggles the same state, and the button follows.
  key(Qt::Key_N);
  EXPECT_TRUE(doc()->auto_key());
  EXPECT_TRUE(record->isChecked());
}

// Onion skin (O): ghosts of the clip's skeleton at the frames around the current one are drawn, and the
// pose itself is left alone.
TEST_F(ViewportTest, OnionSkinOnDrawsGhostsOfTheNeighbouringFrames) {
  const int head = 3;
  doc()->add_handle(head);
  doc()->set_current_frame(0);
  ASSERT_TRUE(doc()->insert_key(true));
  doc()->set_current_frame(12);
  HandleTargets moved = doc()->handle_targets();
  moved[head] += Vec3(0.8, 0, 0);
  doc()->change_handle_targets(moved, QStringLiteral("move head"));
  ASSERT_TRUE(doc()->insert_key(true));
  doc()->set_current_frame(6);
  QApplication::processEvents();
  const Points pose = doc()->posed_joints();
  const QImage off = render();
  key(Qt::Key_O);
  ASSERT_TRUE(doc()->display().onion_skin);
  QApplication::processEvents();
  const std::vector<Document::Ghost> ghosts = doc()->onion_ghosts();
  EXPECT_EQ(ghosts.size(), 4u);  // two before, two after (step 2)
  const QImage on = render();
  EXPECT_GT(coverage(on, off), 0.0005);  // the ghosts change the picture
  EXPECT_LT((doc()->posed_joints() - pose).norm(), 1e-12);
  on.save(QDir::temp().filePath(QStringLiteral("zooworld_onion_skin.png")));
  key(Qt::Key_O);
  EXPECT_FALSE(doc()->display().onion_skin);
  EXPECT_LT(coverage(render(), off), 0.0005);
}

// Point mode: dragging a joint that is not a control point poses it (it becomes one, one undo step).
TEST_F(ViewportTest, InPointModeDraggingAnyJointMakesItAControlPoint) {
  key(Qt::Key_M);
  ASSERT_EQ(doc()->mouse_mode(), MouseMode::Point);
  ASSERT_FALSE(doc()->is_handle(4));
  const int steps = doc()->undo_stack()->count();
  const QPointF from = joint_px(4);
  drag(view(), from, from + QPointF(50, -20));
  EXPECT_TRUE(doc()->is_handle(4));
  EXPECT_EQ(doc()->undo_stack()->count(), steps + 1);
  EXPECT_LT(QLineF(joint_px(4), from + QPointF(50, -20)).length(), 1.5);
  doc()->undo_stack()->undo();
  EXPECT_FALSE(doc()->is_handle(4));
}

TEST_F(ViewportTest, AnAxisConstrainedDragMovesAlongThatAxisOnly) {
  doc()->set_selected_joint(4);
  key(Qt::Key_C);
  key(Qt::Key_M);
  key(Qt::Key_X);
  const Vec3 rest = doc()->posed_joints().row(4).transpose();
  drag(view(), joint_px(4), joint_px(4) + QPointF(60, 40));
  const Vec3 moved = doc()->posed_joints().row(4).transpose();
  EXPECT_GT(std::abs(moved.x() - rest.x()), 0.05);
  EXPECT_NEAR(moved.y(), rest.y(), 1e-9);
  EXPECT_NEAR(moved.z(), rest.z(), 1e-9);
}

TEST_F(ViewportTest, InCameraModeADragOrbitsAndMovesNoPoint) {
  doc()->set_selected_joint(3);
  key(Qt::Key_C);
  const int steps = doc()->undo_stack()->count();
  const double yaw = view()->camera().yaw_degrees();
  const Vec3 rest = doc()->posed_joints().row(3).transpose();
  drag(view(), joint_px(3), joint_px(3) + QPointF(100, 0));
  EXPECT_NE(view()->camera().yaw_degrees(), yaw);
  EXPECT_TRUE(doc()->posed_joints().row(3).transpose().isApprox(rest));
  EXPECT_EQ(doc()->undo_stack()->count(), steps);
  // Shift+drag pans; the wheel zooms; F frames again.
  const Vec3 target = view()->camera().target();
  send_mouse(view(), QEvent::MouseButtonPress, QPointF(300, 300), Qt::LeftButton, Qt::LeftButton, Qt::ShiftModifier);
  send_mouse(view(), QEvent::MouseMove, QPointF(340, 320), Qt::NoButton, Qt::LeftButton, Qt::ShiftModifier);
  send_mouse(view(), QEvent::MouseButtonRelease, QPointF(340, 320), Qt::LeftButton, Qt::NoButton, Qt::ShiftModifier);
  EXPECT_GT((view()->camera().target() - target).norm(), 1e-3);
  const double dist = view()->camera().distance();
  QWheelEvent wheel(QPointF(300, 300), view()->mapToGlobal(QPointF(300, 300)), QPoint(), QPoint(0, 240), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(view(), &wheel);
  EXPECT_LT(view()->camera().distance(), dist);
  key(Qt::Key_F);
  EXPECT_LT((view()->camera().target() - Vec3(0, 0, 1.5)).norm(), 1e-6);
}

TEST_F(ViewportTest, EscapeCancelsADragInProgress) {
  doc()->set_selected_joint(3);
  key(Qt::Key_C);
  key(Qt::Key_M);
  const int steps = doc()->undo_stack()->count();
  const Vec3 rest = doc()->posed_joints().row(3).transpose();
  const QPointF from = joint_px(3);
  send_mouse(view(), QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
  send_mouse(view(), QEvent::MouseMove, from + QPointF(50, 10), Qt::NoButton, Qt::LeftButton);
  EXPECT_TRUE(view()->dragging_point());
  EXPECT_FALSE(doc()->posed_joints().row(3).transpose().isApprox(rest));
  key(Qt::Key_Escape);  // the Esc key, through the window's action
  send_mouse(view(), QEvent::MouseButtonRelease, from + QPointF(50, 10), Qt::LeftButton, Qt::NoButton);
  EXPECT_TRUE(doc()->posed_joints().row(3).transpose().isApprox(rest));
  EXPECT_EQ(doc()->undo_stack()->count(), steps);
}

TEST_F(ViewportTest, ADragOfOneControlPointMovesTheDrawnSurfaceAndUndoRestoresIt) {
  ASSERT_TRUE(doc()->rig_controller().has_rig());
  doc()->set_selected_joint(3);
  key(Qt::Key_C);
  key(Qt::Key_M);
  render();
  const QImage before = render();
  const long long uploads = view()->frame_stats().surface_uploads;
  drag(view(), joint_px(3), joint_px(3) + QPointF(120, 0));
  render();
  EXPECT_GT(view()->frame_stats().surface_uploads, uploads);
  EXPECT_FALSE(doc()->posed_vertices().isApprox(doc()->mesh().V));
  const QImage after = render();
  EXPECT_GT(coverage(after, before), 0.01);  // the pillar visibly leans
  doc()->undo_stack()->undo();
  EXPECT_TRUE(doc()->posed_vertices().isApprox(doc()->mesh().V));
  const QImage undone = render();
  EXPECT_LT(coverage(undone, before), 0.002);
}

TEST_F(ViewportTest, WithTheRigADragBendsThePillarAndUndoRestoresIt) {
  ASSERT_TRUE(doc()->rig_controller().has_rig());
  doc()->set_selected_joint(0);
  key(Qt::Key_C);  // the root holds
  doc()->set_selected_joint(3);
  key(Qt::Key_C);  // the head is dragged
  key(Qt::Key_M);
  render();
  const QImage before = render();
  const Points rest = doc()->mesh().V;
  const int steps = doc()->undo_stack()->count();
  drag(view(), joint_px(3), joint_px(3) + QPointF(150, 20), 20);
  render();
  EXPECT_EQ(doc()->undo_stack()->count(), steps + 1);
  const Points posed = doc()->posed_vertices();
  ASSERT_TRUE(posed.allFinite());
  // The top of the pillar follows the head, the bottom stays: a bend, not a translation.
  double top = 0, bottom = 0;
  for (int v = 0; v < rest.rows(); ++v) {
    const double d = (posed.row(v) - rest.row(v)).norm();
    if (rest(v, 2) > 2.7) top = std::max(top, d);
    if (rest(v, 2) < 0.3) bottom = std::max(bottom, d);
  }
  EXPECT_GT(top, 0.3);
  EXPECT_LT(bottom, 0.25 * top);
  // The spine joint (not a handle) moved too: the skeleton is posed by the rig, not only the handles.
  EXPECT_GT((doc()->posed_joints().row(2) - test::pillar_skeleton().positions().row(2)).norm(), 0.05);
  const QImage after = render();
  after.save(QStringLiteral("/tmp/zoo_ui_rig_drag.png"));
  EXPECT_GT(coverage(after, before), 0.01);
  std::printf("[ viewport ] rig drag: top of the pillar moved %.3f, bottom %.3f; status: %s\n", top, bottom,
              qPrintable(window_->findChild<QLabel*>("statsLabel")->text()));
  EXPECT_TRUE(window_->findChild<QLabel*>("statsLabel")->text().contains("ARAP"));
  doc()->undo_stack()->undo();
  EXPECT_LT((doc()->posed_vertices() - rest).rowwise().norm().maxCoeff(), 1e-6);
  EXPECT_LT(coverage(render(), before), 0.002);
}

TEST_F(ViewportTest, HeatMapColoursTheSelectedBonesWeightsAndPShowsThePseudoMesh) {
  DisplaySettings d = doc()->display();
  d.show_skeleton = d.show_grid = false;
  doc()->set_display(d);
  doc()->set_selected_joint(3);  // head: the bone chest → head
  const QImage clay = render();
  key(Qt::Key_H);
  EXPECT_TRUE(doc()->display().heat_map);
  EXPECT_TRUE(window_->action("actionHeatMap")->isChecked());
  EXPECT_EQ(doc()->heat_bone(), test::pillar_skeleton().bone_of_joint(3));
  const QImage heat = render();
  heat.save(QStringLiteral("/tmp/zoo_ui_heat.png"));
  // Red (weight near 1) at the top of the pillar, blue (near 0) elsewhere; the clay picture has neither.
  auto count = [](const QImage& img, auto pred) {
    long long n = 0;
    for (int y = 0; y < img.height(); ++y)
      for (int x = 0; x < img.width(); ++x) n += pred(img.pixel(x, y)) ? 1 : 0;
    return n;
  };
  auto red = [](QRgb p) { return qRed(p) > 150 && qGreen(p) < 110 && qBlue(p) < 90; };
  auto blue = [](QRgb p) { return qBlue(p) > 120 && qRed(p) < 70; };
  const long long red_px = count(heat, red), blue_px = count(heat, blue);
  std::printf("[ viewport ] heat map of the head bone: %lld red, %lld blue pixels (clay: %lld, %lld)\n", red_px,
              blue_px, count(clay, red), count(clay, blue));
  // (The arm bone, hidden inside the pillar beside the chest, now takes weight near the top too: bone heat
  // leaves no bone unweighted. So the head's red cap is a little smaller than it was, about 480 pixels.)
  EXPECT_GT(red_px, 300);
  EXPECT_GT(blue_px, 500);
  EXPECT_LT(count(clay, red), 50);
  // The red part is above the blue part (the head bone's weights are at the top of the pillar).
  double red_y = 0, blue_y = 0;
  for (int y = 0; y < heat.height(); ++y)
    for (int x = 0; x < heat.width(); ++x) {
      if (red(heat.pixel(x, y))) red_y += y;
      if (blue(heat.pixel(x, y))) blue_y += y;
    }
  EXPECT_LT(static_cast<double>(red_y) / static_cast<double>(std::max<long long>(red_px, 1)),
            static_cast<double>(blue_y) / static_cast<double>(std::max<long long>(blue_px, 1)));
  // Another bone: another picture.
  doc()->set_selected_joint(1);
  EXPECT_GT(coverage(render(), heat), 0.005);
  key(Qt::Key_H);
  EXPECT_FALSE(doc()->display().heat_map);
  EXPECT_LT(coverage(render(), clay), 0.002);

  key(Qt::Key_P);
  EXPECT_TRUE(doc()->display().show_pseudo_mesh);
  const QImage pseudo = render();
  pseudo.save(QStringLiteral("/tmp/zoo_ui_pseudo.png"));
  EXPECT_GT(coverage(pseudo, clay), 0.003);  // the box wireframe is drawn over the surface
  key(Qt::Key_P);
  EXPECT_LT(coverage(render(), clay), 0.002);
}

// Every frame of a drag on a ~51k-vertex deforming surface re-uploads it (positions and normals), and what
// is drawn follows. What a frame costs is measured by zoo_ui_bench (BM_SurfaceUpdate_*, the CPU part), not
// here: Xvfb's software rasteriser says little about a real GPU. Each frame is rendered with
// grabFramebuffer(), which always calls paintGL(); repaint() does not promise that.
TEST_F(ViewportTest, EveryDragFrameOfFiftyThousandVerticesReuploadsTheSurface) {
  Mesh sphere = make_sphere(1.0, 160, 320);
  for (int v = 0; v < sphere.vertex_count(); ++v) sphere.V(v, 2) = 1.5 * (sphere.V(v, 2) + 1.0);
  doc()->rig_controller().set_synchronous_builds(true);  // the sphere's rig, built here and now
  doc()->reset_to_mesh(sphere, QString(), UpAxis::Z);
  doc()->set_skeleton(test::pillar_skeleton());
  ASSERT_TRUE(doc()->rig_controller().has_rig());
  EXPECT_FALSE(window_->rig_builder()->running());
  doc()->add_handle(3);
  view()->frame_all(true);
  const QImage rest = render();
  const int frames = 40;
  const long long uploads = view()->frame_stats().surface_uploads;
  const int k = doc()->begin_drag();
  QImage last;
  for (int i = 1; i <= frames; ++i) {
    doc()->drag_handle(k, 3, Vec3(0.02 * i, 0, 2.9));
    last = render();
    ASSERT_TRUE(std::isfinite(view()->frame_stats().upload_ms));
    EXPECT_GE(view()->frame_stats().upload_ms, view()->frame_stats().prepare_ms);
  }
  doc()->end_drag();
  EXPECT_EQ(view()->frame_stats().surface_uploads - uploads, frames);
  EXPECT_NE(last, rest);  // the sheared surface is what is drawn
}

// ---- skeleton edit mode ----------------------------------------------------

TEST_F(ViewportTest, InEditModeADragMovesTheRestJointSnappedMidwayIntoTheVolume) {
  key(Qt::Key_Tab);
  ASSERT_TRUE(doc()->edit_mode());
  ASSERT_TRUE(doc()->snap_to_volume());
  const int steps = doc()->undo_stack()->count();
  const Vec3 start = doc()->skeleton().joint(4).position;  // arm, at (0.2, 0, 2.3)
  // To a pixel over the pillar's body, below the spine joint and a bit to the side.
  const QPointF from = joint_px(4), to = joint_px(1) + QPointF(12, 25);
  drag(view(), from, to);
  EXPECT_FALSE(view()->dragging_edit());
  EXPECT_EQ(doc()->undo_stack()->count(), steps + 1);  // the whole drag: one step
  const Vec3 moved = doc()->skeleton().joint(4).position;
  // Where it landed: midway between the first entry and the next exit of the view ray under the cursor.
  const MeshRayCaster caster(doc()->mesh());
  const Ray r = view()->camera().ray(to.x(), to.y(), view()->width(), view()->height());
  const auto hits = caster.all_hits(r.origin, r.direction);
  ASSERT_GE(hits.size(), 2u);
  ASSERT_TRUE(hits[0].entry);
  EXPECT_LT((moved - (r.origin + 0.5 * (hits[0].t + hits[1].t) * r.direction)).norm(), 1e-9);
  EXPECT_LT(std::hypot(moved.x(), moved.y()), 0.3);  // inside the pillar
  EXPECT_LT(QLineF(joint_px(4), to).length(), 1.5);  // and under the cursor
  std::printf("[ viewport ] edit-mode drag: arm (%.3f %.3f %.3f) -> (%.3f %.3f %.3f), hits at %.3f and %.3f\n",
              start.x(), start.y(), start.z(), moved.x(), moved.y(), moved.z(), hits[0].t, hits[1].t);
  // The rig is rebuilt in the background after the drag, for the moved joint.
  EXPECT_TRUE(window_->rig_builder()->running());
  QSignalSpy rig_ready(window_->rig_builder(), &RigBuilder::finished);
  ASSERT_TRUE(rig_ready.wait(60000));
  ASSERT_TRUE(window_->has_rig());
  doc()->undo_stack()->undo();
  EXPECT_EQ(doc()->skeleton().joint(4).position, start);
  doc()->undo_stack()->redo();
  EXPECT_EQ(doc()->skeleton().joint(4).position, moved);
}

// Skeleton authoring with the mouse: on a bare mesh a click in edit mode places the root midway into the
// volume; Ctrl+click adds a child of the selected joint; each is one undo step.
TEST_F(ViewportTest, InEditModeAClickPlacesTheRootAndCtrlClickAddsChildren) {
  const QPointF body = joint_px(1) + QPointF(0, 10);  // over the pillar
  const QPointF higher = joint_px(2);
  doc()->set_skeleton(std::nullopt);
  key(Qt::Key_Tab);
  ASSERT_TRUE(doc()->edit_mode());
  const int steps = doc()->undo_stack()->count();
  send_mouse(view(), QEvent::MouseButtonPress, body, Qt::LeftButton, Qt::LeftButton);
  send_mouse(view(), QEvent::MouseButtonRelease, body, Qt::LeftButton, Qt::NoButton);
  ASSERT_TRUE(doc()->has_skeleton());
  ASSERT_EQ(doc()->joint_count(), 1);
  EXPECT_EQ(doc()->undo_stack()->count(), steps + 1);
  const Vec3 root = doc()->skeleton().joint(0).position;
  EXPECT_LT(std::hypot(root.x(), root.y()), 0.3);      // inside the pillar (radius 0.3 around the z axis)
  EXPECT_LT(QLineF(joint_px(0), body).length(), 1.5);  // under the cursor
  // A plain click no longer adds (it selects); Ctrl+click adds a child of the selected root.
  send_mouse(view(), QEvent::MouseButtonPress, higher, Qt::LeftButton, Qt::LeftButton, Qt::ControlModifier);
  send_mouse(view(), QEvent::MouseButtonRelease, higher, Qt::LeftButton, Qt::NoButton, Qt::ControlModifier);
  ASSERT_EQ(doc()->joint_count(), 2);
  EXPECT_EQ(doc()->skeleton().joint(1).parent, 0);
  EXPECT_EQ(doc()->selected_joint(), 1);
  EXPECT_EQ(doc()->undo_stack()->count(), steps + 2);
  const QImage shot = render();
  shot.save("/tmp/zoo_ui_authoring.png");
  std::printf("[ screenshot ] /tmp/zoo_ui_authoring.png: root and a child placed by clicks\n");
  doc()->undo_stack()->undo();
  EXPECT_EQ(doc()->joint_count(), 1);
}

TEST_F(ViewportTest, InEditModeShiftOrAMissKeepsTheJointInTheViewPlane) {
  key(Qt::Key_Tab);
  const Vec3 start = doc()->skeleton().joint(3).position;  // head
  const QPointF from = joint_px(3), to = joint_px(2) + QPointF(10, 0);
  send_mouse(view(), QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
  for (int i = 1; i <= 8; ++i)
    send_mouse(view(), QEvent::MouseMove, from + (to - from) * (i / 8.0), Qt::NoButton, Qt::LeftButton,
               Qt::ShiftModifier);
  send_mouse(view(), QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
  Vec3 moved = doc()->skeleton().joint(3).position;
  EXPECT_GT((moved - start).norm(), 0.3);
  EXPECT_NEAR((moved - start).dot(view()->camera().forward()), 0.0, 1e-9);  // Shift: no snap
  // Snap on but the ray misses the mesh (empty space to the side): the joint also stays at its depth.
  const Vec3 before = moved;
  drag(view(), joint_px(3), QPointF(view()->width() - 20, 40));
  moved = doc()->skeleton().joint(3).position;
  EXPECT_GT((moved - before).norm(), 0.3);
  EXPECT_NEAR((moved - before).dot(view()->camera().forward()), 0.0, 1e-9);
  // Esc during a drag puts the joint back and leaves no step.
  const int steps = doc()->undo_stack()->count();
  send_mouse(view(), QEvent::MouseButtonPress, joint_px(3), Qt::LeftButton, Qt::LeftButton);
  send_mouse(view(), QEvent::MouseMove, joint_px(3) + QPointF(40, 0), Qt::NoButton, Qt::LeftButton);
  EXPECT_TRUE(view()->dragging_edit());
  key(Qt::Key_Escape);  // the Esc key, through the window's action
  send_mouse(view(), QEvent::MouseButtonRelease, QPointF(300, 300), Qt::LeftButton, Qt::NoButton);
  EXPECT_EQ(doc()->skeleton().joint(3).position, moved);
  EXPECT_EQ(doc()->undo_stack()->count(), steps);
}

TEST_F(ViewportTest, InEditModeWithThePseudoMeshShownADragMovesAPseudoVertex) {
  key(Qt::Key_Tab);
  key(Qt::Key_P);
  const auto* controller = &doc()->rig_controller();
  ASSERT_TRUE(controller->rig());
  // A pseudo vertex well away (on screen) from every joint, which the mouse picks.
  const Points X = controller->rig()->posed_pseudo();
  int v = -1;
  QPointF at;
  for (int i = 0; i < X.rows() && v < 0; ++i) {
    Eigen::Vector2d px;
    if (!view()->camera().project(X.row(i).transpose(), view()->width(), view()->height(), &px)) continue;
    const QPointF q(px.x(), px.y());
    bool far = true;
    for (int j = 0; j < doc()->joint_count(); ++j) far = far && QLineF(q, joint_px(j)).length() > 20;
    if (far && view()->pseudo_vertex_at(q) == i) {
      v = i;
      at = q;
    }
  }
  ASSERT_GE(v, 0) << "no pickable pseudo vertex away from the joints";
  const QImage before = render();
  const int steps = doc()->undo_stack()->count();
  drag(view(), at, at + QPointF(30, -20));
  EXPECT_EQ(doc()->undo_stack()->count(), steps + 1);
  ASSERT_EQ(doc()->pseudo_edits().offsets.count(v), 1u);
  const Vec3 off = doc()->pseudo_edits().offsets.at(v);
  EXPECT_GT(off.norm(), 0.02);
  EXPECT_NEAR(off.dot(view()->camera().forward()), 0.0, 1e-9);  // in the view plane
  // The rig's pseudo mesh has it at once (the wireframe is drawn from it) and the vertex is under the cursor.
  controller = &doc()->rig_controller();
  ASSERT_TRUE(controller->rig());
  EXPECT_TRUE((controller->rig()->posed_pseudo().row(v) - X.row(v)).transpose().isApprox(off));
  EXPECT_GT(coverage(render(), before), 0.0005);
  doc()->undo_stack()->undo();
  EXPECT_TRUE(doc()->pseudo_edits().offsets.empty());
  controller = &doc()->rig_controller();
  EXPECT_TRUE(controller->rig()->posed_pseudo().row(v).isApprox(X.row(v)));
}

TEST(EditModeScreenshot, TheBearInEditModeWithItsPseudoMesh) {
  ZOO_REQUIRE_ZOO_MESH("bear");
  MainWindow w;
  QStringList errors;
  test::scripted(w).on_error = ([&](const QString&, const QString& m) { errors << m; });
  w.resize(1280, 800);
  ASSERT_TRUE(w.open_mesh(QString::fromStdString(zoo::test::zoo_mesh("bear"))));
  ASSERT_TRUE(w.import_skeleton(QStringLiteral(ZOO_SOURCE_DIR "/examples/zoo/bear.txt")))
      << errors.join("\n").toStdString();
  if (!w.has_rig()) {
    QSignalSpy done(w.rig_builder(), &RigBuilder::finished);
    ASSERT_TRUE(done.wait(120000));
  }
  ASSERT_TRUE(w.has_rig());
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  w.viewport()->frame_all(true);
  w.viewport()->setFocus();
  Document* d = w.document();
  d->set_edit_mode(true);
  d->toggle_pseudo_mesh();
  DisplaySettings s = d->display();
  s.transparent = true;
  d->set_display(s);
  d->set_selected_joint(d->skeleton().find("head") >= 0 ? d->skeleton().find("head") : 1);
  QApplication::processEvents();
  w.viewport()->grabFramebuffer();
  const QImage shot = w.grab().toImage();
  ASSERT_FALSE(shot.isNull());
  shot.save(QStringLiteral("/tmp/zoo_ui_edit_mode_bear.png"));
  std::printf("[ screenshot ] /tmp/zoo_ui_edit_mode_bear.png %dx%d\n", shot.width(), shot.height());
  // A wider global δ: the pseudo-mesh wireframe follows at once (no background rebuild).
  const QImage view_before = w.viewport()->grabFramebuffer();
  ASSERT_TRUE(d->set_pseudo_delta(2.5 * default_pseudo_delta(d->skeleton())));
  ASSERT_TRUE(w.has_rig());
  EXPECT_FALSE(w.rig_builder()->running());
  const QImage view_after = w.viewport()->grabFramebuffer();
  EXPECT_GT(coverage(view_after, view_before), 0.003);
  w.grab().toImage().save(QStringLiteral("/tmp/zoo_ui_edit_mode_bear_delta.png"));
  EXPECT_TRUE(errors.isEmpty()) << errors.join("\n").toStdString();
}

TEST(Screenshot, TheCommandWritesAPictureOfAZooMesh) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  zoo::test::TempDir dir;
  const std::string out = dir.file("cow.png");
  const auto r = zoo::test::run_command(std::string(ZOO_EDITOR_PATH) + " --screenshot " + out + " --size 640x400 " +
                                        zoo::test::zoo_mesh("cow"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  QImage img(QString::fromStdString(out));
  ASSERT_FALSE(img.isNull());
  EXPECT_EQ(img.size(), QSize(640, 400));
  // Not blank: the cow's clay pixels (bright, nearly grey) cover a real part of the picture.
  long long clay = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QRgb p = img.pixel(x, y);
      if (qGray(p) > 110 && std::abs(qRed(p) - qBlue(p)) < 50) ++clay;
    }
  const double share = double(clay) / (640.0 * 400.0);
  std::printf("[ screenshot ] cow covers %.1f%% of the picture\n", 100 * share);
  EXPECT_GT(share, 0.03);

  const auto bad = zoo::test::run_command(std::string(ZOO_EDITOR_PATH) + " --screenshot " + dir.file("x.png") + " " +
                                          dir.file("missing.off"));
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("missing.off"), std::string::npos) << bad.err;
  const auto size = zoo::test::run_command(std::string(ZOO_EDITOR_PATH) + " --screenshot " + dir.file("x.png") +
                                           " --size 12 " + zoo::test::zoo_mesh("cow"));
  EXPECT_NE(size.exit_code, 0);
  EXPECT_NE(size.err.find("--size"), std::string::npos) << size.err;
}

// Mirror editing, the head seen from the side: with the centre joint "head" selected and X-mirror on,
// Ctrl+click on the head adds ONE centre joint on the symmetry plane, not a .L/.R pair beside it. Where the
// ray leaves the head through its top or its snout rather than its far side (rays off the view's centre are
// oblique in perspective), the middle of its way through the volume lies off the plane; a ray whose way
// through the volume crosses the plane clicks on a part across the midline.
TEST_F(ViewportTest, MirrorEditingACtrlClickOnTheHeadFromTheSideAddsOneCentreJoint) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  doc()->reset_to_mesh(read_mesh(zoo::test::zoo_mesh("cow")), QString(), UpAxis::Y);
  doc()->set_skeleton(read_skeleton(std::string(ZOO_SOURCE_DIR) + "/examples/zoo/cow.txt"));
  doc()->set_x_mirror(true);
  const SymmetryPlane* plane = doc()->symmetry_plane();
  ASSERT_NE(plane, nullptr);
  const int head = doc()->skeleton().find("head");
  ASSERT_GE(head, 0);
  key(Qt::Key_Tab);
  ASSERT_TRUE(doc()->edit_mode());
  // From the side: the orbit whose view direction is closest to the plane's normal.
  view()->frame_all(true);
  double best = -1, best_yaw = 0;
  for (double yaw = 0; yaw < 360; yaw += 90) {
    view()->camera().set_orbit(yaw, 0);
    const Ray r =
        view()->camera().ray(view()->width() / 2.0, view()->height() / 2.0, view()->width(), view()->height());
    const double c = std::abs(r.direction.normalized().dot(plane->normal));
    if (c > best) best = c, best_yaw = yaw;
  }
  ASSERT_GT(best, 0.9);
  const double tolerance = 0.02 * bounding_box_diagonal(doc()->mesh().V);  // Document::add_joint_at's
  const MeshRayCaster caster(doc()->mesh());
  int clicked = 0, off_plane_midpoints = 0;
  // Square from the side, then turned 40° towards the head and looking down 25° (rays more oblique).
  int off_plane = 0;  // clicks whose middle of the volume is not on the plane (a centre joint beside it before)
  for (const double turn : {0.0, 40.0, 70.0}) {
    view()->camera().set_orbit(best_yaw + turn, turn > 0 ? turn - 15.0 : 0.0);
    render();
    const QPointF centre = joint_px(head);
    for (int dy = -24; dy <= 24; dy += 8)
      for (int dx = -24; dx <= 24; dx += 8) {
        const QPointF px = centre + QPointF(dx, dy);
        const Ray r = view()->camera().ray(px.x(), px.y(), view()->width(), view()->height());
        const Vec3 d = r.direction.normalized();
        const std::vector<RayHit> hits = caster.all_hits(r.origin, d);
        if (hits.size() < 2 || !hits[0].entry || hits[1].entry) continue;
        const double s0 = plane->signed_distance(r.origin + hits[0].t * d);
        const double s1 = plane->signed_distance(r.origin + hits[1].t * d);
        if (s0 * s1 >= 0) continue;  // not across the midline (an ear, a horn)
        const std::optional<Vec3> mid = volume_midpoint(hits, r.origin, d);
        ASSERT_TRUE(mid);
        off_plane_midpoints += std::abs(plane->signed_distance(*mid)) > tolerance;
        off_plane += std::abs(plane->signed_distance(*mid)) > 1e-3 * tolerance;
        doc()->set_selected_joint(head);
        const int before = doc()->joint_count(), steps = doc()->undo_stack()->index();
        send_mouse(view(), QEvent::MouseButtonPress, px, Qt::LeftButton, Qt::LeftButton, Qt::ControlModifier);
        send_mouse(view(), QEvent::MouseButtonRelease, px, Qt::LeftButton, Qt::NoButton, Qt::ControlModifier);
        ++clicked;
        SCOPED_TRACE("view turned " + std::to_string(turn) + "°, click at (" + std::to_string(dx) + ", " +
                     std::to_string(dy) + ") px from the head");
        ASSERT_EQ(doc()->joint_count(), before + 1) << "a mirrored pair, not one centre joint";
        const Joint& added = doc()->skeleton().joint(before);
        EXPECT_FALSE(has_side_suffix(added.name)) << added.name;
        EXPECT_EQ(added.parent, head);
        EXPECT_LT(std::abs(plane->signed_distance(added.position)), 1e-6 * tolerance);
        EXPECT_EQ(doc()->undo_stack()->index(), steps + 1);
        doc()->undo_stack()->undo();
        ASSERT_EQ(doc()->joint_count(), before);
      }
  }
  std::printf(
      "[ viewport ] cow's head from the side: %d Ctrl+clicks across the midline; the middle of the volume "
      "off the plane for %d (a centre joint beside the plane before), more than the tolerance off for %d (a "
      ".L/.R pair before)\n",
      clicked, off_plane, off_plane_midpoints);
  EXPECT_GE(clicked, 10);
  // The test covers the case: some rays' middle of the volume lies off the plane.
  EXPECT_GT(off_plane, 0);
}

// The automatic skeleton's result in the status bar: one short line that fits beside the status bar's
// permanent labels (the method's report, a line with its alignment, symmetry and head-end reasons, was cut
// off), and the full report in the status bar's tooltip until the skeleton changes.
TEST_F(ViewportTest, TheAutomaticSkeletonSaysItInOneShortLineWithTheReportInTheTooltip) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  window_->resize(1280, 900);
  doc()->reset_to_mesh(read_mesh(zoo::test::zoo_mesh("cow")), QString(), UpAxis::Y);
  auto* controller = window_->findChild<SkeletonController*>();
  ASSERT_NE(controller, nullptr);
  QStatusBar* bar = window_->statusBar();
  QString shown;  // when the result arrives (the rig's own messages follow it)
  QObject::connect(controller->job(), &BackgroundJob::finished, bar, [&] { shown = bar->currentMessage(); });
  QSignalSpy done(controller->job(), &BackgroundJob::finished);
  window_->action("actionAutoSkeleton")->trigger();
  ASSERT_TRUE(done.wait(120000));
  QApplication::processEvents();
  std::printf("[ viewport ] status: %s\n[ viewport ] tooltip:\n%s\n", qPrintable(shown), qPrintable(bar->toolTip()));
  EXPECT_TRUE(shown.startsWith("Auto skeleton: quadruped, ")) << shown.toStdString();
  EXPECT_TRUE(bar->toolTip().contains("symmetry confidence")) << bar->toolTip().toStdString();
  // The whole message fits left of the permanent widgets (the labels on the right).
  int right = bar->width();
  for (QWidget* w : bar->findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly))
    if (w->isVisible() && w->x() > 0) right = std::min(right, w->x());
  EXPECT_LT(QFontMetrics(bar->font()).horizontalAdvance(shown) + 8, right)
      << shown.toStdString() << " (" << right << " px for it)";
  // It outlives the next message (the rig's), not the next skeleton change.
  bar->showMessage(QStringLiteral("something else"));
  EXPECT_FALSE(bar->toolTip().isEmpty());
  doc()->undo_stack()->undo();
  EXPECT_TRUE(bar->toolTip().isEmpty()) << bar->toolTip().toStdString();
}

}  // namespace
}  // namespace zoo::ui
