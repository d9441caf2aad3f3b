// The mesh writers' text (mesh_io.h): OFF, OBJ, ascii and binary PLY.
#include <algorithm>
#include <bit>
#include <charconv>
#include <cstring>

#include "mesh_io_detail.h"

namespace zoo::detail {

namespace {

void append_double(std::string& out, double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);  // shortest form that reads back exactly
  out.append(buf, r.ptr);
}

void append_int(std::string& out, long long x) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

template <class T>
void append_le(std::string& out, T v) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(b, b + sizeof(T));
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

/// One "PREFIX x y z" line per vertex ("x y z" without a prefix).
void append_vertex_lines(std::string& s, const Points& V, const char* prefix) {
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    s += prefix;
    for (int k = 0; k < 3; ++k) {
      if (k || *prefix) s += ' ';
      append_double(s, V(i, k));
    }
    s += '\n';
  }
}

/// One "PREFIX a b c" line per triangle, indices plus `base` (OBJ counts from 1).
void append_face_lines(std::string& s, const Triangles& F, const char* prefix, long long base) {
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    s += prefix;
    for (int k = 0; k < 3; ++k) {
      s += ' ';
      append_int(s, static_cast<long long>(F(f, k)) + base);
    }
    s += '\n';
  }
}

}  // namespace

std::string format_off(const Mesh& m) {
  std::string s;
  s.reserve(static_cast<size_t>(m.V.rows()) * 60 + static_cast<size_t>(m.F.rows()) * 24 + 64);
  s += "OFF\n";
  append_int(s, m.V.rows());
  s += ' ';
  append_int(s, m.F.rows());
  s += " 0\n";
  append_vertex_lines(s, m.V, "");
  append_face_lines(s, m.F, "3", 0);
  return s;
}

std::string format_obj(const Mesh& m) {
  std::string s;
  s.reserve(static_cast<size_t>(m.V.rows()) * 60 + static_cast<size_t>(m.F.rows()) * 24 + 64);
  s += "# written by ZooWorld\n";
  append_vertex_lines(s, m.V, "v");
  append_face_lines(s, m.F, "f", 1);
  return s;
}

std::string format_ply(const Mesh& m, bool binary) {
  std::string s;
  s.reserve(static_cast<size_t>(m.V.rows()) * 60 + static_cast<size_t>(m.F.rows()) * 24 + 256);
  s += "ply\nformat ";
  s += binary ? "binary_little_endian" : "ascii";
  s += " 1.0\ncomment written by ZooWorld\nelement vertex ";
  append_int(s, m.V.rows());
  s += "\nproperty double x\nproperty double y\nproperty double z\nelement face ";
  append_int(s, m.F.rows());
  s += "\nproperty list uchar int vertex_indices\nend_header\n";
  if (!binary) {
    append_vertex_lines(s, m.V, "");
    append_face_lines(s, m.F, "3", 0);
    return s;
  }
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    for (int k = 0; k < 3; ++k) append_le<double>(s, m.V(i, k));
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    s += static_cast<char>(3);
    for (int k = 0; k < 3; ++k) append_le<int32_t>(s, m.F(f, k));
  }
  return s;
}

}  // namespace zoo::detail
