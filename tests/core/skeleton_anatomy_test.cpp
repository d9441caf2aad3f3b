// Body plans: the four legs, front/hind, left/right (names checked against the geometry), spine, head, tail;
// on the zoo skeletons, on mislabelled / unlabelled copies, on the other up axis, and the errors.
#include <set>
#include <Eigen/Geometry>

#include "support/test_skeletons.h"
#include "support/test_support.h"
#include "zoo/error.h"
#include "zoo/skeleton_anatomy.h"
#include "zoo/skeleton_io.h"

namespace {

using zoo::BodyPlan;
using zoo::LegId;
using zoo::Skeleton;
using zoo::Vec3;

constexpr LegId kLegs[] = {LegId::LeftHind, LegId::LeftFore, LegId::RightHind, LegId::RightFore};

Skeleton zoo_skeleton(const std::string& name) {
  return zoo::read_skeleton(std::string(ZOO_SOURCE_DIR) + "/examples/zoo/" + name + ".txt");
}

/// A copy with joint names changed by `rename` (positions and parents kept).
Skeleton renamed(const Skeleton& s, const std::function<std::string(int, const std::string&)>& rename) {
  std::vector<zoo::Joint> j = s.joints();
  for (size_t k = 0; k < j.size(); ++k) j[k].name = rename(static_cast<int>(k), j[k].name);
  return Skeleton(j);
}

/// A copy rotated by R (mesh coordinates).
Skeleton rotated(const Skeleton& s, const Eigen::Matrix3d& R) {
  std::vector<zoo::Joint> j = s.joints();
  for (auto& joint : j) joint.position = R * joint.position;
  return Skeleton(j);
}

std::string swap_side(const std::string& n) {
  if (n.size() > 2 && n.compare(n.size() - 2, 2, ".L") == 0) return n.substr(0, n.size() - 2) + ".R";
  if (n.size() > 2 && n.compare(n.size() - 2, 2, ".R") == 0) return n.substr(0, n.size() - 2) + ".L";
  return n;
}

struct Expect {
  const char* name;
  Vec3 forward;
};
// Facing directions of the zoo meshes (examples/zoo/skeletons.md); .L is the animal's left = up x forward.
const Expect kZoo[] = {{"cow", {1, 0, 0}}, {"camel", {0, 0, 1}}, {"elephant", {1, 0, 0}}, {"bear", {0, 0, 1}}};

void expect_same_legs(const Skeleton& s, const BodyPlan& a, const BodyPlan& b) {
  for (LegId id : kLegs) EXPECT_EQ(a.leg(id).joints, b.leg(id).joints) << zoo::leg_long_name(id);
  EXPECT_EQ(a.hind_girdle, b.hind_girdle);
  EXPECT_EQ(a.fore_girdle, b.fore_girdle);
  EXPECT_EQ(a.head, b.head);
  EXPECT_EQ(a.tail_chain, b.tail_chain);
}

TEST(SkeletonAnatomy, SplitSide) {
  EXPECT_EQ(zoo::split_side("thigh.L"), std::make_pair('L', std::string("thigh")));
  EXPECT_EQ(zoo::split_side("Hand_R"), std::make_pair('R', std::string("hand")));
  EXPECT_EQ(zoo::split_side("LeftFoot"), std::make_pair('L', std::string("foot")));
  EXPECT_EQ(zoo::split_side("right_shoulder"), std::make_pair('R', std::string("shoulder")));
  EXPECT_EQ(zoo::split_side("spine.001"), std::make_pair(char(0), std::string("spine")));
  EXPECT_EQ(zoo::split_side("hand.L.001"), std::make_pair('L', std::string("hand")));
  EXPECT_EQ(zoo::split_side("tail"), std::make_pair(char(0), std::string("tail")));
}

TEST(SkeletonAnatomy, ZooSkeletonsByName) {
  for (const Expect& e : kZoo) {
    SCOPED_TRACE(e.name);
    const Skeleton s = zoo_skeleton(e.name);
    const BodyPlan p = zoo::identify_body_plan(s, Vec3::UnitY());
    EXPECT_TRUE(p.legs_from_names);
    EXPECT_GT(p.forward.dot(e.forward), 0.95);
    EXPECT_EQ(s.joint(p.leg(LegId::LeftHind).girdle_joint()).name, "pelvis.L");
    EXPECT_EQ(s.joint(p.leg(LegId::RightHind).girdle_joint()).name, "pelvis.R");
    EXPECT_EQ(s.joint(p.leg(LegId::LeftFore).girdle_joint()).name, "shoulder.L");
    EXPECT_EQ(s.joint(p.leg(LegId::RightFore).girdle_joint()).name, "shoulder.R");
    EXPECT_EQ(s.joint(p.hind_girdle).name, "pelvis");
    EXPECT_EQ(s.joint(p.fore_girdle).name, "chest");
    ASSERT_GE(p.head, 0);
    EXPECT_EQ(s.joint(p.head).name, "head");
    ASSERT_FALSE(p.tail_chain.empty());
    EXPECT_EQ(s.joint(p.tail_chain.front()).name, "tail.001");
    EXPECT_EQ(s.joint(p.spine.front()).name, "pelvis");
    EXPECT_EQ(s.joint(p.spine.back()).name, "chest");
    // No side was corrected: the zoo files follow the convention.
    for (const std::string& n : p.notes) EXPECT_EQ(n.find("is named"), std::string::npos) << n;
  }
}

TEST(SkeletonAnatomy, ContradictingSideIsCorrectedAndReported) {
  // The original's bear: one hind leg .L and the fore leg on the same side .R. Swap the fore legs' sides.
  const Skeleton s = zoo_skeleton("cow");
  const std::set<std::string> fore_leg = {"shoulder", "upperarm", "forearm", "hand", "finger"};
  const Skeleton bad = renamed(s, [&fore_leg](int, const std::string& n) {
    return fore_leg.count(zoo::split_side(n).second) ? swap_side(n) : n;
  });
  const BodyPlan good = zoo::identify_body_plan(s, Vec3::UnitY());
  const BodyPlan p = zoo::identify_body_plan(bad, Vec3::UnitY());
  expect_same_legs(bad, good, p);
  int corrections = 0;
  for (const std::string& n : p.notes) corrections += n.find("is named") != std::string::npos;
  EXPECT_EQ(corrections, 2);
  EXPECT_EQ(bad.joint(p.leg(LegId::LeftFore).girdle_joint()).name, "shoulder.R");
}

TEST(SkeletonAnatomy, AllSidesSwapped) {
  for (const Expect& e : kZoo) {
    SCOPED_TRACE(e.name);
    const Skeleton s = zoo_skeleton(e.name);
    const Skeleton bad = renamed(s, [](int, const std::string& n) { return swap_side(n); });
    const BodyPlan p = zoo::identify_body_plan(bad, Vec3::UnitY());
    expect_same_legs(s, zoo::identify_body_plan(s, Vec3::UnitY()), p);
    int corrections = 0;
    for (const std::string& n : p.notes) corrections += n.find("is named") != std::string::npos;
    EXPECT_EQ(corrections, 4);
  }
}

TEST(SkeletonAnatomy, NoNamesGeometricFallback) {
  for (const Expect& e : kZoo) {
    SCOPED_TRACE(e.name);
    const Skeleton s = zoo_skeleton(e.name);
    const Skeleton anon = renamed(s, [](int k, const std::string&) { return "j" + std::to_string(k * 7 % 101); });
    const BodyPlan named = zoo::identify_body_plan(s, Vec3::UnitY());
    const BodyPlan p = zoo::identify_body_plan(anon, Vec3::UnitY());
    EXPECT_FALSE(p.legs_from_names);
    EXPECT_GT(p.forward.dot(e.forward), 0.95);
    for (LegId id : kLegs) EXPECT_EQ(p.leg(id).joints, named.leg(id).joints) << zoo::leg_long_name(id);
    EXPECT_EQ(p.hind_girdle, named.hind_girdle);
    EXPECT_EQ(p.fore_girdle, named.fore_girdle);
    EXPECT_EQ(p.tail_chain, named.tail_chain);
    EXPECT_FALSE(p.head_chain.empty());
  }
}

TEST(SkeletonAnatomy, ZUpAndRotated) {
  // The zoo skeletons turned Z-up (y -> z), and the test quadruped (Z-up) turned Y-up; also a yaw about up.
  const Eigen::Matrix3d y_to_z = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()).toRotationMatrix();
  for (const Expect& e : kZoo) {
    SCOPED_TRACE(e.name);
    const Skeleton s = zoo_skeleton(e.name);
    const BodyPlan ref = zoo::identify_body_plan(s, Vec3::UnitY());
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Vec3::UnitZ()).toRotationMatrix() * y_to_z;
    const Skeleton z = rotated(s, R);
    for (bool anon : {false, true}) {
      const Skeleton t = anon ? renamed(z, [](int k, const std::string&) { return "b" + std::to_string(k); }) : z;
      const BodyPlan p = zoo::identify_body_plan(t, Vec3::UnitZ());
      for (LegId id : kLegs) EXPECT_EQ(p.leg(id).joints, ref.leg(id).joints) << zoo::leg_long_name(id) << anon;
      EXPECT_GT(p.forward.dot(R * ref.forward), 0.999);
      EXPECT_NEAR(p.left.dot(R * ref.left), 1.0, 1e-9);
    }
  }
  const Skeleton q = zoo::test::quadruped();
  const BodyPlan pz = zoo::identify_body_plan(q, Vec3::UnitZ());
  EXPECT_GT(pz.forward.dot(Vec3::UnitX()), 0.99);
  EXPECT_EQ(q.joint(pz.leg(LegId::LeftHind).girdle_joint()).name, "hip.L");
  EXPECT_EQ(q.joint(pz.leg(LegId::RightFore).foot()).name, "hand.R");
}

