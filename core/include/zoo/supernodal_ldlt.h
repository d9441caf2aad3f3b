#pragma once
// Sparse LDLᵀ for the ARAP global step: factored once, then solved with three right-hand sides (x, y, z)
// every iteration, on up to two cores.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <vector>

namespace zoo {

/// LDLᵀ of a sparse symmetric positive definite matrix, stored for fast repeated solves.
///
/// Eigen's SimplicialLDLT (AMD ordering) computes the factor. It is then relabelled in a postorder of its
/// elimination tree (an equivalent ordering: same fill, and every subtree becomes a range of rows) and stored
/// by supernodes, runs of columns that share one row pattern, as dense blocks: the solve streams 8 bytes per
/// non-zero instead of 12 (no row index each) and reads its right-hand sides in contiguous runs.
/// For two cores the elimination tree is split into two sets of disjoint subtrees of about equal work, one
/// per core, and the rows above them ("top"), which one core does. Each row sees the same operations in
/// the same order whatever the thread count, so a solve gives the same bits on one core or two.
class SupernodalLdlt {
 public:
  /// Factors A (its lower triangle is read). False if Eigen's factorization fails; the pivots() then tell
  /// nothing. Positive definiteness is the caller's to check on pivots().
  bool compute(const Eigen::SparseMatrix<double>& A);
  /// Takes a factor computed elsewhere (CHOLMOD's, cholmod_ldlt.h): P A Pᵀ = L D Lᵀ with L unit lower
  /// triangular (its strictly lower entries are read, rows ascending in each column), D the pivots and
  /// P[r] the row of P A Pᵀ that row r of A becomes. Any fill-reducing ordering will do.
  void compute_from_factor(const Eigen::SparseMatrix<double>& L, const Eigen::VectorXd& D, const Eigen::VectorXi& P);

  int size() const { return n_; }
  long nonzeros() const { return static_cast<long>(values_.size()); }  ///< strictly lower non-zeros of L
  const Eigen::VectorXd& pivots() const { return D_; }                 ///< D, in elimination order
  /// Unknown r of A is row permutation()[r] of the array solve() works on.
  const std::vector<int>& permutation() const { return perm_; }
  /// Share of the work that the rows above the two cores' subtrees take (diagnostic).
  double top_share() const { return top_share_; }

  /// Solves A X = B in place: Y holds size() rows of 4 doubles (three right-hand sides and padding) in
  /// elimination order. Two OpenMP threads when `parallel`, one otherwise; the same bits either way.
  void solve(double* Y, bool parallel);

  /// A supernode of the stored factor (public for the solve kernels, supernodal_kernels.inc).
  struct Supernode {
    int first = 0, width = 0;  ///< columns first … first + width − 1
    int rows_begin = 0;        ///< rows_[rows_begin, rows_end): the rows below the diagonal block, ascending
    int rows_split = 0;        ///< rows from here on are top rows, which a subtree updates in its core's buffer
    int rows_end = 0;
    long values = 0;  ///< values_[values …]: strictly lower diagonal block packed by rows, then the rows below
  };

 private:
  int n_ = 0;
  Eigen::VectorXd D_;
  std::vector<double> Dinv_;
  std::vector<int> perm_;
  std::vector<Supernode> supernodes_;
  std::vector<int> rows_;
  std::vector<double> values_;
  std::vector<std::array<int, 2>> core_supernodes_[2];  ///< per core: ranges [begin, end) of supernodes
  std::vector<int> top_supernodes_, top_rows_;          ///< ascending
  std::vector<double> buffer_[2];                       ///< per core: its updates of top rows, n × 4
  double top_share_ = 0;
};

}  // namespace zoo
