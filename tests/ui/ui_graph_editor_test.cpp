// The graph editor (zoo/ui/graph_editor.h) driven with real mouse and key events on a small generated clip:
// the curve as drawn is the value AnimationTrack::evaluate gives (what bake() and `pose --frame` pose), a
// handle drag changes the curve between the keys (an auto handle turns aligned, the other side stays
// collinear), a key drag is one undo step that undo restores, cyclic extrapolation from the Shift+E menu
// repeats the keys, box select with hidden channels, the V and T menus, normalisation, rotation keys, and the
// timeline dock's Dope Sheet | Graph switch (with a screenshot of the editor).
#include <gtest/gtest.h>

#include <QApplication>
#include <QCheckBox>
#include <QDockWidget>
#include <QMenu>
#include <QStackedWidget>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "../../ui/src/pixel_raster.h"
#include "ui_test_support.h"
#include "zoo/ui/graph_editor.h"
#include "zoo/ui/key_bindings.h"
#include "zoo/ui/main_window.h"
#include "zoo/ui/timeline.h"

namespace zoo::ui {
namespace {

using C = AnimationChannel;

Eigen::Quaterniond about_z(double degrees) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, Vec3::UnitZ()));
}

/// head: position keys at 0, 10, 20 (x 0 → 0.5 → 0, y 0 → 0.2 → 0, z constant), smooth with auto handles;
/// arm: rotation keys at 0, 10, 20 (0°, 90°, 30° about z).
AnimationClip test_clip(const Vec3& head) {
  AnimationClip c;
  c.fps = 24;
  c.first_frame = 0;
  c.last_frame = 47;
  AnimationTrack t;
  t.joint = "head";
  t.set_key({0.0, head});
  t.set_key({10.0, head + Vec3(0.5, 0.2, 0)});
  t.set_key({20.0, head});
  AnimationTrack arm;
  arm.joint = "arm";
  arm.set_rotation_key({0.0, about_z(0)});
  arm.set_rotation_key({10.0, about_z(90)});
  arm.set_rotation_key({20.0, about_z(30)});
  c.tracks = {t, arm};
  return c;
}

/// For the screenshot: a cycle of 24 frames on the head (x a sine, y a cosine, z bouncing; one linear
/// segment), cyclic; the arm turning with linear extrapolation.
AnimationClip cycle_clip(const Vec3& head) {
  AnimationClip c;
  c.first_frame = 0;
  c.last_frame = 47;
  AnimationTrack t;
  t.joint = "head";
  for (int f = 0; f <= 24; f += 6) {
    const double a = 2 * std::numbers::pi * f / 24;
    AnimationKey k{static_cast<double>(f), head + Vec3(0.3 * std::sin(a), 0.15 * std::cos(a), (f / 6) % 2 ? 0.1 : 0)};
    if (f == 12) k.interpolation = Interpolation::Linear;
    t.set_key(k);
  }
  t.extrapolation = Extrapolation::Cyclic;
  AnimationTrack arm;
  arm.joint = "arm";
  arm.set_rotation_key({0.0, about_z(0)});
  arm.set_rotation_key({12.0, about_z(45)});
  arm.set_rotation_key({24.0, about_z(10)});
  arm.extrapolation = Extrapolation::Linear;
  c.tracks = {t, arm};
  return c;
}

/// The curve's value where the drawn polyline crosses `frame` (read back through the view's own mapping).
std::optional<double> drawn_value(const GraphView& v, int track, C c, double frame) {
  const QPolygonF pts = v.drawn_curve(track, c);
  const double x = v.frame_to_x(frame);
  for (int i = 0; i + 1 < pts.size(); ++i) {
    const QPointF a = pts[i], b = pts[i + 1];
    if (a.x() == b.x() || x < std::min(a.x(), b.x()) || x > std::max(a.x(), b.x())) continue;
    const double s = (x - a.x()) / (b.x() - a.x());
    return v.y_to_value(track, c, a.y() + s * (b.y() - a.y()));
  }
  return std::nullopt;
}

/// One pixel of the value axis, in the channel's units.
double pixel_value(const GraphView& v, int track, C c) {
  return std::abs(v.y_to_value(track, c, 100) - v.y_to_value(track, c, 101));
}

QPoint pt(const QPointF& p) { return p.toPoint(); }

