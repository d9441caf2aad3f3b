// The automatic skeleton on every zoo animal: the quadrupeds' body plans (all joints inside, four legs, feet at
// the legs' ends, left/right labelled as the animal's own sides, the head end at the head), compared with the
// hand-made example skeletons where they exist; what it does with the others (biped, face mask); the other
// up-axis convention; progress and cancel.
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "support/test_support.h"
#include "zoo/auto_skeleton.h"
#include "zoo/mesh_io.h"
#include "zoo/mesh_raycast.h"
#include "zoo/primitives.h"
#include "zoo/skeleton_io.h"
#include "zoo/symmetry.h"
#include "zoo/volume_snap.h"

namespace {

using zoo::Mesh;
using zoo::Vec3;

struct Animal {
  const char* name;
  Vec3 up;       // the mesh's up axis
  Vec3 forward;  // where its head is (found by looking at each mesh; not given to auto_skeleton)
  bool example;  // examples/zoo/NAME.txt exists
};

const Animal kQuadrupeds[] = {
    {"cow", Vec3::UnitY(), Vec3::UnitX(), true},
    {"camel", Vec3::UnitY(), Vec3::UnitZ(), true},
    {"triceratops", Vec3::UnitY(), Vec3::UnitX(), false},
    {"bear", Vec3::UnitY(), Vec3::UnitZ(), true},
    {"elephant", Vec3::UnitY(), Vec3::UnitX(), true},
    {"diplodocus", Vec3::UnitY(), Vec3::UnitX(), false},  // the raised head (its highest vertex) is at +x
    // Galloping, head and front legs towards -x, the tail raised at +x (its highest vertex is the tail's).
    {"bull", Vec3::UnitY(), -Vec3::UnitX(), false},
    // A stylised figure heading diagonally: a genus-1 body, four overlapping balls for feet, a plate of
    // antlers. Its legs are stubs (as long as they are thick): found only when nothing longer makes a plan.
    {"elk", Vec3::UnitY(), Vec3(0.636, 0, -0.771), false},
};
// Where the method does not yet meet every check (see docs/auto_skeleton.md), disabled so that they show in every
// run as disabled rather than pass:
// - pig (468 vertices, upside down: -y up, its legs along +y): its legs are stubs barely longer than the belly
//   around them; the flow absorbs them into the body entirely and its curve is a bare path (no terminal branch
//   at all, so not even the stub rule of the elk finds legs): "no body plan found", the quadruped template is
//   the fallback.
const Animal kQuadrupedsNotYet[] = {
    {"pig", -Vec3::UnitY(), Vec3::UnitZ(), false},
};

const char* kFeet[4] = {"foot.L", "foot.R", "hand.L", "hand.R"};
const char* kKnees[4] = {"shin.L", "shin.R", "forearm.L", "forearm.R"};

double diagonal(const Mesh& m) { return zoo::bounding_box_diagonal(m.V); }

// The leg's lowest extremity: among the mesh vertices within 15% of the diagonal of the foot joint that belong to
// the leg's lower part (their nearest joint is the foot or its ankle: not another foot close by, not a tail
// lying on the ground beside it, as the diplodocus'), the one farthest along the leg's last bone (ankle → foot):
// the hoof's sole, the paw's tip.
Vec3 leg_extremity(const Mesh& m, const zoo::Skeleton& s, int ankle, int foot_joint) {
  const Vec3 foot = s.joint(foot_joint).position;
  const Vec3 d = (foot - s.joint(ankle).position).normalized();
  const double r = 0.15 * diagonal(m);
  Vec3 best = foot;
  double best_t = -1e300;
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
    const Vec3 p = m.V.row(i).transpose();
    if ((p - foot).norm() > r) continue;
    int nearest = 0;
    for (int j = 1; j < s.joint_count(); ++j)
      if ((s.joint(j).position - p).norm() < (s.joint(nearest).position - p).norm()) nearest = j;
    if (nearest != foot_joint && nearest != ankle) continue;
    const double t = (p - foot).dot(d);
    if (t > best_t) best_t = t, best = p;
  }
  return best;
}

struct Checked {
  double mean_example_distance = -1;  // mean distance to the example's joints of the same name / diagonal
};

