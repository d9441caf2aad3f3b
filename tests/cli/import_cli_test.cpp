// zooworld-cli import: a rigged asset becomes a project that poses at once; bad input exits 1 naming the file.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <map>
#include <string>

#include "support/test_support.h"
#include "zoo/mesh_io.h"
#include "zoo/project.h"

namespace {

const std::string kBearWalk = std::string(ZOO_SOURCE_DIR) + "/examples/zoo/bear_walk.zoo";

TEST(ImportCli, ExportedWalkImportsAndPoses) {
  zoo::test::TempDir dir;
  const std::string glb = dir.file("walk.glb"), zoo = dir.file("walk.zoo");
  ASSERT_EQ(zoo::test::run_cli("export " + kBearWalk + " -o " + glb).exit_code, 0);
  const auto r = zoo::test::run_cli("import " + glb + " -o " + zoo + " --stats");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("27 joints"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("animation of 24 frames at 24 fps"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir.file("walk.off")));
  const zoo::Project p = zoo::load_project(zoo);
  EXPECT_EQ(p.weights_source, zoo::WeightsSource::Imported);
  ASSERT_TRUE(p.animation.has_value());
  // Poses at once, with the imported weights (nothing recomputed).
  const auto pose = zoo::test::run_cli("pose " + zoo + " --frame 12 -o " + dir.file("f12.obj"));
  ASSERT_EQ(pose.exit_code, 0) << pose.err;
  EXPECT_EQ(pose.err.find("recomput"), std::string::npos) << pose.err;
  const zoo::Mesh rest = zoo::read_mesh(dir.file("walk.off")), posed = zoo::read_mesh(dir.file("f12.obj"));
  ASSERT_EQ(posed.V.rows(), rest.V.rows());
  // ... and shows the file's motion: frame 12 is the original project's frame 12 within 1e-5 of the diagonal
  // (vertices matched by their rest positions; the files hold float32).
  ASSERT_EQ(zoo::test::run_cli("pose " + kBearWalk + " --frame 12 -o " + dir.file("o12.obj")).exit_code, 0);
  const zoo::Mesh original = zoo::read_mesh(zoo::load_project(kBearWalk).mesh_path);
  const zoo::Mesh want = zoo::read_mesh(dir.file("o12.obj"));
  ASSERT_EQ(want.V.rows(), original.V.rows());
  std::map<std::array<float, 3>, Eigen::Index> at;
  for (Eigen::Index v = 0; v < original.V.rows(); ++v)
    at[{float(original.V(v, 0)), float(original.V(v, 1)), float(original.V(v, 2))}] = v;
  const double diag = (want.V.colwise().maxCoeff() - want.V.colwise().minCoeff()).norm();
  double worst = 0;
  for (Eigen::Index v = 0; v < rest.V.rows(); ++v) {
    const auto it = at.find({float(rest.V(v, 0)), float(rest.V(v, 1)), float(rest.V(v, 2))});
    ASSERT_NE(it, at.end()) << "vertex " << v;
    worst = std::max(worst, (posed.V.row(v) - want.V.row(it->second)).norm() / diag);
  }
  EXPECT_LE(worst, 1e-5);
  // The mesh file is not replaced without --force.
  const auto again = zoo::test::run_cli("import " + glb + " -o " + zoo);
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;
  EXPECT_EQ(zoo::test::run_cli("import " + glb + " -o " + zoo + " --force --no-animation").exit_code, 0);
  EXPECT_FALSE(zoo::load_project(zoo).animation.has_value());
}

TEST(ImportCli, BadInputNamesTheFile) {
  zoo::test::TempDir dir;
  zoo::test::write_file(dir.file("junk.fbx"), "Kaydara FBX Binary  \x00 nonsense");
  const auto r = zoo::test::run_cli("import " + dir.file("junk.fbx") + " -o " + dir.file("j.zoo"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("junk.fbx"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("j.zoo")));
  const auto off = zoo::test::run_cli("import " + zoo::test::zoo_mesh("bear") + " -o " + dir.file("b.zoo"));
  EXPECT_EQ(off.exit_code, 1);
  EXPECT_NE(off.err.find("not a rigged asset"), std::string::npos) << off.err;
  EXPECT_EQ(zoo::test::run_cli("import " + dir.file("junk.fbx")).exit_code, 1);  // no -o
}

}  // namespace
