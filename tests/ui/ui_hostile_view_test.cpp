// The editor never shows a blank view without a reason (issue 15, deliverable 5): a mesh with huge finite
// coordinates, a mesh with a vertex beyond what float32 drawing holds, a key at 1e300 and a control point's
// target at 1e300 each give a warning (Document::view_warning, sent to the status bar and written over the
// view), and the view still shows the mesh: the camera frames what can be drawn, and a pose that cannot be
// drawn is replaced by the rest pose. "Not blank" is measured: the share of pixels that differ from the
// same view with the surface, skeleton and grid hidden. Also `zooworld --screenshot` end to end on the
// corpus' key at 1e300 and on a mesh scaled by 1e30.
#include <gtest/gtest.h>

#include <QApplication>
#include <QImage>
#include <QSignalSpy>
#include <QTest>
#include <cstdio>
#include <fstream>

#include "ui_test_support.h"
#include "zoo/mesh_io.h"
#include "zoo/ui/document.h"
#include "zoo/ui/view_range.h"
#include "zoo/ui/viewport.h"

namespace zoo::ui {
namespace {

using test::coverage;

class HostileView : public ::testing::Test {
 protected:
  void SetUp() override {
    spy_ = std::make_unique<QSignalSpy>(&doc_, &Document::message);
    view_ = std::make_unique<Viewport>(&doc_);
    view_->resize(640, 480);
    view_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(view_.get()));
  }
  /// How much of the view the scene covers (the warning box is in both pictures, so it does not count).
  double scene_coverage() {
    view_->frame_all(true);
    QApplication::processEvents();
    const QImage with = view_->grabFramebuffer();
    EXPECT_TRUE(view_->gl_ready()) << view_->gl_info().toStdString();
    const DisplaySettings saved = doc_.display();
    DisplaySettings d = saved;
    d.show_surface = d.show_skeleton = d.show_grid = false;
    doc_.set_display(d);
    const QImage without = view_->grabFramebuffer();
    doc_.set_display(saved);
    const double c = coverage(with, without);
    std::printf("[ hostile view ] the scene covers %.1f%% of the view; warning: %s\n", 100 * c,
                qPrintable(doc_.view_warning()));
    return c;
  }
  /// Whether the status bar was sent a message containing `text`.
  bool messaged(const QString& text) const {
    for (const QList<QVariant>& args : *spy_)
      if (args.value(0).toString().contains(text)) return true;
    return false;
  }

