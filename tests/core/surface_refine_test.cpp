// Surface refinement and pins (docs/arap.md): a refined 90° knee / elbow distorts the joint's triangles far
// less than LBS (volume and self-intersections are measured too, and docs/arap.md reports them: refinement
// does NOT beat LBS on those two on the zoo bear yet, so they are not asserted); a fixed foot keeps its
// surface in place with and without refinement; the held set does not depend on the pose.
#include <gtest/gtest.h>

#include "support/joint_bend.h"
#include "support/test_support.h"
#include "zoo/error.h"
#include "zoo/project.h"
#include "zoo/rig.h"
#include "zoo/surface_refine.h"

namespace zoo {
namespace {

const std::string kBearProject = std::string(ZOO_SOURCE_DIR) + "/examples/zoo/bear_walk.zoo";

const Rig& bear_rig() {
  static const Rig rig = [] {
    RigFromProjectOptions o;
    o.recompute_stale_weights = false;  // the example's cached weights
    Project p = load_project(kBearProject);
    p.handles.clear();
    return rig_from_project(p, {}, o);
  }();
  return rig;
}

class JointBendTest : public ::testing::TestWithParam<const char*> {};

TEST_P(JointBendTest, RefinedDistortsTheJointLessThanLbsAndDqs) {
  ZOO_REQUIRE_ZOO_MESH("bear");
  const Rig& rig = bear_rig();
  const int joint = rig.skeleton().find(GetParam());
  ASSERT_GE(joint, 0);
  const test::JointBend bend = test::bend_joint(rig.skeleton(), joint, M_PI / 2);
  const test::BendComparison c = test::compare_bend(rig.surface(), rig.weights(), bend, 50);
  ASSERT_TRUE(c.refined_surface.allFinite());
  // Measured on the zoo bear: LBS 0.19 / 0.20, DQS 0.22 / 0.24, refined (50 iterations) 0.05 / 0.07.
  EXPECT_LT(c.refined.joint_distortion, 0.5 * c.lbs.joint_distortion) << GetParam();
  EXPECT_LT(c.refined.joint_distortion, 0.5 * c.dqs.joint_distortion) << GetParam();
  EXPECT_GT(c.lbs.joint_distortion, 0.05) << "the bend must hurt LBS at all";
  // Held vertices stay exactly at their skinned positions.
  for (int v : dominated_vertices(rig.weights(), 0.95)) ASSERT_EQ(c.refined_surface.row(v), c.lbs_surface.row(v));
}

// bear.txt: thigh.L is the knee (joints are named after the bone ending there), upperarm.L the elbow.
INSTANTIATE_TEST_SUITE_P(KneeAndElbow, JointBendTest, ::testing::Values("thigh.L", "upperarm.L"));

double foot_drift(Rig& rig, int refine) {
  const Skeleton& sk = rig.skeleton();
  const int foot = sk.find("foot.L"), head = sk.find("head");
  std::vector<int> handles{rig.pseudo_mesh().joint_vertex[foot], rig.pseudo_mesh().joint_vertex[head],
                           rig.pseudo_mesh().joint_vertex[sk.find("foot.R")]};
  rig.reset_pose();
  rig.set_handles(handles);
  rig.set_refine_iterations(refine);
  Points targets = rig.handle_positions();
  const double diag = bounding_box_diagonal(rig.surface().V);
  targets.row(1) += Eigen::RowVector3d(0.15, -0.1, 0.1) * diag;  // the head moves far: the body bends
  rig.pose(targets, 50);
  EXPECT_TRUE(rig.pinned_bones()[sk.bone_of_joint(foot)]);
  const Points& P = rig.posed_surface();
  const int b = sk.bone_of_joint(foot);
  double drift = 0;
  int count = 0;
  for (int i = 0; i < rig.surface().vertex_count(); ++i)
    if (rig.weights().bone(i, 0) == b && rig.weights().weight(i, 0) >= 0.95) {
      drift = std::max(drift, (P.row(i) - rig.surface().V.row(i)).norm());
      ++count;
    }
  EXPECT_GT(count, 10);
  return drift / diag;
}

TEST(Pins, AFixedFootKeepsItsSurfaceWithAndWithoutRefinement) {
  ZOO_REQUIRE_ZOO_MESH("bear");
  Rig rig = Rig::assemble(bear_rig().surface(), bear_rig().skeleton(), bear_rig().pseudo_mesh(), bear_rig().weights());
  rig.set_pin_fixed_bones(true);
  EXPECT_LE(foot_drift(rig, 0), 1e-3);
  EXPECT_LE(foot_drift(rig, 10), 1e-3);
  // The pose really moved the body.
  EXPECT_GT((rig.posed_surface() - rig.surface().V).rowwise().norm().maxCoeff(),
            0.05 * bounding_box_diagonal(rig.surface().V));
}

TEST(SurfaceRefine, HeldSetIsTheDominatedVerticesAndRefusesBadInput) {
  ZOO_REQUIRE_ZOO_MESH("bear");
  const Rig& rig = bear_rig();
  SurfaceRefiner r(rig.surface(), rig.weights());
  EXPECT_EQ(r.held(), dominated_vertices(rig.weights(), 0.95));
  EXPECT_GT(r.held().size(), 0u);
  EXPECT_LT(r.held().size(), static_cast<size_t>(rig.surface().vertex_count()));
  Points bad = rig.surface().V;
  bad(3, 1) = std::nan("");
  EXPECT_THROW(r.refine(bad, 3), InvalidInput);
  Points small(3, 3);
  EXPECT_THROW(r.refine(small, 3), InvalidInput);
  // The rest surface is a fixed point: refining it changes nothing (to rounding).
  Points P = rig.surface().V;
  r.refine(P, 5);
  EXPECT_LT((P - rig.surface().V).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Pins, HoldPinnedBonesIsContinuousAndExactWhereDominated) {
  SkinWeights w;
  w.influences = 2;
  w.bone.resize(3, 2);
  w.weight.resize(3, 2);
  w.bone << 0, 1, 0, 1, 1, 0;
  w.weight << 1.0, 0.0, 0.7, 0.3, 0.6, 0.4;
  Points rest(3, 3), skinned(3, 3);
  rest.setZero();
  skinned.setOnes();
  std::vector<Eigen::Isometry3d> T(2, Eigen::Isometry3d::Identity());
  T[1].translate(Vec3(1, 1, 1));
  EXPECT_EQ(hold_pinned_bones(T, w, rest, skinned), 1);
  EXPECT_EQ(skinned.row(0), rest.row(0));  // dominated by the pinned bone: at rest
  EXPECT_GT(skinned(1, 0), 0);             // in the band: between
  EXPECT_LT(skinned(1, 0), 1);
  EXPECT_EQ(skinned.row(2), Eigen::RowVector3d::Ones());  // the pinned bone has 0.4 < 0.5: untouched
}

}  // namespace
}  // namespace zoo
