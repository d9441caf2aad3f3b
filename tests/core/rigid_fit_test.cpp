// Rigid fits (zoo/rigid_fit.h): the plain Kabsch fit and the fit through a bone's joints.
#include "zoo/rigid_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "zoo/error.h"

namespace zoo {
namespace {

Eigen::Isometry3d some_motion() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.rotate(Eigen::AngleAxisd(2.1, Vec3(0.3, -1, 0.5).normalized()));
  T.pretranslate(Vec3(-4.0, 0.7, 12.5));
  return T;
}

/// A bone from a0 = (1, 2, 3) to a1 = a0 + (0, 0, 2): two square rings of 4 points around its ends (like a
/// pseudo-mesh box) and the two joints.
struct Box {
  Vec3 a0{1, 2, 3}, a1{1, 2, 5};
  Points A;
  Box() : A(10, 3) {
    for (int k = 0; k < 4; ++k) {
      const double t = k * M_PI / 2;
      const Vec3 r(0.3 * std::cos(t), 0.3 * std::sin(t), 0);
      A.row(k) = (a0 + r).transpose();
      A.row(4 + k) = (a1 + r).transpose();
    }
    A.row(8) = a0.transpose();
    A.row(9) = a1.transpose();
  }
  Points moved(const Eigen::Isometry3d& T) const {
    Points B = A;
    for (Eigen::Index k = 0; k < B.rows(); ++k) B.row(k) = (T * Vec3(A.row(k).transpose())).transpose();
    return B;
  }
};

double distance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

TEST(RigidFit, ARigidMotionIsRecoveredByBothFits) {
  const Box box;
  const Eigen::Isometry3d T = some_motion();
  const Points B = box.moved(T);
  EXPECT_LT(distance(fit_rigid_transform(box.A, B), T), 1e-12);
  for (const double share : {0.0, 0.5, 1.0})
    EXPECT_LT(distance(fit_rigid_transform_through(box.A, B, box.a0, box.a1, T * box.a0, T * box.a1, share), T), 1e-12)
        << share;
  // The rest pose is the identity.
  EXPECT_LT(distance(fit_rigid_transform_through(box.A, box.A, box.a0, box.a1, box.a0, box.a1, 0.5),
                     Eigen::Isometry3d::Identity()),
            1e-15);
}

TEST(RigidFit, ThroughTheJointsOfADeformedBox) {
  // The rings dragged about (what ARAP does to a box at a bend) and the joints placed: the plain fit misses
  // the joints, the fit through them puts the bone's axis exactly on them.
  const Box box;
  const Eigen::Isometry3d T = some_motion();
  Points B = box.moved(T);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.08, 0.08);
  for (int k = 0; k < 8; ++k) B.row(k) += Eigen::RowVector3d(u(rng), u(rng), u(rng));
  const Vec3 b0 = T * box.a0, b1 = T * box.a1;
  const Eigen::Isometry3d K = fit_rigid_transform(box.A, B);
  EXPECT_GT((K * box.a0 - b0).norm(), 1e-3);  // the centroid's fit leaves the joints off
  for (const double share : {0.0, 0.5, 1.0}) {
    const Eigen::Isometry3d F = fit_rigid_transform_through(box.A, B, box.a0, box.a1, b0, b1, share);
    EXPECT_LT((F * box.a0 - b0).norm(), 1e-12) << share;
    EXPECT_LT((F * box.a1 - b1).norm(), 1e-12) << share;
    EXPECT_NEAR(F.linear().determinant(), 1.0, 1e-12);
    EXPECT_LT((F.linear().transpose() * F.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    // The twist is the best one about that axis: no turn of F about it fits the rings better.
    auto error = [&](const Eigen::Isometry3d& X) {
      double e = 0;
      for (Eigen::Index k = 0; k < 8; ++k)
        e += (X * Vec3(box.A.row(k).transpose()) - Vec3(B.row(k).transpose())).squaredNorm();
      return e;
    };
    const Vec3 axis = (b1 - b0).normalized();
    for (const double d : {-1e-3, 1e-3}) {
      Eigen::Isometry3d X = F;
      X.prerotate(Eigen::AngleAxisd(d, axis));
      X.pretranslate(b0 - X * box.a0);
      EXPECT_GT(error(X), error(F)) << d;
    }
  }
}

TEST(RigidFit, ALengthChangeIsLeftWhereTheShareSays) {
  // The posed joints 0.4 further apart than the rest ones (2.0): share 0 keeps a0 on b0, 1 keeps a1 on b1,
  // 0.5 leaves 0.2 at each end; the axis points from b0 to b1 in every case.
  const Box box;
  const Eigen::Isometry3d T = some_motion();
  const Points B = box.moved(T);
  const Vec3 b0 = T * box.a0, dir = T.linear() * Vec3::UnitZ(), b1 = b0 + 2.4 * dir;
  const Eigen::Isometry3d H = fit_rigid_transform_through(box.A, B, box.a0, box.a1, b0, b1, 0.0);
  EXPECT_LT((H * box.a0 - b0).norm(), 1e-12);
  EXPECT_LT((H * box.a1 - (b1 - 0.4 * dir)).norm(), 1e-12);
  const Eigen::Isometry3d E = fit_rigid_transform_through(box.A, B, box.a0, box.a1, b0, b1, 1.0);
  EXPECT_LT((E * box.a1 - b1).norm(), 1e-12);
  EXPECT_LT((E * box.a0 - (b0 + 0.4 * dir)).norm(), 1e-12);
  const Eigen::Isometry3d M = fit_rigid_transform_through(box.A, B, box.a0, box.a1, b0, b1, 0.5);
  EXPECT_LT((M * box.a0 - (b0 + 0.2 * dir)).norm(), 1e-12);
  EXPECT_LT((M * box.a1 - (b1 - 0.2 * dir)).norm(), 1e-12);
}

TEST(RigidFit, CoincidentJointsFallBackToThePlainFit) {
  // Posed joints on top of each other give no direction: the plain fit, moved so that the point at the share
  // lands on them; rest joints that coincide likewise.
  const Box box;
  const Eigen::Isometry3d T = some_motion();
  const Points B = box.moved(T);
  const Vec3 p(3, 3, 3);
  const Eigen::Isometry3d F = fit_rigid_transform_through(box.A, B, box.a0, box.a1, p, p, 0.5);
  EXPECT_LT((F.linear() - T.linear()).norm(), 1e-12);
  EXPECT_LT((F * Vec3(0.5 * (box.a0 + box.a1)) - p).norm(), 1e-12);
  const Eigen::Isometry3d G = fit_rigid_transform_through(box.A, B, box.a0, box.a0, T * box.a0, T * box.a1, 0.0);
  EXPECT_LT(distance(G, T), 1e-12);
  EXPECT_TRUE(F.matrix().allFinite() && G.matrix().allFinite());
}

TEST(RigidFit, HugeFiniteJointsGiveAFiniteTransform) {
  // A key at 1e300 (finite): the bone's length does not overflow on the way (its square would), so the fit is
  // finite and the export's range check, not a NaN, says what is wrong.
  const Box box;
  const Vec3 far(1e300, 0, 0);
  Points B = box.A;
  B.row(9) = far.transpose();
  const Eigen::Isometry3d F = fit_rigid_transform_through(box.A, B, box.a0, box.a1, box.a0, far, 0.0);
  ASSERT_TRUE(F.matrix().allFinite());
  EXPECT_LT((F.linear() * Vec3(0, 0, 1) - Vec3(1, 0, 0)).norm(), 1e-12);  // the axis turned onto +x
  EXPECT_LT((F * box.a0 - box.a0).norm(), 1e-9);                          // the held head stays
}

TEST(RigidFit, BadInputIsAClearError) {
  const Box box;
  const Vec3 nan(NAN, 0, 0);
  EXPECT_THROW(fit_rigid_transform_through(box.A, box.A, box.a0, box.a1, nan, box.a1, 0.5), InvalidInput);
  EXPECT_THROW(fit_rigid_transform_through(box.A, box.A, box.a0, box.a1, box.a0, box.a1, 1.5), InvalidInput);
  EXPECT_THROW(fit_rigid_transform_through(box.A, box.A, box.a0, box.a1, box.a0, box.a1, NAN), InvalidInput);
  EXPECT_THROW(fit_rigid_transform_through(box.A, box.A.topRows(3), box.a0, box.a1, box.a0, box.a1, 0.5), InvalidInput);
  Points bad = box.A;
  bad(2, 1) = INFINITY;
  EXPECT_THROW(fit_rigid_transform_through(box.A, bad, box.a0, box.a1, box.a0, box.a1, 0.5), InvalidInput);
  EXPECT_THROW(fit_rigid_transform_through(box.A, box.A, box.a0, box.a1, box.a0, box.a1, 0.5,
                                           -Eigen::VectorXd::Ones(box.A.rows())),
               InvalidInput);
  try {
    fit_rigid_transform_through(box.A, box.A, box.a0, box.a1, box.a0, box.a1, 2);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("tail share"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace zoo
