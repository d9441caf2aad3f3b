// The ARAP solver's hot kernels: the rotation fit (four vertices per SIMD lane set), the local step and the
// global step's right-hand side. Included by arap_solver.cpp inside a namespace that defines `simd` (the
// SIMD variant) — twice where the build dispatches at run time (simd4.h). Not a header: no includes here.

namespace {

using simd::D4;
using simd::M4;

struct Quat4 {
  D4 w, x, y, z;
};

/// The rotation matrix of unit quaternions, column-major (r[3 c + r]), as Eigen's toRotationMatrix.
void rotation_matrix(const Quat4& q, D4 (&r)[9]) {
  const D4 two = simd::set1(2.0), one = simd::set1(1.0);
  const D4 tx = two * q.x, ty = two * q.y, tz = two * q.z;
  const D4 twx = tx * q.w, twy = ty * q.w, twz = tz * q.w;
  const D4 txx = tx * q.x, txy = ty * q.x, txz = tz * q.x;
  const D4 tyy = ty * q.y, tyz = tz * q.y, tzz = tz * q.z;
  r[0] = one - (tyy + tzz), r[1] = txy + twz, r[2] = txz - twy;
  r[3] = txy - twz, r[4] = one - (txx + tzz), r[5] = tyz + twx;
  r[6] = txz + twy, r[7] = tyz - twx, r[8] = one - (txx + tyy);
}

/// Fits four rotations: M (column-major lanes), q the warm starts and results; R their matrices.
void fit_rotations4(const Eigen::Matrix3d* M, Eigen::Quaterniond* q, Eigen::Matrix3d* R) {
  using namespace simd;
  D4 m[9];
  for (int k = 0; k < 9; ++k) m[k] = set(M[0].data()[k], M[1].data()[k], M[2].data()[k], M[3].data()[k]);
  Quat4 Q{set(q[0].w(), q[1].w(), q[2].w(), q[3].w()), set(q[0].x(), q[1].x(), q[2].x(), q[3].x()),
          set(q[0].y(), q[1].y(), q[2].y(), q[3].y()), set(q[0].z(), q[1].z(), q[2].z(), q[3].z())};
  D4 scale = zero();
  for (const D4& v : m) scale = scale + simd::abs(v);
  // No information (zero or non-finite M): keep the warm start.
  M4 active = (scale > set1(1e-300)) & (scale < set1(std::numeric_limits<double>::infinity()));
  const D4 tol = set1(1e-10) * scale, tiny = set1(1e-12) * scale, half = set1(0.5), one = set1(1.0);
  D4 r[9];
  for (int it = 0; it < 24 && bits(active); ++it) {
    rotation_matrix(Q, r);
    D4 B[9];  // B = M Rᵀ: B(i, j) = Σ_k M(i, k) R(j, k)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) B[3 * j + i] = fmadd(m[6 + i], r[6 + j], fmadd(m[3 + i], r[3 + j], m[i] * r[j]));
    const D4 gx = B[5] - B[7], gy = B[6] - B[2], gz = B[1] - B[3];  // axial(B − Bᵀ)
    const D4 tr = B[0] + B[4] + B[8];
    const D4 gg = fmadd(gz, gz, fmadd(gy, gy, gx * gx));
    // Stationary: the Newton step would be about |g| / tr < 1e-10 rad, below what the caller can see (R is
    // current). Late in a solve most vertices stop here, after one gradient.
    const M4 positive = tr > zero();
    active = andnot(active, positive & (gg <= set1(1e-20) * tr * tr));
    if (!bits(active)) break;
    // H ω = g by the adjugate of H = tr I − sym(B) (no square root, one division); Newton only where H is
    // positive definite with every Cholesky pivot above tol (pivots a, m2 / a, det / m2).
    const D4 a = tr - B[0], d = tr - B[4], f = tr - B[8];
    const D4 b = set1(-0.5) * (B[3] + B[1]), c = set1(-0.5) * (B[6] + B[2]), e = set1(-0.5) * (B[7] + B[5]);
    const D4 m2 = a * d - b * b;
    const D4 A00 = d * f - e * e, A01 = c * e - b * f, A02 = b * e - c * d;
    const D4 det = a * A00 + b * A01 + c * A02;
    const M4 newton = positive & (a > tol) & (m2 > tol * a) & (det > tol * m2);
    const D4 A11 = a * f - c * c, A12 = b * c - a * e, A22 = m2;
    const D4 inv = one / det, ginv = one / (simd::abs(tr) + tiny);
    D4 wx = select(newton, (A00 * gx + A01 * gy + A02 * gz) * inv, gx * ginv);
    D4 wy = select(newton, (A01 * gx + A11 * gy + A12 * gz) * inv, gy * ginv);
    D4 wz = select(newton, (A02 * gx + A12 * gy + A22 * gz) * inv, gz * ginv);
    const D4 step = simd::sqrt(fmadd(wz, wz, fmadd(wy, wy, wx * wx)));
    const D4 clamp = select(step > one, one / step, one);  // trust region: at most one radian per step
    wx = wx * clamp, wy = wy * clamp, wz = wz * clamp;
    // The Cayley retraction (1, ω/2) normalised: exp(ω) to second order, all Newton needs, no sine.
    const D4 sw = one / simd::sqrt(fmadd(set1(0.25), fmadd(wz, wz, fmadd(wy, wy, wx * wx)), one));
    const D4 sx = half * sw * wx, sy = half * sw * wy, sz = half * sw * wz;
    Quat4 n{sw * Q.w - sx * Q.x - sy * Q.y - sz * Q.z, sw * Q.x + sx * Q.w + sy * Q.z - sz * Q.y,
            sw * Q.y + sy * Q.w + sz * Q.x - sx * Q.z, sw * Q.z + sz * Q.w + sx * Q.y - sy * Q.x};
    const D4 norm = simd::sqrt(n.w * n.w + n.x * n.x + n.y * n.y + n.z * n.z);
    Q.w = select(active, n.w / norm, Q.w), Q.x = select(active, n.x / norm, Q.x);
    Q.y = select(active, n.y / norm, Q.y), Q.z = select(active, n.z / norm, Q.z);
    // A Newton step of size s leaves an error of order s²: below 1e-5 the rotation is exact to ~1e-10, and
    // the next solve starts from it, so errors do not accumulate.
    active = andnot(active, step < select(newton, set1(1e-5), set1(1e-13)));
  }
  rotation_matrix(Q, r);
  alignas(32) double lanes[13][4];
  for (int k = 0; k < 9; ++k) store(lanes[k], r[k]);
  store(lanes[9], Q.w), store(lanes[10], Q.x), store(lanes[11], Q.y), store(lanes[12], Q.z);
  const int slow = bits(active);
  for (int l = 0; l < 4; ++l) {
    if (slow >> l & 1) {  // slow convergence (nearly degenerate M): the exact answer instead
      fit_rotation_svd(M[l], R[l]);
      q[l] = Eigen::Quaterniond(R[l]);
      continue;
    }
    for (int k = 0; k < 9; ++k) R[l].data()[k] = lanes[k][l];
    q[l] = Eigen::Quaterniond(lanes[9][l], lanes[10][l], lanes[11][l], lanes[12][l]);
  }
}

void fit_rotations_batch(int count, const Eigen::Matrix3d* M, Eigen::Quaterniond* q, Eigen::Matrix3d* R) {
  int i = 0;
  for (; i + 4 <= count; i += 4) fit_rotations4(M + i, q + i, R + i);
  if (i == count) return;
  Eigen::Matrix3d m[4] = {Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero(),
                          Eigen::Matrix3d::Zero()};  // padding lanes: no information
  Eigen::Quaterniond qs[4] = {Eigen::Quaterniond::Identity(), Eigen::Quaterniond::Identity(),
                              Eigen::Quaterniond::Identity(), Eigen::Quaterniond::Identity()};
  Eigen::Matrix3d rs[4];
  for (int l = 0; i + l < count; ++l) m[l] = M[i + l], qs[l] = q[i + l];
  fit_rotations4(m, qs, rs);
  for (int l = 0; i + l < count; ++l) q[i + l] = qs[l], R[i + l] = rs[l];
}

template <class Impl>
double local_step(Impl& m, const Points& P, std::vector<Eigen::Quaterniond>& Qs, std::vector<Eigen::Matrix3d>& Rot,
                  bool fit, bool active_only) {
  // Per vertex the covariance M_i = Σ w ẽ eᵀ over its cell's edges (deformed ẽ, rest e) and Σ w |ẽ|², then
  // the rotation fits four vertices at a time (unless !fit: the energy of the rotations as they are), and the
  // energy Σ w |ẽ − R e|² = Σ w|ẽ|² + Σ w|e|² − 2⟨R, M⟩.
  // With an active set (Impl::active_v) and `active_only`, only its vertices and triangles are visited and the
  // others' energy is m.inactive_energy; a full pass sets m.inactive_energy, and fits the inactive vertices
  // even when !fit (no free vertex reads their rotations, so that cannot change the global step).
  const bool spokes = m.opt.energy == ArapEnergy::Spokes;
  const bool subset = active_only && !m.active_v.empty();
  const bool split = !active_only && !m.active_v.empty();
  const int nf = subset ? static_cast<int>(m.active_f.size()) : static_cast<int>(m.F.rows());
  const int nv = subset ? static_cast<int>(m.active_v.size()) : m.n;
  const int* fl = subset ? m.active_f.data() : nullptr;
  const int* vl = subset ? m.active_v.data() : nullptr;
  double E = 0, E_inactive = 0;
#pragma omp parallel if (m.parallel)
  {
    if (!spokes) {  // spokes and rims: Σ c |ẽ|² per triangle (the energy), summed per vertex below
#pragma omp for schedule(static)
      for (int t = 0; t < nf; ++t) {
        const int f = fl ? fl[t] : t;
        double s = 0;
        for (int k = 0; k < 3; ++k)
          s += m.tri_c[f][k] * (P.row(m.F(f, (k + 1) % 3)) - P.row(m.F(f, (k + 2) % 3))).squaredNorm();
        m.tri_s[f] = s;
      }
    }
#pragma omp for schedule(static) reduction(+ : E, E_inactive)
    for (int i0 = 0; i0 < nv; i0 += 4) {
      const int count = std::min(4, nv - i0);
      int idx[4];
      for (int l = 0; l < count; ++l) idx[l] = vl ? vl[i0 + l] : i0 + l;
      Eigen::Matrix3d M[4];
      double s[4];
      for (int l = 0; l < count; ++l) {
        const int i = idx[l];
        M[l].setZero();
        s[l] = 0;
        if (spokes) {
          const Eigen::Vector3d pi = P.row(i).transpose();
          for (int p = m.adj_start[i]; p < m.adj_start[i + 1]; ++p) {
            const Eigen::Vector3d ed = pi - P.row(m.adj_j[p]).transpose();
            const Eigen::Vector3d we = m.adj_w[p] * ed;
            M[l].noalias() += we * m.adj_e[p].transpose();
            s[l] += we.dot(ed);
          }
        } else {
          const Eigen::Vector3d pi = P.row(i).transpose();
          for (int p = m.star_start[i] + 1; p < m.star_start[i + 1]; ++p)
            M[l].noalias() += (P.row(m.star_v[p]).transpose() - pi) * m.star_h[p].transpose();
          for (int p = m.vt_start[i]; p < m.vt_start[i + 1]; ++p) s[l] += m.tri_s[m.vt_tri[p]];
        }
      }
      bool fit_inactive = false;
      if (split && !fit)
        for (int l = 0; l < count; ++l) fit_inactive = fit_inactive || !m.is_active[idx[l]];
      if (vl) {  // gathered: fit into local lanes, then scatter
        Eigen::Quaterniond q[4];
        Eigen::Matrix3d R[4];
        for (int l = 0; l < count; ++l) q[l] = Qs[idx[l]], R[l] = Rot[idx[l]];
        if (fit) fit_rotations_batch(count, M, q, R);
        for (int l = 0; l < count; ++l) Qs[idx[l]] = q[l], Rot[idx[l]] = R[l];
      } else if (fit) {
        fit_rotations_batch(count, M, &Qs[i0], &Rot[i0]);
      } else if (fit_inactive) {  // the kept rotations for active vertices, fitted ones for the others
        Eigen::Quaterniond q[4];
        Eigen::Matrix3d R[4];
        for (int l = 0; l < count; ++l) q[l] = Qs[i0 + l], R[l] = Rot[i0 + l];
        fit_rotations_batch(count, M, q, R);
        for (int l = 0; l < count; ++l)
          if (!m.is_active[i0 + l]) Qs[i0 + l] = q[l], Rot[i0 + l] = R[l];
      }
      for (int l = 0; l < count; ++l) {
        const double e = s[l] + m.rest_sq[idx[l]] - 2.0 * (Rot[idx[l]].cwiseProduct(M[l])).sum();
        E += e;
        if (split && !m.is_active[idx[l]]) E_inactive += e;
      }
    }
  }
  if (split) m.inactive_energy = E_inactive;
  if (subset) E += m.inactive_energy;
  return std::max(E, 0.0);  // exact arithmetic gives E >= 0; clip rounding noise
}

template <class Impl>
void global_step(Impl& m, Points& P) {
  const int nfree = static_cast<int>(m.free_vertices.size());
  if (nfree == 0) return;
  // y = P (b_f − L_fc x_fix), permuted into elimination order (only free rows of b are needed); then
  // L D Lᵀ z = y for x, y, z at once.
  const std::vector<int>& perm = m.ldlt.permutation();
#pragma omp parallel for schedule(static) if (m.parallel)
  for (int r = 0; r < nfree; ++r) {
    const int i = m.free_vertices[r];
    Eigen::Vector3d acc = Eigen::Vector3d::Zero();
    for (int p = m.star_start[i]; p < m.star_start[i + 1]; ++p) acc.noalias() += m.R[m.star_v[p]] * m.star_d[p];
    for (int p = m.lfc_start[r]; p < m.lfc_start[r + 1]; ++p)
      acc -= m.lfc_val[p] * m.xfix.row(m.lfc_col[p]).transpose();
    if (!m.soft.empty()) acc += m.soft[i] * m.soft_q.row(i).transpose();
    m.y.row(perm[r]).template head<3>() = acc.transpose();
  }
  m.ldlt.solve(m.y.data(), m.parallel);
#pragma omp parallel for schedule(static) if (m.parallel)
  for (int r = 0; r < nfree; ++r) P.row(m.free_vertices[r]) = m.y.row(perm[r]).template head<3>();
}

}  // namespace