struct Scene {
  Document doc;
  int head = -1;
  GraphEditor editor{&doc};
  GraphView* view = editor.view();
  static constexpr int kHead = 0, kArm = 1;  // track indices

  /// `show` the rotation channel only (else the position channels only), framed.
  explicit Scene(bool rotation = false) {
    test::load_pillar(doc);
    head = doc.skeleton().find("head");
    doc.add_handle(head);
    doc.change_clip(test_clip(doc.skeleton().joint(head).position), QStringLiteral("test clip"));
    doc.undo_stack()->clear();
    editor.resize(1000, 420);
    editor.show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(&editor));
    for (C c : {C::X, C::Y, C::Z}) view->set_channel_visible(kHead, c, !rotation);
    view->set_channel_visible(kArm, C::Rotation, rotation);
    view->frame_all();
  }
  const AnimationTrack& track(int t) const { return doc.clip().tracks[static_cast<size_t>(t)]; }
  QPoint key(int t, C c, double frame) const {
    auto p = view->key_point({t, c, frame});
    EXPECT_TRUE(p.has_value());
    return p ? pt(*p) : QPoint();
  }
  /// The drawn curve agrees with evaluation (the value bake() poses) within a pixel at these frames.
  void expect_drawn_is_evaluated(int t, C c, std::initializer_list<double> frames) const {
    const double px = pixel_value(*view, t, c);
    for (double f : frames) {
      const auto drawn = drawn_value(*view, t, c, f);
      ASSERT_TRUE(drawn.has_value()) << "frame " << f;
      EXPECT_NEAR(*drawn, *track(t).evaluate_channel(c, f), 1.0 * px) << "frame " << f;
    }
  }
};

/// Picks the action named `name` from the menu that the next modal popup is.
void pick_from_next_menu(const QString& name, QStringList* seen = nullptr) {
  QTimer::singleShot(50, [name, seen] {
    auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
    if (!menu) return;
    for (QAction* a : menu->actions()) {
      if (seen) *seen << a->objectName();
      if (a->objectName() == name) a->trigger();
    }
    menu->close();
  });
}

TEST(GraphEditor, ListsEachTrackWithItsChannelsInTheirColours) {
  Scene s;
  const auto& rows = s.view->rows();
  ASSERT_EQ(rows.size(), 6u);  // head: header, x, y, z; arm: header, rotation
  EXPECT_FALSE(rows[0].channel.has_value());
  EXPECT_EQ(rows[1].channel, C::X);
  EXPECT_EQ(rows[3].channel, C::Z);
  EXPECT_EQ(rows[5].channel, C::Rotation);
  EXPECT_EQ(rows[5].track, Scene::kArm);
  EXPECT_EQ(GraphView::channel_colour(C::X), QColor(235, 80, 80));  // red
  EXPECT_GT(GraphView::channel_colour(C::Y).green(), 200);          // green
  EXPECT_GT(GraphView::channel_colour(C::Z).blue(), 200);           // blue
  EXPECT_GT(GraphView::channel_colour(C::Rotation).red(), 200);     // yellow
  EXPECT_GT(GraphView::channel_colour(C::Rotation).green(), 200);
}

