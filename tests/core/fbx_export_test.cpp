// FBX scene export: structure (with our own reader), local transforms that reproduce the baked frames,
// Euler unwrapping, Assimp 5.2's importer reading the files back, bad input and Cancel leaving files untouched.
#include "zoo/fbx_export.h"
#include "zoo/project.h"

#include <assimp/cimport.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <set>

#include "support/export_test_scenes.h"
#include "support/test_support.h"
#include "zoo/error.h"
#include "zoo/fbx_binary.h"
#include "zoo/mesh_io.h"

using zoo::ExportScene;
using zoo::fbx::FbxDocument;
using zoo::fbx::FbxNode;
using zoo::test::make_tube_scene;
using zoo::test::TubeSceneOptions;

namespace {

std::string name_of(const FbxNode& obj) {  // "bone1\0\1Model" -> "bone1"
  const std::string& s = obj.prop(1).as_string();
  return s.substr(0, s.find(std::string_view("\0\1", 2)));
}

struct Objects {
  std::map<std::int64_t, const FbxNode*> by_id;
  std::map<std::string, std::vector<const FbxNode*>> by_type;  // "Model", "Deformer", ...
  std::map<std::string, const FbxNode*> models;                // by name
  std::vector<std::tuple<std::string, std::int64_t, std::int64_t, std::string>> connections;

  explicit Objects(const FbxDocument& doc) {
    const FbxNode* objs = doc.find("Objects");
    EXPECT_NE(objs, nullptr);
    if (!objs) return;
    for (const FbxNode& o : objs->children) {
      by_id[o.prop(0).as_int()] = &o;
      by_type[o.name].push_back(&o);
      if (o.name == "Model") models[name_of(o)] = &o;
    }
    for (const FbxNode& c : doc.find("Connections")->children)
      connections.emplace_back(c.prop(0).as_string(), c.prop(1).as_int(), c.prop(2).as_int(),
                               c.props.size() > 3 ? c.prop(3).as_string() : std::string());
  }
  // Destinations of OO connections from src.
  std::vector<std::int64_t> parents(std::int64_t src) const {
    std::vector<std::int64_t> out;
    for (const auto& [type, s, d, prop] : connections)
      if (type == "OO" && s == src) out.push_back(d);
    return out;
  }
  // The Model (or 0, the scene root) that src is parented to; -1 if none or several.
  std::int64_t parent_model(std::int64_t src) const {
    std::int64_t found = -1;
    int n = 0;
    for (std::int64_t d : parents(src))
      if (d == 0 || (by_id.count(d) && by_id.at(d)->name == "Model")) {
        found = d;
        ++n;
      }
    return n == 1 ? found : -1;
  }
  // Sources connected to dst (OO or OP) with the given property name ("" for OO).
  std::vector<std::int64_t> children(std::int64_t dst, const std::string& prop = "") const {
    std::vector<std::int64_t> out;
    for (const auto& [type, s, d, p] : connections)
      if (d == dst && p == prop) out.push_back(s);
    return out;
  }
};

const FbxNode* property70(const FbxNode& obj, const std::string& name) {
  const FbxNode* props = obj.find("Properties70");
  if (!props) return nullptr;
  for (const FbxNode& p : props->children)
    if (p.prop(0).as_string() == name) return &p;
  return nullptr;
}

Eigen::Vector3d p70_vec(const FbxNode& obj, const std::string& name) {
  const FbxNode* p = property70(obj, name);
  EXPECT_NE(p, nullptr) << name;
  if (!p) return Eigen::Vector3d::Zero();
  return Eigen::Vector3d(p->prop(4).as_double(), p->prop(5).as_double(), p->prop(6).as_double());
}

// The curve on `model`'s property (e.g. "Lcl Rotation") channel c (0..2): key times and values.
std::pair<std::vector<std::int64_t>, std::vector<double>> curve(const Objects& o, const FbxNode& model,
                                                                const std::string& prop, int c) {
  const auto nodes = o.children(model.prop(0).as_int(), prop);
  EXPECT_EQ(nodes.size(), 1u) << prop;
  if (nodes.size() != 1) return {};
  static const char* kChannels[] = {"d|X", "d|Y", "d|Z"};
  const auto curves = o.children(nodes[0], kChannels[c]);
  EXPECT_EQ(curves.size(), 1u);
  if (curves.size() != 1) return {};
  const FbxNode& cv = *o.by_id.at(curves[0]);
  return {cv.find("KeyTime")->prop(0).as_ints(), cv.find("KeyValueFloat")->prop(0).as_doubles()};
}

Eigen::Matrix4d matrix_of(const FbxNode& rec) {
  const std::vector<double> m = rec.prop(0).as_doubles();
  EXPECT_EQ(m.size(), 16u);
  Eigen::Matrix4d M;
  for (int i = 0; i < 16 && i < static_cast<int>(m.size()); ++i) M.data()[i] = m[static_cast<std::size_t>(i)];
  return M;
}

// Rebuild every bone's global transform at frame k from the file's T / R keys and the hierarchy.
std::vector<Eigen::Isometry3d> globals_from_file(const Objects& o, const ExportScene& s, int k) {
  std::vector<Eigen::Isometry3d> g(s.bones.size());
  for (std::size_t b = 0; b < s.bones.size(); ++b) {
    const FbxNode& model = *o.models.at(s.bones[b].name);
    Eigen::Vector3d t, r;
    for (int c = 0; c < 3; ++c) {
      t[c] = curve(o, model, "Lcl Translation", c).second.at(static_cast<std::size_t>(k));
      r[c] = curve(o, model, "Lcl Rotation", c).second.at(static_cast<std::size_t>(k));
    }
    Eigen::Isometry3d L = Eigen::Isometry3d::Identity();
    L.translation() = t;
    L.linear() = zoo::fbx::rotation_from_euler_xyz_degrees(r);
    const int parent = s.bones[b].parent;  // parents come first in the tube scenes
    g[b] = parent >= 0 ? g[static_cast<std::size_t>(parent)] * L : L;
  }
  return g;
}

double max_transform_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

std::size_t files_in(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    (void)e;
    ++n;
  }
  return n;
}

}  // namespace

