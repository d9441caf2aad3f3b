// Baked mesh sequence export: one file per frame, names, content (baked surface or LBS, optional Y-up metres),
// formats, and all-or-nothing behaviour on bad input and Cancel.
#include "zoo/mesh_sequence_export.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <set>

#include "support/export_test_scenes.h"
#include "support/test_support.h"
#include "zoo/error.h"
#include "zoo/mesh_io.h"

using zoo::ExportScene;
using zoo::test::make_tube_scene;
using zoo::test::TubeSceneOptions;

namespace {

std::set<std::string> names_in(const std::filesystem::path& dir) {
  std::set<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

}  // namespace

TEST(MeshSequence, PathsAndNumbers) {
  zoo::MeshSequenceOptions o;
  EXPECT_EQ(zoo::mesh_sequence_path("out/walk.obj", "bear", 7, o), "out/walk_0007.obj");
  EXPECT_EQ(zoo::mesh_sequence_path("walk.PLY", "bear", 12345, o), "walk_12345.ply");
  EXPECT_EQ(zoo::mesh_sequence_path("out/walk.off", "bear", -3, o), "out/walk_-0003.off");
  EXPECT_EQ(zoo::mesh_sequence_path("out/", "my bear/1", 0, o), "out/my_bear_1_0000.obj");
  o.extension = ".PLY";
  o.digits = 2;
  EXPECT_EQ(zoo::mesh_sequence_path("out/", "", 3, o), "out/mesh_03.ply");
  EXPECT_THROW(zoo::mesh_sequence_path("out/walk.fbx", "bear", 0, o), zoo::InvalidInput);
  EXPECT_THROW(zoo::mesh_sequence_path("/no/such/folder/walk", "bear", 0, o), zoo::InvalidInput);
  o.extension = "stl";
  EXPECT_THROW(zoo::mesh_sequence_path("out/", "bear", 0, o), zoo::InvalidInput);
}

TEST(MeshSequence, BakedVerticesOneObjPerFrame) {
  zoo::test::TempDir dir;
  TubeSceneOptions o;
  o.frames = 6;
  o.first_frame = 5;
  ExportScene s = make_tube_scene(o);
  for (int k = 0; k < s.frame_count(); ++k) {  // the project's own surface: LBS plus something LBS cannot do
    zoo::Points P = zoo::skin_frame_lbs(s, k);
    P.col(0).array() += 0.01 * (k + 1) * P.col(2).array().square();
    s.baked_vertices.push_back(P);
  }
  std::vector<double> fractions;
  const auto paths = zoo::write_mesh_sequence(dir.file("walk.obj"), s, {}, [&](double f, std::string_view) {
    fractions.push_back(f);
    return true;
  });
  ASSERT_EQ(paths.size(), 6u);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_EQ(fractions.back(), 1.0);
  EXPECT_EQ(names_in(dir.path()), (std::set<std::string>{"walk_0005.obj", "walk_0006.obj", "walk_0007.obj",
                                                         "walk_0008.obj", "walk_0009.obj", "walk_0010.obj"}));
  for (int k = 0; k < s.frame_count(); ++k) {
    EXPECT_EQ(paths[static_cast<std::size_t>(k)],
              dir.file("walk_" + std::string(k + 5 < 10 ? "000" : "00") + std::to_string(k + 5) + ".obj"));
    const zoo::Mesh m = zoo::read_mesh(paths[static_cast<std::size_t>(k)]);
    EXPECT_EQ(m.F, s.F);
    EXPECT_EQ(m.V, s.baked_vertices[static_cast<std::size_t>(k)]) << "exact round trip of the baked surface";
  }
}

TEST(MeshSequence, SkinnedFramesWithoutBakedVerticesYUpMetresBinaryPly) {
  zoo::test::TempDir dir;
  TubeSceneOptions o;
  o.frames = 4;
  o.up = zoo::UpAxis::Z;
  o.metres_per_unit = 0.001;
  o.length = 3000;
  o.radius = 200;
  ExportScene s = make_tube_scene(o);
  s.name = "tube z";
  zoo::MeshSequenceOptions mo;
  mo.extension = "ply";
  mo.binary_ply = true;
  mo.number_from_zero = true;
  const auto plain = zoo::write_mesh_sequence(dir.file("raw") + "/", s, mo);
  ASSERT_EQ(plain.size(), 4u);
  EXPECT_EQ(plain[2], dir.file("raw/tube_z_0002.ply"));
  mo.y_up_metres = true;
  const auto converted = zoo::write_mesh_sequence(dir.file("gltf_space") + "/", s, mo);
  for (int k = 0; k < s.frame_count(); ++k) {
    const zoo::Points want = zoo::skin_frame_lbs(s, k);
    EXPECT_EQ(zoo::read_mesh(plain[static_cast<std::size_t>(k)]).V, want);
    const zoo::Points got = zoo::read_mesh(converted[static_cast<std::size_t>(k)]).V;
    for (Eigen::Index v = 0; v < want.rows(); ++v) {  // Z-up mm -> Y-up m: (x, z, -y) / 1000
      ASSERT_NEAR(got(v, 0), want(v, 0) / 1000, 1e-12);
      ASSERT_NEAR(got(v, 1), want(v, 2) / 1000, 1e-12);
      ASSERT_NEAR(got(v, 2), -want(v, 1) / 1000, 1e-12);
    }
  }
  EXPECT_EQ(names_in(dir.file("raw")).size(), 4u) << "no temporaries left";
}

TEST(MeshSequence, BadInputAndCancelWriteNothing) {
  zoo::test::TempDir dir;
  TubeSceneOptions o;
  o.frames = 8;
  const ExportScene good = make_tube_scene(o);
  zoo::test::write_file(dir.file("walk_0000.obj"), "older export");

  ExportScene nan = good;
  nan.baked_vertices.assign(static_cast<std::size_t>(good.frame_count()), good.V);
  nan.baked_vertices[5](3, 1) = std::numeric_limits<double>::quiet_NaN();
  try {
    zoo::write_mesh_sequence(dir.file("walk.obj"), nan);
    ADD_FAILURE() << "accepted a NaN";
  } catch (const zoo::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
  }
  ExportScene empty = good;
  empty.V.resize(0, 3);
  empty.F.resize(0, 3);
  empty.influence_bone.resize(0, 4);
  empty.influence_weight.resize(0, 4);
  EXPECT_THROW(zoo::write_mesh_sequence(dir.file("walk.obj"), empty), zoo::InvalidInput);
  EXPECT_THROW(zoo::write_mesh_sequence(dir.file("walk.fbx"), good), zoo::InvalidInput);
  EXPECT_THROW(zoo::write_mesh_sequence(dir.file("nowhere/walk.obj"), good), zoo::IoError);
  for (double stop_at : {0.0, 0.3, 0.9, 0.95}) {  // 0.95: every frame written, before the renames
    EXPECT_THROW(zoo::write_mesh_sequence(dir.file("walk.obj"), good, {},
                                          [&](double f, std::string_view) { return f < stop_at; }),
                 zoo::Cancelled);
    EXPECT_EQ(names_in(dir.path()), std::set<std::string>{"walk_0000.obj"}) << "cancel at " << stop_at;
  }
  EXPECT_TRUE(zoo::test::read_file(dir.file("walk_0000.obj")) == "older export");
  // And when it succeeds, the older file is replaced.
  EXPECT_EQ(zoo::write_mesh_sequence(dir.file("walk.obj"), good).size(), 8u);
  EXPECT_EQ(names_in(dir.path()).size(), 8u);
  EXPECT_EQ(zoo::read_mesh(dir.file("walk_0000.obj")).V, zoo::skin_frame_lbs(good, 0));
}