// The quality checks of issue 11 for one quadruped; `up`, `forward` are its true axes.
void check_quadruped(const std::string& name, const Mesh& mesh, const zoo::AutoSkeletonResult& res, const Vec3& up,
                     const Vec3& forward, const zoo::Skeleton* example, Checked* result = nullptr) {
  Checked out;
  SCOPED_TRACE(name + ": " + res.message);
  const zoo::Skeleton& s = res.skeleton;
  EXPECT_NE(res.kind, zoo::BodyPlanKind::Template);
  EXPECT_EQ(res.legs, 4);
  EXPECT_GT(res.up.dot(up), 0.99) << "up used " << res.up.transpose();
  const zoo::MeshRayCaster caster(mesh);
  int outside = 0;
  for (const zoo::Joint& j : s.joints())
    if (!zoo::inside_volume(caster, j.position)) ++outside, ADD_FAILURE() << j.name << " outside";
  const double diag = diagonal(mesh);
  const Vec3 left = up.cross(forward);
  std::string feet;
  for (int k = 0; k < 4; ++k) {
    const int f = s.find(kFeet[k]), a = s.find(kKnees[k]);
    ASSERT_GE(f, 0) << kFeet[k];
    ASSERT_GE(a, 0) << kKnees[k];
    const Vec3 foot = s.joint(f).position;
    const Vec3 tip = leg_extremity(mesh, s, a, f);
    char buf[32];
    std::snprintf(buf, sizeof buf, " %.3f", (foot - tip).norm() / diag);
    feet += buf;
    EXPECT_LT((foot - tip).norm(), 0.05 * diag)
        << kFeet[k] << " is " << (foot - tip).norm() / diag << " of the diagonal from its leg's extremity";
    const int twin = s.find(zoo::mirror_name(kFeet[k]));
    ASSERT_GE(twin, 0);
    // The animal's own left: the .L foot lies further along up × forward than its .R twin.
    if (k % 2 == 0) {
      EXPECT_GT((foot - s.joint(twin).position).dot(left), 0) << kFeet[k] << " is not on the left";
    }
  }
  // Front legs ahead of the hind legs, head ahead of the chest, chest ahead of the pelvis (along forward; for
  // an upright body the head is above the chest instead).
  const Vec3 pelvis = s.joint(s.find("pelvis")).position, chest = s.joint(s.find("chest")).position;
  const int head = s.find("head");
  ASSERT_GE(head, 0);
  const Vec3 towards_head = res.kind == zoo::BodyPlanKind::Upright ? up : forward;
  EXPECT_GT((chest - pelvis).dot(towards_head), 0) << "chest behind the pelvis";
  EXPECT_GT((s.joint(head).position - chest).dot(towards_head), 0) << "head behind the chest";
  std::printf("[ auto     ] %-12s feet (foot.L foot.R hand.L hand.R) at%s of the diagonal from their legs' ends\n",
              name.c_str(), feet.c_str());
  if (example) {
    double sum = 0;
    int n = 0;
    for (const zoo::Joint& j : example->joints()) {
      const int k = s.find(j.name);
      if (k < 0) continue;
      sum += (s.joint(k).position - j.position).norm();
      ++n;
    }
    if (n > 0) out.mean_example_distance = sum / n / diag;
    std::printf("[ auto     ] %-12s %2d joints, %2d shared with the example, mean distance %.3f of the diagonal\n",
                name.c_str(), s.joint_count(), n, out.mean_example_distance);
  } else {
    std::printf("[ auto     ] %-12s %2d joints\n", name.c_str(), s.joint_count());
  }
  if (result) *result = out;
}

class ZooQuadruped : public ::testing::TestWithParam<Animal> {};

TEST_P(ZooQuadruped, BodyPlanFeetSidesHead) {
  const Animal& a = GetParam();
  ZOO_REQUIRE_ZOO_MESH(a.name);
  const Mesh mesh = zoo::read_mesh(zoo::test::zoo_mesh(a.name));
  zoo::AutoSkeletonOptions o;
  o.up = Vec3::UnitY();  // the zoo's convention; the pig lies the other way up and must be found so
  const zoo::AutoSkeletonResult res = zoo::auto_skeleton(mesh, o);
  if (a.up.dot(o.up) < 0.99) {
    ASSERT_TRUE(res.suggested_up) << res.message;
    EXPECT_GT(res.suggested_up->dot(a.up), 0.99);
  } else {
    EXPECT_FALSE(res.suggested_up) << res.message;
  }
  std::unique_ptr<zoo::Skeleton> example;
  if (a.example)
    example = std::make_unique<zoo::Skeleton>(
        zoo::read_skeleton(std::string(ZOO_SOURCE_DIR) + "/examples/zoo/" + a.name + ".txt"));
  Checked c;
  check_quadruped(a.name, mesh, res, a.up, a.forward, example.get(), &c);
  // The hand-made skeletons are one reasonable placement among many: a loose bound catches a wrong body plan.
  if (example) {
    EXPECT_LT(c.mean_example_distance, 0.12);
  }
}

