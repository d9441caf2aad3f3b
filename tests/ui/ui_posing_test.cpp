// Posing in the document (no display: offscreen): rotation handles with the real rig (a rotation turns the
// joint's subtree about it; one undo step; undo gives back the pose), pose gestures (a drag on a joint that is
// no control point makes it one in the same step; Esc leaves nothing), auto-key, the unkeyed-pose marking and
// its recovery by undo after the playhead moved, keys with rotations, the pose tools (copy / paste / paste
// mirrored / reset / select mirror) and rotations in a saved project.
#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QUndoStack>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "ui_test_support.h"
#include "zoo/mesh_io.h"
#include "zoo/ui/document.h"
#include "zoo/ui/rig_controller.h"

namespace zoo::ui {
namespace {

using Eigen::AngleAxisd;
using Eigen::Quaterniond;

constexpr double kPi = std::numbers::pi;

/// The pillar with a rig built synchronously (a small mesh: about a second).
void load_rigged_pillar(Document& doc) {
  doc.reset_to_mesh(test::pillar_mesh(), QString(), UpAxis::Z);
  doc.rig_controller().set_synchronous_builds(true);
  doc.set_skeleton(test::pillar_skeleton());
  doc.undo_stack()->clear();
}

/// The zoo cow with its example skeleton (no rig: the pose tools are document data).
void load_cow(Document& doc) {
  doc.open_mesh_file(QString::fromStdString(zoo::test::zoo_mesh("cow")));
  doc.import_skeleton_file(QStringLiteral(ZOO_SOURCE_DIR "/examples/zoo/cow.txt"));
}

Vec3 joint(const Document& doc, int j) { return doc.posed_joints().row(j).transpose(); }

TEST(Rotation, TurningTheChestTurnsItsSubtreeAboutItAsOneUndoStep) {
  Document doc;
  load_rigged_pillar(doc);
  ASSERT_TRUE(doc.rig_controller().has_rig());
  const int chest = 2, head = 3, root = 0;
  // Pin the root so that the body stays; then rotate the chest by 60° about X.
  ASSERT_TRUE(doc.add_handle(root));
  const int before = doc.undo_stack()->count();
  const Vec3 chest0 = joint(doc, chest), head0 = joint(doc, head);
  const int key = doc.begin_pose_gesture(chest, "Rotate 'chest'");
  const Quaterniond q(AngleAxisd(kPi / 3, Vec3::UnitX()));
  ASSERT_TRUE(doc.rotate_joint(key, chest, q));
  ASSERT_TRUE(doc.rotate_joint(key, chest, q));  // the moves of one gesture merge
  doc.end_pose_gesture(true);
  EXPECT_EQ(doc.undo_stack()->count(), before + 1);
  EXPECT_TRUE(doc.is_handle(chest));  // the pivot became a control point in the same step
  ASSERT_TRUE(doc.has_rotation(chest));

  // The head (in the chest's subtree) went round the chest by the asked angle.
  const Vec3 a = head0 - chest0, b = joint(doc, head) - joint(doc, chest);
  const double angle = std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
  EXPECT_NEAR(angle, kPi / 3, 3.0 * kPi / 180)
      << "head moved from " << head0.transpose() << " to " << joint(doc, head).transpose();
  EXPECT_LT((joint(doc, chest) - chest0).norm(), 0.02);  // about the joint

  doc.undo_stack()->undo();
  EXPECT_FALSE(doc.has_rotation(chest));
  EXPECT_FALSE(doc.is_handle(chest));
  EXPECT_LT((joint(doc, head) - head0).norm(), 1e-6);
}

TEST(Rotation, ALeafCannotRotateAndSaysWhy) {
  Document doc;
  test::load_pillar(doc);
  QSignalSpy msg(&doc, &Document::message);
  EXPECT_FALSE(doc.rotate_joint(0, 3, Quaterniond::Identity()));  // head has no child bone
  ASSERT_GE(msg.count(), 1);
  EXPECT_TRUE(msg.last().at(0).toString().contains("chest")) << msg.last().at(0).toString().toStdString();
  QString why;
  EXPECT_TRUE(doc.can_rotate(2, &why));
  EXPECT_FALSE(doc.can_rotate(-1, &why));
  EXPECT_FALSE(why.isEmpty());
}

TEST(Gesture, ADragOnAJointThatIsNoControlPointMakesItOneInTheSameStep) {
  Document doc;
  test::load_pillar(doc);
  const int head = 3;
  ASSERT_FALSE(doc.is_handle(head));
  const int key = doc.begin_pose_gesture(head, "Move control point 'head'");
  ASSERT_TRUE(doc.drag_handle(key, head, Vec3(0.5, 0, 2.9)));
  ASSERT_TRUE(doc.drag_handle(key, head, Vec3(0.6, 0, 2.9)));
  doc.end_pose_gesture(true);
  EXPECT_EQ(doc.undo_stack()->count(), 1);
  EXPECT_TRUE(doc.is_handle(head));
  EXPECT_EQ(doc.handle_targets().at(head), Vec3(0.6, 0, 2.9));
  doc.undo_stack()->undo();
  EXPECT_FALSE(doc.is_handle(head));
}

TEST(Gesture, CancelledOrMotionlessGesturesLeaveNoStep) {
  Document doc;
  test::load_pillar(doc);
  doc.add_handle(3);
  const int n = doc.undo_stack()->count();
  int key = doc.begin_pose_gesture(3, "Move control point 'head'");
  doc.drag_handle(key, 3, Vec3(1, 0, 2.9));
  doc.end_pose_gesture(false);  // Esc
  EXPECT_EQ(doc.undo_stack()->count(), n);
  EXPECT_EQ(doc.handle_targets().at(3), doc.skeleton().joint(3).position);
  EXPECT_FALSE(doc.undo_stack()->canRedo());
  key = doc.begin_pose_gesture(3, "Move control point 'head'");
  doc.end_pose_gesture(true);  // nothing moved
  EXPECT_EQ(doc.undo_stack()->count(), n);
  key = doc.begin_pose_gesture(2, "Move control point 'chest'");
  doc.end_pose_gesture(false);  // the control point it made goes too
  EXPECT_FALSE(doc.is_handle(2));
  EXPECT_EQ(doc.undo_stack()->count(), n);
}

TEST(Gesture, TheSingleControlPointHintComesOnceForThatPoint) {
  Document doc;
  test::load_pillar(doc);
  QSignalSpy msg(&doc, &Document::message);
  auto drag = [&](int j, double x) {
    const int key = doc.begin_pose_gesture(j, "Move control point");
    doc.drag_handle(key, j, Vec3(x, 0, doc.skeleton().joint(j).position.z()));
    doc.end_pose_gesture(true);
  };
  auto hints = [&] {
    int n = 0;
    for (const QList<QVariant>& m : msg) n += m.at(0).toString().contains("whole animal");
    return n;
  };
  drag(3, 0.3);
  EXPECT_EQ(hints(), 1);  // the first drag with one control point
  drag(3, 0.5);
  drag(3, 0.6);
  EXPECT_EQ(hints(), 1);  // not again for the same point
  doc.add_handle(0);      // the root pinned: two control points, no hint
  drag(3, 0.7);
  EXPECT_EQ(hints(), 1);
  doc.remove_handle(0);  // back to the head alone: a new situation, said once more
  drag(3, 0.8);
  drag(3, 0.9);
  EXPECT_EQ(hints(), 2);
}

TEST(AutoKey, AGestureKeysPositionAndRotationAtTheCurrentFrameInTheSameStep) {
  Document doc;
  load_rigged_pillar(doc);
  doc.set_current_frame(7);
  doc.set_auto_key(true);
  const int key = doc.begin_pose_gesture(2, "Rotate 'chest'");
  ASSERT_TRUE(doc.rotate_joint(key, 2, Quaterniond(AngleAxisd(0.5, Vec3::UnitY()))));
  doc.end_pose_gesture(true);
  EXPECT_EQ(doc.undo_stack()->count(), 1);
  const int t = doc.track_of_joint(2);
  ASSERT_GE(t, 0);
  const AnimationTrack& tr = doc.clip().tracks[size_t(t)];
  ASSERT_EQ(tr.keys.size(), 1u);
  ASSERT_EQ(tr.rotation_keys.size(), 1u);
  EXPECT_EQ(tr.keys[0].frame, 7);
  EXPECT_EQ(tr.rotation_keys[0].frame, 7);
  EXPECT_LT(tr.rotation_keys[0].rotation.angularDistance(Quaterniond(AngleAxisd(0.5, Vec3::UnitY()))), 1e-12);
  EXPECT_TRUE(doc.unkeyed_tracks().empty());
  doc.undo_stack()->undo();
  EXPECT_EQ(doc.track_of_joint(2), -1);
  EXPECT_FALSE(doc.has_rotation(2));

  // Off: nothing is keyed.
  doc.set_auto_key(false);
  const int k2 = doc.begin_pose_gesture(3, "Move control point 'head'");
  doc.drag_handle(k2, 3, Vec3(0.4, 0, 2.9));
  doc.end_pose_gesture(true);
  EXPECT_EQ(doc.track_of_joint(3), -1);
}

TEST(Unkeyed, AChangedTrackIsMarkedAndLeavingTheFrameIsUndoable) {
  Document doc;
  test::load_pillar(doc);
  doc.add_handle(3);
  doc.set_current_frame(0);
  ASSERT_TRUE(doc.insert_key(true));
  doc.set_current_frame(10);
  int key = doc.begin_pose_gesture(3, "Move control point 'head'");
  doc.drag_handle(key, 3, Vec3(1, 0, 2.9));
  doc.end_pose_gesture(true);
  ASSERT_TRUE(doc.insert_key(true));  // keys at 0 (rest) and 10 (moved)
  doc.set_current_frame(5);
  EXPECT_TRUE(doc.unkeyed_tracks().empty());
  const Vec3 clip5 = doc.handle_targets().at(3);

  key = doc.begin_pose_gesture(3, "Move control point 'head'");
  doc.drag_handle(key, 3, Vec3(-1, 0, 2.9));
  doc.end_pose_gesture(true);
  EXPECT_EQ(doc.unkeyed_tracks(), std::set<int>{doc.track_of_joint(3)});

  // The playhead moves on: the clip poses frame 6; the unkeyed pose is one undo away.
  doc.set_current_frame(6);
  EXPECT_EQ(doc.current_frame(), 6);
  EXPECT_TRUE(doc.unkeyed_tracks().empty());
  EXPECT_NE(doc.handle_targets().at(3), Vec3(-1, 0, 2.9));
  doc.undo_stack()->undo();
  EXPECT_EQ(doc.current_frame(), 5);
  EXPECT_EQ(doc.handle_targets().at(3), Vec3(-1, 0, 2.9));
  doc.undo_stack()->undo();  // and before it, the clip's value
  EXPECT_LT((doc.handle_targets().at(3) - clip5).norm(), 1e-12);
}

TEST(Unkeyed, ARotationOnATrackWithoutRotationKeysIsHeldAtEveryFrame) {
  // The rotation channel of a track that keys positions only is not animated: a rotation made there is
  // held (as an untracked control point is), at every frame and in bake(): nothing is lost when the
  // playhead moves, so nothing is marked (Blender marks animated channels only).
  Document doc;
  load_rigged_pillar(doc);
  doc.add_handle(2);
  doc.set_current_frame(0);
  ASSERT_TRUE(doc.insert_key(true));
  doc.set_current_frame(10);
  ASSERT_TRUE(doc.insert_key(true));
  const Quaterniond q(AngleAxisd(0.4, Vec3::UnitX()));
  const int key = doc.begin_pose_gesture(2, "Rotate 'chest'");
  ASSERT_TRUE(doc.rotate_joint(key, 2, q));
  doc.end_pose_gesture(true);
  EXPECT_TRUE(doc.unkeyed_tracks().empty());
  const Vec3 head10 = joint(doc, 3);
  doc.set_current_frame(5);
  ASSERT_TRUE(doc.has_rotation(2));
  EXPECT_LT(doc.rotations().at(2).angularDistance(q), 1e-12);
  doc.set_current_frame(10);
  EXPECT_LT((joint(doc, 3) - head10).norm(), 1e-6);  // the same pose when it comes back
  // A rotation key makes the channel animated: a change there is then marked.
  doc.set_selected_joint(2);
  ASSERT_TRUE(doc.insert_key(false));
  ASSERT_EQ(doc.clip().tracks.at(size_t(doc.track_of_joint(2))).rotation_keys.size(), 1u);
  const int k2 = doc.begin_pose_gesture(2, "Rotate 'chest'");
  ASSERT_TRUE(doc.rotate_joint(k2, 2, Quaterniond(AngleAxisd(0.3, Vec3::UnitY()))));
  doc.end_pose_gesture(true);
  EXPECT_EQ(doc.unkeyed_tracks(), std::set<int>{doc.track_of_joint(2)});
}

TEST(Keys, IKeysTheRotationOfARotatedJoint) {
  Document doc;
  test::load_pillar(doc);
  const int key = doc.begin_pose_gesture(1, "Rotate 'spine'");
  ASSERT_TRUE(doc.rotate_joint(key, 1, Quaterniond(AngleAxisd(0.3, Vec3::UnitZ()))));
  doc.end_pose_gesture(true);
  doc.set_selected_joint(1);
  doc.set_current_frame(4);
  ASSERT_TRUE(doc.insert_key(false));
  const AnimationTrack& t = doc.clip().tracks.at(size_t(doc.track_of_joint(1)));
  ASSERT_EQ(t.rotation_keys.size(), 1u);
  EXPECT_EQ(t.rotation_keys[0].frame, 4);
  EXPECT_EQ(t.keys.size(), 1u);  // the pivot's position too
}

TEST(PoseTools, CopyPasteResetAndSelectMirrorOnTheCow) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  Document doc;
  load_cow(doc);
  const Skeleton& sk = doc.skeleton();
  int left = -1, right = -1;
  for (int j = 0; j < sk.joint_count() && left < 0; ++j)
    if (sk.joint(j).name.size() > 2 && sk.joint(j).name.ends_with(".L")) {
      left = j;
      right = sk.find(sk.joint(j).name.substr(0, sk.joint(j).name.size() - 2) + ".R");
    }
  ASSERT_GE(left, 0);
  ASSERT_GE(right, 0);
  const SymmetryPlane* plane = doc.symmetry_plane();
  ASSERT_NE(plane, nullptr);