TEST(GraphEditor, TheDrawnCurveIsWhatEvaluationGivesAndDraggingAHandleChangesItBetweenTheKeys) {
  Scene s;
  s.expect_drawn_is_evaluated(Scene::kHead, C::X, {2, 5, 10, 13.5, 17, 30, 44});
  // Select the middle x key: its handles show.
  QTest::mouseClick(s.view, Qt::LeftButton, {}, s.key(Scene::kHead, C::X, 10));
  ASSERT_EQ(s.view->selection(), GraphKeySelection({{Scene::kHead, C::X, 10}}));
  ASSERT_TRUE(s.view->handles_shown({Scene::kHead, C::X, 10}));
  const auto right = s.view->handle_point({Scene::kHead, C::X, 10}, true);
  ASSERT_TRUE(right.has_value());
  const double before = *s.track(Scene::kHead).evaluate_channel(C::X, 14);
  const int steps = s.doc.undo_stack()->count();

  // Drag the right handle 60 px up (and a little right), in several moves: one undo step.
  const QPoint from = pt(*right), to = from + QPoint(10, -60);
  QTest::mousePress(s.view, Qt::LeftButton, {}, from);
  for (int i = 1; i <= 5; ++i) QTest::mouseMove(s.view, from + (to - from) * i / 5);
  QTest::mouseRelease(s.view, Qt::LeftButton, {}, to);
  EXPECT_EQ(s.doc.undo_stack()->count(), steps + 1);

  const AnimationTrack& t = s.track(Scene::kHead);
  const BezierHandle h = t.keys[1].handles[0];
  EXPECT_EQ(h.type, HandleType::Aligned);  // an auto handle that was moved turns aligned (Blender)
  EXPECT_GT(h.right.y(), 0);
  // Aligned: the other side turned to stay collinear (opposite direction).
  EXPECT_NEAR(h.left.x() * h.right.y() - h.left.y() * h.right.x(), 0.0, 1e-9);
  EXPECT_LT(h.left.dot(h.right), 0);
  // The handle ends where it was dropped (its frame and value, through the view's mapping).
  const auto dropped = s.view->handle_point({Scene::kHead, C::X, 10}, true);
  ASSERT_TRUE(dropped.has_value());
  EXPECT_NEAR(dropped->x(), to.x(), 1.0);
  EXPECT_NEAR(dropped->y(), to.y(), 1.0);
  // The curve between the keys changed, and the drawn curve is still what evaluation gives.
  const double after = *t.evaluate_channel(C::X, 14);
  EXPECT_GT(after, before + 0.01);
  s.expect_drawn_is_evaluated(Scene::kHead, C::X, {3, 7, 11, 12.5, 14, 16, 19});
  // The editor poses what the curve shows: the head's target at frame 14 (exact pose, as bake()).
  s.doc.set_current_frame(14);
  EXPECT_NEAR(s.doc.handle_targets().at(s.head).x(), after, 1e-12);
  EXPECT_NEAR(*drawn_value(*s.view, Scene::kHead, C::X, 14), s.doc.handle_targets().at(s.head).x(),
              pixel_value(*s.view, Scene::kHead, C::X));
  s.doc.undo_stack()->undo();
  EXPECT_EQ(s.track(Scene::kHead).keys[1].handles[0].type, HandleType::Auto);
}

TEST(GraphEditor, DraggingAKeyMovesItInFrameAndValueAsOneUndoStep) {
  Scene s;
  const AnimationClip before = s.doc.clip();
  const QPoint from = s.key(Scene::kHead, C::X, 10);
  const double px_per_frame = s.view->frame_to_x(1) - s.view->frame_to_x(0);
  const QPoint to = from + QPoint(static_cast<int>(std::lround(3 * px_per_frame)), -30);
  const int steps = s.doc.undo_stack()->count();
  QTest::mousePress(s.view, Qt::LeftButton, {}, from);
  for (int i = 1; i <= 6; ++i) QTest::mouseMove(s.view, from + (to - from) * i / 6);
  QTest::mouseRelease(s.view, Qt::LeftButton, {}, to);
  EXPECT_EQ(s.doc.undo_stack()->count(), steps + 1);
  const AnimationTrack& t = s.track(Scene::kHead);
  ASSERT_EQ(t.keys.size(), 3u);
  EXPECT_EQ(t.keys[1].frame, 13);  // whole frames
  const double dv = 30 * pixel_value(*s.view, Scene::kHead, C::X);
  EXPECT_NEAR(t.keys[1].position.x(), before.tracks[0].keys[1].position.x() + dv, 1.5 * dv / 30);
  EXPECT_EQ(t.keys[1].position.y(), before.tracks[0].keys[1].position.y());  // only x was selected
  EXPECT_EQ(s.view->selection(), GraphKeySelection({{Scene::kHead, C::X, 13}}));
  s.expect_drawn_is_evaluated(Scene::kHead, C::X, {5, 13, 16});
  s.doc.undo_stack()->undo();
  EXPECT_EQ(s.doc.clip(), before);
  s.doc.undo_stack()->redo();
  EXPECT_EQ(s.track(Scene::kHead).keys[1].frame, 13);
}

