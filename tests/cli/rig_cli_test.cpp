// zooworld-cli rig / pose / weights end to end: every zoo example (examples/zoo/NAME.txt beside
// examples/zoo/meshes/NAME.off), a synthetic tube the test makes itself, bad input, attachment.out round trip.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_support.h"
#include "zoo/mesh_io.h"
#include "zoo/primitives.h"
#include "zoo/project.h"
#include "zoo/skeleton_io.h"

namespace zoo {
namespace {

namespace fs = std::filesystem;
using test::read_file;
using test::run_cli;
using test::TempDir;
using test::write_file;

std::string q(const std::string& s) { return "'" + s + "'"; }

/// Skeleton files of the examples that have a zoo mesh beside them.
std::vector<std::string> example_names() {
  std::vector<std::string> names;
  const fs::path dir = fs::path(ZOO_SOURCE_DIR) / "examples" / "zoo";
  if (!fs::is_directory(dir)) return names;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".txt") continue;
    const std::string name = e.path().stem().string();
    if (fs::exists(dir / "meshes" / (name + ".off"))) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string example_skeleton(const std::string& name) {
  return (fs::path(ZOO_SOURCE_DIR) / "examples" / "zoo" / (name + ".txt")).string();
}

nlohmann::json stats_line(const test::RunResult& r) {
  std::istringstream in(r.out);
  std::string line, last;
  int lines = 0;
  while (std::getline(in, line))
    if (!line.empty()) {
      last = line;
      ++lines;
    }
  EXPECT_EQ(lines, 1) << "--stats must print exactly one line:\n" << r.out;
  return nlohmann::json::parse(last);
}

std::string vec(const Vec3& v) {
  std::ostringstream s;
  s.precision(17);
  s << v.x() << "," << v.y() << "," << v.z();
  return s.str();
}

// ------------------------------------------------------------------------------------ every zoo example

TEST(RigCli, EveryExampleRigsAndPoses) {
  const std::vector<std::string> names = example_names();
  // The project ships skeletons for at least the bear, the cow and the elephant (issue 3).
  for (const char* must : {"bear", "cow", "elephant"})
    EXPECT_NE(std::find(names.begin(), names.end(), must), names.end()) << "examples/zoo/" << must << ".txt missing";
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    TempDir dir;
    const std::string mesh = test::zoo_mesh(name), project = dir.file(name + ".zoo"),
                      out = dir.file(name + "_posed.obj");
    auto r = run_cli("rig " + q(mesh) + " --skeleton " + q(example_skeleton(name)) + " -o " + q(project) + " --stats");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Mesh rest = read_mesh(mesh);
    const Skeleton sk = read_skeleton(example_skeleton(name));
    const nlohmann::json st = stats_line(r);
    EXPECT_EQ(st["vertices"], rest.vertex_count());
    EXPECT_EQ(st["bones"], sk.bone_count());
    for (const char* k : {"read_ms", "pseudo_ms", "weights_ms", "save_ms", "total_ms"})
      EXPECT_GE(st[k].get<double>(), 0) << k;
    EXPECT_EQ(weights_sidecar_files(project).size(), 1u);

    // Lift the lowest leaf joint (a foot) by a tenth of the skeleton's size; every other leaf stays.
    std::vector<int> leaves;
    for (int j = 0; j < sk.joint_count(); ++j)
      if (sk.children(j).empty()) leaves.push_back(j);
    ASSERT_GE(leaves.size(), 2u);
    const int up_axis = 1;  // the zoo meshes are Y-up
    const int foot = *std::min_element(leaves.begin(), leaves.end(), [&](int a, int b) {
      return sk.joint(a).position[up_axis] < sk.joint(b).position[up_axis];
    });
    const double lift = 0.1 * sk.scale();
    Vec3 d = Vec3::Zero();
    d[up_axis] = lift;
    std::string args = "pose " + q(project) + " --offset " + q(sk.joint(foot).name + "=" + vec(d));
    for (int j : leaves)
      if (j != foot) args += " --fix " + q(sk.joint(j).name);
    r = run_cli(args + " -o " + q(out) + " --stats");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json ps = stats_line(r);
    EXPECT_EQ(ps["iterations"], 100);
    EXPECT_EQ(ps["handles"], leaves.size());
    EXPECT_FALSE(ps["weights_recomputed"].get<bool>());
    for (const char* k : {"load_ms", "arap_ms", "fit_ms", "skin_ms", "write_ms", "energy"})
      EXPECT_TRUE(ps[k].is_number()) << k;

    const Mesh posed = read_mesh(out);  // read_mesh rejects NaN / inf
    ASSERT_EQ(posed.vertex_count(), rest.vertex_count());
    ASSERT_TRUE(posed.V.allFinite());
    EXPECT_EQ(posed.F, rest.F);
    // The surface around the lifted foot went up by about the lift; the surface around the other leaves
    // stayed nearly where it was.
    const double reach = 0.05 * sk.scale();
    double moved = 0, still = 0;
    int n_moved = 0, n_still = 0;
    for (int i = 0; i < rest.vertex_count(); ++i) {
      const Vec3 p = rest.V.row(i).transpose();
      if ((p - sk.joint(foot).position).norm() < reach) {
        moved += posed.V(i, up_axis) - rest.V(i, up_axis);
        ++n_moved;
      }
      for (int j : leaves)
        if (j != foot && (p - sk.joint(j).position).norm() < reach) {
          still += (posed.V.row(i) - rest.V.row(i)).norm();
          ++n_still;
        }
    }
    ASSERT_GT(n_moved, 0);
    ASSERT_GT(n_still, 0);
    EXPECT_GT(moved / n_moved, 0.6 * lift);
    EXPECT_LT(moved / n_moved, 1.4 * lift);
    EXPECT_LT(still / n_still, 0.15 * lift);
  }
}

// ------------------------------------------------------------------------------------ a synthetic tube

TEST(RigCli, SyntheticTubeBendsTowardsTheTarget) {
  TempDir dir;
  const std::string mesh = dir.file("tube.off"), skel = dir.file("tube.txt"), project = dir.file("tube.zoo");
  write_mesh(mesh, make_cylinder(0.15, 2.0, 40, 16));
  write_file(skel,
             "node_name x y z previous_node_name\n"
             "0 base 0 0 0.05\n"
             "1 lower 0 0 0.7 base\n"
             "2 upper 0 0 1.35 lower\n"
             "3 tip end 0 0 1.95 upper\n");
  auto r = run_cli("rig " + q(mesh) + " --skeleton " + q(skel) + " --influences 3 --skinning dqs --up z -o " +
                   q(project) + " --progress");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("100%"), std::string::npos) << "progress bar on stderr: " << r.err;
  const auto j = nlohmann::json::parse(read_file(project));
  EXPECT_EQ(j["up"], "Z");
  EXPECT_EQ(j["skinning"], "dqs");
  EXPECT_EQ(j["weights"]["influences"], 3);
  EXPECT_EQ(j["mesh"], "tube.off");

