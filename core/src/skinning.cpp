#include "zoo/skinning.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "enum_names.h"
#include "zoo/error.h"

namespace zoo {

namespace {

// Parallelising tiny meshes costs more than it saves.
constexpr int kParallelThreshold = 4096;

template <typename S>
using A4 = Eigen::Array<S, 4, 1>;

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
#define ZOO_SKIN_CASE(k)                                                  \
  case k:                                                                 \
    if (method == SkinningMethod::Linear)                                 \
      lbs_kernel<S, k>(n, idx, P, N, B, W, M, outP, outN);                \
    else                                                                  \
      dqs_kernel<S, k>(n, idx, P, N, B, W, Q, sign, bones, outP, outN);   \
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
    default:
      return;
  }
#undef ZOO_SKIN_CASE
}

}  // namespace

const char* skinning_method_name(SkinningMethod m) { return detail::enum_name(detail::kSkinningMethodNames, m); }

Skinner::Skinner(const Points& rest_positions, const SkinWeights& weights, const Points* rest_normals,
                 SkinningMethod method)
    : method_(method) {
  n_ = static_cast<int>(rest_positions.rows());
  if (weights.vertex_count() != n_)
    throw InvalidInput("skinner: weights are for " + std::to_string(weights.vertex_count()) + " vertices, the mesh has " +
                       std::to_string(n_));
  if (rest_normals && rest_normals->rows() != n_)
    throw InvalidInput("skinner: " + std::to_string(rest_normals->rows()) + " rest normals for " + std::to_string(n_) +
                       " vertices");
  for (int i = 0; i < n_; ++i) {
    if (!rest_positions.row(i).allFinite())
      throw InvalidInput("skinner: rest position of vertex " + std::to_string(i) + " is not finite");
    if (rest_normals && !rest_normals->row(i).allFinite())
      throw InvalidInput("skinner: rest normal of vertex " + std::to_string(i) + " is not finite");
  }
  rest_p_.assign(rest_positions.data(), rest_positions.data() + 3 * static_cast<size_t>(n_));
  rest_pf_.assign(rest_p_.begin(), rest_p_.end());
  if (rest_normals) {
    rest_n_.assign(rest_normals->data(), rest_normals->data() + 3 * static_cast<size_t>(n_));
    rest_nf_.assign(rest_n_.begin(), rest_n_.end());
  }
  load_weights(weights);
}

void Skinner::load_weights(const SkinWeights& weights) {
  int max_bone = 0, max_count = 1;
  for (int i = 0; i < n_; ++i) {
    int count = 0;
    for (int s = 0; s < weights.weight.cols(); ++s)
      if (weights.weight(i, s) > 0) {
        ++count;
        max_bone = std::max(max_bone, weights.bone(i, s));
      }
    max_count = std::max(max_count, count);
  }
  bones_ = max_bone + 1;
  validate_skin_weights(weights, n_, bones_, "skinner: weights");
  k_ = max_count;
  bone_.resize(static_cast<size_t>(k_) * n_);
  weight_.resize(static_cast<size_t>(k_) * n_);
  weightf_.resize(static_cast<size_t>(k_) * n_);
  for (int i = 0; i < n_; ++i)
    for (int s = 0; s < k_; ++s) {
      const size_t o = static_cast<size_t>(k_) * i + s;
      bone_[o] = weights.bone(i, s);
      weight_[o] = weights.weight(i, s);
      weightf_[o] = static_cast<float>(weight_[o]);
    }
  mat_.resize(3 * static_cast<size_t>(bones_));
  dq_.resize(2 * static_cast<size_t>(bones_));
  matf_.resize(mat_.size());
  dqf_.resize(dq_.size());
  // The (first bone, other bone) pairs some vertex blends: the only entries of the sign table DQS reads.
  sign_.assign(static_cast<size_t>(bones_) * bones_, 1.0);
  signf_.assign(sign_.size(), 1.0f);
  sign_used_.assign(sign_.size(), 0);
  sign_pairs_.clear();
  for (int i = 0; i < n_; ++i) add_sign_pairs(i);
}

void Skinner::add_sign_pairs(int i) {
  for (int s = 1; s < k_; ++s) {
    const size_t o = static_cast<size_t>(k_) * i;
    const int a = bone_[o], b = bone_[o + s];
    if (!sign_used_[static_cast<size_t>(a) * bones_ + b]) {
      sign_used_[static_cast<size_t>(a) * bones_ + b] = 1;
      sign_pairs_.emplace_back(a, b);
    }
  }
}

void Skinner::update_weights(const SkinWeights& weights, const std::vector<int>& vertices) {
  if (weights.vertex_count() != n_ || weights.weight.cols() != weights.bone.cols())
    throw InvalidInput("skinner: weights are for " + std::to_string(weights.vertex_count()) + " vertices, the mesh has " +
                       std::to_string(n_));
  for (int i : vertices) {
    if (i < 0 || i >= n_) throw InvalidInput("skinner: vertex " + std::to_string(i) + " out of range");
    for (int s = 0; s < weights.weight.cols(); ++s)
      if (weights.weight(i, s) > 0 && (s >= k_ || weights.bone(i, s) >= bones_ || weights.bone(i, s) < 0))
        return load_weights(weights);  // a new influence slot or bone: reload (validates everything)
  }
  for (int i : vertices) {
    double sum = 0;
    for (int s = 0; s < k_; ++s) {
      const size_t o = static_cast<size_t>(k_) * i + s;
      const bool used = s < weights.weight.cols() && weights.weight(i, s) > 0;
      const double w = used ? weights.weight(i, s) : 0.0;
      if (!std::isfinite(w) || w < 0 || w > 1)
        throw InvalidInput("skinner: weight of vertex " + std::to_string(i) + " out of [0, 1]");
      sum += w;
      bone_[o] = used ? weights.bone(i, s) : 0;
      weight_[o] = w;
      weightf_[o] = static_cast<float>(w);
    }
    if (std::abs(sum - 1) > 1e-6)
      throw InvalidInput("skinner: weights of vertex " + std::to_string(i) + " sum to " + std::to_string(sum));
    add_sign_pairs(i);
  }
}

