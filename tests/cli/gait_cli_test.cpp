// End-to-end: `zooworld-cli gait` on a rigged cow: the written copy holds a looping clip of ordinary keys whose
// tracks are the project's control points; --stats, --in-place, --stride, the errors, and the export of the
// result.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

#include "support/test_support.h"
#include "zoo/animation.h"
#include "zoo/project.h"

namespace zoo {
namespace {

using test::run_cli;

std::string source(const std::string& rel) { return std::string(ZOO_SOURCE_DIR) + "/" + rel; }

struct Cow {
  test::TempDir dir;
  std::string project = dir.file("cow.zoo");
  Cow() {
    const auto r =
        run_cli("rig " + test::zoo_mesh("cow") + " --skeleton " + source("examples/zoo/cow.txt") + " -o " + project);
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
};

TEST(GaitCli, WritesALoopingClipOfKeysIntoACopy) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  Cow c;
  const std::string before = test::read_file(c.project);
  const std::string out = c.dir.file("walk.zoo");
  const auto r = run_cli("gait " + c.project + " --gait walk --cycles 2 --fps 30 -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("LH      pelvis.L ... toe.L"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("walk, 2 cycle(s)"), std::string::npos) << r.out;
  EXPECT_EQ(test::read_file(c.project), before) << "the input project must not change";
  ASSERT_EQ(weights_sidecar_files(out).size(), 1u);

  ProjectLoadReport rep;
  const Project p = load_project(out, {}, &rep);
  EXPECT_TRUE(rep.warnings.empty());
  const auto& clip = p.animation;
  ASSERT_TRUE(clip.has_value());
  EXPECT_TRUE(clip->loop);
  EXPECT_DOUBLE_EQ(clip->fps, 30);
  EXPECT_EQ(clip->first_frame, 0);
  EXPECT_EQ(clip->tracks.size(), 12u);
  ASSERT_EQ(p.handles.size(), clip->tracks.size());
  for (size_t k = 0; k < p.handles.size(); ++k) EXPECT_EQ(p.handles[k].joint, clip->tracks[k].joint);
  for (const char* j : {"toe.L", "foot.L", "finger.R", "pelvis", "chest", "head", "tail.005"})
    EXPECT_NE(clip->find_joint(j), nullptr) << j;

  // The result exports like any project; --stats times it (the bake includes the loop's settle passes).
  const auto e = run_cli("export " + out + " -o " + c.dir.file("walk.glb") + " --stats");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_NE(e.out.find("frames 0.." + std::to_string(clip->last_frame)), std::string::npos) << e.out;
  const nlohmann::json st = nlohmann::json::parse(e.out.substr(e.out.rfind('{')));
  EXPECT_EQ(st.at("frames").get<int>(), clip->last_frame - clip->first_frame + 1);
  EXPECT_GT(st.at("bake_ms").get<double>(), 0.0);
  EXPECT_GE(st.at("total_ms").get<double>(), st.at("bake_ms").get<double>() + st.at("write_ms").get<double>());
}

TEST(GaitCli, StatsStrideInPlace) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  Cow c;
  const auto r = run_cli("gait " + c.project + " --gait trot --stride 0.4 --speed 0.8 --in-place --stats -o " +
                         c.dir.file("trot.zoo"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["gait"], "trot");
  EXPECT_DOUBLE_EQ(j["stride"].get<double>(), 0.4);
  EXPECT_EQ(j["cycle_frames"], 12);  // 0.4 / 0.8 s at 24 fps
  EXPECT_EQ(j["in_place"], true);
  EXPECT_EQ(j["legs"]["RF"].back(), "finger.R");
  EXPECT_NEAR(j["forward"][0].get<double>(), 1.0, 1e-9);
  // In place: the pelvis keys do not travel.
  const Project p = load_project(c.dir.file("trot.zoo"));
  const auto& clip = p.animation;
  const AnimationTrack* pelvis = clip->find_joint("pelvis");
  ASSERT_NE(pelvis, nullptr);
  EXPECT_NEAR((*pelvis->evaluate(0) - *pelvis->evaluate(12)).norm(), 0, 1e-12);
}

TEST(GaitCli, Errors) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  Cow c;
  auto fails = [&](const std::string& args, const std::string& message) {
    const auto r = run_cli("gait " + args);
    EXPECT_EQ(r.exit_code, 1) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
  };
  const std::string out = " -o " + c.dir.file("o.zoo");
  fails(c.project, "missing -o");
  fails(c.project + " --gait moonwalk" + out, "gait 'moonwalk' is not one of walk, amble, trot");
  fails(c.project + " --cycles 0" + out, "--cycles");
  fails(c.project + " --stride -1" + out, "--stride");
  fails(c.project + " --speed abc" + out, "--speed");
  fails(c.project + " --fps 0" + out, "--fps");
  fails(c.project + " --speed 1000" + out, "lower the speed or raise the fps");
  fails(c.project + " -o " + c.project, "would overwrite the input");
  fails(c.dir.file("missing.zoo") + out, "missing.zoo");
  fails(c.project + " --bogus 1" + out, "unknown option --bogus");
  EXPECT_FALSE(std::filesystem::exists(c.dir.file("o.zoo")));

  // A skeleton with three limbs: a clear message.
  const std::string sk = c.dir.file("tripod.txt");
  test::write_file(
      sk,
      "node_name x y z previous_node_name\n0 root 0 0.1 0\n1 a1 -0.3 0 -0.1 root\n2 a2 -0.3 -0.25 -0.1 a1\n"
      "3 b1 -0.3 0 0.1 root\n4 b2 -0.3 -0.25 0.1 b1\n5 c1 0.2 0 0 root\n6 c2 0.2 -0.25 0 c1\n");
  const std::string tri = c.dir.file("tripod.zoo");
  ASSERT_EQ(run_cli("rig " + test::zoo_mesh("cow") + " --skeleton " + sk + " -o " + tri).exit_code, 0);
  fails(tri + out, "found 3 leg candidate(s)");

  const auto h = run_cli("gait --help");
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.out.find("--in-place"), std::string::npos);
}

}  // namespace
}  // namespace zoo
