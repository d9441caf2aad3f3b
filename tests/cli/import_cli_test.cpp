// zooworld-cli import: a rigged asset becomes a project that poses at once; bad input exits 1 naming the file.
#include <gtest/gtest.h>

#include <filesystem>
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
  EXPECT_EQ(zoo::read_mesh(dir.file("f12.obj")).V.rows(), zoo::read_mesh(dir.file("walk.off")).V.rows());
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
