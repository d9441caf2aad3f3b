#include "zoo/arap_solver.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "zoo/error.h"
#include "zoo/supernodal_ldlt.h"
#include "zoo/util.h"
#include "simd4.h"

namespace zoo {

// ---------------------------------------------------------------------------------------------------------
// Rotation fit: maximise f(R) = tr(Rᵀ M) over SO(3).
// With R ← exp([ω]×) R and B = M Rᵀ: gradient g = axial(B − Bᵀ), Hessian H = tr(B) I − sym(B) (exact at any R).
// Newton steps ω = H⁻¹ g converge quadratically from a warm start; where H is not positive definite (far
// from the optimum, or a rank-deficient M) we take Müller et al.'s step ω = g / |tr B|, which always ascends.
// The state is a unit quaternion, so R stays exactly orthonormal (det +1) however many updates it sees.
// Four vertices are fitted at once, one per SIMD lane; a lane that has converged keeps its rotation while
// the others go on.
// ---------------------------------------------------------------------------------------------------------
namespace {

void fit_rotation_svd(const Eigen::Matrix3d& M, Eigen::Matrix3d& R) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d U = svd.matrixU();
  const Eigen::Matrix3d V = svd.matrixV();
  // M = U Σ Vᵀ; argmax tr(Rᵀ M) = U Vᵀ, with the sign of the smallest singular direction flipped if needed.
  if ((U * V.transpose()).determinant() < 0) U.col(2) *= -1.0;
  R = U * V.transpose();
}

}  // namespace

// The kernels (arap_kernels.inc): compiled for this build's own flags, and where the build is portable also
// for AVX2 + FMA, chosen at run time (simd4.h).
namespace arap_kernels_base {
namespace simd = ::zoo::simd::native;
#include "arap_kernels.inc"
}  // namespace arap_kernels_base
#if ZOO_SIMD_DISPATCH
ZOO_AVX2_BEGIN
namespace arap_kernels_avx2 {
namespace simd = ::zoo::simd::avx2;
#include "arap_kernels.inc"
}  // namespace arap_kernels_avx2
ZOO_AVX2_END
#endif

void fit_rotations(int count, const Eigen::Matrix3d* M, Eigen::Quaterniond* q, Eigen::Matrix3d* R) {
  ZOO_SIMD_CALL(arap_kernels_base, arap_kernels_avx2, fit_rotations_batch(count, M, q, R));
}

void fit_rotation(const Eigen::Matrix3d& M, Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  fit_rotations(1, &M, &q, &R);
}

// ---------------------------------------------------------------------------------------------------------