TEST(FbxEuler, RoundTripsRandomRotationsAndGimbalLock) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Matrix3d R = Eigen::Quaterniond(U(rng), U(rng), U(rng), U(rng)).normalized().toRotationMatrix();
    const Eigen::Vector3d near(360 * U(rng), 360 * U(rng), 360 * U(rng));
    const Eigen::Vector3d e = zoo::fbx::euler_xyz_degrees(R, near);
    EXPECT_LT((zoo::fbx::rotation_from_euler_xyz_degrees(e) - R).cwiseAbs().maxCoeff(), 1e-9) << i;
    EXPECT_LE((e - near).cwiseAbs().maxCoeff(), 180.0 + 1e-9) << "each angle within 180 of the reference";
  }
  for (double y : {90.0, -90.0}) {
    const Eigen::Matrix3d R = zoo::fbx::rotation_from_euler_xyz_degrees(Eigen::Vector3d(30, y, -40));
    const Eigen::Vector3d e = zoo::fbx::euler_xyz_degrees(R, Eigen::Vector3d(25, y, 0));
    EXPECT_LT((zoo::fbx::rotation_from_euler_xyz_degrees(e) - R).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_DOUBLE_EQ(e.x(), 25.0) << "x stays at the reference at gimbal lock";
  }
  // A rotation about Z by 30° per step for 5 turns unwraps into a monotonic ramp.
  Eigen::Vector3d prev = Eigen::Vector3d::Zero();
  for (int k = 1; k <= 60; ++k) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(k * M_PI / 6, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                              Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const Eigen::Vector3d e = zoo::fbx::euler_xyz_degrees(R, prev);
    EXPECT_NEAR(e.z(), 30.0 * k, 1e-6);
    prev = e;
  }
  EXPECT_EQ(zoo::fbx::frame_to_ticks(24, 24), zoo::fbx::kTicksPerSecond);
  EXPECT_EQ(zoo::fbx::frame_to_ticks(1, 30), 1539538600);
}

TEST(SkinFrameLbs, RestIsIdentityAndRigidMotionIsRigid) {
  TubeSceneOptions o;
  o.rotated_rest = true;
  ExportScene s = make_tube_scene(o);
  for (std::size_t b = 0; b < s.bones.size(); ++b) s.frames[0][b] = s.bones[b].bind_global;
  EXPECT_LT((zoo::skin_frame_lbs(s, 0) - s.V).cwiseAbs().maxCoeff(), 1e-12);
  Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
  M.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  M.translation() = Eigen::Vector3d(1, -2, 0.5);
  for (std::size_t b = 0; b < s.bones.size(); ++b) s.frames[1][b] = M * s.bones[b].bind_global;
  const zoo::Points P = zoo::skin_frame_lbs(s, 1);
  for (Eigen::Index v = 0; v < s.V.rows(); ++v)
    ASSERT_LT((P.row(v).transpose() - M * s.V.row(v).transpose()).norm(), 1e-12);
  EXPECT_THROW(zoo::skin_frame_lbs(s, s.frame_count()), zoo::InvalidInput);
  EXPECT_THROW(zoo::skin_frame_lbs(s, -1), zoo::InvalidInput);
}

