#include "zoo/bone_heat.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "support/test_support.h"
#include "zoo/error.h"
#include "zoo/mesh_io.h"
#include "zoo/primitives.h"

namespace zoo {
namespace {

// Joint list helper: {name, position, parent name ("" for the root)}.
struct J {
  std::string name;
  Vec3 p;
  std::string parent;
};
Skeleton make_skeleton(const std::vector<J>& js) {
  std::vector<Joint> joints;
  for (const J& j : js) {
    Joint x;
    x.name = j.name;
    x.position = j.p;
    x.parent = -1;
    for (size_t k = 0; k < joints.size(); ++k)
      if (joints[k].name == j.parent) x.parent = static_cast<int>(k);
    joints.push_back(x);
  }
  return Skeleton(std::move(joints));
}
int bone(const Skeleton& s, const std::string& child) { return s.bone_of_joint(s.find(child)); }

// Two meshes as one (the second's indices shifted).
Mesh merge(const Mesh& a, const Mesh& b) {
  Mesh m;
  m.V.resize(a.V.rows() + b.V.rows(), 3);
  m.V << a.V, b.V;
  m.F.resize(a.F.rows() + b.F.rows(), 3);
  m.F << a.F, (b.F.array() + a.vertex_count()).matrix();
  return m;
}

// Checks what every weight set must satisfy and returns the dominant bone of each vertex.
std::vector<int> check_valid(const SkinWeights& w, int nv, int nb, int K) {
  EXPECT_EQ(w.influences, K);
  EXPECT_NO_THROW(validate_skin_weights(w, nv, nb));
  std::vector<int> top(static_cast<size_t>(nv));
  for (int i = 0; i < nv; ++i) {
    double sum = 0;
    int used = 0;
    for (int s = 0; s < w.influences; ++s) {
      EXPECT_TRUE(std::isfinite(w.weight(i, s)));
      EXPECT_GE(w.weight(i, s), 0.0);
      sum += w.weight(i, s);
      used += w.weight(i, s) > 0;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << "vertex " << i;
    EXPECT_LE(used, K);
    EXPECT_GE(used, 1);
    top[i] = w.bone(i, 0);
  }
  return top;
}

// A cylinder along Z (length 6, radius 0.5) with a 3-bone chain on its axis.
Mesh chain_cylinder() { return make_cylinder(0.5, 6.0, 60, 24); }
Skeleton chain_skeleton() {
  return make_skeleton({{"j0", Vec3(0, 0, 0.25), ""},
                        {"j1", Vec3(0, 0, 2.0), "j0"},
                        {"j2", Vec3(0, 0, 4.0), "j1"},
                        {"j3", Vec3(0, 0, 5.75), "j2"}});
}

TEST(BoneHeat, CylinderChainIsValidAndLocal) {
  const Mesh m = chain_cylinder();
  const Skeleton s = chain_skeleton();
  BoneHeatStats st;
  const SkinWeights w = compute_bone_heat_weights(m, s, {}, {}, &st);
  const std::vector<int> top = check_valid(w, m.vertex_count(), 3, 4);
  EXPECT_TRUE(st.visibility_tested);
  EXPECT_EQ(st.vertices_seeing_no_bone, 0);
  EXPECT_EQ(st.fallback_components, 0);
  EXPECT_EQ(st.fallback_vertices, 0);
  EXPECT_EQ(st.components, 1);
  // Around the middle of bone k (z = 1.1, 3, 4.9) bone k dominates strongly.
  const double mid[3] = {1.125, 3.0, 4.875};
  int checked = 0;
  for (int i = 0; i < m.vertex_count(); ++i) {
    const double z = m.V(i, 2);
    for (int k = 0; k < 3; ++k)
      if (std::abs(z - mid[k]) < 0.3) {
        EXPECT_EQ(top[i], k) << "vertex " << i << " z=" << z;
        EXPECT_GT(w.weight(i, 0), 0.9) << "vertex " << i << " z=" << z;
        ++checked;
      }
  }
  EXPECT_GT(checked, 100);
  // At a joint the two bones share: the ring at z = 4 has both bones 1 and 2 with real weight.
  for (int i = 0; i < m.vertex_count(); ++i)
    if (std::abs(m.V(i, 2) - 4.0) < 1e-9) {
      const Eigen::MatrixXd d = skin_weights_to_dense(w, 3).row(i);
      EXPECT_GT(d(0, 1), 0.3);
      EXPECT_GT(d(0, 2), 0.3);
    }
}

TEST(BoneHeat, WeightsAreSmoothAlongTheCylinder) {
  // The weight of bone 1 rises and falls monotonically along z (a heat profile, not a step).
  const Mesh m = chain_cylinder();
  const SkinWeights w = compute_bone_heat_weights(m, chain_skeleton());
  const Eigen::MatrixXd D = skin_weights_to_dense(w, 3);
  // Vertex (ring r, segment 0) for r = 0..60 at z = r * 0.1.
  double prev = -1;
  for (int r = 0; r <= 30; ++r) {  // z 0..3: bone 1's weight rises (strictly up to z = 2.5, then plateaus)
    const double v = D(r * 24, 1);
    EXPECT_GE(v, prev - (r <= 25 ? 1e-9 : 0.01)) << "ring " << r;
    prev = v;
  }
  const int rising = [&] {
    int n = 0;
    for (int r = 0; r <= 30; ++r) n += D(r * 24, 1) > 0.05 && D(r * 24, 1) < 0.95;
    return n;
  }();
  EXPECT_GE(rising, 2);  // a gradual transition across the joint
}

TEST(BoneHeat, OptionsAndInfluences) {
  const Mesh m = chain_cylinder();
  const Skeleton s = chain_skeleton();
  BoneHeatOptions one;
  one.influences = 1;
  const SkinWeights w1 = compute_bone_heat_weights(m, s, one);
  check_valid(w1, m.vertex_count(), 3, 1);
  for (int i = 0; i < m.vertex_count(); ++i) EXPECT_EQ(w1.weight(i, 0), 1.0);
  BoneHeatOptions eight;
  eight.influences = 8;
  eight.min_weight = 0;
  check_valid(compute_bone_heat_weights(m, s, eight), m.vertex_count(), 3, 8);

  BoneHeatOptions bad;
  bad.influences = 9;
  EXPECT_THROW(compute_bone_heat_weights(m, s, bad), InvalidInput);
  bad = {};
  bad.min_weight = 1.0;
  EXPECT_THROW(compute_bone_heat_weights(m, s, bad), InvalidInput);
  bad = {};
  bad.heat_constant = 0;
  EXPECT_THROW(compute_bone_heat_weights(m, s, bad), InvalidInput);
  EXPECT_THROW(compute_bone_heat_weights(m, make_skeleton({{"only", Vec3(0, 0, 1), ""}})), InvalidInput);
  Mesh broken = m;
  broken.V(3, 1) = std::nan("");
  EXPECT_THROW(compute_bone_heat_weights(broken, s), InvalidInput);
}

TEST(BoneHeat, ProgressIsReportedAndCancels) {
  const Mesh m = chain_cylinder();
  const Skeleton s = chain_skeleton();
  std::vector<double> fractions;
  std::vector<std::string> stages;
  compute_bone_heat_weights(m, s, {}, [&](double f, std::string_view stage) {
    fractions.push_back(f);
    stages.emplace_back(stage);
    return true;
  });
  ASSERT_FALSE(fractions.empty());
  for (size_t k = 1; k < fractions.size(); ++k) EXPECT_GE(fractions[k], fractions[k - 1]);
  EXPECT_EQ(fractions.back(), 1.0);
  EXPECT_NE(std::find(stages.begin(), stages.end(), "bone 3/3"), stages.end());
  // Cancel at the first bone stage.
  EXPECT_THROW(
      compute_bone_heat_weights(m, s, {}, [](double, std::string_view stage) { return stage.substr(0, 4) != "bone"; }),
      Cancelled);
}

TEST(BoneHeat, VisibilityIgnoresABoneBehindAWall) {
  // Two separate closed cylinders. Bone A runs off-centre inside the first, bone C off-centre inside the
  // second, close to the wall that faces the first; bone B bridges them high up. A vertex on the first
  // cylinder's wall facing the second is nearer to C (0.5) than to A (0.8), but C is behind the second
  // cylinder's wall: with visibility it belongs to A, without to C.
  Mesh c1 = make_cylinder(0.5, 4.0, 40, 32), c2 = c1;
  c2.V.col(0).array() += 1.3;
  const Mesh m = merge(c1, c2);
  const Skeleton s = make_skeleton({{"a0", Vec3(-0.3, 0, 0.5), ""},
                                    {"a1", Vec3(-0.3, 0, 3.5), "a0"},
                                    {"c1", Vec3(1.0, 0, 3.5), "a1"},
                                    {"c0", Vec3(1.0, 0, 0.5), "c1"}});
  const int A = bone(s, "a1"), C = bone(s, "c0");
  // Vertex of ring 20 (z = 2), segment 0: (0.5, 0, 2).
  const int v = 20 * 32;
  ASSERT_NEAR(m.V(v, 0), 0.5, 1e-12);
  ASSERT_NEAR(m.V(v, 2), 2.0, 1e-12);
  BoneHeatStats st;
  const SkinWeights vis = compute_bone_heat_weights(m, s, {}, {}, &st);
  check_valid(vis, m.vertex_count(), 3, 4);
  EXPECT_EQ(st.components, 2);
  EXPECT_EQ(vis.bone(v, 0), A);
  EXPECT_GT(vis.weight(v, 0), 0.9);
  BoneHeatOptions blind;
  blind.visibility = false;
  const SkinWeights nov = compute_bone_heat_weights(m, s, blind);
  check_valid(nov, m.vertex_count(), 3, 4);
  EXPECT_EQ(nov.bone(v, 0), C);
}

TEST(BoneHeat, ComponentThatSeesNoBoneFallsBackToTheNearestBone) {
  // The chain is inside the cylinder; a sphere beside it sees no bone (every segment to a bone crosses the
  // cylinder's wall), so its block of the system would be singular without the fallback.
  const Mesh cyl = chain_cylinder();
  Mesh ball = make_sphere(0.4, 12, 16);
  ball.V.col(0).array() += 2.0;
  ball.V.col(2).array() += 5.0;  // beside bone 2 (z 4..5.75)
  const Mesh m = merge(cyl, ball);
  BoneHeatStats st;
  const SkinWeights w = compute_bone_heat_weights(m, chain_skeleton(), {}, {}, &st);
  const std::vector<int> top = check_valid(w, m.vertex_count(), 3, 4);
  EXPECT_EQ(st.components, 2);
  EXPECT_EQ(st.fallback_components, 1);
  EXPECT_EQ(st.fallback_component_vertices, ball.vertex_count());
  EXPECT_GE(st.vertices_seeing_no_bone, ball.vertex_count());
  // Handled by heat from the nearest bones (rule 2), not by the last-resort one-hot fallback (rule 5),
  // and the system stayed non-singular.
  EXPECT_EQ(st.fallback_vertices, 0);
  EXPECT_FALSE(st.clamped_laplacian);
  for (int i = cyl.vertex_count(); i < m.vertex_count(); ++i) EXPECT_EQ(top[i], 2) << "vertex " << i;
}

TEST(BoneHeat, IsolatedVertexAndDegenerateTriangles) {
  Mesh m = chain_cylinder();
  // An isolated vertex near bone 0 and a zero-area triangle (three collinear new vertices) near bone 2.
  const int n = m.vertex_count();
  m.V.conservativeResize(n + 4, 3);
  m.V.row(n) << 3.0, 0.0, 1.0;
  m.V.row(n + 1) << 0.1, 0.0, 5.0;
  m.V.row(n + 2) << 0.2, 0.0, 5.0;
  m.V.row(n + 3) << 0.3, 0.0, 5.0;
  m.F.conservativeResize(m.F.rows() + 1, 3);
  m.F.row(m.F.rows() - 1) << n + 1, n + 2, n + 3;
  BoneHeatStats st;
  const SkinWeights w = compute_bone_heat_weights(m, chain_skeleton(), {}, {}, &st);
  const std::vector<int> top = check_valid(w, m.vertex_count(), 3, 4);
  EXPECT_EQ(top[n], 0);
  EXPECT_EQ(w.weight(n, 0), 1.0);
  for (int k = 1; k <= 3; ++k) EXPECT_EQ(top[n + k], 2);
}

// A crude cow skeleton: the zoo cow is Y-up, head towards +X, 1.0 long; with Y up and X forward, +Z is the
// cow's right, so ".L" joints have z < 0. Joints were placed inside the mesh (checked with a ray-parity
// inside test when the skeleton was made).
Skeleton cow_skeleton() {
  std::vector<J> js = {{"hips", Vec3(-0.3, 0.05, 0), ""},         {"spine", Vec3(0.0, 0.05, 0), "hips"},
                       {"chest", Vec3(0.15, 0.07, 0), "spine"},   {"neck", Vec3(0.3, 0.17, 0), "chest"},
                       {"head", Vec3(0.42, 0.2, 0), "neck"},      {"tail", Vec3(-0.44, 0.05, 0), "hips"},
                       {"tail_end", Vec3(-0.46, -0.1, 0), "tail"}};
  for (const char* side : {"L", "R"}) {
    const double z = std::string(side) == "L" ? -1 : 1;
    const std::string S = std::string(".") + side;
    js.push_back({"shoulder" + S, Vec3(0.12, -0.02, 0.07 * z), "chest"});
    js.push_back({"knee" + S, Vec3(0.099, -0.17, 0.078 * z), "shoulder" + S});
    js.push_back({"hoof" + S, Vec3(0.12, -0.28, 0.085 * z), "knee" + S});
    js.push_back({"hip" + S, Vec3(-0.35, 0.0, 0.08 * z), "hips"});
    js.push_back({"hock" + S, Vec3(-0.37, -0.17, 0.09 * z), "hip" + S});
    js.push_back({"hind_hoof" + S, Vec3(-0.36, -0.28, 0.095 * z), "hock" + S});
  }
  return make_skeleton(js);
}

TEST(BoneHeat, CowFeetBelongToTheirLegs) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  const Mesh m = read_mesh(test::zoo_mesh("cow"));
  const Skeleton s = cow_skeleton();
  BoneHeatStats st;
  const SkinWeights w = compute_bone_heat_weights(m, s, {}, {}, &st);
  const std::vector<int> top = check_valid(w, m.vertex_count(), s.bone_count(), 4);
  EXPECT_EQ(st.fallback_components, 0);
  // Every vertex of each hoof (the lowest 0.05 of the mesh, split by quadrant) is dominated by a bone of
  // that leg below the body (knee or hoof bone for the front legs, hock or hoof bone for the hind legs).
  const double floor_y = m.V.col(1).minCoeff();
  struct Foot {
    bool front, left;
    std::set<int> bones;
  };
  std::vector<Foot> feet = {{true, true, {bone(s, "knee.L"), bone(s, "hoof.L")}},
                            {true, false, {bone(s, "knee.R"), bone(s, "hoof.R")}},
                            {false, true, {bone(s, "hock.L"), bone(s, "hind_hoof.L")}},
                            {false, false, {bone(s, "hock.R"), bone(s, "hind_hoof.R")}}};
  for (const Foot& f : feet) {
    int count = 0;
    for (int i = 0; i < m.vertex_count(); ++i) {
      if (m.V(i, 1) > floor_y + 0.05) continue;
      if ((m.V(i, 0) > -0.1) != f.front || (m.V(i, 2) < 0) != f.left) continue;
      ++count;
      EXPECT_TRUE(f.bones.count(top[i])) << "vertex " << i << " (front " << f.front << ", left " << f.left
                                         << ") dominated by bone of joint '" << s.joint(s.bone(top[i]).child_joint).name
                                         << "'";
    }
    EXPECT_GT(count, 20);
  }
  // The single lowest vertex on the left front foot: dominated by a left front leg bone, heavily.
  int lowest = -1;
  for (int i = 0; i < m.vertex_count(); ++i)
    if (m.V(i, 0) > -0.1 && m.V(i, 2) < 0 && (lowest < 0 || m.V(i, 1) < m.V(lowest, 1))) lowest = i;
  ASSERT_GE(lowest, 0);
  EXPECT_TRUE(top[lowest] == bone(s, "hoof.L") || top[lowest] == bone(s, "knee.L"));
  EXPECT_GT(w.weight(lowest, 0), 0.8);
  // The tip of the nose (largest x) belongs to the head or neck.
  int nose = 0;
  for (int i = 0; i < m.vertex_count(); ++i)
    if (m.V(i, 0) > m.V(nose, 0)) nose = i;
  EXPECT_TRUE(top[nose] == bone(s, "head") || top[nose] == bone(s, "neck"));
}

// A chain of three bones along the longest bounding-box axis through the box centre: a skeleton that
// fits any mesh crudely (partly outside thin or bent meshes — which the fallbacks must cope with).
Skeleton axis_chain(const Mesh& m) {
  const Vec3 lo = m.V.colwise().minCoeff(), hi = m.V.colwise().maxCoeff();
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const Vec3 c = 0.5 * (lo + hi);
  auto at = [&](double t) {
    Vec3 p = c;
    p[axis] = lo[axis] + t * (hi[axis] - lo[axis]);
    return p;
  };
  return make_skeleton({{"a", at(0.2), ""}, {"b", at(0.4), "a"}, {"c", at(0.6), "b"}, {"d", at(0.8), "c"}});
}

TEST(BoneHeat, EveryZooMeshGetsValidWeights) {
  // lion and pig have holes, the elephant and elk have genus; some bones lie partly outside the meshes.
  for (const char* name : {"pig", "lion", "elephant", "elk", "cow", "bull", "camel", "dino", "triceratops", "bear",
                           "diplodocus", "armadillo"}) {
    SCOPED_TRACE(name);
    ZOO_REQUIRE_ZOO_MESH(name);
    const Mesh m = read_mesh(test::zoo_mesh(name));
    const Skeleton s = axis_chain(m);
    BoneHeatStats st;
    const SkinWeights w = compute_bone_heat_weights(m, s, {}, {}, &st);
    check_valid(w, m.vertex_count(), 3, 4);
    EXPECT_FALSE(st.clamped_laplacian);
    EXPECT_EQ(st.fallback_components, 0);
    // Each bone dominates somewhere.
    std::vector<int> dominated(3, 0);
    for (int i = 0; i < m.vertex_count(); ++i) ++dominated[w.bone(i, 0)];
    for (int b = 0; b < 3; ++b) EXPECT_GT(dominated[b], 0) << "bone " << b;
    std::printf(
        "  %-12s %6d vertices: %5d see no bone, %d fallback vertices, %.3f s (visibility %.3f, factor "
        "%.3f, solve %.3f)\n",
        name, st.vertices, st.vertices_seeing_no_bone, st.fallback_vertices, st.seconds_total, st.seconds_visibility,
        st.seconds_factor, st.seconds_solve);
  }
}

// A generated creature with loose parts: a body (the chain cylinder) plus two floating eyes half sunk into
// its head, a detached horn standing in the head's end cap, and a ball floating beside the first bone. Every
// island must be weighted from the bones nearest to it, and the message must say so.
TEST(BoneHeat, LoosePartsAreWeightedFromTheirNearestBones) {
  const Mesh body = chain_cylinder();
  Mesh eye_l = make_sphere(0.12, 8, 12), eye_r = eye_l, horn = make_cylinder(0.08, 0.6, 6, 8);
  Mesh ball = make_sphere(0.3, 10, 12);
  auto shift = [](Mesh& m, const Vec3& d) { m.V.rowwise() += d.transpose(); };
  shift(eye_l, Vec3(0.25, 0.45, 5.3));
  shift(eye_r, Vec3(-0.25, 0.45, 5.3));
  shift(horn, Vec3(0, 0.3, 5.9));
  shift(ball, Vec3(1.6, 0, 1.0));
  Mesh m = body;
  std::vector<std::pair<int, int>> range;  // vertex ranges of the loose parts
  for (const Mesh* part : {&eye_l, &eye_r, &horn, &ball}) {
    range.emplace_back(m.vertex_count(), m.vertex_count() + part->vertex_count());
    m = merge(m, *part);
  }
  const Skeleton s = chain_skeleton();
  BoneHeatStats st;
  const SkinWeights w = compute_bone_heat_weights(m, s, {}, {}, &st);
  const std::vector<int> top = check_valid(w, m.vertex_count(), 3, 4);
  EXPECT_EQ(st.components, 5);
  EXPECT_EQ(st.fallback_vertices, 0);
  // The eyes and the horn: a few of their vertices see bone j3 from inside the body, none holds a bone.
  EXPECT_EQ(st.loose_islands, 3);
  ASSERT_EQ(st.islands_by_distance.size(), 4u);  // the ball sees no bone at all (rule 2a)
  int listed = 0;
  for (const BoneHeatIsland& i : st.islands_by_distance) {
    listed += i.vertices;
    ASSERT_FALSE(i.nearest_bones.empty());
    EXPECT_FALSE(i.holds_bone);
  }
  EXPECT_EQ(listed, m.vertex_count() - body.vertex_count());  // the body is weighted by visibility
  EXPECT_EQ(st.islands_by_distance[0].nearest_bones[0], bone(s, "j3"));
  EXPECT_EQ(st.islands_by_distance[3].nearest_bones[0], bone(s, "j1"));
  EXPECT_FALSE(st.islands_by_distance[3].sees_bone);
  for (int k = 0; k < 4; ++k)
    for (int i = range[k].first; i < range[k].second; ++i)
      EXPECT_EQ(top[i], bone(s, k < 3 ? "j3" : "j1")) << "part " << k << " vertex " << i;
  // Rigid parts move with one bone: the eyes are wholly the head's.
  for (int i = range[0].first; i < range[1].second; ++i) EXPECT_GT(w.weight(i, 0), 0.99) << "vertex " << i;
  EXPECT_TRUE(st.unweighted_bones.empty());
  EXPECT_NE(st.message.find("4 of 5 islands"), std::string::npos) << st.message;
  EXPECT_NE(st.message.find("loose part"), std::string::npos) << st.message;
  EXPECT_NE(st.message.find("'j3'"), std::string::npos) << st.message;
  EXPECT_NE(st.message.find("'j1'"), std::string::npos) << st.message;
}

// Rule 2c: a bone hidden behind internal faces. A short bone "h" leaves the axis chain of the cylinder inside a
// closed internal box (a sealed chamber around the axis, its 8 corners nearer to the axis bones than to h). The
// wall vertices next to h are nearer to it than to any other bone, but every segment from them to a bone crosses
// the chamber's faces, and the chamber's own vertices see the axis bones first: no vertex sees h. Without the
// rule h would get no weight at all; with it, the vertices nearest to h take their heat from it by distance.
TEST(BoneHeat, ABoneHiddenBehindInternalFacesIsWeightedByDistance) {
  Mesh chamber = make_box(Vec3(0.2, 0.2, 2.0));
  chamber.V.col(2).array() += 3.0;  // x, y in [-0.1, 0.1], z in [2, 4]
  ASSERT_EQ(chamber.vertex_count(), 8);
  const Mesh m = merge(chain_cylinder(), chamber);
  const Skeleton s = make_skeleton({{"j0", Vec3(0, 0, 0.25), ""},
                                    {"jr", Vec3(0, 0, 2.55), "j0"},
                                    {"j3", Vec3(0, 0, 5.75), "jr"},
                                    {"h", Vec3(0.06, 0, 2.9), "jr"}});
  const int h = bone(s, "h");
  BoneHeatStats st;
  const SkinWeights w = compute_bone_heat_weights(m, s, {}, {}, &st);
  check_valid(w, m.vertex_count(), 3, 4);
  EXPECT_EQ(st.bones_seen_by_none, std::vector<int>{h});
  EXPECT_TRUE(st.unweighted_bones.empty()) << st.message;
  EXPECT_NE(st.message.find("'h'"), std::string::npos) << st.message;
  // The wall vertex nearest to h's end, (0.5, 0, 2.9), is weighted mostly to h; the chamber follows the axis.
  Eigen::Index v = 0;
  (m.V.rowwise() - Eigen::RowVector3d(0.5, 0, 2.9)).rowwise().squaredNorm().minCoeff(&v);
  double wh = 0;
  for (int k = 0; k < w.influences; ++k)
    if (w.bone(v, k) == h) wh += w.weight(v, k);
  EXPECT_GT(wh, 0.5) << "vertex " << v;
  for (int i = chain_cylinder().vertex_count(); i < m.vertex_count(); ++i) EXPECT_NE(w.bone(i, 0), h) << "vertex " << i;
}

// A bone that is nowhere the nearest (it continues another bone outward, away from the surface) gets no
// weight: the stats and the message name it.
TEST(BoneHeat, ABoneWithoutWeightIsNamed) {
  const Mesh m = chain_cylinder();
  const Skeleton s = make_skeleton({{"j0", Vec3(0, 0, 0.25), ""},
                                    {"j1", Vec3(0, 0, 5.75), "j0"},
                                    {"a", Vec3(1.0, 0, 3.0), "j0"},
                                    {"b", Vec3(1.5, 0, 3.0), "a"}});
  BoneHeatStats st;
  const SkinWeights w = compute_bone_heat_weights(m, s, {}, {}, &st);
  check_valid(w, m.vertex_count(), 3, 4);
  ASSERT_EQ(st.unweighted_bones, std::vector<int>{bone(s, "b")});
  EXPECT_NE(st.message.find("without weight"), std::string::npos) << st.message;
  EXPECT_NE(st.message.find("'b'"), std::string::npos) << st.message;
}

// The message names what was done; nothing to say for a plain single-island mesh with its bones inside.
TEST(BoneHeat, MessageNamesBonesAndIslands) {
  const Mesh m = chain_cylinder();
  BoneHeatStats plain;
  compute_bone_heat_weights(m, chain_skeleton(), {}, {}, &plain);
  EXPECT_TRUE(plain.message.empty()) << plain.message;
  EXPECT_EQ(plain.components, 1);
  BoneHeatStats st;
  st.components = 3;
  st.islands_by_distance.push_back({12, true, false, {2, 0}});
  st.bones_seen_by_none = {1};
  st.unweighted_bones = {0};
  const std::string msg = bone_heat_message(st, chain_skeleton());
  EXPECT_NE(msg.find("1 of 3 islands"), std::string::npos) << msg;
  EXPECT_NE(msg.find("12 vertices (a loose part, no bone inside) from 'j3', 'j1'"), std::string::npos) << msg;
  EXPECT_NE(
      msg.find("no vertex sees (hidden by internal faces?) weighted from their nearest vertices by distance: 'j2'"),
      std::string::npos)
      << msg;
  EXPECT_NE(msg.find("without weight"), std::string::npos) << msg;
}

}  // namespace
}  // namespace zoo
