// The STL reader (mesh_io.h), ascii and binary. Our own: OpenMesh's ascii STL reader hands a coordinate it
// cannot parse ("nan", "abc", "1e999") over as an uninitialised float and reads a truncated file as whatever
// facets it found, so neither case could be reported.
//
// Binary: an 80-byte header, a little-endian uint32 facet count, then 50 bytes per facet (normal, three
// corners as float32, a 2-byte attribute). It is binary exactly when the size is 84 + 50 × count (a binary
// header may itself start with "solid"). Ascii:
//   solid [name]
//     facet normal nx ny nz           <- the normal is read (it must be numbers) and ignored
//       outer loop
//         vertex x y z                <- three or more; more are fan-triangulated
//       endloop
//     endfacet
//   endsolid [name]                   <- required: without it the file is truncated; another solid may follow
// Corners with identical positions are joined into one vertex (MeshReadReport::joined_vertices).
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>

#include "mesh_io_detail.h"

namespace zoo::detail {
namespace {

/// Blank-separated tokens of the whole text with their line numbers.
class StlTokens {
 public:
  explicit StlTokens(std::string_view text) : text_(text) {}
  /// Next token, or empty at the end of the text.
  std::string_view next() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    const size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  /// The rest of the current line (a solid's name), skipped.
  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }
  int line() const { return line_; }

 private:
  std::string_view text_;
  size_t pos_ = 0;
  int line_ = 1;
};

/// True if `t` is `word` in any case (some exporters write "FACET NORMAL").
bool is_word(std::string_view t, std::string_view word) {
  if (t.size() != word.size()) return false;
  for (size_t i = 0; i < t.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(t[i])) != word[i]) return false;
  return true;
}

Mesh parse_ascii_stl(const std::string& path, std::string_view text, MeshReadReport& report) {
  report.format = "STL (ascii)";
  StlTokens tok(text);
  std::vector<double> xyz;
  PositionWelder welder(xyz);
  FaceSink faces(report);
  std::vector<int> corners;
  long long facet = 0, corner_count = 0;
  auto fail = [&](const std::string& what) { throw ParseError(path, tok.line(), what); };
  auto truncated = [&](const std::string& where) {
    fail("file ends " + where + " (truncated?): every 'solid' needs its 'endsolid'");
  };
  auto expect = [&](std::string_view word, const std::string& where) {
    const std::string_view t = tok.next();
    if (t.empty()) truncated(where);
    if (!is_word(t, word)) fail("expected '" + std::string(word) + "' " + where + ", found '" + shown(t) + "'");
  };
  auto number = [&](const std::string& what, bool must_be_finite) {
    const std::string_view t = tok.next();
    if (t.empty()) truncated("in facet " + std::to_string(facet));
    double x = 0;
    if (!parse_double(t, x)) fail(what + ": " + not_a_number(t));
    if (must_be_finite && !std::isfinite(x)) fail(what + " has a non-finite coordinate '" + shown(t) + "'");
    return x;
  };
  bool in_solid = false;
  for (std::string_view t = tok.next(); !t.empty(); t = tok.next()) {
    if (!in_solid) {
      if (!is_word(t, "solid")) fail("expected 'solid' (an ascii STL), found '" + shown(t) + "'");
      tok.skip_line();
      in_solid = true;
      continue;
    }
    if (is_word(t, "endsolid")) {
      tok.skip_line();
      in_solid = false;
      continue;
    }
    if (!is_word(t, "facet")) fail("expected 'facet' or 'endsolid', found '" + shown(t) + "'");
    const std::string where = "in facet " + std::to_string(facet);
    expect("normal", "after 'facet' " + where);
    for (int k = 0; k < 3; ++k) number("facet " + std::to_string(facet) + " normal", false);  // ignored
    expect("outer", where);
    expect("loop", where);
    corners.clear();
    for (t = tok.next(); is_word(t, "vertex"); t = tok.next()) {
      const std::string who = "facet " + std::to_string(facet) + " vertex " + std::to_string(corners.size());
      const double x = number(who, true), y = number(who, true), z = number(who, true);
      corners.push_back(welder.index(x, y, z));
      ++corner_count;
    }
    if (t.empty()) truncated(where);
    if (!is_word(t, "endloop")) fail("expected 'vertex' or 'endloop' " + where + ", found '" + shown(t) + "'");
    if (corners.size() < 3)
      fail("facet " + std::to_string(facet) + " has " + std::to_string(corners.size()) +
           " vertices (at least 3 needed)");
    expect("endfacet", where);
    faces.add(corners.data(), static_cast<int>(corners.size()));
    ++facet;
  }
  if (in_solid) truncated("before 'endsolid'");
  if (facet == 0) throw ParseError(path, 0, "contains no facets");
  report.joined_vertices = static_cast<int>(corner_count - static_cast<long long>(xyz.size() / 3));
  require_faces(path, faces, report);
  return Mesh{to_points(xyz), faces.take()};
}

