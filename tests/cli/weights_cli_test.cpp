// zooworld-cli weights PROJECT with the weight tools (--limit, --clean, --smooth, --mirror, --recompute,
// --normalize, --lock) end to end on a left/right symmetric box rig the test makes itself.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/test_support.h"
#include "zoo/mesh_io.h"
#include "zoo/primitives.h"
#include "zoo/skin_weights.h"

namespace zoo {
namespace {

using test::run_cli;
using test::TempDir;
using test::write_file;

std::string q(const std::string& s) { return "'" + s + "'"; }

struct WeightsCli : ::testing::Test {
  TempDir dir;
  std::string mesh, skel, project;
  // Tapered front to back, so that x = 0 is its only symmetry plane containing the up axis (Y).
  Mesh box = [] {
    Mesh m = make_box(Vec3(2, 1, 1), 8);
    for (int i = 0; i < m.vertex_count(); ++i) m.V(i, 0) *= 1 + 0.3 * m.V(i, 2);
    return m;
  }();
  void SetUp() override {
    mesh = dir.file("box.off");
    skel = dir.file("box.txt");
    project = dir.file("box.zoo");
    write_mesh(mesh, box);
    write_file(skel,
               "0 root 0 -0.4 0\n"
               "1 spine 0 0.1 0 root\n"
               "2 head 0 0.42 0 spine\n"
               "3 arm.L 0.9 0.1 0.05 spine\n"
               "4 arm.R -0.9 0.1 0.05 spine\n");
    const auto r = run_cli("rig " + q(mesh) + " --skeleton " + q(skel) + " -o " + q(project));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  Eigen::MatrixXd exported(const std::string& name) {
    const auto r = run_cli("weights " + q(project) + " --export " + q(dir.file(name)));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return skin_weights_to_dense(read_attachment(dir.file(name), box.vertex_count(), 4, 8), 4);
  }
};

TEST_F(WeightsCli, ToolsEditAndSaveTheProject) {
  auto r = run_cli("weights " + q(project) + " --limit 2 --clean 0.05 --smooth arm.L --mirror left");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("mirror weights:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("limit total to 2"), std::string::npos) << r.out;
  const Eigen::MatrixXd after = exported("after.out");
  for (int i = 0; i < after.rows(); ++i) {
    EXPECT_NEAR(after.row(i).sum(), 1.0, 1e-9);
    EXPECT_LE((after.row(i).array() > 0).count(), 2) << "vertex " << i;
  }
  // Symmetric after the mirror (the box is): arm.L (bone 2) at x equals arm.R (bone 3) at -x.
  int checked = 0;
  for (int i = 0; i < box.vertex_count(); ++i)
    for (int j = 0; j < box.vertex_count(); ++j)
      if (std::abs(box.V(i, 0) + box.V(j, 0)) < 1e-9 && std::abs(box.V(i, 1) - box.V(j, 1)) < 1e-9 &&
          std::abs(box.V(i, 2) - box.V(j, 2)) < 1e-9 && box.V(i, 0) > 0.35) {
        EXPECT_NEAR(after(i, 2), after(j, 3), 1e-9) << "vertex " << i;
        ++checked;
      }
  EXPECT_GT(checked, 20);
  // A locked bone keeps its weights; the edited weights are the project's now (not recomputed).
  r = run_cli("weights " + q(project) + " --smooth head --recompute arm.L,arm.R --normalize --lock spine");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("recomputed"), std::string::npos) << r.err;
  const Eigen::MatrixXd locked = exported("locked.out");
  for (int i = 0; i < locked.rows(); ++i) {
    EXPECT_NEAR(locked.row(i).sum(), 1.0, 1e-9);
    EXPECT_NEAR(locked(i, 0), after(i, 0), 1e-12) << "locked spine changed at vertex " << i;  // bone 0 = spine
  }
  EXPECT_GT((locked - after).cwiseAbs().maxCoeff(), 1e-3);
}

TEST_F(WeightsCli, RigNamesTheLooseParts) {
  // The box plus a floating ball above the left arm: rig says how the ball was weighted.
  Mesh ball = make_sphere(0.1, 8, 10);
  ball.V.rowwise() += Vec3(0.8, 0.75, 0).transpose();
  Mesh m;
  m.V.resize(box.V.rows() + ball.V.rows(), 3);
  m.V << box.V, ball.V;
  m.F.resize(box.F.rows() + ball.F.rows(), 3);
  m.F << box.F, (ball.F.array() + box.vertex_count()).matrix();
  write_mesh(dir.file("loose.off"), m);
  const auto r = run_cli("rig " + q(dir.file("loose.off")) + " --skeleton " + q(skel) + " -o " + q(dir.file("l.zoo")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("1 of 2 islands weighted from their nearest bones by distance"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'arm.L'"), std::string::npos) << r.err;
}

TEST_F(WeightsCli, BadToolOptions) {
  auto r = run_cli("weights " + q(project) + " --smooth tail");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("'tail' is not a bone"), std::string::npos) << r.err;
  r = run_cli("weights " + q(project) + " --smooth root");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("root"), std::string::npos) << r.err;
  r = run_cli("weights " + q(project) + " --mirror up");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("left or right"), std::string::npos) << r.err;
  r = run_cli("weights " + q(project) + " --lock spine");
  EXPECT_EQ(r.exit_code, 1);
  r = run_cli("weights " + q(project) + " --limit 9");
  EXPECT_EQ(r.exit_code, 1);
  r = run_cli("weights " + q(project) + " --limit 2 --export " + q(dir.file("x.out")));
  EXPECT_EQ(r.exit_code, 1);
  r = run_cli("weights " + q(project) + " --smooth arm.L --lock arm.L");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("locked"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace zoo
