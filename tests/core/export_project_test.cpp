// zoo::export_animation / export_project_animation (zoo/export_project.h), the export behind `zooworld-cli export`
// and the editor's File ▸ Export…, on a small tube project; and Rig::pose_bones, the bones-only pose baking uses.
#include "zoo/export_project.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/test_support.h"
#include "support/tube_rig.h"
#include "zoo/error.h"
#include "zoo/gltf_export.h"
#include "zoo/mesh_io.h"
#include "zoo/primitives.h"
#include "zoo/project.h"
#include "zoo/rig.h"

namespace zoo {
namespace {

namespace fs = std::filesystem;

/// The tube as a project on disk (mesh, skeleton, cached weights, clip).
struct TubeProject {
  test::TempDir dir;
  std::string mesh = dir.file("tube.off");
  std::string path = dir.file("tube.zoo");
  Project project;
  int vertices = 0;
  explicit TubeProject(bool animation = true) {
    const Mesh m = test::kinked_tube_mesh();
    vertices = static_cast<int>(m.V.rows());
    write_mesh(mesh, m);
    Rig rig = Rig::build(read_mesh(mesh), test::kinked_tube_skeleton());
    Project p = project_from_rig(rig, mesh, UpAxis::Z, 0.01);
    if (animation) p.animation = test::tube_clip();
    save_project(path, p);
    project = load_project(path);
  }
};

/// The JSON chunk of a .glb.
nlohmann::json glb_json(const std::string& bytes) {
  std::uint32_t len = 0;
  std::memcpy(&len, bytes.data() + 12, 4);
  return nlohmann::json::parse(bytes.substr(20, len));
}

/// Keys of the glTF's animation (the first sampler's input count).
int glb_key_count(const std::string& file) {
  const nlohmann::json j = glb_json(test::read_file(file));
  const int input = j["animations"][0]["samplers"][0]["input"].get<int>();
  return j["accessors"][input]["count"].get<int>();
}

std::vector<std::string> listing(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ExportProject, WritesEveryFormatWithTheClipsFrames) {
  TubeProject tp;
  const std::string out = tp.dir.file("out");
  fs::create_directory(out);
  for (ExportFormat f : kExportFormats) {
    ExportOptions o;
    o.format = f;
    o.path = out + "/walk." + export_format_extension(f);
    const ExportReport r = export_project_animation(tp.project, tp.path, o);
    EXPECT_EQ(r.frame_count, 13) << export_format_label(f);
    EXPECT_EQ(r.first_frame, 0);
    EXPECT_EQ(r.last_frame, 12);
    EXPECT_EQ(r.bone_count, 3);
    EXPECT_EQ(r.vertex_count, tp.vertices);
    EXPECT_FALSE(r.weights_recomputed) << r.stale_reason;
    for (const std::string& file : r.files) EXPECT_TRUE(fs::exists(file)) << file;
    if (f == ExportFormat::Gltf) {
      EXPECT_EQ(r.files.size(), 2u);  // .gltf + .bin
    }
    if (is_mesh_sequence(f)) {
      EXPECT_EQ(r.files.size(), 13u);
      EXPECT_EQ(fs::path(r.files.front()).filename().string(), std::string("walk_0000.") + export_format_extension(f));
      EXPECT_EQ(read_mesh(r.files[6]).V.rows(), tp.vertices);
    }
  }
  EXPECT_EQ(read_mesh(out + "/walk.glb").V.rows(), tp.vertices);
  EXPECT_EQ(glb_key_count(out + "/walk.glb"), 13);
  EXPECT_EQ(glb_json(test::read_file(out + "/walk.glb"))["meshes"][0]["name"], "tube");  // the project's name
  EXPECT_EQ(test::read_file(out + "/walk.fbx").substr(0, 18), "Kaydara FBX Binary");
  // .glb, .gltf + .bin, .fbx, 13 OBJ, 13 PLY, .pc2 + its rest .obj: nothing else (no temporaries)
  EXPECT_EQ(listing(out).size(), 1u + 2u + 1u + 13u + 13u + 2u);
}

TEST(ExportProject, IsTheBakeOfTheProjectsRig) {
  TubeProject tp;
  ExportOptions o;
  o.path = tp.dir.file("a.glb");
  o.name = "tube";
  export_project_animation(tp.project, tp.path, o);
  // By hand: the project's rig, baked, as a scene, as glb bytes.
  Rig rig = rig_from_project(tp.project);
  const AnimationClip clip = *tp.project.animation;
  const BakedClip baked = bake(rig, clip);
  const ExportScene scene = make_export_scene(rig, baked.frames, clip.fps, 0, UpAxis::Z, 0.01, "tube", false);
  EXPECT_TRUE(test::read_file(o.path) == glb_bytes(scene)) << "export_project_animation differs from bake + write";
  // The mesh sequence takes the rig's own skinned surface of each frame.
  o.format = ExportFormat::ObjSequence;
  o.path = tp.dir.file("s.obj");
  const ExportReport r = export_project_animation(tp.project, tp.path, o);
  Rig rig2 = rig_from_project(tp.project);
  const BakedClip with_surfaces = bake(rig2, clip, {.keep_surfaces = true});
  const Points& P = with_surfaces.surfaces[7];
  EXPECT_LT((read_mesh(r.files[7]).V - P).cwiseAbs().maxCoeff(),
            1e-5 * (P.colwise().maxCoeff() - P.colwise().minCoeff()).norm());
}

TEST(ExportProject, RangeAndFpsOverrides) {
  TubeProject tp;
  ExportOptions o;
  o.format = ExportFormat::PlySequence;
  o.path = tp.dir.file("part.ply");
  o.first_frame = 5;
  o.last_frame = 7;
  o.fps = 30;
  const ExportReport r = export_project_animation(tp.project, tp.path, o);
  EXPECT_EQ(r.frame_count, 3);
  EXPECT_EQ(r.fps, 30);
  EXPECT_EQ(r.files.size(), 3u);
  EXPECT_TRUE(fs::exists(tp.dir.file("part_0005.ply")));
  EXPECT_TRUE(fs::exists(tp.dir.file("part_0007.ply")));
  EXPECT_FALSE(fs::exists(tp.dir.file("part_0004.ply")));
  // A negative first frame: the glTF keys start at 0.
  o.format = ExportFormat::Glb;
  o.path = tp.dir.file("neg.glb");
  o.first_frame = -2;
  o.last_frame = 3;
  EXPECT_EQ(export_project_animation(tp.project, tp.path, o).frame_count, 6);
  EXPECT_EQ(glb_key_count(o.path), 6);
}

TEST(ExportProject, CancelOrFailureLeavesNoFileAndKeepsAnExistingOne) {
  TubeProject tp;
  const std::string out = tp.dir.file("out");
  fs::create_directory(out);
  for (ExportFormat f : kExportFormats) {
    ExportOptions o;
    o.format = f;
    o.path = out + "/x." + export_format_extension(f);
    const bool seq = is_mesh_sequence(f);
    // An existing file at the target (for a sequence: its first frame's file).
    const std::string existing = seq ? out + "/x_0000." + export_format_extension(f) : o.path;
    test::write_file(existing, "old");
    for (double at : {0.05, 0.5, 0.9, 0.97}) {  // rig, bake, write, the writer's last stage
      bool seen = false;
      auto cancel = [&](double fraction, std::string_view) {
        if (fraction >= at) seen = true;
        return fraction < at;
      };
      EXPECT_THROW(export_project_animation(tp.project, tp.path, o, cancel), Cancelled)
          << export_format_label(f) << " at " << at;
      EXPECT_TRUE(seen);
      EXPECT_EQ(listing(out), std::vector<std::string>{fs::path(existing).filename().string()})
          << export_format_label(f) << " at " << at;
      EXPECT_EQ(test::read_file(existing), "old");
    }
    fs::remove(existing);
  }
  // A folder that does not exist, a "folder" that is a file: IoError naming the path, nothing written.
  test::write_file(tp.dir.file("plain"), "x");
  for (const std::string& bad :
       {tp.dir.file("missing/x.glb"), tp.dir.file("plain/x.fbx"), tp.dir.file("missing/x.obj")}) {
    ExportOptions o;
    o.format = *export_format_from_path(bad);
    o.path = bad;
    try {
      export_project_animation(tp.project, tp.path, o);
      ADD_FAILURE() << bad << " was written";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(fs::path(bad).parent_path().filename().string()), std::string::npos)
          << e.what();
    }
  }
  EXPECT_FALSE(fs::exists(tp.dir.file("missing")));
  EXPECT_TRUE(fs::is_empty(out));
}

TEST(ExportProject, BadOptionsAndNoAnimationAreClearErrors) {
  TubeProject tp(/*animation=*/false);
  ExportOptions o;
  o.path = tp.dir.file("x.glb");
  try {
    export_project_animation(tp.project, tp.path, o);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("has no animation to export"), std::string::npos) << e.what();
  }
  const AnimationClip c = test::tube_clip();
  o.path = tp.dir.file("x.fbx");  // format Glb
  EXPECT_THROW(check_export_options(o, c), InvalidInput);
  o.path = tp.dir.file("x.glb");
  o.first_frame = 9;
  o.last_frame = 3;
  EXPECT_THROW(check_export_options(o, c), InvalidInput);
  o.first_frame.reset();
  o.last_frame.reset();
  o.fps = 0;
  EXPECT_THROW(check_export_options(o, c), InvalidInput);
  o.fps.reset();
  EXPECT_NO_THROW(check_export_options(o, c));
  EXPECT_EQ(export_format_from_path("a/B.GLB"), ExportFormat::Glb);
  EXPECT_EQ(export_format_from_path("a/b.stl"), std::nullopt);
  EXPECT_FALSE(fs::exists(tp.dir.file("x.glb")));
}