  doc.set_selected_joint(left);
  EXPECT_TRUE(doc.select_mirror());
  EXPECT_EQ(doc.selected_joint(), doc.mirror_twin(left));

  const Vec3 moved = sk.joint(left).position + Vec3(0.05, 0.1, 0.02);
  const int key = doc.begin_pose_gesture(left, "Move");
  doc.drag_handle(key, left, moved);
  doc.end_pose_gesture(true);
  doc.set_selected_joint(left);
  EXPECT_EQ(doc.copy_pose(true), 1);
  const int steps = doc.undo_stack()->count();
  ASSERT_TRUE(doc.paste_pose(true));
  EXPECT_EQ(doc.undo_stack()->count(), steps + 1);
  const int twin = doc.mirror_twin(left);
  ASSERT_TRUE(doc.is_handle(twin));
  EXPECT_LT((doc.handle_targets().at(twin) - plane->reflect(moved)).norm(), 1e-12);

  ASSERT_TRUE(doc.reset_pose_of(false));
  for (const auto& [j, p] : doc.handle_targets()) EXPECT_EQ(p, sk.joint(j).position) << sk.joint(j).name;
  doc.undo_stack()->undo();
  EXPECT_LT((doc.handle_targets().at(twin) - plane->reflect(moved)).norm(), 1e-12);
}

TEST(PoseTools, PasteMirroredReflectsARotation) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  Document doc;
  load_cow(doc);
  const Skeleton& sk = doc.skeleton();
  int left = -1;
  for (int j = 0; j < sk.joint_count() && left < 0; ++j)
    if (sk.joint(j).name.ends_with(".L") && !sk.children(j).empty()) left = j;
  ASSERT_GE(left, 0);
  const SymmetryPlane* plane = doc.symmetry_plane();
  ASSERT_NE(plane, nullptr);
  const Quaterniond q(AngleAxisd(0.7, Vec3(0.3, 0.8, 0.2).normalized()));
  const int key = doc.begin_pose_gesture(left, "Rotate");
  ASSERT_TRUE(doc.rotate_joint(key, left, q));
  doc.end_pose_gesture(true);
  doc.set_selected_joint(left);
  doc.copy_pose(true);
  ASSERT_TRUE(doc.paste_pose(true));
  const int twin = doc.mirror_twin(left);
  ASSERT_TRUE(doc.has_rotation(twin));
  // Mirrored: M R M, so a vector v turned by R and reflected equals the reflected v turned by the twin's.
  const Eigen::Matrix3d M = Eigen::Matrix3d::Identity() - 2.0 * plane->normal * plane->normal.transpose();
  const Vec3 v(0.2, -0.5, 0.9);
  EXPECT_LT((M * (q * v) - doc.rotations().at(twin) * (M * v)).norm(), 1e-9);
}

