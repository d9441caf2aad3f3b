// The document and every undo command kind: do / undo / redo / merge, signals, errors (no display needed).
#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QUndoStack>
#include <limits>

#include "ui_test_support.h"
#include "zoo/error.h"
#include "zoo/ui/camera.h"
#include "zoo/ui/commands.h"
#include "zoo/ui/document.h"
#include "zoo/ui/key_bindings.h"
#include "zoo/ui/viewport_tool.h"
#include "zoo/ui/picking.h"
#include "zoo/ui/surface_buffers.h"

namespace zoo::ui {
namespace {

using test::load_pillar;

Vec3 joint_pos(const Document& d, int j) { return d.posed_joints().row(j).transpose(); }

TEST(Document, StartsEmptyAndUnmodified) {
  Document doc;
  EXPECT_FALSE(doc.has_mesh());
  EXPECT_FALSE(doc.has_skeleton());
  EXPECT_FALSE(doc.is_modified());
  EXPECT_EQ(doc.selected_joint(), -1);
  EXPECT_EQ(doc.mouse_mode(), MouseMode::Camera);
  EXPECT_EQ(doc.axis(), Axis::None);
}

TEST(Document, ResetToMeshSetsTheRestPoseAndClearsHistory) {
  Document doc;
  test::ChangeSpy reset(doc);
  load_pillar(doc);
  EXPECT_GE(reset.count(DocumentChange::Reset), 1);
  EXPECT_EQ(doc.mesh().vertex_count(), test::pillar_mesh().vertex_count());
  EXPECT_EQ(doc.posed_vertices(), doc.mesh().V);
  EXPECT_EQ(doc.joint_count(), 5);
  EXPECT_EQ(doc.posed_joints(), doc.skeleton().positions());
  EXPECT_FALSE(doc.is_modified());
  EXPECT_EQ(doc.up_axis(), UpAxis::Z);
}

TEST(Document, InvalidMeshThrowsAndChangesNothing) {
  Document doc;
  load_pillar(doc);
  Mesh bad = test::pillar_mesh();
  bad.V(3, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(doc.reset_to_mesh(bad, "bad.off"), InvalidInput);
  EXPECT_TRUE(doc.has_skeleton());
  EXPECT_TRUE(doc.mesh().V.allFinite());
  Mesh empty;
  EXPECT_THROW(doc.reset_to_mesh(empty, "empty.off"), InvalidInput);
  EXPECT_EQ(doc.mesh().vertex_count(), test::pillar_mesh().vertex_count());
}

TEST(Document, OpenMeshFileErrorsNameTheFileAndChangeNothing) {
  zoo::test::TempDir dir;
  Document doc;
  load_pillar(doc);
  doc.add_handle(3);
  const int steps = doc.undo_stack()->count();
  try {
    doc.open_mesh_file(QString::fromStdString(dir.file("missing.off")));
    FAIL() << "no throw";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.off"), std::string::npos) << e.what();
  }
  const std::string broken = dir.file("broken.off");
  zoo::test::write_file(broken, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 nope\n3 0 1 2\n");
  try {
    doc.open_mesh_file(QString::fromStdString(broken));
    FAIL() << "no throw";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.off:5"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(doc.has_skeleton());
  EXPECT_TRUE(doc.is_handle(3));
  EXPECT_EQ(doc.undo_stack()->count(), steps);
}

TEST(Document, OpenMeshFileReadsAZooMesh) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  Document doc;
  doc.open_mesh_file(QString::fromStdString(zoo::test::zoo_mesh("cow")));
  EXPECT_EQ(doc.mesh().vertex_count(), 2904);
  EXPECT_EQ(doc.display_name(), "cow.off");
  EXPECT_FALSE(doc.is_modified());
}

// ---- SetSkeleton -----------------------------------------------------------------------------------------

TEST(SetSkeletonCommand, DoUndoRedo) {
  Document doc;
  load_pillar(doc, false);
  test::ChangeSpy skel(doc);
  doc.set_skeleton(test::pillar_skeleton(), "pillar.txt");
  EXPECT_EQ(skel.count(DocumentChange::Skeleton), 1);
  EXPECT_TRUE(doc.has_skeleton());
  EXPECT_TRUE(doc.is_modified());
  EXPECT_EQ(doc.undo_stack()->count(), 1);
  EXPECT_EQ(doc.skeleton_path(), "pillar.txt");
  doc.undo_stack()->undo();
  EXPECT_FALSE(doc.has_skeleton());
  EXPECT_EQ(doc.posed_joints().rows(), 0);
  EXPECT_FALSE(doc.is_modified());
  doc.undo_stack()->redo();
  EXPECT_TRUE(doc.has_skeleton());
  EXPECT_EQ(doc.joint_count(), 5);
  EXPECT_EQ(skel.count(DocumentChange::Skeleton), 3);
}

TEST(SetSkeletonCommand, ReplacingClearsHandlesAndUndoBringsThemBack) {
  Document doc;
  load_pillar(doc);
  doc.add_handle(3);
  const int key = doc.begin_drag();
  doc.drag_handle(key, 3, Vec3(0.5, 0, 2.9));
  doc.end_drag();
  std::vector<Joint> js = test::pillar_skeleton().joints();
  js.pop_back();  // a 4-joint skeleton
  doc.set_skeleton(Skeleton(js));
  EXPECT_EQ(doc.joint_count(), 4);
  EXPECT_TRUE(doc.handle_targets().empty());
  doc.undo_stack()->undo();
  EXPECT_EQ(doc.joint_count(), 5);
  ASSERT_TRUE(doc.is_handle(3));
  EXPECT_TRUE(joint_pos(doc, 3).isApprox(Vec3(0.5, 0, 2.9)));
}

TEST(SetSkeletonCommand, ASkeletonFarOutsideTheMeshIsRejected) {
  Document doc;
  load_pillar(doc, false);
  std::vector<Joint> js = test::pillar_skeleton().joints();
  for (auto& j : js) j.position *= 100.0;  // centimetres for a mesh in metres
  try {
    doc.set_skeleton(Skeleton(js), "cm.txt");
    FAIL() << "no throw";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("cm.txt"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(doc.has_skeleton());
  EXPECT_EQ(doc.undo_stack()->count(), 0);
}

TEST(SetSkeletonCommand, ImportFileAndParseErrors) {
  zoo::test::TempDir dir;
  Document doc;
  load_pillar(doc, false);
  const std::string good = dir.file("pillar.txt");
  zoo::test::write_file(good, test::pillar_skeleton_text());
  doc.import_skeleton_file(QString::fromStdString(good));
  EXPECT_EQ(doc.joint_count(), 5);
  EXPECT_EQ(doc.skeleton().joint(4).name, "arm");
  const std::string bad = dir.file("bad.txt");
  zoo::test::write_file(bad, "0 root 0 0 0\n1 spine 0 0 1 nowhere\n");
  try {
    doc.import_skeleton_file(QString::fromStdString(bad));
    FAIL() << "no throw";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.txt:2"), std::string::npos) << e.what();
  }
  EXPECT_EQ(doc.joint_count(), 5);
  EXPECT_EQ(doc.undo_stack()->count(), 1);
}

// ---- ChangeHandleTargets: C, R and drags ---------------------------------------------------------------

TEST(ChangeHandleTargets, AddHandleDoUndoRedo) {
  Document doc;
  load_pillar(doc);
  test::ChangeSpy handles(doc);
  EXPECT_TRUE(doc.add_handle(3));
  EXPECT_TRUE(doc.is_handle(3));
  EXPECT_EQ(handles.count(DocumentChange::Handles), 1);
  EXPECT_TRUE(doc.handle_targets().at(3).isApprox(Vec3(0, 0, 2.9)));
  EXPECT_EQ(doc.undo_stack()->undoText().toStdString(), "Add control point 'head'");
  EXPECT_FALSE(doc.add_handle(3));  // already one: nothing pushed
  EXPECT_FALSE(doc.add_handle(-1));
  EXPECT_FALSE(doc.add_handle(99));
  EXPECT_EQ(doc.undo_stack()->count(), 1);
  doc.undo_stack()->undo();
  EXPECT_FALSE(doc.is_handle(3));
  EXPECT_EQ(handles.count(DocumentChange::Handles), 2);
  doc.undo_stack()->redo();
  EXPECT_TRUE(doc.is_handle(3));
}

TEST(ChangeHandleTargets, RemoveHandleRestoresItsTargetOnUndo) {
  Document doc;
  load_pillar(doc);
  doc.add_handle(3);
  const int key = doc.begin_drag();
  doc.drag_handle(key, 3, Vec3(0.4, 0.1, 2.8));
  doc.end_drag();
  EXPECT_FALSE(doc.remove_handle(2));  // not a handle
  EXPECT_TRUE(doc.remove_handle(3));
  EXPECT_FALSE(doc.is_handle(3));
  // The stand-in engine lets a freed joint go back to rest.
  EXPECT_TRUE(joint_pos(doc, 3).isApprox(Vec3(0, 0, 2.9)));
  doc.undo_stack()->undo();
  ASSERT_TRUE(doc.is_handle(3));
  EXPECT_TRUE(doc.handle_targets().at(3).isApprox(Vec3(0.4, 0.1, 2.8)));
  EXPECT_TRUE(joint_pos(doc, 3).isApprox(Vec3(0.4, 0.1, 2.8)));
  doc.undo_stack()->redo();
  EXPECT_FALSE(doc.is_handle(3));
}

TEST(ChangeHandleTargets, AWholeDragIsOneUndoStep) {
  Document doc;
  load_pillar(doc);
  doc.add_handle(3);
  const int before = doc.undo_stack()->count();
  test::ChangeSpy pose(doc);
  const int key = doc.begin_drag();
  for (int i = 1; i <= 50; ++i) ASSERT_TRUE(doc.drag_handle(key, 3, Vec3(0.01 * i, 0, 2.9)));
  doc.end_drag();
  EXPECT_EQ(pose.count(DocumentChange::Pose), 50);
  EXPECT_EQ(doc.undo_stack()->count(), before + 1);
  EXPECT_TRUE(joint_pos(doc, 3).isApprox(Vec3(0.5, 0, 2.9)));
  EXPECT_TRUE(joint_pos(doc, 2).isApprox(Vec3(0, 0, 2.0)));  // only the dragged joint moves
  EXPECT_EQ(doc.undo_stack()->undoText().toStdString(), "Move control point 'head'");
  doc.undo_stack()->undo();
  EXPECT_TRUE(joint_pos(doc, 3).isApprox(Vec3(0, 0, 2.9)));
  EXPECT_TRUE(doc.is_handle(3));
  doc.undo_stack()->redo();
  EXPECT_TRUE(joint_pos(doc, 3).isApprox(Vec3(0.5, 0, 2.9)));
}

TEST(ChangeHandleTargets, TwoDragsAreTwoStepsAndDifferentKindsDoNotMerge) {
  Document doc;
  load_pillar(doc);
  doc.add_handle(3);
  doc.add_handle(4);
  const int base = doc.undo_stack()->count();
  int k = doc.begin_drag();
  doc.drag_handle(k, 3, Vec3(0.1, 0, 2.9));
  doc.drag_handle(k, 3, Vec3(0.2, 0, 2.9));
  doc.end_drag();
  k = doc.begin_drag();
  doc.drag_handle(k, 4, Vec3(0.25, 0, 2.3));
  doc.end_drag();
  EXPECT_EQ(doc.undo_stack()->count(), base + 2);
  doc.undo_stack()->undo();
  EXPECT_TRUE(joint_pos(doc, 4).isApprox(Vec3(0.2, 0, 2.3)));
  EXPECT_TRUE(joint_pos(doc, 3).isApprox(Vec3(0.2, 0, 2.9)));
  doc.undo_stack()->undo();
  EXPECT_TRUE(joint_pos(doc, 3).isApprox(Vec3(0, 0, 2.9)));
  // An add (merge key 0) never merges into a drag of the same command kind.
  k = doc.begin_drag();
  doc.drag_handle(k, 3, Vec3(0.3, 0, 2.9));
  doc.add_handle(2);
  doc.drag_handle(k, 3, Vec3(0.35, 0, 2.9));
  doc.end_drag();
  EXPECT_EQ(doc.undo_stack()->count(), base + 3);
}

TEST(ChangeHandleTargets, ADragBackToItsStartLeavesNoStep) {
  Document doc;
  load_pillar(doc);
  doc.add_handle(3);
  const int base = doc.undo_stack()->count();
  const Vec3 start = joint_pos(doc, 3);
  const int k = doc.begin_drag();
  doc.drag_handle(k, 3, Vec3(0.3, 0, 2.9));
  doc.drag_handle(k, 3, start);
  doc.end_drag();
  EXPECT_EQ(doc.undo_stack()->count(), base);  // obsolete: dropped
  EXPECT_TRUE(joint_pos(doc, 3).isApprox(start));
}

TEST(ChangeHandleTargets, NoMergeIntoTheSavedState) {
  Document doc;
  load_pillar(doc);
  doc.add_handle(3);
  int k = doc.begin_drag();
  doc.drag_handle(k, 3, Vec3(0.1, 0, 2.9));
  doc.undo_stack()->setClean();  // "saved" mid-drag
  doc.drag_handle(k, 3, Vec3(0.2, 0, 2.9));
  doc.end_drag();
  EXPECT_TRUE(doc.is_modified());
  doc.undo_stack()->undo();
  EXPECT_FALSE(doc.is_modified());
  EXPECT_TRUE(joint_pos(doc, 3).isApprox(Vec3(0.1, 0, 2.9)));
}

TEST(ChangeHandleTargets, RejectsNonHandlesAndNonFiniteTargets) {
  Document doc;
  load_pillar(doc);
  const int k = doc.begin_drag();
  EXPECT_FALSE(doc.drag_handle(k, 3, Vec3(1, 0, 0)));  // not a handle
  doc.add_handle(3);
  EXPECT_FALSE(doc.drag_handle(k, 3, Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0)));
  EXPECT_FALSE(doc.drag_handle(k, 3, Vec3(std::numeric_limits<double>::infinity(), 0, 0)));
  EXPECT_TRUE(doc.posed_joints().allFinite());
  EXPECT_EQ(doc.undo_stack()->count(), 1);
}

TEST(ChangeHandleTargets, GenericCommandMergesOnlySameKindAndKey) {
  Document doc;
  load_pillar(doc);
  HandleTargets t1{{1, Vec3(0, 0, 1)}}, t2{{1, Vec3(0.1, 0, 1)}};
  ChangeHandleTargets a(&doc, "a", t1, 7), b(&doc, "b", t2, 7), c(&doc, "c", t2, 8), d(&doc, "d", t2, 0);
  ChangeUpAxis up(&doc, UpAxis::Y);
  EXPECT_EQ(a.id(), kChangeHandleTargetsId);
  EXPECT_EQ(d.id(), -1);
  EXPECT_FALSE(a.mergeWith(&c));
  EXPECT_FALSE(a.mergeWith(&d));
  EXPECT_FALSE(a.mergeWith(&up));
  EXPECT_TRUE(a.mergeWith(&b));
  EXPECT_EQ(a.new_value(), t2);
  EXPECT_EQ(a.text(), "b");
}

// ---- ChangeUpAxis ----------------------------------------------------------------------------------------

TEST(ChangeUpAxis, DoUndoRedo) {
  Document doc;
  load_pillar(doc);
  test::ChangeSpy up(doc);
  doc.set_up_axis(UpAxis::Y);
  EXPECT_EQ(doc.up_axis(), UpAxis::Y);
  EXPECT_TRUE(doc.is_modified());
  doc.set_up_axis(UpAxis::Y);  // no change: nothing pushed
  EXPECT_EQ(doc.undo_stack()->count(), 1);
  doc.undo_stack()->undo();
  EXPECT_EQ(doc.up_axis(), UpAxis::Z);
  doc.undo_stack()->redo();
  EXPECT_EQ(doc.up_axis(), UpAxis::Y);
  EXPECT_EQ(up.count(DocumentChange::UpAxis), 3);
}

// ---- view state ------------------------------------------------------------------------------------------

TEST(ViewState, TogglesSignalAndNeverMarkModified) {
  Document doc;
  load_pillar(doc);
  QSignalSpy display(&doc, &Document::displayChanged), mode(&doc, &Document::mouseModeChanged),
      axis(&doc, &Document::axisChanged), sel(&doc, &Document::selectionChanged);
  doc.toggle_surface();
  EXPECT_FALSE(doc.display().show_surface);
  doc.toggle_transparent();  // T on a hidden surface shows it see-through
  EXPECT_TRUE(doc.display().transparent);
  EXPECT_TRUE(doc.display().show_surface);
  doc.toggle_wireframe();
  doc.toggle_skeleton();
  doc.toggle_grid();
  EXPECT_EQ(display.count(), 5);
  doc.toggle_mouse_mode();
  EXPECT_EQ(doc.mouse_mode(), MouseMode::Point);
  doc.toggle_mouse_mode();
  EXPECT_EQ(doc.mouse_mode(), MouseMode::Camera);
  EXPECT_EQ(mode.count(), 2);
  doc.toggle_axis(Axis::X);
  EXPECT_EQ(doc.axis(), Axis::X);
  doc.toggle_axis(Axis::Y);
  EXPECT_EQ(doc.axis(), Axis::Y);
  doc.toggle_axis(Axis::Y);
  EXPECT_EQ(doc.axis(), Axis::None);
  EXPECT_EQ(axis.count(), 3);
  doc.set_selected_joint(2);
  doc.set_selected_joint(2);
  doc.set_selected_joint(77);  // out of range: cleared
  EXPECT_EQ(doc.selected_joint(), -1);
  EXPECT_EQ(sel.count(), 2);
  EXPECT_FALSE(doc.is_modified());
  EXPECT_EQ(doc.undo_stack()->count(), 0);
}

TEST(ViewState, AddAndRemoveWithoutSelectionExplainThemselves) {
  Document doc;
  load_pillar(doc);
  QSignalSpy msg(&doc, &Document::message);
  EXPECT_FALSE(doc.add_handle(doc.selected_joint()));
  EXPECT_FALSE(doc.remove_handle(doc.selected_joint()));
  EXPECT_EQ(msg.count(), 2);
  EXPECT_TRUE(msg.at(0).at(0).toString().contains("C"));
}

// ---- the change event ------------------------------------------------------------------------------------

TEST(DocumentChange, EachChangeIsAnnouncedOnceWithWhatItTouchedAndWhichJoint) {
  Document doc;
  load_pillar(doc);
  test::ChangeSpy spy(doc);
  doc.add_handle(3);
  ASSERT_EQ(spy.events.size(), 1u);
  EXPECT_EQ(spy.events[0].parts, unsigned(DocumentChange::Handles | DocumentChange::Pose));
  EXPECT_EQ(spy.events[0].joint, 3);
  const int k = doc.begin_drag();
  doc.drag_handle(k, 3, Vec3(0.2, 0, 2.9));
  ASSERT_EQ(spy.events.size(), 2u);
  EXPECT_EQ(spy.events[1].parts, unsigned(DocumentChange::Pose));  // the handle set stayed
  EXPECT_EQ(spy.events[1].joint, 3);
  doc.end_drag();
  doc.add_handle(1);
  doc.undo_stack()->undo();  // an undo is announced like the edit
  ASSERT_EQ(spy.events.size(), 4u);
  EXPECT_EQ(spy.events[3].parts, unsigned(DocumentChange::Handles | DocumentChange::Pose));
  EXPECT_EQ(spy.events[3].joint, 1);
  doc.set_skeleton(test::pillar_skeleton());
  EXPECT_EQ(spy.events.back().parts,
            unsigned(DocumentChange::Skeleton | DocumentChange::Handles | DocumentChange::Pose));
  EXPECT_EQ(spy.events.back().joint, -1);
  const size_t before = spy.events.size();
  doc.reset_to_mesh(test::pillar_mesh(), QString(), UpAxis::Z);
  ASSERT_EQ(spy.events.size(), before + 1);  // a reset is one change with every part
  EXPECT_EQ(spy.events.back().parts, DocumentChange::kEverything);
}

TEST(DocumentChange, TheChangedJointOfTwoMapsIsTheOnlyOneThatDiffers) {
  const auto eq = [](double a, double b) { return a == b; };
  const std::map<int, double> a{{1, 1.0}, {4, 2.0}};
  EXPECT_EQ(only_changed_joint(a, a, eq), -1);
  EXPECT_EQ(only_changed_joint(a, std::map<int, double>{{1, 1.0}, {4, 3.0}}, eq), 4);
  EXPECT_EQ(only_changed_joint(a, std::map<int, double>{{1, 1.0}}, eq), 4);
  EXPECT_EQ(only_changed_joint(a, std::map<int, double>{{0, 0.0}, {1, 1.0}, {4, 2.0}}, eq), 0);
  EXPECT_EQ(only_changed_joint(a, std::map<int, double>{{1, 5.0}, {4, 3.0}}, eq), -1);
  EXPECT_EQ(only_changed_joint(std::map<int, double>{}, std::map<int, double>{{7, 1.0}}, eq), 7);
}

// ---- the rig controller ----------------------------------------------------------------------------------

TEST(RigController, WithoutARigTheHandlesFollowAndTheSurfaceStays) {
  Document doc;
  load_pillar(doc);
  ASSERT_FALSE(doc.rig_controller().has_rig());
  doc.add_handle(1);
  doc.add_handle(3);
  const int k = doc.begin_drag();
  doc.drag_handle(k, 1, Vec3(0.1, 0.2, 1.0));
  EXPECT_TRUE(joint_pos(doc, 1).isApprox(Vec3(0.1, 0.2, 1.0)));
  EXPECT_TRUE(joint_pos(doc, 3).isApprox(Vec3(0, 0, 2.9)));
  EXPECT_TRUE(joint_pos(doc, 0).isApprox(Vec3(0, 0, 0.1)));
  EXPECT_EQ(doc.posed_vertices(), doc.mesh().V);
  EXPECT_FALSE(doc.last_pose_stats().surface_changed);
}

TEST(RigController, AnInstalledRigDrivesTheSurfaceUntilTheSkeletonChanges) {
  Document doc;
  load_pillar(doc);
  ASSERT_TRUE(doc.rig_controller().install(std::make_shared<Rig>(Rig::build(doc.mesh(), doc.skeleton()))));
  test::ChangeSpy pose(doc);
  doc.add_handle(3);
  const int k = doc.begin_drag();
  doc.drag_handle(k, 3, Vec3(0.3, 0, 2.9));
  doc.end_drag();
  ASSERT_EQ(pose.count(DocumentChange::Pose), 2);
  EXPECT_TRUE(pose.with(DocumentChange::Pose)[1].surface);  // surface changed
  // The top ring (z = 3) follows the held head towards +x.
  int top = 0;
  for (int v = 0; v < doc.mesh().vertex_count(); ++v)
    if (doc.mesh().V(v, 2) > doc.mesh().V(top, 2)) top = v;
  EXPECT_GT(doc.posed_vertices()(top, 0) - doc.mesh().V(top, 0), 0.15);
  doc.undo_stack()->undo();
  EXPECT_TRUE(doc.posed_vertices().isApprox(doc.mesh().V));
  // The same skeleton again: the rig still fits and stays; another one: the rig is dropped.
  const std::uint64_t generation = doc.rig_generation();
  doc.set_skeleton(test::pillar_skeleton());
  EXPECT_NE(doc.rig_in_use(), nullptr);
  EXPECT_NE(doc.rig_generation(), generation);  // a reset is a new generation even when the rig stays
  std::vector<Joint> joints = doc.skeleton().joints();
  joints[2].position.z() -= 0.5;
  doc.set_skeleton(Skeleton(joints));
  EXPECT_EQ(doc.rig_in_use(), nullptr);
  EXPECT_FALSE(doc.rig_controller().has_rig());
}

// ---- camera, picking, dragging math ----------------------------------------------------------------------

TEST(OrbitCamera, ProjectAndRayAgree) {
  OrbitCamera cam;
  cam.set_up_axis(UpAxis::Z);
  cam.frame(Vec3(0, 0, 1.5), 1.6);
  const Vec3 p(0.2, -0.1, 2.0);
  Eigen::Vector2d px;
  ASSERT_TRUE(cam.project(p, 800, 600, &px));
  const Ray r = cam.ray(px.x(), px.y(), 800, 600);
  const Vec3 q = r.origin + r.direction.dot(p - r.origin) * r.direction;  // closest point on the ray
  EXPECT_LT((q - p).norm(), 1e-9);
  // The target projects to the centre; the view matrix maps the eye to the origin.
  ASSERT_TRUE(cam.project(cam.target(), 800, 600, &px));
  EXPECT_NEAR(px.x(), 400, 1e-9);
  EXPECT_NEAR(px.y(), 300, 1e-9);
  const Eigen::Vector4d e = cam.view() * cam.eye().homogeneous();
  EXPECT_LT(e.head<3>().norm(), 1e-9);
  // Orbit keeps the distance; the world up stays up on screen.
  const double d = cam.distance();
  cam.orbit(120, -40);
  EXPECT_NEAR((cam.eye() - cam.target()).norm(), d, 1e-9);
  EXPECT_GT(cam.up().dot(Vec3::UnitZ()), 0.0);
  cam.zoom(3);
  EXPECT_LT(cam.distance(), d);
}

TEST(OrbitCamera, ProjectionMatchesProjectFunction) {
  OrbitCamera cam;
  cam.frame(Vec3(1, 2, 3), 2.0);
  cam.orbit(33, 12);
  const Vec3 p(1.5, 2.5, 2.0);
  Eigen::Vector2d px;
  ASSERT_TRUE(cam.project(p, 640, 480, &px));
  const Eigen::Vector4d clip = cam.projection(640.0 / 480.0) * cam.view() * p.homogeneous();
  const double x = (clip.x() / clip.w() + 1) * 0.5 * 640, y = (1 - clip.y() / clip.w()) * 0.5 * 480;
  EXPECT_NEAR(x, px.x(), 1e-6);
  EXPECT_NEAR(y, px.y(), 1e-6);
  EXPECT_GT(clip.z() / clip.w(), -1.0);
  EXPECT_LT(clip.z() / clip.w(), 1.0);
}

TEST(Picking, NearestJointWithinEightPixels) {
  OrbitCamera cam;
  cam.set_up_axis(UpAxis::Z);
  cam.frame(Vec3(0, 0, 1.5), 1.6);
  const Points J = test::pillar_skeleton().positions();
  for (int j = 0; j < J.rows(); ++j) {
    Eigen::Vector2d px;
    ASSERT_TRUE(cam.project(J.row(j).transpose(), 800, 600, &px));
    EXPECT_EQ(pick_joint(J, cam, 800, 600, px + Eigen::Vector2d(3, -2)), j);
  }
  Eigen::Vector2d head;
  cam.project(J.row(3).transpose(), 800, 600, &head);
  EXPECT_EQ(pick_joint(J, cam, 800, 600, head + Eigen::Vector2d(0, -12)), -1);  // 12 px away: nothing
  EXPECT_EQ(pick_joint(J, cam, 800, 600, Eigen::Vector2d(5, 5)), -1);
}

TEST(DragConstraint, FreeDragStaysInTheViewPlaneAndAxisDragOnTheAxis) {
  OrbitCamera cam;
  cam.set_up_axis(UpAxis::Z);
  cam.frame(Vec3(0, 0, 1.5), 1.6);
  const Vec3 a(0, 0, 2.9);
  Eigen::Vector2d press;
  ASSERT_TRUE(cam.project(a, 800, 600, &press));
  press += Eigen::Vector2d(2, 1);  // grabbed slightly off-centre: the point must not jump
  DragConstraint free(a, Axis::None, cam, 800, 600, press);
  auto t0 = free.target(cam, 800, 600, press);
  ASSERT_TRUE(t0);
  EXPECT_LT((*t0 - a).norm(), 1e-9);
  auto t = free.target(cam, 800, 600, press + Eigen::Vector2d(40, -25));
  ASSERT_TRUE(t);
  EXPECT_NEAR((*t - a).dot(cam.forward()), 0.0, 1e-9);
  Eigen::Vector2d px;
  cam.project(*t, 800, 600, &px);
  EXPECT_LT((px - (press + Eigen::Vector2d(40, -25) - Eigen::Vector2d(2, 1))).norm(), 1e-6);

  for (Axis ax : {Axis::X, Axis::Y, Axis::Z}) {
    DragConstraint line(a, ax, cam, 800, 600, press);
    auto u = line.target(cam, 800, 600, press + Eigen::Vector2d(30, 20));
    ASSERT_TRUE(u) << to_string(ax).toStdString();
    const int k = ax == Axis::X ? 0 : ax == Axis::Y ? 1 : 2;
    for (int c = 0; c < 3; ++c)
      if (c != k) {
        EXPECT_NEAR((*u)(c), a(c), 1e-9) << "axis " << k << " coordinate " << c;
      }
    EXPECT_GT(std::abs((*u)(k)-a(k)), 1e-3);
  }
}

TEST(DragConstraint, AnAxisPointingAtTheCameraGivesNoTarget) {
  OrbitCamera cam;
  cam.set_up_axis(UpAxis::Y);
  cam.frame(Vec3::Zero(), 1.0);
  cam.set_orbit(0, 0);  // looking down −Z
  DragConstraint line(Vec3::Zero(), Axis::Z, cam, 400, 400, Eigen::Vector2d(200, 200));
  EXPECT_FALSE(line.target(cam, 400, 400, Eigen::Vector2d(230, 210)));
}

// ---- surface upload buffers ------------------------------------------------------------------------------

TEST(SurfaceBuffers, PositionsAndOutwardUnitNormals) {
  const Mesh s = make_sphere(2.0, 24, 48);
  SurfaceBuffers b;
  b.set_topology(s.F, s.vertex_count());
  b.update(s.V);
  ASSERT_EQ(b.positions().size(), 3u * s.vertex_count());
  ASSERT_EQ(b.indices().size(), 3u * s.face_count());
  double worst = 1;
  for (int v = 0; v < s.vertex_count(); ++v) {
    const Eigen::Vector3f p(&b.positions()[3 * v]), n(&b.normals()[3 * v]);
    EXPECT_NEAR((p.cast<double>() - s.V.row(v).transpose()).norm(), 0.0, 1e-6);
    EXPECT_NEAR(n.norm(), 1.0f, 1e-5f);
    worst = std::min(worst, double(n.dot(p.normalized())));
  }
  EXPECT_GT(worst, 0.98);
  // A moved surface updates in place; NaN input becomes 0, never NaN.
  Points V = s.V * 0.5;
  V(0, 0) = std::numeric_limits<double>::quiet_NaN();
  const float* before = b.positions().data();
  b.update(V);
  EXPECT_EQ(b.positions().data(), before);  // no reallocation
  EXPECT_EQ(b.positions()[0], 0.f);
  for (float x : b.normals()) ASSERT_TRUE(std::isfinite(x));
}

// Recovered work is unsaved but has nothing to undo: no empty "Recovered work" step on the stack.
TEST(Document, MarkModifiedLeavesNoUndoStep) {
  Document d;
  test::load_pillar(d);
  QSignalSpy modified(&d, &Document::modifiedChanged);
  d.mark_modified();
  EXPECT_TRUE(d.is_modified());
  EXPECT_EQ(d.undo_stack()->count(), 0);
  EXPECT_FALSE(d.undo_stack()->canUndo());
  ASSERT_EQ(modified.count(), 1);
  EXPECT_TRUE(modified.at(0).at(0).toBool());
  // An edit undone again returns to the recovered state: still unsaved.
  d.set_selected_joint(2);
  ASSERT_TRUE(d.add_handle(2));
  d.undo_stack()->undo();
  EXPECT_TRUE(d.is_modified());
  // A new document is unmodified.
  test::load_pillar(d);
  EXPECT_FALSE(d.is_modified());
}

// The viewport's tool manager: a press is offered to the tools by priority and the first that takes it
// gets the moves until the release of that button; a second button meanwhile is ignored; Esc cancels the
// gesture (its release then belongs to nobody); a tool added later with a higher priority wins.
struct ScriptTool final : ViewportTool {
  ScriptTool(std::string n, bool takes, std::vector<std::string>* events)
      : ViewportTool(nullptr), name_(std::move(n)), takes_(takes), log_(events) {}
  const char* name() const override { return name_.c_str(); }
  bool press(const ToolEvent&) override {
    log_->push_back(name_ + ":offered");
    return takes_;
  }
  void move(const ToolEvent&) override { log_->push_back(name_ + ":move"); }
  void release(const ToolEvent&) override { log_->push_back(name_ + ":release"); }
  bool cancel() override {
    log_->push_back(name_ + ":cancel");
    return true;
  }
  std::string name_;
  bool takes_;
  std::vector<std::string>* log_;
};

TEST(ToolManager, OffersAPressByPriorityAndKeepsTheGestureWithOneTool) {
  std::vector<std::string> events;
  ToolManager m;
  m.add(std::make_unique<ScriptTool>("camera", true, &events), 0);
  m.add(std::make_unique<ScriptTool>("pose", false, &events), 100);
  const ToolEvent left{QPointF(1, 1), Qt::LeftButton}, right{QPointF(1, 1), Qt::RightButton};
  m.press(left);
  EXPECT_EQ(events, (std::vector<std::string>{"pose:offered", "camera:offered"}));
  ASSERT_NE(m.active(), nullptr);
  EXPECT_STREQ(m.active()->name(), "camera");
  m.press(right);  // ignored during the gesture
  EXPECT_TRUE(m.move(left));
  m.release(right);  // not the gesture's button
  EXPECT_NE(m.active(), nullptr);
  m.release(left);
  EXPECT_EQ(m.active(), nullptr);
  EXPECT_FALSE(m.move(left));  // no gesture: hover is the viewport's
  EXPECT_EQ(events, (std::vector<std::string>{"pose:offered", "camera:offered", "camera:move", "camera:release"}));

  // A tool added later (a rotate gizmo) above the others takes the press; Esc cancels it.
  events.clear();
  m.add(std::make_unique<ScriptTool>("rotate", true, &events), 500);
  m.press(left);
  EXPECT_STREQ(m.active()->name(), "rotate");
  EXPECT_TRUE(m.cancel());
  EXPECT_EQ(m.active(), nullptr);
  m.release(left);
  EXPECT_EQ(events, (std::vector<std::string>{"rotate:offered", "rotate:cancel"}));
  EXPECT_FALSE(m.cancel());  // nothing to cancel
  EXPECT_NE(m.find<ScriptTool>(), nullptr);
}

TEST(KeyBindings, ListTheOriginalsTable1Exactly) {
  std::vector<QString> original;
  for (const auto& k : key_bindings())
    if (k.original) original.push_back(k.input);
  const std::vector<QString> table1 = {"Mouse click", "Mouse move (left drag)", "B", "C", "M", "R", "T", "X / Y / Z"};
  EXPECT_EQ(original, table1);
}

}  // namespace
}  // namespace zoo::ui