  // Rest pose without handles: the surface as it was.
  r = run_cli("pose " + q(project) + " -o " + q(dir.file("rest.ply")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Mesh rest = read_mesh(mesh);
  EXPECT_LT((read_mesh(dir.file("rest.ply")).V - rest.V).cwiseAbs().maxCoeff(), 1e-12);

  // Bend: the tip goes sideways, the base stays.
  const Vec3 target(0.8, 0, 1.7);
  r = run_cli("pose " + q(project) + " --target " + q("tip end=" + vec(target)) + " --fix base -o " +
              q(dir.file("bent.off")) + " --stats");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Mesh bent = read_mesh(dir.file("bent.off"));
  ASSERT_TRUE(bent.V.allFinite());
  // The tip ring went most of the way towards the target; the base's centre stayed within 1.5% of the
  // tube's length (2.1 cm measured: the base joint is pinned but its bone turns about it and its pseudo-mesh
  // box shears a little under this large bend, so the fitted bone transform moves the base slightly).
  Vec3 tip = Vec3::Zero(), base_rest = Vec3::Zero(), base_bent = Vec3::Zero();
  int nt = 0, nb = 0;
  for (int i = 0; i < rest.vertex_count(); ++i) {
    if (rest.V(i, 2) > 1.9) {
      tip += bent.V.row(i).transpose();
      ++nt;
    }
    if (rest.V(i, 2) < 0.1) {
      base_rest += rest.V.row(i).transpose();
      base_bent += bent.V.row(i).transpose();
      ++nb;
    }
  }
  ASSERT_GT(nt, 0);
  ASSERT_GT(nb, 0);
  tip /= nt;
  EXPECT_GT(tip.x(), 0.6);
  EXPECT_LT((tip - target).norm(), 0.15);
  EXPECT_LT((base_bent - base_rest).norm() / nb, 0.03);
  const nlohmann::json st = stats_line(r);
  EXPECT_EQ(st["handles"], 2);
  EXPECT_GE(st["energy"].get<double>(), 0);
}

// ------------------------------------------------------------------------------------------ bad input

struct RigCliTube : ::testing::Test {
  TempDir dir;
  std::string mesh, skel, project;
  void SetUp() override {
    mesh = dir.file("tube.off");
    skel = dir.file("tube.txt");
    project = dir.file("tube.zoo");
    write_mesh(mesh, make_cylinder(0.15, 2.0, 20, 12));
    write_file(skel,
               "0 base 0 0 0.05\n"
               "1 foot.L 0 0 0.7 base\n"
               "2 foot.R 0 0 1.35 foot.L\n"
               "3 head 0 0 1.95 foot.R\n");
    const auto r = run_cli("rig " + q(mesh) + " --skeleton " + q(skel) + " -o " + q(project));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  test::RunResult pose(const std::string& args) {
    return run_cli("pose " + q(project) + " " + args + " -o " + q(dir.file("o.obj")));
  }
};

TEST_F(RigCliTube, RigBadInput) {
  auto r = run_cli("rig " + q(dir.file("absent.off")) + " --skeleton " + q(skel) + " -o " + q(dir.file("a.zoo")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("absent.off"), std::string::npos) << r.err;
  r = run_cli("rig " + q(mesh) + " --skeleton " + q(dir.file("absent.txt")) + " -o " + q(dir.file("a.zoo")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("absent.txt"), std::string::npos) << r.err;
  r = run_cli("rig " + q(mesh) + " -o " + q(dir.file("a.zoo")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("missing --skeleton"), std::string::npos) << r.err;
  r = run_cli("rig " + q(mesh) + " --skeleton " + q(skel));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("missing -o"), std::string::npos) << r.err;
  write_file(dir.file("bad.txt"), "0 base 0 0 0\n1 tip 0 0 x base\n");
  r = run_cli("rig " + q(mesh) + " --skeleton " + q(dir.file("bad.txt")) + " -o " + q(dir.file("a.zoo")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.txt:2:"), std::string::npos) << r.err;
  r = run_cli("rig " + q(mesh) + " --skeleton " + q(skel) + " --influences 9 -o " + q(dir.file("a.zoo")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--influences"), std::string::npos) << r.err;
  r = run_cli("rig " + q(mesh) + " --skeleton " + q(skel) + " --skinning quat -o " + q(dir.file("a.zoo")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("'quat' is not one of lbs, dqs"), std::string::npos) << r.err;
  r = run_cli("rig " + q(mesh) + " --skeleton " + q(skel) + " --up w -o " + q(dir.file("a.zoo")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("option --up: 'w' is not an axis"), std::string::npos) << r.err;
  r = run_cli("rig " + q(mesh) + " --skeleton " + q(skel) + " --delta -1 -o " + q(dir.file("a.zoo")));
  EXPECT_EQ(r.exit_code, 1);
  r = run_cli("rig " + q(mesh) + " --skeleton " + q(skel) + " -o " + q(dir.file("no_such_folder/a.zoo")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no_such_folder"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.file("a.zoo")));
  // Never over an input.
  const std::string mesh_bytes = read_file(mesh);
  r = run_cli("rig " + q(mesh) + " --skeleton " + q(skel) + " -o " + q(mesh));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("would overwrite the input"), std::string::npos) << r.err;
  r = run_cli("pose " + q(project) + " -o " + q(mesh));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("the project's own mesh"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(mesh), mesh_bytes);
}

TEST_F(RigCliTube, UnknownJointListsCloseNames) {
  auto r = pose("--target 'fot.L=0,0,1'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("has no joint 'fot.L'; did you mean 'foot.L'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'foot.R'"), std::string::npos) << r.err;
  r = pose("--fix 'zzzzzzzzzzzzzzzz'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("its joints are 'base', 'foot.L', 'foot.R', 'head'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.file("o.obj")));
}

TEST_F(RigCliTube, MalformedTargets) {
  for (const std::string t :
       {"head", "head=1,2", "head=1,2,3,4", "head=1,x,3", "=1,2,3", "head=1,,3", "head=nan,0,0"}) {
    const auto r = pose("--target '" + t + "'");
    EXPECT_EQ(r.exit_code, 1) << t;
    EXPECT_NE(r.err.find("option --target"), std::string::npos) << t << ": " << r.err;
  }
  auto r = pose("--target 'head=0,0,2' --fix head");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("joint 'head' is given twice"), std::string::npos) << r.err;
  r = pose("--iterations -3");
  EXPECT_EQ(r.exit_code, 1);
  r = run_cli("pose " + q(project) + " -o " + q(dir.file("o.stl")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(".obj, .off or .ply"), std::string::npos) << r.err;
  r = run_cli("pose " + q(dir.file("absent.zoo")) + " -o " + q(dir.file("o.obj")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("absent.zoo"), std::string::npos) << r.err;
  r = pose("--frame 3");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--frame"), std::string::npos) << r.err;
  // A damaged project names the JSON path.
  std::string text = read_file(project);
  const size_t at = text.find("\"skinning\": \"lbs\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 17, "\"skinning\": 3");
  write_file(project, text);
  r = pose("");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/skinning: expected \"lbs\" or \"dqs\", found 3"), std::string::npos) << r.err;
}

// Issue 15: a pose whose joints or surface no float32 file holds (not finite, or beyond ±1e15 m after the unit
// scale: zoo/export_range.h) is refused naming the project, the pose or frame, the joint and its handle; the file
// is not written. Once `pose --target head=1e300,0,0` wrote 1e300 vertices with exit 0.
TEST_F(RigCliTube, APoseNoFileCanHoldIsRefusedNamingTheJointAndTheHandle) {
  auto r = pose("--target 'head=1e300,0,0' --fix base");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(project +
                       ": the pose: joint 'head' (--target head=1e300,0,0) reaches 1e+300 m, beyond the "
                       "±1e15 m that a file can hold as finite float32; " +
                       dir.file("o.obj") + " not written"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir.file("o.obj")));
  r = pose("--offset 'head=0,-3e15,0'");  // finite and far beyond float32's range of a product
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("joint 'head' (--offset head=0,-3e15,0) reaches 3e+15 m"), std::string::npos) << r.err;
  // The bound is in metres: 1e13 units of a kilometre are beyond it, the same number in metres is not.
  ASSERT_EQ(pose("--target 'head=1e13,0,0'").exit_code, 0);
  fs::remove(dir.file("o.obj"));
  auto j = nlohmann::ordered_json::parse(read_file(project));
  j["metres_per_unit"] = 1000.0;
  write_file(project, j.dump(2));
  r = pose("--target 'head=1e13,0,0'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("joint 'head' (--target head=1e13,0,0) reaches 1e+16 m"), std::string::npos) << r.err;
  // The saved pose and a keyed frame name the handle too.
  j["metres_per_unit"] = 1.0;
  j["handles"] = nlohmann::ordered_json::parse(R"([{"joint": "head", "target": [0, 1e300, 0]}])");
  write_file(project, j.dump(2));
  r = pose("");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(project + ": the saved pose: joint 'head' (a handle) reaches 1e+300 m"), std::string::npos)
      << r.err;
  j["handles"] = nlohmann::ordered_json::array();
  j["animation"] = nlohmann::ordered_json::parse(R"({"fps": 24, "first_frame": 0, "last_frame": 4, "tracks": [
      {"joint": "head", "keys": [{"frame": 0, "position": [0, 0, 1.95]}, {"frame": 4, "position": [0, 4e16, 1.95]}]}]})");
  write_file(project, j.dump(2));
  r = pose("--frame 2");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(project + ": frame 2: joint 'head' (a keyed handle) reaches"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.file("o.obj")));
  EXPECT_EQ(pose("--frame 0").exit_code, 0);
}

TEST_F(RigCliTube, WithoutTargetsTheProjectsSavedPoseIsUsed) {
  auto r = pose("--target 'head=0.5,0,1.8' --fix base");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Mesh expected = read_mesh(dir.file("o.obj"));
  // The same pose saved in the project (as the editor saves it): handles with targets.
  auto j = nlohmann::ordered_json::parse(read_file(project));
  j["handles"] = nlohmann::ordered_json::parse(R"([{"joint": "head", "target": [0.5, 0, 1.8]}, {"joint": "base"}])");
  write_file(project, j.dump(2));
  r = run_cli("pose " + q(project) + " -o " + q(dir.file("saved.obj")) + " --stats");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(stats_line(r)["handles"], 2);
  EXPECT_LT((read_mesh(dir.file("saved.obj")).V - expected.V).cwiseAbs().maxCoeff(), 1e-9);
}

TEST_F(RigCliTube, HelpTexts) {
  for (const char* c : {"rig", "pose", "weights"}) {
    const auto r = run_cli(std::string(c) + " --help");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.out.find(std::string("usage: zooworld-cli ") + c), std::string::npos) << r.out;
  }
}

// ------------------------------------------------------------------------------ attachment.out round trip

TEST_F(RigCliTube, WeightsExportImportRoundTrip) {
  const std::string bend = "--target 'head=0.5,0,1.8' --fix base";
  auto r = pose(bend);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Mesh before = read_mesh(dir.file("o.obj"));

  const std::string att = dir.file("attachment.out");
  r = run_cli("weights " + q(project) + " --export " + q(att));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // One line per vertex, one column per bone (3 bones).
  std::istringstream in(read_file(att));
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    double w, sum = 0;
    int cols = 0;
    while (ls >> w) {
      EXPECT_GE(w, 0);
      sum += w;
      ++cols;
    }
    EXPECT_EQ(cols, 3) << "line " << lines + 1;
    EXPECT_NEAR(sum, 1.0, 1e-9);
    ++lines;
  }
  EXPECT_EQ(lines, read_mesh(mesh).vertex_count());

  // Import it back: the project says so and poses identically.
  r = run_cli("weights " + q(project) + " --import " + q(att));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(read_file(project))["weights"]["source"], "imported");
  r = pose(bend);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LT((read_mesh(dir.file("o.obj")).V - before.V).cwiseAbs().maxCoeff(), 1e-9);

  // Other weights change the pose: every vertex on the first bone only.
  std::string all_first;
  for (int i = 0; i < lines; ++i) all_first += "1 0 0\n";
  write_file(dir.file("first.out"), all_first);
  r = run_cli("weights " + q(project) + " --import " + q(dir.file("first.out")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = pose(bend);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // With every vertex on one bone the surface moves rigidly (every edge keeps its length), unlike the bent one.
  const Mesh rigid = read_mesh(dir.file("o.obj"));
  auto max_edge_change = [&](const Mesh& m) {
    const Mesh rest = read_mesh(mesh);
    double worst = 0;
    for (int f = 0; f < rest.face_count(); ++f)
      for (int e = 0; e < 3; ++e) {
        const int a = rest.F(f, e), b = rest.F(f, (e + 1) % 3);
        worst = std::max(worst, std::abs((m.V.row(a) - m.V.row(b)).norm() - (rest.V.row(a) - rest.V.row(b)).norm()));
      }
    return worst;
  };
  EXPECT_LT(max_edge_change(rigid), 1e-9);
  EXPECT_GT(max_edge_change(before), 1e-3);
  EXPECT_GT((rigid.V - before.V).cwiseAbs().maxCoeff(), 0.01);

  // A malformed file is refused and the project stays as it was.
  const std::vector<std::string> sidecars = weights_sidecar_files(project);
  ASSERT_EQ(sidecars.size(), 1u);
  const std::string saved = read_file(project), saved_w = read_file(sidecars[0]);
  write_file(dir.file("short.out"), "1 0 0\n0 1 0\n");
  r = run_cli("weights " + q(project) + " --import " + q(dir.file("short.out")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("short.out"), std::string::npos) << r.err;
  write_file(dir.file("cols.out"), std::string(all_first).replace(0, 6, "1 0\n"));
  r = run_cli("weights " + q(project) + " --import " + q(dir.file("cols.out")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cols.out:1:"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(project), saved);
  EXPECT_EQ(weights_sidecar_files(project), sidecars);
  EXPECT_EQ(read_file(sidecars[0]), saved_w);
  // Option misuse.
  EXPECT_EQ(run_cli("weights " + q(project)).exit_code, 1);
  EXPECT_EQ(run_cli("weights " + q(project) + " --export a --import b").exit_code, 1);
}

}  // namespace
}  // namespace zoo
