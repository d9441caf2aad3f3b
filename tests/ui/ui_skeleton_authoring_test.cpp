// Skeleton authoring in the editor (issue: from a bare mesh to a skeleton): the first joint on a bare mesh,
// children, subdivide / dissolve / delete subtree, X-mirror editing, Symmetrize, templates and the
// skeleton-against-mesh check — each one undo step. The document-level flows; ui_viewport_test clicks them.
#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QUndoStack>

#include "ui_test_support.h"
#include "zoo/primitives.h"
#include "zoo/ui/document.h"
#include "zoo/ui/gait_dialog.h"
#include <QComboBox>
#include <QSpinBox>

namespace zoo::ui {
namespace {

// A body symmetric only about the plane x = 0 (Y up): a box tapered towards +Z (the head end), longest
// along Z, so the default forward is +Z and the animal's left (up × forward) is +X.
Mesh tapered_body() {
  Mesh m = make_box(Vec3(1.0, 1.0, 3.0), 4);
  for (int v = 0; v < m.vertex_count(); ++v) {
    const double s = 1.0 - 0.25 * m.V(v, 2);  // z in [-1.5, 1.5]: wider at the tail
    m.V(v, 0) *= s;
    m.V(v, 1) *= s;
  }
  return m;
}

struct Authoring : ::testing::Test {
  Document doc;
  QStringList messages;
  void SetUp() override {
    doc.reset_to_mesh(tapered_body(), QString(), UpAxis::Y);
    QObject::connect(&doc, &Document::message, [this](const QString& m) { messages << m; });
  }
  int steps() const { return doc.undo_stack()->count(); }
  const Joint& joint(const char* name) const {
    const int j = doc.skeleton().find(name);
    EXPECT_GE(j, 0) << name;
    return doc.skeleton().joint(std::max(j, 0));
  }
};

TEST_F(Authoring, FromABareMeshTheFirstClickIsTheRootAndThenChildren) {
  ASSERT_FALSE(doc.has_skeleton());
  EXPECT_EQ(doc.forward_axis(), 4);  // +Z: the longest horizontal extent
  EXPECT_EQ(doc.add_joint_at(Vec3(0, 0, -1)), 0);
  ASSERT_TRUE(doc.has_skeleton());
  EXPECT_EQ(doc.skeleton().joint_count(), 1);
  EXPECT_EQ(doc.selected_joint(), 0);
  EXPECT_EQ(steps(), 1);
  const int spine = doc.add_joint_at(Vec3(0, 0, 0.5));  // a child of the selection, selected
  EXPECT_EQ(spine, 1);
  EXPECT_EQ(doc.skeleton().joint(1).parent, 0);
  EXPECT_EQ(doc.selected_joint(), 1);
  EXPECT_EQ(doc.skeleton().bone_count(), 1);
  EXPECT_EQ(steps(), 2);
  doc.set_selected_joint(-1);
  EXPECT_EQ(doc.add_joint_at(Vec3(0, 0, 1)), -1);  // nothing selected: says what to do
  ASSERT_FALSE(messages.isEmpty());
  EXPECT_TRUE(messages.back().contains("Select the joint")) << messages.back().toStdString();
  EXPECT_EQ(steps(), 2);
  doc.undo_stack()->undo();
  doc.undo_stack()->undo();
  EXPECT_FALSE(doc.has_skeleton() && doc.joint_count() > 0);
}

TEST_F(Authoring, XMirrorAddsMovesAndDeletesTheTwinInTheSameStep) {
  doc.add_joint_at(Vec3(0, 0, -1));
  doc.add_joint_at(Vec3(0, 0, 0.5));  // spine, on the plane
  doc.set_x_mirror(true);
  ASSERT_NE(doc.symmetry_plane(), nullptr);
  EXPECT_GT(std::abs(doc.symmetry_plane()->normal.x()), 0.99);
  const int before = steps();
  // Off the plane from a centre parent: a ".L" joint (x > 0 is the animal's left) and its ".R" twin.
  const int hip = doc.add_joint_at(Vec3(0.3, -0.2, 0.5));
  ASSERT_GE(hip, 0);
  EXPECT_EQ(doc.skeleton().joint(hip).name, "joint.L");
  const Joint& twin = joint("joint.R");
  EXPECT_EQ(twin.parent, 1);
  EXPECT_LT((twin.position - Vec3(-0.3, -0.2, 0.5)).norm(), 0.05);  // the plane is found, not given
  EXPECT_EQ(steps(), before + 1);
  // A child of the .L joint: the twin gets one under joint.R.
  const int foot = doc.add_joint_at(Vec3(0.3, -0.45, 0.5));
  EXPECT_EQ(doc.skeleton().joint(foot).name, "joint.2.L");
  EXPECT_EQ(joint("joint.2.R").parent, doc.skeleton().find("joint.R"));
  // Moving the .L foot moves the .R foot to its mirror image.
  const int key = doc.begin_drag();
  ASSERT_TRUE(doc.move_joint(key, foot, Vec3(0.35, -0.4, 0.6)));
  doc.end_drag();
  const SymmetryPlane& plane = *doc.symmetry_plane();
  EXPECT_LT((joint("joint.2.R").position - plane.reflect(Vec3(0.35, -0.4, 0.6))).norm(), 1e-12);
  // Subdivide the .L leg: the .R leg too, one step.
  const int n = doc.joint_count(), s = steps();
  ASSERT_GE(doc.subdivide_bone(foot), 0);
  EXPECT_EQ(doc.joint_count(), n + 2);
  EXPECT_EQ(steps(), s + 1);
  EXPECT_GE(doc.skeleton().find("joint.2.mid.R"), 0);
  // Delete the .L hip with its children: the .R side goes as well.
  ASSERT_TRUE(doc.delete_subtree(doc.skeleton().find("joint.L")));
  EXPECT_EQ(doc.joint_count(), 2);
  EXPECT_EQ(steps(), s + 2);
  doc.undo_stack()->undo();
  EXPECT_EQ(doc.joint_count(), n + 2);
}

TEST_F(Authoring, SymmetrizeMakesTheMissingSideAndDissolveKeepsTheChildren) {
  doc.add_joint_at(Vec3(0, 0, -1));
  doc.add_joint_at(Vec3(0, 0, 0.5));
  doc.add_joint_at(Vec3(0.3, -0.2, 0.5));  // no mirror: "joint" (no side: the parent has none)
  EXPECT_GE(doc.skeleton().find("joint"), 0);
  EXPECT_FALSE(doc.symmetrize());  // nothing named for a side
  ASSERT_TRUE(doc.rename_joint(2, "hip.L"));
  doc.set_selected_joint(2);
  doc.add_joint_at(Vec3(0.3, -0.45, 0.5));  // the child of a .L joint is .L
  EXPECT_GE(doc.skeleton().find("joint.L"), 0);
  const int s = steps();
  ASSERT_TRUE(doc.symmetrize());
  EXPECT_EQ(steps(), s + 1);
  EXPECT_GE(doc.skeleton().find("hip.R"), 0);
  EXPECT_EQ(joint("joint.R").parent, doc.skeleton().find("hip.R"));
  EXPECT_LT(joint("hip.R").position.x(), -0.2);
  // Dissolve hip.R (Delete): its child goes to the spine.
  ASSERT_TRUE(doc.delete_joint(doc.skeleton().find("hip.R")));
  EXPECT_EQ(doc.skeleton().find("hip.R"), -1);
  EXPECT_EQ(joint("joint.R").parent, doc.skeleton().find("joint"));  // the spine
}

TEST_F(Authoring, ATemplateReplacesTheSkeletonInOneStepAndTheCheckNamesWhatIsOutside) {
  ASSERT_TRUE(doc.new_from_template(SkeletonTemplate::Quadruped));
  EXPECT_EQ(steps(), 1);
  ASSERT_TRUE(doc.has_skeleton());
  EXPECT_GE(doc.joint_count(), 15);
  EXPECT_GE(doc.skeleton().find("head"), 0);
  // The head end is where forward points (+Z).
  EXPECT_GT(joint("head").position.z(), 0.5);
  // The check: a template snapped inside has nothing outside; a joint dragged out is reported.
  const SkeletonFit before = doc.skeleton_fit();
  EXPECT_TRUE(before.joints_outside.empty()) << before.summary(doc.skeleton());
  const int head = doc.skeleton().find("head");
  ASSERT_TRUE(doc.move_joint(0, head, Vec3(0, 3, 3)));
  const SkeletonFit& after = doc.skeleton_fit();
  ASSERT_EQ(after.joints_outside, std::vector<int>{head});
  EXPECT_NE(after.summary(doc.skeleton()).find("head"), std::string::npos);
  doc.undo_stack()->undo();
  doc.undo_stack()->undo();
  EXPECT_FALSE(doc.has_skeleton());
}

// Animation ▸ Generate Gait: the dialog previews on the document while open; OK leaves one undo step, Cancel
// leaves the clip as it was and nothing to redo.
TEST_F(Authoring, TheGaitDialogPreviewsLiveAndIsOneUndoStep) {
  ASSERT_TRUE(doc.new_from_template(SkeletonTemplate::Quadruped));
  const AnimationClip before = doc.clip();
  const int s = steps();
  {
    GaitDialog d(&doc);
    EXPECT_TRUE(d.summary().contains("frames per cycle")) << d.summary().toStdString();
    EXPECT_GE(doc.clip().tracks.size(), 4u);  // the preview is on the timeline already
    const int walk_frames = doc.clip().frame_count();
    d.findChild<QComboBox*>("gaitCombo")->setCurrentText("trot");
    d.findChild<QSpinBox*>("gaitCycles")->setValue(2);
    ASSERT_TRUE(d.preview());
    EXPECT_NE(doc.clip().frame_count(), walk_frames);
    d.reject();
  }
  EXPECT_EQ(doc.clip(), before);
  EXPECT_EQ(steps(), s);
  EXPECT_FALSE(doc.undo_stack()->canRedo());
  {
    GaitDialog d(&doc);
    d.findChild<QSpinBox*>("gaitCycles")->setValue(3);
    ASSERT_TRUE(d.preview());
    d.accept();
  }
  EXPECT_EQ(steps(), s + 1);
  EXPECT_NE(doc.clip(), before);
  EXPECT_TRUE(doc.undo_stack()->undoText().contains("gait")) << doc.undo_stack()->undoText().toStdString();
  doc.undo_stack()->undo();
  EXPECT_EQ(doc.clip(), before);
}

}  // namespace
}  // namespace zoo::ui