TEST(FbxExport, FileStructureMatchesTheScene) {
  zoo::test::TempDir dir;
  TubeSceneOptions o;
  o.frames = 17;
  o.fps = 30;
  o.first_frame = 5;
  const ExportScene s = make_tube_scene(o);
  const std::string path = dir.file("tube.fbx");
  std::vector<double> fractions;
  zoo::write_fbx(path, s, [&](double f, std::string_view) {
    fractions.push_back(f);
    return true;
  });
  ASSERT_FALSE(fractions.empty());
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end())) << "progress never goes backwards";
  EXPECT_EQ(fractions.back(), 1.0);

  const FbxDocument doc = zoo::fbx::read_fbx_binary(path);
  EXPECT_EQ(doc.version, 7400u);
  EXPECT_TRUE(doc.footer_matches_blender);
  std::vector<std::string> top;
  for (const FbxNode& n : doc.nodes) top.push_back(n.name);
  EXPECT_EQ(top,
            (std::vector<std::string>{"FBXHeaderExtension", "FileId", "CreationTime", "Creator", "GlobalSettings",
                                      "Documents", "References", "Definitions", "Objects", "Connections", "Takes"}));
  EXPECT_EQ(doc.find("FileId")->prop(0).as_string(), zoo::fbx::kFileId);

  const FbxNode& gs = *doc.find("GlobalSettings");
  auto gint = [&](const char* n) { return property70(gs, n)->prop(4).as_int(); };
  auto gdbl = [&](const char* n) { return property70(gs, n)->prop(4).as_double(); };
  EXPECT_EQ(gint("UpAxis"), 1);
  EXPECT_EQ(gint("UpAxisSign"), 1);
  EXPECT_EQ(gint("FrontAxis"), 2);
  EXPECT_EQ(gint("FrontAxisSign"), 1);
  EXPECT_EQ(gint("CoordAxis"), 0);
  EXPECT_EQ(gint("CoordAxisSign"), 1);
  EXPECT_EQ(gdbl("UnitScaleFactor"), 100.0);
  EXPECT_EQ(gint("TimeMode"), 6) << "30 fps";
  EXPECT_EQ(gdbl("CustomFrameRate"), 30.0);
  EXPECT_EQ(gint("TimeSpanStart"), 5 * zoo::fbx::kTicksPerSecond / 30);
  EXPECT_EQ(gint("TimeSpanStop"), 21 * zoo::fbx::kTicksPerSecond / 30);

  const Objects o2(doc);
  const int nb = s.bone_count();
  EXPECT_EQ(o2.by_type.at("Model").size(), static_cast<std::size_t>(1 + nb)) << "single root: no armature Null";
  EXPECT_EQ(o2.by_type.at("NodeAttribute").size(), static_cast<std::size_t>(nb));
  EXPECT_EQ(o2.by_type.at("Deformer").size(), static_cast<std::size_t>(1 + nb));
  EXPECT_EQ(o2.by_type.at("AnimationCurveNode").size(), static_cast<std::size_t>(3 * nb));
  EXPECT_EQ(o2.by_type.at("AnimationCurve").size(), static_cast<std::size_t>(9 * nb));
  // Definitions count what Objects holds.
  int defined_total = 0;
  for (const FbxNode* t : doc.find("Definitions")->find_all("ObjectType")) {
    const std::string type = t->prop(0).as_string();
    const auto count = t->find("Count")->prop(0).as_int();
    defined_total += static_cast<int>(count);
    if (type == "GlobalSettings") {
      EXPECT_EQ(count, 1);
    } else {
      ASSERT_TRUE(o2.by_type.count(type)) << type;
      EXPECT_EQ(count, static_cast<std::int64_t>(o2.by_type.at(type).size())) << type;
    }
  }
  EXPECT_EQ(doc.find("Definitions")->find("Count")->prop(0).as_int(), defined_total);
  // Every connection joins two existing objects (0 = the scene root).
  for (const auto& [type, src, dst, prop] : o2.connections) {
    EXPECT_TRUE(o2.by_id.count(src)) << src;
    EXPECT_TRUE(dst == 0 || o2.by_id.count(dst)) << dst;
  }

  // Geometry.
  const FbxNode& geom = *o2.by_type.at("Geometry").at(0);
  const std::vector<double> verts = geom.find("Vertices")->prop(0).as_doubles();
  ASSERT_EQ(verts.size(), static_cast<std::size_t>(s.V.size()));
  for (Eigen::Index i = 0; i < s.V.size(); ++i) EXPECT_EQ(verts[static_cast<std::size_t>(i)], s.V.data()[i]);
  const std::vector<std::int64_t> pvi = geom.find("PolygonVertexIndex")->prop(0).as_ints();
  ASSERT_EQ(pvi.size(), static_cast<std::size_t>(3 * s.F.rows()));
  for (Eigen::Index f = 0; f < s.F.rows(); ++f) {
    EXPECT_EQ(pvi[static_cast<std::size_t>(3 * f)], s.F(f, 0));
    EXPECT_EQ(pvi[static_cast<std::size_t>(3 * f + 2)], -(s.F(f, 2) + 1)) << "last index of a polygon is -(i + 1)";
  }
  // Euler characteristic of the closed tube: V - E + F = 2.
  EXPECT_EQ(s.V.rows() - static_cast<Eigen::Index>(geom.find("Edges")->prop(0).as_ints().size()) + s.F.rows(), 2);
  const FbxNode* normals = geom.find("LayerElementNormal");
  ASSERT_NE(normals, nullptr);
  EXPECT_EQ(normals->find("MappingInformationType")->prop(0).as_string(), "ByVertice");
  EXPECT_EQ(normals->find("Normals")->prop(0).as_doubles().size(), static_cast<std::size_t>(s.V.size()));
  ASSERT_NE(geom.find("Layer"), nullptr);
  EXPECT_EQ(geom.find("Layer")->find("LayerElement")->find("Type")->prop(0).as_string(), "LayerElementNormal");

  // Skin: clusters hold exactly the scene's non-zero weights; TransformLink is the bind pose.
  const std::int64_t skin = o2.children(geom.prop(0).as_int()).at(0);
  EXPECT_EQ(o2.by_id.at(skin)->prop(2).as_string(), "Skin");
  for (int b = 0; b < nb; ++b) {
    const FbxNode& model = *o2.models.at(s.bones[static_cast<std::size_t>(b)].name);
    const FbxNode* cluster = nullptr;
    for (std::int64_t c : o2.parents(model.prop(0).as_int()))
      if (o2.by_id.count(c) && o2.by_id.at(c)->name == "Deformer") cluster = o2.by_id.at(c);
    ASSERT_NE(cluster, nullptr) << s.bones[static_cast<std::size_t>(b)].name;
    EXPECT_EQ(o2.parents(cluster->prop(0).as_int()), std::vector<std::int64_t>{skin});
    const auto idx = cluster->find("Indexes")->prop(0).as_ints();
    const auto wts = cluster->find("Weights")->prop(0).as_doubles();
    ASSERT_EQ(idx.size(), wts.size());
    std::map<std::int64_t, double> expect;
    for (Eigen::Index v = 0; v < s.V.rows(); ++v)
      for (Eigen::Index k = 0; k < s.influence_weight.cols(); ++k)
        if (s.influence_bone(v, k) == b && s.influence_weight(v, k) > 0) expect[v] += s.influence_weight(v, k);
    ASSERT_EQ(idx.size(), expect.size());
    for (std::size_t i = 0; i < idx.size(); ++i) EXPECT_DOUBLE_EQ(wts[i], expect.at(idx[i]));
    EXPECT_LT((matrix_of(*cluster->find("TransformLink")) - s.bones[static_cast<std::size_t>(b)].bind_global.matrix())
                  .cwiseAbs()
                  .maxCoeff(),
              1e-15);
    EXPECT_LT((matrix_of(*cluster->find("Transform")) * s.bones[static_cast<std::size_t>(b)].bind_global.matrix() -
               Eigen::Matrix4d::Identity())
                  .cwiseAbs()
                  .maxCoeff(),
              1e-12);
    // One key per frame at (first_frame + k) / fps seconds.
    const auto [times, values] = curve(o2, model, "Lcl Translation", 0);
    ASSERT_EQ(times.size(), static_cast<std::size_t>(s.frame_count()));
    for (int k = 0; k < s.frame_count(); ++k)
      EXPECT_EQ(times[static_cast<std::size_t>(k)], zoo::fbx::frame_to_ticks(o.first_frame + k, 30));
  }
  const FbxNode& pose = *o2.by_type.at("Pose").at(0);
  EXPECT_EQ(pose.prop(2).as_string(), "BindPose");
  EXPECT_EQ(pose.find_all("PoseNode").size(), static_cast<std::size_t>(1 + nb));
  EXPECT_EQ(pose.find("NbPoseNodes")->prop(0).as_int(), 1 + nb);
}