uint32_t read_u32_le(const char* p) {
  uint32_t n = 0;
  std::memcpy(&n, p, 4);
  if constexpr (std::endian::native == std::endian::big) n = __builtin_bswap32(n);
  return n;
}

float read_f32_le(const char* p) { return std::bit_cast<float>(read_u32_le(p)); }

Mesh parse_binary_stl(const std::string& path, std::string_view data, uint32_t facets, MeshReadReport& report) {
  report.format = "STL (binary)";
  if (facets == 0) throw ParseError(path, 0, "contains no facets");
  std::vector<double> xyz;
  xyz.reserve(3 * static_cast<size_t>(facets));
  PositionWelder welder(xyz);
  FaceSink faces(report);
  faces.reserve(facets);
  for (uint32_t f = 0; f < facets; ++f) {
    const char* rec = data.data() + 84 + 50 * static_cast<size_t>(f);
    int idx[3];
    for (int k = 0; k < 3; ++k) {
      double p[3];
      for (int a = 0; a < 3; ++a) {
        p[a] = read_f32_le(rec + 12 + 12 * k + 4 * a);
        if (!std::isfinite(p[a]))
          throw ParseError(
              path, 0, "facet " + std::to_string(f) + " vertex " + std::to_string(k) + " has a non-finite coordinate");
      }
      idx[k] = welder.index(p[0], p[1], p[2]);
    }
    faces.add(idx, 3);
  }
  report.joined_vertices = static_cast<int>(3ll * facets - static_cast<long long>(xyz.size() / 3));
  require_faces(path, faces, report);
  return Mesh{to_points(xyz), faces.take()};
}

}  // namespace

Mesh parse_stl(const std::string& path, std::string_view data, MeshReadReport& report) {
  if (data.empty()) throw ParseError(path, 0, "empty file");
  if (data.size() >= 84) {
    const uint32_t n = read_u32_le(data.data() + 80);
    if (84 + 50ull * n == data.size()) return parse_binary_stl(path, data, n, report);
  }
  const size_t first = data.find_first_not_of(" \t\r\n");
  if (first != std::string_view::npos && is_word(data.substr(first, 5), "solid"))
    return parse_ascii_stl(path, data, report);
  if (data.size() >= 84) {
    const uint32_t n = read_u32_le(data.data() + 80);
    throw ParseError(path, 0,
                     "not an STL file: not 'solid ...' text, and as binary STL it announces " + std::to_string(n) +
                         " facets (" + std::to_string(84 + 50ull * n) + " bytes) but has " +
                         std::to_string(data.size()) + " bytes (truncated?)");
  }
  throw ParseError(path, 0,
                   "not an STL file: not 'solid ...' text, and " + std::to_string(data.size()) +
                       " bytes are too short for a binary STL (84-byte header)");
}

}  // namespace zoo::detail