TEST(GraphEditor, AKeyDraggedOntoAnotherKeyStopsShortOfIt) {
  Scene s;
  const QPoint from = s.key(Scene::kHead, C::X, 10);
  const QPoint onto(static_cast<int>(std::lround(s.view->frame_to_x(20))), from.y());
  QTest::mousePress(s.view, Qt::LeftButton, {}, from);
  QTest::mouseMove(s.view, onto);
  QTest::mouseRelease(s.view, Qt::LeftButton, {}, onto);
  const AnimationTrack& t = s.track(Scene::kHead);
  ASSERT_EQ(t.keys.size(), 3u);  // no key lost: frame 20 was taken
  EXPECT_EQ(t.keys[2].frame, 20);
  EXPECT_LT(t.keys[1].frame, 20);
  EXPECT_NO_THROW(s.doc.clip().validate());
}

TEST(GraphEditor, CyclicExtrapolationFromTheShiftEMenuRepeatsTheKeys) {
  Scene s;
  QTest::mouseClick(s.view, Qt::LeftButton, {}, s.key(Scene::kHead, C::X, 10));
  const int steps = s.doc.undo_stack()->count();
  QStringList entries;
  pick_from_next_menu(QStringLiteral("graphExtrapolation_cyclic"), &entries);
  QTest::keyClick(s.view, Qt::Key_E, Qt::ShiftModifier);
  EXPECT_TRUE(entries.contains("graphExtrapolation_constant")) << entries.join(' ').toStdString();
  EXPECT_TRUE(entries.contains("graphExtrapolation_linear"));
  const AnimationTrack& t = s.track(Scene::kHead);
  ASSERT_EQ(t.extrapolation, Extrapolation::Cyclic);
  EXPECT_EQ(s.doc.undo_stack()->count(), steps + 1);
  for (double f : {23.0, 27.0, 35.5, 44.0}) {  // beyond the last key: the value one period (20) earlier
    EXPECT_NEAR(t.evaluate(f)->x(), t.evaluate(f - 20)->x(), 1e-12) << f;
    EXPECT_NEAR(t.evaluate(f)->y(), t.evaluate(f - 20)->y(), 1e-12) << f;
  }
  EXPECT_GT(std::abs(t.evaluate(27)->x() - t.evaluate(20)->x()), 0.1);  // not held constant
  s.expect_drawn_is_evaluated(Scene::kHead, C::X, {-3, 25, 27, 33, 41});
  s.doc.undo_stack()->undo();
  EXPECT_EQ(s.track(Scene::kHead).extrapolation, Extrapolation::Constant);
}

TEST(GraphEditor, BoxSelectTakesTheVisibleKeysInsideTheBand) {
  Scene s;
  // Hide y and z with their boxes in the channel list.
  for (int row : {2, 3}) QTest::mouseClick(s.view, Qt::LeftButton, {}, s.view->visibility_box(row).center());
  EXPECT_FALSE(s.view->channel_visible(Scene::kHead, C::Y));
  EXPECT_FALSE(s.view->channel_visible(Scene::kHead, C::Z));
  EXPECT_TRUE(s.view->channel_visible(Scene::kHead, C::X));
  const QPoint k0 = s.key(Scene::kHead, C::X, 0), k10 = s.key(Scene::kHead, C::X, 10);
  const QPoint a(k0.x() - 12, std::min(k0.y(), k10.y()) - 12), b(k10.x() + 12, std::max(k0.y(), k10.y()) + 12);
  QTest::mousePress(s.view, Qt::LeftButton, {}, a);
  QTest::mouseMove(s.view, (a + b) / 2);
  QTest::mouseMove(s.view, b);
  QTest::mouseRelease(s.view, Qt::LeftButton, {}, b);
  EXPECT_EQ(s.view->selection(), GraphKeySelection({{Scene::kHead, C::X, 0}, {Scene::kHead, C::X, 10}}));
  // Shift+band adds; a click in empty space clears.
  const QPoint k20 = s.key(Scene::kHead, C::X, 20);
  QTest::mousePress(s.view, Qt::LeftButton, Qt::ShiftModifier, k20 + QPoint(-10, -10));
  QTest::mouseMove(s.view, k20 + QPoint(10, 10));
  QTest::mouseRelease(s.view, Qt::LeftButton, Qt::ShiftModifier, k20 + QPoint(10, 10));
  EXPECT_EQ(s.view->selection().size(), 3u);
  QTest::mouseClick(s.view, Qt::LeftButton, Qt::ShiftModifier, s.key(Scene::kHead, C::X, 0));  // Shift+click toggles
  EXPECT_EQ(s.view->selection().size(), 2u);
  QTest::mouseClick(s.view, Qt::LeftButton, {}, QPoint(k20.x() + 60, 40));
  EXPECT_TRUE(s.view->selection().empty());
}