TEST(FbxExport, LocalKeysReproduceTheBakedFrames) {
  for (int variant = 0; variant < 4; ++variant) {
    TubeSceneOptions o;
    o.bones = 4;
    o.frames = 25;
    o.multi_root = variant & 1;
    o.rotated_rest = variant & 2;
    o.spin = variant == 3;
    o.unused_bone = variant == 2;
    const ExportScene s = make_tube_scene(o);
    const FbxDocument doc = zoo::fbx::parse_fbx_binary(zoo::fbx_bytes(s));
    const Objects objs(doc);
    double worst = 0;
    for (int k = 0; k < s.frame_count(); ++k) {
      const auto g = globals_from_file(objs, s, k);
      for (std::size_t b = 0; b < s.bones.size(); ++b)
        worst = std::max(worst, max_transform_error(g[b], s.frames[static_cast<std::size_t>(k)][b]));
    }
    EXPECT_LT(worst, 2e-6) << "variant " << variant << " (float keys)";
    // Static Lcl values are the bind pose.
    for (std::size_t b = 0; b < s.bones.size(); ++b) {
      const FbxNode& m = *objs.models.at(s.bones[b].name);
      Eigen::Isometry3d L = Eigen::Isometry3d::Identity();
      L.translation() = p70_vec(m, "Lcl Translation");
      L.linear() = zoo::fbx::rotation_from_euler_xyz_degrees(p70_vec(m, "Lcl Rotation"));
      const int parent = s.bones[b].parent;
      const Eigen::Isometry3d expect =
          parent >= 0 ? s.bones[static_cast<std::size_t>(parent)].bind_global.inverse() * s.bones[b].bind_global
                      : s.bones[b].bind_global;
      EXPECT_LT(max_transform_error(L, expect), 1e-12);
    }
    // Unwrapped rotations: no key jumps by anything near 360°.
    for (std::size_t b = 0; b < s.bones.size(); ++b)
      for (int c = 0; c < 3; ++c) {
        const auto vals = curve(objs, *objs.models.at(s.bones[b].name), "Lcl Rotation", c).second;
        // The plain chain moves a few degrees per frame. A second root carries the whole chain's rotation and
        // the spinning root turns 90° per frame, where one Euler angle may swing further, but never by 360°.
        const double limit = variant == 0 ? 45.0 : 180.0 + 1e-3;
        for (std::size_t k = 1; k < vals.size(); ++k) EXPECT_LT(std::abs(vals[k] - vals[k - 1]), limit);
      }
    if (o.spin) {  // the root spins 90° per frame about its axis: its Z (or X) key ramps past 360
      double span = 0;
      for (int c = 0; c < 3; ++c) {
        const auto vals = curve(objs, *objs.models.at("bone0"), "Lcl Rotation", c).second;
        span = std::max(span, std::abs(vals.back() - vals.front()));
      }
      EXPECT_GT(span, 1000.0);
    }
    const bool has_null = objs.models.count("Armature") > 0;
    EXPECT_EQ(has_null, o.multi_root) << "armature Null only for several roots";
    if (has_null) {
      const std::int64_t null_id = objs.models.at("Armature")->prop(0).as_int();
      EXPECT_EQ(objs.parent_model(objs.models.at("bone0")->prop(0).as_int()), null_id);
      EXPECT_EQ(objs.parent_model(objs.models.at("bone3")->prop(0).as_int()), null_id);
      EXPECT_EQ(objs.parent_model(objs.models.at("bone2")->prop(0).as_int()),
                objs.models.at("bone1")->prop(0).as_int());
      EXPECT_EQ(objs.parents(null_id), std::vector<std::int64_t>{0});
    }
  }
}

