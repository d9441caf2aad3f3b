#include "zoo/rigid_fit.h"

#include <Eigen/SVD>

#include "zoo/error.h"

namespace zoo {

Eigen::Isometry3d fit_rigid_transform(const Points& A, const Points& B, const Eigen::VectorXd& w) {
  const Eigen::Index n = A.rows();
  if (n == 0 || B.rows() != n || (w.size() != 0 && w.size() != n))
    throw InvalidInput("rigid fit: point sets of sizes " + std::to_string(A.rows()) + " and " +
                       std::to_string(B.rows()) + " (weights " + std::to_string(w.size()) + ")");
  if (!A.allFinite() || !B.allFinite() || (w.size() && !w.allFinite()))
    throw InvalidInput("rigid fit: non-finite point or weight");
  double total = 0;
  Vec3 ca = Vec3::Zero(), cb = Vec3::Zero();
  for (Eigen::Index k = 0; k < n; ++k) {
    const double wk = w.size() ? w[k] : 1.0;
    if (wk < 0) throw InvalidInput("rigid fit: negative weight");
    total += wk;
    ca += wk * A.row(k).transpose();
    cb += wk * B.row(k).transpose();
  }
  if (!(total > 0)) throw InvalidInput("rigid fit: weights sum to zero");
  ca /= total;
  cb /= total;
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();  // Σ w (b − cb)(a − ca)ᵀ
  for (Eigen::Index k = 0; k < n; ++k) {
    const double wk = w.size() ? w[k] : 1.0;
    S.noalias() += wk * (B.row(k).transpose() - cb) * (A.row(k).transpose() - ca).transpose();
  }
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  if (S.cwiseAbs().maxCoeff() > 0) {
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(S, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d U = svd.matrixU();
    Eigen::Matrix3d V = svd.matrixV();
    const Eigen::Vector3d sv = svd.singularValues();
    // Degenerate directions (collinear or coincident points): choose them so that R is closest to I.
    const double eps = 1e-12 * sv[0];
    if (sv[1] <= eps) {
      // Only one direction is determined: rotate the source axis onto the target axis, minimally.
      const Vec3 a = V.col(0), b = U.col(0);
      R = Eigen::Quaterniond::FromTwoVectors(a, b).toRotationMatrix();
    } else {
      if ((U * V.transpose()).determinant() < 0) U.col(2) *= -1.0;
      R = U * V.transpose();
    }
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = cb - R * ca;
  return T;
}

}  // namespace zoo
