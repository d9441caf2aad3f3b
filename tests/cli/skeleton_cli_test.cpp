// zooworld-cli skeleton end to end: the automatic skeleton of a zoo mesh with --stats, a signed --up given
// wrong (the legs say otherwise: the suggested up), a mesh with no body plan (exit 1, "no body plan found"),
// bad axis names, and rig --up refusing an up axis a project cannot store.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>

#include "support/test_support.h"
#include "zoo/skeleton_io.h"

namespace zoo {
namespace {

using test::run_cli;
using test::TempDir;

std::string q(const std::string& s) { return "'" + s + "'"; }

TEST(SkeletonCli, CowWithStatsAndASignedWrongUp) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  TempDir dir;
  const std::string out = dir.file("cow.txt");
  auto r = run_cli("skeleton " + q(test::zoo_mesh("cow")) + " -o " + q(out) + " --stats");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["body_plan"], "quadruped");
  EXPECT_EQ(j["legs"], 4);
  EXPECT_EQ(j["up"], "+y");
  for (const char* stage : {"repair_ms", "simplify_ms", "flow_ms", "symmetry_ms", "analysis_ms", "joints_ms"})
    EXPECT_GE(j[stage].get<double>(), 0.0) << stage;
  const Skeleton s = read_skeleton(out);
  EXPECT_EQ(s.joint_count(), j["joints"].get<int>());
  EXPECT_GE(s.find("foot.L"), 0);
  // The cow is Y-up: given -y, the legs point up; the geometry's up is used and suggested.
  r = run_cli("skeleton " + q(test::zoo_mesh("cow")) + " --up -y -o " + q(out) + " --stats");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json k = nlohmann::json::parse(r.out);
  EXPECT_EQ(k["suggested_up"], "+y") << r.out;
  EXPECT_EQ(k["up"], "+y");
  // --trust-up keeps it.
  r = run_cli("skeleton " + q(test::zoo_mesh("cow")) + " --up -y --trust-up -o " + q(out) + " --stats");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["up"], "-y");
}

TEST(SkeletonCli, NoBodyPlanAndBadAxes) {
  ZOO_REQUIRE_ZOO_MESH("lion");
  TempDir dir;
  const std::string out = dir.file("lion.txt");
  auto r = run_cli("skeleton " + q(test::zoo_mesh("lion")) + " -o " + q(out));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no body plan found"), std::string::npos) << r.err;
  r = run_cli("skeleton " + q(test::zoo_mesh("lion")) + " --up w -o " + q(out));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("option --up: 'w' is not an axis"), std::string::npos) << r.err;
  r = run_cli("skeleton " + q(test::zoo_mesh("lion")) + " --up y --forward -y -o " + q(out));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--forward"), std::string::npos) << r.err;
  // rig takes a signed up axis too (the project stores it); the lion still has no body plan.
  r = run_cli("rig " + q(test::zoo_mesh("lion")) + " --skeleton auto --up -y -o " + q(dir.file("a.zoo")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no body plan found"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("--up"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace zoo