TEST(FbxExport, UnusedBoneGetsAnEmptyCluster) {
  TubeSceneOptions o;
  o.unused_bone = true;
  const ExportScene s = make_tube_scene(o);
  const FbxDocument doc = zoo::fbx::parse_fbx_binary(zoo::fbx_bytes(s));
  const Objects objs(doc);
  const FbxNode* cluster = nullptr;
  for (const FbxNode* d : objs.by_type.at("Deformer"))
    if (name_of(*d) == "unused") cluster = d;
  ASSERT_NE(cluster, nullptr);
  EXPECT_EQ(cluster->find("Indexes"), nullptr);
  EXPECT_EQ(cluster->find("Weights"), nullptr);
  EXPECT_NE(cluster->find("TransformLink"), nullptr);
  EXPECT_EQ(objs.parents(objs.models.at("unused")->prop(0).as_int()).size(), 2u) << "parent bone + its cluster";
}

TEST(FbxExport, ZUpCentimetreSceneDeclaresItsAxesAndUnits) {
  TubeSceneOptions o;
  o.up = zoo::UpAxis::Z;
  o.metres_per_unit = 0.01;
  o.fps = 23.5;  // not a standard rate: custom
  const FbxDocument doc = zoo::fbx::parse_fbx_binary(zoo::fbx_bytes(make_tube_scene(o)));
  const FbxNode& gs = *doc.find("GlobalSettings");
  EXPECT_EQ(property70(gs, "UpAxis")->prop(4).as_int(), 2);
  EXPECT_EQ(property70(gs, "FrontAxis")->prop(4).as_int(), 1);
  EXPECT_EQ(property70(gs, "FrontAxisSign")->prop(4).as_int(), -1);
  EXPECT_EQ(property70(gs, "CoordAxis")->prop(4).as_int(), 0);
  EXPECT_DOUBLE_EQ(property70(gs, "UnitScaleFactor")->prop(4).as_double(), 1.0);
  EXPECT_EQ(property70(gs, "TimeMode")->prop(4).as_int(), 14);
  EXPECT_EQ(property70(gs, "CustomFrameRate")->prop(4).as_double(), 23.5);
}

