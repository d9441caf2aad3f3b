#include "zoo/cholmod_ldlt.h"

#include <vector>

#ifdef ZOO_HAVE_CHOLMOD
#include <cholmod.h>
#endif

namespace zoo {

#ifdef ZOO_HAVE_CHOLMOD
struct CholmodLdlt::Impl {
  cholmod_common c;
  cholmod_factor* L = nullptr;
  int n = 0;
  Impl() {
    cholmod_start(&c);
    c.supernodal = CHOLMOD_SUPERNODAL;
    c.final_ll = 1;  // keep the supernodal LLᵀ
    c.print = 0;
  }
  ~Impl() {
    if (L) cholmod_free_factor(&L, &c);
    cholmod_finish(&c);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
};

CholmodLdlt::CholmodLdlt() : impl_(std::make_unique<Impl>()) {}
bool CholmodLdlt::available() { return true; }

bool CholmodLdlt::compute(const Eigen::SparseMatrix<double>& A) {
  Impl& m = *impl_;
  if (m.L) cholmod_free_factor(&m.L, &m.c);
  m.n = 0;
  // A's lower triangle as CHOLMOD's symmetric (stype −1) compressed-column matrix, without a copy.
  Eigen::SparseMatrix<double> lower = A.triangularView<Eigen::Lower>();
  lower.makeCompressed();
  cholmod_sparse S{};
  S.nrow = S.ncol = static_cast<size_t>(lower.rows());
  S.nzmax = static_cast<size_t>(lower.nonZeros());
  S.p = lower.outerIndexPtr();
  S.i = lower.innerIndexPtr();
  S.x = lower.valuePtr();
  S.stype = -1;
  S.itype = CHOLMOD_INT;
  S.xtype = CHOLMOD_REAL;
  S.dtype = CHOLMOD_DOUBLE;
  S.sorted = 1;
  S.packed = 1;
  m.L = cholmod_analyze(&S, &m.c);
  if (!m.L) return false;
  if (!cholmod_factorize(&S, m.L, &m.c) || m.c.status != CHOLMOD_OK || m.L->minor < m.L->n) {
    cholmod_free_factor(&m.L, &m.c);
    return false;
  }
  m.n = static_cast<int>(lower.rows());
  return true;
}

int CholmodLdlt::size() const { return impl_->n; }

void CholmodLdlt::solve(Eigen::Matrix<double, Eigen::Dynamic, 3>& B) const {
  Impl& m = *impl_;
  if (!m.L || B.rows() != m.n) return;
  cholmod_dense b{};
  b.nrow = static_cast<size_t>(m.n);
  b.ncol = 3;
  b.nzmax = b.nrow * 3;
  b.d = b.nrow;
  b.x = B.data();
  b.xtype = CHOLMOD_REAL;
  b.dtype = CHOLMOD_DOUBLE;
  cholmod_dense* x = cholmod_solve(CHOLMOD_A, m.L, &b, &m.c);
  if (!x) return;
  std::copy(static_cast<const double*>(x->x), static_cast<const double*>(x->x) + 3 * m.n, B.data());
  cholmod_free_dense(&x, &m.c);
}

bool CholmodLdlt::ldlt_factor(Eigen::SparseMatrix<double>& Lout, Eigen::VectorXd& D, Eigen::VectorXi& perm) const {
  Impl& m = *impl_;
  if (!m.L) return false;
  cholmod_factor* F = cholmod_copy_factor(m.L, &m.c);
  if (!F) return false;
  // Supernodal LLᵀ → simplicial LDLᵀ (packed, monotonic): column j holds D_j first, then L below it.
  if (!cholmod_change_factor(CHOLMOD_REAL, 0, 0, 1, 1, F, &m.c)) {
    cholmod_free_factor(&F, &m.c);
    return false;
  }
  const int n = static_cast<int>(F->n);
  const int* p = static_cast<const int*>(F->p);
  const int* nz = static_cast<const int*>(F->nz);
  const int* i = static_cast<const int*>(F->i);
  const double* x = static_cast<const double*>(F->x);
  const int* P = static_cast<const int*>(F->Perm);
  D.resize(n);
  perm.resize(n);
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < n; ++j) {
    D[j] = x[p[j]];
    for (int q = p[j] + 1; q < p[j] + nz[j]; ++q) t.emplace_back(i[q], j, x[q]);
    perm[P[j]] = j;  // CHOLMOD: row j of P A Pᵀ is row Perm[j] of A
  }
  Lout.resize(n, n);
  Lout.setFromTriplets(t.begin(), t.end());
  cholmod_free_factor(&F, &m.c);
  return true;
}

#else
struct CholmodLdlt::Impl {};
CholmodLdlt::CholmodLdlt() : impl_(std::make_unique<Impl>()) {}
bool CholmodLdlt::available() { return false; }
bool CholmodLdlt::compute(const Eigen::SparseMatrix<double>&) { return false; }
int CholmodLdlt::size() const { return 0; }
void CholmodLdlt::solve(Eigen::Matrix<double, Eigen::Dynamic, 3>&) const {}
bool CholmodLdlt::ldlt_factor(Eigen::SparseMatrix<double>&, Eigen::VectorXd&, Eigen::VectorXi&) const { return false; }
#endif

CholmodLdlt::~CholmodLdlt() = default;
CholmodLdlt::CholmodLdlt(CholmodLdlt&&) noexcept = default;
CholmodLdlt& CholmodLdlt::operator=(CholmodLdlt&&) noexcept = default;

}  // namespace zoo
