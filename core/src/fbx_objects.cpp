// The FBX file's Objects (geometry, models, bind pose and skin, animation curves) and Connections.
#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include "fbx_records.h"
#include "fbx_sections.h"

namespace zoo::fbx::detail {

namespace {

std::vector<std::int32_t> edge_loops(const Triangles& F) {
  const std::int64_t n = F.rows() * 3;
  std::vector<std::pair<std::uint64_t, std::int32_t>> e(static_cast<std::size_t>(n));
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int j = 0; j < 3; ++j) {
      const auto a = static_cast<std::uint64_t>(static_cast<std::uint32_t>(F(f, j)));
      const auto b = static_cast<std::uint64_t>(static_cast<std::uint32_t>(F(f, (j + 1) % 3)));
      e[static_cast<std::size_t>(3 * f + j)] = {std::min(a, b) << 32 | std::max(a, b),
                                                static_cast<std::int32_t>(3 * f + j)};
    }
  std::sort(e.begin(), e.end());
  std::vector<std::int32_t> out;
  out.reserve(e.size() / 2 + 1);
  for (std::size_t i = 0; i < e.size(); ++i)
    if (i == 0 || e[i].first != e[i - 1].first) out.push_back(e[i].second);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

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

namespace {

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

}  // namespace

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
      // What an importer needs to rebuild the skeleton (rig_import.h), as user properties.
      const ExportBone& eb = s.bones[b];
      if (!eb.head_joint.empty()) P.kstring("zooworld_head_joint", eb.head_joint);
      if (eb.tail) P.kstring("zooworld_tail", bone_tail_property(*eb.tail, eb.bind_global));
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

}  // namespace zoo::fbx::detail
