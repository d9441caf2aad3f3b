// Hand editing of skeletons (skeleton_edit.h): the operations behind the editor's edit mode.
#include "zoo/skeleton_edit.h"

#include <gtest/gtest.h>

#include "zoo/error.h"
#include "zoo/primitives.h"
#include "zoo/skeleton_fit.h"

namespace zoo {
namespace {

// spine(0) ─ hip.L(1) ─ foot.L(2)
//          └ neck(3) ─ head(4)
Skeleton little() {
  return Skeleton({{"spine", Vec3(0, 1, 0), -1},
                   {"hip.L", Vec3(0.3, 1, 0), 0},
                   {"foot.L", Vec3(0.3, 0, 0), 1},
                   {"neck", Vec3(0, 1.2, 0.5), 0},
                   {"head", Vec3(0, 1.4, 0.8), 3}});
}

SymmetryPlane yz_plane() {
  SymmetryPlane p;
  p.point = Vec3::Zero();
  p.normal = Vec3::UnitX();
  return p;
}

TEST(SkeletonEdit, TheFirstClickMakesARootAndLaterClicksChildren) {
  Skeleton s = skeleton_with_root(Vec3(1, 2, 3));
  EXPECT_EQ(s.joint_count(), 1);
  EXPECT_EQ(s.bone_count(), 0);
  EXPECT_EQ(s.joint(0).name, "root");
  s = add_child_joint(s, 0, Vec3(1, 3, 3), "root");  // a used name is made unique
  ASSERT_EQ(s.joint_count(), 2);
  EXPECT_EQ(s.joint(1).name, "root.2");
  EXPECT_EQ(s.joint(1).parent, 0);
  EXPECT_EQ(s.bone_count(), 1);
  EXPECT_THROW(add_child_joint(s, 5, Vec3::Zero(), "x"), InvalidInput);
  EXPECT_THROW(add_child_joint(s, 0, Vec3(NAN, 0, 0), "x"), InvalidInput);
  EXPECT_THROW(skeleton_with_root(Vec3(0, INFINITY, 0)), InvalidInput);
}

TEST(SkeletonEdit, UniqueNamesKeepTheSideSuffixLast) {
  const Skeleton s = little();
  EXPECT_EQ(unique_joint_name(&s, "hip.L"), "hip.2.L");
  EXPECT_EQ(unique_joint_name(&s, "tail"), "tail");
  EXPECT_EQ(unique_joint_name(&s, ""), "joint");
  EXPECT_EQ(unique_joint_name(&s, "two words"), "joint");
}

TEST(SkeletonEdit, SubdivideInsertsAJointHalfwayThatParentsTheChild) {
  const Skeleton s = subdivide_bone(little(), 2);
  ASSERT_EQ(s.joint_count(), 6);
  EXPECT_EQ(s.joint(5).name, "foot.mid.L");
  EXPECT_EQ(s.joint(5).parent, 1);
  EXPECT_EQ(s.joint(2).parent, 5);
  EXPECT_TRUE(s.joint(5).position.isApprox(Vec3(0.3, 0.5, 0)));
  EXPECT_THROW(subdivide_bone(little(), 0), InvalidInput);  // the root ends no bone
  EXPECT_THROW(subdivide_bone(little(), 2, 1.0), InvalidInput);
}

TEST(SkeletonEdit, DissolveHandsTheChildrenToTheParent) {
  const Skeleton s = dissolve_joint(little(), 3);  // neck: head goes to spine
  ASSERT_EQ(s.joint_count(), 4);
  EXPECT_EQ(s.find("neck"), -1);
  EXPECT_EQ(s.joint(s.find("head")).parent, s.find("spine"));
  EXPECT_EQ(s.joint(s.find("foot.L")).parent, s.find("hip.L"));
  // A root with several children cannot go; with one child that child becomes the root.
  EXPECT_THROW(dissolve_joint(little(), 0), InvalidInput);
  const Skeleton chain({{"a", Vec3(0, 0, 0), -1}, {"b", Vec3(0, 1, 0), 0}, {"c", Vec3(0, 2, 0), 1}});
  const Skeleton d = dissolve_joint(chain, 0);
  EXPECT_EQ(d.joint(d.root()).name, "b");
  EXPECT_THROW(dissolve_joint(skeleton_with_root(Vec3::Zero()), 0), InvalidInput);
}

TEST(SkeletonEdit, DeleteSubtreeRemovesTheJointAndItsDescendants) {
  EXPECT_EQ(subtree_of(little(), 1), (std::vector<int>{1, 2}));
  const Skeleton s = delete_subtree(little(), 1);
  ASSERT_EQ(s.joint_count(), 3);
  EXPECT_EQ(s.find("hip.L"), -1);
  EXPECT_EQ(s.find("foot.L"), -1);
  EXPECT_EQ(s.joint(s.find("head")).parent, s.find("neck"));
  EXPECT_THROW(delete_subtree(little(), 0), InvalidInput);
  EXPECT_EQ(remap_after_removal(5, {1, 2}), (std::vector<int>{0, -1, -1, 1, 2}));
}

TEST(SkeletonEdit, SymmetrizeCreatesTheMissingSideAcrossThePlane) {
  SymmetrizeReport rep;
  const Skeleton s = symmetrize(little(), yz_plane(), MirrorSource::Auto, false, &rep);
  EXPECT_EQ(rep.created, 2);
  EXPECT_EQ(rep.moved, 0);
  const int hr = s.find("hip.R"), fr = s.find("foot.R");
  ASSERT_GE(hr, 0);
  ASSERT_GE(fr, 0);
  EXPECT_EQ(s.joint(hr).parent, s.find("spine"));  // the parent has no side: the twin shares it
  EXPECT_EQ(s.joint(fr).parent, hr);               // the parent has a twin: the twin's twin
  EXPECT_TRUE(s.joint(hr).position.isApprox(Vec3(-0.3, 1, 0)));
  EXPECT_TRUE(s.joint(fr).position.isApprox(Vec3(-0.3, 0, 0)));
  // The input's indices are kept.
  for (int j = 0; j < little().joint_count(); ++j) EXPECT_EQ(s.joint(j), little().joint(j));

  // Again from the right after moving the right foot: the left one follows; nothing is created.
  Points P = s.positions();
  P.row(fr) = Vec3(-0.5, 0.1, 0.2).transpose();
  const Skeleton moved = s.with_positions(P);
  const Skeleton t = symmetrize(moved, yz_plane(), MirrorSource::Right, true, &rep);
  EXPECT_EQ(rep.created, 0);
  EXPECT_EQ(rep.moved, 2);
  EXPECT_TRUE(t.joint(t.find("foot.L")).position.isApprox(Vec3(0.5, 0.1, 0.2)));
  // centre_unsided puts the neck and head onto the plane.
  EXPECT_NEAR(t.joint(t.find("neck")).position.x(), 0.0, 1e-12);
  EXPECT_THROW(symmetrize(skeleton_with_root(Vec3::Zero()), yz_plane()), InvalidInput);
}

TEST(SkeletonEdit, SidesComeFromTheLabelsOrTheGivenLeft) {
  const SymmetryPlane p = yz_plane();
  const Skeleton s = symmetrize(little(), p);
  const std::optional<Vec3> left = left_from_labels(s, p);
  ASSERT_TRUE(left);
  EXPECT_TRUE(left->isApprox(Vec3::UnitX()));
  EXPECT_EQ(side_suffix_at(p, *left, Vec3(0.4, 0, 0), 0.01), ".L");
  EXPECT_EQ(side_suffix_at(p, *left, Vec3(-0.4, 0, 0), 0.01), ".R");
  EXPECT_EQ(side_suffix_at(p, *left, Vec3(0.005, 0, 0), 0.01), "");
  // A skeleton labelled the other way round says so.
  const Skeleton swapped({{"spine", Vec3(0, 1, 0), -1}, {"hip.R", Vec3(0.3, 1, 0), 0}, {"hip.L", Vec3(-0.3, 1, 0), 0}});
  EXPECT_TRUE(left_from_labels(swapped, p)->isApprox(-Vec3::UnitX()));
  EXPECT_FALSE(left_from_labels(little(), p));  // no pair
}

TEST(SkeletonFit, JointsAndBonesOutsideTheMeshAreNamed) {
  const Mesh sphere = make_sphere(1.0, 24, 32);
  const MeshRayCaster caster(sphere);
  const Skeleton inside({{"a", Vec3(0, -0.5, 0), -1}, {"b", Vec3(0, 0.5, 0), 0}});
  EXPECT_TRUE(check_skeleton_fit(caster, inside).ok());
  EXPECT_EQ(check_skeleton_fit(caster, inside).summary(inside), "");
  // "c" is outside; the bone a → c leaves the sphere.
  const Skeleton out({{"a", Vec3(0, -0.5, 0), -1}, {"b", Vec3(0, 0.5, 0), 0}, {"c", Vec3(2, 0, 0), 0}});
  const SkeletonFit fit = check_skeleton_fit(caster, out);
  EXPECT_EQ(fit.joints_outside, std::vector<int>{2});
  ASSERT_EQ(fit.bones_outside.size(), 1u);
  EXPECT_EQ(out.joint(out.bone(fit.bones_outside[0]).child_joint).name, "c");
  EXPECT_NE(fit.summary(out).find("1 of 3 joint"), std::string::npos) << fit.summary(out);
  EXPECT_NE(fit.summary(out).find("(c)"), std::string::npos) << fit.summary(out);
  // A long thin body: bones along it stay inside.
  const Mesh box = make_box(Vec3(2, 0.2, 0.2));
  const MeshRayCaster bc(box);
  const Skeleton across({{"l", Vec3(-0.9, 0, 0), -1}, {"r", Vec3(0.9, 0, 0), 0}, {"up", Vec3(0.9, 0.05, 0), 1}});
  EXPECT_TRUE(check_skeleton_fit(bc, across).ok());
}

}  // namespace
}  // namespace zoo
