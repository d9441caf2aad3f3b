#include "zoo/fbx_export.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <span>
#include <string_view>
#include <vector>

#include "zoo/error.h"
#include "zoo/fbx_binary.h"

namespace zoo {

namespace fbx {

std::int64_t frame_to_ticks(double frame, double fps) {
  return std::llround(frame / fps * static_cast<double>(kTicksPerSecond));
}

Eigen::Matrix3d rotation_from_euler_xyz_degrees(const Eigen::Vector3d& d) {
  const double k = std::numbers::pi / 180.0;
  return (Eigen::AngleAxisd(d.z() * k, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(d.y() * k, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(d.x() * k, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d euler_xyz_degrees(const Eigen::Matrix3d& R, const Eigen::Vector3d& near) {
  constexpr double pi = std::numbers::pi;
  const Eigen::Vector3d prev = near * (pi / 180.0);
  // R = Rz(z) Ry(y) Rx(x): R20 = -sin y, R21 = cos y sin x, R22 = cos y cos x, R10 = sin z cos y, R00 = cos z cos y.
  const double cy = std::hypot(R(0, 0), R(1, 0));
  Eigen::Vector3d e;
  e.y() = std::atan2(-R(2, 0), cy);
  const bool gimbal = cy < 1e-9;
  if (!gimbal) {
    e.x() = std::atan2(R(2, 1), R(2, 2));
    e.z() = std::atan2(R(1, 0), R(0, 0));
  } else {
    // Only x - z (y = +90°) or x + z (y = -90°) is defined: keep x where it was.
    e.x() = prev.x();
    if (e.y() > 0)
      e.z() = e.x() - std::atan2(R(0, 1), R(1, 1));
    else
      e.z() = std::atan2(-R(0, 1), R(1, 1)) - e.x();
  }
  auto wrap_near = [&](Eigen::Vector3d c) {
    for (int i = 0; i < 3; ++i) c[i] += 2 * pi * std::round((prev[i] - c[i]) / (2 * pi));
    return c;
  };
  Eigen::Vector3d best = wrap_near(e);
  if (!gimbal) {
    const Eigen::Vector3d alt = wrap_near(Eigen::Vector3d(e.x() + pi, pi - e.y(), e.z() + pi));
    if ((alt - prev).cwiseAbs().sum() < (best - prev).cwiseAbs().sum()) best = alt;
  }
  return best * (180.0 / pi);
}

}  // namespace fbx

namespace {

using fbx::FbxBinaryWriter;
using namespace std::string_view_literals;

constexpr std::int32_t kModelVersion = 232;
constexpr std::int32_t kGeometryVersion = 124;
constexpr std::int32_t kNormalLayerVersion = 101;
constexpr std::int32_t kLayerVersion = 100;
constexpr std::int32_t kPoseVersion = 100;
constexpr std::int32_t kSkinVersion = 101;
constexpr std::int32_t kClusterVersion = 100;
constexpr std::int32_t kAnimKeyVersion = 4008;
const char* const kCreator = "ZooWorld - FBX exporter 1.0";

std::string name_class(const std::string& name, std::string_view cls) {
  std::string s = name;
  s.append(fbx::kNameClassSeparator);
  s.append(cls);
  return s;
}

// ---- Properties70 "P" records, typed like Blender's FBX_PROPERTIES_DEFINITIONS.
struct Props {
  FbxBinaryWriter& w;
  void head(std::string_view name, std::string_view t1, std::string_view t2, std::string_view flags) {
    w.begin("P");
    w.prop_string(name);
    w.prop_string(t1);
    w.prop_string(t2);
    w.prop_string(flags);
  }
  void integer(std::string_view n, std::int32_t v) { head(n, "int", "Integer", ""); w.prop_int32(v); w.end(); }
  void boolean(std::string_view n, bool v) { head(n, "bool", "", ""); w.prop_int32(v ? 1 : 0); w.end(); }
  void enumeration(std::string_view n, std::int32_t v) { head(n, "enum", "", ""); w.prop_int32(v); w.end(); }
  void dbl(std::string_view n, double v) { head(n, "double", "Number", ""); w.prop_double(v); w.end(); }
  void number(std::string_view n, double v, std::string_view flags) { head(n, "Number", "", flags); w.prop_double(v); w.end(); }
  void ulonglong(std::string_view n, std::int64_t v) { head(n, "ULongLong", "", ""); w.prop_int64(v); w.end(); }
  void vector3d(std::string_view n, const Eigen::Vector3d& v) { head(n, "Vector3D", "Vector", ""); xyz(v); }
  void color_rgb(std::string_view n, const Eigen::Vector3d& v) { head(n, "ColorRGB", "Color", ""); xyz(v); }
  void kstring(std::string_view n, std::string_view v, std::string_view label = "") {
    head(n, "KString", label, "");
    w.prop_string(v);
    w.end();
  }
  void datetime(std::string_view n, std::string_view v) { head(n, "DateTime", "", ""); w.prop_string(v); w.end(); }
  void ktime(std::string_view n, std::int64_t v) { head(n, "KTime", "Time", ""); w.prop_int64(v); w.end(); }
  void object(std::string_view n) { head(n, "object", "", ""); w.end(); }
  void compound(std::string_view n) { head(n, "Compound", "", ""); w.end(); }
  void lcl(std::string_view n, const Eigen::Vector3d& v, std::string_view flags) { head(n, n, "", flags); xyz(v); }
  void visibility(double v) { head("Visibility", "Visibility", "", "A"); w.prop_double(v); w.end(); }
  void visibility_inheritance(std::int32_t v) {
    head("Visibility Inheritance", "Visibility Inheritance", "", "");
    w.prop_int32(v);
    w.end();
  }

 private:
  void xyz(const Eigen::Vector3d& v) {
    w.prop_double(v.x());
    w.prop_double(v.y());
    w.prop_double(v.z());
    w.end();
  }
};

void rec_i32(FbxBinaryWriter& w, std::string_view name, std::int32_t v) { w.begin(name); w.prop_int32(v); w.end(); }
void rec_i64(FbxBinaryWriter& w, std::string_view name, std::int64_t v) { w.begin(name); w.prop_int64(v); w.end(); }
void rec_f64(FbxBinaryWriter& w, std::string_view name, double v) { w.begin(name); w.prop_double(v); w.end(); }
void rec_str(FbxBinaryWriter& w, std::string_view name, std::string_view v) { w.begin(name); w.prop_string(v); w.end(); }
void rec_matrix(FbxBinaryWriter& w, std::string_view name, const Eigen::Matrix4d& m) {
  w.begin(name);
  w.prop_array(std::span<const double>(m.data(), 16));  // Eigen is column-major, as FBX matrices are
  w.end();
}
template <class T>
void rec_array(FbxBinaryWriter& w, std::string_view name, const std::vector<T>& v) {
  w.begin(name);
  w.prop_array(std::span<const T>(v));
  w.end();
}

void connect_oo(FbxBinaryWriter& w, std::int64_t src, std::int64_t dst) {
  w.begin("C");
  w.prop_string("OO");
  w.prop_int64(src);
  w.prop_int64(dst);
  w.end();
}
void connect_op(FbxBinaryWriter& w, std::int64_t src, std::int64_t dst, std::string_view prop) {
  w.begin("C");
  w.prop_string("OP");
  w.prop_int64(src);
  w.prop_int64(dst);
  w.prop_string(prop);
  w.end();
}

// FBX_FRAMERATES of Blender's fbx_utils.py (first match wins), else 14 = custom.
std::int32_t time_mode_for(double fps) {
  static const std::pair<double, int> table[] = {
      {120.0, 1}, {100.0, 2}, {60.0, 3}, {50.0, 4}, {48.0, 5}, {30.0, 6}, {30.0 / 1.001, 9}, {25.0, 10},
      {24.0, 11}, {24.0 / 1.001, 13}, {96.0, 15}, {72.0, 16}, {60.0 / 1.001, 17}, {120.0 / 1.001, 18}};
  for (const auto& [ref, mode] : table)
    if (std::abs(fps - ref) <= 1e-6 * std::max(fps, ref)) return mode;
  return 14;
}

void check_name(const std::string& name, const std::string& what) {
  const auto nul = name.find('\0');
  if (nul != std::string::npos)
    throw InvalidInput("FBX export: " + what + " '" + name.substr(0, nul) + "\\0...' contains a NUL byte");
}

Eigen::Matrix4d mat4(const Eigen::Isometry3d& T) { return T.matrix(); }

struct Keys {
  std::vector<float> v[9];  // T xyz, R xyz, S xyz
};

// Everything the writer needs, derived from the scene once.
struct Plan {
  const ExportScene& s;
  std::string mesh_name;
  std::string armature_name;
  bool has_armature_null = false;
  std::vector<Eigen::Isometry3d> bind_local;      // per bone, relative to parent bone / armature
  std::vector<Eigen::Vector3d> bind_euler;        // degrees
  std::vector<Keys> keys;                         // per bone
  std::vector<std::int64_t> key_times;
  std::vector<std::vector<std::int32_t>> cluster_index;
  std::vector<std::vector<double>> cluster_weight;

  // UIDs
  std::int64_t next = 1000;
  std::int64_t uid() { return next++; }
  std::int64_t doc_id = 0, geometry_id = 0, mesh_model_id = 0, null_model_id = 0, null_attr_id = 0, pose_id = 0,
               skin_id = 0, stack_id = 0, layer_id = 0;
  std::vector<std::int64_t> bone_model_id, bone_attr_id, cluster_id;
  std::vector<std::array<std::int64_t, 3>> curve_node_id;  // T R S
  std::vector<std::array<std::int64_t, 9>> curve_id;

  explicit Plan(const ExportScene& scene) : s(scene) {}
};

void check_fbx_limits(const ExportScene& s) {
  validate_export_scene(s);
  check_name(s.name, "mesh name");
  for (int b = 0; b < s.bone_count(); ++b) check_name(s.bones[b].name, "name of bone " + std::to_string(b));
  if (!(s.metres_per_unit > 0) || !std::isfinite(s.metres_per_unit))
    throw InvalidInput("FBX export: metres_per_unit must be positive and finite");
  constexpr auto kMax = static_cast<Eigen::Index>(std::numeric_limits<std::int32_t>::max());
  if (s.V.rows() >= kMax || s.F.rows() >= kMax / 3)
    throw InvalidInput("FBX export: mesh '" + s.name + "' is too large for FBX's 32-bit indices");
  const double last = static_cast<double>(s.first_frame) + s.frame_count() - 1;
  const double limit = 9.0e18 / static_cast<double>(fbx::kTicksPerSecond);  // seconds that fit int64 ticks
  if (std::abs(static_cast<double>(s.first_frame)) / s.fps > limit || std::abs(last) / s.fps > limit)
    throw InvalidInput("FBX export: frame times do not fit FBX ticks (first frame " + std::to_string(s.first_frame) +
                       ", fps " + std::to_string(s.fps) + ")");
}

void plan_names(Plan& p) {
  const ExportScene& s = p.s;
  p.mesh_name = s.name.empty() ? std::string("mesh") : s.name;
  p.has_armature_null = root_bone_count(s) > 1;
  p.armature_name = unique_armature_name(s, p.mesh_name);
}

void plan_ids(Plan& p) {
  const int nb = p.s.bone_count();
  p.doc_id = p.uid();
  p.geometry_id = p.uid();
  p.mesh_model_id = p.uid();
  if (p.has_armature_null) {
    p.null_model_id = p.uid();
    p.null_attr_id = p.uid();
  }
  p.pose_id = p.uid();
  p.skin_id = p.uid();
  p.stack_id = p.uid();
  p.layer_id = p.uid();
  p.bone_model_id.resize(nb);
  p.bone_attr_id.resize(nb);
  p.cluster_id.resize(nb);
  p.curve_node_id.resize(nb);
  p.curve_id.resize(nb);
  for (int b = 0; b < nb; ++b) {
    p.bone_model_id[b] = p.uid();
    p.bone_attr_id[b] = p.uid();
    p.cluster_id[b] = p.uid();
    for (auto& id : p.curve_node_id[b]) id = p.uid();
    for (auto& id : p.curve_id[b]) id = p.uid();
  }
}

// Local transform of bone b given every bone's global frame (the armature sits at the origin).
Eigen::Isometry3d local_of(const ExportScene& s, const std::vector<Eigen::Isometry3d>& global, int b) {
  return bone_local(s, global, b);  // shared with the glTF exporter (export_scene.h)
}

void plan_skin(Plan& p) {
  const ExportScene& s = p.s;
  const int nb = s.bone_count();
  p.cluster_index.assign(nb, {});
  p.cluster_weight.assign(nb, {});
  const Eigen::Index n = s.V.rows(), K = s.influence_weight.cols();
  std::vector<std::size_t> count(nb, 0);
  for (Eigen::Index v = 0; v < n; ++v)
    for (Eigen::Index k = 0; k < K; ++k)
      if (s.influence_weight(v, k) > 0) ++count[s.influence_bone(v, k)];
  for (int b = 0; b < nb; ++b) {
    p.cluster_index[b].reserve(count[b]);
    p.cluster_weight[b].reserve(count[b]);
  }
  for (Eigen::Index v = 0; v < n; ++v) {
    for (Eigen::Index k = 0; k < K; ++k) {
      const double w = s.influence_weight(v, k);
      if (!(w > 0)) continue;
      const int b = s.influence_bone(v, k);
      // The same bone twice in one row (allowed by ExportScene): one cluster entry with the summed weight.
      auto& idx = p.cluster_index[b];
      if (!idx.empty() && idx.back() == static_cast<std::int32_t>(v))
        p.cluster_weight[b].back() += w;
      else {
        idx.push_back(static_cast<std::int32_t>(v));
        p.cluster_weight[b].push_back(w);
      }
    }
  }
}

void plan_animation(Plan& p, const ProgressCallback& progress) {
  const ExportScene& s = p.s;
  const int nb = s.bone_count(), nf = s.frame_count();
  p.bind_local.resize(nb);
  p.bind_euler.resize(nb);
  std::vector<Eigen::Isometry3d> bind_global(nb);
  for (int b = 0; b < nb; ++b) bind_global[b] = s.bones[b].bind_global;
  for (int b = 0; b < nb; ++b) {
    p.bind_local[b] = local_of(s, bind_global, b);
    p.bind_euler[b] = fbx::euler_xyz_degrees(p.bind_local[b].linear());
  }
  p.key_times.resize(nf);
  for (int k = 0; k < nf; ++k) p.key_times[k] = fbx::frame_to_ticks(static_cast<double>(s.first_frame) + k, s.fps);
  p.keys.assign(nb, {});
  for (auto& kb : p.keys)
    for (auto& c : kb.v) c.resize(nf);
  std::vector<Eigen::Vector3d> prev = p.bind_euler;
  for (int k = 0; k < nf; ++k) {
    if (k % 16 == 0) report_progress(progress, 0.05 + 0.25 * k / nf, "animation");
    const std::vector<Eigen::Isometry3d>& g = s.frames[k];
    for (int b = 0; b < nb; ++b) {
      const Eigen::Isometry3d L = local_of(s, g, b);
      const Eigen::Vector3d t = L.translation();
      const Eigen::Vector3d r = fbx::euler_xyz_degrees(L.linear(), prev[b]);
      prev[b] = r;
      Keys& kb = p.keys[b];
      for (int i = 0; i < 3; ++i) {
        kb.v[i][k] = static_cast<float>(t[i]);
        kb.v[3 + i][k] = static_cast<float>(r[i]);
        kb.v[6 + i][k] = 1.0f;
      }
    }
  }
}

// ------------------------------------------------------------------------------------------------ sections

void write_header(FbxBinaryWriter& w, const Plan& p, std::uint32_t version) {
  w.begin("FBXHeaderExtension");
  rec_i32(w, "FBXHeaderVersion", 1003);
  rec_i32(w, "FBXVersion", static_cast<std::int32_t>(version));
  rec_i32(w, "EncryptionType", 0);
  w.begin("CreationTimeStamp");  // fixed, like CreationTime below: the same scene gives the same bytes
  rec_i32(w, "Version", 1000);
  rec_i32(w, "Year", 1970);
  rec_i32(w, "Month", 1);
  rec_i32(w, "Day", 1);
  rec_i32(w, "Hour", 10);
  rec_i32(w, "Minute", 0);
  rec_i32(w, "Second", 0);
  rec_i32(w, "Millisecond", 0);
  w.end();
  rec_str(w, "Creator", kCreator);
  w.begin("SceneInfo");
  w.prop_string(name_class("GlobalInfo", "SceneInfo"));
  w.prop_string("UserData");
  rec_str(w, "Type", "UserData");
  rec_i32(w, "Version", 100);
  w.begin("MetaData");
  rec_i32(w, "Version", 100);
  for (const char* key : {"Title", "Subject", "Author", "Keywords", "Revision", "Comment"}) rec_str(w, key, "");
  w.end();
  w.begin("Properties70");
  Props P{w};
  const std::string file = p.mesh_name + ".fbx";
  P.kstring("DocumentUrl", file, "Url");
  P.kstring("SrcDocumentUrl", file, "Url");
  for (const char* group : {"Original", "LastSaved"}) {
    const std::string g = group;
    P.compound(g);
    P.kstring(g + "|ApplicationVendor", "ZooWorld");
    P.kstring(g + "|ApplicationName", "ZooWorld");
    P.kstring(g + "|ApplicationVersion", "0.1");
    P.datetime(g + "|DateTime_GMT", "01/01/1970 00:00:00.000");
    if (g == "Original") P.kstring(g + "|FileName", file);
  }
  w.end();
  w.end();  // SceneInfo
  w.end();  // FBXHeaderExtension

  w.begin("FileId");
  w.prop_raw(fbx::kFileId);
  w.end();
  rec_str(w, "CreationTime", fbx::kCreationTime);
  rec_str(w, "Creator", kCreator);
}

void write_global_settings(FbxBinaryWriter& w, const Plan& p) {
  const ExportScene& s = p.s;
  w.begin("GlobalSettings");
  rec_i32(w, "Version", 1000);
  w.begin("Properties70");
  Props P{w};
  // Blender's RIGHT_HAND_AXES: Y-up = ('Y', '-Z'), Z-up = ('Z', 'Y'); X is the coord axis in both.
  const bool y_up = s.up == UpAxis::Y;
  P.integer("UpAxis", y_up ? 1 : 2);
  P.integer("UpAxisSign", 1);
  P.integer("FrontAxis", y_up ? 2 : 1);
  P.integer("FrontAxisSign", y_up ? 1 : -1);
  P.integer("CoordAxis", 0);
  P.integer("CoordAxisSign", 1);
  P.integer("OriginalUpAxis", -1);
  P.integer("OriginalUpAxisSign", 1);
  P.dbl("UnitScaleFactor", 100.0 * s.metres_per_unit);
  P.dbl("OriginalUnitScaleFactor", 100.0 * s.metres_per_unit);
  P.color_rgb("AmbientColor", Eigen::Vector3d::Zero());
  P.kstring("DefaultCamera", "Producer Perspective");
  P.enumeration("TimeMode", time_mode_for(s.fps));
  P.ktime("TimeSpanStart", p.key_times.front());
  P.ktime("TimeSpanStop", p.key_times.back());
  P.dbl("CustomFrameRate", s.fps);
  w.end();
  w.end();
}

void write_documents(FbxBinaryWriter& w, const Plan& p) {
  w.begin("Documents");
  rec_i32(w, "Count", 1);
  w.begin("Document");
  w.prop_int64(p.doc_id);
  w.prop_string("Scene");
  w.prop_string("Scene");
  w.begin("Properties70");
  Props P{w};
  P.object("SourceObject");
  P.kstring("ActiveAnimStackName", p.mesh_name);
  w.end();
  rec_i64(w, "RootNode", 0);
  w.end();
  w.end();
  w.begin("References");
  w.end();
}

void write_model_template(Props& P) {
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero(), one = Eigen::Vector3d::Ones();
  P.enumeration("QuaternionInterpolate", 0);
  P.vector3d("RotationOffset", zero);
  P.vector3d("RotationPivot", zero);
  P.vector3d("ScalingOffset", zero);
  P.vector3d("ScalingPivot", zero);
  P.boolean("TranslationActive", false);
  P.vector3d("TranslationMin", zero);
  P.vector3d("TranslationMax", zero);
  for (const char* n : {"TranslationMinX", "TranslationMinY", "TranslationMinZ", "TranslationMaxX", "TranslationMaxY",
                        "TranslationMaxZ"})
    P.boolean(n, false);
  P.enumeration("RotationOrder", 0);
  P.boolean("RotationSpaceForLimitOnly", false);
  P.dbl("RotationStiffnessX", 0);
  P.dbl("RotationStiffnessY", 0);
  P.dbl("RotationStiffnessZ", 0);
  P.dbl("AxisLen", 10.0);
  P.vector3d("PreRotation", zero);
  P.vector3d("PostRotation", zero);
  P.boolean("RotationActive", false);
  P.vector3d("RotationMin", zero);
  P.vector3d("RotationMax", zero);
  for (const char* n : {"RotationMinX", "RotationMinY", "RotationMinZ", "RotationMaxX", "RotationMaxY", "RotationMaxZ"})
    P.boolean(n, false);
  P.enumeration("InheritType", 0);
  P.boolean("ScalingActive", false);
  P.vector3d("ScalingMin", zero);
  P.vector3d("ScalingMax", one);
  for (const char* n : {"ScalingMinX", "ScalingMinY", "ScalingMinZ", "ScalingMaxX", "ScalingMaxY", "ScalingMaxZ"})
    P.boolean(n, false);
  P.vector3d("GeometricTranslation", zero);
  P.vector3d("GeometricRotation", zero);
  P.vector3d("GeometricScaling", one);
  for (const char* n : {"MinDampRangeX", "MinDampRangeY", "MinDampRangeZ", "MaxDampRangeX", "MaxDampRangeY",
                        "MaxDampRangeZ", "MinDampStrengthX", "MinDampStrengthY", "MinDampStrengthZ",
                        "MaxDampStrengthX", "MaxDampStrengthY", "MaxDampStrengthZ", "PreferedAngleX",
                        "PreferedAngleY", "PreferedAngleZ"})
    P.dbl(n, 0);
  P.object("LookAtProperty");
  P.object("UpVectorProperty");
  P.boolean("Show", true);
  P.boolean("NegativePercentShapeSupport", true);
  P.integer("DefaultAttributeIndex", -1);
  P.boolean("Freeze", false);
  P.boolean("LODBox", false);
  P.lcl("Lcl Translation", zero, "A");
  P.lcl("Lcl Rotation", zero, "A");
  P.lcl("Lcl Scaling", one, "A");
  P.visibility(1.0);
  P.visibility_inheritance(1);
}

void write_definitions(FbxBinaryWriter& w, const Plan& p) {
  const int nb = p.s.bone_count();
  const int n_attr = nb + (p.has_armature_null ? 1 : 0);
  const int n_model = 1 + nb + (p.has_armature_null ? 1 : 0);
  const int n_deformer = 1 + nb;
  const int n_curve_nodes = 3 * nb, n_curves = 9 * nb;
  const int total = 1 + n_attr + 1 + n_model + 1 + n_deformer + 1 + 1 + n_curve_nodes + n_curves;

  w.begin("Definitions");
  rec_i32(w, "Version", 100);
  rec_i32(w, "Count", total);
  auto object_type = [&](std::string_view type, int count) {
    w.begin("ObjectType");
    w.prop_string(type);
    rec_i32(w, "Count", count);
  };
  auto template_begin = [&](std::string_view cls) {
    w.begin("PropertyTemplate");
    w.prop_string(cls);
    w.begin("Properties70");
  };
  auto template_end = [&] {
    w.end();  // Properties70
    w.end();  // PropertyTemplate
  };
  Props P{w};

  object_type("GlobalSettings", 1);
  w.end();
  // NodeAttribute: LimbNodes outnumber the armature's Null; Blender then writes the (empty) LimbNode template,
  // i.e. none, and spells the Null's properties out on the Null itself.
  object_type("NodeAttribute", n_attr);
  w.end();
  object_type("Geometry", 1);
  template_begin("FbxMesh");
  P.color_rgb("Color", Eigen::Vector3d::Constant(0.8));
  P.vector3d("BBoxMin", Eigen::Vector3d::Zero());
  P.vector3d("BBoxMax", Eigen::Vector3d::Zero());
  P.boolean("Primary Visibility", true);
  P.boolean("Casts Shadows", true);
  P.boolean("Receive Shadows", true);
  template_end();
  w.end();
  object_type("Model", n_model);
  template_begin("FbxNode");
  write_model_template(P);
  template_end();
  w.end();
  object_type("Pose", 1);
  w.end();
  object_type("Deformer", n_deformer);
  w.end();
  object_type("AnimationStack", 1);
  template_begin("FbxAnimStack");
  P.kstring("Description", "");
  P.ktime("LocalStart", 0);
  P.ktime("LocalStop", 0);
  P.ktime("ReferenceStart", 0);
  P.ktime("ReferenceStop", 0);
  template_end();
  w.end();
  object_type("AnimationLayer", 1);
  template_begin("FbxAnimLayer");
  P.number("Weight", 100.0, "A");
  P.boolean("Mute", false);
  P.boolean("Solo", false);
  P.boolean("Lock", false);
  P.color_rgb("Color", Eigen::Vector3d::Constant(0.8));
  P.enumeration("BlendMode", 0);
  P.enumeration("RotationAccumulationMode", 0);
  P.enumeration("ScaleAccumulationMode", 0);
  P.ulonglong("BlendModeBypass", 0);
  template_end();
  w.end();
  object_type("AnimationCurveNode", n_curve_nodes);
  template_begin("FbxAnimCurveNode");
  P.compound("d");
  template_end();
  w.end();
  object_type("AnimationCurve", n_curves);
  w.end();
  w.end();  // Definitions
}

// Edges: for each undirected edge, the polygon-vertex index where it first starts (Blender's layout).
std::vector<std::int32_t> edge_loops(const Triangles& F) {
  const std::int64_t n = F.rows() * 3;
  std::vector<std::pair<std::uint64_t, std::int32_t>> e(static_cast<std::size_t>(n));
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int j = 0; j < 3; ++j) {
      const auto a = static_cast<std::uint64_t>(static_cast<std::uint32_t>(F(f, j)));
      const auto b = static_cast<std::uint64_t>(static_cast<std::uint32_t>(F(f, (j + 1) % 3)));
      e[static_cast<std::size_t>(3 * f + j)] = {std::min(a, b) << 32 | std::max(a, b), static_cast<std::int32_t>(3 * f + j)};
    }
  std::sort(e.begin(), e.end());
  std::vector<std::int32_t> out;
  out.reserve(e.size() / 2 + 1);
  for (std::size_t i = 0; i < e.size(); ++i)
    if (i == 0 || e[i].first != e[i - 1].first) out.push_back(e[i].second);
  std::sort(out.begin(), out.end());
  return out;
}

void write_geometry(FbxBinaryWriter& w, const Plan& p, const ProgressCallback& progress) {
  const ExportScene& s = p.s;
  w.begin("Geometry");
  w.prop_int64(p.geometry_id);
  w.prop_string(name_class(p.mesh_name, "Geometry"));
  w.prop_string("Mesh");
  w.begin("Properties70");
  w.end();
  rec_i32(w, "GeometryVersion", kGeometryVersion);
  w.begin("Vertices");
  w.prop_array(std::span<const double>(s.V.data(), static_cast<std::size_t>(s.V.size())));
  w.end();
  std::vector<std::int32_t> pvi(static_cast<std::size_t>(s.F.size()));
  for (Eigen::Index f = 0; f < s.F.rows(); ++f) {
    pvi[static_cast<std::size_t>(3 * f)] = s.F(f, 0);
    pvi[static_cast<std::size_t>(3 * f + 1)] = s.F(f, 1);
    pvi[static_cast<std::size_t>(3 * f + 2)] = ~s.F(f, 2);  // last index of a polygon: -(i + 1)
  }
  rec_array(w, "PolygonVertexIndex", pvi);
  rec_array(w, "Edges", edge_loops(s.F));
  report_progress(progress, 0.45, "geometry");

  const Points N = s.N.rows() == s.V.rows() ? s.N : vertex_normals(s.V, s.F);
  w.begin("LayerElementNormal");
  w.prop_int32(0);
  rec_i32(w, "Version", kNormalLayerVersion);
  rec_str(w, "Name", "");
  rec_str(w, "MappingInformationType", "ByVertice");
  rec_str(w, "ReferenceInformationType", "Direct");
  w.begin("Normals");
  w.prop_array(std::span<const double>(N.data(), static_cast<std::size_t>(N.size())));
  w.end();
  w.end();
  w.begin("Layer");
  w.prop_int32(0);
  rec_i32(w, "Version", kLayerVersion);
  w.begin("LayerElement");
  rec_str(w, "Type", "LayerElementNormal");
  rec_i32(w, "TypedIndex", 0);
  w.end();
  w.end();
  w.end();  // Geometry
}

void write_model_tail(FbxBinaryWriter& w) {
  rec_i32(w, "MultiLayer", 0);
  rec_i32(w, "MultiTake", 0);
  w.begin("Shading");
  w.prop_bool(true);
  w.end();
  rec_str(w, "Culling", "CullingOff");
}

/// One Model object (mesh, armature null or limb node): id, name, type, Version, Properties70 with what
/// `props` adds first and then DefaultAttributeIndex 0 and InheritType 1, then the common tail.
template <class AddProps>
void write_model(FbxBinaryWriter& w, std::int64_t id, const std::string& name, const char* type, AddProps&& props) {
  w.begin("Model");
  w.prop_int64(id);
  w.prop_string(name_class(name, "Model"));
  w.prop_string(type);
  rec_i32(w, "Version", kModelVersion);
  w.begin("Properties70");
  {
    Props P{w};
    props(P);
    P.integer("DefaultAttributeIndex", 0);
    P.enumeration("InheritType", 1);
  }
  w.end();
  write_model_tail(w);
  w.end();
}

void write_models(FbxBinaryWriter& w, const Plan& p) {
  const ExportScene& s = p.s;
  if (p.has_armature_null) {
    w.begin("NodeAttribute");
    w.prop_int64(p.null_attr_id);
    w.prop_string(name_class(p.armature_name, "NodeAttribute"));
    w.prop_string("Null");
    rec_str(w, "TypeFlags", "Null");
    w.begin("Properties70");
    Props P{w};
    P.color_rgb("Color", Eigen::Vector3d::Constant(0.8));
    P.dbl("Size", 100.0);
    P.enumeration("Look", 1);
    w.end();
    w.end();
  }
  // Mesh model (at the origin, not parented: skinned meshes are not children of their armature in FBX).
  write_model(w, p.mesh_model_id, p.mesh_name, "Mesh", [](Props&) {});
  if (p.has_armature_null) write_model(w, p.null_model_id, p.armature_name, "Null", [](Props&) {});
  for (int b = 0; b < s.bone_count(); ++b)
    write_model(w, p.bone_model_id[b], s.bones[b].name, "LimbNode", [&](Props& P) {
      P.lcl("Lcl Translation", p.bind_local[b].translation(), "A+");
      P.lcl("Lcl Rotation", p.bind_euler[b], "A+");
      P.lcl("Lcl Scaling", Eigen::Vector3d::Ones(), "A+");
    });
  for (int b = 0; b < s.bone_count(); ++b) {
    w.begin("NodeAttribute");
    w.prop_int64(p.bone_attr_id[b]);
    w.prop_string(name_class(s.bones[b].name, "NodeAttribute"));
    w.prop_string("LimbNode");
    rec_str(w, "TypeFlags", "Skeleton");
    w.begin("Properties70");
    w.end();
    w.end();
  }
}

void write_skin(FbxBinaryWriter& w, const Plan& p, const ProgressCallback& progress) {
  const ExportScene& s = p.s;
  const Eigen::Matrix4d I = Eigen::Matrix4d::Identity();  // mesh and armature sit at the origin
  w.begin("Pose");
  w.prop_int64(p.pose_id);
  w.prop_string(name_class(p.mesh_name, "Pose"));
  w.prop_string("BindPose");
  rec_str(w, "Type", "BindPose");
  rec_i32(w, "Version", kPoseVersion);
  rec_i32(w, "NbPoseNodes", 1 + (p.has_armature_null ? 1 : 0) + s.bone_count());
  auto pose_node = [&](std::int64_t id, const Eigen::Matrix4d& m) {
    w.begin("PoseNode");
    rec_i64(w, "Node", id);
    rec_matrix(w, "Matrix", m);
    w.end();
  };
  pose_node(p.mesh_model_id, I);
  if (p.has_armature_null) pose_node(p.null_model_id, I);
  for (int b = 0; b < s.bone_count(); ++b) pose_node(p.bone_model_id[b], mat4(s.bones[b].bind_global));
  w.end();

  w.begin("Deformer");
  w.prop_int64(p.skin_id);
  w.prop_string(name_class(p.has_armature_null ? p.armature_name : p.mesh_name, "Deformer"));
  w.prop_string("Skin");
  rec_i32(w, "Version", kSkinVersion);
  rec_f64(w, "Link_DeformAcuracy", 50.0);
  w.end();

  for (int b = 0; b < s.bone_count(); ++b) {
    if (b % 8 == 0) report_progress(progress, 0.5 + 0.3 * b / s.bone_count(), "skin");
    w.begin("Deformer");
    w.prop_int64(p.cluster_id[b]);
    w.prop_string(name_class(s.bones[b].name, "SubDeformer"));
    w.prop_string("Cluster");
    rec_i32(w, "Version", kClusterVersion);
    w.begin("UserData");
    w.prop_string("");
    w.prop_string("");
    w.end();
    if (!p.cluster_index[b].empty()) {  // an unused bone: no Indexes / Weights, like Blender's exporter
      rec_array(w, "Indexes", p.cluster_index[b]);
      rec_array(w, "Weights", p.cluster_weight[b]);
    }
    rec_matrix(w, "Transform", mat4(s.bones[b].bind_global.inverse()));  // bind⁻¹ · mesh (mesh = identity)
    rec_matrix(w, "TransformLink", mat4(s.bones[b].bind_global));
    rec_matrix(w, "TransformAssociateModel", I);
    w.end();
  }
}

void write_animation(FbxBinaryWriter& w, const Plan& p) {
  const ExportScene& s = p.s;
  const std::int64_t start = p.key_times.front(), stop = p.key_times.back();
  w.begin("AnimationStack");
  w.prop_int64(p.stack_id);
  w.prop_string(name_class(p.mesh_name, "AnimStack"));
  w.prop_string("");
  w.begin("Properties70");
  {
    Props P{w};
    P.ktime("LocalStart", start);
    P.ktime("LocalStop", stop);
    P.ktime("ReferenceStart", start);
    P.ktime("ReferenceStop", stop);
  }
  w.end();
  w.end();
  w.begin("AnimationLayer");
  w.prop_int64(p.layer_id);
  w.prop_string(name_class(p.mesh_name, "AnimLayer"));
  w.prop_string("");
  w.end();

  // KeyAttrFlags of every key: linear interpolation, auto / generic-clamp-progressive tangents (Blender's).
  const std::vector<std::int32_t> flags{1 << 2 | 1 << 8 | 1 << 13 | 1 << 14};
  const std::vector<float> attr_data{0.0f, 0.0f, 9.419963346924634e-30f, 0.0f};
  const std::vector<std::int32_t> ref_count{s.frame_count()};
  static constexpr std::string_view kNodeNames[3] = {"T", "R", "S"};
  static constexpr std::string_view kChannels[3] = {"d|X", "d|Y", "d|Z"};
  for (int b = 0; b < s.bone_count(); ++b) {
    const Eigen::Vector3d defaults[3] = {p.bind_local[b].translation(), p.bind_euler[b], Eigen::Vector3d::Ones()};
    for (int g = 0; g < 3; ++g) {
      w.begin("AnimationCurveNode");
      w.prop_int64(p.curve_node_id[b][g]);
      w.prop_string(name_class(std::string(kNodeNames[g]), "AnimCurveNode"));
      w.prop_string("");
      w.begin("Properties70");
      Props P{w};
      for (int c = 0; c < 3; ++c) P.number(kChannels[c], defaults[g][c], "A");
      w.end();
      w.end();
      for (int c = 0; c < 3; ++c) {
        w.begin("AnimationCurve");
        w.prop_int64(p.curve_id[b][3 * g + c]);
        w.prop_string(name_class("", "AnimCurve"));
        w.prop_string("");
        rec_f64(w, "Default", defaults[g][c]);
        rec_i32(w, "KeyVer", kAnimKeyVersion);
        rec_array(w, "KeyTime", p.key_times);
        rec_array(w, "KeyValueFloat", p.keys[b].v[3 * g + c]);
        rec_array(w, "KeyAttrFlags", flags);
        rec_array(w, "KeyAttrDataFloat", attr_data);
        rec_array(w, "KeyAttrRefCount", ref_count);
        w.end();
      }
    }
  }
}

void write_connections(FbxBinaryWriter& w, const Plan& p) {
  const ExportScene& s = p.s;
  w.begin("Connections");
  connect_oo(w, p.mesh_model_id, 0);
  if (p.has_armature_null) connect_oo(w, p.null_model_id, 0);
  for (int b = 0; b < s.bone_count(); ++b) {
    const int parent = s.bones[b].parent;
    connect_oo(w, p.bone_model_id[b], parent >= 0 ? p.bone_model_id[parent] : p.null_model_id);  // 0 = scene root
  }
  for (int b = 0; b < s.bone_count(); ++b) connect_oo(w, p.bone_attr_id[b], p.bone_model_id[b]);
  if (p.has_armature_null) connect_oo(w, p.null_attr_id, p.null_model_id);
  connect_oo(w, p.geometry_id, p.mesh_model_id);
  connect_oo(w, p.skin_id, p.geometry_id);
  for (int b = 0; b < s.bone_count(); ++b) {
    connect_oo(w, p.cluster_id[b], p.skin_id);
    connect_oo(w, p.bone_model_id[b], p.cluster_id[b]);
  }
  connect_oo(w, p.layer_id, p.stack_id);
  static constexpr std::string_view kProps[3] = {"Lcl Translation", "Lcl Rotation", "Lcl Scaling"};
  static constexpr std::string_view kChannels[3] = {"d|X", "d|Y", "d|Z"};
  for (int b = 0; b < s.bone_count(); ++b)
    for (int g = 0; g < 3; ++g) {
      connect_oo(w, p.curve_node_id[b][g], p.layer_id);
      connect_op(w, p.curve_node_id[b][g], p.bone_model_id[b], kProps[g]);
      for (int c = 0; c < 3; ++c) connect_op(w, p.curve_id[b][3 * g + c], p.curve_node_id[b][g], kChannels[c]);
    }
  w.end();
}

void write_takes(FbxBinaryWriter& w, const Plan& p) {
  w.begin("Takes");
  rec_str(w, "Current", "");
  w.begin("Take");
  w.prop_string(p.mesh_name);
  rec_str(w, "FileName", p.mesh_name + ".tak");
  for (const char* n : {"LocalTime", "ReferenceTime"}) {
    w.begin(n);
    w.prop_int64(p.key_times.front());
    w.prop_int64(p.key_times.back());
    w.end();
  }
  w.end();
  w.end();
}

}  // namespace

std::string fbx_bytes(const ExportScene& scene, const FbxExportOptions& options, const ProgressCallback& progress) {
  report_progress(progress, 0.0, "checking");
  check_fbx_limits(scene);
  Plan p(scene);
  plan_names(p);
  plan_ids(p);
  plan_skin(p);
  plan_animation(p, progress);  // also the bind-pose locals the models need

  fbx::WriterOptions wo;
  wo.version = options.version;
  wo.compress_arrays = options.compress_arrays;
  FbxBinaryWriter w(wo);
  report_progress(progress, 0.3, "header");
  write_header(w, p, options.version);
  write_global_settings(w, p);
  write_documents(w, p);
  write_definitions(w, p);
  w.begin("Objects");
  write_geometry(w, p, progress);
  write_models(w, p);
  write_skin(w, p, progress);
  report_progress(progress, 0.85, "animation curves");
  write_animation(w, p);
  w.end();
  write_connections(w, p);
  write_takes(w, p);
  return w.finish();
}

void write_fbx(const std::string& path, const ExportScene& scene, const FbxExportOptions& options,
               const ProgressCallback& progress) {
  std::string bytes = fbx_bytes(scene, options, progress);
  report_progress(progress, 0.95, "writing");
  fbx::write_file_atomically(path, bytes);
  if (progress) progress(1.0, "done");  // the file is in place: a late "cancel" changes nothing
}

void write_fbx(const std::string& path, const ExportScene& scene, const ProgressCallback& progress) {
  write_fbx(path, scene, FbxExportOptions{}, progress);
}

}  // namespace zoo