TEST(OnionSkin, GhostsAreTheClipsPoseAtTheirFramesAndLeaveThePoseAlone) {
  Document doc;
  load_rigged_pillar(doc);
  doc.add_handle(0);
  doc.add_handle(3);
  doc.set_current_frame(0);
  ASSERT_TRUE(doc.insert_key(true));
  doc.set_current_frame(10);
  const int key = doc.begin_pose_gesture(3, "Move");
  doc.drag_handle(key, 3, Vec3(1.0, 0, 2.6));
  doc.end_pose_gesture(true);
  ASSERT_TRUE(doc.insert_key(true));
  doc.set_current_frame(5);
  EXPECT_TRUE(doc.onion_ghosts().empty());  // off

  DisplaySettings d = doc.display();
  d.onion_skin = true;
  d.onion_before = 2;
  d.onion_after = 2;
  d.onion_step = 2;
  doc.set_display(d);
  const Points pose = doc.posed_joints(), surface = doc.posed_vertices();
  const auto ghosts = doc.onion_ghosts();
  ASSERT_EQ(ghosts.size(), 4u);
  EXPECT_EQ(ghosts[0].offset, -4);
  EXPECT_EQ(ghosts[1].offset, -2);
  EXPECT_EQ(ghosts[2].offset, 2);
  EXPECT_EQ(ghosts[3].offset, 4);
  EXPECT_EQ(doc.posed_joints(), pose);  // the document's pose is untouched
  EXPECT_EQ(doc.posed_vertices(), surface);
  const Points ghost7 = *ghosts[2].joints;

  // The ghost at +2 is frame 7 as the clip poses it.
  doc.set_current_frame(7);
  EXPECT_LT((ghost7 - doc.posed_joints()).rowwise().norm().maxCoeff(), 1e-9) << ghost7 << "\n" << doc.posed_joints();
  EXPECT_GT((ghost7 - pose).rowwise().norm().maxCoeff(), 0.05);  // and not the current frame's pose
  // Near the clip's end only the ghosts inside the range are shown.
  doc.set_current_frame(47);
  EXPECT_EQ(doc.onion_ghosts().size(), 2u);
}

TEST(Project, RotationsAreSavedAndOpenedAgain) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  zoo::test::TempDir dir;
  Document doc;
  load_cow(doc);
  int j = -1;
  for (int k = 0; k < doc.joint_count() && j < 0; ++k)
    if (!doc.skeleton().children(k).empty() && doc.skeleton().joint(k).parent >= 0) j = k;
  const Quaterniond q(AngleAxisd(0.4, Vec3::UnitY()));
  const int key = doc.begin_pose_gesture(j, "Rotate");
  ASSERT_TRUE(doc.rotate_joint(key, j, q));
  doc.end_pose_gesture(true);
  EXPECT_TRUE(doc.unsaved_changes().contains("pose"));
  const QString path = QString::fromStdString(dir.file("r.zoo"));
  doc.save_project_file(path);
  Document again;
  again.open_project_file(path);
  ASSERT_TRUE(again.has_rotation(j));
  EXPECT_LT(again.rotations().at(j).angularDistance(q), 1e-12);
  EXPECT_TRUE(again.is_handle(j));
}

}  // namespace
}  // namespace zoo::ui