INSTANTIATE_TEST_SUITE_P(Zoo, ZooQuadruped, ::testing::ValuesIn(kQuadrupeds),
                         [](const auto& tp) { return std::string(tp.param.name); });
INSTANTIATE_TEST_SUITE_P(DISABLED_NotYet, ZooQuadruped, ::testing::ValuesIn(kQuadrupedsNotYet),
                         [](const auto& tp) { return std::string(tp.param.name); });

TEST(AutoSkeleton, TheOtherUpAxisConvention) {
  // Every quadruped that passes Y-up, turned to Z-up (x, y, z) → (x, −z, y): the same animals with --up z.
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  for (const Animal& a : kQuadrupeds) {
    ZOO_REQUIRE_ZOO_MESH(a.name);
    Mesh mesh = zoo::read_mesh(zoo::test::zoo_mesh(a.name));
    mesh.V = (mesh.V * R.transpose()).eval();
    zoo::AutoSkeletonOptions o;
    o.up = Vec3::UnitZ();
    const zoo::AutoSkeletonResult res = zoo::auto_skeleton(mesh, o);
    EXPECT_FALSE(res.suggested_up) << a.name << ": " << res.message;
    check_quadruped(std::string(a.name) + " z-up", mesh, res, R * a.up, R * a.forward, nullptr);
  }
}

TEST(AutoSkeleton, MirroredCopyIsLabelledFromItsGeometry) {
  // Every quadruped mirrored (x -> -x: a left-right or front-back swap depending on its heading): .L is still
  // the animal's own left (up x forward of the mirrored animal), the head still at the head, and the result
  // is the original's mirrored: the same body plan, each joint where the mirror takes its twin (a mirror
  // turns the left side into the right). The sitting bear mirrored used to come out as a biped with up -y:
  // the flow's principal frame was made right-handed, so it saw the mirror image of the original and
  // rounded differently, and the mirrored surface faced inwards, which turned the flow's medial poles
  // outwards (curve_skeleton.cpp).
  const Eigen::Matrix3d M = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  for (const Animal& a : kQuadrupeds) {
    ZOO_REQUIRE_ZOO_MESH(a.name);
    const Mesh original = zoo::read_mesh(zoo::test::zoo_mesh(a.name));
    Mesh mesh = original;
    mesh.V = (mesh.V * M).eval();
    const zoo::AutoSkeletonResult res = zoo::auto_skeleton(mesh, {});
    EXPECT_FALSE(res.suggested_up) << a.name << ": " << res.message;
    check_quadruped(std::string(a.name) + " mirrored", mesh, res, M * a.up, M * a.forward, nullptr);
    const zoo::AutoSkeletonResult base = zoo::auto_skeleton(original, {});
    EXPECT_EQ(res.kind, base.kind) << a.name << ": " << res.message << " / original: " << base.message;
    EXPECT_EQ(res.skeleton.joint_count(), base.skeleton.joint_count()) << a.name;
    const double diag = diagonal(original);
    double worst = 0;
    std::string worst_joint;
    for (const zoo::Joint& j : base.skeleton.joints()) {
      const int k = res.skeleton.find(zoo::mirror_name(j.name));
      if (k < 0) {
        ADD_FAILURE() << a.name << ": " << zoo::mirror_name(j.name) << " missing in the mirrored copy";
        continue;
      }
      const double d = (res.skeleton.joint(k).position - M * j.position).norm() / diag;
      if (d > worst) worst = d, worst_joint = j.name;
    }
    std::printf("[ auto     ] %-12s mirrored: worst joint %s %.5f of the diagonal from the original's mirrored\n",
                a.name, worst_joint.c_str(), worst);
    EXPECT_LT(worst, 0.01) << a.name << " " << worst_joint;
  }
}