TEST(GraphEditor, HandleTypeAndInterpolationMenusOnVAndT) {
  Scene s;
  QTest::mouseClick(s.view, Qt::LeftButton, {}, s.key(Scene::kHead, C::X, 10));
  QStringList entries;
  pick_from_next_menu(QStringLiteral("graphHandle_vector"), &entries);
  QTest::keyClick(s.view, Qt::Key_V);
  EXPECT_EQ(entries.size(), 5) << entries.join(' ').toStdString();  // the five types, as in Blender
  EXPECT_EQ(s.track(Scene::kHead).keys[1].handles[0].type, HandleType::Vector);
  EXPECT_EQ(s.track(Scene::kHead).keys[1].handles[1].type, HandleType::Auto);  // y was not selected
  s.expect_drawn_is_evaluated(Scene::kHead, C::X, {4, 10, 15});
  pick_from_next_menu(QStringLiteral("graphInterpolation_constant"));
  QTest::keyClick(s.view, Qt::Key_T);
  EXPECT_EQ(s.track(Scene::kHead).keys[1].interpolation, Interpolation::Constant);
  s.expect_drawn_is_evaluated(Scene::kHead, C::X, {4, 12, 15, 19.5});
  // A selected key, Delete: the key goes (all three coordinates share it), one undo step.
  const int steps = s.doc.undo_stack()->count();
  QTest::keyClick(s.view, Qt::Key_Delete);
  EXPECT_EQ(s.track(Scene::kHead).keys.size(), 2u);
  EXPECT_EQ(s.doc.undo_stack()->count(), steps + 1);
  EXPECT_TRUE(s.view->selection().empty());
}

TEST(GraphEditor, NormalizeScalesEachCurveToMinusOneToOne) {
  Scene s;
  s.view->set_normalized(true);
  // Both maxima (x 0.5 and y 0.2 above the rest) at +1: the same height; the minima at -1.
  EXPECT_NEAR(s.key(Scene::kHead, C::X, 10).y(), s.key(Scene::kHead, C::Y, 10).y(), 1);
  EXPECT_NEAR(s.key(Scene::kHead, C::X, 0).y(), s.key(Scene::kHead, C::Y, 0).y(), 1);
  const double top = s.view->value_to_y(Scene::kHead, C::X, 0.5 + s.track(0).keys[0].position.x());
  const double y1 = s.view->graph_rect().top() + s.view->graph_rect().height() -
                    (1 - s.view->view_range().v0) * s.view->graph_rect().height() /
                        (s.view->view_range().v1 - s.view->view_range().v0);
  EXPECT_NEAR(top, y1, 1e-6);
  s.expect_drawn_is_evaluated(Scene::kHead, C::X, {3, 10, 16});
  // Home frames the normalised curves: everything within the view.
  QTest::keyClick(s.view, Qt::Key_Home);
  EXPECT_LT(s.view->view_range().v0, -1);
  EXPECT_GT(s.view->view_range().v1, 1);
  EXPECT_LT(s.view->view_range().v1, 1.6);
}

TEST(GraphEditor, RotationKeysDragAsTheirAngleAboutTheSameAxis) {
  Scene s(/*rotation=*/true);
  s.expect_drawn_is_evaluated(Scene::kArm, C::Rotation, {3, 10, 14, 25});
  const QPoint from = s.key(Scene::kArm, C::Rotation, 10);
  const double px = pixel_value(*s.view, Scene::kArm, C::Rotation);
  QTest::mousePress(s.view, Qt::LeftButton, {}, from);
  QTest::mouseMove(s.view, from + QPoint(0, -10));
  QTest::mouseMove(s.view, from + QPoint(0, -20));
  QTest::mouseRelease(s.view, Qt::LeftButton, {}, from + QPoint(0, -20));
  const RotationKey& k = s.track(Scene::kArm).rotation_keys[1];
  const Eigen::AngleAxisd aa(k.rotation);
  EXPECT_NEAR(aa.angle() * 180 / std::numbers::pi, 90 + 20 * px, 1.5 * px);
  EXPECT_NEAR(std::abs(aa.axis().z()), 1.0, 1e-9);  // still about z
  s.expect_drawn_is_evaluated(Scene::kArm, C::Rotation, {5, 10, 15});
}