using RowPoints = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct ArapSolver::Impl {
  ArapOptions opt;
  int n = 0;
  Points rest;
  Triangles F;
  bool parallel = false;

  // Spokes: one-ring CSR (i → j), weight and rest edge e_ij = p_i − p_j.
  std::vector<int> adj_start, adj_j;
  std::vector<double> adj_w;
  std::vector<Eigen::Vector3d> adj_e;
  // Spokes-and-rims: per triangle corner weights c_k (edge opposite corner k) and rest edges e_k.
  std::vector<Eigen::Vector3d> tri_c;
  std::vector<Eigen::Matrix3d> tri_e;  // column k = e_k = p_{k+1} − p_{k+2}
  std::vector<int> vt_start, vt_tri;   // vertex → its triangles
  // Per vertex Σ w |e|² of its cell (constant part of the energy).
  std::vector<double> rest_sq;
  // Right-hand side, either energy: b_i = Σ_v R_v d_iv over v in {i} ∪ one-ring(i), d_iv constant (star CSR).
  std::vector<int> star_start, star_v;
  std::vector<Eigen::Vector3d> star_d;
  // Spokes-and-rims local step: M_i = Σ_t∋i Σ_k c_k ẽ_k e_kᵀ is linear in the positions, so over the same star
  // M_i = Σ_{v ≠ i} (p_v − p_i) h_ivᵀ with constant h_iv (the star's first entry, v = i, is unused): one
  // gather per vertex, no per-triangle 3×3 matrices.
  std::vector<Eigen::Vector3d> star_h;

  Eigen::SparseMatrix<double> L;  // n × n, the Laplacian of the weights above

  // Partition: fixed = user constraints then held vertices.
  std::vector<int> constrained, held, fixed, free_vertices;
  std::vector<int> free_index, fixed_index;  // per vertex, -1 when not in that set
  std::vector<int> lfc_start, lfc_col;       // per free row: L(i, fixed) entries
  std::vector<double> lfc_val;

  // Soft constraints: λ_i per vertex (empty: none) added to L_ff's diagonal, and their targets q.
  std::vector<double> soft;
  Points soft_q;
  double soft_energy(const Points& P) const {
    double e = 0;
    if (!soft.empty())
      for (int i : free_vertices) e += soft[i] * (P.row(i) - soft_q.row(i)).squaredNorm();
    return e;
  }

  SupernodalLdlt ldlt;  // of L_ff
  double precompute_ms = 0;

  // The active set (factor()): the vertices whose rotations a free vertex's right-hand side reads (the free
  // vertices and their one-rings) and the triangles at them. Every other vertex's cell has only fixed
  // vertices, so within a solve its rotation and energy stay what the solve's first local step found: the
  // later local steps skip them (surface refinement holds most of the surface). Empty: everything is active.
  std::vector<int> active_v, active_f;
  std::vector<char> is_active;  // per vertex (sized with active_v)
  double inactive_energy = 0;   // of the current solve: the skipped vertices' energy (constant)

  // State and scratch (sized once). Q is the rotation state (unit quaternions), R its matrices.
  std::vector<Eigen::Matrix3d> R;
  std::vector<Eigen::Quaterniond> Q;
  std::vector<double> tri_s;  // per triangle Σ c |e'|² (local step, spokes and rims)
  RowPoints xfix;
  Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor> y;  // x, y, z padded to 4: one AVX register per row

  void build(const Points& V, const Triangles& Fin, const ArapOptions& o);
  void factor(const std::vector<int>& c);
  /// `active_only`: the active set only (plus inactive_energy); otherwise every vertex, and inactive_energy
  /// is set to the skipped vertices' part of the result.
  double local_step(const Points& P, std::vector<Eigen::Quaterniond>& Qs, std::vector<Eigen::Matrix3d>& Rot,
                    bool fit = true, bool active_only = false);
  void global_step(Points& P);
  void find_active_set();
  void check_constraints(const std::vector<int>& c) const;
};