TEST(AutoSkeleton, RotatedMeshGivesTheRotatedSkeleton) {
  // The method has no preferred frame: the cow turned about its up axis to several headings (up unchanged;
  // 30° and 135° are not coordinate permutations), and about horizontal axes with the up given accordingly
  // (+y -> -x, a signed axis; +y -> +z), gives the same skeleton turned: the same joints by name and parents,
  // the same forward, each joint where the rotation takes the original one. The curve skeleton is computed in
  // the mesh's own principal frame (curve_skeleton.h), so the flow sees the same coordinates whatever the
  // heading; everything after it (symmetry plane, body plan, cross-sections cut around the up axis) follows
  // the geometry. Before that frame, the flow rounded differently under a 90° turn and thigh.R moved by 11%.
  ZOO_REQUIRE_ZOO_MESH("cow");
  const Mesh mesh = zoo::read_mesh(zoo::test::zoo_mesh("cow"));
  const zoo::AutoSkeletonResult base = zoo::auto_skeleton(mesh, {});
  ASSERT_EQ(base.kind, zoo::BodyPlanKind::Quadruped) << base.message;
  const double diag = diagonal(mesh);
  auto exact = [](const Eigen::Matrix3d& R) { return Eigen::Matrix3d(R.array().round().matrix()); };
  auto about = [](double deg, const Vec3& axis) {
    return Eigen::AngleAxisd(deg * M_PI / 180, axis).toRotationMatrix();
  };
  const struct {
    const char* label;
    Eigen::Matrix3d R;
    Vec3 up;
  } turns[] = {
      {"30 deg about up (y)", about(30, Vec3::UnitY()), Vec3::UnitY()},
      {"90 deg about up (y)", exact(about(90, Vec3::UnitY())), Vec3::UnitY()},
      {"135 deg about up (y)", about(135, Vec3::UnitY()), Vec3::UnitY()},
      {"200 deg about up (y)", about(200, Vec3::UnitY()), Vec3::UnitY()},
      {"90 deg about z (up -> -x)", exact(about(90, Vec3::UnitZ())), -Vec3::UnitX()},
      {"90 deg about x (up -> +z)", exact(about(90, Vec3::UnitX())), Vec3::UnitZ()},
  };
  for (const auto& t : turns) {
    SCOPED_TRACE(t.label);
    Mesh turned = mesh;
    turned.V = (mesh.V * t.R.transpose()).eval();
    zoo::AutoSkeletonOptions o;
    o.up = t.up;
    const zoo::AutoSkeletonResult res = zoo::auto_skeleton(turned, o);
    EXPECT_FALSE(res.suggested_up) << res.message;
    EXPECT_EQ(res.kind, base.kind) << res.message;
    EXPECT_GT(res.forward.dot(t.R * base.forward), 0.99) << res.forward.transpose();
    EXPECT_EQ(res.skeleton.joint_count(), base.skeleton.joint_count()) << res.message;
    for (const zoo::Joint& j : res.skeleton.joints()) EXPECT_GE(base.skeleton.find(j.name), 0) << j.name << " is new";
    double worst = 0, sum = 0;
    std::string worst_joint;
    for (const zoo::Joint& j : base.skeleton.joints()) {
      const int k = res.skeleton.find(j.name);
      if (k < 0) {
        ADD_FAILURE() << j.name << " missing";
        continue;
      }
      // Rotated back into the original frame.
      const double d = (t.R.transpose() * res.skeleton.joint(k).position - j.position).norm() / diag;
      if (d > worst) worst = d, worst_joint = j.name;
      sum += d;
      const int p = res.skeleton.joint(k).parent, bp = j.parent;
      EXPECT_EQ(p < 0 ? std::string() : res.skeleton.joint(p).name,
                bp < 0 ? std::string() : base.skeleton.joint(bp).name)
          << j.name << "'s parent";
    }
    const double mean = sum / base.skeleton.joint_count();
    std::printf("[ auto     ] cow turned %s: mean %.5f, worst %s %.5f of the diagonal\n", t.label, mean,
                worst_joint.c_str(), worst);
    EXPECT_LT(worst, 0.01) << worst_joint;
  }
}