TEST(RigPoseBones, SameBonesAsPoseAndTheSurfaceWhenAsked) {
  const Mesh m = test::kinked_tube_mesh();
  Rig a = Rig::build(m, test::kinked_tube_skeleton()), b = Rig::build(m, test::kinked_tube_skeleton());
  const std::vector<int> h = {a.pseudo_mesh().joint_vertex[0], a.pseudo_mesh().joint_vertex[3]};
  a.set_handles(h);
  b.set_handles(h);
  Points t = a.handle_positions();
  t.row(1) += Eigen::RowVector3d(0.5, 0.2, -0.1);
  const PoseStats sa = a.pose(t, 30);
  const PoseStats sb = b.pose_bones(t, 30);
  EXPECT_EQ(sa.iterations, sb.iterations);
  EXPECT_EQ(sb.skin_ms, 0.0);  // nothing skinned yet
  for (size_t k = 0; k < a.bone_transforms().size(); ++k)
    EXPECT_EQ(a.bone_transforms()[k].matrix(), b.bone_transforms()[k].matrix()) << "bone " << k;
  EXPECT_EQ(a.posed_joints(), b.posed_joints());
  EXPECT_EQ(a.posed_surface(), b.posed_surface());  // skinned on demand, the same bits
  EXPECT_EQ(a.posed_normals(), b.posed_normals());
  EXPECT_GT((b.posed_surface() - m.V).cwiseAbs().maxCoeff(), 0.1);  // it did move
  b.reset_pose();
  EXPECT_EQ(b.posed_surface(), a.skin(std::vector<Eigen::Isometry3d>(3, Eigen::Isometry3d::Identity())));
}

}  // namespace
}  // namespace zoo
