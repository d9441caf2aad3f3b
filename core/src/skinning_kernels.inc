// The skinning kernels (skinning.cpp): included there inside a namespace — twice where the build dispatches
// at run time (simd4.h: baseline and AVX2 + FMA). No includes.

namespace {

// LBS: blend the bones' 3x4 matrices (3 rows of 4 per bone: R(r, 0..2), t(r)) with K influences per vertex:
// three 4-wide multiply-adds per influence.
template <typename S, int K>
void lbs_kernel(int n, const int* __restrict idx, const S* __restrict P, const S* __restrict N, const int* __restrict B,
                const S* __restrict W, const A4<S>* __restrict M, S* __restrict outP, S* __restrict outN) {
#pragma omp parallel for schedule(static) if (n > kParallelThreshold)
  for (int t = 0; t < n; ++t) {
    const int i = idx ? idx[t] : t;  // idx: a vertex subset (re-skinning after a brush dab)
    const int* b = B + static_cast<size_t>(K) * i;
    const S* w = W + static_cast<size_t>(K) * i;
    const A4<S>* T = M + 3 * b[0];
    A4<S> r0 = w[0] * T[0], r1 = w[0] * T[1], r2 = w[0] * T[2];
    for (int k = 1; k < K; ++k) {
      const A4<S>* Tk = M + 3 * b[k];
      const S wk = w[k];
      r0 += wk * Tk[0];
      r1 += wk * Tk[1];
      r2 += wk * Tk[2];
    }
    const S x = P[3 * i], y = P[3 * i + 1], z = P[3 * i + 2];
    outP[3 * i + 0] = r0[0] * x + r0[1] * y + r0[2] * z + r0[3];
    outP[3 * i + 1] = r1[0] * x + r1[1] * y + r1[2] * z + r1[3];
    outP[3 * i + 2] = r2[0] * x + r2[1] * y + r2[2] * z + r2[3];
    if (outN) {
      // n' = cof(A) n, cof(A)_ij the cofactor of A_ij of the blended 3x3 part A: cof(A) = det(A) A⁻ᵀ, the
      // normal transform up to scale, without an inverse (and defined even where det(A) = 0).
      const S a = r0[0], bb = r0[1], c = r0[2], d = r1[0], e = r1[1], f = r1[2], g = r2[0], h = r2[1], k = r2[2];
      const S c00 = e * k - f * h, c01 = f * g - d * k, c02 = d * h - e * g;
      const S c10 = c * h - bb * k, c11 = a * k - c * g, c12 = bb * g - a * h;
      const S c20 = bb * f - c * e, c21 = c * d - a * f, c22 = a * e - bb * d;
      const S nx = N[3 * i], ny = N[3 * i + 1], nz = N[3 * i + 2];
      S ox = c00 * nx + c01 * ny + c02 * nz;
      S oy = c10 * nx + c11 * ny + c12 * nz;
      S oz = c20 * nx + c21 * ny + c22 * nz;
      const S len2 = ox * ox + oy * oy + oz * oz;
      if (len2 > S(1e-30)) {
        const S inv = S(1) / std::sqrt(len2);
        ox *= inv, oy *= inv, oz *= inv;
      } else {  // degenerate blend: rest normal rotated by the first bone
        ox = T[0][0] * nx + T[0][1] * ny + T[0][2] * nz;
        oy = T[1][0] * nx + T[1][1] * ny + T[1][2] * nz;
        oz = T[2][0] * nx + T[2][1] * ny + T[2][2] * nz;
      }
      outN[3 * i + 0] = ox;
      outN[3 * i + 1] = oy;
      outN[3 * i + 2] = oz;
    }
  }
}

// DQS: blend unit dual quaternions Q (8 per bone: real w x y z, dual w x y z), antipodality w.r.t. the
// vertex's first (largest-weight) bone.
// `sign`: bones by bones table of ±1, the sign of the dot product of two bones' rotation quaternions
// (precomputed per pose: a lookup instead of a 4-wide dot product and horizontal sum per influence).
template <typename S, int K>
void dqs_kernel(int n, const int* __restrict idx, const S* __restrict P, const S* __restrict N, const int* __restrict B,
                const S* __restrict W, const A4<S>* __restrict Q, const S* __restrict sign, int bones,
                S* __restrict outP, S* __restrict outN) {
#pragma omp parallel for schedule(static) if (n > kParallelThreshold)
  for (int t = 0; t < n; ++t) {
    const int i = idx ? idx[t] : t;  // idx: a vertex subset (re-skinning after a brush dab)
    const int* b = B + static_cast<size_t>(K) * i;
    const S* w = W + static_cast<size_t>(K) * i;
    const A4<S>* q0 = Q + 2 * b[0];
    const S* sign0 = sign + static_cast<size_t>(bones) * b[0];
    A4<S> qr = w[0] * q0[0], qd = w[0] * q0[1];
    for (int k = 1; k < K; ++k) {
      const A4<S>* qk = Q + 2 * b[k];
      const S wk = w[k] * sign0[b[k]];
      qr += wk * qk[0];
      qd += wk * qk[1];
    }
    // |real part| >= w0 > 0 after the hemisphere fix, so this never divides by zero.
    const S inv = S(1) / std::sqrt((qr * qr).sum());
    const S rw = qr[0] * inv, rx = qr[1] * inv, ry = qr[2] * inv, rz = qr[3] * inv;
    const S ew = qd[0] * inv, ex = qd[1] * inv, ey = qd[2] * inv, ez = qd[3] * inv;
    // Translation t = 2 (rw e − ew r + r × e) (vector parts).
    const S tx = S(2) * (rw * ex - ew * rx + ry * ez - rz * ey);
    const S ty = S(2) * (rw * ey - ew * ry + rz * ex - rx * ez);
    const S tz = S(2) * (rw * ez - ew * rz + rx * ey - ry * ex);
    // Rotation v' = v + 2 r × (r × v + rw v).
    auto rotate = [&](S vx, S vy, S vz, S& ox, S& oy, S& oz) {
      const S cx = ry * vz - rz * vy + rw * vx;
      const S cy = rz * vx - rx * vz + rw * vy;
      const S cz = rx * vy - ry * vx + rw * vz;
      ox = vx + S(2) * (ry * cz - rz * cy);
      oy = vy + S(2) * (rz * cx - rx * cz);
      oz = vz + S(2) * (rx * cy - ry * cx);
    };
    S px, py, pz;
    rotate(P[3 * i], P[3 * i + 1], P[3 * i + 2], px, py, pz);
    outP[3 * i + 0] = px + tx;
    outP[3 * i + 1] = py + ty;
    outP[3 * i + 2] = pz + tz;
    if (outN) rotate(N[3 * i], N[3 * i + 1], N[3 * i + 2], outN[3 * i], outN[3 * i + 1], outN[3 * i + 2]);
  }
}

template <typename S>
void run_kernel(SkinningMethod method, int K, int n, const int* idx, const S* P, const S* N, const int* B, const S* W,
                const A4<S>* M, const A4<S>* Q, const S* sign, int bones, S* outP, S* outN) {
#define ZOO_SKIN_CASE(k)                                                \
  case k:                                                               \
    if (method == SkinningMethod::Linear)                               \
      lbs_kernel<S, k>(n, idx, P, N, B, W, M, outP, outN);              \
    else                                                                \
      dqs_kernel<S, k>(n, idx, P, N, B, W, Q, sign, bones, outP, outN); \
    return;
  switch (K) {
    ZOO_SKIN_CASE(1)
    ZOO_SKIN_CASE(2)
    ZOO_SKIN_CASE(3)
    ZOO_SKIN_CASE(4)
    ZOO_SKIN_CASE(5)
    ZOO_SKIN_CASE(6)
    ZOO_SKIN_CASE(7)
    ZOO_SKIN_CASE(8)
    default: return;
  }
#undef ZOO_SKIN_CASE
}

}  // namespace
