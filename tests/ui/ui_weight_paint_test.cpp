// Weight paint mode, the Weights menu and File ▸ Open of a rigged asset, in a real main window (Xvfb): mouse
// strokes on the viewport paint the selected bone near the cursor only, every vertex keeps summing to 1 with at
// most K influences, locked bones stay, one stroke is one undo step that restores the weights exactly, X-mirror
// paints the twin, painted weights survive save + reopen, each Weights-menu tool is one step, and ZooWorld's own
// .glb of the bear walk opens as a posable document with its keys.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>
#include <fstream>

#include "support/weight_rig.h"
#include "ui_test_support.h"
#include "zoo/export_project.h"
#include "zoo/mesh_io.h"
#include "zoo/project.h"
#include "zoo/skin_weights.h"
#include "zoo/weight_brush.h"
#include "zoo/weight_tools.h"
#include "zoo/ui/background_job.h"
#include "zoo/ui/document.h"
#include "zoo/ui/main_window.h"
#include "zoo/ui/rig_builder.h"
#include "zoo/ui/viewport.h"
#include "zoo/ui/weight_paint_panel.h"
#include "zoo/ui/weight_paint_tool.h"
#include "zoo/ui/weights_controller.h"

namespace zoo::ui {
namespace {

void send_mouse(QWidget* w, QEvent::Type type, QPointF pos, Qt::MouseButton button, Qt::MouseButtons buttons) {
  QMouseEvent e(type, pos, w->mapToGlobal(pos), button, buttons, Qt::NoModifier);
  QApplication::sendEvent(w, &e);
}

void stroke(QWidget* w, QPointF from, QPointF to, int steps = 10) {
  send_mouse(w, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
  for (int i = 1; i <= steps; ++i) {
    send_mouse(w, QEvent::MouseMove, from + (to - from) * (double(i) / steps), Qt::NoButton, Qt::LeftButton);
    QApplication::processEvents();
  }
  send_mouse(w, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
  QApplication::processEvents();
}

bool same_weights(const SkinWeights& a, const SkinWeights& b) {
  return a.influences == b.influences && a.bone == b.bone && a.weight == b.weight;
}

Eigen::VectorXd column(const SkinWeights& w, int bone) {
  Eigen::VectorXd c = Eigen::VectorXd::Zero(w.vertex_count());
  for (int v = 0; v < w.vertex_count(); ++v) c(v) = WeightBrush::weight_of(w, v, bone);
  return c;
}

/// The symmetric box rig of the core's weight tests (support/weight_rig.h) as a mesh file, opened in a shown
/// main window, its rig built, the viewport looking at the front.
struct PaintWindow : test::QuietWindow {
  zoo::test::TempDir dir;
  zoo::test::WeightRig rig;
  QString mesh_path = QString::fromStdString(dir.file("box.off"));
  SkinWeights heat;  // the rig's bone-heat weights before any edit
  PaintWindow() {
    // The box bent along x (z += 0.3 x²): still symmetric across x = 0, no longer across z = 0, so the editor's
    // symmetry plane (it contains the up axis Y) is x = 0.
    for (Eigen::Index v = 0; v < rig.mesh.V.rows(); ++v) rig.mesh.V(v, 2) += 0.3 * rig.mesh.V(v, 0) * rig.mesh.V(v, 0);
    write_mesh(mesh_path.toStdString(), rig.mesh);
    EXPECT_TRUE(w.open_mesh(mesh_path));
    doc()->set_skeleton(rig.skeleton);
    w.resize(1100, 800);
    w.show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(&w));
    wait_rig();
    heat = *doc()->skin_weights();
    w.viewport()->camera().set_up_axis(UpAxis::Y);
    w.viewport()->frame_all(true);
    QApplication::processEvents();
  }
  Viewport* view() { return w.viewport(); }
  WeightPaintTool* tool() { return view()->tools().find<WeightPaintTool>(); }
  int bone(const char* child) const { return rig.bone(child); }
  const SkinWeights& weights() { return *doc()->skin_weights(); }
  /// A pixel on the visible surface over joint `name` (shifted off the joint so the press paints).
  QPointF over(const char* name, QPointF shift = {0, 18}) {
    const auto p = view()->joint_screen_position(doc()->skeleton().find(name));
    EXPECT_TRUE(p.has_value());
    return *p + shift;
  }
  void enter_paint(const char* joint) {
    doc()->set_selected_joint(doc()->skeleton().find(joint));
    view()->setFocus();
    QTest::keyClick(view(), Qt::Key_W, Qt::ShiftModifier);  // Weights ▸ Weight Paint Mode
    QApplication::processEvents();
    ASSERT_TRUE(doc()->weight_paint_mode());
    ASSERT_TRUE(doc()->display().heat_map);
  }
};

TEST(WeightPaint, StrokeChangesTheSelectedBoneNearTheCursorOnlyAndUndoRestoresExactly) {
  PaintWindow pw;
  pw.enter_paint("arm.L");
  WeightPaintSettings s = pw.doc()->weight_paint_settings();
  s.mode = BrushMode::Add;
  s.strength = 1.0;
  s.value = 1.0;
  s.radius_px = 25;
  pw.doc()->set_weight_paint_settings(s);
  const SkinWeights before = pw.weights();
  const int b = pw.bone("arm.L");
  const QPointF p = pw.over("arm.L", {-40, 20});
  const std::optional<SurfaceHit> h = pw.tool()->hit(p);
  ASSERT_TRUE(h.has_value()) << "no surface under the cursor";
  const int steps = pw.doc()->undo_stack()->count();
  stroke(pw.view(), p, p);  // one dab
  const SkinWeights& after = pw.weights();
  EXPECT_EQ(pw.doc()->undo_stack()->count(), steps + 1);
  zoo::test::expect_valid_weights(after, pw.rig.mesh.vertex_count(), pw.rig.skeleton.bone_count(), before.influences);
  int changed = 0, raised = 0;
  for (int v = 0; v < after.vertex_count(); ++v) {
    const bool differs = after.bone.row(v) != before.bone.row(v) || after.weight.row(v) != before.weight.row(v);
    if (!differs) continue;
    ++changed;
    const double d = (pw.rig.mesh.V.row(v).transpose() - h->rest).norm();
    EXPECT_LE(d, h->radius_world * (1 + 1e-9)) << "vertex " << v << " outside the brush changed";
    raised += WeightBrush::weight_of(after, v, b) > WeightBrush::weight_of(before, v, b);
  }
  EXPECT_GT(changed, 0);
  EXPECT_EQ(raised, changed) << "add raises the painted bone wherever it changes something";
  EXPECT_GT(WeightBrush::weight_of(after, h->vertex, b), WeightBrush::weight_of(before, h->vertex, b));
  // The heat map reads the painted weights.
  EXPECT_FLOAT_EQ(pw.view()->scene().bone_weights(b)[static_cast<size_t>(h->vertex)],
                  static_cast<float>(WeightBrush::weight_of(after, h->vertex, b)));
  const SkinWeights painted = after;
  pw.doc()->undo_stack()->undo();
  EXPECT_TRUE(same_weights(pw.weights(), before)) << "undo restores the weights bit for bit";
  pw.doc()->undo_stack()->redo();
  EXPECT_TRUE(same_weights(pw.weights(), painted));

  // A drag is many dabs and still one undo step; Esc during a stroke takes it back.
  const int dabs_before = pw.doc()->undo_stack()->count();
  stroke(pw.view(), p, p + QPointF(60, 0), 12);
  EXPECT_GT(pw.tool()->dabs(), 3);
  EXPECT_EQ(pw.doc()->undo_stack()->count(), dabs_before + 1);
  const SkinWeights two = pw.weights();
  send_mouse(pw.view(), QEvent::MouseButtonPress, p, Qt::LeftButton, Qt::LeftButton);
  send_mouse(pw.view(), QEvent::MouseMove, p + QPointF(30, 0), Qt::NoButton, Qt::LeftButton);
  EXPECT_TRUE(pw.tool()->painting());
  pw.view()->escape();
  send_mouse(pw.view(), QEvent::MouseButtonRelease, p + QPointF(30, 0), Qt::LeftButton, Qt::NoButton);
  EXPECT_TRUE(same_weights(pw.weights(), two));
  EXPECT_EQ(pw.doc()->undo_stack()->count(), dabs_before + 1);
  EXPECT_TRUE(pw.doc()->unsaved_changes().contains(QStringLiteral("weights")));
}

TEST(WeightPaint, PosedSurfaceMovesWhilePaintingAndLockedBonesStay) {
  PaintWindow pw;
  // Pose: the root held, the left arm's tip lifted, so painting more arm.L weight moves the surface there.
  const int tip = pw.doc()->skeleton().find("arm.L");
  ASSERT_TRUE(pw.doc()->add_handle(pw.doc()->skeleton().find("root")));
  ASSERT_TRUE(pw.doc()->add_handle(pw.doc()->skeleton().find("head")));
  ASSERT_TRUE(pw.doc()->add_handle(tip));
  const int key = pw.doc()->begin_drag();
  pw.doc()->drag_handle(key, tip, pw.doc()->skeleton().joint(tip).position + Vec3(0, 0.4, 0));
  pw.doc()->end_drag();
  pw.view()->frame_all(true);
  pw.enter_paint("spine");
  pw.doc()->set_bone_locked(pw.bone("head"), true);
  pw.doc()->set_selected_joint(tip);
  WeightPaintSettings s = pw.doc()->weight_paint_settings();
  s.mode = BrushMode::Replace;
  s.strength = 1.0;
  s.value = 1.0;
  s.radius_px = 60;
  pw.doc()->set_weight_paint_settings(s);
  const SkinWeights before = pw.weights();
  const Points posed_before = pw.doc()->posed_vertices();
  const QPointF p = pw.over("spine", {25, 0});
  ASSERT_TRUE(pw.tool()->hit(p).has_value());
  stroke(pw.view(), p, p + QPointF(40, 0), 8);
  std::vector<char> locked(static_cast<size_t>(pw.rig.skeleton.bone_count()), 0);
  locked[static_cast<size_t>(pw.bone("head"))] = 1;
  zoo::test::expect_valid_weights(pw.weights(), pw.rig.mesh.vertex_count(), pw.rig.skeleton.bone_count(),
                                  before.influences, &before, locked);
  EXPECT_GT((pw.doc()->posed_vertices() - posed_before).rowwise().norm().maxCoeff(), 1e-4)
      << "the posed surface follows the painted weights";
  // What the document shows is what the rig skins.
  const Rig* r = pw.doc()->rig_in_use();
  ASSERT_TRUE(r);
  EXPECT_LT((pw.doc()->posed_vertices() - r->posed_surface()).cwiseAbs().maxCoeff(), 1e-12);
  // Painting a locked bone is refused (no step).
  pw.doc()->set_selected_joint(pw.doc()->skeleton().find("head"));
  const int n = pw.doc()->undo_stack()->count();
  stroke(pw.view(), p, p + QPointF(10, 0), 2);
  EXPECT_EQ(pw.doc()->undo_stack()->count(), n);
}

TEST(WeightPaint, XMirrorPaintsTheTwinBoneAtTheMirrorVertex) {
  PaintWindow pw;
  pw.enter_paint("arm.L");
  WeightPaintSettings s = pw.doc()->weight_paint_settings();
  s.mode = BrushMode::Replace;
  s.strength = 1.0;
  s.value = 0.8;
  s.radius_px = 30;
  s.mirror = true;
  pw.doc()->set_weight_paint_settings(s);
  ASSERT_TRUE(pw.doc()->symmetry_plane());
  ASSERT_GT(std::abs(pw.doc()->symmetry_plane()->normal.x()), 0.99);
  const SkinWeights before = pw.weights();
  const QPointF p = pw.over("arm.L", {-30, 15});
  ASSERT_TRUE(pw.tool()->hit(p).has_value());
  stroke(pw.view(), p, p);
  const SkinWeights& after = pw.weights();
  const WeightBrush* brush = pw.doc()->weight_brush();
  ASSERT_TRUE(brush && brush->can_mirror());
  const int L = pw.bone("arm.L"), R = pw.bone("arm.R");
  int left = 0, right = 0;
  for (int v = 0; v < after.vertex_count(); ++v) {
    if (after.weight.row(v) == before.weight.row(v) && after.bone.row(v) == before.bone.row(v)) continue;
    (pw.rig.mesh.V(v, 0) > 0 ? left : right) += 1;
    if (pw.rig.mesh.V(v, 0) > 1e-9) {
      const int m = brush->mirror_vertices()[static_cast<size_t>(v)];
      EXPECT_NEAR(WeightBrush::weight_of(after, m, R), WeightBrush::weight_of(after, v, L), 1e-9) << "vertex " << v;
    }
  }
  EXPECT_GT(left, 0);
  EXPECT_GT(right, 0) << "the .R side was painted too";
}

TEST(WeightPaint, PaintedWeightsSurviveSaveAndReopen) {
  PaintWindow pw;
  pw.enter_paint("head");
  WeightPaintSettings s = pw.doc()->weight_paint_settings();
  s.mode = BrushMode::Add;
  s.strength = 0.7;
  s.radius_px = 40;
  pw.doc()->set_weight_paint_settings(s);
  const QPointF p = pw.over("head", {0, 20});
  stroke(pw.view(), p, p + QPointF(30, 0), 6);
  const SkinWeights painted = pw.weights();
  const QString path = QString::fromStdString(pw.dir.file("box.zoo"));
  ASSERT_TRUE(pw.w.save_to(path)) << pw.errors.join("\n").toStdString();
  EXPECT_FALSE(pw.doc()->is_modified());
  const Project saved = load_project(path.toStdString());
  ASSERT_TRUE(saved.weights.has_value());
  EXPECT_EQ(saved.weights_source, WeightsSource::Imported);

  test::QuietWindow next;
  ASSERT_TRUE(next.w.open_project(path)) << next.errors.join("\n").toStdString();
  if (!next.w.has_rig()) {
    QSignalSpy done(next.w.rig_builder(), &RigBuilder::finished);
    ASSERT_TRUE(done.wait(120000));
  }
  ASSERT_TRUE(next.doc()->skin_weights());
  EXPECT_TRUE(same_weights(*next.doc()->skin_weights(), painted)) << "the sidecar holds the painted weights";
}

TEST(WeightPaint, EachWeightsMenuToolIsOneUndoStep) {
  PaintWindow pw;
  WeightsController* c = pw.w.weights();
  ASSERT_TRUE(c);
  QUndoStack* undo = pw.doc()->undo_stack();
  const int nb = pw.rig.skeleton.bone_count(), nv = pw.rig.mesh.vertex_count();
  const SkinWeights original = pw.weights();
  auto one_step = [&](const char* action, auto check) {
    SCOPED_TRACE(action);
    const SkinWeights before = pw.weights();
    const int n = undo->index();
    pw.w.action(QLatin1String(action))->trigger();
    QApplication::processEvents();
    ASSERT_EQ(undo->index(), n + 1);
    check(before, pw.weights());
    undo->undo();
    EXPECT_TRUE(same_weights(pw.weights(), before));
    undo->redo();
  };
  pw.doc()->set_selected_joint(pw.doc()->skeleton().find("arm.L"));
  c->panel()->set_influences(2);
  one_step("actionWeightLimit",
           [&](const SkinWeights&, const SkinWeights& a) { zoo::test::expect_valid_weights(a, nv, nb, 2); });
  undo->undo();
  c->panel()->set_epsilon(0.2);
  one_step("actionWeightClean", [&](const SkinWeights&, const SkinWeights& a) {
    zoo::test::expect_valid_weights(a, nv, nb, original.influences);
    for (int v = 0; v < nv; ++v)
      for (int k = 1; k < a.influences; ++k) EXPECT_TRUE(a.weight(v, k) == 0 || a.weight(v, k) >= 0.2 - 1e-12);
  });
  undo->undo();
  one_step("actionWeightSmooth", [&](const SkinWeights& b, const SkinWeights& a) {
    zoo::test::expect_valid_weights(a, nv, nb, original.influences);
    const Eigen::VectorXd cb = column(b, pw.bone("arm.L")), ca = column(a, pw.bone("arm.L"));
    EXPECT_GT((ca - cb).cwiseAbs().maxCoeff(), 1e-6);
  });
  one_step("actionWeightMirror", [&](const SkinWeights&, const SkinWeights& a) {
    zoo::test::expect_valid_weights(a, nv, nb, original.influences);
    const WeightBrush* brush = pw.doc()->weight_brush();
    ASSERT_TRUE(brush && brush->can_mirror());
    const int L = pw.bone("arm.L"), R = pw.bone("arm.R");
    for (int v = 0; v < nv; ++v)
      if (pw.rig.mesh.V(v, 0) < -1e-6) {  // the receiving side (arm.L is on +x)
        const int m = brush->mirror_vertices()[static_cast<size_t>(v)];
        EXPECT_NEAR(WeightBrush::weight_of(a, v, R), WeightBrush::weight_of(a, m, L), 1e-9) << "vertex " << v;
      }
  });
  // Normalise all: the weights are normalised already, so nothing is pushed (and nothing changes).
  {
    const int n = undo->index();
    const SkinWeights before = pw.weights();
    pw.w.action(QStringLiteral("actionWeightNormalize"))->trigger();
    EXPECT_EQ(undo->index(), n);
    EXPECT_TRUE(same_weights(pw.weights(), before));
  }
  // Recompute bone heat for the selected bone (background): after painting it, its weights come back to bone heat's.
  pw.enter_paint("arm.L");
  WeightPaintSettings s = pw.doc()->weight_paint_settings();
  s.mode = BrushMode::Replace;
  s.value = 0;
  s.strength = 1;
  s.radius_px = 60;
  pw.doc()->set_weight_paint_settings(s);
  const QPointF p = pw.over("arm.L", {-40, 15});
  stroke(pw.view(), p, p + QPointF(20, 0), 4);
  const int L = pw.bone("arm.L");
  {
    // What the core's tool gives for these weights is what the step applies.
    const SkinWeights painted = pw.weights();
    const SkinWeights expected = recompute_bone_heat_for(pw.doc()->mesh(), pw.doc()->skeleton(), painted, {L},
                                                         pw.doc()->rig_project().bone_heat);
    ASSERT_GT((column(expected, L) - column(painted, L)).cwiseAbs().maxCoeff(), 0.1);
    const int n = undo->index();
    QSignalSpy done(c->job(), &BackgroundJob::finished);
    pw.w.action(QStringLiteral("actionWeightRecompute"))->trigger();
    ASSERT_TRUE(done.wait(60000));
    QApplication::processEvents();
    EXPECT_EQ(undo->index(), n + 1);
    zoo::test::expect_valid_weights(pw.weights(), nv, nb, original.influences);
    EXPECT_LT((skin_weights_to_dense(pw.weights(), nb) - skin_weights_to_dense(expected, nb)).cwiseAbs().maxCoeff(),
              1e-12);
  }
  // attachment.out: export, paint, import back = the exported weights, one step.
  const QString out = QString::fromStdString(pw.dir.file("attachment.out"));
  ASSERT_TRUE(c->export_attachment(out));
  const SkinWeights exported = pw.weights();
  stroke(pw.view(), p, p + QPointF(20, 0), 4);
  ASSERT_FALSE(same_weights(pw.weights(), exported));
  const int n = undo->index();
  ASSERT_TRUE(c->import_attachment(out));
  EXPECT_EQ(undo->index(), n + 1);
  const Eigen::MatrixXd A = skin_weights_to_dense(pw.weights(), nb), B = skin_weights_to_dense(exported, nb);
  EXPECT_LT((A - B).cwiseAbs().maxCoeff(), 1e-12);
  // A damaged file: a clear message, nothing changes.
  std::ofstream(pw.dir.file("bad.out")) << "0.5 0.5\nnot a number\n";
  EXPECT_FALSE(c->import_attachment(QString::fromStdString(pw.dir.file("bad.out"))));
  EXPECT_EQ(undo->index(), n + 1);
}

TEST(WeightPaint, OpeningZooWorldsBearWalkGlbGivesAPosableDocumentWithItsKeys) {
  zoo::test::TempDir dir;
  const std::string zoo = std::string(ZOO_SOURCE_DIR) + "/examples/zoo/bear_walk.zoo";
  const Project project = load_project(zoo);
  ExportOptions o;
  o.format = ExportFormat::Glb;
  o.path = dir.file("bear_walk.glb");
  export_project_animation(project, zoo, o);

  test::QuietWindow qw;
  ASSERT_TRUE(qw.w.open_file(QString::fromStdString(o.path))) << qw.errors.join("\n").toStdString();
  Document* doc = qw.doc();
  EXPECT_EQ(doc->joint_count(), project.skeleton.joint_count());
  EXPECT_TRUE(doc->project_path().isEmpty()) << "an import is untitled until saved";
  ASSERT_TRUE(project.animation.has_value());
  EXPECT_FALSE(doc->clip().tracks.empty());
  EXPECT_EQ(doc->clip().last_frame - doc->clip().first_frame,
            project.animation->last_frame - project.animation->first_frame);
  if (!qw.w.has_rig()) {
    QSignalSpy done(qw.w.rig_builder(), &RigBuilder::finished);
    ASSERT_TRUE(done.wait(120000));
  }
  ASSERT_TRUE(qw.w.has_rig());
  ASSERT_TRUE(doc->skin_weights());
  EXPECT_EQ(doc->base_project()->weights_source, WeightsSource::Imported);
  // It poses: two frames of the walk put the joints in different places.
  doc->set_current_frame(doc->clip().first_frame);
  const Points a = doc->posed_joints();
  doc->set_current_frame(doc->clip().first_frame + 6);
  const Points b = doc->posed_joints();
  EXPECT_GT((a - b).rowwise().norm().maxCoeff(),
            1e-3 * (doc->mesh().V.colwise().maxCoeff() - doc->mesh().V.colwise().minCoeff()).norm());
  // Reopening the same file reuses its surface file; a damaged asset is an error naming it, the document stays.
  std::ofstream(dir.file("broken.glb"), std::ios::binary) << "glTF garbage";
  EXPECT_FALSE(qw.w.open_file(QString::fromStdString(dir.file("broken.glb"))));
  ASSERT_FALSE(qw.errors.isEmpty());
  EXPECT_TRUE(qw.errors.back().contains(QStringLiteral("broken.glb"))) << qw.errors.back().toStdString();
  EXPECT_EQ(doc->joint_count(), project.skeleton.joint_count());
}

TEST(WeightPaint, AGltfWithoutSkinOpensAsAPlainMesh) {
  zoo::test::TempDir dir;
  // One triangle, positions in an embedded buffer (base64 of three float32 vec3).
  const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const QByteArray data = QByteArray(reinterpret_cast<const char*>(pos), sizeof(pos)).toBase64();
  const std::string gltf =
      std::string(R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)") +
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)" +
      R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],)" +
      R"("bufferViews":[{"buffer":0,"byteLength":36}],)" +
      R"("buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)" + data.toStdString() + R"("}]})";
  std::ofstream(dir.file("tri.gltf")) << gltf;
  test::QuietWindow qw;
  ASSERT_TRUE(qw.w.open_file(QString::fromStdString(dir.file("tri.gltf")))) << qw.errors.join("\n").toStdString();
  EXPECT_EQ(qw.doc()->mesh().vertex_count(), 3);
  EXPECT_FALSE(qw.doc()->has_skeleton());
}

}  // namespace
}  // namespace zoo::ui
