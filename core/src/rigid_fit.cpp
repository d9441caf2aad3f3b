#include "zoo/rigid_fit.h"

#include <Eigen/SVD>
#include <cmath>

#include "zoo/error.h"

namespace zoo {

namespace {
/// Both fits' input check: equal, non-empty point sets, finite, with one weight per point or none. Returns n.
Eigen::Index check_point_sets(const Points& A, const Points& B, const Eigen::VectorXd& w) {
  const Eigen::Index n = A.rows();
  if (n == 0 || B.rows() != n || (w.size() != 0 && w.size() != n))
    throw InvalidInput("rigid fit: point sets of sizes " + std::to_string(A.rows()) + " and " +
                       std::to_string(B.rows()) + " (weights " + std::to_string(w.size()) + ")");
  if (!A.allFinite() || !B.allFinite() || (w.size() && !w.allFinite()))
    throw InvalidInput("rigid fit: non-finite point or weight");
  return n;
}
}  // namespace

Eigen::Isometry3d fit_rigid_transform(const Points& A, const Points& B, const Eigen::VectorXd& w) {
  const Eigen::Index n = check_point_sets(A, B, w);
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

Eigen::Isometry3d fit_rigid_transform_through(const Points& A, const Points& B, const Vec3& a0, const Vec3& a1,
                                              const Vec3& b0, const Vec3& b1, double tail_share,
                                              const Eigen::VectorXd& w) {
  if (!a0.allFinite() || !a1.allFinite() || !b0.allFinite() || !b1.allFinite())
    throw InvalidInput("rigid fit: a non-finite joint");
  if (!(tail_share >= 0 && tail_share <= 1))
    throw InvalidInput("rigid fit: tail share " + std::to_string(tail_share) + " is not in [0, 1]");
  const double la = (a1 - a0).stableNorm(), lb = (b1 - b0).stableNorm();  // (no overflow for 1e300 joints)
  if (lb <= 1e-9 * la || !(la > 0)) {  // no direction: the plain fit, its point at tail_share put on the posed one
    Eigen::Isometry3d T = fit_rigid_transform(A, B, w);
    T.pretranslate(b0 + tail_share * (b1 - b0) - T * Vec3(a0 + tail_share * (a1 - a0)));
    return T;
  }
  const Eigen::Index n = check_point_sets(A, B, w);
  const Vec3 u = (a1 - a0) / la, v = (b1 - b0) / lb;
  const Eigen::Matrix3d Q = Eigen::Quaterniond::FromTwoVectors(u, v).normalized().toRotationMatrix();  // swing
  // Twist about v: the angle that best turns the points' components across the axis (rest, swung) onto the
  // posed ones: maximise Σ w (R_θ x)·y, i.e. θ = atan2(Σ w v·(x × y), Σ w x·y).
  double c = 0, s = 0;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double wk = w.size() ? w[k] : 1.0;
    if (wk < 0) throw InvalidInput("rigid fit: negative weight");
    Vec3 x = Q * (A.row(k).transpose() - a0), y = B.row(k).transpose() - b0;
    x -= v * x.dot(v);
    y -= v * y.dot(v);
    c += wk * x.dot(y);
    s += wk * v.dot(x.cross(y));
  }
  const double theta = (c != 0 || s != 0) ? std::atan2(s, c) : 0.0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(theta, v).toRotationMatrix() * Q;
  T.translation() = b0 + tail_share * (lb - la) * v - T.linear() * a0;
  return T;
}

}  // namespace zoo
