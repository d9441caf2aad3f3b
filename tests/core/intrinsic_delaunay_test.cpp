// Intrinsic Delaunay flipping (intrinsic_delaunay.h): the metric is kept, the weights become non-negative.
#include "zoo/intrinsic_delaunay.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

#include "support/test_support.h"
#include "zoo/cotangent.h"
#include "zoo/error.h"
#include "zoo/mesh_io.h"

namespace zoo {
namespace {

double heron(double a, double b, double c) {
  const double s = 0.5 * (a + b + c);
  return std::sqrt(std::max(s * (s - a) * (s - b) * (s - c), 0.0));
}

// Interior edge weights ½ Σ cot of the triangulation, merged.
std::vector<double> edge_weights(const IntrinsicTriangulation& t) {
  const CornerMatrix C = corner_cotangents_from_lengths(t.length);
  std::map<std::pair<int, int>, std::pair<double, int>> w;
  for (Eigen::Index f = 0; f < t.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = t.F(f, (k + 1) % 3), j = t.F(f, (k + 2) % 3);
      auto& e = w[{std::min(i, j), std::max(i, j)}];
      e.first += 0.5 * C(f, k), ++e.second;
    }
  std::vector<double> out;
  for (const auto& [key, e] : w)
    if (e.second == 2) out.push_back(e.first);
  return out;
}

TEST(IntrinsicDelaunay, APlanarSliverFanBecomesDelaunayWithEuclideanLengths) {
  // A flat grid whose quads are split along the long diagonal of stretched cells: many obtuse angles.
  const int w = 12, h = 9;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  Points V(w * h, 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) V.row(y * w + x) << 3.0 * x + jitter(rng), 0.4 * y + 0.1 * jitter(rng), 0.0;
  std::vector<Eigen::Vector3i> tris;
  for (int y = 0; y + 1 < h; ++y)
    for (int x = 0; x + 1 < w; ++x) {
      const int a = y * w + x, b = a + 1, c = a + w, d = c + 1;
      tris.emplace_back(a, b, c), tris.emplace_back(b, d, c);
    }
  Triangles F(static_cast<Eigen::Index>(tris.size()), 3);
  for (size_t k = 0; k < tris.size(); ++k) F.row(static_cast<Eigen::Index>(k)) = tris[k].transpose();
  ASSERT_GT(negative_cotangent_share(V, F), 0.05);
  const IntrinsicTriangulation t = intrinsic_delaunay(V, F);
  EXPECT_GT(t.flips, 0);
  EXPECT_EQ(t.non_delaunay_edges, 0);
  for (double x : edge_weights(t)) EXPECT_GE(x, -1e-9);
  // In the plane the intrinsic length of any edge is the distance of its ends.
  for (Eigen::Index f = 0; f < t.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(t.length(f, k), (V.row(t.F(f, (k + 1) % 3)) - V.row(t.F(f, (k + 2) % 3))).norm(), 1e-9);
}

TEST(IntrinsicDelaunay, AZooMeshKeepsItsAreaAndLosesItsNegativeWeights) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  const Mesh m = read_mesh(test::zoo_mesh("cow"));
  const IntrinsicTriangulation t = intrinsic_delaunay(m.V, m.F);
  EXPECT_GT(t.flips, 100);
  ASSERT_EQ(t.F.rows(), m.F.rows());
  double a0 = 0, a1 = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const Vec3 p = m.V.row(m.F(f, 0)), q = m.V.row(m.F(f, 1)), r = m.V.row(m.F(f, 2));
    a0 += 0.5 * (q - p).cross(r - p).norm();
    a1 += heron(t.length(f, 0), t.length(f, 1), t.length(f, 2));
  }
  EXPECT_NEAR(a1, a0, 1e-9 * a0);  // flips keep the metric: the area is the same
  const std::vector<double> w = edge_weights(t);
  const auto negative = std::count_if(w.begin(), w.end(), [](double x) { return x < -1e-9; });
  EXPECT_EQ(negative, t.non_delaunay_edges);
  EXPECT_LT(negative, static_cast<long>(w.size() / 1000 + 1));  // the cow starts with 16%
  // The Laplacian of corner_weights has non-positive off-diagonals.
  const auto L = cotangent_laplacian(m.V, m.F, WeightPolicy::IntrinsicDelaunay);
  for (int k = 0; k < L.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(L, k); it; ++it)
      if (it.row() != it.col()) {
        ASSERT_LE(it.value(), 0.0);
      }
}

TEST(WeightPolicy, NamesRoundTripAndUnknownNamesAreRefused) {
  for (WeightPolicy p : {WeightPolicy::Raw, WeightPolicy::Clamped, WeightPolicy::Zero, WeightPolicy::PerAngle,
                         WeightPolicy::IntrinsicDelaunay, WeightPolicy::Auto})
    EXPECT_EQ(parse_weight_policy(weight_policy_name(p)), p);
  EXPECT_THROW(parse_weight_policy("delaunay"), InvalidInput);
}

}  // namespace
}  // namespace zoo
