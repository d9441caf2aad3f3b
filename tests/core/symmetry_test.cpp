// Symmetry plane, mirror map of joints, the inside test / cross-section centring, and the skeleton templates.
#include <Eigen/Geometry>
#include <cmath>

#include "support/test_support.h"
#include "zoo/error.h"
#include "zoo/mesh_io.h"
#include "zoo/mesh_raycast.h"
#include "zoo/primitives.h"
#include "zoo/skeleton_io.h"
#include "zoo/skeleton_template.h"
#include "zoo/symmetry.h"
#include "zoo/volume_snap.h"

namespace {

using zoo::Mesh;
using zoo::Vec3;

Mesh join(const Mesh& a, const Mesh& b) {
  Mesh m;
  m.V.resize(a.V.rows() + b.V.rows(), 3);
  m.V << a.V, b.V;
  m.F.resize(a.F.rows() + b.F.rows(), 3);
  m.F << a.F, (b.F.array() + static_cast<int>(a.V.rows())).matrix();
  return m;
}

Mesh moved(Mesh m, const Eigen::Matrix3d& R, const Vec3& t) {
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) m.V.row(i) = (R * m.V.row(i).transpose() + t).transpose();
  return m;
}

// A symmetric "animal": a long box body with a head sphere at +X and a tail stub; symmetric only across the
// plane z = 0. The head is finely meshed, the body coarsely (non-uniform sampling).
Mesh toy_animal() {
  Mesh body = zoo::make_box(Vec3(2.0, 0.8, 0.6), 2);
  Mesh head = moved(zoo::make_sphere(0.35, 24, 48), Eigen::Matrix3d::Identity(), Vec3(1.2, 0.5, 0));
  Mesh tail = moved(zoo::make_box(Vec3(0.6, 0.1, 0.1), 1), Eigen::Matrix3d::Identity(), Vec3(-1.2, 0.3, 0));
  return join(join(body, head), tail);
}

TEST(Symmetry, FindsThePlaneOfAGeneratedAnimalInAnyPlacement) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Vec3(0.3, 1, 0.2).normalized()).toRotationMatrix();
  const Vec3 t(3, -1, 2);
  const Mesh m = moved(toy_animal(), R, t);
  const zoo::SymmetryPlane p = zoo::find_symmetry_plane(m);
  EXPECT_GT(std::abs(p.normal.dot(R * Vec3::UnitZ())), 0.995) << p.normal.transpose();
  EXPECT_NEAR(p.signed_distance(t), 0.0, 0.02);
  EXPECT_GT(p.confidence, 0.7);
  // With the up axis given the plane contains it.
  zoo::SymmetryOptions o;
  o.up = R * Vec3::UnitY();
  const zoo::SymmetryPlane q = zoo::find_symmetry_plane(m, o);
  EXPECT_NEAR(q.normal.dot(*o.up), 0.0, 1e-9);
  EXPECT_GT(std::abs(q.normal.dot(R * Vec3::UnitZ())), 0.995);
}

TEST(Symmetry, SurvivesHolesAndAnAsymmetricPart) {
  Mesh m = toy_animal();
  // Holes: drop every 7th triangle of the head; a raised "leg" on one side only.
  Mesh holed;
  holed.V = m.V;
  std::vector<int> keep;
  for (int f = 0; f < m.face_count(); ++f)
    if (!(f > 200 && f % 7 == 0)) keep.push_back(f);
  holed.F.resize(static_cast<Eigen::Index>(keep.size()), 3);
  for (size_t i = 0; i < keep.size(); ++i) holed.F.row(static_cast<Eigen::Index>(i)) = m.F.row(keep[i]);
  const Mesh leg = moved(zoo::make_box(Vec3(0.15, 0.5, 0.15), 1), Eigen::Matrix3d::Identity(), Vec3(0.6, -0.5, 0.22));
  const zoo::SymmetryPlane p = zoo::find_symmetry_plane(join(holed, leg));
  EXPECT_GT(std::abs(p.normal.z()), 0.99) << p.normal.transpose();
  EXPECT_NEAR(p.point.z(), 0.0, 0.03);
}

TEST(Symmetry, ConfidenceIsLowForAnAsymmetricShape) {
  // An L-shaped pair of boxes of different sizes has no mirror plane through its centroid.
  const Mesh a = zoo::make_box(Vec3(2.0, 0.3, 0.3), 2);
  const Mesh b = moved(zoo::make_box(Vec3(0.3, 1.4, 0.5), 2), Eigen::AngleAxisd(0.4, Vec3::UnitX()).toRotationMatrix(),
                       Vec3(0.85, 0.6, 0.1));
  const zoo::SymmetryPlane p = zoo::find_symmetry_plane(join(a, b));
  const zoo::SymmetryPlane s = zoo::find_symmetry_plane(toy_animal());
  EXPECT_LT(p.confidence, s.confidence);
  EXPECT_GT(p.error / p.spacing, s.error / s.spacing);
}

