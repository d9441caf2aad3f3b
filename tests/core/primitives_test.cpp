#include "zoo/primitives.h"

#include <gtest/gtest.h>

#include "zoo/cotangent.h"
#include "zoo/error.h"

namespace zoo {
namespace {

// Signed volume by the divergence theorem; positive for a closed, outward-oriented mesh.
double signed_volume(const Mesh& m) {
  double v = 0;
  for (int f = 0; f < m.face_count(); ++f) {
    const Vec3 a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}

TEST(Primitives, BoxIsClosedOutwardAndHasTheRightVolume) {
  const Mesh box = make_box(Vec3(1, 2, 3), 3);
  EXPECT_NO_THROW(validate_mesh(box));
  EXPECT_EQ(box.vertex_count(), 6 * 4 + 12 * 2 + 8);  // face interiors, edge interiors, corners
  EXPECT_EQ(box.vertex_count() - box.face_count() * 3 / 2 + box.face_count(), 2);
  EXPECT_NEAR(signed_volume(box), 6.0, 1e-12);
}

TEST(Primitives, CylinderAndSphereAreClosedAndOutward) {
  const Mesh cyl = make_cylinder(0.5, 4.0, 16, 24);
  EXPECT_EQ(cyl.vertex_count() - cyl.face_count() * 3 / 2 + cyl.face_count(), 2);
  EXPECT_GT(signed_volume(cyl), 0.95 * M_PI * 0.25 * 4.0);
  EXPECT_LT(signed_volume(cyl), M_PI * 0.25 * 4.0);
  const Mesh s = make_sphere(1.0, 20, 30);
  EXPECT_LT(signed_volume(s), 4.0 / 3.0 * M_PI);  // inscribed polyhedron
  EXPECT_GT(signed_volume(s), 0.97 * 4.0 / 3.0 * M_PI);
}

TEST(Primitives, RejectsBadParameters) {
  EXPECT_THROW(make_box(Vec3(1, 1, 1), 0), InvalidInput);
  EXPECT_THROW(make_cylinder(1, 1, 0, 8), InvalidInput);
  EXPECT_THROW(make_sphere(1, 1, 8), InvalidInput);
}

TEST(Cotangent, LaplacianAnnihilatesConstantsAndIsSymmetric) {
  const Mesh s = make_sphere(1.0, 10, 12);
  const Eigen::SparseMatrix<double> L = cotangent_laplacian(s.V, s.F);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(s.vertex_count());
  EXPECT_LT((L * ones).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((Eigen::SparseMatrix<double>(L.transpose()) - L).norm(), 1e-12);
  // Flat unit right triangle: the cotangent of the right angle is 0, the others 1.
  Points V(3, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  Triangles F(1, 3);
  F << 0, 1, 2;
  const auto C = corner_cotangents(V, F);
  EXPECT_NEAR(C(0, 0), 0.0, 1e-15);
  EXPECT_NEAR(C(0, 1), 1.0, 1e-15);
  EXPECT_NEAR(C(0, 2), 1.0, 1e-15);
}

TEST(Cotangent, DegenerateTrianglesStayFinite) {
  Points V(3, 3);
  V << 0, 0, 0, 1, 0, 0, 2, 0, 0;  // collinear
  Triangles F(1, 3);
  F << 0, 1, 2;
  const auto C = corner_cotangents(V, F);
  EXPECT_TRUE(C.allFinite());
  V.row(2) = V.row(1);  // zero-length edge
  EXPECT_TRUE(corner_cotangents(V, F).allFinite());
  const auto L = cotangent_laplacian(V, F, WeightPolicy::Clamped);
  EXPECT_TRUE(Eigen::MatrixXd(L).allFinite());
}

TEST(Cotangent, ClampedWeightsAreNonNegative) {
  Mesh s = make_sphere(1.0, 6, 40);  // long thin triangles near the poles: obtuse angles
  EXPECT_GT(negative_cotangent_share(s.V, s.F), 0.0);
  const auto L = cotangent_laplacian(s.V, s.F, WeightPolicy::Clamped);
  for (int k = 0; k < L.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(L, k); it; ++it)
      if (it.row() != it.col()) {
        EXPECT_LT(it.value(), 0.0);
      }
}

}  // namespace
}  // namespace zoo