// Every signed up axis is declared as the right-handed (up, front, coord) triple Blender's importer knows
// (io_scene_fbx's RIGHT_HAND_AXES): up (axis, sign), front = coord × up, coord X (Y when X is up).
TEST(FbxExport, EverySignedUpAxisIsDeclaredAsARightHandedTriple) {
  struct Case {
    zoo::UpAxis up;
    int a[6];  // UpAxis, UpAxisSign, FrontAxis, FrontAxisSign, CoordAxis, CoordAxisSign
  };
  const Case cases[] = {{zoo::UpAxis::Y, {1, 1, 2, 1, 0, 1}},      {zoo::UpAxis::Z, {2, 1, 1, -1, 0, 1}},
                        {zoo::UpAxis::NegY, {1, -1, 2, -1, 0, 1}}, {zoo::UpAxis::NegZ, {2, -1, 1, 1, 0, 1}},
                        {zoo::UpAxis::X, {0, 1, 2, -1, 1, 1}},     {zoo::UpAxis::NegX, {0, -1, 2, 1, 1, 1}}};
  const char* names[6] = {"UpAxis", "UpAxisSign", "FrontAxis", "FrontAxisSign", "CoordAxis", "CoordAxisSign"};
  for (const Case& c : cases) {
    TubeSceneOptions o;
    o.up = c.up;
    const FbxDocument doc = zoo::fbx::parse_fbx_binary(zoo::fbx_bytes(make_tube_scene(o)));
    const FbxNode& gs = *doc.find("GlobalSettings");
    for (int k = 0; k < 6; ++k)
      EXPECT_EQ(property70(gs, names[k])->prop(4).as_int(), c.a[k]) << zoo::up_axis_name(c.up) << " " << names[k];
  }
}

TEST(FbxExport, DeterministicAndVersion75) {
  const ExportScene s = make_tube_scene({});
  EXPECT_EQ(zoo::fbx_bytes(s), zoo::fbx_bytes(s));
  zoo::FbxExportOptions o75;
  o75.version = 7500;
  const FbxDocument doc = zoo::fbx::parse_fbx_binary(zoo::fbx_bytes(s, o75));
  EXPECT_EQ(doc.version, 7500u);
  EXPECT_EQ(doc.find("FBXHeaderExtension")->find("FBXVersion")->prop(0).as_int(), 7500);
  EXPECT_NE(doc.find("Objects"), nullptr);
}

// ------------------------------------------------------------------------------------------------ Assimp

