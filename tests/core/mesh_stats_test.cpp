#include "zoo/mesh_stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

#include "support/test_support.h"
#include "zoo/cotangent.h"
#include "zoo/error.h"
#include "zoo/mesh_io.h"
#include "zoo/primitives.h"

namespace zoo {
namespace {

Mesh merged(const Mesh& a, const Mesh& b, const Vec3& shift) {
  Mesh m;
  m.V.resize(a.V.rows() + b.V.rows(), 3);
  m.V << a.V, (b.V.rowwise() + shift.transpose());
  m.F.resize(a.F.rows() + b.F.rows(), 3);
  m.F << a.F, (b.F.array() + static_cast<int>(a.V.rows())).matrix();
  return m;
}

Mesh without_face(const Mesh& a, int f) {
  Mesh m = a;
  m.F.resize(a.F.rows() - 1, 3);
  m.F << a.F.topRows(f), a.F.bottomRows(a.F.rows() - f - 1);
  return m;
}

/// Closed torus: `n` by `m` grid of quads wrapped both ways.
Mesh make_torus(double R, double r, int n, int m) {
  Mesh t;
  t.V.resize(n * m, 3);
  t.F.resize(2 * n * m, 3);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
      t.V.row(i * m + j) << (R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v);
      const int a = i * m + j, b = ((i + 1) % n) * m + j, c = ((i + 1) % n) * m + (j + 1) % m, d = i * m + (j + 1) % m;
      t.F.row(2 * (i * m + j)) << a, b, c;
      t.F.row(2 * (i * m + j) + 1) << a, c, d;
    }
  return t;
}

TEST(MeshStats, ClosedBox) {
  const Mesh box = make_box(Vec3(1, 2, 3), 2);
  const MeshStats s = compute_mesh_stats(box);
  EXPECT_EQ(s.vertices, box.vertex_count());
  EXPECT_EQ(s.faces, box.face_count());
  EXPECT_EQ(s.edges, 3 * s.faces / 2);
  EXPECT_EQ(s.boundary_edges, 0);
  EXPECT_EQ(s.boundary_loops, 0);
  EXPECT_EQ(s.non_manifold_edges, 0);
  EXPECT_EQ(s.non_manifold_vertices, 0);
  EXPECT_EQ(s.orientation_conflicts, 0);
  EXPECT_EQ(s.connected_components, 1);
  EXPECT_EQ(s.euler_characteristic, 2);
  EXPECT_EQ(s.genus, 0);
  EXPECT_EQ(s.isolated_vertices, 0);
  EXPECT_EQ(s.degenerate_faces, 0);
  EXPECT_TRUE(s.bbox_min.isApprox(Vec3(-0.5, -1, -1.5)));
  EXPECT_TRUE(s.bbox_max.isApprox(Vec3(0.5, 1, 1.5)));
  EXPECT_NEAR(s.bbox_diagonal, std::sqrt(14.0), 1e-12);
}

TEST(MeshStats, TwoBoxesAreTwoComponents) {
  const Mesh box = make_box(Vec3(1, 1, 1), 1);
  const MeshStats s = compute_mesh_stats(merged(box, box, Vec3(3, 0, 0)));
  EXPECT_EQ(s.connected_components, 2);
  EXPECT_EQ(s.euler_characteristic, 4);
  EXPECT_EQ(s.genus, 0);
  EXPECT_EQ(s.boundary_edges, 0);
  EXPECT_NEAR(s.bbox_max.x(), 3.5, 1e-12);
}

TEST(MeshStats, BoxWithOneFaceRemovedHasThreeBoundaryEdges) {
  const Mesh open = without_face(make_box(Vec3(1, 1, 1), 1), 5);
  const MeshStats s = compute_mesh_stats(open);
  EXPECT_EQ(s.boundary_edges, 3);
  EXPECT_EQ(s.boundary_loops, 1);
  EXPECT_EQ(s.euler_characteristic, 1);
  EXPECT_EQ(s.genus, 0);
  EXPECT_EQ(s.non_manifold_edges, 0);
  EXPECT_EQ(s.non_manifold_vertices, 0);  // boundary vertices of a disk-like surface are manifold
  EXPECT_EQ(s.connected_components, 1);
}

TEST(MeshStats, ThreeTrianglesOnOneEdgeAreNonManifold) {
  Mesh fin;
  fin.V.resize(5, 3);
  fin.V << 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -1, 0, 0.5, 0, 1;
  fin.F.resize(3, 3);
  fin.F << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  const MeshStats s = compute_mesh_stats(fin);
  EXPECT_EQ(s.non_manifold_edges, 1);
  EXPECT_EQ(s.non_manifold_vertices, 2);
  EXPECT_EQ(s.edges, 7);
  EXPECT_EQ(s.boundary_edges, 6);
  EXPECT_EQ(s.genus, -1);
  EXPECT_EQ(s.connected_components, 1);
}

TEST(MeshStats, TwoTetrahedraSharingAVertexMakeANonManifoldVertex) {
  Mesh tet;
  tet.V.resize(4, 3);
  tet.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  tet.F.resize(4, 3);
  tet.F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  // Second tetrahedron mirrored through the origin, re-using vertex 0.
  Mesh two;
  two.V.resize(7, 3);
  two.V << tet.V, -tet.V.bottomRows(3);
  two.F.resize(8, 3);
  two.F << tet.F, 0, 5, 4, 0, 4, 6, 0, 6, 5, 4, 5, 6;
  const MeshStats s = compute_mesh_stats(two);
  EXPECT_EQ(s.non_manifold_edges, 0);
  EXPECT_EQ(s.non_manifold_vertices, 1);
  EXPECT_EQ(s.connected_components, 1);  // connected through the shared vertex
  EXPECT_EQ(s.boundary_edges, 0);
  EXPECT_EQ(s.genus, -1);
}

TEST(MeshStats, FlippedFaceIsAnOrientationConflict) {
  Mesh box = make_box(Vec3(1, 1, 1), 1);
  std::swap(box.F(0, 1), box.F(0, 2));
  const MeshStats s = compute_mesh_stats(box);
  EXPECT_EQ(s.orientation_conflicts, 3);
  EXPECT_EQ(s.boundary_edges, 0);
}

TEST(MeshStats, TorusHasGenusOne) {
  const MeshStats s = compute_mesh_stats(make_torus(2.0, 0.5, 24, 12));
  EXPECT_EQ(s.euler_characteristic, 0);
  EXPECT_EQ(s.genus, 1);
  EXPECT_EQ(s.boundary_edges, 0);
  EXPECT_EQ(s.connected_components, 1);
}

TEST(MeshStats, IsolatedVerticesAndDegenerateFaces) {
  Mesh m = make_box(Vec3(1, 1, 1), 1);
  const int n = m.vertex_count();
  m.V.conservativeResize(n + 4, 3);
  m.V.row(n) << 9, 9, 9;  // isolated
  m.V.row(n + 1) << 5, 0, 0;
  m.V.row(n + 2) << 6, 0, 0;
  m.V.row(n + 3) << 7, 0, 0;  // collinear with the previous two
  m.F.conservativeResize(m.F.rows() + 1, 3);
  m.F.row(m.F.rows() - 1) << n + 1, n + 2, n + 3;
  const MeshStats s = compute_mesh_stats(m);
  EXPECT_EQ(s.isolated_vertices, 1);
  EXPECT_EQ(s.degenerate_faces, 1);
  EXPECT_EQ(s.connected_components, 2);  // the box and the flat triangle; the isolated vertex is not one
  EXPECT_EQ(s.euler_characteristic, 2 + 1 + 1);
  EXPECT_TRUE(s.bbox_max.isApprox(Vec3(9, 9, 9)));
}

TEST(MeshStats, EmptyMeshAndBadIndices) {
  const MeshStats s = compute_mesh_stats(Mesh{});
  EXPECT_EQ(s.vertices, 0);
  EXPECT_EQ(s.edges, 0);
  EXPECT_EQ(s.connected_components, 0);
  EXPECT_EQ(s.bbox_diagonal, 0.0);
  Mesh bad = make_box(Vec3(1, 1, 1), 1);
  bad.F(2, 1) = 99;
  EXPECT_THROW(compute_mesh_stats(bad), InvalidInput);
}

TEST(MeshStats, EdgeCountsAgreeWithABruteForceCount) {
  // A sphere with holes punched in it and a few faces duplicated (non-manifold edges).
  Mesh m = make_sphere(1.0, 10, 14);
  std::vector<int> keep;
  for (int f = 0; f < m.face_count(); ++f)
    if (f % 17 != 3) keep.push_back(f);
  Mesh h;
  h.V = m.V;
  h.F.resize(static_cast<Eigen::Index>(keep.size()) + 3, 3);
  for (size_t i = 0; i < keep.size(); ++i) h.F.row(static_cast<Eigen::Index>(i)) = m.F.row(keep[i]);
  for (int k = 0; k < 3; ++k) h.F.row(static_cast<Eigen::Index>(keep.size()) + k) = m.F.row(40 + 9 * k);
  std::map<std::pair<int, int>, int> count;
  for (int f = 0; f < h.face_count(); ++f)
    for (int k = 0; k < 3; ++k) {
      int a = h.F(f, k), b = h.F(f, (k + 1) % 3);
      if (a > b) std::swap(a, b);
      ++count[{a, b}];
    }
  int boundary = 0, nonmanifold = 0;
  for (const auto& [e, c] : count) {
    boundary += c == 1;
    nonmanifold += c > 2;
  }
  const MeshStats s = compute_mesh_stats(h);
  EXPECT_EQ(s.edges, static_cast<int>(count.size()));
  EXPECT_EQ(s.boundary_edges, boundary);
  EXPECT_EQ(s.non_manifold_edges, nonmanifold);
  EXPECT_GT(boundary, 0);
  EXPECT_EQ(nonmanifold, 9);  // every edge of the 3 duplicated faces (they share none)
}

TEST(MeshStats, ZooBear) {
  ZOO_REQUIRE_ZOO_MESH("bear");
  const MeshStats s = compute_mesh_stats(read_mesh(test::zoo_mesh("bear")));
  EXPECT_EQ(s.vertices, 13826);
  EXPECT_EQ(s.faces, 27648);
  EXPECT_EQ(s.boundary_edges, 0);
  EXPECT_EQ(s.connected_components, 1);
  EXPECT_EQ(s.euler_characteristic, 2);
}

TEST(MeshStats, ZooCowHasManyNegativeCotangentEdges) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  const Mesh cow = read_mesh(test::zoo_mesh("cow"));
  const MeshStats s = compute_mesh_stats(cow);
  EXPECT_GE(s.negative_cotangent_share, 0.10);
  EXPECT_LT(s.negative_cotangent_share, 0.30);
  EXPECT_DOUBLE_EQ(s.negative_cotangent_share, negative_cotangent_share(cow.V, cow.F));
  // Edge count cross-checked with the cotangent Laplacian's off-diagonal pattern.
  const Eigen::SparseMatrix<double> L = cotangent_laplacian(cow.V, cow.F);
  EXPECT_EQ(s.edges, static_cast<int>((L.nonZeros() - cow.V.rows()) / 2));
}

TEST(MeshStats, ZooElephantHasPositiveGenus) {
  ZOO_REQUIRE_ZOO_MESH("elephant");
  const MeshStats s = compute_mesh_stats(read_mesh(test::zoo_mesh("elephant")));
  EXPECT_EQ(s.boundary_edges, 0);
  EXPECT_EQ(s.connected_components, 1);
  EXPECT_LT(s.euler_characteristic, 2);
  EXPECT_GT(s.genus, 0);
  EXPECT_EQ(s.euler_characteristic, 2 - 2 * s.genus);
}

}  // namespace
}  // namespace zoo
