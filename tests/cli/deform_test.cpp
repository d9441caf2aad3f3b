// zooworld-cli deform, end to end on a zoo mesh.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/deform_scenarios.h"
#include "support/test_support.h"
#include "zoo/constraints_io.h"
#include "zoo/mesh_io.h"

namespace zoo {
namespace {

using test::run_cli;

TEST(CliDeform, BendsTheCowWithoutFlipsAndKeepsVertexOrder) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  test::TempDir dir;
  const Mesh m = read_mesh(test::zoo_mesh("cow"));
  const auto sc = test::bend_scenario(m.V);
  write_constraints(dir.file("c.txt"), VertexConstraints{sc.handles, sc.targets});
  const auto r = run_cli("deform " + test::zoo_mesh("cow") + " --constraints " + dir.file("c.txt") + " -o " +
                         dir.file("out.obj") + " --iterations 60 --stats --quality");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"vertices", "constraints", "precompute_ms", "ms_per_iteration", "iterations", "energy_first", "energy_last"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["vertices"], m.vertex_count());
  EXPECT_EQ(j["constraints"], sc.handles.size());
  EXPECT_LT(j["energy_last"].get<double>(), j["energy_first"].get<double>());
  EXPECT_EQ(j["flipped_triangles"], 0);
  // The split of an iteration's time: its two parts are within the whole.
  const double global = j["ms_global_per_iteration"].get<double>(), local = j["ms_local_per_iteration"].get<double>();
  EXPECT_GT(global, 0.0);
  EXPECT_GT(local, 0.0);
  EXPECT_LE(global + local, j["ms_per_iteration"].get<double>() * 1.0001);
  const Mesh out = read_mesh(dir.file("out.obj"));
  ASSERT_EQ(out.vertex_count(), m.vertex_count());
  EXPECT_EQ(out.F, m.F);
  for (size_t k = 0; k < sc.handles.size(); ++k)  // handles met, in input vertex order
    EXPECT_LT((out.V.row(sc.handles[k]) - sc.targets.row(static_cast<Eigen::Index>(k))).norm(), 1e-12);
}

TEST(CliDeform, BadInputGivesClearErrors) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  test::TempDir dir;
  const std::string cow = test::zoo_mesh("cow");
  test::write_file(dir.file("c.txt"), "# comment\n0 0 0 0\n1 0 0 zz\n");
  auto r = run_cli("deform " + cow + " --constraints " + dir.file("c.txt") + " -o " + dir.file("o.obj"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("c.txt:3"), std::string::npos) << r.err;
  test::write_file(dir.file("c.txt"), "999999 0 0 0\n");
  r = run_cli("deform " + cow + " --constraints " + dir.file("c.txt") + " -o " + dir.file("o.obj"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("out of range"), std::string::npos) << r.err;
  test::write_file(dir.file("c.txt"), "5 0 0 0\n5 1 1 1\n");
  r = run_cli("deform " + cow + " --constraints " + dir.file("c.txt") + " -o " + dir.file("o.obj"));
  EXPECT_NE(r.err.find("already constrained on line 1"), std::string::npos) << r.err;
  test::write_file(dir.file("c.txt"), "5 0 0 nan\n");
  r = run_cli("deform " + cow + " --constraints " + dir.file("c.txt") + " -o " + dir.file("o.obj"));
  EXPECT_NE(r.err.find("not finite"), std::string::npos) << r.err;
  // Finite, but no float32 file holds the deformed surface (issue 15, zoo/export_range.h): once written, exit 0.
  test::write_file(dir.file("c.txt"), "5 0 0 0\n7 0 1e300 0\n");
  r = run_cli("deform " + cow + " --constraints " + dir.file("c.txt") + " -o " + dir.file("o.obj"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(dir.file("c.txt") + ": the target of vertex 7 reaches 1e+300 m"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(dir.file("o.obj") + " not written"), std::string::npos) << r.err;
  r = run_cli("deform " + cow + " --constraints " + dir.file("missing.txt") + " -o " + dir.file("o.obj"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("missing.txt"), std::string::npos) << r.err;
  test::write_file(dir.file("c.txt"), "5 0 0 0\n");
  r = run_cli("deform " + cow + " --constraints " + dir.file("c.txt") + " -o " + dir.file("o.obj") + " --energy rims");
  EXPECT_NE(r.err.find("--energy"), std::string::npos) << r.err;
  r = run_cli("deform " + cow + " --constraints " + dir.file("c.txt"));
  EXPECT_NE(r.err.find("-o"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("o.obj"))) << "no output after a failure";
  r = run_cli("deform --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--constraints"), std::string::npos);
}

}  // namespace
}  // namespace zoo
