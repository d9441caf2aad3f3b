#include "zoo/supernodal_ldlt.h"

#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <random>

#include "zoo/cholmod_ldlt.h"
#include "zoo/cotangent.h"
#include "zoo/primitives.h"

namespace zoo {
namespace {

using Sparse = Eigen::SparseMatrix<double>;

// Graph Laplacian of a w × h grid (4-neighbours) plus a positive diagonal: SPD, with the fill and
// elimination tree of a surface mesh.
Sparse grid_matrix(int w, int h, double shift, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> weight(0.2, 2.0);
  std::vector<Eigen::Triplet<double>> t;
  auto id = [w](int x, int y) { return y * w + x; };
  auto edge = [&](int a, int b) {
    const double c = weight(rng);
    t.emplace_back(a, b, -c), t.emplace_back(b, a, -c), t.emplace_back(a, a, c), t.emplace_back(b, b, c);
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (x + 1 < w) edge(id(x, y), id(x + 1, y));
      if (y + 1 < h) edge(id(x, y), id(x, y + 1));
      t.emplace_back(id(x, y), id(x, y), shift);
    }
  Sparse A(w * h, w * h);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

Sparse block_diagonal(const Sparse& a, const Sparse& b) {
  std::vector<Eigen::Triplet<double>> t;
  for (int k = 0; k < a.outerSize(); ++k)
    for (Sparse::InnerIterator it(a, k); it; ++it) t.emplace_back(it.row(), it.col(), it.value());
  for (int k = 0; k < b.outerSize(); ++k)
    for (Sparse::InnerIterator it(b, k); it; ++it) t.emplace_back(a.rows() + it.row(), a.cols() + it.col(), it.value());
  Sparse m(a.rows() + b.rows(), a.cols() + b.cols());
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

// Solves A X = B (three columns) through the supernodal factor, on one core or two.
Eigen::MatrixX3d solve(SupernodalLdlt& f, const Eigen::MatrixX3d& B, bool parallel) {
  const int n = f.size();
  std::vector<double> Y(4 * static_cast<size_t>(n), 0.0);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < 3; ++c) Y[4 * f.permutation()[r] + c] = B(r, c);
  f.solve(Y.data(), parallel);
  Eigen::MatrixX3d X(n, 3);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < 3; ++c) X(r, c) = Y[4 * f.permutation()[r] + c];
  return X;
}

void expect_solves(const Sparse& A, const char* what) {
  SCOPED_TRACE(what);
  SupernodalLdlt f;
  ASSERT_TRUE(f.compute(A));
  ASSERT_EQ(f.size(), A.rows());
  Eigen::SimplicialLDLT<Sparse, Eigen::Lower, Eigen::AMDOrdering<int>> reference(A);
  ASSERT_EQ(reference.info(), Eigen::Success);
  EXPECT_EQ(f.nonzeros(), reference.matrixL().nestedExpression().nonZeros());  // the same fill (strictly lower)
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  Eigen::MatrixX3d B(A.rows(), 3);
  for (Eigen::Index k = 0; k < B.size(); ++k) B.data()[k] = g(rng);
  const Eigen::MatrixX3d one = solve(f, B, false), two = solve(f, B, true);
  const Eigen::MatrixX3d expected = reference.solve(B);
  EXPECT_LT((one - expected).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + expected.cwiseAbs().maxCoeff()));
  EXPECT_LT((A * one - B).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + B.cwiseAbs().maxCoeff()));
  EXPECT_EQ((one - two).cwiseAbs().maxCoeff(), 0.0) << "one core and two cores differ";
  // Solving again gives the same answer: the cores' buffers are left clean.
  EXPECT_EQ((solve(f, B, true) - two).cwiseAbs().maxCoeff(), 0.0);
}

TEST(SupernodalLdlt, SolvesLikeEigensSimplicialFactorOnOneCoreOrTwoWithTheSameBits) {
  expect_solves(grid_matrix(60, 50, 1e-3, 1), "grid 60 × 50");
  expect_solves(grid_matrix(200, 3, 0.5, 2), "long strip");
  expect_solves(grid_matrix(1, 1, 2.0, 3), "1 × 1");
  expect_solves(grid_matrix(7, 1, 0.1, 4), "a path (one chain: no subtrees to share)");
  expect_solves(block_diagonal(grid_matrix(30, 20, 0.01, 5), grid_matrix(9, 9, 0.2, 6)), "two components");
}

