#include "zoo/skinning.h"

#include <gtest/gtest.h>

#include <cmath>

#include "zoo/bone_heat.h"
#include "zoo/error.h"
#include "zoo/primitives.h"
#include "zoo/skeleton.h"

namespace zoo {
namespace {

Skeleton chain(const std::vector<Vec3>& points) {
  std::vector<Joint> js;
  for (size_t k = 0; k < points.size(); ++k)
    js.push_back({"j" + std::to_string(k), points[k], static_cast<int>(k) - 1});
  return Skeleton(std::move(js));
}

struct Rig {
  Mesh mesh;
  Skeleton skeleton;
  SkinWeights weights;
  Points normals;
};

// Cylinder along Z (radius 0.5, length 6) with a 3-bone chain on its axis and bone-heat weights.
const Rig& cylinder_rig() {
  static const Rig rig = [] {
    Rig r;
    r.mesh = make_cylinder(0.5, 6.0, 60, 24);
    r.skeleton = chain({Vec3(0, 0, 0.25), Vec3(0, 0, 2), Vec3(0, 0, 4), Vec3(0, 0, 5.75)});
    r.weights = compute_bone_heat_weights(r.mesh, r.skeleton);
    r.normals = vertex_normals(r.mesh.V, r.mesh.F);
    return r;
  }();
  return rig;
}

Eigen::Isometry3d some_motion(double angle, const Vec3& axis, const Vec3& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  T.translation() = t;
  return T;
}

TEST(Skinning, IdentityGivesTheRestPose) {
  const Rig& r = cylinder_rig();
  const std::vector<Eigen::Isometry3d> id(3, Eigen::Isometry3d::Identity());
  for (SkinningMethod m : {SkinningMethod::Linear, SkinningMethod::DualQuaternion}) {
    SCOPED_TRACE(skinning_method_name(m));
    Skinner s(r.mesh.V, r.weights, &r.normals, m);
    EXPECT_EQ(s.vertex_count(), r.mesh.vertex_count());
    EXPECT_EQ(s.bone_count(), 3);
    EXPECT_LE(s.influences(), 4);
    Points P, N;
    s.apply(id, P, &N);
    EXPECT_LT((P - r.mesh.V).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((N - r.normals).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(Skinning, OneRigidMotionForEveryBoneMovesTheSurfaceRigidly) {
  const Rig& r = cylinder_rig();
  const Eigen::Isometry3d T = some_motion(1.234, Vec3(1, -2, 0.5), Vec3(0.3, -7.0, 2.5));
  const std::vector<Eigen::Isometry3d> same(3, T);
  for (SkinningMethod m : {SkinningMethod::Linear, SkinningMethod::DualQuaternion}) {
    SCOPED_TRACE(skinning_method_name(m));
    Skinner s(r.mesh.V, r.weights, &r.normals, m);
    Points P, N;
    s.apply(same, P, &N);
    double err = 0, nerr = 0;
    for (int i = 0; i < r.mesh.vertex_count(); ++i) {
      err = std::max(err, (P.row(i).transpose() - T * Vec3(r.mesh.V.row(i).transpose())).norm());
      nerr = std::max(nerr, (N.row(i).transpose() - T.linear() * r.normals.row(i).transpose()).norm());
    }
    EXPECT_LT(err, 1e-12);
    EXPECT_LT(nerr, 1e-12);
  }
}

TEST(Skinning, SingleInfluenceFollowsItsBoneExactly) {
  Points V(3, 3);
  V << 1, 0, 0, 0, 2, 0, 0, 0, 3;
  SkinWeights w;
  w.influences = 2;
  w.bone.resize(3, 2);
  w.weight.resize(3, 2);
  w.bone << 0, 0, 1, 0, 2, 0;
  w.weight << 1, 0, 1, 0, 1, 0;
  const std::vector<Eigen::Isometry3d> T = {some_motion(0.3, Vec3(0, 0, 1), Vec3(1, 2, 3)),
                                            some_motion(2.9, Vec3(1, 1, 0), Vec3(-1, 0, 0)),
                                            some_motion(-1.0, Vec3(0, 1, 1), Vec3(0, 0, 5))};
  for (SkinningMethod m : {SkinningMethod::Linear, SkinningMethod::DualQuaternion}) {
    Skinner s(V, w, nullptr, m);
    EXPECT_EQ(s.influences(), 1);  // trimmed: no vertex uses its second slot
    Points P;
    s.apply(T, P);
    for (int i = 0; i < 3; ++i)
      EXPECT_LT((P.row(i).transpose() - T[i] * Vec3(V.row(i).transpose())).norm(), 1e-14) << i;
  }
}

// Radius (distance from the Z axis) of the posed ring vertices relative to the rest radius 0.5.
void radius_ratios(const Points& P, int ring_vertices, double& lo, double& hi) {
  lo = 1e9, hi = 0;
  for (int i = 0; i < ring_vertices; ++i) {
    const double r = std::hypot(P(i, 0), P(i, 1)) / 0.5;
    lo = std::min(lo, r), hi = std::max(hi, r);
  }
}

TEST(Skinning, DualQuaternionsAvoidTheCandyWrapper) {
  // Twist the last bone 90° about the cylinder's axis. LBS averages the rotations near the joint at z = 4
  // and pinches the cross-section (|½ + ½ e^{iπ/2}| = 0.71 of the radius where the weights are ½ ½);
  // DQS blends rotations about one axis into a rotation about that axis: the radius is kept exactly.
  const Rig& r = cylinder_rig();
  std::vector<Eigen::Isometry3d> T(3, Eigen::Isometry3d::Identity());
  T[2] = some_motion(M_PI / 2, Vec3(0, 0, 1), Vec3::Zero());
  const int rings = 61 * 24;  // the cap centres are on the axis; leave them out
  Points P;
  double lo = 0, hi = 0;
  Skinner lbs(r.mesh.V, r.weights, nullptr, SkinningMethod::Linear);
  lbs.apply(T, P);
  radius_ratios(P, rings, lo, hi);
  EXPECT_LT(lo, 0.8) << "LBS should pinch the twisted joint";
  EXPECT_LE(hi, 1.0 + 1e-12);
  const double lbs_lo = lo;
  Skinner dqs(r.mesh.V, r.weights, nullptr, SkinningMethod::DualQuaternion);
  dqs.apply(T, P);
  radius_ratios(P, rings, lo, hi);
  EXPECT_GT(lo, 1.0 - 1e-9);
  EXPECT_LT(hi, 1.0 + 1e-9);
  // And the twist happened: the tip ring is rotated by 90°, the base ring not at all.
  EXPECT_NEAR(P(60 * 24, 0), 0.0, 1e-12);
  EXPECT_NEAR(P(60 * 24, 1), 0.5, 1e-12);
  EXPECT_NEAR(P(0, 0), 0.5, 1e-12);
  std::printf("  twisted joint: min radius LBS %.3f, DQS %.6f of rest\n", lbs_lo, lo);
}

TEST(Skinning, DualQuaternionBlendTakesTheShortPath) {
  // Bones rotated by +100° and −100° about Z are 160° apart through 180° (200° through 0°). Their
  // quaternions (cos 50°, 0, 0, ±sin 50°) lie on opposite hemispheres (dot < 0). With weights ½ ½ the
  // shortest blend is the 180° rotation: (1, 0, 0) goes to (−1, 0, 0); blending without the antipodality
  // fix would give the identity.
  Points V(1, 3);
  V << 1, 0, 0;
  SkinWeights w;
  w.influences = 2;
  w.bone.resize(1, 2);
  w.weight.resize(1, 2);
  w.bone << 0, 1;
  w.weight << 0.5, 0.5;
  const std::vector<Eigen::Isometry3d> T = {some_motion(100 * M_PI / 180, Vec3(0, 0, 1), Vec3::Zero()),
                                            some_motion(-100 * M_PI / 180, Vec3(0, 0, 1), Vec3::Zero())};
  Skinner s(V, w, nullptr, SkinningMethod::DualQuaternion);
  Points P;
  s.apply(T, P);
  EXPECT_LT((P.row(0) - Eigen::RowVector3d(-1, 0, 0)).norm(), 1e-12) << P;
}

TEST(Skinning, FloatPathMatchesDouble) {
  const Rig& r = cylinder_rig();
  std::vector<Eigen::Isometry3d> T = {some_motion(0.2, Vec3(1, 0, 0), Vec3(0, 0, 0.1)),
                                      some_motion(0.5, Vec3(0, 1, 0.2), Vec3(0.1, 0, 0)),
                                      some_motion(-0.7, Vec3(0.3, 0, 1), Vec3(0, 0.2, 0))};
  for (SkinningMethod m : {SkinningMethod::Linear, SkinningMethod::DualQuaternion}) {
    SCOPED_TRACE(skinning_method_name(m));
    Skinner s(r.mesh.V, r.weights, &r.normals, m);
    Points P, N;
    s.apply(T, P, &N);
    const int n = r.mesh.vertex_count();
    std::vector<float> pf(3 * static_cast<size_t>(n)), nf(3 * static_cast<size_t>(n));
    s.apply(T, pf.data(), nf.data());
    double perr = 0, nerr = 0, nlen = 0;
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) {
        perr = std::max(perr, std::abs(pf[3 * i + k] - P(i, k)));
        nerr = std::max(nerr, std::abs(nf[3 * i + k] - N(i, k)));
      }
    for (int i = 0; i < n; ++i) nlen = std::max(nlen, std::abs(N.row(i).norm() - 1.0));
    EXPECT_LT(perr, 1e-5);
    EXPECT_LT(nerr, 1e-5);
    EXPECT_LT(nlen, 1e-12);  // normals come out unit length
    EXPECT_TRUE(P.allFinite());
  }
}

TEST(Skinning, LbsNormalsAreTheInverseTransposeOfTheBlend) {
  // A vertex blending two bones ½ ½: the blended linear part is A = ½(R1 + R2); the
  // posed normal must be perpendicular to every posed tangent, i.e. ∝ A⁻ᵀ n.
  Points V(1, 3);
  V << 0.3, -0.2, 0.1;
  Points N(1, 3);
  N << 0, 0, 1;
  SkinWeights w;
  w.influences = 2;
  w.bone.resize(1, 2);
  w.weight.resize(1, 2);
  w.bone << 0, 1;
  w.weight << 0.5, 0.5;
  const std::vector<Eigen::Isometry3d> T = {some_motion(0.9, Vec3(1, 0, 0), Vec3::Zero()),
                                            some_motion(-0.4, Vec3(0, 1, 0), Vec3::Zero())};
  Skinner s(V, w, &N, SkinningMethod::Linear);
  Points P, Np;
  s.apply(T, P, &Np);
  const Eigen::Matrix3d A = 0.5 * (T[0].linear() + T[1].linear());
  const Vec3 expect = (A.inverse().transpose() * Vec3(0, 0, 1)).normalized();
  EXPECT_LT((Np.row(0).transpose() - expect).norm(), 1e-12);
  // Perpendicular to the blended images of the rest tangents.
  EXPECT_NEAR(Np.row(0).dot((A * Vec3(1, 0, 0)).transpose()), 0.0, 1e-12);
  EXPECT_NEAR(Np.row(0).dot((A * Vec3(0, 1, 0)).transpose()), 0.0, 1e-12);
}

TEST(Skinning, OutputBuffersAreReused) {
  const Rig& r = cylinder_rig();
  Skinner s(r.mesh.V, r.weights, &r.normals, SkinningMethod::DualQuaternion);
  std::vector<Eigen::Isometry3d> T(3, Eigen::Isometry3d::Identity());
  Points P(r.mesh.vertex_count(), 3), N(r.mesh.vertex_count(), 3);
  const double* pp = P.data();
  const double* np = N.data();
  for (int k = 0; k < 3; ++k) {
    T[1] = some_motion(0.1 * k, Vec3(1, 0, 0), Vec3::Zero());
    s.apply(T, P, &N);
    s.set_method(k % 2 ? SkinningMethod::Linear : SkinningMethod::DualQuaternion);
  }
  EXPECT_EQ(P.data(), pp);
  EXPECT_EQ(N.data(), np);
}

TEST(Skinning, RejectsBadInput) {
  const Rig& r = cylinder_rig();
  Skinner s(r.mesh.V, r.weights, nullptr);
  Points P, N;
  EXPECT_THROW(s.apply(std::vector<Eigen::Isometry3d>(2, Eigen::Isometry3d::Identity()), P), InvalidInput);
  EXPECT_THROW(s.apply(std::vector<Eigen::Isometry3d>(3, Eigen::Isometry3d::Identity()), P, &N), InvalidInput);
  std::vector<Eigen::Isometry3d> nan(3, Eigen::Isometry3d::Identity());
  nan[1].translation().x() = std::nan("");
  EXPECT_THROW(s.apply(nan, P), InvalidInput);
  Points fewer = r.mesh.V.topRows(10);
  EXPECT_THROW(Skinner(fewer, r.weights), InvalidInput);
  SkinWeights bad = r.weights;
  bad.weight(5, 0) = 2.0;
  EXPECT_THROW(Skinner(r.mesh.V, bad), InvalidInput);
  Points broken = r.mesh.V;
  broken(7, 2) = std::nan("");
  EXPECT_THROW(Skinner(broken, r.weights), InvalidInput);
}

}  // namespace
}  // namespace zoo
