#include "animation_loop_settle.h"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <deque>
#include <limits>

#include "zoo/error.h"

namespace zoo::detail {

namespace {

/// A pose state as one vector: ARAP's rotation matrices (9 per pseudo vertex), then the pseudo mesh scaled by
/// 1 / `size` (so that both parts are dimensionless and weigh alike in the least squares).
class StateVector {
 public:
  StateVector(Eigen::Index vertices, double size) : n_(vertices), size_(size) {}

  Eigen::VectorXd pack(const Rig::PoseState& s) const {
    Eigen::VectorXd v(12 * n_);
    for (Eigen::Index i = 0; i < n_ && static_cast<size_t>(i) < s.rotations.size(); ++i)
      v.segment<9>(9 * i) = Eigen::Map<const Eigen::Matrix<double, 9, 1>>(s.rotations[static_cast<size_t>(i)].data());
    if (s.rotations.empty()) v.head(9 * n_).setZero();
    for (Eigen::Index i = 0; i < n_; ++i) v.segment<3>(9 * n_ + 3 * i) = s.pseudo.row(i).transpose() / size_;
    return v;
  }

  /// The state of a vector: the rotations projected onto SO(3) (the nearest rotation, by SVD), their
  /// quaternions the next rotation fits start from.
  Rig::PoseState unpack(const Eigen::VectorXd& v, bool with_rotations) const {
    Rig::PoseState s;
    s.pseudo.resize(n_, 3);
    for (Eigen::Index i = 0; i < n_; ++i) s.pseudo.row(i) = v.segment<3>(9 * n_ + 3 * i).transpose() * size_;
    if (!with_rotations) return s;
    s.rotations.resize(static_cast<size_t>(n_));
    s.quaternions.resize(static_cast<size_t>(n_));
    for (Eigen::Index i = 0; i < n_; ++i) {
      const Eigen::Matrix3d M = Eigen::Map<const Eigen::Matrix3d>(v.segment<9>(9 * i).data());
      Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::Matrix3d U = svd.matrixU();
      if ((U * svd.matrixV().transpose()).determinant() < 0) U.col(2) *= -1.0;
      const Eigen::Matrix3d R = U * svd.matrixV().transpose();
      s.rotations[static_cast<size_t>(i)] = R;
      s.quaternions[static_cast<size_t>(i)] = Eigen::Quaterniond(R).normalized();
    }
    return s;
  }

 private:
  Eigen::Index n_;
  double size_;
};

}  // namespace

LoopSettleResult settle_loop(Rig& rig, int first_frame, int last_frame, const LoopSettleOptions& options,
                             const std::function<void(int frame, int pass)>& pose_frame,
                             const ProgressCallback& progress) {
  LoopSettleResult result;
  const Points& rest = rig.pseudo_mesh().mesh.V;
  const double size = std::max((rest.colwise().maxCoeff() - rest.colwise().minCoeff()).norm(), 1e-300);
  const StateVector sv(rest.rows(), size);
  const size_t depth = static_cast<size_t>(std::max(options.history, 0));

  Rig::PoseState start = rig.pose_state();
  std::deque<Eigen::VectorXd> xs, gs;  // the accelerated passes' starts and results (pass 0, from rest, is not one)
  double previous_change = std::numeric_limits<double>::infinity();
  const int passes = std::max(options.max_passes, 1);
  for (int pass = 0; pass < passes; ++pass) {
    report_progress(progress, 0.0, "settling the loop (pass " + std::to_string(pass + 1) + ")");
    for (int f = first_frame; f <= last_frame; ++f) {
      pose_frame(f, pass);
      ++result.solves;
    }
    if (!rig.posed_pseudo().allFinite())
      throw InvalidInput("bake: the looping clip's pose is not finite (the pose did not converge)");
    rig.translate_pose(-options.shift);  // frame first_frame continues from last_frame as frame last_frame + 1 would
    Rig::PoseState end = rig.pose_state();
    const double change = (end.pseudo - start.pseudo).cwiseAbs().maxCoeff();
    result.passes = pass + 1;
    result.last_change = change;
    if (pass > 0 && change <= options.tolerance) break;  // the rig is in `end`: an actual pass's result
    if (pass + 1 == passes || depth == 0 || pass == 0) {
      start = std::move(end);
      previous_change = change;
      continue;
    }
    // Anderson acceleration: the next start is the combination of the last results whose changes cancel
    // best in the least-squares sense. A change that grew restarts the history from this plain pass.
    if (change > previous_change) {
      xs.clear();
      gs.clear();
    }
    previous_change = change;
    xs.push_back(sv.pack(start));
    gs.push_back(sv.pack(end));
    while (xs.size() > depth + 1) {
      xs.pop_front();
      gs.pop_front();
    }
    start = std::move(end);
    if (xs.size() < 2) continue;
    const Eigen::Index m = static_cast<Eigen::Index>(xs.size() - 1);
    Eigen::MatrixXd dF(xs.back().size(), m), dG(xs.back().size(), m);
    for (Eigen::Index i = 0; i < m; ++i) {
      const size_t a = static_cast<size_t>(i), b = a + 1;
      dF.col(i) = (gs[b] - xs[b]) - (gs[a] - xs[a]);
      dG.col(i) = gs[b] - gs[a];
    }
    const Eigen::VectorXd gamma = dF.colPivHouseholderQr().solve(Eigen::VectorXd(gs.back() - xs.back()));
    if (!gamma.allFinite()) continue;
    Rig::PoseState mixed = sv.unpack(gs.back() - dG * gamma, !start.rotations.empty());
    if (!mixed.pseudo.allFinite()) continue;
    rig.set_pose_state(mixed);
    start = std::move(mixed);
  }
  return result;
}

}  // namespace zoo::detail
