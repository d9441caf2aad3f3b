// zooworld-cli info, end to end.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace zoo {
namespace {

using test::run_cli;

TEST(CliInfo, PrintsTheTableForAZooMesh) {
  ZOO_REQUIRE_ZOO_MESH("bear");
  const auto r = run_cli("info " + test::zoo_mesh("bear"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("13826"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("27648"), std::string::npos) << r.out;
  for (const char* row : {"vertices", "faces", "bounding box", "boundary edges", "non-manifold edges",
                          "connected components", "euler characteristic", "negative cotangent"})
    EXPECT_NE(r.out.find(row), std::string::npos) << "missing row " << row << "\n" << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(CliInfo, JsonParsesAndHoldsTheStats) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  const auto r = run_cli("info --json " + test::zoo_mesh("cow"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("vertices").get<int>(), 2904);
  EXPECT_EQ(j.at("faces").get<int>(), 5804);
  EXPECT_EQ(j.at("boundary_edges").get<int>(), 0);
  EXPECT_EQ(j.at("non_manifold_edges").get<int>(), 0);
  EXPECT_EQ(j.at("connected_components").get<int>(), 1);
  EXPECT_EQ(j.at("euler_characteristic").get<int>(), 2);
  EXPECT_GE(j.at("negative_cotangent_share").get<double>(), 0.10);
  EXPECT_EQ(j.at("bbox_min").size(), 3u);
  EXPECT_GT(j.at("bbox_diagonal").get<double>(), 0.0);
  EXPECT_EQ(j.at("format").get<std::string>(), "OFF");
}

TEST(CliInfo, ReadsOtherFormatsAndReportsWhatWasDropped) {
  test::TempDir dir;
  const std::string p = dir.file("quad.obj");
  test::write_file(p, "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\nf 1 1 2\n");
  const auto r = run_cli("info " + p + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("faces").get<int>(), 2);
  EXPECT_EQ(j.at("boundary_edges").get<int>(), 4);
  EXPECT_EQ(j.at("read").at("dropped_faces").get<int>(), 1);
  EXPECT_EQ(j.at("read").at("triangulated_polygons").get<int>(), 1);
}

TEST(CliInfo, MissingFileFailsAndNamesIt) {
  const std::string p = "/nonexistent/zoo/giraffe.off";
  const auto r = run_cli("info " + p);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find(p), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(CliInfo, MalformedFileFailsWithTheLine) {
  test::TempDir dir;
  const std::string p = dir.file("bad.off");
  test::write_file(p, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n");
  const auto r = run_cli("info " + p);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.off:6:"), std::string::npos) << r.err;
}

TEST(CliInfo, UsageErrorsAndHelp) {
  EXPECT_NE(run_cli("info").exit_code, 0);
  EXPECT_NE(run_cli("info a.off b.off").exit_code, 0);
  EXPECT_NE(run_cli("info a.off --frobnicate").exit_code, 0);
  const auto h = run_cli("info --help");
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.out.find("--json"), std::string::npos) << h.out;
}

}  // namespace
}  // namespace zoo