TEST(GraphEditor, WheelZoomsFramesCtrlWheelValuesAboutTheCursor) {
  Scene s;
  const GraphView::ViewRange r0 = s.view->view_range();
  const QPoint at = s.view->graph_rect().center();
  const double f_at = s.view->x_to_frame(at.x());
  QWheelEvent zoom_in(at, s.view->mapToGlobal(at), {}, QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase,
                      false);
  QApplication::sendEvent(s.view, &zoom_in);
  const GraphView::ViewRange r1 = s.view->view_range();
  EXPECT_LT(r1.f1 - r1.f0, r0.f1 - r0.f0);
  EXPECT_EQ(r1.v0, r0.v0);
  EXPECT_NEAR(s.view->x_to_frame(at.x()), f_at, 1e-9);  // about the cursor
  QWheelEvent zoom_values(at, s.view->mapToGlobal(at), {}, QPoint(0, 120), Qt::NoButton, Qt::ControlModifier,
                          Qt::NoScrollPhase, false);
  QApplication::sendEvent(s.view, &zoom_values);
  const GraphView::ViewRange r2 = s.view->view_range();
  EXPECT_LT(r2.v1 - r2.v0, r1.v1 - r1.v0);
  EXPECT_EQ(r2.f0, r1.f0);
  // Middle drag pans; the ruler moves the playhead.
  QTest::mousePress(s.view, Qt::MiddleButton, {}, at);
  QTest::mouseMove(s.view, at + QPoint(50, 0));
  QTest::mouseRelease(s.view, Qt::MiddleButton, {}, at + QPoint(50, 0));
  EXPECT_LT(s.view->view_range().f0, r2.f0);
  s.view->frame_all();
  const QPoint ruler(static_cast<int>(std::lround(s.view->frame_to_x(30))), 5);
  QTest::mouseClick(s.view, Qt::LeftButton, {}, ruler);
  EXPECT_EQ(s.doc.current_frame(), 30);
}

TEST(PixelRaster, LinesHitBothEndsStayInTheClipAndIgnoreNonFiniteEnds) {
  QImage img(40, 30, QImage::Format_ARGB32_Premultiplied);
  img.fill(Qt::black);
  const QRgb red = qRgb(255, 0, 0);
  pixel_raster::Canvas canvas(img, QRect(5, 5, 30, 20));
  canvas.line(QPointF(10, 10), QPointF(20, 14.4), red);
  EXPECT_EQ(img.pixel(10, 10), red);
  EXPECT_EQ(img.pixel(20, 14), red);
  int drawn = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) drawn += img.pixel(x, y) == red;
  EXPECT_EQ(drawn, 11);  // one pixel per column of the major axis
  // Far outside, huge or non-finite: bounded work, nothing outside the clip.
  img.fill(Qt::black);
  canvas.line(QPointF(-1e9, 12), QPointF(1e9, 12), red);
  canvas.line(QPointF(std::nan(""), 0), QPointF(20, 20), red);
  canvas.line(QPointF(0, 0), QPointF(std::numeric_limits<double>::infinity(), 20), red);
  canvas.fill_rect(QRect(-100, -100, 1000, 1000), qRgb(0, 0, 255));
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const bool in = x >= 5 && x < 35 && y >= 5 && y < 25;
      EXPECT_EQ(img.pixel(x, y), in ? qRgb(0, 0, 255) : qRgb(0, 0, 0)) << x << "," << y;
    }
}

