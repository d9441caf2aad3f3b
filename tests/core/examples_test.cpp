// The example skeletons under examples/zoo/: they load, every joint (and every bone) lies inside its zoo mesh
// (ray-parity point-in-mesh test, implemented here), the left side is the animal's left, and the pseudo
// mesh builds as one connected piece.
#include <Eigen/Geometry>
#include <algorithm>
#include <functional>
#include <numeric>
#include <set>

#include "support/test_support.h"
#include "zoo/mesh_io.h"
#include "zoo/primitives.h"
#include "zoo/pseudo_mesh.h"
#include "zoo/skeleton_io.h"

namespace {

using zoo::Vec3;

struct Example {
  const char* name;
  Vec3 up;       // the mesh's up axis
  Vec3 forward;  // where the animal faces
};

// Axes found by inspecting each mesh (bounding boxes, leg clusters, where the head is).
const Example kExamples[] = {
    {"bear", {0, 1, 0}, {0, 0, 1}},      // sitting teddy bear, Y-up, facing +Z
    {"cow", {0, 1, 0}, {1, 0, 0}},       // Y-up, head at +X
    {"elephant", {0, 1, 0}, {1, 0, 0}},  // Y-up, head and raised trunk at +X, front-left leg lifted
    {"camel", {0, 1, 0}, {0, 0, 1}},     // Y-up, head at +Z
};

std::string skeleton_path(const std::string& name) {
  return std::string(ZOO_SOURCE_DIR) + "/examples/zoo/" + name + ".txt";
}

// Number of triangles a ray from p along d crosses (Möller–Trumbore, hits at t > 0).
int ray_crossings(const zoo::Mesh& m, const Vec3& p, const Vec3& d) {
  int n = 0;
  for (int f = 0; f < m.face_count(); ++f) {
    const Vec3 a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    const Vec3 e1 = b - a, e2 = c - a, pv = d.cross(e2);
    const double det = e1.dot(pv);
    if (std::abs(det) < 1e-14) continue;
    const double inv = 1.0 / det;
    const Vec3 tv = p - a;
    const double u = tv.dot(pv) * inv;
    if (u < 0 || u > 1) continue;
    const Vec3 qv = tv.cross(e1);
    const double v = d.dot(qv) * inv;
    if (v < 0 || u + v > 1) continue;
    if (e2.dot(qv) * inv > 1e-12) ++n;
  }
  return n;
}

// Inside a closed mesh: odd crossing counts along a majority of three skew directions (a ray grazing an
// edge or a vertex can miscount; three independent rays outvote it).
bool inside(const zoo::Mesh& m, const Vec3& p) {
  static const Vec3 dirs[3] = {Vec3(0.5773, 0.5774, 0.5775).normalized(), Vec3(-0.31, 0.82, -0.48).normalized(),
                               Vec3(0.9, -0.3, 0.31).normalized()};
  int odd = 0;
  for (const Vec3& d : dirs) odd += ray_crossings(m, p, d) % 2;
  return odd >= 2;
}

TEST(PointInMesh, RayParityOnABoxAndASphere) {
  // The test's own point-in-mesh test must be right before it judges the examples.
  const zoo::Mesh box = zoo::make_box(Vec3(2, 1, 0.5), 3);
  EXPECT_TRUE(inside(box, Vec3(0, 0, 0)));
  EXPECT_TRUE(inside(box, Vec3(0.99, 0.49, 0.24)));
  EXPECT_FALSE(inside(box, Vec3(1.01, 0, 0)));
  EXPECT_FALSE(inside(box, Vec3(0, 0, -0.26)));
  const zoo::Mesh sphere = zoo::make_sphere(1.0, 24, 48);
  EXPECT_TRUE(inside(sphere, Vec3(0.5, 0.5, 0.5)));
  EXPECT_FALSE(inside(sphere, Vec3(0.6, 0.6, 0.6)));  // |p| = 1.04
  ZOO_REQUIRE_ZOO_MESH("cow");
  const zoo::Mesh cow = zoo::read_mesh(zoo::test::zoo_mesh("cow"));
  EXPECT_FALSE(inside(cow, Vec3(0, 0.29, 0)));  // above the cow's back
  EXPECT_TRUE(inside(cow, Vec3(0, 0.05, 0)));   // the middle of its body
}

class ExampleSkeleton : public ::testing::TestWithParam<Example> {};

TEST_P(ExampleSkeleton, LoadsWithAQuadrupedLayout) {
  const Example& ex = GetParam();
  const zoo::Skeleton s = zoo::read_skeleton(skeleton_path(ex.name));
  EXPECT_GE(s.joint_count(), 25);
  EXPECT_EQ(s.joint(s.root()).name, "pelvis");
  for (const char* needed : {"head", "tail.001", "pelvis.L", "pelvis.R", "shoulder.L", "shoulder.R"})
    EXPECT_GE(s.find(needed), 0) << ex.name << " has no joint " << needed;
  // Four limbs of at least three bones below the girdle joint: count bones from each girdle joint to its leaf.
  for (const char* girdle : {"pelvis.L", "pelvis.R", "shoulder.L", "shoulder.R"}) {
    int j = s.find(girdle), bones = 0;
    while (j >= 0 && !s.children(j).empty()) {
      ASSERT_EQ(s.children(j).size(), 1u) << ex.name << ": limb " << girdle << " branches";
      j = s.children(j)[0];
      ++bones;
    }
    EXPECT_GE(bones, 3) << ex.name << " limb " << girdle;
  }
  // ".L" is the animal's left: every X.L has an X.R and lies to the left of it (left = up x forward).
  const Vec3 left = ex.up.cross(ex.forward);
  int pairs = 0;
  for (const zoo::Joint& j : s.joints()) {
    if (j.name.size() < 3 || j.name.compare(j.name.size() - 2, 2, ".L") != 0) continue;
    const std::string r = j.name.substr(0, j.name.size() - 2) + ".R";
    const int k = s.find(r);
    ASSERT_GE(k, 0) << ex.name << ": " << j.name << " has no " << r;
    EXPECT_GT((j.position - s.joint(k).position).dot(left), 0.01)
        << ex.name << ": " << j.name << " is not left of " << r;
    ++pairs;
  }
  EXPECT_GE(pairs, 8);
  EXPECT_GT((s.joint(s.find("head")).position - s.joint(s.root()).position).dot(ex.forward), 0) << ex.name;
}

TEST_P(ExampleSkeleton, EveryJointAndBoneLiesInsideTheMesh) {
  const Example& ex = GetParam();
  ZOO_REQUIRE_ZOO_MESH(ex.name);
  const zoo::Mesh mesh = zoo::read_mesh(zoo::test::zoo_mesh(ex.name));
  const zoo::Skeleton s = zoo::read_skeleton(skeleton_path(ex.name));
  for (const zoo::Joint& j : s.joints())
    EXPECT_TRUE(inside(mesh, j.position)) << ex.name << ": joint " << j.name << " at " << j.position.transpose();
  // Bones too (bone heat's visibility tests and the skinning rely on bones inside the body).
  for (const zoo::Bone& b : s.bones())
    for (double t = 0.1; t < 0.95; t += 0.1) {
      const Vec3 p = (1 - t) * s.joint(b.parent_joint).position + t * s.joint(b.child_joint).position;
      EXPECT_TRUE(inside(mesh, p)) << ex.name << ": bone " << s.joint(b.parent_joint).name << " -> "
                                   << s.joint(b.child_joint).name << " leaves the mesh at t = " << t;
    }
}

TEST_P(ExampleSkeleton, PseudoMeshIsOneConnectedPiece) {
  const Example& ex = GetParam();
  const zoo::Skeleton s = zoo::read_skeleton(skeleton_path(ex.name));
  const zoo::PseudoMesh pm = zoo::build_pseudo_mesh(s);
  ASSERT_NO_THROW(zoo::validate_mesh(pm.mesh));
  std::vector<int> parent(pm.mesh.vertex_count());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
  for (int f = 0; f < pm.mesh.face_count(); ++f)
    for (int k = 0; k < 3; ++k) parent[find(pm.mesh.F(f, k))] = find(pm.mesh.F(f, (k + 1) % 3));
  std::set<int> roots;
  for (int v = 0; v < pm.mesh.vertex_count(); ++v) roots.insert(find(v));
  EXPECT_EQ(roots.size(), 1u) << ex.name;
  for (int j = 0; j < s.joint_count(); ++j) EXPECT_EQ(Vec3(pm.mesh.V.row(pm.joint_vertex[j])), s.joint(j).position);
  for (int f = 0; f < pm.mesh.face_count(); ++f) {
    const Vec3 a = pm.mesh.V.row(pm.mesh.F(f, 0)), b = pm.mesh.V.row(pm.mesh.F(f, 1)),
               c = pm.mesh.V.row(pm.mesh.F(f, 2));
    EXPECT_GT((b - a).cross(c - a).norm(), 1e-4 * pm.delta * pm.delta) << ex.name << " triangle " << f;
  }
}

INSTANTIATE_TEST_SUITE_P(Zoo, ExampleSkeleton, ::testing::ValuesIn(kExamples),
                         [](const ::testing::TestParamInfo<Example>& tp) { return std::string(tp.param.name); });

}  // namespace
