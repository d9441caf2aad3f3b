// The .zoo project file and its weights sidecar: round trips of every field, relative mesh paths, saves refused
// before writing, clear errors for damaged files, stale weights, and the Rig bridge (atomic saves under
// injected faults: project_save_test.cpp).
#include "zoo/project.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/test_support.h"
#include "zoo/animation_clip.h"
#include "zoo/error.h"
#include "zoo/mesh_io.h"
#include "zoo/primitives.h"
#include "zoo/rig.h"

namespace zoo {
namespace {

namespace fs = std::filesystem;
using test::read_file;
using test::TempDir;
using test::write_file;

// A tube along +Z (0..2) with a chain of three bones and a side branch: small, fast to rig, and with a
// non-trivial skeleton (a branch, a name with a space and one with non-ASCII letters).
Skeleton tube_skeleton() {
  std::vector<Joint> js(5);
  js[0] = {"starting point", Vec3(0, 0, 0.1), -1};
  js[1] = {"spine.001", Vec3(0, 0, 0.7), 0};
  js[2] = {"spine.002", Vec3(0, 0, 1.3), 1};
  js[3] = {"kopf-ü", Vec3(0, 0, 1.9), 2};
  js[4] = {"side", Vec3(0.12, 0, 1.0), 1};
  return Skeleton(js);
}

Mesh tube_mesh() { return make_cylinder(0.2, 2.0, 20, 12); }

struct Fixture {
  TempDir dir;
  std::string mesh_path, project_path;
  Rig rig;
  Fixture() {
    fs::create_directories(dir.path() / "meshes");
    fs::create_directories(dir.path() / "projects");
    mesh_path = (dir.path() / "meshes" / "tube.off").string();
    project_path = (dir.path() / "projects" / "tube.zoo").string();
    write_mesh(mesh_path, tube_mesh());
    rig = Rig::build(read_mesh(mesh_path), tube_skeleton());
  }
};

// Every field set to something other than its default.
Project full_project(const Fixture& f) {
  Project p = project_from_rig(f.rig, f.mesh_path, UpAxis::Z, 0.01);
  p.pseudo_delta = 0.05;
  p.bone_delta["spine.002"] = 0.07;
  p.bone_delta["side"] = 0.03;
  p.pseudo_offsets[7] = Vec3(0.01, -0.02, 0.5e-3);
  p.pseudo_offsets[12] = Vec3(0, 0, 1e-17);
  p.skinning = SkinningMethod::DualQuaternion;
  p.iterations = 7;
  p.arap_energy = ArapEnergy::Spokes;
  p.refine_surface = true;
  p.refine_iterations = 4;
  p.handles.push_back({"kopf-ü", -1, Vec3(0.3, 0.1, 1.8)});
  p.handles.push_back({"starting point", -1, std::nullopt});
  p.handles.push_back({"", 9, Vec3(0.1, 0.2, 0.3)});
  AnimationClip clip;
  clip.fps = 30;
  clip.first_frame = -2;
  clip.last_frame = 48;
  clip.tracks.push_back({"kopf-ü",
                         -1,
                         {{0, Vec3(0, 0, 1.9), Interpolation::Smooth},
                          {24, Vec3(0.3, 0.1, 1.8), Interpolation::Linear},
                          {36.5, Vec3(0.1, 1.0 / 3.0, -1e-17), Interpolation::Constant}}});
  clip.tracks.push_back({"", 9, {{2.5, Vec3(0.1, 0.2, 0.3), Interpolation::Linear}}});
  clip.tracks.push_back({"side", -1, {}});
  p.animation = clip;
  p.extra = nlohmann::json::parse(R"({"editor": {"camera": [1, 2, 3], "selected": "side"},
      "note": "grüße \u2603", "nothing": null, "flag": true, "big": 12345678901234, "tiny": 1e-300})");
  return p;
}

void expect_same_project(const Project& a, const Project& b) {
  EXPECT_EQ(a.mesh_path, b.mesh_path);
  EXPECT_EQ(a.up, b.up);
  EXPECT_EQ(a.metres_per_unit, b.metres_per_unit);
  ASSERT_EQ(a.skeleton.joint_count(), b.skeleton.joint_count());
  for (int j = 0; j < a.skeleton.joint_count(); ++j) {
    EXPECT_EQ(a.skeleton.joint(j).name, b.skeleton.joint(j).name);
    EXPECT_EQ(a.skeleton.joint(j).parent, b.skeleton.joint(j).parent);
    EXPECT_EQ(a.skeleton.joint(j).position, b.skeleton.joint(j).position) << "joint " << j;
  }
  EXPECT_EQ(a.pseudo_delta, b.pseudo_delta);
  EXPECT_EQ(a.bone_delta, b.bone_delta);
  EXPECT_EQ(a.pseudo_offsets.size(), b.pseudo_offsets.size());
  for (const auto& [v, d] : a.pseudo_offsets) {
    ASSERT_TRUE(b.pseudo_offsets.count(v)) << v;
    EXPECT_EQ(d, b.pseudo_offsets.at(v)) << v;
  }
  EXPECT_EQ(a.weights_source, b.weights_source);
  EXPECT_EQ(a.bone_heat.influences, b.bone_heat.influences);
  EXPECT_EQ(a.bone_heat.min_weight, b.bone_heat.min_weight);
  EXPECT_EQ(a.bone_heat.heat_constant, b.bone_heat.heat_constant);
  EXPECT_EQ(a.bone_heat.visibility, b.bone_heat.visibility);
  ASSERT_EQ(a.weights.has_value(), b.weights.has_value());
  if (a.weights) {
    EXPECT_EQ(a.weights->fingerprint, b.weights->fingerprint);
    EXPECT_EQ(a.weights->weights.influences, b.weights->weights.influences);
    EXPECT_EQ(a.weights->weights.bone, b.weights->weights.bone);
    EXPECT_EQ(a.weights->weights.weight, b.weights->weights.weight);  // bit for bit
  }
  EXPECT_EQ(a.skinning, b.skinning);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.arap_energy, b.arap_energy);
  EXPECT_EQ(a.refine_surface, b.refine_surface);
  EXPECT_EQ(a.refine_iterations, b.refine_iterations);
  EXPECT_EQ(a.handles, b.handles);
  EXPECT_EQ(a.animation, b.animation);
  EXPECT_EQ(a.extra, b.extra);
}