TEST(GraphEditor, WithManyCurvesKeysAndCurvesArePaintedWhereTheViewMapsThem) {
  // More curves than are drawn antialiased: the dimmed ones go straight into the image (pixel_raster.h).
  Document doc;
  test::load_pillar(doc);
  AnimationClip clip;
  clip.first_frame = 0;
  clip.last_frame = 40;
  for (int t = 0; t < 12; ++t) {
    AnimationTrack tr;
    if (t < doc.skeleton().joint_count())
      tr.joint = doc.skeleton().joint(t).name;
    else
      tr.pseudo_vertex = t;
    for (int k = 0; k <= 4; ++k)
      tr.set_key({10.0 * k, Vec3(0.1 * t + 0.3 * std::sin(k + t), 0.2 * std::cos(k * t), 0.05 * k)});
    clip.tracks.push_back(tr);
  }
  doc.change_clip(clip, QStringLiteral("many tracks"));
  GraphView view(&doc);
  view.resize(900, 500);
  view.frame_all();
  GraphKeySelection sel{{0, C::X, 20.0}};  // one curve highlighted: the other 35 are dimmed and aliased
  view.set_selection(sel);
  const QImage img = view.grab().toImage().convertToFormat(QImage::Format_RGB32);
  img.save(QStringLiteral(ZOO_GRAPH_SHOT_DIR "/graph_many_curves.png"));
  const QColor key_fill(225, 225, 225), selected_fill(255, 170, 30);
  int keys = 0;
  for (int t = 0; t < 12; ++t)
    for (C c : {C::X, C::Y, C::Z})
      for (int k = 1; k <= 4; ++k) {  // (the playhead's line covers the keys at frame 0)
        const GraphKey gk{t, c, 10.0 * k};
        const auto at = view.key_point(gk);
        ASSERT_TRUE(at.has_value());
        const QColor px = img.pixelColor(at->toPoint());
        // A later key may cover this one: then it is still a key's colour.
        EXPECT_TRUE(px == key_fill || px == selected_fill || px == QColor(15, 15, 15))
            << t << " " << k << " " << px.name().toStdString();
        keys += px == key_fill || px == selected_fill;
      }
  EXPECT_GT(keys, 12 * 3 * 4 * 3 / 4);
  EXPECT_EQ(img.pixelColor(view.key_point(sel.begin().operator*())->toPoint()), selected_fill);
  // Between two keys, a pixel of each curve's colour (dimmed: blended 45 % towards the background) lies
  // within a pixel of where its polyline crosses that frame.
  for (int t = 1; t < 12; ++t)
    for (C c : {C::X, C::Y, C::Z}) {
      const QColor full = GraphView::channel_colour(c);
      const QColor dim((full.red() * 45 + 46 * 55) / 100, (full.green() * 45 + 48 * 55) / 100,
                       (full.blue() * 45 + 54 * 55) / 100);
      const QPolygonF line = view.drawn_curve(t, c);
      const double x = view.frame_to_x(15);
      std::optional<double> y;
      for (int i = 0; i + 1 < line.size() && !y; ++i)
        if (line[i].x() <= x && line[i + 1].x() >= x && line[i + 1].x() > line[i].x())
          y = line[i].y() + (x - line[i].x()) / (line[i + 1].x() - line[i].x()) * (line[i + 1].y() - line[i].y());
      ASSERT_TRUE(y.has_value());
      bool found = false;
      for (int dy = -2; dy <= 2 && !found; ++dy)
        for (int dx = -1; dx <= 1 && !found; ++dx)
          found = img.pixelColor(static_cast<int>(std::lround(x)) + dx, static_cast<int>(std::lround(*y)) + dy) == dim;
      EXPECT_TRUE(found) << "track " << t << " channel " << static_cast<int>(c);
    }
}

TEST(GraphEditor, AnEditRebuildsTheChangedTrackOnlyAndTheDragsEndRenormalises) {
  Scene s;
  s.view->set_channel_visible(Scene::kArm, C::Rotation, true);
  s.view->set_normalized(true);
  const QPolygonF arm_before = s.view->drawn_curve(Scene::kArm, C::Rotation);
  ASSERT_FALSE(arm_before.isEmpty());
  // Drag the head's middle x key up: the head's curve changes, the arm's stays as it was drawn.
  const QPoint from = s.key(Scene::kHead, C::X, 10);
  QTest::mousePress(s.view, Qt::LeftButton, {}, from);
  QTest::mouseMove(s.view, from + QPoint(0, -10));
  QTest::mouseMove(s.view, from + QPoint(0, -30));
  EXPECT_EQ(s.view->drawn_curve(Scene::kArm, C::Rotation), arm_before);
  QTest::mouseRelease(s.view, Qt::LeftButton, {}, from + QPoint(0, -30));
  EXPECT_EQ(s.view->drawn_curve(Scene::kArm, C::Rotation), arm_before);
  // Normalised, the head's x curve is scaled by its new range once the drag ends (it was frozen during the
  // drag): as a view made afresh on the same clip scales it.
  GraphView fresh(&s.doc);
  fresh.resize(s.view->size());
  fresh.set_normalized(true);
  fresh.set_view_range(s.view->view_range());
  const double x10 = s.track(Scene::kHead).keys[1].position.x();
  EXPECT_NEAR(s.view->value_to_y(Scene::kHead, C::X, x10), fresh.value_to_y(Scene::kHead, C::X, x10), 1e-9);
  EXPECT_EQ(s.view->drawn_curve(Scene::kHead, C::X), fresh.drawn_curve(Scene::kHead, C::X));
  s.expect_drawn_is_evaluated(Scene::kHead, C::X, {3, 10, 14});
}

