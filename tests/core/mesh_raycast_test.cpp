#include "zoo/mesh_raycast.h"

#include <gtest/gtest.h>

#include "zoo/error.h"
#include "zoo/primitives.h"

namespace zoo {
namespace {

// A box 2 x 4 x 6 centred at (1, 0, 0): the faces are at x = 0 and x = 2, y = ±2, z = ±3.
Mesh shifted_box() {
  Mesh m = make_box(Vec3(2, 4, 6), 3);
  m.V.col(0).array() += 1.0;
  return m;
}

TEST(MeshRayCast, BoxGivesEntryThenExitAtTheFaces) {
  const MeshRayCaster rc(shifted_box());
  // Along +X from x = -5 at an off-centre (y, z), so the ray does not run along internal edges only.
  const auto hits = rc.all_hits(Vec3(-5, 0.3, -0.7), Vec3(3, 0, 0));  // direction need not be unit
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_NEAR(hits[0].t, 5.0, 1e-9);
  EXPECT_TRUE(hits[0].entry);
  EXPECT_NEAR(hits[1].t, 7.0, 1e-9);
  EXPECT_FALSE(hits[1].entry);
  const auto mid = rc.volume_midpoint(Vec3(-5, 0.3, -0.7), Vec3(1, 0, 0));
  ASSERT_TRUE(mid);
  EXPECT_NEAR((*mid - Vec3(1, 0.3, -0.7)).norm(), 0, 1e-9);  // midway between x = 0 and x = 2
}

TEST(MeshRayCast, ObliqueRayThroughEdgesCountsEachCrossingOnce) {
  const MeshRayCaster rc(shifted_box());
  // Through the box's centre along a diagonal: it crosses exactly two faces (possibly at shared edges of the
  // face subdivision, which must not be counted twice).
  const Vec3 c(1, 0, 0), d = Vec3(1, 1, 1).normalized();
  const Vec3 o = c - 10 * d;
  const auto hits = rc.all_hits(o, d);
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_TRUE(hits[0].entry);
  EXPECT_FALSE(hits[1].entry);
  // The box half-extents are (1, 2, 3): along (1,1,1)/√3 the first face reached from the centre is x (1).
  EXPECT_NEAR(hits[0].t, 10 - std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(hits[1].t, 10 + std::sqrt(3.0), 1e-9);
  const auto mid = rc.volume_midpoint(o, d);
  ASSERT_TRUE(mid);
  EXPECT_NEAR((*mid - c).norm(), 0, 1e-9);
}

TEST(MeshRayCast, MissAndRayStartingInsideAndBehind) {
  const MeshRayCaster rc(shifted_box());
  EXPECT_TRUE(rc.all_hits(Vec3(-5, 10, 0), Vec3(1, 0, 0)).empty());  // passes above the box
  EXPECT_FALSE(rc.volume_midpoint(Vec3(-5, 10, 0), Vec3(1, 0, 0)));
  EXPECT_TRUE(rc.all_hits(Vec3(5, 0, 0), Vec3(1, 0, 0)).empty());   // box behind the origin
  EXPECT_TRUE(rc.all_hits(Vec3(-5, 0, 0), Vec3(0, 0, 0)).empty());  // no direction
  // From inside: only the exit, so no volume pair.
  const auto inside = rc.all_hits(Vec3(1, 0.1, 0.2), Vec3(1, 0, 0));
  ASSERT_EQ(inside.size(), 1u);
  EXPECT_FALSE(inside[0].entry);
  EXPECT_NEAR(inside[0].t, 1.0, 1e-9);
  EXPECT_FALSE(rc.volume_midpoint(Vec3(1, 0.1, 0.2), Vec3(1, 0, 0)));
}

TEST(MeshRayCast, CylinderSideOnAndTwoBodiesTakeTheFirstVolume) {
  // Cylinder along +Z, radius 0.5, z in [0, 4]; a ray along -Y through its axis at z = 1.3.
  const Mesh cyl = make_cylinder(0.5, 4.0, 8, 64);
  const MeshRayCaster rc(cyl);
  const auto hits = rc.all_hits(Vec3(0.01, 5, 1.3), Vec3(0, -1, 0));
  ASSERT_EQ(hits.size(), 2u);
  // The polygon's inscribed radius is 0.5·cos(π/64): the hits are within that band of ±0.5.
  EXPECT_NEAR(hits[0].t, 4.5, 0.5 * (1 - std::cos(M_PI / 64)) + 1e-9);
  EXPECT_NEAR(hits[1].t, 5.5, 0.5 * (1 - std::cos(M_PI / 64)) + 1e-9);
  const auto mid = rc.volume_midpoint(Vec3(0.01, 5, 1.3), Vec3(0, -1, 0));
  ASSERT_TRUE(mid);
  EXPECT_NEAR(mid->y(), 0.0, 1e-3);
  EXPECT_NEAR(mid->z(), 1.3, 1e-12);

  // Two disjoint boxes on the ray: the joint snaps into the FIRST one (first entry, next exit).
  Mesh a = make_box(Vec3(1, 1, 1)), b = make_box(Vec3(1, 1, 1));
  b.V.col(0).array() += 3.0;
  Mesh both;
  both.V.resize(a.V.rows() + b.V.rows(), 3);
  both.V << a.V, b.V;
  both.F.resize(a.F.rows() + b.F.rows(), 3);
  both.F << a.F, (b.F.array() + static_cast<int>(a.V.rows())).matrix();
  const MeshRayCaster two(both);
  const auto h2 = two.all_hits(Vec3(-5, 0.1, 0.2), Vec3(1, 0, 0));
  ASSERT_EQ(h2.size(), 4u);
  const auto m2 = two.volume_midpoint(Vec3(-5, 0.1, 0.2), Vec3(1, 0, 0));
  ASSERT_TRUE(m2);
  EXPECT_NEAR(m2->x(), 0.0, 1e-9);
}

TEST(MeshRayCast, MidpointRulesOnGivenHits) {
  const Vec3 o = Vec3::Zero(), d = Vec3::UnitX();
  // entry, entry, exit, exit (nested): first entry and the next exit after it.
  std::vector<RayHit> nested{{1, 0, true}, {2, 1, true}, {3, 2, false}, {4, 3, false}};
  EXPECT_NEAR(volume_midpoint(nested, o, d)->x(), 2.0, 1e-12);
  // Flipped orientation (exit, entry): no entry followed by an exit, so the first two crossings.
  std::vector<RayHit> flipped{{1, 0, false}, {3, 1, true}};
  EXPECT_NEAR(volume_midpoint(flipped, o, d)->x(), 2.0, 1e-12);
  std::vector<RayHit> one{{1, 0, true}};
  EXPECT_FALSE(volume_midpoint(one, o, d));
}

TEST(MeshRayCast, RefusesAnInvalidMesh) {
  Mesh bad;
  EXPECT_THROW(MeshRayCaster{bad}, InvalidInput);
}

}  // namespace
}  // namespace zoo
