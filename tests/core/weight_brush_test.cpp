#include "zoo/weight_brush.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "support/weight_rig.h"
#include "zoo/error.h"
#include "zoo/rig.h"
#include "zoo/skinning.h"

namespace zoo {
namespace {

using test::expect_valid_weights;
using test::WeightRig;

// The vertices whose rows differ between two weight sets.
std::vector<int> differing(const SkinWeights& a, const SkinWeights& b, int nb) {
  const Eigen::MatrixXd A = skin_weights_to_dense(a, nb), B = skin_weights_to_dense(b, nb);
  std::vector<int> out;
  for (int i = 0; i < A.rows(); ++i)
    if (A.row(i) != B.row(i)) out.push_back(i);
  return out;
}

TEST(WeightBrush, FindsExactlyTheVerticesInTheRadius) {
  WeightRig rig;
  const WeightBrush brush(rig.mesh, rig.skeleton);
  for (int k = 0; k < 40; ++k) {
    const Vec3 c(std::sin(k * 1.3) * 1.1, std::cos(k * 0.7) * 0.6, std::sin(k * 2.1) * 0.6);
    const double r = 0.02 + 0.05 * (k % 9);
    std::vector<double> d;
    const std::vector<int> got = brush.vertices_within(c, r, &d);
    std::vector<int> want;
    for (int i = 0; i < rig.mesh.vertex_count(); ++i)
      if ((rig.mesh.V.row(i).transpose() - c).norm() <= r) want.push_back(i);
    ASSERT_EQ(got, want) << "centre " << c.transpose() << " radius " << r;
    for (size_t j = 0; j < got.size(); ++j) EXPECT_NEAR(d[j], (rig.mesh.V.row(got[j]).transpose() - c).norm(), 1e-12);
  }
  EXPECT_TRUE(brush.vertices_within(Vec3(10, 10, 10), 0.5).empty());
  EXPECT_EQ(brush.vertices_within(Vec3::Zero(), 100).size(), static_cast<size_t>(rig.mesh.vertex_count()));
}

TEST(WeightBrush, EveryModeKeepsSumsLimitAndLocks) {
  WeightRig rig;
  const int nb = rig.skeleton.bone_count(), nv = rig.mesh.vertex_count();
  WeightBrush brush(rig.mesh, rig.skeleton);
  BrushSettings s;
  s.bone = rig.bone("head");
  s.radius = 0.35;
  s.locked.assign(static_cast<size_t>(nb), 0);
  s.locked[rig.bone("spine")] = 1;
  SkinWeights w = limit_influences(rig.weights, nb, 2);  // K = 2: painting a bone in must drop another
  for (BrushMode mode : {BrushMode::Add, BrushMode::Subtract, BrushMode::Replace, BrushMode::Smooth, BrushMode::Blur})
    for (BrushFalloff f : {BrushFalloff::Smooth, BrushFalloff::Linear, BrushFalloff::Constant}) {
      SCOPED_TRACE(std::string(brush_mode_name(mode)) + " " + brush_falloff_name(f));
      s.mode = mode;
      s.falloff = f;
      s.value = mode == BrushMode::Replace ? 0.3 : 0.8;
      const SkinWeights before = w;
      const Vec3 c(0.3, 0.5, 0.1);
      const std::vector<int> changed = brush.dab(w, c, s);
      expect_valid_weights(w, nv, nb, 2, &before, s.locked);
      EXPECT_EQ(changed, differing(before, w, nb));  // exactly the changed vertices
      for (int i : changed) EXPECT_LE((rig.mesh.V.row(i).transpose() - c).norm(), s.radius);
      if (mode == BrushMode::Add || mode == BrushMode::Replace) {
        EXPECT_FALSE(changed.empty());
      }
    }
  // A locked bone is not painted.
  s.mode = BrushMode::Add;
  s.bone = rig.bone("spine");
  const SkinWeights before = w;
  EXPECT_TRUE(brush.dab(w, Vec3(0, 0.5, 0), s).empty());
  EXPECT_TRUE(differing(before, w, nb).empty());
}

TEST(WeightBrush, ModesDoWhatTheySay) {
  WeightRig rig;
  const int nb = rig.skeleton.bone_count();
  WeightBrush brush(rig.mesh, rig.skeleton);
  BrushSettings s;
  s.bone = rig.bone("arm.L");
  s.radius = 0.3;
  s.falloff = BrushFalloff::Constant;
  s.strength = 1;
  const Vec3 c(0.6, 0.5, 0.0);  // top face, over the left arm
  // Replace at full strength sets the value exactly (other unlocked bones make room).
  SkinWeights w = rig.weights;
  s.mode = BrushMode::Replace;
  s.value = 0.3;
  const std::vector<int> region = brush.vertices_within(c, s.radius);
  ASSERT_GT(region.size(), 5u);
  brush.dab(w, c, s);
  for (int i : region) EXPECT_NEAR(WeightBrush::weight_of(w, i, s.bone), 0.3, 1e-12) << "vertex " << i;
  // Add raises, subtract lowers, by strength · value (clamped to [0, 1]).
  s.mode = BrushMode::Add;
  s.strength = 0.5;
  s.value = 0.4;
  brush.dab(w, c, s);
  for (int i : region) EXPECT_NEAR(WeightBrush::weight_of(w, i, s.bone), 0.5, 1e-12);
  s.mode = BrushMode::Subtract;
  s.value = 1;
  brush.dab(w, c, s);
  brush.dab(w, c, s);
  for (int i : region) EXPECT_NEAR(WeightBrush::weight_of(w, i, s.bone), 0.0, 1e-12);
  // Smooth falloff: full at the centre, nothing at the rim.
  s.mode = BrushMode::Add;
  s.falloff = BrushFalloff::Smooth;
  s.strength = 1;
  s.value = 1;
  SkinWeights v = rig.weights;
  const SkinWeights v0 = v;
  brush.dab(v, c, s);
  for (int i : region) {
    const double d = (rig.mesh.V.row(i).transpose() - c).norm() / s.radius;
    const double t = 1 - d, f = t * t * (3 - 2 * t);
    EXPECT_NEAR(WeightBrush::weight_of(v, i, s.bone), std::min(1.0, WeightBrush::weight_of(v0, i, s.bone) + f), 1e-12);
  }
  // Blur flattens the dab: the spread of the bone's weights inside it shrinks.
  auto spread = [&](const SkinWeights& x, const std::vector<int>& vs) {
    double lo = 1, hi = 0;
    for (int i : vs)
      lo = std::min(lo, WeightBrush::weight_of(x, i, s.bone)), hi = std::max(hi, WeightBrush::weight_of(x, i, s.bone));
    return hi - lo;
  };
  const Vec3 edge(0.45, 0.5, 0.0);  // where arm.L's weight falls off
  const std::vector<int> er = brush.vertices_within(edge, 0.25);
  SkinWeights b = rig.weights;
  s.mode = BrushMode::Blur;
  s.radius = 0.25;
  s.falloff = BrushFalloff::Constant;
  s.strength = 0.8;
  const double sp0 = spread(b, er);
  ASSERT_GT(sp0, 0.05);
  brush.dab(b, edge, s);
  EXPECT_LT(spread(b, er), 0.5 * sp0);
  (void)nb;
}

TEST(WeightBrush, XMirrorPaintsTheTwinAtMirroredVertices) {
  WeightRig rig;
  const int nb = rig.skeleton.bone_count(), nv = rig.mesh.vertex_count();
  EXPECT_THROW(
      {
        WeightBrush plain(rig.mesh, rig.skeleton);
        BrushSettings s;
        s.bone = 0;
        s.mirror = true;
        SkinWeights w = rig.weights;
        plain.dab(w, Vec3::Zero(), s);
      },
      InvalidInput);
  WeightBrush brush(rig.mesh, rig.skeleton, rig.plane);
  ASSERT_TRUE(brush.can_mirror());
  // Make the weights exactly symmetric first, then paint one side with mirror on: they stay symmetric.
  SkinWeights w = mirror_weights(rig.mesh, rig.skeleton, rig.weights, rig.plane, +1);
  BrushSettings s;
  s.mirror = true;
  s.radius = 0.3;
  const std::vector<int>& mv = brush.mirror_vertices();
  const std::vector<int>& twin = brush.twin_bones();
  for (const char* bone : {"arm.L", "spine"}) {
    SCOPED_TRACE(bone);
    s.bone = rig.bone(bone);
    for (BrushMode mode : {BrushMode::Add, BrushMode::Smooth, BrushMode::Subtract}) {
      s.mode = mode;
      const SkinWeights before = w;
      const std::vector<int> changed = brush.dab(w, Vec3(0.15, 0.5, 0.1), s);  // straddles the plane
      expect_valid_weights(w, nv, nb, 4);
      EXPECT_EQ(changed, differing(before, w, nb));
      const Eigen::MatrixXd D = skin_weights_to_dense(w, nb);
      for (int i = 0; i < nv; ++i)
        for (int b = 0; b < nb; ++b) ASSERT_NEAR(D(i, b), D(mv[i], twin[b]), 1e-12) << "vertex " << i << " bone " << b;
    }
  }
}

TEST(WeightBrush, ReskinningTheChangedVerticesMatchesAFullSkin) {
  WeightRig rig;
  const int nb = rig.skeleton.bone_count();
  const Points N = vertex_normals(rig.mesh.V, rig.mesh.F);
  std::vector<Eigen::Isometry3d> T(static_cast<size_t>(nb), Eigen::Isometry3d::Identity());
  for (int b = 0; b < nb; ++b) {
    T[b].linear() = Eigen::AngleAxisd(0.3 * (b + 1), Vec3(1, b, 0.5).normalized()).toRotationMatrix();
    T[b].translation() = Vec3(0.1 * b, 0, -0.05 * b);
  }
  for (SkinningMethod method : {SkinningMethod::Linear, SkinningMethod::DualQuaternion}) {
    SkinWeights w = limit_influences(rig.weights, nb, 2);
    Skinner skinner(rig.mesh.V, w, &N, method);
    Points P, PN;
    skinner.apply(T, P, &PN);
    std::vector<float> Pf(3 * static_cast<size_t>(rig.mesh.vertex_count())), Nf(Pf.size());
    skinner.apply(T, Pf.data(), Nf.data());
    WeightBrush brush(rig.mesh, rig.skeleton);
    BrushSettings s;
    s.bone = rig.bone("head");
    s.radius = 0.4;
    for (int k = 0; k < 3; ++k) {  // the third dab adds influences beyond the stored count: a reload
      const std::vector<int> changed = brush.dab(w, Vec3(0.2 * k, 0.5, 0), s);
      ASSERT_FALSE(changed.empty());
      skinner.update_weights(w, changed);
      skinner.apply(T, changed, P, &PN);
      skinner.apply(T, changed, Pf.data(), Nf.data());
      Skinner fresh(rig.mesh.V, w, &N, method);
      Points Q, QN;
      fresh.apply(T, Q, &QN);
      EXPECT_LT((P - Q).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LT((PN - QN).cwiseAbs().maxCoeff(), 1e-12);
      for (int i = 0; i < rig.mesh.vertex_count(); ++i)
        for (int a = 0; a < 3; ++a) ASSERT_NEAR(Pf[3 * static_cast<size_t>(i) + a], Q(i, a), 1e-5);
    }
  }
}

TEST(WeightBrush, BadInputIsRefused) {
  WeightRig rig;
  WeightBrush brush(rig.mesh, rig.skeleton);
  SkinWeights w = rig.weights;
  BrushSettings s;
  s.bone = rig.skeleton.bone_count();
  EXPECT_THROW(brush.dab(w, Vec3::Zero(), s), InvalidInput);
  s.bone = 0;
  s.radius = 0;
  EXPECT_THROW(brush.dab(w, Vec3::Zero(), s), InvalidInput);
  s.radius = 0.1;
  s.strength = 1.5;
  EXPECT_THROW(brush.dab(w, Vec3::Zero(), s), InvalidInput);
  s.strength = 0.5;
  EXPECT_THROW(brush.dab(w, Vec3(NAN, 0, 0), s), InvalidInput);
  SkinWeights other = rig.weights;
  other.weight.conservativeResize(3, Eigen::NoChange);
  other.bone.conservativeResize(3, Eigen::NoChange);
  EXPECT_THROW(brush.dab(other, Vec3::Zero(), s), InvalidInput);
  EXPECT_EQ(brush_mode_from_name("blur"), BrushMode::Blur);
  EXPECT_FALSE(brush_mode_from_name("paint").has_value());
  EXPECT_EQ(brush_falloff_from_name("linear"), BrushFalloff::Linear);
}

// The editor's live path: Rig::update_weights takes a dab's rows and re-skins only those vertices in the current
// pose; the result is what a full set_weights (a new skinner, the whole surface skinned) gives, and a wrong row
// is refused with the rig unchanged.
TEST(WeightBrush, RigUpdateWeightsReskinsTheDabLikeAFullReload) {
  test::WeightRig r;
  Rig rig = Rig::build(r.mesh, r.skeleton);
  const int tip = r.skeleton.find("arm.L");
  rig.set_handles({rig.pseudo_mesh().joint_vertex[static_cast<size_t>(r.skeleton.find("root"))],
                   rig.pseudo_mesh().joint_vertex[static_cast<size_t>(tip)]});
  Points targets = rig.handle_positions();
  targets.row(1) += Eigen::RowVector3d(0, 0.3, 0.1);
  rig.pose(targets, 50);
  SkinWeights w = rig.weights();
  WeightBrush brush(r.mesh, r.skeleton, r.plane);
  BrushSettings s;
  s.bone = r.bone("arm.L");
  s.radius = 0.4;
  s.strength = 1;
  s.mirror = true;
  const std::vector<int> changed = brush.dab(w, Vec3(0.3, 0.1, 0.5), s);
  ASSERT_FALSE(changed.empty());
  const Points before = rig.posed_surface();
  rig.update_weights(w, changed);
  EXPECT_EQ(rig.weights().weight, w.weight);
  const Points partial = rig.posed_surface(), partial_n = rig.posed_normals();
  EXPECT_GT((partial - before).rowwise().norm().maxCoeff(), 1e-4);  // the posed surface moved
  rig.set_weights(w);
  EXPECT_LT((rig.posed_surface() - partial).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((rig.posed_normals() - partial_n).cwiseAbs().maxCoeff(), 1e-12);
  // A row that does not sum to 1: refused, the rig as it was.
  SkinWeights bad = w;
  bad.weight(changed.front(), 0) *= 0.5;
  EXPECT_THROW(rig.update_weights(bad, {changed.front()}), InvalidInput);
  EXPECT_EQ(rig.weights().weight, w.weight);
  SkinWeights small = w;
  small.weight.conservativeResize(3, w.influences);
  small.bone.conservativeResize(3, w.influences);
  EXPECT_THROW(rig.update_weights(small, {0}), InvalidInput);
}

}  // namespace
}  // namespace zoo