TEST(GraphEditor, ItsKeysAreInTheShortcutsList) {
  QStringList inputs;
  for (const KeyBinding& k : key_bindings()) inputs << k.input;
  for (const char* key :
       {"V (graph focused)", "T (graph focused)", "Shift+E (graph focused)", "Home (graph focused)",
        "A / Alt+A (graph focused)", "Delete (graph focused)", "Graph editor mouse (timeline ▸ Graph)"})
    EXPECT_TRUE(inputs.contains(QString::fromUtf8(key))) << key;
}

TEST(GraphEditor, TheTimelineDockSwitchesBetweenDopeSheetAndGraph) {
  test::QuietWindow qw;
  Document* doc = qw.doc();
  test::load_pillar(*doc);
  const int head = doc->skeleton().find("head");
  doc->add_handle(head);
  doc->change_clip(cycle_clip(doc->skeleton().joint(head).position), QStringLiteral("test clip"));
  auto* pages = qw.w.findChild<QStackedWidget*>("timelinePages");
  auto* graph_button = qw.w.findChild<QToolButton*>("timelineGraphButton");
  ASSERT_NE(pages, nullptr);
  ASSERT_NE(graph_button, nullptr);
  EXPECT_EQ(pages->currentWidget(), qw.w.timeline()->view());  // the dope sheet first
  graph_button->click();
  auto* editor = qobject_cast<GraphEditor*>(pages->currentWidget());
  ASSERT_NE(editor, nullptr);
  qw.w.resize(1280, 1000);
  qw.w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&qw.w));
  auto* dock = qw.w.findChild<QDockWidget*>("TimelineDock");
  ASSERT_NE(dock, nullptr);
  qw.w.resizeDocks({dock}, {460}, Qt::Vertical);
  auto* normalize = editor->findChild<QCheckBox*>("graphNormalize");
  ASSERT_NE(normalize, nullptr);
  normalize->click();  // every curve -1..1: x, y, z and the rotation's angle side by side
  EXPECT_TRUE(editor->view()->normalized());
  QApplication::processEvents();
  QTest::mouseClick(editor->view(), Qt::LeftButton, {},
                    editor->view()->key_point({0, C::X, 6})->toPoint());  // a selected key shows its handles
  QApplication::processEvents();
  const QImage shot = qw.w.grab().toImage();
  const QString path = QStringLiteral(ZOO_GRAPH_SHOT_DIR "/graph_editor_window.png");
  ASSERT_TRUE(shot.save(path));
  const QImage graph = editor->grab().toImage();
  ASSERT_TRUE(graph.save(QStringLiteral(ZOO_GRAPH_SHOT_DIR "/graph_editor.png")));
  std::printf("[ screenshot ] %s and graph_editor.png beside it\n", qPrintable(path));
  // The curves are drawn: the channel colours appear in the graph area.
  int red = 0, green = 0;
  for (int y = GraphView::kRulerHeight + 30; y < graph.height(); y += 1)
    for (int x = GraphView::kListWidth + 5; x < graph.width(); x += 2) {
      if (std::abs(x - editor->view()->frame_to_x(doc->current_frame())) < 4) continue;  // the red playhead
      const QColor c = graph.pixelColor(x, y);
      red += c.red() > 200 && c.green() < 110 && c.blue() < 110;
      green += c.green() > 190 && c.red() < 140 && c.blue() < 120;
    }
  EXPECT_GT(red, 20);
  EXPECT_GT(green, 20);
}

}  // namespace
}  // namespace zoo::ui