void ArapSolver::Impl::build(const Points& V, const Triangles& Fin, const ArapOptions& o) {
  opt = o;
  if (opt.weights == WeightPolicy::Auto)  // cotangent.h: signed where the energy's cells keep it >= 0
    opt.weights = opt.energy == ArapEnergy::SpokesAndRims ? WeightPolicy::Raw : WeightPolicy::Clamped;
  n = static_cast<int>(V.rows());
  if (n == 0) throw InvalidInput("ARAP: the mesh has no vertices");
  if (Fin.rows() == 0) throw InvalidInput("ARAP: the mesh has no triangles");
  for (int i = 0; i < n; ++i)
    if (!V.row(i).allFinite()) throw InvalidInput("ARAP: rest vertex " + std::to_string(i) + " is not finite");
  for (Eigen::Index f = 0; f < Fin.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (Fin(f, k) < 0 || Fin(f, k) >= n)
        throw InvalidInput("ARAP: triangle " + std::to_string(f) + " refers to vertex " + std::to_string(Fin(f, k)) +
                           " of " + std::to_string(n));
  rest = V;
  parallel = n >= opt.parallel_threshold;
  // Spokes with the relative floor clamp merged edges, not corners: their corners come raw.
  const bool edge_floor = opt.energy == ArapEnergy::Spokes && opt.weights == WeightPolicy::Clamped;
  CornerWeights cw = corner_weights(V, Fin, edge_floor ? WeightPolicy::Raw : opt.weights, edge_floor);
  F = std::move(cw.F);  // the cells: the input triangles, or the intrinsic Delaunay ones (same vertices)
  const int nf = static_cast<int>(F.rows());

  std::vector<Eigen::Triplet<double>> trip;
  rest_sq.assign(n, 0.0);
  if (opt.energy == ArapEnergy::SpokesAndRims) {
    const double* c = cw.c.data();  // row-major: c[3 f + k]
    tri_c.resize(nf);
    tri_e.resize(nf);
    for (int f = 0; f < nf; ++f) {
      double sq = 0;
      for (int k = 0; k < 3; ++k) {
        const int i = F(f, (k + 1) % 3), j = F(f, (k + 2) % 3);
        const double w = c[3 * f + k];
        tri_c[f][k] = w;
        tri_e[f].col(k) = (V.row(i) - V.row(j)).transpose();
        sq += w * tri_e[f].col(k).squaredNorm();
        trip.emplace_back(i, j, -w);
        trip.emplace_back(j, i, -w);
        trip.emplace_back(i, i, w);
        trip.emplace_back(j, j, w);
      }
      for (int k = 0; k < 3; ++k) rest_sq[F(f, k)] += sq;
    }
    // vertex → (triangle, corner)
    vt_start.assign(n + 1, 0);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) ++vt_start[F(f, k) + 1];
    std::partial_sum(vt_start.begin(), vt_start.end(), vt_start.begin());
    vt_tri.resize(vt_start[n]);
    std::vector<int> vt_corner(vt_start[n]);
    std::vector<int> fill(vt_start.begin(), vt_start.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) {
        const int p = fill[F(f, k)]++;
        vt_tri[p] = f;
        vt_corner[p] = k;
      }
    tri_s.resize(nf);
    // Right-hand side (Chao et al.): b_i = Σ over the triangles t at i (corner m) of R̄_t h_tm, with R̄_t the
    // mean of t's three rotations and h_tm = c_{m+2} e_{m+2} − c_{m+1} e_{m+1} (indices mod 3); so
    // d_iv = ⅓ Σ h_tm over the triangles at i that contain v. The local step's h_iv (star_h) is Σ h_tk over
    // the triangles at i, k the corner of v: T_t = Σ_k c_k ẽ_k e_kᵀ = Σ_k p_k h_tkᵀ.
    star_start.assign(n + 1, 0);
    struct StarEntry {
      int v;
      Eigen::Vector3d d, h;
    };
    std::vector<StarEntry> star;
    auto corner_h = [&](int f, int m) {
      const int k2 = (m + 2) % 3, k1 = (m + 1) % 3;
      return Eigen::Vector3d(tri_c[f][k2] * tri_e[f].col(k2) - tri_c[f][k1] * tri_e[f].col(k1));
    };
    for (int i = 0; i < n; ++i) {
      star.assign(1, {i, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
      for (int p = vt_start[i]; p < vt_start[i + 1]; ++p) {
        const int f = vt_tri[p], m = vt_corner[p];
        const Eigen::Vector3d h = corner_h(f, m) / 3.0;
        for (int k = 0; k < 3; ++k) {
          const int v = F(f, k);
          auto at = std::find_if(star.begin(), star.end(), [v](const auto& e) { return e.v == v; });
          if (at == star.end()) at = star.insert(star.end(), {v, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
          at->d += h;
          at->h += corner_h(f, k);
        }
      }
      for (const auto& e : star) star_v.push_back(e.v), star_d.push_back(e.d), star_h.push_back(e.h);
      star_start[i + 1] = static_cast<int>(star_v.size());
    }
  } else {
    // Undirected edge weights w_ij = Σ_t ½ cot, merged; then clamped.
    struct E {
      int i, j;
      double w;
    };
    std::vector<E> e;
    e.reserve(static_cast<size_t>(nf) * 3);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) {
        int i = F(f, (k + 1) % 3), j = F(f, (k + 2) % 3);
        if (i > j) std::swap(i, j);
        e.push_back({i, j, cw.c(f, k)});
      }
    std::sort(e.begin(), e.end(), [](const E& a, const E& b2) { return a.i != b2.i ? a.i < b2.i : a.j < b2.j; });
    std::vector<E> m;
    for (const E& x : e) {
      if (!m.empty() && m.back().i == x.i && m.back().j == x.j)
        m.back().w += x.w;
      else
        m.push_back(x);
    }
    if (edge_floor) {
      std::vector<double> ws(m.size());
      for (size_t k = 0; k < m.size(); ++k) ws[k] = m[k].w;
      const double fl = clamped_weight_floor(ws);
      for (E& x : m) x.w = std::max(x.w, fl);
    }
    adj_start.assign(n + 1, 0);
    for (const E& x : m) ++adj_start[x.i + 1], ++adj_start[x.j + 1];
    std::partial_sum(adj_start.begin(), adj_start.end(), adj_start.begin());
    adj_j.resize(adj_start[n]);
    adj_w.resize(adj_start[n]);
    adj_e.resize(adj_start[n]);
    std::vector<int> fill(adj_start.begin(), adj_start.end() - 1);
    for (const E& x : m) {
      const Eigen::Vector3d eij = (V.row(x.i) - V.row(x.j)).transpose();
      int p = fill[x.i]++;
      adj_j[p] = x.j, adj_w[p] = x.w, adj_e[p] = eij;
      p = fill[x.j]++;
      adj_j[p] = x.i, adj_w[p] = x.w, adj_e[p] = -eij;
      trip.emplace_back(x.i, x.j, -x.w);
      trip.emplace_back(x.j, x.i, -x.w);
      trip.emplace_back(x.i, x.i, x.w);
      trip.emplace_back(x.j, x.j, x.w);
    }
    // Right-hand side (Sorkine & Alexa): b_i = ½ Σ_j w_ij (R_i + R_j) e_ij.
    star_start.assign(n + 1, 0);
    for (int i = 0; i < n; ++i) {
      Eigen::Vector3d self = Eigen::Vector3d::Zero();
      for (int p = adj_start[i]; p < adj_start[i + 1]; ++p) {
        self += 0.5 * adj_w[p] * adj_e[p];
        rest_sq[i] += adj_w[p] * adj_e[p].squaredNorm();
      }
      star_v.push_back(i), star_d.push_back(self);
      for (int p = adj_start[i]; p < adj_start[i + 1]; ++p) {
        star_v.push_back(adj_j[p]);
        star_d.push_back(0.5 * adj_w[p] * adj_e[p]);
      }
      star_start[i + 1] = static_cast<int>(star_v.size());
    }
  }
  L.resize(n, n);
  L.setFromTriplets(trip.begin(), trip.end());
  R.assign(n, Eigen::Matrix3d::Identity());
  Q.assign(n, Eigen::Quaterniond::Identity());
}

void ArapSolver::Impl::check_constraints(const std::vector<int>& c) const {
  if (c.empty()) throw InvalidInput("ARAP: needs at least one constrained vertex");
  std::vector<char> seen(n, 0);
  for (int v : c) {
    if (v < 0 || v >= n)
      throw InvalidInput("ARAP: constrained vertex " + std::to_string(v) + " is out of range (mesh has " +
                         std::to_string(n) + " vertices)");
    if (seen[v]) throw InvalidInput("ARAP: vertex " + std::to_string(v) + " is constrained twice");
    seen[v] = 1;
  }
}

void ArapSolver::Impl::factor(const std::vector<int>& c) {
  const auto t0 = std::chrono::steady_clock::now();
  check_constraints(c);
  constrained = c;

  // Connected components (over triangles); those without a constraint are held in place.
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 1; k < 3; ++k) {
      const int a = find(F(f, 0)), bb = find(F(f, k));
      if (a != bb) parent[a] = bb;
    }
  std::vector<char> anchored(n, 0);
  for (int v : c) anchored[find(v)] = 1;
  std::vector<char> is_fixed(n, 0);
  for (int v : c) is_fixed[v] = 1;
  held.clear();
  for (int v = 0; v < n; ++v)
    if (!anchored[find(v)] && !is_fixed[v]) held.push_back(v), is_fixed[v] = 1;

  fixed = constrained;
  fixed.insert(fixed.end(), held.begin(), held.end());
  fixed_index.assign(n, -1);
  for (size_t k = 0; k < fixed.size(); ++k) fixed_index[fixed[k]] = static_cast<int>(k);
  free_vertices.clear();
  free_index.assign(n, -1);
  for (int v = 0; v < n; ++v)
    if (!is_fixed[v]) free_index[v] = static_cast<int>(free_vertices.size()), free_vertices.push_back(v);
  const int nfree = static_cast<int>(free_vertices.size());

  // L_ff and the L_fc rows.
  std::vector<Eigen::Triplet<double>> trip;
  lfc_start.assign(nfree + 1, 0);
  lfc_col.clear();
  lfc_val.clear();
  for (int r = 0; r < nfree; ++r) {
    const int i = free_vertices[r];
    for (Eigen::SparseMatrix<double>::InnerIterator it(L, i); it; ++it) {  // column i == row i (symmetric)
      const int j = static_cast<int>(it.row());
      if (free_index[j] >= 0)
        trip.emplace_back(r, free_index[j], it.value());
      else
        lfc_col.push_back(fixed_index[j]), lfc_val.push_back(it.value());
    }
    if (!soft.empty() && soft[i] > 0) trip.emplace_back(r, r, soft[i]);
    lfc_start[r + 1] = static_cast<int>(lfc_col.size());
  }
  ldlt = SupernodalLdlt();
  if (nfree > 0) {
    Eigen::SparseMatrix<double> Lff(nfree, nfree);
    Lff.setFromTriplets(trip.begin(), trip.end());
    // Eigen's simplicial factorisation: CHOLMOD's (cholmod_ldlt.h) is no faster on these Laplacians and
    // handing its factor over costs more than it saves (docs/arap.md, "Solvers").
    if (!ldlt.compute(Lff)) throw Error("ARAP: the Laplacian could not be factored");
    const Eigen::VectorXd& D = ldlt.pivots();
    const double dmax = D.cwiseAbs().maxCoeff();
    for (int k = 0; k < nfree; ++k)
      if (!(D[k] > 1e-14 * dmax))
        throw InvalidInput(opt.weights == WeightPolicy::Raw
                               ? "ARAP: with raw cotangent weights the Laplacian of this mesh is not positive definite "
                                 "(too many negative weights); use clamped weights"
                           : opt.weights == WeightPolicy::Clamped
                               ? "ARAP: the Laplacian is singular (degenerate mesh)"
                               : std::string("ARAP: with ") + weight_policy_name(opt.weights) +
                                     " weights a free vertex has no positive weight (singular Laplacian); "
                                     "use clamped weights");
  }
  y.setZero(nfree, 4);
  xfix.resize(static_cast<Eigen::Index>(fixed.size()), 3);
  find_active_set();
  precompute_ms = ms_since(t0);
}

double ArapSolver::Impl::local_step(const Points& P, std::vector<Eigen::Quaterniond>& Qs,
                                    std::vector<Eigen::Matrix3d>& Rot, bool fit, bool active_only) {
  return ZOO_SIMD_CALL(arap_kernels_base, arap_kernels_avx2, local_step(*this, P, Qs, Rot, fit, active_only));
}

void ArapSolver::Impl::find_active_set() {
  active_v.clear();
  active_f.clear();
  std::vector<char> on(n, 0);
  for (int i : free_vertices)
    for (int p = star_start[i]; p < star_start[i + 1]; ++p) on[star_v[p]] = 1;
  for (int v = 0; v < n; ++v)
    if (on[v]) active_v.push_back(v);
  // Worth it only when a good share of the mesh is skipped (gathering costs a little per vertex).
  if (active_v.size() * 10 > static_cast<size_t>(n) * 8) {
    active_v.clear();
    is_active.clear();
    return;
  }
  if (opt.energy == ArapEnergy::SpokesAndRims)
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      if (on[F(f, 0)] || on[F(f, 1)] || on[F(f, 2)]) active_f.push_back(static_cast<int>(f));
  is_active = std::move(on);
}

void ArapSolver::Impl::global_step(Points& P) {
  ZOO_SIMD_CALL(arap_kernels_base, arap_kernels_avx2, global_step(*this, P));
}

// ---------------------------------------------------------------------------------------------------------

ArapSolver::ArapSolver() : impl_(std::make_unique<Impl>()) {}
ArapSolver::~ArapSolver() = default;
ArapSolver::ArapSolver(ArapSolver&&) noexcept = default;
ArapSolver& ArapSolver::operator=(ArapSolver&&) noexcept = default;

void ArapSolver::precompute(const Points& V, const Triangles& F, const std::vector<int>& constrained,
                            const ArapOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  auto fresh = std::make_unique<Impl>();
  fresh->build(V, F, options);
  fresh->factor(constrained);
  fresh->precompute_ms = ms_since(t0);
  impl_ = std::move(fresh);  // the old state survives a failed precompute
}

void ArapSolver::set_constrained(const std::vector<int>& constrained) {
  if (impl_->n == 0) throw InvalidInput("ARAP: set_constrained before precompute");
  impl_->check_constraints(constrained);
  impl_->factor(constrained);
}

void ArapSolver::set_soft_weights(const std::vector<double>& s) {
  Impl& m = *impl_;
  if (m.n == 0) throw InvalidInput("ARAP: set_soft_weights before precompute");
  if (!s.empty() && s.size() != static_cast<size_t>(m.n))
    throw InvalidInput("ARAP: " + std::to_string(s.size()) + " soft weights for " + std::to_string(m.n) + " vertices");
  std::vector<double> soft;
  for (size_t i = 0; i < s.size(); ++i) {
    if (!(s[i] >= 0 && std::isfinite(s[i])))
      throw InvalidInput("ARAP: soft weight of vertex " + std::to_string(i) + " is negative or not finite");
    if (s[i] > 0 && soft.empty()) soft.assign(s.size(), 0.0);
    if (s[i] > 0) soft[i] = s[i] * m.L.coeff(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i));
  }
  std::swap(m.soft, soft);
  try {
    m.factor(m.constrained);
  } catch (...) {
    std::swap(m.soft, soft);
    m.factor(m.constrained);
    throw;
  }
  if (m.soft_q.rows() != m.n) m.soft_q = m.rest;
}

void ArapSolver::set_soft_targets(const Points& Q) {
  Impl& m = *impl_;
  if (Q.rows() != m.n)
    throw InvalidInput("ARAP: " + std::to_string(Q.rows()) + " soft targets for " + std::to_string(m.n) + " vertices");
  for (Eigen::Index i = 0; i < Q.rows(); ++i)
    if (!Q.row(i).allFinite())
      throw InvalidInput("ARAP: soft target of vertex " + std::to_string(i) + " is not finite");
  m.soft_q = Q;
}

ArapSolveStats ArapSolver::solve(const Points& targets, Points& P, int max_iterations, double tolerance) {
  const auto t0 = std::chrono::steady_clock::now();
  Impl& m = *impl_;
  if (m.n == 0) throw InvalidInput("ARAP: solve before precompute");
  if (P.rows() != m.n)
    throw InvalidInput("ARAP: initial guess has " + std::to_string(P.rows()) + " rows for " + std::to_string(m.n) +
                       " vertices");
  if (targets.rows() != static_cast<Eigen::Index>(m.constrained.size()))
    throw InvalidInput("ARAP: " + std::to_string(targets.rows()) + " targets for " +
                       std::to_string(m.constrained.size()) + " constrained vertices");
  if (max_iterations < 0) throw InvalidInput("ARAP: negative iteration count");
  if (!(tolerance >= 0)) throw InvalidInput("ARAP: tolerance must be >= 0");
  for (Eigen::Index k = 0; k < targets.rows(); ++k)
    if (!targets.row(k).allFinite())
      throw InvalidInput("ARAP: target of constrained vertex " + std::to_string(m.constrained[k]) + " is not finite");
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    if (!P.row(i).allFinite())
      throw InvalidInput("ARAP: initial guess of vertex " + std::to_string(i) + " is not finite");

  const size_t nc = m.constrained.size();
  for (size_t k = 0; k < nc; ++k) {
    m.xfix.row(static_cast<Eigen::Index>(k)) = targets.row(static_cast<Eigen::Index>(k));
    P.row(m.constrained[k]) = targets.row(static_cast<Eigen::Index>(k));
  }
  for (size_t k = 0; k < m.held.size(); ++k) m.xfix.row(static_cast<Eigen::Index>(nc + k)) = P.row(m.held[k]);

  ArapSolveStats stats;
  stats.energy.reserve(static_cast<size_t>(max_iterations) + 1);
  // E before the first global step, with the rotations that step uses (fitted to P, or kept).
  double E = m.local_step(P, m.Q, m.R, m.opt.fit_initial_rotations) + m.soft_energy(P);
  stats.energy.push_back(E);
  for (int it = 0; it < max_iterations; ++it) {
    const auto t_global = std::chrono::steady_clock::now();
    m.global_step(P);
    const auto t_local = std::chrono::steady_clock::now();
    const double E_new = m.local_step(P, m.Q, m.R, true, true) + m.soft_energy(P);
    stats.ms_global += std::chrono::duration<double, std::milli>(t_local - t_global).count();
    stats.ms_local += ms_since(t_local);
    stats.energy.push_back(E_new);
    ++stats.iterations;
    const double decrease = E - E_new;
    E = E_new;
    if (tolerance > 0 && decrease <= tolerance * (E + decrease)) {  // tolerance 0: all iterations
      stats.converged = true;
      break;
    }
  }
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    if (!P.row(i).allFinite())
      throw Error("ARAP: the solve produced a non-finite position (vertex " + std::to_string(i) + ")");
  stats.ms_total = ms_since(t0);
  stats.ms_per_iteration = stats.iterations ? stats.ms_total / stats.iterations : 0.0;
  return stats;
}

double ArapSolver::energy(const Points& P) const {
  if (P.rows() != impl_->n) throw InvalidInput("ARAP: energy of a position set of the wrong size");
  std::vector<Eigen::Matrix3d> Rot = impl_->R;
  std::vector<Eigen::Quaterniond> Qs = impl_->Q;
  // local_step is logically const here: it only writes the scratch buffers and the rotations we pass.
  return const_cast<Impl&>(*impl_).local_step(P, Qs, Rot) + impl_->soft_energy(P);
}

const std::vector<Eigen::Matrix3d>& ArapSolver::rotations() const { return impl_->R; }
void ArapSolver::reset_rotations() {
  impl_->R.assign(impl_->n, Eigen::Matrix3d::Identity());
  impl_->Q.assign(impl_->n, Eigen::Quaterniond::Identity());
}
const std::vector<Eigen::Quaterniond>& ArapSolver::rotation_quaternions() const { return impl_->Q; }
void ArapSolver::set_rotations(const std::vector<Eigen::Matrix3d>& R, const std::vector<Eigen::Quaterniond>& Q) {
  if (R.size() != static_cast<size_t>(impl_->n) || Q.size() != static_cast<size_t>(impl_->n))
    throw InvalidInput("ARAP: " + std::to_string(R.size()) + " rotations for " + std::to_string(impl_->n) +
                       " vertices");
  impl_->R = R;
  impl_->Q = Q;
}
int ArapSolver::vertex_count() const { return impl_->n; }
const std::vector<int>& ArapSolver::constrained() const { return impl_->constrained; }
const std::vector<int>& ArapSolver::held_vertices() const { return impl_->held; }
double ArapSolver::precompute_ms() const { return impl_->precompute_ms; }
long ArapSolver::factor_nonzeros() const { return impl_->ldlt.nonzeros(); }
const ArapOptions& ArapSolver::options() const { return impl_->opt; }

}  // namespace zoo
