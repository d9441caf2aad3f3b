// The back-substitution of SupernodalLdlt (supernodal_ldlt.cpp): included there inside a namespace that
// defines `simd` (the SIMD variant) — twice where the build dispatches at run time (simd4.h). No includes.

namespace {

// The solve works on rows of 4 lanes (x, y, z, padding): one AVX register each.
using simd::D4;
using simd::fnmadd;
using simd::load;
using simd::set1;
using simd::store;
using simd::zero;

/// −Σ_t a[t] · x[t] over w rows x of 4 lanes, as two partial sums (even and odd t: half the FMA latency chain).
inline D4 dot_rows(const double* __restrict a, const double* __restrict x, int w) {
  D4 even = zero(), odd = zero();
  int t = 0;
  for (; t + 1 < w; t += 2) {
    even = fnmadd(set1(a[t]), load(x + 4 * t), even);
    odd = fnmadd(set1(a[t + 1]), load(x + 4 * t + 4), odd);
  }
  if (t < w) even = fnmadd(set1(a[t]), load(x + 4 * t), even);
  return even + odd;  // −Σ
}

/// Columns t0 … t0 + K − 1 of a supernode's backward pass: z_t = D⁻¹_t u_t − Σ_q B[q][t] z_rows[q], with B
/// the r × w block below the diagonal (row-major), two partial sums per column (even and odd q).
template <int K>
inline void backward_columns(double* __restrict ys, const double* __restrict dinv, const double* __restrict B, int w,
                             int t0, const int* __restrict rows, int r, const double* __restrict Y) {
  D4 even[K], odd[K];
  for (int k = 0; k < K; ++k) even[k] = load(ys + 4 * (t0 + k)) * set1(dinv[t0 + k]), odd[k] = zero();
  int q = 0;
  for (; q + 1 < r; q += 2) {
    const D4 y0 = load(Y + 4 * rows[q]), y1 = load(Y + 4 * rows[q + 1]);
    const double* b0 = B + static_cast<long>(q) * w + t0;
    const double* b1 = b0 + w;
    for (int k = 0; k < K; ++k) {
      even[k] = fnmadd(set1(b0[k]), y0, even[k]);
      odd[k] = fnmadd(set1(b1[k]), y1, odd[k]);
    }
  }
  if (q < r) {
    const D4 y0 = load(Y + 4 * rows[q]);
    const double* b0 = B + static_cast<long>(q) * w + t0;
    for (int k = 0; k < K; ++k) even[k] = fnmadd(set1(b0[k]), y0, even[k]);
  }
  for (int k = 0; k < K; ++k) store(ys + 4 * (t0 + k), even[k] + odd[k]);
}

void forward(const SupernodalView& f, const SupernodalLdlt::Supernode& s, double* Y, double* buffer) {
  // L u = y: the diagonal block by rows (gathers within the block), then the rows below get the block's
  // contribution (a dot product each); those in the top go to the core's buffer.
  const int w = s.width;
  double* ys = Y + 4 * static_cast<long>(s.first);
  const double* d = f.values + s.values;
  for (int v = 1; v < w; ++v) {
    store(ys + 4 * v, load(ys + 4 * v) + dot_rows(d, ys, v));
    d += v;
  }
  const double* B = d;
  for (int q = s.rows_begin; q < s.rows_end; ++q, B += w) {
    double* target = (q < s.rows_split ? Y : buffer) + 4 * static_cast<long>(f.rows[q]);
    store(target, load(target) + dot_rows(B, ys, w));
  }
}

void backward(const SupernodalView& f, const SupernodalLdlt::Supernode& s, double* Y) {
  // Lᵀ z = D⁻¹ u: the rows below first (already solved: they are ancestors), four columns at a time, then
  // the diagonal block from its last row up, each solved row scattered into the rows above it in the block.
  const int w = s.width, r = s.rows_end - s.rows_begin;
  double* ys = Y + 4 * static_cast<long>(s.first);
  const double* dinv = f.dinv + s.first;
  const double* diag = f.values + s.values;
  const double* B = diag + static_cast<long>(w) * (w - 1) / 2;
  const int* rows = f.rows + s.rows_begin;
  int t0 = 0;
  for (; t0 + 4 <= w; t0 += 4) backward_columns<4>(ys, dinv, B, w, t0, rows, r, Y);
  switch (w - t0) {
    case 3: backward_columns<3>(ys, dinv, B, w, t0, rows, r, Y); break;
    case 2: backward_columns<2>(ys, dinv, B, w, t0, rows, r, Y); break;
    case 1: backward_columns<1>(ys, dinv, B, w, t0, rows, r, Y); break;
    default: break;
  }
  for (int v = w - 1; v >= 1; --v) {
    const double* row = diag + static_cast<long>(v) * (v - 1) / 2;
    const D4 zv = load(ys + 4 * v);
    for (int t = 0; t < v; ++t) store(ys + 4 * t, fnmadd(set1(row[t]), zv, load(ys + 4 * t)));
  }
}

void solve(const SupernodalView& f, double* Y, bool parallel) {
  // Forward: the cores' subtrees side by side, then the top on one core, first folding in what the cores
  // left in their buffers (the negated sums of their updates of top rows: core 0's, then core 1's).
  // Backward: the top on one core, then the subtrees side by side.
#ifdef _OPENMP
  const int team = std::min(2, omp_get_max_threads());  // two shares of work: more threads would idle
#else
  const int team = 1;
#endif
#pragma omp parallel num_threads(team) if (parallel && team > 1)
  {
#ifdef _OPENMP
    const int threads = omp_get_num_threads(), me = omp_get_thread_num();
#else
    const int threads = 1, me = 0;
#endif
    for (int core = me; core < 2; core += threads)
      for (const auto& [a, b] : f.core_supernodes[core])
        for (int k = a; k < b; ++k) forward(f, f.supernodes[k], Y, f.buffer[core]);
#pragma omp barrier
#pragma omp single
    {
      for (int i : f.top_rows) {
        double* yi = Y + 4 * static_cast<long>(i);
        for (double* buffer : f.buffer) {
          double* b = buffer + 4 * static_cast<long>(i);
          store(yi, load(yi) + load(b));
          store(b, zero());
        }
      }
      for (int k : f.top_supernodes) forward(f, f.supernodes[k], Y, nullptr);
      for (auto k = f.top_supernodes.rbegin(); k != f.top_supernodes.rend(); ++k) backward(f, f.supernodes[*k], Y);
    }
    for (int core = me; core < 2; core += threads)
      for (auto range = f.core_supernodes[core].rbegin(); range != f.core_supernodes[core].rend(); ++range)
        for (int k = (*range)[1] - 1; k >= (*range)[0]; --k) backward(f, f.supernodes[k], Y);
  }
}

}  // namespace
