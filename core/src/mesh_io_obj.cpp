// The OBJ reader (mesh_io.h).
#include <algorithm>
#include <cctype>
#include <cmath>

#include "mesh_io_detail.h"

namespace zoo::detail {

// ---------------------------------------------------------------------------------------------------------
// OBJ: "v x y z [w | r g b]" and "f a b c ..." where each corner is "i", "i/t", "i//n" or "i/t/n", 1-based,
// negative = relative to the last vertex read. "l" and "p" are counted and skipped; everything else
// (vt, vn, g, o, s, usemtl, mtllib, free-form geometry, ...) is skipped.

Mesh parse_obj(const std::string& path, std::string_view text, MeshReadReport& report) {
  report.format = "OBJ";
  if (text.empty()) throw ParseError(path, 0, "empty file");
  Lines lines(text);
  std::vector<std::string_view> tok;
  std::string_view line;
  std::vector<double> xyz;
  xyz.reserve(3 * (text.size() / 40 + 1));
  std::vector<long long> corners;  // 0-based, possibly out of range (checked once all vertices are known)
  std::vector<size_t> start{0};
  std::vector<int> face_line;
  std::string pending;  // a line continued with '\'
  int pending_line = 0;
  while (lines.next(line)) {
    std::string_view l = line;
    int number = lines.number();
    if (!l.empty() && l.back() == '\\') {  // continuation
      if (pending.empty()) pending_line = number;
      pending.append(l.substr(0, l.size() - 1)).push_back(' ');
      continue;
    }
    if (!pending.empty()) {
      pending.append(l);
      l = pending;
      number = pending_line;
    }
    tokenize(l, tok, true);
    if (!tok.empty()) {
      const std::string_view key = tok[0];
      const bool word = std::all_of(key.begin(), key.end(),
                                    [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
      if (!word || !std::isalpha(static_cast<unsigned char>(key[0])))
        throw ParseError(path, number, "'" + shown(key) + "' is not an OBJ statement (not an OBJ file?)");
      if (key == "v") {
        const size_t i = xyz.size() / 3;
        if (tok.size() < 4)
          throw ParseError(path, number,
                           "vertex " + std::to_string(i) + ": expected 'v x y z', found " +
                               std::to_string(tok.size() - 1) + " value(s)");
        for (int k = 1; k <= 3; ++k) {
          double x = 0;
          if (!parse_double(tok[static_cast<size_t>(k)], x))
            throw ParseError(path, number,
                             "vertex " + std::to_string(i) + ": " + not_a_number(tok[static_cast<size_t>(k)]));
          if (!std::isfinite(x))
            throw ParseError(path, number,
                             "vertex " + std::to_string(i) + " has a non-finite coordinate '" +
                                 shown(tok[static_cast<size_t>(k)]) + "'");
          xyz.push_back(x);
        }
      } else if (key == "f" || key == "fo") {
        const size_t f = face_line.size();
        if (tok.size() < 4)
          throw ParseError(
              path, number,
              "face " + std::to_string(f) + " has " + std::to_string(tok.size() - 1) + " vertices (at least 3 needed)");
        const long long nv_now = static_cast<long long>(xyz.size() / 3);
        for (size_t k = 1; k < tok.size(); ++k) {
          const std::string_view c = tok[k].substr(0, tok[k].find('/'));
          long long v = 0;
          if (!parse_int(c, v) || v == 0)
            throw ParseError(path, number,
                             "face " + std::to_string(f) + ": '" + shown(tok[k]) +
                                 "' is not a vertex reference (1-based index, or negative relative)");
          corners.push_back(v > 0 ? v - 1 : nv_now + v);
        }
        start.push_back(corners.size());
        face_line.push_back(number);
      } else if (key == "l" || key == "p") {
        ++report.ignored_primitives;
      }
    }
    pending.clear();
  }
  const long long nv = static_cast<long long>(xyz.size() / 3);
  if (nv == 0) throw ParseError(path, 0, "no vertex ('v') lines: not an OBJ mesh");
  FaceSink faces(report);
  faces.reserve(corners.size());
  std::vector<int> idx;
  for (size_t f = 0; f + 1 < start.size(); ++f) {
    idx.clear();
    for (size_t k = start[f]; k < start[f + 1]; ++k) {
      const long long v = corners[k];
      if (v < 0 || v >= nv)
        throw ParseError(path, face_line[f],
                         "face " + std::to_string(f) + " refers to vertex " + std::to_string(v + 1) +
                             " (1-based), but there are only " + std::to_string(nv) + " vertices");
      idx.push_back(static_cast<int>(v));
    }
    faces.add(idx.data(), static_cast<int>(idx.size()));
  }
  require_faces(path, faces, report);
  return Mesh{to_points(xyz), faces.take()};
}

}  // namespace zoo::detail