TEST(SkeletonAnatomy, Errors) {
  // A skeleton with three limbs: a clear message naming what was found.
  zoo::test::SkeletonBuilder b;
  b.add("root", {0, 1, 0}, "");
  b.add("a1", {0.2, 0.5, 0}, "root");
  b.add("a2", {0.2, 0, 0}, "a1");
  b.add("b1", {-0.2, 0.5, 0}, "root");
  b.add("b2", {-0.2, 0, 0}, "b1");
  b.add("c1", {0, 0.5, 0.3}, "root");
  b.add("c2", {0, 0, 0.3}, "c1");
  try {
    zoo::identify_body_plan(b.build(), Vec3::UnitY());
    FAIL() << "expected InvalidInput";
  } catch (const zoo::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("found 3 leg candidate"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("four legs"), std::string::npos) << e.what();
  }
  EXPECT_THROW(zoo::identify_body_plan(zoo::test::quadruped(), Vec3::Zero()), zoo::InvalidInput);
  EXPECT_THROW(zoo::identify_body_plan(zoo::test::quadruped(), Vec3(NAN, 0, 1)), zoo::InvalidInput);
  // A single chain (a snake) has no legs at all.
  zoo::test::SkeletonBuilder snake;
  snake.add("s0", {0, 0, 0}, "");
  for (int k = 1; k < 6; ++k) snake.add("s" + std::to_string(k), {k * 0.1, 0, 0}, "s" + std::to_string(k - 1));
  EXPECT_THROW(zoo::identify_body_plan(snake.build(), Vec3::UnitY()), zoo::InvalidInput);
}

}  // namespace