  Document doc_;
  std::unique_ptr<QSignalSpy> spy_;
  std::unique_ptr<Viewport> view_;
};

TEST_F(HostileView, AWellBehavedPillarHasNoWarning) {
  test::load_pillar(doc_);
  EXPECT_TRUE(doc_.view_warning().isEmpty()) << doc_.view_warning().toStdString();
  EXPECT_GT(scene_coverage(), 0.02);
}

TEST_F(HostileView, AMeshAt1e30IsFramedAndWarnedAboutExport) {
  Mesh m = test::pillar_mesh();
  m.V *= 0.25e30;  // 7.5e29 tall: near the view's limit (1e30), still drawn
  doc_.reset_to_mesh(m, QString(), UpAxis::Z);
  EXPECT_TRUE(doc_.view_warning().contains("export")) << doc_.view_warning().toStdString();
  EXPECT_TRUE(doc_.view_warning().contains("reaches 7.5e+29 units")) << doc_.view_warning().toStdString();
  EXPECT_TRUE(messaged("export"));
  EXPECT_GT(scene_coverage(), 0.02);
}

TEST_F(HostileView, AVertexBeyondTheViewRangeIsNamedAndTheRestIsFramed) {
  Mesh m = test::pillar_mesh();
  m.V.row(7) << 1e300, 0, 0;
  doc_.reset_to_mesh(m, QString(), UpAxis::Z);
  EXPECT_TRUE(doc_.view_warning().contains(QStringLiteral("1 of %1 mesh vertices").arg(m.vertex_count())))
      << doc_.view_warning().toStdString();
  EXPECT_TRUE(doc_.view_warning().contains("vertex 7")) << doc_.view_warning().toStdString();
  EXPECT_TRUE(messaged("vertex 7"));
  // Framed on the finite pillar: it covers a real part of the view, not a dot at the origin of 1e300.
  EXPECT_GT(scene_coverage(), 0.02);
}

TEST_F(HostileView, AKeyAt1e300ShowsTheRestPoseAndNamesTheKey) {
  test::load_pillar(doc_);
  AnimationClip clip = doc_.clip();
  clip.first_frame = 0;
  clip.last_frame = 8;
  clip.tracks.clear();
  AnimationTrack t;
  t.joint = "head";
  t.set_key(AnimationKey{0, Vec3(0, 0, 2.9), Interpolation::Linear, {}});
  t.set_key(AnimationKey{8, Vec3(1e300, 0, 0), Interpolation::Smooth, {}});
  clip.tracks.push_back(t);
  doc_.apply_clip(clip);
  doc_.set_current_frame(0, /*exact=*/true);
  // At frame 0 the pose is fine, but the clip's key is named before the playhead gets there.
  EXPECT_TRUE(doc_.view_warning().contains("frame 8")) << doc_.view_warning().toStdString();
  for (int frame : {4, 8}) {
    doc_.set_current_frame(frame, /*exact=*/true);
    const QString w = doc_.view_warning();
    EXPECT_TRUE(w.startsWith(QStringLiteral("Frame %1: ").arg(frame))) << w.toStdString();
    EXPECT_TRUE(w.contains("'head'")) << w.toStdString();
    EXPECT_TRUE(messaged(QStringLiteral("Frame %1: ").arg(frame)));
    // Nothing beyond the range reaches the renderer: the rest pose is shown.
    EXPECT_EQ(view_range(doc_.posed_vertices()).beyond, 0);
    EXPECT_EQ(view_range(doc_.posed_joints()).beyond, 0);
    EXPECT_LT(view_range(doc_.posed_vertices()).largest, 10.0);
    EXPECT_GT(scene_coverage(), 0.02) << "frame " << frame;
  }
  // The interactive path (scrubbing) too.
  doc_.set_current_frame(6, /*exact=*/false);
  EXPECT_TRUE(doc_.view_warning().startsWith("Frame 6: ")) << doc_.view_warning().toStdString();
  EXPECT_LT(view_range(doc_.posed_vertices()).largest, 10.0);
}

TEST_F(HostileView, AControlPointTargetAt1e300ShowsTheRestPoseAndNamesIt) {
  test::load_pillar(doc_);
  const int head = doc_.skeleton().find("head");
  ASSERT_TRUE(doc_.add_handle(head));
  const int drag = doc_.begin_drag();
  doc_.drag_handle(drag, head, Vec3(1e300, 0, 0));
  doc_.end_drag();
  const QString w = doc_.view_warning();
  EXPECT_TRUE(w.contains("control point 'head'")) << w.toStdString();
  EXPECT_TRUE(messaged("control point 'head'"));
  EXPECT_LT(view_range(doc_.posed_vertices()).largest, 10.0);
  EXPECT_LT(view_range(doc_.posed_joints()).largest, 10.0);
  EXPECT_GT(scene_coverage(), 0.02);
  // Undo brings back a pose the view can draw, and the warning goes.
  doc_.undo_stack()->undo();
  EXPECT_TRUE(doc_.view_warning().isEmpty()) << doc_.view_warning().toStdString();
}

/// Share of the picture in the clay colour of the surface (bright, nearly grey).
double clay_share(const QImage& img) {
  long long clay = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QRgb p = img.pixel(x, y);
      if (qGray(p) > 110 && std::abs(qRed(p) - qBlue(p)) < 50) ++clay;
    }
  return double(clay) / (double(img.width()) * img.height());
}

TEST(HostileScreenshot, TheCommandShowsTheMeshAndSaysWhy) {
  zoo::test::TempDir dir;
  const std::string editor = std::string(ZOO_EDITOR_PATH) + " --size 640x400 --screenshot ";
  // The corpus' key at 1e300, at its last frame and halfway.
  const std::string key_project = std::string(ZOO_TEST_DATA_DIR) + "/bad/zoo/anim_key_1e300.zoo";
  for (const char* frame : {"8", "4"}) {
    const std::string out = dir.file(std::string("key") + frame + ".png");
    const auto r = zoo::test::run_command(editor + out + " --frame " + frame + " " + key_project);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find(std::string("warning: Frame ") + frame + ": the key of 'tip'"), std::string::npos) << r.err;
    const double share = clay_share(QImage(QString::fromStdString(out)));
    std::printf("[ hostile screenshot ] key at 1e300, frame %s: the tube covers %.1f%%\n", frame, 100 * share);
    EXPECT_GT(share, 0.01);
  }
  // The corpus' tube scaled by 1e30.
  Mesh tube = read_mesh(std::string(ZOO_TEST_DATA_DIR) + "/bad/base/tube.off");
  tube.V *= 1e30;
  const std::string huge = dir.file("tube_1e30.off");
  write_mesh(huge, tube);
  const std::string out = dir.file("huge.png");
  const auto r = zoo::test::run_command(editor + out + " " + huge);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: The mesh reaches"), std::string::npos) << r.err;
  const double share = clay_share(QImage(QString::fromStdString(out)));
  std::printf("[ hostile screenshot ] tube at 1e30: covers %.1f%%\n", 100 * share);
  EXPECT_GT(share, 0.01);
}

}  // namespace
}  // namespace zoo::ui