TEST(SupernodalLdlt, SolvesAMeshLaplacian) {
  // The cotangent Laplacian of a closed box with one vertex held (SPD after removing it).
  const Mesh box = make_box(Vec3(1, 2, 3), 12);
  const Sparse L = cotangent_laplacian(box.V, box.F, WeightPolicy::Clamped);
  const Eigen::Index n = L.rows() - 1;
  std::vector<Eigen::Triplet<double>> t;
  for (int k = 1; k < L.outerSize(); ++k)
    for (Sparse::InnerIterator it(L, k); it; ++it)
      if (it.row() > 0) t.emplace_back(it.row() - 1, it.col() - 1, it.value());
  Sparse A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  expect_solves(A, "box Laplacian");
}

TEST(SupernodalLdlt, SplitsTheWorkOfAGridBetweenTheCores) {
  SupernodalLdlt f;
  ASSERT_TRUE(f.compute(grid_matrix(60, 50, 1e-3, 1)));
  EXPECT_GT(f.top_share(), 0.0);  // the rows above the subtrees: solved on one core, after both
  EXPECT_LT(f.top_share(), 0.3);
}

// The factorisation the ARAP solver takes from CHOLMOD (another ordering: its own fill) gives the same
// solutions as Eigen's, to rounding; CHOLMOD's own solve too.
void expect_cholmod_agrees(const Sparse& A, const char* what) {
  SCOPED_TRACE(what);
  if (!CholmodLdlt::available()) {
    GTEST_SKIP() << "built without CHOLMOD";
  }
  CholmodLdlt chol;
  ASSERT_TRUE(chol.compute(A));
  Sparse L;
  Eigen::VectorXd D;
  Eigen::VectorXi P;
  ASSERT_TRUE(chol.ldlt_factor(L, D, P));
  SupernodalLdlt from_cholmod, from_eigen;
  from_cholmod.compute_from_factor(L, D, P);
  ASSERT_TRUE(from_eigen.compute(A));
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  Eigen::MatrixX3d B(A.rows(), 3);
  for (Eigen::Index k = 0; k < B.size(); ++k) B.data()[k] = g(rng);
  const Eigen::MatrixX3d x_eigen = solve(from_eigen, B, false), x_chol = solve(from_cholmod, B, true);
  const double scale = 1.0 + x_eigen.cwiseAbs().maxCoeff();
  EXPECT_LT((x_chol - x_eigen).cwiseAbs().maxCoeff(), 1e-10 * scale);
  EXPECT_EQ((solve(from_cholmod, B, false) - x_chol).cwiseAbs().maxCoeff(), 0.0);
  Eigen::Matrix<double, Eigen::Dynamic, 3> X = B;
  chol.solve(X);
  EXPECT_LT((X - x_eigen).cwiseAbs().maxCoeff(), 1e-10 * scale);
}

TEST(CholmodLdlt, ItsFactorAndItsSolveAgreeWithEigensToRounding) {
  expect_cholmod_agrees(grid_matrix(60, 50, 1e-3, 1), "grid 60 × 50");
  expect_cholmod_agrees(grid_matrix(7, 1, 0.1, 4), "a path");
  expect_cholmod_agrees(block_diagonal(grid_matrix(30, 20, 0.01, 5), grid_matrix(9, 9, 0.2, 6)), "two components");
  const Mesh box = make_box(Vec3(1, 2, 3), 24);
  const Sparse L = cotangent_laplacian(box.V, box.F, WeightPolicy::IntrinsicDelaunay);
  Sparse A = L;
  A.coeffRef(0, 0) += 1.0;  // one vertex tied down: SPD
  expect_cholmod_agrees(A, "box Laplacian (intrinsic Delaunay)");
}

TEST(CholmodLdlt, RefusesAnIndefiniteMatrix) {
  if (!CholmodLdlt::available()) {
    GTEST_SKIP() << "built without CHOLMOD";
  }
  Sparse A(2, 2);
  A.insert(0, 0) = 1.0;
  A.insert(1, 1) = -1.0;
  CholmodLdlt chol;
  EXPECT_FALSE(chol.compute(A));
}

TEST(SupernodalLdlt, RefusesASingularMatrix) {
  Sparse A(2, 2);  // an empty column: a zero pivot
  A.insert(0, 0) = 1.0;
  SupernodalLdlt f;
  EXPECT_FALSE(f.compute(A));
}

}  // namespace
}  // namespace zoo
