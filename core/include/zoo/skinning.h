#pragma once
// Skinning: the posed surface from per-bone rigid transforms and skin weights.
//
//   Linear blend skinning (LBS):  p'_i = (Σ_k w_ik T_b(ik)) p_i. Fast; collapses at twisted joints
//     ("candy wrapper") because a blend of rotations is not a rotation.
//   Dual-quaternion skinning (DQS), Kavan, Collins, Žára & O'Sullivan, "Skinning with Dual Quaternions"
//     (I3D 2007): blend the unit dual quaternions of the bone transforms, normalise, apply. Keeps volume at
//     twisted joints. q and −q are the same rotation, so before blending every bone's quaternion is put on
//     the hemisphere of the vertex's most influential bone (flipped where its dot product with that one is
//     negative): the shortest-path blend ("antipodality" fix).
//
// Normals: LBS transforms them by the cofactor matrix of the blended 3x3 part (the inverse transpose up to
// scale, exact for any blend); DQS rotates them by the blended rotation. Both are renormalised; a normal
// that degenerates to zero length keeps its rest direction rotated by the vertex's first bone.
//
// Usage: build a Skinner once per rig (it copies the rest data into its own compact layout), then call
// apply() every frame. apply() allocates nothing once the outputs have the right size, runs OpenMP-parallel
// over vertices and is written so the compiler can vectorise the per-influence blend. A Skinner is not
// thread-safe: apply() uses per-bone scratch inside the object; use one Skinner per thread.
#include <Eigen/Geometry>
#include <utility>
#include <vector>

#include "zoo/mesh.h"
#include "zoo/skin_weights.h"

namespace zoo {

enum class SkinningMethod {
  Linear,          ///< linear blend skinning
  DualQuaternion,  ///< dual-quaternion skinning with the antipodality fix
};

/// "lbs" / "dqs".
const char* skinning_method_name(SkinningMethod m);

class Skinner {
 public:
  Skinner() = default;
  /// @param[in] rest_positions  #V by 3 rest positions (finite)
  /// @param[in] weights         #V by K skin weights (checked with validate_skin_weights against the number
  ///                            of bones they use)
  /// @param[in] rest_normals    optional #V by 3 rest unit normals; without them apply() produces no normals
  /// @param[in] method          LBS or DQS (changeable later with set_method)
  /// Throws InvalidInput if sizes differ, a value is not finite or the weights are invalid.
  Skinner(const Points& rest_positions, const SkinWeights& weights, const Points* rest_normals = nullptr,
          SkinningMethod method = SkinningMethod::Linear);

  /// Poses the surface.
  /// @param[in]  bone_transforms  one rigid transform per bone, rest → posed (at least bone_count() of them;
  ///                              bone numbering as in skeleton.h)
  /// @param[out] out_positions    #V by 3 posed positions (resized if its size is wrong; no allocation when
  ///                              it is already #V by 3)
  /// @param[out] out_normals      optional #V by 3 posed unit normals (needs rest normals)
  /// Throws InvalidInput if fewer transforms than bones are given or normals are asked for without rest
  /// normals.
  void apply(const std::vector<Eigen::Isometry3d>& bone_transforms, Points& out_positions,
             Points* out_normals = nullptr);

  /// The same in single precision for the viewport: writes straight into float buffers (e.g. mapped VBOs).
  /// @param[in]  bone_transforms  as for apply
  /// @param[out] out_positions    3·#V floats, x y z per vertex
  /// @param[out] out_normals      optional 3·#V floats (needs rest normals); may be null
  void apply(const std::vector<Eigen::Isometry3d>& bone_transforms, float* out_positions, float* out_normals);

  /// Takes the new weights of `vertices` only (after a weight-brush dab: O(#vertices)). The other vertices'
  /// weights must be unchanged. Reloads everything (O(#V)) when a vertex now needs more influences than
  /// influences() or a bone beyond bone_count(). Throws InvalidInput for an invalid row or vertex index.
  void update_weights(const SkinWeights& weights, const std::vector<int>& vertices);

  /// Poses only `vertices` into outputs that already hold all #V vertices (the others are left as they are).
  void apply(const std::vector<Eigen::Isometry3d>& bone_transforms, const std::vector<int>& vertices,
             Points& out_positions, Points* out_normals = nullptr);
  /// The same into float buffers of 3·#V floats.
  void apply(const std::vector<Eigen::Isometry3d>& bone_transforms, const std::vector<int>& vertices,
             float* out_positions, float* out_normals);

  SkinningMethod method() const { return method_; }
  void set_method(SkinningMethod m) { method_ = m; }
  int vertex_count() const { return n_; }
  /// 1 + the largest bone index the weights use: the number of transforms apply() needs.
  int bone_count() const { return bones_; }
  /// Influences actually stored per vertex (K of the weights, trimmed to the largest count in use).
  int influences() const { return k_; }
  bool has_normals() const { return !rest_n_.empty(); }

 private:
  void prepare(const std::vector<Eigen::Isometry3d>& T);
  void load_weights(const SkinWeights& weights);
  void add_sign_pairs(int vertex);
  void apply_float(const std::vector<Eigen::Isometry3d>& T, int n, const int* idx, float* out_positions,
                   float* out_normals);

  int n_ = 0, k_ = 0, bones_ = 0;
  SkinningMethod method_ = SkinningMethod::Linear;
  std::vector<double> rest_p_, rest_n_;   // 3·#V
  std::vector<float> rest_pf_, rest_nf_;  // 3·#V
  std::vector<int> bone_;                 // K·#V
  std::vector<double> weight_;            // K·#V
  std::vector<float> weightf_;            // K·#V
  // Per-bone scratch filled by prepare(): 3x4 matrices as 3 rows of 4 (R(r, 0..2), t(r)) for LBS, or dual
  // quaternions as 2 x 4 (real w x y z, dual w x y z) for DQS.
  template <typename S>
  using Vec4s = std::vector<Eigen::Array<S, 4, 1>, Eigen::aligned_allocator<Eigen::Array<S, 4, 1>>>;
  Vec4s<double> mat_, dq_;
  Vec4s<float> matf_, dqf_;
  std::vector<double> sign_;  // DQS: bones by bones, sign of the dot product of two bones' quaternions
  std::vector<float> signf_;
  std::vector<std::pair<int, int>> sign_pairs_;  // the entries of sign_ that apply() reads and refreshes
  std::vector<char> sign_used_;                  // bones by bones: the pair is in sign_pairs_
};

}  // namespace zoo
