#pragma once
// Sparse per-vertex skin weights (at most K bones per vertex) and Pinocchio's attachment.out file.
//
// Bones are numbered as in skeleton.h: one bone per non-root joint, in joint order, identified by its
// child joint. A vertex's influences are stored in descending weight order; unused slots are padded with
// bone 0 and weight 0, so a skinning loop may run over all K slots without a branch.
//
// attachment.out (Pinocchio, the original prototype): one text line per mesh vertex, in vertex order; each
// line holds one weight per bone, in bone order, separated by whitespace. Example for 3 bones:
//
//     1 0 0
//     0.25 0.75 0
//
// Reading keeps the K largest weights of each line and renormalises them to sum to 1 (the file's weights
// are dense and rounded, so its rows rarely sum to exactly 1).
#include <Eigen/Core>
#include <string>

namespace zoo {

/// Largest number of influences per vertex the core supports.
constexpr int kMaxInfluences = 8;

struct SkinWeights {
  /// K: the number of columns of `bone` and `weight`, 1..kMaxInfluences.
  int influences = 0;
  /// #V by K bone indices (skeleton.h numbering); padding slots hold 0.
  Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> bone;
  /// #V by K weights in [0, 1], sorted descending per row, each row summing to 1; padding slots hold 0.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> weight;

  int vertex_count() const { return static_cast<int>(weight.rows()); }
};

/// Sparse weights from a dense matrix: per row keep the (at most) K largest entries that are >= min_weight
/// (the row's largest entry is always kept, even when it is below min_weight), sort them descending and
/// renormalise them to sum to 1.
/// @param[in] W           #V by #bones dense weights; finite and >= 0
/// @param[in] influences  K, 1..kMaxInfluences
/// @param[in] min_weight  entries below this are dropped (>= 0)
/// @return #V by K SkinWeights
/// Throws InvalidInput naming the vertex (and bone) for a NaN/infinite/negative entry or a row with no
/// positive entry, or for K out of range.
SkinWeights skin_weights_from_dense(const Eigen::MatrixXd& W, int influences, double min_weight = 0.0);

/// Dense weights.
/// @param[in] weights     #V by K sparse weights
/// @param[in] bone_count  number of bones (columns of the result); every bone index must be < bone_count
/// @return #V by bone_count dense weights (zeros where a vertex has no influence)
/// Throws InvalidInput for a bone index out of range.
Eigen::MatrixXd skin_weights_to_dense(const SkinWeights& weights, int bone_count);

/// Checks every invariant of SkinWeights and throws InvalidInput naming `what` and the first vertex at
/// fault: K out of 1..kMaxInfluences, matrix sizes other than #V by K, a bone index outside [0, bone_count),
/// a non-finite, negative or > 1 weight, a row not sorted descending, a row whose sum differs from 1 by more
/// than 1e-6, a bone used twice in one row (among the non-zero slots), a padding slot with a bone other than 0.
/// @param[in] weights       the weights to check
/// @param[in] vertex_count  #V the weights must have
/// @param[in] bone_count    number of bones of the skeleton
void validate_skin_weights(const SkinWeights& weights, int vertex_count, int bone_count,
                           const std::string& what = "skin weights");

/// Reads Pinocchio's attachment.out.
/// @param[in] path          file to read
/// @param[in] vertex_count  #V: the file must have exactly this many (non-empty) lines; blank lines after
///                          the last one are ignored
/// @param[in] bone_count    weights every line must have; <= 0 takes the count of the first line
/// @param[in] influences    K of the result, 1..kMaxInfluences
/// @param[in] min_weight    weights below this are dropped before renormalising (the largest is kept)
/// @return #V by K SkinWeights
/// Throws IoError if the file cannot be read; ParseError "PATH:LINE: ..." for a line with the wrong number
/// of columns, a token that is not a number, a NaN/infinite or negative weight, a line whose weights are all
/// 0, or a line count other than vertex_count; InvalidInput for K out of range.
SkinWeights read_attachment(const std::string& path, int vertex_count, int bone_count, int influences = 4,
                            double min_weight = 0.0);

/// Writes Pinocchio's attachment.out: one line per vertex, bone_count weights in bone order (shortest
/// round-trip decimal form, so reading back gives the same doubles). Atomic (zoo/atomic_file.h): a failed
/// write leaves any previous file untouched.
/// @param[in] path        file to write
/// @param[in] weights     #V by K weights (validated first with validate_skin_weights)
/// @param[in] bone_count  number of columns written
/// Throws IoError if the file cannot be written, InvalidInput if the weights are invalid.
void write_attachment(const std::string& path, const SkinWeights& weights, int bone_count);

}  // namespace zoo
