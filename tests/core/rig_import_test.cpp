// Import of rigged assets (zoo/rig_import.h): ZooWorld's own glTF and FBX exports come back with the same
// skeleton, weights and motion; the project of an import poses; bad files are clear errors.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstring>
#include <limits>
#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <filesystem>
#include <functional>

#include "support/test_support.h"
#include "support/tube_rig.h"
#include "zoo/animation_bake.h"
#include "zoo/error.h"
#include "zoo/export_project.h"
#include "zoo/export_scene.h"
#include "zoo/mesh_io.h"
#include "zoo/project.h"
#include "zoo/pseudo_mesh.h"
#include "zoo/rig.h"
#include "zoo/rig_import.h"

namespace zoo {
namespace {

const std::string kBearWalk = std::string(ZOO_SOURCE_DIR) + "/examples/zoo/bear_walk.zoo";

double diagonal(const Points& V) { return (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm(); }

/// Largest distance between corresponding rows, over the diagonal of a.
double relative_gap(const Points& a, const Points& b) {
  EXPECT_EQ(a.rows(), b.rows());
  if (a.rows() != b.rows()) return 1e300;
  return (a - b).rowwise().norm().maxCoeff() / diagonal(a);
}

/// For every vertex of `got`, the vertex of `want` at the same place (files hold float32; FBX readers list the
/// vertices in corner order, so an FBX import numbers them in another order); -1 where there is none.
std::vector<int> correspondence(const Points& want, const Points& got) {
  std::map<std::array<float, 3>, int> at;
  for (Eigen::Index v = 0; v < want.rows(); ++v)
    at.emplace(std::array<float, 3>{float(want(v, 0)), float(want(v, 1)), float(want(v, 2))}, static_cast<int>(v));
  std::vector<int> out;
  for (Eigen::Index v = 0; v < got.rows(); ++v) {
    const auto it = at.find({float(got(v, 0)), float(got(v, 1)), float(got(v, 2))});
    out.push_back(it == at.end() ? -1 : it->second);
  }
  return out;
}

/// Rows of `P` moved to their places in the other numbering (row i goes to row to[i]).
template <class M>
M reordered(const M& P, const std::vector<int>& to) {
  M out(P.rows(), P.cols());
  for (size_t i = 0; i < to.size(); ++i) out.row(to[i]) = P.row(static_cast<Eigen::Index>(i));
  return out;
}

/// Linear blend skinning of `surface` with per-bone transforms (rest -> posed).
Points lbs(const Points& V, const SkinWeights& w, const std::vector<Eigen::Isometry3d>& T) {
  Points out = Points::Zero(V.rows(), 3);
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    for (int k = 0; k < w.influences; ++k)
      if (w.weight(v, k) > 0)
        out.row(v) +=
            w.weight(v, k) * (T[static_cast<size_t>(w.bone(v, k))] * Eigen::Vector3d(V.row(v).transpose())).transpose();
  return out;
}

/// The bear walk: its rig, its baked clip (bones and surfaces, as `pose --frame` gives them), and its exports.
struct BearWalk {
  test::TempDir dir;
  Project project = load_project(kBearWalk);
  Rig rig = rig_from_project(project, {}, RigFromProjectOptions{false, 100});
  BakedClip baked;
  ExportScene scene;
  BearWalk() {
    BakeOptions bo;
    bo.keep_surfaces = true;
    baked = bake(rig, *project.animation, bo);
    scene = make_export_scene(rig, baked.frames, baked.fps, baked.first_frame, project.up, project.metres_per_unit,
                              "bear_walk", false);
  }
  std::string exported(ExportFormat f) {
    ExportOptions o;
    o.format = f;
    o.path = dir.file(std::string("bear_walk.") + export_format_extension(f));
    export_project_animation(project, kBearWalk, o);
    return o.path;
  }
};

BearWalk& bear() {
  static BearWalk b;
  return b;
}

void expect_round_trip(const std::string& file) {
  BearWalk& b = bear();
  const RigImport in = import_rigged(file);
  SCOPED_TRACE(file);
  // The skeleton: names, order, parents, rest positions (files hold float32).
  const Skeleton& want = b.rig.skeleton();
  const double diag = diagonal(b.rig.surface().V);
  ASSERT_EQ(in.skeleton.joint_count(), want.joint_count());
  EXPECT_EQ(in.report.connector_bones, 0);
  EXPECT_EQ(in.report.guessed_tails, 0);
  for (int j = 0; j < want.joint_count(); ++j) {
    EXPECT_EQ(in.skeleton.joint(j).name, want.joint(j).name);
    EXPECT_EQ(in.skeleton.joint(j).parent, want.joint(j).parent) << want.joint(j).name;
    EXPECT_LE((in.skeleton.joint(j).position - want.joint(j).position).norm(), 1e-6 * diag) << want.joint(j).name;
  }
  // The surface, vertex for vertex (in the original's numbering), and the weights within 1e-6.
  ASSERT_EQ(in.surface.V.rows(), b.rig.surface().V.rows());
  const std::vector<int> to = correspondence(b.rig.surface().V, in.surface.V);
  ASSERT_EQ(std::count(to.begin(), to.end(), -1), 0);
  ASSERT_EQ(std::set<int>(to.begin(), to.end()).size(), to.size());
  Triangles F = in.surface.F;
  for (Eigen::Index i = 0; i < F.size(); ++i) F.data()[i] = to[static_cast<size_t>(F.data()[i])];
  EXPECT_EQ(F, b.rig.surface().F);
  EXPECT_LE(relative_gap(b.rig.surface().V, reordered(in.surface.V, to)), 1e-6);
  const int nb = want.bone_count();
  const Eigen::MatrixXd dw = skin_weights_to_dense(b.rig.weights(), nb);
  const Eigen::MatrixXd di = reordered<Eigen::MatrixXd>(skin_weights_to_dense(in.weights, nb), to);
  EXPECT_LE((dw - di).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_EQ(in.up, b.project.up);
  EXPECT_DOUBLE_EQ(in.metres_per_unit, b.project.metres_per_unit);
  // The motion: every frame of the file, skinned, is the original's baked pose within 1e-5 of the diagonal.
  ASSERT_TRUE(in.clip.has_value());
  EXPECT_EQ(in.clip->first_frame, b.baked.first_frame);
  EXPECT_EQ(in.clip->frame_count(), b.baked.frame_count());
  EXPECT_DOUBLE_EQ(in.clip->fps, b.project.animation->fps);
  ASSERT_EQ(static_cast<int>(in.frames.size()), b.baked.frame_count());
  for (int k = 0; k < b.baked.frame_count(); ++k) {
    const Points want_k = skin_frame_lbs(b.scene, k);
    const Points got = reordered<Points>(lbs(in.surface.V, in.weights, in.frames[static_cast<size_t>(k)]), to);
    EXPECT_LE(relative_gap(want_k, got), 1e-5) << "frame " << k;
    EXPECT_LE(relative_gap(b.baked.surfaces[static_cast<size_t>(k)], want_k), 1e-12) << "the project skins by LBS";
  }
  // Every joint is keyed at every frame, where the file's bones put it.
  ASSERT_EQ(static_cast<int>(in.clip->tracks.size()), want.joint_count());
  for (const AnimationTrack& t : in.clip->tracks) EXPECT_EQ(static_cast<int>(t.keys.size()), b.baked.frame_count());
}

TEST(RigImport, OwnGlbRoundTrip) { expect_round_trip(bear().exported(ExportFormat::Glb)); }
TEST(RigImport, OwnGltfRoundTrip) { expect_round_trip(bear().exported(ExportFormat::Gltf)); }
TEST(RigImport, OwnFbxRoundTrip) { expect_round_trip(bear().exported(ExportFormat::Fbx)); }

// The project of an import poses at once: saved and loaded, its weights are used as imported (no bone heat), and
// its baked clip is the original's pose at every frame within 1e-5 of the diagonal: the clip keys every bone's
// rotation (AnimationTrack::bone_rotation_keys) and every joint's position, a rigid bone motion that bake() plays
// without the ARAP solve (animation_bake.h). `pose --frame N` (one frame baked alone) gives the same pose.
void expect_project_poses_the_motion(ExportFormat format) {
  BearWalk& b = bear();
  const std::string file = b.exported(format);
  SCOPED_TRACE(file);
  const RigImport in = import_rigged(file);
  const std::string mesh = b.dir.file("imported.off"), zoo = b.dir.file("imported.zoo");
  write_mesh(mesh, in.surface);
  save_project(zoo, project_from_import(in, mesh));
  const Project p = load_project(zoo);
  EXPECT_EQ(p.weights_source, WeightsSource::Imported);
  ASSERT_TRUE(p.animation.has_value());
  EXPECT_EQ(*p.animation, *in.clip) << "the clip survives saving and loading";
  RigFromProjectReport rr;
  Rig rig = rig_from_project(p, {}, RigFromProjectOptions{false, 100}, &rr);
  EXPECT_FALSE(rr.weights_recomputed);
  const Mesh surface = read_mesh(mesh);
  const std::vector<int> to = correspondence(b.rig.surface().V, surface.V);
  ASSERT_EQ(std::count(to.begin(), to.end(), -1), 0);
  BakeOptions bo;
  bo.keep_surfaces = true;
  const BakedClip baked = bake(rig, *p.animation, bo);
  EXPECT_EQ(baked.solves, 0) << "a rigid bone motion is not solved";
  ASSERT_EQ(baked.frame_count(), b.baked.frame_count());
  double worst = 0;
  for (int k = 0; k < baked.frame_count(); ++k) {
    const double gap = relative_gap(b.baked.surfaces[static_cast<size_t>(k)],
                                    reordered<Points>(baked.surfaces[static_cast<size_t>(k)], to));
    EXPECT_LE(gap, 1e-5) << "frame " << baked.first_frame + k;
    worst = std::max(worst, gap);
  }
  std::printf("imported project's pose vs the original's: worst %.3g of the diagonal\n", worst);
  for (int f : {baked.first_frame, baked.first_frame + baked.frame_count() / 2, baked.first_frame + 1000}) {
    const BakedClip one = bake(rig, *p.animation, f, f);  // `pose --frame f`
    const int k = std::min(f - baked.first_frame, baked.frame_count() - 1);
    EXPECT_LE(relative_gap(b.baked.surfaces[static_cast<size_t>(k)], reordered<Points>(rig.posed_surface(), to)), 1e-5)
        << "frame " << f << " alone";
    EXPECT_EQ(one.frames[0].size(), rig.bone_transforms().size());
  }
}

TEST(RigImport, ProjectPosesTheGlbMotion) { expect_project_poses_the_motion(ExportFormat::Glb); }
TEST(RigImport, ProjectPosesTheFbxMotion) { expect_project_poses_the_motion(ExportFormat::Fbx); }

// Once an edit breaks the rigid motion (a joint's key moved), the clip is posed by ARAP like any other, the edit
// shows, and the rest of the motion is still followed closely (the keys of every joint hold it).
TEST(RigImport, AnEditedImportIsPosedByArap) {
  BearWalk& b = bear();
  const RigImport in = import_rigged(b.exported(ExportFormat::Glb));
  Rig rig = Rig::assemble(in.surface, in.skeleton, build_pseudo_mesh(in.skeleton), in.weights);
  AnimationClip clip = *in.clip;
  const int foot = in.skeleton.bone(in.skeleton.bone_count() - 1).child_joint;
  AnimationTrack* t = clip.find_joint(in.skeleton.joint(foot).name);
  ASSERT_NE(t, nullptr);
  const int f = clip.first_frame + clip.frame_count() / 2;
  AnimationKey key = t->keys[static_cast<size_t>(f - clip.first_frame)];
  const double diag = diagonal(in.surface.V);
  key.position += Vec3(0.05, 0, 0) * diag;
  t->set_key(key);
  const BakedClip baked = bake(rig, clip, f, f);
  EXPECT_GT(baked.solves, 0) << "posed by ARAP";
  EXPECT_LE((Vec3(rig.posed_joints().row(foot).transpose()) - key.position).norm(), 2e-3 * diag)
      << "the edited joint goes where it was keyed";
}

// FBX declares its axes and unit: a Z-up project in centimetres comes back Z-up in centimetres, glTF converts to
// Y-up metres (the importer keeps the file's coordinates and records its frame).
TEST(RigImport, UpAxisAndUnit) {
  test::TempDir dir;
  const Mesh m = test::kinked_tube_mesh();
  const std::string mesh = dir.file("tube.off"), zoo = dir.file("tube.zoo");
  write_mesh(mesh, m);
  Rig rig = Rig::build(read_mesh(mesh), test::kinked_tube_skeleton());
  Project p = project_from_rig(rig, mesh, UpAxis::Z, 0.01);
  p.animation = test::tube_clip();
  for (ExportFormat f : {ExportFormat::Fbx, ExportFormat::Glb}) {
    ExportOptions o;
    o.format = f;
    o.path = dir.file(std::string("tube.") + export_format_extension(f));
    export_project_animation(p, zoo, o);
    const RigImport in = import_rigged(o.path);
    const double diag = diagonal(m.V);
    ASSERT_EQ(in.skeleton.joint_count(), rig.skeleton().joint_count());
    if (f == ExportFormat::Fbx) {
      EXPECT_EQ(in.up, UpAxis::Z);
      EXPECT_NEAR(in.metres_per_unit, 0.01, 1e-12);
      const std::vector<int> to = correspondence(m.V, in.surface.V);
      ASSERT_EQ(std::count(to.begin(), to.end(), -1), 0);
      EXPECT_LE(relative_gap(m.V, reordered(in.surface.V, to)), 1e-6);
      for (int j = 0; j < rig.skeleton().joint_count(); ++j)
        EXPECT_LE((in.skeleton.joint(j).position - rig.skeleton().joint(j).position).norm(), 1e-6 * diag);
    } else {
      EXPECT_EQ(in.up, UpAxis::Y);
      EXPECT_EQ(in.metres_per_unit, 1.0);
      const Eigen::Matrix3d C = rotation_to_y_up(UpAxis::Z) * 0.01;
      const Points want = (m.V * C.transpose()).eval();
      EXPECT_LE(relative_gap(want, in.surface.V), 1e-6);
      for (int j = 0; j < rig.skeleton().joint_count(); ++j)
        EXPECT_LE((in.skeleton.joint(j).position - C * rig.skeleton().joint(j).position).norm(), 1e-6 * diag * 0.01);
    }
  }
}

TEST(RigImport, InfluencesAreTheLargestRenormalised) {
  RigImportOptions o;
  o.influences = 2;
  const RigImport in = import_rigged(bear().exported(ExportFormat::Glb), o);
  EXPECT_EQ(in.weights.influences, 2);
  EXPECT_GT(in.report.dropped_influences, 0);
  validate_skin_weights(in.weights, in.surface.vertex_count(), in.skeleton.bone_count());
  const SkinWeights& full = bear().rig.weights();
  for (Eigen::Index v = 0; v < full.weight.rows(); v += 97) {
    EXPECT_EQ(in.weights.bone(v, 0), full.bone(v, 0));
    const double kept = full.weight(v, 0) + full.weight(v, 1);
    EXPECT_NEAR(in.weights.weight(v, 0), full.weight(v, 0) / kept, 1e-6);
  }
}

// ---- errors: bad files name the file and the fault

/// The bear's export as .gltf JSON, edited, written back beside its .bin.
std::string edited_gltf(const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
  BearWalk& b = bear();
  const std::string src = b.exported(ExportFormat::Gltf);
  nlohmann::json j = nlohmann::json::parse(test::read_file(src));
  edit(j);
  const std::string out = b.dir.file(name);
  test::write_file(out, j.dump());
  return out;
}

int node_named(const nlohmann::json& j, const std::string& name) {
  for (size_t i = 0; i < j["nodes"].size(); ++i)
    if (j["nodes"][i].value("name", "") == name) return static_cast<int>(i);
  return -1;
}

std::string import_error(const std::string& file) {
  return test::message_of<Error>([&] { import_rigged(file); });
}

TEST(RigImportErrors, NoSkin) {
  const std::string f = edited_gltf("noskin.gltf", [](nlohmann::json& j) {
    j.erase("skins");
    for (auto& n : j["nodes"]) n.erase("skin");
    for (auto& m : j["meshes"])
      for (auto& p : m["primitives"]) p["attributes"].erase("JOINTS_0"), p["attributes"].erase("WEIGHTS_0");
    j.erase("animations");
  });
  const std::string e = import_error(f);
  EXPECT_NE(e.find("noskin.gltf"), std::string::npos) << e;
  EXPECT_NE(e.find("has no skin"), std::string::npos) << e;
}

TEST(RigImportErrors, TwoSkeletons) {
  const std::string f = edited_gltf("two.gltf", [](nlohmann::json& j) {
    const int arm = node_named(j, "Armature"), tail = node_named(j, "tail.001");
    auto& kids = j["nodes"][arm]["children"];
    for (size_t i = 0; i < kids.size(); ++i)
      if (kids[i] == tail) kids.erase(i);
    j["scenes"][0]["nodes"].push_back(tail);  // the tail's bones now hang under the scene, apart from the others
  });
  const std::string e = import_error(f);
  EXPECT_NE(e.find("two.gltf"), std::string::npos) << e;
  EXPECT_NE(e.find("more than one skeleton"), std::string::npos) << e;
}

TEST(RigImportErrors, WeightsOnANodeThatIsNoJoint) {
  const std::string f = edited_gltf("meshjoint.gltf", [](nlohmann::json& j) {
    j["skins"][0]["joints"][3] = node_named(j, "bear_walk");  // the mesh's own node
  });
  const std::string e = import_error(f);
  EXPECT_NE(e.find("meshjoint.gltf"), std::string::npos) << e;
  EXPECT_NE(e.find("not a joint"), std::string::npos) << e;
}

// A bone whose name two nodes carry: which node moves it is ambiguous, the joints are no tree.
TEST(RigImportErrors, JointsThatAreNoTree) {
  std::string joint;
  const std::string f = edited_gltf("twice.gltf", [&](nlohmann::json& j) {
    joint = j["nodes"][j["skins"][0]["joints"][2].get<size_t>()]["name"].get<std::string>();
    j["nodes"].push_back({{"name", joint}, {"translation", {0.0, 1.0, 0.0}}});
    j["scenes"][0]["nodes"].push_back(j["nodes"].size() - 1);  // a second node of that name, beside the armature
  });
  const std::string e = import_error(f);
  EXPECT_NE(e.find("twice.gltf"), std::string::npos) << e;
  EXPECT_NE(e.find("do not form a tree"), std::string::npos) << e;
  EXPECT_NE(e.find("'" + joint + "'"), std::string::npos) << e;
}

/// The bear's .gltf with a NaN written over the first float of accessor `accessor` (in a copy of its .bin).
std::string gltf_with_nan(const std::string& name, const std::function<int(const nlohmann::json&)>& accessor) {
  BearWalk& b = bear();
  const std::string src = b.exported(ExportFormat::Gltf);
  nlohmann::json j = nlohmann::json::parse(test::read_file(src));
  const std::string bin_name = j["buffers"][0]["uri"].get<std::string>();
  std::string bin = test::read_file((std::filesystem::path(src).parent_path() / bin_name).string());
  const nlohmann::json& a = j["accessors"][static_cast<size_t>(accessor(j))];
  const nlohmann::json& view = j["bufferViews"][a["bufferView"].get<size_t>()];
  const size_t at = view.value("byteOffset", size_t{0}) + a.value("byteOffset", size_t{0});
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(bin.data() + at, &nan, sizeof nan);
  j["buffers"][0]["uri"] = name + ".bin";
  test::write_file(b.dir.file(name + ".bin"), bin);
  test::write_file(b.dir.file(name), j.dump());
  return b.dir.file(name);
}

TEST(RigImportErrors, NonFiniteData) {
  const std::string ibm = gltf_with_nan(
      "nan_ibm.gltf", [](const nlohmann::json& j) { return j["skins"][0]["inverseBindMatrices"].get<int>(); });
  std::string e = import_error(ibm);
  EXPECT_NE(e.find("nan_ibm.gltf"), std::string::npos) << e;
  EXPECT_NE(e.find("non-finite"), std::string::npos) << e;
  const std::string pos = gltf_with_nan("nan_position.gltf", [](const nlohmann::json& j) {
    return j["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<int>();
  });
  e = import_error(pos);
  EXPECT_NE(e.find("nan_position.gltf"), std::string::npos) << e;
  const std::string key = gltf_with_nan(
      "nan_key.gltf", [](const nlohmann::json& j) { return j["animations"][0]["samplers"][0]["output"].get<int>(); });
  e = import_error(key);
  EXPECT_NE(e.find("nan_key.gltf"), std::string::npos) << e;
  EXPECT_NE(e.find("not"), std::string::npos) << e;
}

// An animation whose keys would take too much memory (84,000 frames × 27 joints, beyond 2·10⁶ joint-frames) is
// refused, naming the file, before anything is sampled.
TEST(RigImportErrors, AnAnimationTooLongToKey) {
  BearWalk& b = bear();
  const std::string src = b.exported(ExportFormat::Gltf);
  nlohmann::json j = nlohmann::json::parse(test::read_file(src));
  const std::string bin_name = j["buffers"][0]["uri"].get<std::string>();
  std::string bin = test::read_file((std::filesystem::path(src).parent_path() / bin_name).string());
  nlohmann::json& a = j["accessors"][j["animations"][0]["samplers"][0]["input"].get<size_t>()];
  const nlohmann::json& view = j["bufferViews"][a["bufferView"].get<size_t>()];
  const size_t last = view.value("byteOffset", size_t{0}) + a.value("byteOffset", size_t{0}) +
                      (a["count"].get<size_t>() - 1) * sizeof(float);
  const float late = 3500.0f;  // seconds: 84,000 frames at 24 fps
  std::memcpy(bin.data() + last, &late, sizeof late);
  a["max"] = {late};
  j["buffers"][0]["uri"] = "long.gltf.bin";
  test::write_file(b.dir.file("long.gltf.bin"), bin);
  test::write_file(b.dir.file("long.gltf"), j.dump());
  const std::string e = import_error(b.dir.file("long.gltf"));
  EXPECT_NE(e.find("long.gltf"), std::string::npos) << e;
  EXPECT_NE(e.find("too long to import as keys"), std::string::npos) << e;
}

TEST(RigImportErrors, NotARiggedFormat) {
  const std::string e = import_error(test::zoo_mesh("bear"));
  EXPECT_NE(e.find("bear.off"), std::string::npos) << e;
  EXPECT_NE(e.find("not a rigged asset"), std::string::npos) << e;
}

TEST(RigImportErrors, Garbage) {
  test::TempDir dir;
  test::write_file(dir.file("junk.glb"), std::string("glTF\x02\0\0\0garbage", 15));
  const std::string e = import_error(dir.file("junk.glb"));
  EXPECT_NE(e.find("junk.glb"), std::string::npos) << e;
}

}  // namespace
}  // namespace zoo
