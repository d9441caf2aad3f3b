#pragma once
// Internal to the FBX exporter: the record helpers (Properties70 "P" records typed like Blender's
// FBX_PROPERTIES_DEFINITIONS, single-value records, connections) and the object versions it writes.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "zoo/fbx_binary.h"

namespace zoo::fbx::detail {

inline constexpr std::int32_t kModelVersion = 232;
inline constexpr std::int32_t kGeometryVersion = 124;
inline constexpr std::int32_t kNormalLayerVersion = 101;
inline constexpr std::int32_t kLayerVersion = 100;
inline constexpr std::int32_t kPoseVersion = 100;
inline constexpr std::int32_t kSkinVersion = 101;
inline constexpr std::int32_t kClusterVersion = 100;
inline constexpr std::int32_t kAnimKeyVersion = 4008;
inline constexpr const char* kCreator = "ZooWorld - FBX exporter 1.0";

inline std::string name_class(const std::string& name, std::string_view cls) {
  std::string s = name;
  s.append(fbx::kNameClassSeparator);
  s.append(cls);
  return s;
}

// Properties70 "P" records, typed like Blender's FBX_PROPERTIES_DEFINITIONS.
struct Props {
  FbxBinaryWriter& w;
  void head(std::string_view name, std::string_view t1, std::string_view t2, std::string_view flags) {
    w.begin("P");
    w.prop_string(name);
    w.prop_string(t1);
    w.prop_string(t2);
    w.prop_string(flags);
  }
  void integer(std::string_view n, std::int32_t v) {
    head(n, "int", "Integer", "");
    w.prop_int32(v);
    w.end();
  }
  void boolean(std::string_view n, bool v) {
    head(n, "bool", "", "");
    w.prop_int32(v ? 1 : 0);
    w.end();
  }
  void enumeration(std::string_view n, std::int32_t v) {
    head(n, "enum", "", "");
    w.prop_int32(v);
    w.end();
  }
  void dbl(std::string_view n, double v) {
    head(n, "double", "Number", "");
    w.prop_double(v);
    w.end();
  }
  void number(std::string_view n, double v, std::string_view flags) {
    head(n, "Number", "", flags);
    w.prop_double(v);
    w.end();
  }
  void ulonglong(std::string_view n, std::int64_t v) {
    head(n, "ULongLong", "", "");
    w.prop_int64(v);
    w.end();
  }
  void vector3d(std::string_view n, const Eigen::Vector3d& v) {
    head(n, "Vector3D", "Vector", "");
    xyz(v);
  }
  void color_rgb(std::string_view n, const Eigen::Vector3d& v) {
    head(n, "ColorRGB", "Color", "");
    xyz(v);
  }
  void kstring(std::string_view n, std::string_view v, std::string_view label = "") {
    head(n, "KString", label, "");
    w.prop_string(v);
    w.end();
  }
  void datetime(std::string_view n, std::string_view v) {
    head(n, "DateTime", "", "");
    w.prop_string(v);
    w.end();
  }
  void ktime(std::string_view n, std::int64_t v) {
    head(n, "KTime", "Time", "");
    w.prop_int64(v);
    w.end();
  }
  void object(std::string_view n) {
    head(n, "object", "", "");
    w.end();
  }
  void compound(std::string_view n) {
    head(n, "Compound", "", "");
    w.end();
  }
  void lcl(std::string_view n, const Eigen::Vector3d& v, std::string_view flags) {
    head(n, n, "", flags);
    xyz(v);
  }
  void visibility(double v) {
    head("Visibility", "Visibility", "", "A");
    w.prop_double(v);
    w.end();
  }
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

inline void rec_i32(FbxBinaryWriter& w, std::string_view name, std::int32_t v) {
  w.begin(name);
  w.prop_int32(v);
  w.end();
}
inline void rec_i64(FbxBinaryWriter& w, std::string_view name, std::int64_t v) {
  w.begin(name);
  w.prop_int64(v);
  w.end();
}
inline void rec_f64(FbxBinaryWriter& w, std::string_view name, double v) {
  w.begin(name);
  w.prop_double(v);
  w.end();
}
inline void rec_str(FbxBinaryWriter& w, std::string_view name, std::string_view v) {
  w.begin(name);
  w.prop_string(v);
  w.end();
}
inline void rec_matrix(FbxBinaryWriter& w, std::string_view name, const Eigen::Matrix4d& m) {
  w.begin(name);
  w.prop_array(std::span<const double>(m.data(), 16));  // Eigen is column-major, as FBX matrices are
  w.end();
}
template <class T>
inline void rec_array(FbxBinaryWriter& w, std::string_view name, const std::vector<T>& v) {
  w.begin(name);
  w.prop_array(std::span<const T>(v));
  w.end();
}

inline void connect_oo(FbxBinaryWriter& w, std::int64_t src, std::int64_t dst) {
  w.begin("C");
  w.prop_string("OO");
  w.prop_int64(src);
  w.prop_int64(dst);
  w.end();
}
inline void connect_op(FbxBinaryWriter& w, std::int64_t src, std::int64_t dst, std::string_view prop) {
  w.begin("C");
  w.prop_string("OP");
  w.prop_int64(src);
  w.prop_int64(dst);
  w.prop_string(prop);
  w.end();
}

inline Eigen::Matrix4d mat4(const Eigen::Isometry3d& T) { return T.matrix(); }

}  // namespace zoo::fbx::detail
