// End-to-end: `zooworld-cli export` (glb, gltf, fbx, obj sequence) and `zooworld-cli pose --frame N` on a rigged
// cow with a keyed clip, and the bear walk example (examples/zoo/bear_walk.zoo).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/test_support.h"
#include "zoo/animation.h"
#include "zoo/mesh_io.h"
#include "zoo/project.h"

namespace zoo {
namespace {

namespace fs = std::filesystem;
using test::run_cli;

std::string source(const std::string& rel) { return std::string(ZOO_SOURCE_DIR) + "/" + rel; }

AnimationClip cow_clip(const Skeleton& sk) {
  AnimationClip c;
  c.fps = 24;
  c.first_frame = 0;
  c.last_frame = 11;
  for (const char* name : {"foot.L", "hand.R"}) {
    AnimationTrack t;
    t.joint = name;
    const Vec3 p = sk.joint(sk.find(name)).position;
    t.keys = {{0, p, Interpolation::Smooth},
              {6, p + Vec3(0.05, 0.06, 0), Interpolation::Linear},
              {11, p, Interpolation::Smooth}};
    c.tracks.push_back(t);
  }
  AnimationTrack pelvis;
  pelvis.joint = "pelvis";
  pelvis.keys = {{0, sk.joint(sk.find("pelvis")).position, Interpolation::Constant}};
  c.tracks.push_back(pelvis);
  return c;
}

struct CowProject {
  test::TempDir dir;
  std::string project = dir.file("cow.zoo");
  AnimationClip clip;
  CowProject() {
    const auto r =
        run_cli("rig " + test::zoo_mesh("cow") + " --skeleton " + source("examples/zoo/cow.txt") + " -o " + project);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    Project p = load_project(project);
    clip = cow_clip(p.skeleton);
    p.animation = clip;
    save_project(project, p);
  }
};

double diagonal(const Points& V) { return (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm(); }

TEST(ExportCli, PoseFrameEqualsTheBakedFrameAndTheSequence) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  CowProject c;
  auto r = run_cli("export " + c.project + " -o " + c.dir.file("walk.obj"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int f = 0; f <= 11; ++f)
    EXPECT_TRUE(fs::exists(c.dir.file("walk_" + std::string(f < 10 ? "000" : "00") + std::to_string(f) + ".obj")));
  EXPECT_FALSE(fs::exists(c.dir.file("walk_0012.obj")));
  r = run_cli("pose " + c.project + " --frame 6 -o " + c.dir.file("f6.obj"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Mesh posed = read_mesh(c.dir.file("f6.obj"));
  const Mesh seq = read_mesh(c.dir.file("walk_0006.obj"));
  ASSERT_EQ(posed.V.rows(), seq.V.rows());
  EXPECT_EQ(posed.V, seq.V);  // the same bits through the same writer

  // The core's bake of the same project, in process.
  const Project p = load_project(c.project);
  Rig rig = rig_from_project(p);
  const BakedClip baked = bake(rig, *p.animation, {.keep_surfaces = true});
  ASSERT_EQ(baked.frame_count(), 12);
  const double tol = 1e-5 * diagonal(baked.surfaces[6]);
  EXPECT_LT((posed.V - baked.surfaces[6]).cwiseAbs().maxCoeff(), tol);
  // The frame moved: the foot is off its rest position.
  const Mesh rest = read_mesh(test::zoo_mesh("cow"));
  EXPECT_GT((posed.V - rest.V).cwiseAbs().maxCoeff(), 0.02);
  // A sub-range gives the same frames.
  r = run_cli("export " + c.project + " --frames 5:7 -o " + c.dir.file("part.obj"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(c.dir.file("part_0004.obj")));
  EXPECT_FALSE(fs::exists(c.dir.file("part_0008.obj")));
  EXPECT_EQ(read_mesh(c.dir.file("part_0006.obj")).V, seq.V);

  // A frame far after the last key (issue 15): the held pose is solved until it repeats bit for bit (on this
  // rig about 2,200 frames after the last key: ARAP's slow modes), not 90,000 times; counted (frame_solves in
  // --stats), not timed. Frames 5000 and 90000 solve as many frames: the work does not grow with N.
  auto solves = [&](int frame) {
    const auto rr =
        run_cli("pose " + c.project + " --frame " + std::to_string(frame) + " --stats -o " + c.dir.file("far.obj"));
    EXPECT_EQ(rr.exit_code, 0) << rr.err;
    const auto j = nlohmann::json::parse(rr.out.substr(rr.out.rfind('{')));
    return j.at("frame_solves").get<long long>();
  };
  const long long near = solves(5000), far = solves(90000);
  EXPECT_LT(near, 5000);
  EXPECT_EQ(far, near);
}

TEST(ExportCli, GltfAndFbxFiles) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  CowProject c;
  auto r = run_cli("export " + c.project + " -o " + c.dir.file("cow.glb") + " --progress");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("100%"), std::string::npos) << r.err;
  EXPECT_EQ(test::read_file(c.dir.file("cow.glb")).substr(0, 4), "glTF");
  r = run_cli("export " + c.project + " -o " + c.dir.file("cow.gltf") + " --fps 30");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string gltf = test::read_file(c.dir.file("cow.gltf"));
  const size_t uri = gltf.find("\"uri\": \"cow.");  // the .bin, named after its content (cow.<hash>.bin)
  ASSERT_NE(uri, std::string::npos) << gltf.substr(0, 400);
  EXPECT_TRUE(fs::exists(c.dir.file(gltf.substr(uri + 8, 4 + 16 + 4))));
  EXPECT_NE(gltf.find("\"animations\""), std::string::npos);
  r = run_cli("export " + c.project + " -o " + c.dir.file("cow.fbx"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test::read_file(c.dir.file("cow.fbx")).substr(0, 18), "Kaydara FBX Binary");
}

TEST(ExportCli, BadInputIsAMessageAndNoFile) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  CowProject c;
  auto r = run_cli("export " + c.project + " -o " + c.dir.file("x.stl"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(".glb, .gltf, .fbx, .obj, .ply or .pc2"), std::string::npos) << r.err;
  r = run_cli("export " + c.project + " --frames 5 -o " + c.dir.file("x.glb"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--frames"), std::string::npos) << r.err;
  r = run_cli("pose " + c.project + " --frame 3 --target \"foot.L=0,0,0\" -o " + c.dir.file("x.obj"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--frame"), std::string::npos) << r.err;
  // A track naming a joint the skeleton lacks.
  Project p = load_project(c.project);
  p.animation->tracks[0].joint = "hoof.L";
  save_project(c.project, p);
  r = run_cli("export " + c.project + " -o " + c.dir.file("x.glb"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("joint 'hoof.L' is not in the rig's skeleton"), std::string::npos) << r.err;
  // No animation at all.
  p.animation.reset();
  save_project(c.project, p);
  r = run_cli("export " + c.project + " -o " + c.dir.file("x.glb"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("has no animation"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(c.dir.file("x.glb")));
  EXPECT_FALSE(fs::exists(c.dir.file("x.obj")));
}

TEST(ExportCli, BearWalkExampleExportsToValidGlbAndFbx) {
  ZOO_REQUIRE_ZOO_MESH("bear");
  test::TempDir dir;
  const std::string project = source("examples/zoo/bear_walk.zoo");
  ASSERT_TRUE(fs::exists(project));
  const AnimationClip clip = *load_project(project).animation;
  EXPECT_EQ(clip.fps, 24);
  EXPECT_EQ(clip.frame_count(), 24);
  for (const char* j : {"foot.L", "foot.R", "hand.L", "hand.R", "pelvis", "head"})
    EXPECT_NE(clip.find_joint(j), nullptr) << j;
  auto r = run_cli("export " + project + " -o " + dir.file("bear_walk.glb"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_cli("export " + project + " -o " + dir.file("bear_walk.fbx"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test::read_file(dir.file("bear_walk.fbx")).substr(0, 18), "Kaydara FBX Binary");
  // The Khronos validator, when setup installed it.
  if (fs::exists(source("tools/node_modules/gltf-validator")) && test::run_command("node --version").exit_code == 0) {
    r = test::run_command("node " + source("tests/interop/validate_gltf.mjs") + " " + dir.file("bear_walk.glb"));
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  } else {
    std::cout << "note: gltf-validator not installed; skipped the validator check\n";
  }
}

}  // namespace
}  // namespace zoo