void Skinner::apply(const std::vector<Eigen::Isometry3d>& bone_transforms, const std::vector<int>& vertices,
                    Points& out_positions, Points* out_normals) {
  if (out_normals && rest_n_.empty()) throw InvalidInput("skinner: normals asked for, but no rest normals were given");
  if (out_positions.rows() != n_ || (out_normals && out_normals->rows() != n_))
    throw InvalidInput("skinner: a vertex subset is posed into #V-sized outputs");
  for (int i : vertices)
    if (i < 0 || i >= n_) throw InvalidInput("skinner: vertex " + std::to_string(i) + " out of range");
  prepare(bone_transforms);
  if (vertices.empty()) return;
  run_kernel<double>(method_, k_, static_cast<int>(vertices.size()), vertices.data(), rest_p_.data(),
                     out_normals ? rest_n_.data() : nullptr, bone_.data(), weight_.data(), mat_.data(), dq_.data(),
                     sign_.data(), bones_, out_positions.data(), out_normals ? out_normals->data() : nullptr);
}

void Skinner::apply(const std::vector<Eigen::Isometry3d>& bone_transforms, const std::vector<int>& vertices,
                    float* out_positions, float* out_normals) {
  for (int i : vertices)
    if (i < 0 || i >= n_) throw InvalidInput("skinner: vertex " + std::to_string(i) + " out of range");
  apply_float(bone_transforms, static_cast<int>(vertices.size()), vertices.data(), out_positions, out_normals);
}

void Skinner::prepare(const std::vector<Eigen::Isometry3d>& T) {
  if (static_cast<int>(T.size()) < bones_)
    throw InvalidInput("skinner: " + std::to_string(T.size()) + " bone transforms given, the weights use " +
                       std::to_string(bones_) + " bones");
  for (int b = 0; b < bones_; ++b) {
    const Eigen::Matrix3d R = T[b].linear();
    const Eigen::Vector3d t = T[b].translation();
    if (!R.allFinite() || !t.allFinite())
      throw InvalidInput("skinner: transform of bone " + std::to_string(b) + " is not finite");
    if (method_ == SkinningMethod::Linear) {
      for (int r = 0; r < 3; ++r) mat_[3 * static_cast<size_t>(b) + r] << R(r, 0), R(r, 1), R(r, 2), t[r];
    } else {
      Eigen::Quaterniond q(R);
      q.normalize();
      // Dual part: ½ (0, t) q.
      const Eigen::Vector3d v = q.vec();
      const Eigen::Vector3d e = 0.5 * (q.w() * t + t.cross(v));
      dq_[2 * static_cast<size_t>(b)] << q.w(), v.x(), v.y(), v.z();
      dq_[2 * static_cast<size_t>(b) + 1] << -0.5 * t.dot(v), e.x(), e.y(), e.z();
    }
  }
  if (method_ == SkinningMethod::DualQuaternion)
    for (const auto& [a, b] : sign_pairs_)
      sign_[static_cast<size_t>(a) * bones_ + b] =
          (dq_[2 * static_cast<size_t>(a)] * dq_[2 * static_cast<size_t>(b)]).sum() < 0 ? -1.0 : 1.0;
}

void Skinner::apply(const std::vector<Eigen::Isometry3d>& bone_transforms, Points& out_positions,
                    Points* out_normals) {
  if (out_normals && rest_n_.empty()) throw InvalidInput("skinner: normals asked for, but no rest normals were given");
  prepare(bone_transforms);
  if (out_positions.rows() != n_) out_positions.resize(n_, 3);
  if (out_normals && out_normals->rows() != n_) out_normals->resize(n_, 3);
  if (n_ == 0) return;
  run_kernel<double>(method_, k_, n_, nullptr, rest_p_.data(), out_normals ? rest_n_.data() : nullptr, bone_.data(),
                     weight_.data(), mat_.data(), dq_.data(), sign_.data(), bones_, out_positions.data(),
                     out_normals ? out_normals->data() : nullptr);
}

void Skinner::apply(const std::vector<Eigen::Isometry3d>& bone_transforms, float* out_positions, float* out_normals) {
  apply_float(bone_transforms, n_, nullptr, out_positions, out_normals);
}

void Skinner::apply_float(const std::vector<Eigen::Isometry3d>& bone_transforms, int n, const int* idx,
                          float* out_positions, float* out_normals) {
  if (out_normals && rest_n_.empty()) throw InvalidInput("skinner: normals asked for, but no rest normals were given");
  if (!out_positions) throw InvalidInput("skinner: no position buffer");
  prepare(bone_transforms);
  if (method_ == SkinningMethod::Linear)
    for (size_t k = 0; k < mat_.size(); ++k) matf_[k] = mat_[k].cast<float>();
  else {
    for (size_t k = 0; k < dq_.size(); ++k) dqf_[k] = dq_[k].cast<float>();
    for (const auto& [a, b] : sign_pairs_)
      signf_[static_cast<size_t>(a) * bones_ + b] = static_cast<float>(sign_[static_cast<size_t>(a) * bones_ + b]);
  }
  if (n == 0) return;
  run_kernel<float>(method_, k_, n, idx, rest_pf_.data(), out_normals ? rest_nf_.data() : nullptr, bone_.data(),
                    weightf_.data(), matf_.data(), dqf_.data(), signf_.data(), bones_, out_positions, out_normals);
}

}  // namespace zoo
