#include "zoo/rig.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "support/test_support.h"
#include "zoo/error.h"
#include "zoo/mesh_io.h"
#include "zoo/primitives.h"
#include "zoo/pseudo_mesh.h"
#include "zoo/rigid_fit.h"
#include "zoo/skeleton_io.h"

namespace zoo {
namespace {

// A tube along Z (length 3) with a 3-bone chain inside it (joints at z = 0, 1, 2, 3), straight or slightly
// kinked (not collinear: handles on all joints then fix a rigid motion completely).
struct TubeRig {
  Rig rig;
  explicit TubeRig(bool kinked = false) {
    Mesh tube = make_cylinder(0.25, 3.0, 30, 16);
    const double k = kinked ? 0.1 : 0.0;
    std::vector<Joint> j = {
        {"root", Vec3(0, 0, 0), -1}, {"a", Vec3(0, 0, 1), 0}, {"b", Vec3(k, 0, 2), 1}, {"tip", Vec3(0, k, 3), 2}};
    rig = Rig::build(tube, Skeleton(j));
  }
  std::vector<int> joint_handles(std::initializer_list<const char*> names) const {
    std::vector<int> h;
    for (const char* n : names) h.push_back(rig.pseudo_mesh().joint_vertex[rig.skeleton().find(n)]);
    return h;
  }
};

Eigen::Isometry3d some_motion() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.rotate(Eigen::AngleAxisd(0.9, Vec3(0.3, 1, 0.2).normalized()));
  T.pretranslate(Vec3(1.5, -0.5, 2.0));
  return T;
}

TEST(Rig, RestPoseIsTheRestSurface) {
  TubeRig t;
  EXPECT_LT((t.rig.posed_surface() - t.rig.surface().V).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_TRUE(t.rig.handles().empty());
  EXPECT_EQ(t.rig.bone_transforms().size(), 3u);
}

TEST(Rig, AllHandlesMovedRigidlyMoveTheSurfaceRigidly) {
  TubeRig t(true);
  // The joints plus one ring vertex: a nearly straight chain of joints alone leaves the roll about itself a
  // soft mode that ARAP resolves only slowly.
  std::vector<int> h = t.joint_handles({"root", "a", "b", "tip"});
  h.push_back(t.rig.pseudo_mesh().bone_vertices[1].back());
  t.rig.set_handles(h);
  const Eigen::Isometry3d T = some_motion();
  Points targets = t.rig.handle_positions();
  for (Eigen::Index k = 0; k < targets.rows(); ++k) targets.row(k) = (T * Vec3(targets.row(k).transpose())).transpose();
  t.rig.pose(targets, 1000);
  for (const auto& B : t.rig.bone_transforms()) EXPECT_LT((B.matrix() - T.matrix()).cwiseAbs().maxCoeff(), 1e-6);
  Points expected = t.rig.surface().V;
  for (Eigen::Index i = 0; i < expected.rows(); ++i)
    expected.row(i) = (T * Vec3(expected.row(i).transpose())).transpose();
  EXPECT_LT((t.rig.posed_surface() - expected).cwiseAbs().maxCoeff(), 1e-6);
  // Normals turn with the surface.
  const Points n0 = vertex_normals(t.rig.surface().V, t.rig.surface().F);
  for (Eigen::Index i = 0; i < n0.rows(); i += 37)
    EXPECT_GT(Vec3(t.rig.posed_normals().row(i).transpose()).dot(T.linear() * Vec3(n0.row(i).transpose())), 0.999);
}

TEST(Rig, BendingTheTipKeepsBoneLengthsAndThePinnedRoot) {
  TubeRig t;
  t.rig.set_handles(t.joint_handles({"root", "a", "tip"}));
  Points targets = t.rig.handle_positions();
  targets.row(2) = Eigen::RowVector3d(1.2, 0, 2.6);  // swing the tip sideways
  t.rig.pose(targets, 100);
  const Points& J = t.rig.posed_joints();
  EXPECT_TRUE(t.rig.posed_surface().allFinite());
  EXPECT_EQ(Vec3(J.row(0).transpose()), Vec3(0, 0, 0));
  for (int b = 0; b < t.rig.skeleton().bone_count(); ++b) {
    const Bone& B = t.rig.skeleton().bone(b);
    const double l = (J.row(B.child_joint) - J.row(B.parent_joint)).norm();
    EXPECT_NEAR(l, t.rig.skeleton().bone_length(b), 0.05 * t.rig.skeleton().bone_length(b)) << "bone " << b;
  }
  // The fitted transform of the last bone carries its head joint to (about) its posed position.
  const Bone& last = t.rig.skeleton().bone(2);
  const Vec3 head = t.rig.bone_transforms()[2] * t.rig.skeleton().joint(last.parent_joint).position;
  EXPECT_LT((head - Vec3(J.row(last.parent_joint).transpose())).norm(), 0.05);
  // Vertices near the pinned root stay nearly where they are (bone 'a' is pinned at both ends, but the ring
  // it shares with bone 'b' tilts halfway into the bend, so it tilts by a few degrees: 2% of the length).
  for (Eigen::Index i = 0; i < t.rig.surface().V.rows(); ++i)
    if (t.rig.surface().V(i, 2) < 0.05) {
      EXPECT_LT((t.rig.posed_surface().row(i) - t.rig.surface().V.row(i)).norm(), 0.06);
    }
}

/// Largest distance of a held joint (a joint-vertex handle) from its target as the bones at it place it: every
/// bone ending or starting at it, T_b applied to the joint's rest position.
double held_joint_error(const Rig& rig, const Points& targets) {
  const Skeleton& sk = rig.skeleton();
  double worst = 0;
  for (int j = 0; j < sk.joint_count(); ++j) {
    const int h = rig.handle_of_joint(j);
    if (h < 0) continue;
    const Vec3 target = targets.row(h).transpose();
    for (int b = 0; b < sk.bone_count(); ++b)
      if (sk.bone(b).parent_joint == j || sk.bone(b).child_joint == j)
        worst = std::max(worst, (rig.bone_transforms()[static_cast<size_t>(b)] * sk.joint(j).position - target).norm());
  }
  return worst;
}

TEST(Rig, HeldJointsEndAtTheirTargetsOnTheBonesBesideThem) {
  // Root held at rest, 'b' and the tip dragged: ARAP bends the boxes. Each bone's transform passes exactly
  // through the held joints at its ends; at the free joint 'a' a bone leaves only its own length change (a
  // rigid bone cannot stretch), at its end that is not held.
  TubeRig t;
  t.rig.set_handles(t.joint_handles({"root", "b", "tip"}));
  Points targets = t.rig.handle_positions();
  targets.row(1) = Eigen::RowVector3d(0.5, 0.2, 1.8);
  targets.row(2) = targets.row(1) + Eigen::RowVector3d(0.8, 0.1, 0.6).normalized();  // b -> tip keeps its length
  t.rig.pose(targets, 200);
  EXPECT_LT(held_joint_error(t.rig, targets), 1e-12);
  // Held at both ends 0.2 further apart than the bone is long: the bone splits the difference.
  Points stretched = targets;
  stretched.row(2) = targets.row(1) + 1.2 * Eigen::RowVector3d(0.8, 0.1, 0.6).normalized();
  TubeRig s;
  s.rig.set_handles(s.joint_handles({"root", "b", "tip"}));
  s.rig.pose(stretched, 200);
  const Eigen::Isometry3d& last = s.rig.bone_transforms()[2];
  EXPECT_NEAR((last * Vec3(0, 0, 2) - Vec3(stretched.row(1).transpose())).norm(), 0.1, 1e-12);
  EXPECT_NEAR((last * Vec3(0, 0, 3) - Vec3(stretched.row(2).transpose())).norm(), 0.1, 1e-12);
  const Skeleton& sk = t.rig.skeleton();
  const Points& J = t.rig.posed_joints();
  const int a = sk.find("a");
  for (int b = 0; b < 2; ++b) {  // root -> a (head held), a -> b (tail held)
    const Bone& bone = sk.bone(b);
    const double change = (J.row(bone.child_joint) - J.row(bone.parent_joint)).norm() - sk.bone_length(b);
    const Vec3 at_a = t.rig.bone_transforms()[static_cast<size_t>(b)] * sk.joint(a).position;
    EXPECT_NEAR((at_a - Vec3(J.row(a).transpose())).norm(), std::abs(change), 1e-12) << "bone " << b;
  }
  // The boxes are bent: a plain fit of the tip's box misses the held tip (what the rig's fit used to be).
  const std::vector<int>& vs = t.rig.pseudo_mesh().bone_vertices[2];
  Points A(static_cast<Eigen::Index>(vs.size()), 3), B(static_cast<Eigen::Index>(vs.size()), 3);
  for (size_t k = 0; k < vs.size(); ++k) {
    A.row(static_cast<Eigen::Index>(k)) = t.rig.pseudo_mesh().mesh.V.row(vs[k]);
    B.row(static_cast<Eigen::Index>(k)) = t.rig.posed_pseudo().row(vs[k]);
  }
  EXPECT_GT((fit_rigid_transform(A, B) * sk.joint(sk.find("tip")).position - Vec3(targets.row(2).transpose())).norm(),
            1e-3);
}

TEST(Rig, WarmStartedPosesConvergeToTheSameAnswer) {
  TubeRig a, b;
  for (TubeRig* t : {&a, &b}) t->rig.set_handles(t->joint_handles({"root", "tip"}));
  Points targets = a.rig.handle_positions();
  targets.row(1) = Eigen::RowVector3d(0.8, 0.3, 2.7);
  a.rig.pose(targets, 300);
  for (int frame = 0; frame < 30; ++frame) b.rig.pose(targets, 10);  // 10 per frame, as in the editor
  EXPECT_LT((a.rig.posed_surface() - b.rig.posed_surface()).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(Rig, BadInputLeavesThePoseUnchanged) {
  TubeRig t;
  EXPECT_THROW(t.rig.set_handles({0, 0}), InvalidInput);
  EXPECT_THROW(t.rig.set_handles({100000}), InvalidInput);
  t.rig.set_handles(t.joint_handles({"root", "tip"}));
  Points targets = t.rig.handle_positions();
  targets.row(1) += Eigen::RowVector3d(0.5, 0, 0);
  t.rig.pose(targets);
  const Points before = t.rig.posed_surface();
  Points bad = targets;
  bad(1, 0) = std::nan("");
  EXPECT_THROW(t.rig.pose(bad), InvalidInput);
  EXPECT_THROW(t.rig.pose(Points::Zero(3, 3)), InvalidInput);
  EXPECT_EQ(t.rig.posed_surface(), before);
  EXPECT_EQ(t.rig.handle_of_joint(t.rig.skeleton().find("tip")), 1);
  EXPECT_EQ(t.rig.handle_of_joint(t.rig.skeleton().find("a")), -1);
}

TEST(Rig, ANewPseudoMeshKeepsTheWeightsAndPosesWithIt) {
  TubeRig t;
  const SkinWeights weights = t.rig.weights();
  PseudoMeshOptions wide;
  wide.delta = 0.2;
  const PseudoMesh pm = build_pseudo_mesh(t.rig.skeleton(), wide);
  ASSERT_NE(pm.mesh.V, t.rig.pseudo_mesh().mesh.V);
  t.rig.set_handles(t.joint_handles({"root", "tip"}));
  t.rig.set_pseudo_mesh(pm, wide);
  EXPECT_EQ(t.rig.pseudo_mesh().mesh.V, pm.mesh.V);
  EXPECT_EQ(t.rig.options().pseudo.delta, 0.2);
  EXPECT_EQ(t.rig.weights().weight, weights.weight);
  EXPECT_TRUE(t.rig.handles().empty());  // cleared with the old pseudo mesh
  EXPECT_LT((t.rig.posed_surface() - t.rig.surface().V).cwiseAbs().maxCoeff(), 1e-12);  // at rest
  t.rig.set_handles(t.joint_handles({"root", "tip"}));
  Points targets = t.rig.handle_positions();
  targets.row(1) += Eigen::RowVector3d(0.5, 0, 0);
  t.rig.pose(targets);
  EXPECT_GT((t.rig.posed_surface() - t.rig.surface().V).cwiseAbs().maxCoeff(), 0.1);
  EXPECT_TRUE(t.rig.posed_surface().allFinite());

  // A pseudo mesh of another skeleton, or with a NaN, is refused and changes nothing.
  const Points posed = t.rig.posed_surface();
  const PseudoMesh other = build_pseudo_mesh(Skeleton({{"r", Vec3(0, 0, 0), -1}, {"c", Vec3(0, 0, 1), 0}}));
  EXPECT_THROW(t.rig.set_pseudo_mesh(other, {}), InvalidInput);
  PseudoMesh nan = pm;
  nan.mesh.V(3, 1) = std::nan("");
  EXPECT_THROW(t.rig.set_pseudo_mesh(nan, wide), InvalidInput);
  EXPECT_EQ(t.rig.pseudo_mesh().mesh.V, pm.mesh.V);
  EXPECT_EQ(t.rig.posed_surface(), posed);
}

TEST(Rig, ChangingHandlesKeepsThePose) {
  TubeRig t;
  t.rig.set_handles(t.joint_handles({"root", "tip"}));
  Points targets = t.rig.handle_positions();
  targets.row(1) += Eigen::RowVector3d(0.7, 0, -0.3);
  t.rig.pose(targets, 100);
  const Points joints = t.rig.posed_joints();
  t.rig.set_handles(t.joint_handles({"root", "b", "tip"}));  // add a handle where the joint is now
  const Points h = t.rig.handle_positions();
  EXPECT_LT((Vec3(h.row(1).transpose()) - Vec3(joints.row(t.rig.skeleton().find("b")).transpose())).norm(), 1e-12);
  t.rig.pose(h, 10);
  EXPECT_LT((t.rig.posed_joints() - joints).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(Rig, ExportSceneMatchesTheRigsOwnSkinning) {
  TubeRig t;
  t.rig.set_handles(t.joint_handles({"root", "tip"}));
  std::vector<std::vector<Eigen::Isometry3d>> frames;
  std::vector<Points> surfaces;
  for (int f = 0; f < 4; ++f) {
    Points targets = t.rig.handle_positions();
    targets.row(1) = Eigen::RowVector3d(0.3 * f, 0, 3.0 - 0.05 * f);
    t.rig.pose(targets, 30);
    frames.push_back(t.rig.bone_transforms());
    surfaces.push_back(t.rig.posed_surface());
  }
  const ExportScene s = make_export_scene(t.rig, frames, 24.0, 0, UpAxis::Z, 1.0, "tube");
  EXPECT_NO_THROW(validate_export_scene(s));
  ASSERT_EQ(s.frame_count(), 4);
  EXPECT_EQ(s.bones[0].name, "a");
  EXPECT_EQ(s.bones[0].parent, -1);
  EXPECT_EQ(s.bones[2].parent, 1);
  for (int f = 0; f < 4; ++f) EXPECT_LT((s.baked_vertices[f] - surfaces[f]).cwiseAbs().maxCoeff(), 1e-12);
}

// ---------------------------------------------------------------------------------------------------------
// On a real quadruped: the zoo cow (Y-up, head towards +X, 1.0 long, ".L" legs at z < 0) with the project's
// example skeleton examples/zoo/cow.txt (hind legs pelvis.L > thigh.L > shin.L > foot.L > toe.L, front legs
// shoulder.L > upperarm.L > forearm.L > hand.L > finger.L).

std::string cow_skeleton_path() { return std::string(ZOO_SOURCE_DIR) + "/examples/zoo/cow.txt"; }

struct CowRig {
  Rig rig;
  CowRig() { rig = Rig::build(read_mesh(test::zoo_mesh("cow")), read_skeleton(cow_skeleton_path())); }
  int joint(const char* name) const {
    const int j = rig.skeleton().find(name);
    EXPECT_GE(j, 0) << name;
    return j;
  }
  int bone(const char* name) const { return rig.skeleton().bone_of_joint(joint(name)); }
  int vertex(const char* name) const { return rig.pseudo_mesh().joint_vertex[joint(name)]; }
};

// One leg of the cow: its foot joints (the two lowest, moved or pinned together) and its bones.
struct Leg {
  const char* foot;
  const char* tip;
  std::vector<const char*> bones;
  bool front, left;
};
const std::vector<Leg>& cow_legs() {
  static const std::vector<Leg> legs = {
      {"hand.L", "finger.L", {"upperarm.L", "forearm.L", "hand.L", "finger.L"}, true, true},
      {"hand.R", "finger.R", {"upperarm.R", "forearm.R", "hand.R", "finger.R"}, true, false},
      {"foot.L", "toe.L", {"thigh.L", "shin.L", "foot.L", "toe.L"}, false, true},
      {"foot.R", "toe.R", {"thigh.R", "shin.R", "foot.R", "toe.R"}, false, false}};
  return legs;
}

/// The rig's handles: the two lowest joints of every foot, in cow_legs() order (foot, tip, foot, tip, ...).
void hold_feet(CowRig& c) {
  std::vector<int> h;
  for (const Leg& leg : cow_legs()) {
    h.push_back(c.vertex(leg.foot));
    h.push_back(c.vertex(leg.tip));
  }
  c.rig.set_handles(h);
}

// Vertices of a hoof: the lowest 0.05 of the mesh, in the leg's quadrant.
std::vector<int> hoof_vertices(const Mesh& m, const Leg& leg) {
  const double floor_y = m.V.col(1).minCoeff();
  std::vector<int> v;
  for (int i = 0; i < m.vertex_count(); ++i)
    if (m.V(i, 1) < floor_y + 0.05 && (m.V(i, 0) > -0.1) == leg.front && (m.V(i, 2) < 0) == leg.left) v.push_back(i);
  return v;
}

TEST(RigCow, AllHandlesMovedRigidlyMoveTheSurfaceRigidly) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  CowRig c;
  // Every joint plus one ring vertex of every bone: the roll of nearly straight chains (the tail) about
  // themselves is pinned too, which joints alone leave as a slowly converging soft mode.
  std::vector<int> h;
  for (int j = 0; j < c.rig.skeleton().joint_count(); ++j) h.push_back(c.rig.pseudo_mesh().joint_vertex[j]);
  for (const auto& vs : c.rig.pseudo_mesh().bone_vertices)
    if (std::find(h.begin(), h.end(), vs.back()) == h.end()) h.push_back(vs.back());
  c.rig.set_handles(h);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.rotate(Eigen::AngleAxisd(1.1, Vec3(0.2, 1, -0.4).normalized()));
  T.pretranslate(Vec3(0.3, -0.2, 0.5));
  Points targets = c.rig.handle_positions();
  for (Eigen::Index k = 0; k < targets.rows(); ++k) targets.row(k) = (T * Vec3(targets.row(k).transpose())).transpose();
  c.rig.pose(targets, 200);
  for (int b = 0; b < c.rig.skeleton().bone_count(); ++b)
    EXPECT_LT((c.rig.bone_transforms()[b].matrix() - T.matrix()).cwiseAbs().maxCoeff(), 1e-6) << "bone " << b;
  const Points& V = c.rig.surface().V;
  double worst = 0;
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    worst = std::max(worst, (Vec3(c.rig.posed_surface().row(i).transpose()) - T * Vec3(V.row(i).transpose())).norm());
  EXPECT_LT(worst, 1e-6);
  // Dual-quaternion skinning too.
  c.rig.set_skinning(SkinningMethod::DualQuaternion);
  worst = 0;
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    worst = std::max(worst, (Vec3(c.rig.posed_surface().row(i).transpose()) - T * Vec3(V.row(i).transpose())).norm());
  EXPECT_LT(worst, 1e-6);
}

TEST(RigCow, LiftingOneFootLeavesTheOthersPlantedAndKeepsLegLengths) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  CowRig c;
  const Skeleton& sk = c.rig.skeleton();
  const Mesh& m = c.rig.surface();
  // Handles: the two lowest joints of every foot. The left front foot is lifted by 0.08 (a quarter of the
  // leg's length); the others are pinned where they are.
  hold_feet(c);
  Points targets = c.rig.handle_positions();
  const Eigen::RowVector3d lift(0.0, 0.08, 0);
  targets.row(0) += lift;
  targets.row(1) += lift;
  const PoseStats st = c.rig.pose(targets, 100);
  EXPECT_TRUE(c.rig.posed_surface().allFinite());
  EXPECT_GT(st.energy, 0);

  const Points& P = c.rig.posed_surface();
  for (const Leg& leg : cow_legs()) {
    SCOPED_TRACE(leg.foot);
    const std::vector<int> hoof = hoof_vertices(m, leg);
    ASSERT_GT(hoof.size(), 20u);
    double mean = 0, worst = 0;
    Vec3 mean_move = Vec3::Zero();
    for (int i : hoof) {
      const Vec3 d = (P.row(i) - m.V.row(i)).transpose();
      mean += d.norm();
      worst = std::max(worst, d.norm());
      mean_move += d;
    }
    mean /= static_cast<double>(hoof.size());
    mean_move /= static_cast<double>(hoof.size());
    if (leg.front && leg.left) {
      // The lifted hoof moved with its handles.
      EXPECT_NEAR(mean_move.y(), 0.08, 0.005);
      EXPECT_NEAR(mean_move.x(), 0.0, 0.005);
      EXPECT_NEAR(mean_move.z(), 0.0, 0.005);
    } else {
      // Planted: a few millimetres at most on a cow 1.0 long (the hoof is 0.05 high). Measured: the other
      // front hoof 3.0 mm mean / 5.3 mm worst, the hind hoofs 1.1 / 1.6 mm.
      EXPECT_LT(mean, 0.005);
      EXPECT_LT(worst, 0.01);
    }
    // Every bone of every leg keeps its length within a few % (posed joints are the joints' pseudo-mesh
    // centres). Measured: the front legs' bones change by 2-4.5% (the short hand bones most: the lifted leg
    // is compressed a little rather than bent, the other front leg stretched), the hind legs' by under 1%.
    const double tolerance = leg.front ? 0.05 : 0.015;
    for (const char* b : leg.bones) {
      const Bone& bone = sk.bone(c.bone(b));
      const double rest = sk.bone_length(c.bone(b));
      const double posed =
          (c.rig.posed_joints().row(bone.child_joint) - c.rig.posed_joints().row(bone.parent_joint)).norm();
      EXPECT_NEAR(posed, rest, tolerance * rest) << "bone " << b;
    }
  }
  // The lifted leg's upper joints came along; the pelvis, far away, moved much less than the foot (1.3 cm
  // measured, for the foot's 8).
  EXPECT_LT((c.rig.posed_joints().row(c.joint("pelvis")) - sk.positions().row(c.joint("pelvis"))).norm(), 0.02);
  EXPECT_GT((c.rig.posed_joints().row(c.joint("forearm.L")) - sk.positions().row(c.joint("forearm.L"))).norm(), 0.02);
}

TEST(RigCow, HeldFeetEndAtTheirTargets) {
  // The two lowest joints of every foot held, one foot lifted and another pushed forward: every held joint is
  // exactly at its target on every bone at it, so the skinned hoofs sit where the handles are.
  ZOO_REQUIRE_ZOO_MESH("cow");
  CowRig c;
  hold_feet(c);
  Points targets = c.rig.handle_positions();
  targets.topRows(2).rowwise() += Eigen::RowVector3d(0.02, 0.08, 0);
  targets.middleRows(4, 2).rowwise() += Eigen::RowVector3d(0.06, 0, 0.01);
  c.rig.pose(targets, 100);
  EXPECT_LT(held_joint_error(c.rig, targets), 1e-12);
}

TEST(RigCow, WeightsAreNonNegativeNormalisedSparseAndLocal) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  for (int k : {4, 2}) {
    SCOPED_TRACE(k);
    RigOptions o;
    o.weights.influences = k;
    const Rig rig = Rig::build(read_mesh(test::zoo_mesh("cow")), read_skeleton(cow_skeleton_path()), o);
    const SkinWeights& w = rig.weights();
    const Skeleton& sk = rig.skeleton();
    ASSERT_EQ(w.influences, k);
    ASSERT_EQ(w.vertex_count(), rig.surface().vertex_count());
    ASSERT_EQ(w.weight.cols(), k);
    for (int i = 0; i < w.vertex_count(); ++i) {
      double sum = 0;
      std::set<int> used;
      for (int s = 0; s < k; ++s) {
        ASSERT_GE(w.weight(i, s), 0) << "vertex " << i;
        ASSERT_TRUE(std::isfinite(w.weight(i, s)));
        sum += w.weight(i, s);
        if (w.weight(i, s) > 0) {
          ASSERT_GE(w.bone(i, s), 0);
          ASSERT_LT(w.bone(i, s), sk.bone_count());
          used.insert(w.bone(i, s));
        }
      }
      ASSERT_NEAR(sum, 1.0, 1e-12) << "vertex " << i;
      ASSERT_LE(static_cast<int>(used.size()), k);
      ASSERT_GE(used.size(), 1u);
    }
    // Local: every hoof vertex is dominated by a bone of its own leg; the lowest vertex of the left front
    // foot heavily so.
    for (const Leg& leg : cow_legs()) {
      std::set<int> bones;
      for (const char* b : leg.bones) bones.insert(sk.bone_of_joint(sk.find(b)));
      for (int i : hoof_vertices(rig.surface(), leg))
        EXPECT_TRUE(bones.count(w.bone(i, 0))) << leg.foot << ": vertex " << i << " dominated by bone '"
                                               << sk.joint(sk.bone(w.bone(i, 0)).child_joint).name << "'";
    }
    const Mesh& m = rig.surface();
    int lowest = -1;
    for (int i = 0; i < m.vertex_count(); ++i)
      if (m.V(i, 0) > -0.1 && m.V(i, 2) < 0 && (lowest < 0 || m.V(i, 1) < m.V(lowest, 1))) lowest = i;
    ASSERT_GE(lowest, 0);
    const std::set<int> front_left = {sk.bone_of_joint(sk.find("hand.L")), sk.bone_of_joint(sk.find("finger.L"))};
    EXPECT_TRUE(front_left.count(w.bone(lowest, 0)));
    EXPECT_GT(w.weight(lowest, 0), 0.8);
    // Far from the leg (the snout tip), the left front leg has no say at all.
    int nose = 0;
    for (int i = 0; i < m.vertex_count(); ++i)
      if (m.V(i, 0) > m.V(nose, 0)) nose = i;
    for (int s = 0; s < k; ++s)
      if (w.weight(nose, s) > 0) {
        EXPECT_FALSE(front_left.count(w.bone(nose, s)));
      }
  }
}

}  // namespace
}  // namespace zoo