namespace {

struct AssimpScene {
  const aiScene* scene = nullptr;
  explicit AssimpScene(const std::string& path, unsigned flags = aiProcess_JoinIdenticalVertices)
      : scene(aiImportFile(path.c_str(), flags)) {}
  ~AssimpScene() { aiReleaseImport(scene); }
};

void collect_node_names(const aiNode* n, std::set<std::string>& out) {
  out.insert(n->mName.C_Str());
  for (unsigned i = 0; i < n->mNumChildren; ++i) collect_node_names(n->mChildren[i], out);
}

void check_with_assimp(const std::string& path, const ExportScene& s) {
  AssimpScene imp(path);
  ASSERT_NE(imp.scene, nullptr) << aiGetErrorString();
  const aiScene& sc = *imp.scene;
  ASSERT_EQ(sc.mNumMeshes, 1u);
  const aiMesh& m = *sc.mMeshes[0];
  EXPECT_EQ(m.mNumVertices, static_cast<unsigned>(s.V.rows())) << "same vertex count after joining corners";
  EXPECT_EQ(m.mNumFaces, static_cast<unsigned>(s.F.rows()));
  // Map Assimp's vertices to ours by position (Assimp reorders by first use), one to one: meshes may hold
  // distinct vertices at the same position (the cow does), each then takes the next unclaimed one.
  std::vector<int> ours(m.mNumVertices, -1);
  std::vector<char> claimed(static_cast<std::size_t>(s.V.rows()), 0);
  for (unsigned i = 0; i < m.mNumVertices; ++i) {
    const Eigen::Vector3d p(m.mVertices[i].x, m.mVertices[i].y, m.mVertices[i].z);
    double best = 1e30;
    for (Eigen::Index v = 0; v < s.V.rows(); ++v) {
      const double d = (s.V.row(v).transpose() - p).squaredNorm() + (claimed[static_cast<std::size_t>(v)] ? 1.0 : 0.0);
      if (d < best) {
        best = d;
        ours[i] = static_cast<int>(v);
      }
    }
    ASSERT_LT(std::sqrt(best), 1e-6) << "Assimp vertex " << i << " is not one of ours (raw coordinates expected)";
    claimed[static_cast<std::size_t>(ours[i])] = 1;
  }
  // Bones: every bone is a node; every bone with vertices is a mesh bone with exactly our weights.
  std::set<std::string> nodes;
  collect_node_names(sc.mRootNode, nodes);
  std::map<std::string, std::map<int, double>> expect;
  for (Eigen::Index v = 0; v < s.V.rows(); ++v)
    for (Eigen::Index k = 0; k < s.influence_weight.cols(); ++k)
      if (s.influence_weight(v, k) > 0)
        expect[s.bones[static_cast<std::size_t>(s.influence_bone(v, k))].name][static_cast<int>(v)] +=
            s.influence_weight(v, k);
  for (const auto& b : s.bones) EXPECT_TRUE(nodes.count(b.name)) << "bone node " << b.name;
  // Assimp 5.2 lists every cluster as a mesh bone, an unused bone with no weights.
  EXPECT_EQ(m.mNumBones, static_cast<unsigned>(s.bone_count()));
  std::set<std::string> mesh_bones;
  for (unsigned i = 0; i < m.mNumBones; ++i) {
    const aiBone& bone = *m.mBones[i];
    mesh_bones.insert(bone.mName.C_Str());
    const auto& want = expect[bone.mName.C_Str()];
    std::map<int, double> got;
    for (unsigned j = 0; j < bone.mNumWeights; ++j) got[ours[bone.mWeights[j].mVertexId]] = bone.mWeights[j].mWeight;
    ASSERT_EQ(got.size(), want.size()) << bone.mName.C_Str();
    for (const auto& [v, w] : want) EXPECT_NEAR(got.at(v), w, 1e-6) << bone.mName.C_Str() << " vertex " << v;
  }
  for (const auto& b : s.bones) EXPECT_TRUE(mesh_bones.count(b.name)) << "mesh bone " << b.name;
  // Animation: one clip, every bone animated, one key per frame, the whole duration.
  ASSERT_EQ(sc.mNumAnimations, 1u);
  const aiAnimation& a = *sc.mAnimations[0];
  EXPECT_DOUBLE_EQ(a.mTicksPerSecond, s.fps);
  EXPECT_NEAR(a.mDuration / a.mTicksPerSecond, (s.frame_count() - 1) / s.fps, 1e-9);
  EXPECT_EQ(a.mNumChannels, static_cast<unsigned>(s.bone_count()));
  for (unsigned c = 0; c < a.mNumChannels; ++c) {
    EXPECT_EQ(a.mChannels[c]->mNumPositionKeys, static_cast<unsigned>(s.frame_count()))
        << a.mChannels[c]->mNodeName.C_Str();
    EXPECT_EQ(a.mChannels[c]->mNumRotationKeys, static_cast<unsigned>(s.frame_count()));
  }
}

}  // namespace

