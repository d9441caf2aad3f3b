// The FBX file's document-level sections: header extension, global settings (axes, unit, time span),
// documents, definitions with their property templates, and takes.
#include <cmath>
#include <string>
#include <utility>
#include <string_view>

#include "fbx_records.h"
#include "fbx_sections.h"

namespace zoo::fbx::detail {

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
  w.prop_raw(kFileId);
  w.end();
  rec_str(w, "CreationTime", kCreationTime);
  rec_str(w, "Creator", kCreator);
}

void write_global_settings(FbxBinaryWriter& w, const Plan& p) {
  const ExportScene& s = p.s;
  w.begin("GlobalSettings");
  rec_i32(w, "Version", 1000);
  w.begin("Properties70");
  Props P{w};
  // The coordinates are written as they are and the axes declared: up = the scene's up, coord = +X (+Y when up
  // is ±X), front = coord × up. That is Blender's RIGHT_HAND_AXES entry of each up: Y-up ('Y', '-Z'), Z-up
  // ('Z', 'Y'), −Y ('-Y', 'Z'), −Z ('-Z', '-Y'), X ('X', 'Z'), −X ('-X', '-Z').
  const Vec3 up = up_vector(s.up);
  const Vec3 coord = std::abs(up.x()) > 0.5 ? Vec3::UnitY() : Vec3::UnitX();
  const Vec3 front = coord.cross(up);
  auto axis_of = [](const Vec3& v) {
    int a = 0;
    v.cwiseAbs().maxCoeff(&a);
    return std::pair<int, int>(a, v(a) > 0 ? 1 : -1);
  };
  P.integer("UpAxis", axis_of(up).first);
  P.integer("UpAxisSign", axis_of(up).second);
  P.integer("FrontAxis", axis_of(front).first);
  P.integer("FrontAxisSign", axis_of(front).second);
  P.integer("CoordAxis", axis_of(coord).first);
  P.integer("CoordAxisSign", axis_of(coord).second);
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

namespace {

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
                        "MaxDampRangeZ", "MinDampStrengthX", "MinDampStrengthY", "MinDampStrengthZ", "MaxDampStrengthX",
                        "MaxDampStrengthY", "MaxDampStrengthZ", "PreferedAngleX", "PreferedAngleY", "PreferedAngleZ"})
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

}  // namespace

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

}  // namespace zoo::fbx::detail
