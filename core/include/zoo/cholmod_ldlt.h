#pragma once
// CHOLMOD (SuiteSparse, Debian libsuitesparse-dev): supernodal sparse Cholesky with BLAS, the maintained
// peer of SupernodalLdlt (supernodal_ldlt.h). docs/arap.md benchmarks the two (and Eigen's simplicial
// LDLᵀ) on the ARAP Laplacians; what the ARAP solver takes from CHOLMOD is its factorisation, which
// SupernodalLdlt::compute_from_factor then restructures for its faster repeated solves.
//
// Without CHOLMOD at build time (ZOO_HAVE_CHOLMOD undefined) available() is false and compute() fails.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>

namespace zoo {

class CholmodLdlt {
 public:
  CholmodLdlt();
  ~CholmodLdlt();
  CholmodLdlt(CholmodLdlt&&) noexcept;
  CholmodLdlt& operator=(CholmodLdlt&&) noexcept;

  /// Whether the library was built with CHOLMOD.
  static bool available();

  /// Orders (CHOLMOD's choice: AMD, or METIS where it fills less) and factors the symmetric positive
  /// definite A (its lower triangle is read), supernodal. False if A is not positive definite or CHOLMOD
  /// is not available.
  bool compute(const Eigen::SparseMatrix<double>& A);
  int size() const;

  /// Solves A X = B in place for #A by 3 right-hand sides, with CHOLMOD's supernodal solve.
  void solve(Eigen::Matrix<double, Eigen::Dynamic, 3>& B) const;

  /// The factor as LDLᵀ of P A Pᵀ: L unit lower triangular (CSC; its diagonal entries are not stored),
  /// D the pivots, perm[r] the row of P A Pᵀ that row r of A becomes (Eigen's PermutationMatrix indices).
  /// False before a successful compute().
  bool ldlt_factor(Eigen::SparseMatrix<double>& L, Eigen::VectorXd& D, Eigen::VectorXi& perm) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace zoo