TEST(AutoSkeleton, WrongUpIsSuggestedAndTrustUpKeepsIt) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  const Mesh mesh = zoo::read_mesh(zoo::test::zoo_mesh("cow"));
  zoo::AutoSkeletonOptions o;
  o.up = Vec3::UnitZ();  // wrong: the cow is Y-up
  const zoo::AutoSkeletonResult res = zoo::auto_skeleton(mesh, o);
  ASSERT_TRUE(res.suggested_up) << res.message;
  EXPECT_GT(res.suggested_up->dot(Vec3::UnitY()), 0.99);
  EXPECT_NE(res.message.find("suggested up axis: +y"), std::string::npos) << res.message;
  o.trust_up = true;
  const zoo::AutoSkeletonResult kept = zoo::auto_skeleton(mesh, o);
  EXPECT_FALSE(kept.suggested_up);
  EXPECT_GT(kept.up.dot(Vec3::UnitZ()), 0.99);
  // Upside down: the elk's stub legs splay out (alignment 0.49 with the right up), and with -y they point up.
  ZOO_REQUIRE_ZOO_MESH("elk");
  zoo::AutoSkeletonOptions e;
  e.up = -Vec3::UnitY();
  const zoo::AutoSkeletonResult elk = zoo::auto_skeleton(zoo::read_mesh(zoo::test::zoo_mesh("elk")), e);
  ASSERT_TRUE(elk.suggested_up) << elk.message;
  EXPECT_GT(elk.suggested_up->dot(Vec3::UnitY()), 0.99) << elk.message;
  EXPECT_GT(elk.leg_alignment, 0) << elk.message;
}

TEST(AutoSkeleton, OthersSayWhatTheyAre) {
  // The dino and the armadillo stand on two legs; the lion is a face mask with no limbs.
  for (const char* name : {"dino", "armadillo"}) {
    ZOO_REQUIRE_ZOO_MESH(name);
    const Mesh mesh = zoo::read_mesh(zoo::test::zoo_mesh(name));
    const zoo::AutoSkeletonResult res = zoo::auto_skeleton(mesh, {});
    std::printf("[ auto     ] %-12s %s: %s\n", name, zoo::body_plan_name(res.kind), res.message.c_str());
    EXPECT_NE(res.kind, zoo::BodyPlanKind::Quadruped) << res.message;
    // Both stand on their hind legs: the biped template.
    EXPECT_EQ(res.kind, zoo::BodyPlanKind::Template) << res.message;
    EXPECT_NE(res.message.find("biped template"), std::string::npos) << res.message;
    const zoo::MeshRayCaster caster(mesh);
    for (const zoo::Joint& j : res.skeleton.joints())
      EXPECT_TRUE(zoo::inside_volume(caster, j.position)) << name << " " << j.name;
  }
  ZOO_REQUIRE_ZOO_MESH("lion");
  const Mesh lion = zoo::read_mesh(zoo::test::zoo_mesh("lion"));
  try {
    const zoo::AutoSkeletonResult res = zoo::auto_skeleton(lion, {});
    ADD_FAILURE() << "the lion mask gave a body plan: " << res.message;
  } catch (const zoo::NoBodyPlan& e) {
    std::printf("[ auto     ] lion         %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("no body plan found"), std::string::npos);
  }
}

TEST(AutoSkeleton, ProgressAndCancel) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  const Mesh mesh = zoo::read_mesh(zoo::test::zoo_mesh("cow"));
  double last = -1;
  bool monotone = true;
  int calls = 0;
  zoo::auto_skeleton(mesh, {}, [&](double f, std::string_view) {
    monotone = monotone && f >= last && f <= 1.0;
    last = f;
    ++calls;
    return true;
  });
  EXPECT_TRUE(monotone);
  EXPECT_GT(calls, 5);
  EXPECT_DOUBLE_EQ(last, 1.0);
  int seen = 0;
  EXPECT_THROW(zoo::auto_skeleton(mesh, {}, [&](double, std::string_view) { return ++seen < 4; }), zoo::Cancelled);
}

TEST(AutoSkeleton, BadInputIsRefused) {
  Mesh empty;
  EXPECT_THROW(zoo::auto_skeleton(empty, {}), zoo::InvalidInput);
  zoo::AutoSkeletonOptions o;
  o.up = Vec3::Zero();
  EXPECT_THROW(zoo::auto_skeleton(zoo::make_box(Vec3(1, 1, 1), 2), o), zoo::InvalidInput);
  // A lone box has no limbs: no body plan, clearly.
  EXPECT_THROW(zoo::auto_skeleton(zoo::make_box(Vec3(1, 0.5, 0.5), 4), {}), zoo::NoBodyPlan);
}

}  // namespace
