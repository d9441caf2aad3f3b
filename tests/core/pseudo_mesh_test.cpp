// The pseudo mesh: one connected piece, joints on their vertices, bones with rank-3 vertex sets, sound
// triangles, per-bone δ, untwisted boxes; reading and writing the original's OFF + match files.
#include "zoo/pseudo_mesh.h"

#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <set>

#include "support/test_skeletons.h"
#include "support/test_support.h"
#include "zoo/error.h"
#include "zoo/skeleton_io.h"

namespace {

using zoo::Joint;
using zoo::PseudoMesh;
using zoo::Skeleton;
using zoo::Vec3;

Skeleton chain(const std::vector<Vec3>& points) {
  std::vector<Joint> j;
  for (size_t k = 0; k < points.size(); ++k) j.push_back({"j" + std::to_string(k), points[k], static_cast<int>(k) - 1});
  return Skeleton(j);
}

int components(const zoo::Mesh& m) {
  std::vector<int> parent(m.vertex_count());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
  for (int f = 0; f < m.face_count(); ++f)
    for (int k = 0; k < 3; ++k) parent[find(m.F(f, k))] = find(m.F(f, (k + 1) % 3));
  std::set<int> roots;
  for (int v = 0; v < m.vertex_count(); ++v) roots.insert(find(v));
  return static_cast<int>(roots.size());
}

double triangle_area(const zoo::Mesh& m, int f) {
  const Vec3 a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
  return 0.5 * (b - a).cross(c - a).norm();
}

// Smallest over largest singular value of the centred vertex set: > 0 means it spans 3D.
double rank3_ratio(const zoo::Points& V, const std::vector<int>& idx) {
  Eigen::MatrixXd P(idx.size(), 3);
  for (size_t k = 0; k < idx.size(); ++k) P.row(k) = V.row(idx[k]);
  P.rowwise() -= P.colwise().mean();
  const auto sv = Eigen::JacobiSVD<Eigen::MatrixXd>(P).singularValues();
  return sv(2) / sv(0);
}

// Every structural property the ARAP + rigid-fit pipeline relies on.
void expect_sound(const Skeleton& s, const PseudoMesh& pm, const std::vector<double>& bone_delta) {
  const zoo::Mesh& m = pm.mesh;
  EXPECT_NO_THROW(zoo::validate_mesh(m));
  EXPECT_EQ(components(m), 1) << "pseudo mesh must be ONE connected piece";
  // Every vertex is used by a face.
  std::vector<int> used(m.vertex_count(), 0);
  for (int f = 0; f < m.face_count(); ++f)
    for (int k = 0; k < 3; ++k) used[m.F(f, k)]++;
  for (int v = 0; v < m.vertex_count(); ++v) EXPECT_GT(used[v], 0) << "isolated vertex " << v;
  // Joints sit exactly on their vertices.
  ASSERT_EQ(static_cast<int>(pm.joint_vertex.size()), s.joint_count());
  for (int j = 0; j < s.joint_count(); ++j) {
    const int v = pm.joint_vertex[j];
    ASSERT_GE(v, 0);
    ASSERT_LT(v, m.vertex_count());
    EXPECT_EQ(Vec3(m.V.row(v)), s.joint(j).position) << s.joint(j).name;
  }
  // No degenerate and no duplicate triangle.
  double min_delta = *std::min_element(bone_delta.begin(), bone_delta.end());
  std::set<std::array<int, 3>> seen;
  for (int f = 0; f < m.face_count(); ++f) {
    EXPECT_GT(triangle_area(m, f), 1e-3 * min_delta * min_delta) << "triangle " << f;
    std::array<int, 3> key = {m.F(f, 0), m.F(f, 1), m.F(f, 2)};
    std::sort(key.begin(), key.end());
    EXPECT_TRUE(seen.insert(key).second) << "duplicate triangle " << f;
  }
  // Maps: consistent inverses; each bone holds both its joints' vertices; rank 3; ring vertices at δ_b.
  ASSERT_EQ(static_cast<int>(pm.bone_vertices.size()), s.bone_count());
  ASSERT_EQ(static_cast<int>(pm.vertex_bones.size()), m.vertex_count());
  for (int b = 0; b < s.bone_count(); ++b) {
    const auto& bv = pm.bone_vertices[b];
    EXPECT_TRUE(std::is_sorted(bv.begin(), bv.end()));
    const int pj = s.bone(b).parent_joint, cj = s.bone(b).child_joint;
    EXPECT_TRUE(std::count(bv.begin(), bv.end(), pm.joint_vertex[pj]));
    EXPECT_TRUE(std::count(bv.begin(), bv.end(), pm.joint_vertex[cj]));
    EXPECT_GT(rank3_ratio(m.V, bv), 0.05) << "bone " << b << " vertex set does not span 3D";
    for (int v : bv) {
      const auto& vb = pm.vertex_bones[v];
      EXPECT_TRUE(std::count(vb.begin(), vb.end(), b)) << "vertex_bones / bone_vertices disagree";
      if (v == pm.joint_vertex[pj] || v == pm.joint_vertex[cj]) continue;
      const Vec3 x = m.V.row(v);
      const double d = std::min((x - s.joint(pj).position).norm(), (x - s.joint(cj).position).norm());
      EXPECT_NEAR(d, bone_delta[b], 1e-12 * s.scale()) << "bone " << b << " ring vertex " << v;
    }
  }
  for (int v = 0; v < m.vertex_count(); ++v)
    for (int b : pm.vertex_bones[v])
      EXPECT_TRUE(std::binary_search(pm.bone_vertices[b].begin(), pm.bone_vertices[b].end(), v));
}

std::vector<double> uniform(const Skeleton& s, double d) { return std::vector<double>(s.bone_count(), d); }

TEST(PseudoMesh, DefaultDeltaIsAQuarterOfTheMeanBoneLength) {
  const Skeleton s = chain({{0, 0, 0}, {0, 0, 1}, {0, 0, 3}});
  EXPECT_DOUBLE_EQ(zoo::default_pseudo_delta(s), 0.25 * 1.5);
  EXPECT_DOUBLE_EQ(zoo::build_pseudo_mesh(s).delta, 0.375);
  EXPECT_DOUBLE_EQ(zoo::build_pseudo_mesh(s, {0.1, {}}).delta, 0.1);
}

TEST(PseudoMesh, SingleBoneIsAClosedOutwardPrism) {
  const Skeleton s = chain({{0, 0, 0}, {0.3, 0.4, 1.2}});
  const double d = 0.1;
  const PseudoMesh pm = zoo::build_pseudo_mesh(s, {d, {}});
  expect_sound(s, pm, uniform(s, d));
  EXPECT_EQ(pm.mesh.vertex_count(), 2 + 8);
  EXPECT_EQ(pm.mesh.face_count(), 8 + 8);
  // Closed and consistently oriented: every directed edge appears once and its reverse once.
  std::map<std::pair<int, int>, int> directed;
  for (int f = 0; f < pm.mesh.face_count(); ++f)
    for (int k = 0; k < 3; ++k) directed[{pm.mesh.F(f, k), pm.mesh.F(f, (k + 1) % 3)}]++;
  for (const auto& [e, n] : directed) {
    EXPECT_EQ(n, 1);
    EXPECT_EQ(directed.count({e.second, e.first}), 1u);
  }
  // Outward: positive signed volume = length * side^2 = 1.3 * (d * sqrt 2)^2.
  double vol = 0;
  for (int f = 0; f < pm.mesh.face_count(); ++f) {
    const Vec3 a = pm.mesh.V.row(pm.mesh.F(f, 0)), b = pm.mesh.V.row(pm.mesh.F(f, 1)),
               c = pm.mesh.V.row(pm.mesh.F(f, 2));
    vol += a.dot(b.cross(c)) / 6.0;
  }
  EXPECT_NEAR(vol, 1.3 * 2 * d * d, 1e-12);
}

TEST(PseudoMesh, ChainSharesOneRingPerJoint) {
  // A gently bending chain (bends < 60°): one ring per joint, shared by the two bones that meet there.
  const Skeleton s = chain({{0, 0, 0}, {0, 0, 1}, {0, 0.4, 1.9}, {0, 1.2, 2.4}, {0, 2.2, 2.5}});
  const PseudoMesh pm = zoo::build_pseudo_mesh(s, {0.15, {}});
  expect_sound(s, pm, uniform(s, 0.15));
  EXPECT_EQ(pm.mesh.vertex_count(), 5 * 5);
  EXPECT_EQ(pm.mesh.face_count(), 5 * 4 + 4 * 8);
  // Consecutive bones share their joint's ring: 4 ring vertices + the centre in common.
  for (int b = 0; b + 1 < s.bone_count(); ++b) {
    std::vector<int> common;
    std::set_intersection(pm.bone_vertices[b].begin(), pm.bone_vertices[b].end(), pm.bone_vertices[b + 1].begin(),
                          pm.bone_vertices[b + 1].end(), std::back_inserter(common));
    EXPECT_EQ(common.size(), 5u) << "bones " << b << " and " << b + 1;
  }
}

TEST(PseudoMesh, BoxesAreNotTwisted) {
  // Parallel transport: for every bone, ring vertex k at the parent end and ring vertex k at the child end
  // point the same way around the bone (projected perpendicular to it), so no box side crosses the box.
  const Skeleton s = zoo::test::compact_quadruped();
  const PseudoMesh pm = zoo::build_pseudo_mesh(s);
  int checked = 0;
  for (int b = 0; b < s.bone_count(); ++b) {
    const Vec3 p = s.joint(s.bone(b).parent_joint).position, c = s.joint(s.bone(b).child_joint).position;
    const Vec3 d = (c - p).normalized();
    // Ring vertices of this bone nearest to each end, in vertex order (4 per ring, stored consecutively).
    std::vector<int> at_p, at_c;
    for (int v : pm.bone_vertices[b]) {
      if (v < s.joint_count()) continue;
      const Vec3 x = pm.mesh.V.row(v);
      ((x - p).norm() < (x - c).norm() ? at_p : at_c).push_back(v);
    }
    ASSERT_EQ(at_p.size(), 4u);
    ASSERT_EQ(at_c.size(), 4u);
    // Rings are stored as blocks of 4 in order k = 0..3; compare k with k.
    for (int k = 0; k < 4; ++k) {
      Vec3 u = Vec3(pm.mesh.V.row(at_p[k])) - p, w = Vec3(pm.mesh.V.row(at_c[k])) - c;
      u -= u.dot(d) * d;
      w -= w.dot(d) * d;
      EXPECT_GT(u.normalized().dot(w.normalized()), std::cos(30.0 * M_PI / 180)) << "bone " << b << " k " << k;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 4 * s.bone_count());
}

TEST(PseudoMesh, QuadrupedIsOneConnectedPieceWithSoundBones) {
  const Skeleton s = zoo::test::compact_quadruped();
  ASSERT_EQ(s.joint_count(), 20);
  ASSERT_EQ(s.bone_count(), 19);
  const PseudoMesh pm = zoo::build_pseudo_mesh(s);
  expect_sound(s, pm, uniform(s, pm.delta));
  // The legs and the tail leave the pelvis and the front legs leave spine.3 with rings of their own, all
  // capped to the joint's centre vertex: the centre belongs to every bone there.
  const int pelvis = s.find("pelvis"), sp3 = s.find("spine.3");
  EXPECT_EQ(pm.vertex_bones[pm.joint_vertex[pelvis]].size(), 4u);  // spine.1, tail.1, shin.L, shin.R
  EXPECT_EQ(pm.vertex_bones[pm.joint_vertex[sp3]].size(), 4u);     // spine.2->3, neck, forearm.L/R
  // Removing the pelvis centre would cut the legs off: they hang on it (it joins the pieces).
  const int shin_bone = s.bone_of_joint(s.find("shin.L"));
  const int spine_bone = s.bone_of_joint(s.find("spine.1"));
  std::vector<int> common;
  std::set_intersection(pm.bone_vertices[shin_bone].begin(), pm.bone_vertices[shin_bone].end(),
                        pm.bone_vertices[spine_bone].begin(), pm.bone_vertices[spine_bone].end(),
                        std::back_inserter(common));
  EXPECT_EQ(common, std::vector<int>{pm.joint_vertex[pelvis]});
}

TEST(PseudoMesh, PerBoneDeltaIsRespected) {
  const Skeleton s = zoo::test::compact_quadruped();
  zoo::PseudoMeshOptions opt;
  opt.delta = 0.04;
  const int shin = s.bone_of_joint(s.find("foot.L"));  // the lower hind leg
  const int neck = s.bone_of_joint(s.find("neck"));
  opt.bone_delta[shin] = 0.07;
  opt.bone_delta[neck] = 0.02;
  const PseudoMesh pm = zoo::build_pseudo_mesh(s, opt);
  std::vector<double> d = uniform(s, 0.04);
  d[shin] = 0.07;
  d[neck] = 0.02;
  expect_sound(s, pm, d);  // checks every ring vertex of every bone lies at that bone's δ from its joint
  EXPECT_DOUBLE_EQ(pm.delta, 0.04);
}

TEST(PseudoMesh, ShortBonesSharpBendsAndLeavesGiveValidMeshes) {
  // Bones much shorter than δ, zig-zagging by 50° at every joint: shared tilted rings would fold these
  // boxes, so they must be un-shared where needed; the result stays sound.
  std::vector<Vec3> pts = {{0, 0, 0}};
  for (int k = 1; k <= 8; ++k)
    pts.push_back(pts.back() + 0.02 * Vec3(std::sin(k % 2 ? 0.44 : -0.44), 0, std::cos(0.44)));
  const Skeleton s = chain(pts);
  const PseudoMesh pm = zoo::build_pseudo_mesh(s, {0.1, {}});  // δ = 5 x bone length
  expect_sound(s, pm, uniform(s, 0.1));
  // Boxes do not fold: along each bone, every child-end ring vertex lies beyond its parent-end partner.
  // (expect_sound's area check would catch a collapsed side; this checks the direction.)
  for (int b = 0; b < s.bone_count(); ++b) {
    const Vec3 p = s.joint(s.bone(b).parent_joint).position, c = s.joint(s.bone(b).child_joint).position;
    std::vector<int> at_p, at_c;
    for (int v : pm.bone_vertices[b])
      if (v >= s.joint_count())
        ((Vec3(pm.mesh.V.row(v)) - p).norm() < (Vec3(pm.mesh.V.row(v)) - c).norm() ? at_p : at_c).push_back(v);
    ASSERT_EQ(at_p.size(), 4u);
    for (int k = 0; k < 4; ++k)
      EXPECT_GT((Vec3(pm.mesh.V.row(at_c[k])) - Vec3(pm.mesh.V.row(at_p[k]))).dot(c - p), 0) << b;
  }
  // Branching with a leaf right at the root and a 179° fold.
  const Skeleton t(std::vector<Joint>{{"r", {0, 0, 0}, -1},
                                      {"a", {0, 0, 1}, 0},
                                      {"b", {0.01, 0, 0.001}, 1},  // folds back onto the root
                                      {"c", {1, 0, 0}, 0},
                                      {"d", {-1, 0, 0}, 0}});
  expect_sound(t, zoo::build_pseudo_mesh(t, {0.05, {}}), uniform(t, 0.05));
}

TEST(PseudoMesh, BadInputIsRefusedWithAClearMessage) {
  EXPECT_THROW(zoo::build_pseudo_mesh(Skeleton(std::vector<Joint>{{"alone", {0, 0, 0}, -1}})), zoo::InvalidInput);
  try {
    zoo::build_pseudo_mesh(chain({{0, 0, 0}, {0, 0, 1}, {0, 0, 1}}));
    FAIL();
  } catch (const zoo::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("'j1' -> 'j2' has zero length"), std::string::npos) << e.what();
  }
  const Skeleton s = chain({{0, 0, 0}, {0, 0, 1}});
  EXPECT_THROW(zoo::build_pseudo_mesh(s, {-1.0, {}}), zoo::InvalidInput);
  EXPECT_THROW(zoo::build_pseudo_mesh(s, {std::nan(""), {}}), zoo::InvalidInput);
  EXPECT_THROW(zoo::build_pseudo_mesh(s, {0, {{1, 0.1}}}), zoo::InvalidInput);  // bone 1 does not exist
  EXPECT_THROW(zoo::build_pseudo_mesh(s, {0, {{0, 0.0}}}), zoo::InvalidInput);  // override must be > 0
  EXPECT_THROW(zoo::build_pseudo_mesh(s, {0, {{0, INFINITY}}}), zoo::InvalidInput);
}

TEST(PseudoMesh, SmallExampleSkeletonFile) {
  const Skeleton s = zoo::read_skeleton(std::string(ZOO_TEST_DATA_DIR) + "/skeleton_small.txt");
  const PseudoMesh pm = zoo::build_pseudo_mesh(s);
  expect_sound(s, pm, uniform(s, pm.delta));
}

// ---------------------------------------------------------------------------------------------------------

TEST(PseudoMeshFiles, WriteReadRoundTripKeepsMeshMatchAndMaps) {
  zoo::test::TempDir dir;
  const Skeleton s = zoo::test::compact_quadruped();
  const PseudoMesh pm = zoo::build_pseudo_mesh(s);
  zoo::write_pseudo_mesh(dir.file("pseudo.off"), dir.file("pseudo.match"), pm);
  const std::string match = zoo::test::read_file(dir.file("pseudo.match"));
  EXPECT_EQ(match.rfind("20\n0 0\n1 1\n", 0), 0u) << match;
  const PseudoMesh back = zoo::read_pseudo_mesh(dir.file("pseudo.off"), dir.file("pseudo.match"), s);
  EXPECT_EQ(back.mesh.V, pm.mesh.V);
  EXPECT_EQ(back.mesh.F, pm.mesh.F);
  EXPECT_EQ(back.joint_vertex, pm.joint_vertex);
  // The geometric derivation finds the construction's own maps.
  EXPECT_EQ(back.vertex_bones, pm.vertex_bones);
  EXPECT_EQ(back.bone_vertices, pm.bone_vertices);
  EXPECT_NEAR(back.delta, pm.delta, 1e-12);
  expect_sound(s, back, uniform(s, pm.delta));
}

TEST(PseudoMeshFiles, OriginalStyleFileWithDuplicatedCentresAndShuffledVertices) {
  // The original wrote separate rings for each branch at a joint, with their own (duplicate) centre vertex,
  // and vertices in any order. Simulate: shuffle the vertices of our mesh, then read it back.
  zoo::test::TempDir dir;
  const Skeleton s = zoo::test::compact_quadruped();
  PseudoMesh pm = zoo::build_pseudo_mesh(s);
  const int nv = pm.mesh.vertex_count();
  std::vector<int> perm(nv);
  std::iota(perm.begin(), perm.end(), 0);
  std::reverse(perm.begin(), perm.end());  // new index of old vertex v is perm[v]
  PseudoMesh shuffled;
  shuffled.mesh.V.resize(nv, 3);
  for (int v = 0; v < nv; ++v) shuffled.mesh.V.row(perm[v]) = pm.mesh.V.row(v);
  shuffled.mesh.F = pm.mesh.F;
  for (int f = 0; f < pm.mesh.face_count(); ++f)
    for (int k = 0; k < 3; ++k) shuffled.mesh.F(f, k) = perm[pm.mesh.F(f, k)];
  for (int j = 0; j < s.joint_count(); ++j) shuffled.joint_vertex.push_back(perm[pm.joint_vertex[j]]);
  zoo::write_pseudo_mesh(dir.file("p.off"), dir.file("p.txt"), shuffled);
  const PseudoMesh back = zoo::read_pseudo_mesh(dir.file("p.off"), dir.file("p.txt"), s);
  for (int v = 0; v < nv; ++v) EXPECT_EQ(back.vertex_bones[perm[v]], pm.vertex_bones[v]) << v;
  expect_sound(s, back, uniform(s, pm.delta));
}

TEST(PseudoMeshFiles, MatchFileErrorsNameFileAndLine) {
  zoo::test::TempDir dir;
  const std::string path = dir.file("m.txt");
  struct Case {
    std::string text;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"", "m.txt: empty match file"},
      {"3\n0 0\n1 1\n", "m.txt:1: the file announces 3 entries but has 2"},
      {"2\n0 0\n1 1\n", "m.txt:1: the file matches 2 joints but the skeleton has 3"},
      {"3\n0 0\n1 1\n3 2\n", "m.txt:4: joint index 3 is out of range"},
      {"3\n0 0\n1 1\n2 99\n", "m.txt:4: vertex index 99 is out of range"},
      {"3\n0 0\n1 1\n1 2\n", "m.txt:4: joint 1 is matched twice (also on line 3)"},
      {"3\n0 0\n1 x\n2 2\n", "m.txt:3: vertex index 'x' is not a whole number"},
      {"3\n0 0\n1 1 1\n2 2\n", "m.txt:3: expected 'jointIndex vertexIndex'"},
      {"three\n", "m.txt:1: entry count 'three' is not a whole number"},
  };
  for (const auto& c : cases) {
    zoo::test::write_file(path, c.text);
    try {
      zoo::read_match_file(path, 3, 10);
      ADD_FAILURE() << "no error for: " << c.text;
    } catch (const zoo::ParseError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
    }
  }
  zoo::test::write_file(path, "3\n\n2 7\n0 5\n1 6\n");
  EXPECT_EQ(zoo::read_match_file(path, 3, 10), (std::vector<int>{5, 6, 7}));
  EXPECT_THROW(zoo::read_match_file(dir.file("missing.txt"), 3, 10), zoo::IoError);
}

}  // namespace