// Reads the project JSON, applies `edit`, writes it back.
void edit_json(const std::string& path, const std::function<void(nlohmann::ordered_json&)>& edit) {
  auto j = nlohmann::ordered_json::parse(read_file(path));
  edit(j);
  write_file(path, j.dump(2));
}

std::string load_error(const std::string& path, const ProjectLoadOptions& o = {}) {
  try {
    load_project(path, o);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// ------------------------------------------------------------------------------------------- round trip

TEST(Project, RoundTripKeepsEveryField) {
  Fixture f;
  const Project p = full_project(f);
  save_project(f.project_path, p);
  ASSERT_EQ(weights_sidecar_files(f.project_path).size(), 1u);
  ProjectLoadReport rep;
  const Project q = load_project(f.project_path, {}, &rep);
  EXPECT_TRUE(rep.warnings.empty()) << rep.warnings.front();
  expect_same_project(p, q);
  // Unknown keys survive load -> save -> load unchanged (numbers, unicode, null, nesting).
  EXPECT_EQ(q.extra["note"], "grüße \u2603");
  EXPECT_EQ(q.extra["big"].get<long long>(), 12345678901234);
  EXPECT_EQ(q.extra["tiny"].get<double>(), 1e-300);
  EXPECT_TRUE(q.extra.contains("nothing") && q.extra["nothing"].is_null());
  // Stable: saving what was loaded writes the identical bytes.
  const std::string first = read_file(f.project_path);
  save_project(f.project_path, q);
  EXPECT_EQ(read_file(f.project_path), first);
}

TEST(Project, FileIsVersionedReadableJson) {
  Fixture f;
  save_project(f.project_path, full_project(f));
  const std::string text = read_file(f.project_path);
  const auto j = nlohmann::ordered_json::parse(text);
  EXPECT_EQ(j["format"], "zooworld-project");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j.begin().key(), "format");  // fixed key order, format first
  EXPECT_EQ(j["up"], "Z");
  EXPECT_EQ(j["skinning"], "dqs");
  EXPECT_EQ(j["skeleton"]["joints"][1]["parent"], "starting point");
  EXPECT_TRUE(j["skeleton"]["joints"][0]["parent"].is_null());
  EXPECT_EQ(j["pseudo_mesh"]["bone_delta"]["side"], 0.03);
  EXPECT_EQ(j["weights"]["cache"], "tube.zoo." + j["weights"]["cache_checksum"].get<std::string>() + ".weights");
  EXPECT_EQ(j["handles"][2]["pseudo_vertex"], 9);
  EXPECT_EQ(j["editor"]["selected"], "side");  // unknown keys kept
  EXPECT_EQ(j["animation"]["fps"], 30);        // the clip in its JSON form (zoo/animation_json.h)
  EXPECT_EQ(j["animation"]["tracks"][0]["joint"], "kopf-ü");
  EXPECT_EQ(j["animation"]["tracks"][1]["pseudo_vertex"], 9);
  EXPECT_EQ(j["animation"]["tracks"][0]["keys"][1]["interpolation"], "linear");
  // One joint per line: human-readable.
  EXPECT_NE(text.find("{\"name\": \"spine.001\", \"position\": [0.0, 0.0, 0.7], \"parent\": \"starting point\"}"),
            std::string::npos)
      << text;
}

// Any signed up axis: a mesh lying upside down (the zoo pig: legs along +Y) is "-Y" up; lower case is read too.
TEST(Project, EverySignedUpAxisRoundTrips) {
  Fixture f;
  for (UpAxis up : {UpAxis::Y, UpAxis::Z, UpAxis::NegY, UpAxis::NegZ, UpAxis::X, UpAxis::NegX}) {
    Project p = project_from_rig(f.rig, f.mesh_path, up);
    save_project(f.project_path, p);
    EXPECT_EQ(load_project(f.project_path).up, up) << up_axis_name(up);
    // The rotation exporters apply takes that axis to +Y and is proper.
    const Eigen::Matrix3d R = rotation_to_y_up(up);
    EXPECT_LT((R * up_vector(up) - Vec3::UnitY()).norm(), 1e-15) << up_axis_name(up);
    EXPECT_LT((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
  }
  auto j = nlohmann::json::parse(read_file(f.project_path));
  j["up"] = "-y";
  write_file(f.project_path, j.dump());
  EXPECT_EQ(load_project(f.project_path).up, UpAxis::NegY);
  j["up"] = "down";
  write_file(f.project_path, j.dump());
  try {
    load_project(f.project_path);
    ADD_FAILURE() << "an unknown up axis was read";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("/up"), std::string::npos) << e.what();
  }
}

TEST(Project, DefaultsRoundTrip) {
  Fixture f;
  const Project p = project_from_rig(f.rig, f.mesh_path);
  save_project(f.project_path, p);
  const Project q = load_project(f.project_path);
  expect_same_project(p, q);
  EXPECT_EQ(nlohmann::json::parse(read_file(f.project_path))["pseudo_mesh"]["delta"], "auto");
  EXPECT_FALSE(q.animation.has_value());
  EXPECT_TRUE(nlohmann::json::parse(read_file(f.project_path))["animation"].is_null());
}

TEST(Project, MeshPathIsStoredRelativeToTheProjectFolder) {
  Fixture f;
  save_project(f.project_path, full_project(f));
  const auto j = nlohmann::json::parse(read_file(f.project_path));
  EXPECT_EQ(j["mesh"], "../meshes/tube.off");
  // Moving the whole folder keeps the project working.
  const fs::path moved = f.dir.path() / "moved" / "elsewhere";
  fs::create_directories(moved);
  fs::copy(f.dir.path() / "meshes", moved / "meshes", fs::copy_options::recursive);
  fs::copy(f.dir.path() / "projects", moved / "projects", fs::copy_options::recursive);
  const Project q = load_project((moved / "projects" / "tube.zoo").string());
  EXPECT_EQ(fs::path(q.mesh_path), (moved / "meshes" / "tube.off").lexically_normal());
  EXPECT_TRUE(fs::path(q.mesh_path).is_absolute());
  ASSERT_TRUE(q.weights);
  // A project beside its mesh stores just the file name.
  Project p = full_project(f);
  const std::string beside = (f.dir.path() / "meshes" / "beside.zoo").string();
  save_project(beside, p);
  EXPECT_EQ(nlohmann::json::parse(read_file(beside))["mesh"], "tube.off");
  EXPECT_EQ(load_project(beside).mesh_path, fs::path(f.mesh_path).lexically_normal().string());
}

TEST(Project, RigFromProjectRestoresRigAndPose) {
  Fixture f;
  Rig& rig = f.rig;
  // A posed rig: two joint handles and one ring vertex, moved.
  const Skeleton& sk = rig.skeleton();
  rig.set_handles({sk.find("starting point"), sk.find("kopf-ü"), 9});
  Points targets = rig.handle_positions();
  targets.row(1) += Eigen::RowVector3d(0.4, 0.1, -0.2);
  targets.row(2) += Eigen::RowVector3d(0.0, 0.05, 0.0);
  rig.pose(targets, 100);
  const Project p = project_from_rig(rig, f.mesh_path);
  ASSERT_EQ(p.handles.size(), 3u);
  EXPECT_EQ(p.handles[0].joint, "starting point");
  EXPECT_FALSE(p.handles[0].target.has_value());  // did not move
  EXPECT_EQ(p.handles[1].joint, "kopf-ü");
  ASSERT_TRUE(p.handles[1].target.has_value());
  EXPECT_EQ(p.handles[2].pseudo_vertex, 9);
  save_project(f.project_path, p);

  RigFromProjectReport rep;
  const Rig back = rig_from_project(load_project(f.project_path), {}, {}, &rep);
  EXPECT_FALSE(rep.weights_recomputed) << rep.stale_reason;
  EXPECT_EQ(back.handles(), rig.handles());
  EXPECT_EQ(back.weights().weight, rig.weights().weight);
  EXPECT_LT((back.posed_surface() - rig.posed_surface()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((back.posed_joints() - rig.posed_joints()).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Project, HandEditsMovePseudoVertices) {
  Fixture f;
  Project p = project_from_rig(f.rig, f.mesh_path);
  p.pseudo_offsets[8] = Vec3(0.0, 0.03, 0.0);
  const PseudoMesh built = build_pseudo_mesh(p.skeleton);
  const PseudoMesh edited = pseudo_mesh_from_project(p);
  EXPECT_NEAR((edited.mesh.V.row(8) - built.mesh.V.row(8)).norm(), 0.03, 1e-15);
  EXPECT_EQ((edited.mesh.V.bottomRows(edited.mesh.V.rows() - 9) - built.mesh.V.bottomRows(built.mesh.V.rows() - 9))
                .cwiseAbs()
                .maxCoeff(),
            0.0);
  save_project(f.project_path, p);
  const Rig r = rig_from_project(load_project(f.project_path));
  EXPECT_EQ(r.pseudo_mesh().mesh.V.row(8), edited.mesh.V.row(8));
  // And back: the rig's edits are found again.
  EXPECT_EQ(project_from_rig(r, f.mesh_path).pseudo_offsets, p.pseudo_offsets);
  // An edit of a vertex the pseudo mesh does not have is refused on save and on load.
  p.pseudo_offsets[100000] = Vec3(0, 0, 1);
  EXPECT_THROW(save_project(f.project_path, p), InvalidInput);
  edit_json(f.project_path, [](auto& j) {
    j["pseudo_mesh"]["vertex_offsets"] = {{{"vertex", 5000}, {"offset", {0, 0, 1}}}};
  });
  EXPECT_NE(load_error(f.project_path).find("/pseudo_mesh/vertex_offsets/0/vertex: pseudo vertex 5000 does not exist"),
            std::string::npos)
      << load_error(f.project_path);
}

// ------------------------------------------------------------------------------------- refused saves

// (Fault injection at every step of a save: project_save_test.cpp.)

TEST(ProjectAtomicSave, InvalidClipIsRefusedBeforeWriting) {
  Fixture f;
  Project p = full_project(f);
  p.animation->tracks[0].keys[1].frame = 0;  // two keys at frame 0
  try {
    save_project(f.project_path, p);
    ADD_FAILURE() << "saved an invalid clip";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("/tracks/0/keys/1/frame"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(f.project_path));
  EXPECT_TRUE(weights_sidecar_files(f.project_path).empty());
}

TEST(ProjectAtomicSave, NonUtf8NameIsRefusedBeforeWriting) {
  Fixture f;
  Project p = full_project(f);
  std::vector<Joint> js = p.skeleton.joints();
  js[4].name = "bad\xff";
  p.skeleton = Skeleton(js);
  p.bone_delta.erase("side");
  p.weights.reset();
  EXPECT_THROW(save_project(f.project_path, p), InvalidInput);
  EXPECT_FALSE(fs::exists(f.project_path));
}

// ------------------------------------------------------------------------------------------- bad files

struct BadFiles : ::testing::Test {
  Fixture f;
  std::string path;
  void SetUp() override {
    save_project(f.project_path, full_project(f));
    path = f.project_path;
  }
  std::string error_after(const std::function<void(nlohmann::ordered_json&)>& edit) {
    const std::string original = read_file(path);
    edit_json(path, edit);
    const std::string e = load_error(path);
    write_file(path, original);
    return e;
  }
};

TEST_F(BadFiles, WrongTypeNamesTheJsonPath) {
  EXPECT_EQ(error_after([](auto& j) { j["skeleton"]["joints"][3]["position"] = "abc"; }),
            path + ": /skeleton/joints/3/position: expected an array of 3 numbers, found \"abc\"");
  EXPECT_EQ(error_after([](auto& j) {
              j["skeleton"]["joints"][1]["position"] = {1, 2};
            }),
            path + ": /skeleton/joints/1/position: expected an array of 3 numbers, found [1,2]");
  EXPECT_EQ(error_after([](auto& j) { j["metres_per_unit"] = -2; }),
            path + ": /metres_per_unit: expected a positive number, found -2");
  EXPECT_EQ(error_after([](auto& j) { j["weights"]["influences"] = 12; }),
            path + ": /weights/influences: expected a whole number in 1..8, found 12");
  EXPECT_EQ(error_after([](auto& j) { j["skinning"] = "linear"; }),
            path + ": /skinning: expected \"lbs\" or \"dqs\", found \"linear\"");
  EXPECT_EQ(error_after([](auto& j) { j["up"] = 1; }),
            path + ": /up: expected \"Y\", \"Z\", \"-Y\", \"-Z\", \"X\" or \"-X\", found 1");
  EXPECT_EQ(error_after([](auto& j) { j["skeleton"]["joints"] = {}; }),
            path + ": /skeleton/joints: expected an array of joints, found null");
  EXPECT_EQ(error_after([](auto& j) {
              j["handles"][0]["target"] = {0, "x", 0};
            }),
            path + ": /handles/0/target: expected an array of 3 numbers, found [0,\"x\",0]");
  EXPECT_EQ(error_after([](auto& j) { j["pseudo_mesh"]["delta"] = "big"; }),
            path + ": /pseudo_mesh/delta: expected a positive number or \"auto\", found \"big\"");
  EXPECT_EQ(error_after([](auto& j) {
              j["refine"] = {{"enabled", 1}};
            }),
            path + ": /refine/enabled: expected true or false, found 1");
  EXPECT_EQ(error_after([](auto& j) {
              j["refine"] = {{"enabled", true}, {"iterations", 0}};
            }),
            path + ": /refine/iterations: expected a whole number in 1..100000, found 0");
}

// The project's refinement setting reaches the rig (RigOptions::refine_iterations) and comes back from it.
TEST(Project, RefineSettingDrivesTheRig) {
  Fixture f;
  Project p = project_from_rig(f.rig, f.mesh_path);
  EXPECT_FALSE(p.refine_surface);
  EXPECT_EQ(rig_options_from_project(p).refine_iterations, 0);
  p.refine_surface = true;
  p.refine_iterations = 3;
  EXPECT_EQ(rig_options_from_project(p).refine_iterations, 3);
  p.refine_surface = false;  // off keeps the count for the next time it is switched on
  EXPECT_EQ(rig_options_from_project(p).refine_iterations, 0);
  f.rig.set_refine_iterations(6);
  const Project q = project_from_rig(f.rig, f.mesh_path);
  EXPECT_TRUE(q.refine_surface);
  EXPECT_EQ(q.refine_iterations, 6);
}

TEST_F(BadFiles, BadAnimationNamesTheJsonPath) {
  EXPECT_EQ(error_after([](auto& j) { j["animation"]["fps"] = "x"; }),
            path + ": /animation/fps: expected a number, found \"x\"");
  EXPECT_EQ(error_after([](auto& j) {
              j["animation"]["tracks"][0]["keys"][1]["position"] = {1, 2};
            }),
            path + ": /animation/tracks/0/keys/1/position: expected an array of 3 numbers, found [1,2]");
  EXPECT_EQ(error_after([](auto& j) { j["animation"]["tracks"][2]["joint"] = "kopf-ü"; }),
            path + ": /animation/tracks/2: a second track for joint 'kopf-ü'");
  EXPECT_EQ(error_after([](auto& j) { j["animation"] = {1}; }), path + ": /animation: expected an object, found [1]");
}

TEST_F(BadFiles, MissingFieldsAndBadReferences) {
  EXPECT_EQ(error_after([](auto& j) { j.erase("up"); }), path + ": /: missing field \"up\"");
  EXPECT_EQ(error_after([](auto& j) { j["skeleton"]["joints"][2].erase("parent"); }),
            path + ": /skeleton/joints/2: missing field \"parent\"");
  EXPECT_EQ(error_after([](auto& j) { j["skeleton"]["joints"][2]["parent"] = "spine.999"; }),
            path + ": /skeleton/joints/2/parent: no joint is named \"spine.999\"");
  EXPECT_EQ(error_after([](auto& j) { j["skeleton"]["joints"][2]["name"] = "spine.001"; }),
            path + ": /skeleton/joints/2/name: joint name \"spine.001\" is used twice (also /skeleton/joints/1)");
  EXPECT_NE(error_after([](auto& j) {
              j["skeleton"]["joints"][0]["parent"] = "side";
            }).find(path + ": /skeleton: skeleton: no root joint"),
            std::string::npos);
  EXPECT_EQ(error_after([](auto& j) { j["handles"][0]["joint"] = "hed"; }),
            path + ": /handles/0/joint: no joint is named \"hed\"");
  EXPECT_EQ(error_after([](auto& j) { j["handles"][1] = j["handles"][0]; }),
            path + ": /handles/1: the same handle as /handles/0");
  EXPECT_EQ(error_after([](auto& j) { j["pseudo_mesh"]["bone_delta"]["starting point"] = 0.1; }),
            path + ": /pseudo_mesh/bone_delta/starting point: \"starting point\" is the root: no bone ends there");
  EXPECT_EQ(error_after([](auto& j) { j["handles"][2]["pseudo_vertex"] = 2; }),
            path +
                ": /handles/2/pseudo_vertex: pseudo vertex 2 is the centre of joint \"spine.002\"; name the joint "
                "instead");
}

TEST_F(BadFiles, FormatAndVersion) {
  EXPECT_EQ(error_after([](auto& j) { j["version"] = 7; }),
            path + ": /version: written by a newer ZooWorld (version 7; this one reads 1)");
  EXPECT_EQ(error_after([](auto& j) { j["version"] = "1"; }),
            path + ": /version: expected a whole number in 1..1000000000, found \"1\"");
  EXPECT_EQ(error_after([](auto& j) { j["version"] = 0; }),
            path + ": /version: expected a whole number in 1..1000000000, found 0");
  EXPECT_EQ(error_after([](auto& j) { j.erase("version"); }), path + ": /: missing field \"version\"");
  EXPECT_EQ(error_after([](auto& j) { j["format"] = "blender"; }),
            path + ": /format: expected \"zooworld-project\", found \"blender\"");
  EXPECT_EQ(error_after([](auto& j) { j.erase("format"); }),
            path + ": /: not a ZooWorld project: missing field \"format\" (expected \"zooworld-project\")");
  write_file(path, "[1, 2, 3]");
  EXPECT_EQ(load_error(path), path + ": /: expected a ZooWorld project (a JSON object), found [1,2,3]");
  write_file(path, "");
  EXPECT_EQ(load_error(path), path + ": empty file, not a ZooWorld project");
}

TEST_F(BadFiles, CorruptAndTruncatedJsonGiveLineAndColumn) {
  const std::string text = read_file(path);
  // Truncated in the middle.
  write_file(path, text.substr(0, text.size() / 2));
  std::string e = load_error(path);
  EXPECT_NE(e.find("not valid JSON"), std::string::npos) << e;
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;
  EXPECT_EQ(e.rfind(path + ":", 0), 0u) << e;
  // A broken token on a known line: line 4 is `  "mesh": ...`.
  std::string broken = text;
  const size_t at = broken.find("\"mesh\"");
  broken.insert(at, "@");
  write_file(path, broken);
  e = load_error(path);
  EXPECT_EQ(e.rfind(path + ":4: column 3: not valid JSON", 0), 0u) << e;
  // Garbage (a mesh file opened as a project).
  write_file(path, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  e = load_error(path);
  EXPECT_EQ(e.rfind(path + ":1: column ", 0), 0u) << e;
  // Missing file.
  EXPECT_THROW(load_project((f.dir.path() / "absent.zoo").string()), IoError);
}

TEST_F(BadFiles, MissingMeshFileNamesTheResolvedPath) {
  fs::remove(f.mesh_path);
  const std::string e = load_error(path);
  EXPECT_NE(e.find("the mesh file " + fs::path(f.mesh_path).lexically_normal().string() + " does not exist"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("relative to the project's folder"), std::string::npos) << e;
  ProjectLoadOptions o;
  o.require_mesh_file = false;
  EXPECT_EQ(load_project(path, o).mesh_path, fs::path(f.mesh_path).lexically_normal().string());
}

// ---------------------------------------------------------------------------------------------- sidecar

TEST_F(BadFiles, DamagedSidecarIsAnErrorNamingIt) {
  const std::string sp = weights_sidecar_files(path).at(0);
  const std::string good = read_file(sp);
  auto error_with = [&](const std::string& bytes) {
    write_file(sp, bytes);
    const std::string e = load_error(path);
    write_file(sp, good);
    return e;
  };
  std::string e = error_with(good.substr(0, good.size() - 100));
  EXPECT_EQ(e.rfind(sp + ": truncated: ", 0), 0u) << e;
  e = error_with(good.substr(0, 20));
  EXPECT_EQ(e.rfind(sp + ": truncated: 20 bytes", 0), 0u) << e;
  std::string flipped = good;
  flipped[flipped.size() / 2] ^= 0x10;
  e = error_with(flipped);
  EXPECT_EQ(e.rfind(sp + ": corrupt: checksum mismatch", 0), 0u) << e;
  e = error_with("garbage that is no weights file at all");
  EXPECT_EQ(e, sp + ": not a ZooWorld weights cache (wrong magic)");
  e = error_with(good + "xx");
  EXPECT_NE(e.find("2 unexpected bytes after the end"), std::string::npos) << e;
  std::string newer = good;
  newer[8] = 9;
  e = error_with(newer);
  EXPECT_EQ(e, sp + ": written by a newer ZooWorld (weights cache version 9; this one reads 1)");
  // Tolerated on request: the weights are dropped with a warning.
  write_file(sp, flipped);
  ProjectLoadOptions o;
  o.ignore_damaged_weights = true;
  ProjectLoadReport rep;
  const Project q = load_project(path, o, &rep);
  EXPECT_FALSE(q.weights.has_value());
  ASSERT_EQ(rep.warnings.size(), 1u);
  EXPECT_NE(rep.warnings[0].find("checksum mismatch"), std::string::npos);
}

TEST_F(BadFiles, MissingSidecarMeansRecompute) {
  fs::remove(weights_sidecar_files(path).at(0));
  ProjectLoadReport rep;
  const Project q = load_project(path, {}, &rep);
  EXPECT_FALSE(q.weights.has_value());
  ASSERT_EQ(rep.warnings.size(), 1u);
  EXPECT_NE(rep.warnings[0].find("missing"), std::string::npos);
  EXPECT_EQ(stale_weights_reason(q, read_mesh(q.mesh_path)), "no weights are cached");
}

TEST(ProjectSidecar, RoundTripAndFingerprint) {
  Fixture f;
  const std::string sp = (f.dir.path() / "w.weights").string();
  CachedWeights cw;
  cw.weights = f.rig.weights();
  cw.fingerprint = weights_fingerprint(f.rig.surface(), f.rig.skeleton(), WeightsSource::BoneHeat, {});
  std::uint64_t c1 = write_weights_sidecar(sp, cw), c2 = 0;
  const CachedWeights back = read_weights_sidecar(sp, &c2);
  EXPECT_EQ(c1, c2);
  EXPECT_EQ(back.fingerprint, cw.fingerprint);
  EXPECT_EQ(back.weights.bone, cw.weights.bone);
  EXPECT_EQ(back.weights.weight, cw.weights.weight);
  const size_t expected = 48 + static_cast<size_t>(cw.weights.vertex_count()) * cw.weights.influences * 12 + 8;
  EXPECT_EQ(fs::file_size(sp), expected);
  EXPECT_EQ(read_file(sp).substr(0, 8), "ZOOWGHTS");
  // The fingerprint sees every change that makes weights invalid.
  Mesh m = f.rig.surface();
  const std::uint64_t h = mesh_fingerprint_hash(m);
  m.V(5, 1) += 1e-12;
  EXPECT_NE(mesh_fingerprint_hash(m), h);
  m = f.rig.surface();
  std::swap(m.F(0, 0), m.F(0, 1));
  EXPECT_NE(mesh_fingerprint_hash(m), h);
  const Skeleton& s = f.rig.skeleton();
  Points P = s.positions();
  P(2, 2) += 1e-9;
  EXPECT_NE(skeleton_fingerprint_hash(s.with_positions(P)), skeleton_fingerprint_hash(s));
  BoneHeatOptions o;
  o.influences = 3;
  EXPECT_NE(weights_settings_hash(WeightsSource::BoneHeat, o), weights_settings_hash(WeightsSource::BoneHeat, {}));
  EXPECT_NE(weights_settings_hash(WeightsSource::Imported, {}), weights_settings_hash(WeightsSource::BoneHeat, {}));
  // Invalid weights are never written.
  CachedWeights bad = cw;
  bad.weights.weight(3, 0) = std::nan("");
  EXPECT_THROW(write_weights_sidecar(sp, bad), InvalidInput);
  EXPECT_EQ(read_weights_sidecar(sp).weights.weight, cw.weights.weight);
}

TEST(ProjectStale, ChangedMeshIsDetected) {
  Fixture f;
  save_project(f.project_path, full_project(f));
  Mesh m = read_mesh(f.mesh_path);
  m.V(10, 0) += 0.01;
  write_mesh(f.mesh_path, m);
  const Project q = load_project(f.project_path);
  ASSERT_TRUE(q.weights.has_value());  // loaded, but stale for this mesh
  const std::string why = stale_weights_reason(q, m);
  EXPECT_NE(why.find("changed since the weights were computed"), std::string::npos) << why;
  EXPECT_NE(why.find("tube.off"), std::string::npos) << why;
  RigFromProjectOptions strict;
  strict.recompute_stale_weights = false;
  try {
    rig_from_project(q, {}, strict);
    ADD_FAILURE() << "stale weights were used";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("changed since the weights were computed"), std::string::npos) << e.what();
  }
  RigFromProjectReport rep;
  const Rig r = rig_from_project(q, {}, {}, &rep);
  EXPECT_TRUE(rep.weights_recomputed);
  EXPECT_EQ(rep.stale_reason, why);
  validate_skin_weights(r.weights(), m.vertex_count(), r.skeleton().bone_count());
  // Fewer vertices: named.
  Mesh fewer = make_cylinder(0.2, 2.0, 10, 12);
  EXPECT_NE(stale_weights_reason(q, fewer).find("for 254 vertices, the mesh has 134"), std::string::npos)
      << stale_weights_reason(q, fewer);
}

TEST(ProjectStale, ChangedSkeletonOrSettingsAreDetected) {
  Fixture f;
  save_project(f.project_path, full_project(f));
  edit_json(f.project_path, [](auto& j) { j["skeleton"]["joints"][4]["position"] = {0.1, 0.0, 1.0}; });
  ProjectLoadReport rep;
  Project q = load_project(f.project_path, {}, &rep);
  ASSERT_EQ(rep.warnings.size(), 1u);
  EXPECT_NE(rep.warnings[0].find("stale: the skeleton changed"), std::string::npos) << rep.warnings[0];
  EXPECT_EQ(stale_weights_reason(q, read_mesh(q.mesh_path)), "the skeleton changed since the weights were computed");
  save_project(f.project_path, full_project(f));
  q = load_project(f.project_path);
  EXPECT_EQ(stale_weights_reason(q, read_mesh(q.mesh_path)), "");
  q.bone_heat.heat_constant = 2;
  EXPECT_NE(stale_weights_reason(q, read_mesh(q.mesh_path)).find("weight settings"), std::string::npos);
}

TEST(Project, ImportedWeightsKeepTheirSource) {
  Fixture f;
  Project p = project_from_rig(f.rig, f.mesh_path);
  SkinWeights w = f.rig.weights();
  // Everything on the first bone: clearly not bone heat.
  w.bone.setZero();
  w.weight.setZero();
  w.weight.col(0).setOnes();
  set_project_weights(p, w, WeightsSource::Imported, f.rig.surface());
  save_project(f.project_path, p);
  const Project q = load_project(f.project_path);
  EXPECT_EQ(q.weights_source, WeightsSource::Imported);
  EXPECT_EQ(stale_weights_reason(q, f.rig.surface()), "");
  const Rig r = rig_from_project(q);
  EXPECT_EQ(r.weights().weight, w.weight);
  // Weights that do not fit the mesh are refused.
  SkinWeights short_w = w;
  short_w.weight.conservativeResize(10, Eigen::NoChange);
  short_w.bone.conservativeResize(10, Eigen::NoChange);
  EXPECT_THROW(set_project_weights(p, short_w, WeightsSource::Imported, f.rig.surface()), InvalidInput);
}

}  // namespace
}  // namespace zoo