TEST(FbxExport, AssimpReadsItBack) {
  zoo::test::TempDir dir;
  TubeSceneOptions o;
  o.frames = 30;
  const ExportScene s = make_tube_scene(o);
  zoo::write_fbx(dir.file("tube.fbx"), s);
  check_with_assimp(dir.file("tube.fbx"), s);
}

TEST(FbxExport, AssimpReadsMultiRootUnusedBoneZUpAnd75) {
  zoo::test::TempDir dir;
  TubeSceneOptions o;
  o.bones = 5;
  o.multi_root = true;
  o.unused_bone = true;
  o.rotated_rest = true;
  o.up = zoo::UpAxis::Z;
  o.metres_per_unit = 0.001;
  o.first_frame = 3;
  const ExportScene s = make_tube_scene(o);
  zoo::write_fbx(dir.file("a.fbx"), s);
  check_with_assimp(dir.file("a.fbx"), s);
  zoo::FbxExportOptions o75;
  o75.version = 7500;
  o75.compress_arrays = false;
  zoo::write_fbx(dir.file("b.fbx"), s, o75);
  check_with_assimp(dir.file("b.fbx"), s);
}

TEST(FbxExport, AssimpReadsAZooAnimal) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  zoo::test::TempDir dir;
  TubeSceneOptions o;
  o.bones = 5;
  o.frames = 12;
  const ExportScene s = zoo::test::make_mesh_rig_scene(zoo::read_mesh(zoo::test::zoo_mesh("cow")), "cow", o);
  zoo::write_fbx(dir.file("cow.fbx"), s);
  check_with_assimp(dir.file("cow.fbx"), s);
}

// ------------------------------------------------------------------------------------------------ bad input

TEST(FbxExport, BadInputIsAClearErrorAndLeavesTheFileUntouched) {
  zoo::test::TempDir dir;
  const std::string path = dir.file("keep.fbx");
  zoo::test::write_file(path, "previous export");
  const ExportScene good = make_tube_scene({});

  auto expect_rejected = [&](const ExportScene& bad, const std::string& needle) {
    try {
      zoo::write_fbx(path, bad);
      ADD_FAILURE() << "accepted a scene with " << needle;
    } catch (const zoo::InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
    EXPECT_EQ(zoo::test::read_file(path), "previous export");
    EXPECT_EQ(files_in(dir.path()), 1u) << "no temporary file left";
  };
  for (const auto& [needle, bad] : zoo::test::malformed_scenes(good)) expect_rejected(bad, needle);
  ExportScene nul = good;  // FBX strings cannot hold a NUL (it separates name and class)
  nul.bones[1].name = std::string("bo\0ne", 5);
  expect_rejected(nul, "NUL");
}

TEST(FbxExport, CancelLeavesNoFile) {
  zoo::test::TempDir dir;
  const ExportScene s = make_tube_scene({});
  const std::string fresh = dir.file("fresh.fbx");
  for (double stop_at : {0.0, 0.2, 0.5, 0.9}) {
    EXPECT_THROW(zoo::write_fbx(fresh, s, [&](double f, std::string_view) { return f < stop_at; }), zoo::Cancelled);
    EXPECT_FALSE(std::filesystem::exists(fresh)) << stop_at;
    EXPECT_EQ(files_in(dir.path()), 0u);
  }
  const std::string old = dir.file("old.fbx");
  zoo::write_fbx(old, s);
  const std::string before = zoo::test::read_file(old);
  TubeSceneOptions other;
  other.frames = 5;
  EXPECT_THROW(zoo::write_fbx(old, make_tube_scene(other), [](double f, std::string_view) { return f < 0.9; }),
               zoo::Cancelled);
  EXPECT_EQ(zoo::test::read_file(old), before);
  EXPECT_EQ(files_in(dir.path()), 1u);
  EXPECT_THROW(zoo::write_fbx(dir.file("no/such/dir.fbx"), s), zoo::IoError);
}
