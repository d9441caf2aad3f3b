#include "zoo/skinning.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "enum_names.h"
#include "simd4.h"
#include "zoo/error.h"

namespace zoo {

namespace {

// Parallelising tiny meshes costs more than it saves.
constexpr int kParallelThreshold = 4096;

template <typename S>
using A4 = Eigen::Array<S, 4, 1>;

}  // namespace

namespace skinning_kernels_base {
#include "skinning_kernels.inc"
}  // namespace skinning_kernels_base
#if ZOO_SIMD_DISPATCH
ZOO_AVX2_BEGIN
namespace skinning_kernels_avx2 {
#include "skinning_kernels.inc"
}  // namespace skinning_kernels_avx2
ZOO_AVX2_END
#endif

const char* skinning_method_name(SkinningMethod m) { return detail::enum_name(detail::kSkinningMethodNames, m); }

Skinner::Skinner(const Points& rest_positions, const SkinWeights& weights, const Points* rest_normals,
                 SkinningMethod method)
    : method_(method) {
  n_ = static_cast<int>(rest_positions.rows());
  if (weights.vertex_count() != n_)
    throw InvalidInput("skinner: weights are for " + std::to_string(weights.vertex_count()) +
                       " vertices, the mesh has " + std::to_string(n_));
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
    throw InvalidInput("skinner: weights are for " + std::to_string(weights.vertex_count()) +
                       " vertices, the mesh has " + std::to_string(n_));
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
  ZOO_SIMD_CALL(
      skinning_kernels_base, skinning_kernels_avx2,
      run_kernel<double>(method_, k_, static_cast<int>(vertices.size()), vertices.data(), rest_p_.data(),
                         out_normals ? rest_n_.data() : nullptr, bone_.data(), weight_.data(), mat_.data(), dq_.data(),
                         sign_.data(), bones_, out_positions.data(), out_normals ? out_normals->data() : nullptr));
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

void Skinner::apply(const std::vector<Eigen::Isometry3d>& bone_transforms, Points& out_positions, Points* out_normals) {
  if (out_normals && rest_n_.empty()) throw InvalidInput("skinner: normals asked for, but no rest normals were given");
  prepare(bone_transforms);
  if (out_positions.rows() != n_) out_positions.resize(n_, 3);
  if (out_normals && out_normals->rows() != n_) out_normals->resize(n_, 3);
  if (n_ == 0) return;
  ZOO_SIMD_CALL(skinning_kernels_base, skinning_kernels_avx2,
                run_kernel<double>(method_, k_, n_, nullptr, rest_p_.data(), out_normals ? rest_n_.data() : nullptr,
                                   bone_.data(), weight_.data(), mat_.data(), dq_.data(), sign_.data(), bones_,
                                   out_positions.data(), out_normals ? out_normals->data() : nullptr));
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
  ZOO_SIMD_CALL(
      skinning_kernels_base, skinning_kernels_avx2,
      run_kernel<float>(method_, k_, n, idx, rest_pf_.data(), out_normals ? rest_nf_.data() : nullptr, bone_.data(),
                        weightf_.data(), matf_.data(), dqf_.data(), signf_.data(), bones_, out_positions, out_normals));
}

}  // namespace zoo