TEST(Symmetry, ZooAnimalsHaveTheirLeftRightPlane) {
  // The normal is the left/right axis found when the example skeletons were made (examples_test.cpp).
  const struct {
    const char* name;
    Vec3 left_axis;
  } cases[] = {{"cow", Vec3::UnitZ()}, {"camel", Vec3::UnitX()}, {"bear", Vec3::UnitX()}, {"elephant", Vec3::UnitZ()}};
  for (const auto& c : cases) {
    ZOO_REQUIRE_ZOO_MESH(c.name);
    const Mesh m = zoo::read_mesh(zoo::test::zoo_mesh(c.name));
    zoo::SymmetryOptions o;
    o.up = Vec3::UnitY();
    const zoo::SymmetryPlane p = zoo::find_symmetry_plane(m, o);
    // The elephant's pose is not symmetric (raised trunk, lifted leg): a looser bound.
    EXPECT_GT(std::abs(p.normal.dot(c.left_axis)), std::string(c.name) == "elephant" ? 0.9 : 0.98) << c.name;
    EXPECT_GT(p.confidence, 0.0) << c.name;
  }
}

TEST(Symmetry, MirrorNamesAndJointMap) {
  EXPECT_EQ(zoo::mirror_name("foot.L"), "foot.R");
  EXPECT_EQ(zoo::mirror_name("ear_r"), "ear_l");
  EXPECT_EQ(zoo::mirror_name("head"), "head");
  EXPECT_EQ(zoo::mirror_name(".L"), ".L");  // no base name: not a side suffix
  ZOO_REQUIRE_ZOO_MESH("cow");
  const zoo::Skeleton cow = zoo::read_skeleton(std::string(ZOO_SOURCE_DIR) + "/examples/zoo/cow.txt");
  zoo::SymmetryPlane plane;
  plane.normal = Vec3::UnitZ();
  const std::vector<int> by_name = zoo::mirror_joint_map(cow, plane);
  for (int j = 0; j < cow.joint_count(); ++j)
    EXPECT_EQ(cow.joint(by_name[j]).name, zoo::mirror_name(cow.joint(j).name));
  // Without side names the same twins come from the geometry.
  std::vector<zoo::Joint> joints = cow.joints();
  for (size_t j = 0; j < joints.size(); ++j) joints[j].name = "j" + std::to_string(j);
  const std::vector<int> by_geometry = zoo::mirror_joint_map(zoo::Skeleton(joints), plane);
  EXPECT_EQ(by_geometry, by_name);
}

TEST(VolumeSnap, InsideTestAndCentring) {
  const Mesh box = zoo::make_box(Vec3(2, 1, 0.5), 3);
  const zoo::MeshRayCaster c(box);
  EXPECT_TRUE(zoo::inside_volume(c, Vec3(0.9, 0.4, 0.2)));
  EXPECT_FALSE(zoo::inside_volume(c, Vec3(1.1, 0, 0)));
  const Vec3 q = zoo::centre_in_cross_section(c, Vec3(0.5, 0.3, -0.2), Vec3::UnitX());
  EXPECT_NEAR(q.x(), 0.5, 1e-9);
  EXPECT_NEAR(q.y(), 0.0, 1e-9);
  EXPECT_NEAR(q.z(), 0.0, 1e-9);
  // Outside: moved into the nearest inside interval.
  const Vec3 s = zoo::snap_inside(c, Vec3(0.5, 0.9, 0), Vec3::UnitX());
  EXPECT_TRUE(zoo::inside_volume(c, s));
}

TEST(SkeletonTemplate, EveryTemplateFitsInsideWithTheConventionsSides) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  const Mesh cow = zoo::read_mesh(zoo::test::zoo_mesh("cow"));
  const zoo::MeshRayCaster caster(cow);
  // The cow faces +X, Y-up: its left (up × forward) is -Z.
  zoo::TemplateFitOptions o;
  o.up = Vec3::UnitY();
  o.forward = Vec3::UnitX();
  for (auto t : {zoo::SkeletonTemplate::Quadruped, zoo::SkeletonTemplate::QuadrupedNoTail, zoo::SkeletonTemplate::Biped,
                 zoo::SkeletonTemplate::Bird, zoo::SkeletonTemplate::Chain}) {
    const zoo::Skeleton s = zoo::fit_skeleton_template(cow, t, o, &caster);
    EXPECT_EQ(zoo::parse_skeleton_template(zoo::skeleton_template_name(t)), t);
    int outside = 0;
    for (const zoo::Joint& j : s.joints()) {
      outside += !zoo::inside_volume(caster, j.position);
      if (j.name.size() > 2 && j.name.substr(j.name.size() - 2) == ".L") {
        const int r = s.find(zoo::mirror_name(j.name));
        ASSERT_GE(r, 0) << j.name;
        EXPECT_LT(j.position.z(), s.joint(r).position.z()) << zoo::skeleton_template_name(t) << " " << j.name;
      }
    }
    EXPECT_EQ(outside, 0) << zoo::skeleton_template_name(t);
  }
  const zoo::Skeleton q = zoo::fit_skeleton_template(cow, zoo::SkeletonTemplate::Quadruped, o, &caster);
  EXPECT_GT(q.joint(q.find("head")).position.x(), q.joint(q.find("pelvis")).position.x());
  EXPECT_LT(q.joint(q.find("foot.L")).position.y(), q.joint(q.find("pelvis.L")).position.y());
  o.forward = Vec3::UnitY();
  EXPECT_THROW(zoo::fit_skeleton_template(cow, zoo::SkeletonTemplate::Biped, o), zoo::InvalidInput);
  EXPECT_FALSE(zoo::parse_skeleton_template("octopus"));
}

}  // namespace
