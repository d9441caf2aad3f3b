#include "zoo/mesh_io.h"

#include "zoo/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/Options.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <assimp/importerdesc.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <atomic>
#include <bit>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "zoo/error.h"

namespace zoo {

namespace fs = std::filesystem;

namespace {

// ---------------------------------------------------------------------------------------------------------
// Small helpers

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// Whole file as bytes; IoError naming the path if it is missing, a directory or unreadable.
std::string read_bytes(const std::string& path) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw IoError(path + ": no such file");
  if (fs::is_directory(status)) throw IoError(path + ": is a directory, not a mesh file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path + ": cannot open for reading: " + std::strerror(errno));
  std::string data;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size > 0) {
    data.resize(static_cast<size_t>(size));
    in.read(data.data(), size);
    if (in.gcount() != size) throw IoError(path + ": read error");
  }
  return data;
}

/// A token shown in an error message: at most 40 characters, non-printable bytes as '?'.
std::string shown(std::string_view t) {
  std::string s(t.substr(0, 40));
  for (char& c : s)
    if (!std::isprint(static_cast<unsigned char>(c))) c = '?';
  if (t.size() > 40) s += "...";
  return s;
}

/// Parses a whole token as a double (a leading '+' allowed). Returns false if it is not a number or out
/// of range; NaN and infinities parse (the caller rejects them with a message naming the vertex).
bool parse_double(std::string_view t, double& out) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  if (t.empty()) return false;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), out);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

/// Parses a whole token as a signed 64-bit integer (a leading '+' allowed).
bool parse_int(std::string_view t, long long& out) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  if (t.empty()) return false;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), out);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

/// Splits text into lines (LF or CRLF), numbering them from 1, cutting comments at `comment` (0: none).
class Lines {
 public:
  Lines(std::string_view text, size_t start = 0) : text_(text), pos_(start) {}
  /// Next line (without terminator); false at the end of the text.
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const size_t end = text_.find('\n', pos_);
    const size_t stop = end == std::string_view::npos ? text_.size() : end;
    line = text_.substr(pos_, stop - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end == std::string_view::npos ? text_.size() : end + 1;
    ++number_;
    return true;
  }
  int number() const { return number_; }
  size_t position() const { return pos_; }

 private:
  std::string_view text_;
  size_t pos_ = 0;
  int number_ = 0;
};

/// Splits a line into whitespace-separated tokens, after cutting a '#' comment if `hash_comments`.
void tokenize(std::string_view line, std::vector<std::string_view>& tokens, bool hash_comments) {
  tokens.clear();
  if (hash_comments) {
    const size_t h = line.find('#');
    if (h != std::string_view::npos) line = line.substr(0, h);
  }
  size_t i = 0;
  const size_t n = line.size();
  while (i < n) {
    while (i < n && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r' || line[i] == '\f' || line[i] == '\v')) ++i;
    if (i >= n) break;
    size_t j = i;
    while (j < n && !(line[j] == ' ' || line[j] == '\t' || line[j] == '\r' || line[j] == '\f' || line[j] == '\v')) ++j;
    tokens.push_back(line.substr(i, j - i));
    i = j;
  }
}

/// How many items to reserve for `count` announced by a header, given the bytes left to hold them
/// (never trust a count in a possibly truncated or hostile file with a huge allocation).
size_t safe_reserve(long long count, size_t bytes_left, size_t min_bytes_per_item) {
  const long long cap = static_cast<long long>(bytes_left / std::max<size_t>(1, min_bytes_per_item)) + 1;
  return static_cast<size_t>(std::clamp<long long>(count, 0, cap));
}

/// Collects polygons, fan-triangulates them and drops those that use one vertex twice.
class FaceSink {
 public:
  explicit FaceSink(MeshReadReport& report) : report_(report) {}
  void reserve(size_t triangles) { tris_.reserve(triangles * 3); }
  /// `idx` are 0-based indices already checked to be in range.
  void add(const int* idx, int n) {
    if (repeats_a_vertex(idx, n)) {
      ++report_.dropped_faces;
      return;
    }
    if (n > 3) ++report_.triangulated_polygons;
    for (int k = 1; k + 1 < n; ++k) {
      tris_.push_back(idx[0]);
      tris_.push_back(idx[k]);
      tris_.push_back(idx[k + 1]);
    }
  }
  size_t triangle_count() const { return tris_.size() / 3; }
  static bool repeats_a_vertex(const int* idx, int n) {
    if (n <= 16) {
      for (int a = 0; a < n; ++a)
        for (int b = a + 1; b < n; ++b)
          if (idx[a] == idx[b]) return true;
      return false;
    }
    std::vector<int> s(idx, idx + n);
    std::sort(s.begin(), s.end());
    return std::adjacent_find(s.begin(), s.end()) != s.end();
  }
  Triangles take() const {
    Triangles F(static_cast<Eigen::Index>(tris_.size() / 3), 3);
    std::copy(tris_.begin(), tris_.end(), F.data());
    return F;
  }

 private:
  MeshReadReport& report_;
  std::vector<int> tris_;
};

Points to_points(const std::vector<double>& xyz) {
  Points V(static_cast<Eigen::Index>(xyz.size() / 3), 3);
  std::copy(xyz.begin(), xyz.end(), V.data());
  return V;
}

void require_faces(const std::string& path, const FaceSink& faces, const MeshReadReport& report) {
  if (faces.triangle_count() == 0) {
    if (report.dropped_faces > 0)
      throw ParseError(path, 0, "no face left after dropping " + std::to_string(report.dropped_faces) +
                                    " degenerate face(s) that use a vertex twice");
    throw ParseError(path, 0, "contains no faces (point clouds and line sets are not meshes)");
  }
}

// ---------------------------------------------------------------------------------------------------------
// OFF: header "OFF" ([ST][C][N]OFF accepted: their extra per-vertex columns are ignored) alone on its line
// or followed by the counts; counts "nv nf [ne]" (ne ignored); nv vertex lines "x y z [extra...]"; nf face
// lines "n i0 ... i(n-1) [colour...]". '#' starts a comment, blank lines are skipped, CRLF is fine.

Mesh parse_off(const std::string& path, std::string_view text, MeshReadReport& report) {
  report.format = "OFF";
  Lines lines(text);
  std::vector<std::string_view> tok;
  std::string_view line;
  auto next_tokens = [&]() -> bool {
    while (lines.next(line)) {
      tokenize(line, tok, true);
      if (!tok.empty()) return true;
    }
    return false;
  };
  if (text.empty()) throw ParseError(path, 0, "empty file");
  if (!next_tokens()) throw ParseError(path, 0, "no OFF header: the file holds only blank lines or comments");
  {
    const std::string_view h = tok[0];
    const bool is_off = h.size() >= 3 && h.substr(h.size() - 3) == "OFF";
    std::string_view prefix = is_off ? h.substr(0, h.size() - 3) : std::string_view();
    if (is_off && prefix.substr(0, 2) == "ST") prefix.remove_prefix(2);
    if (is_off && !prefix.empty() && prefix.front() == 'C') prefix.remove_prefix(1);
    if (is_off && !prefix.empty() && prefix.front() == 'N') prefix.remove_prefix(1);
    if (!is_off) throw ParseError(path, lines.number(), "expected the OFF header, found '" + shown(h) + "'");
    if (!prefix.empty())
      throw ParseError(path, lines.number(), "unsupported OFF variant '" + shown(h) + "' (only 3D [ST][C][N]OFF)");
    if (tok.size() >= 2 && tok[1] == "BINARY") throw ParseError(path, lines.number(), "binary OFF is not supported");
    tok.erase(tok.begin());
  }
  if (tok.empty() && !next_tokens()) throw ParseError(path, lines.number(), "file ends before the vertex and face counts");
  if (tok.size() < 2 || tok.size() > 3)
    throw ParseError(path, lines.number(), "expected the counts 'vertices faces [edges]', found " +
                                               std::to_string(tok.size()) + " value(s)");
  long long counts[2] = {0, 0};
  for (size_t k = 0; k < tok.size(); ++k) {
    long long c = 0;
    if (!parse_int(tok[k], c) || c < 0 || c > std::numeric_limits<int>::max())
      throw ParseError(path, lines.number(),
                       "count '" + shown(tok[k]) + "' is not a non-negative integer (expected 'vertices faces [edges]')");
    if (k < 2) counts[k] = c;  // the edge count is ignored
  }
  const long long nv = counts[0], nf = counts[1];
  const int counts_line = lines.number();
  if (nv == 0) throw ParseError(path, counts_line, "the header announces no vertices");
  if (nf == 0) throw ParseError(path, counts_line, "the header announces no faces (point clouds are not meshes)");

  std::vector<double> xyz;
  xyz.reserve(3 * safe_reserve(nv, text.size() - lines.position(), 6));
  for (long long i = 0; i < nv; ++i) {
    if (!next_tokens())
      throw ParseError(path, lines.number(),
                       "file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices (truncated?)");
    if (tok.size() < 3)
      throw ParseError(path, lines.number(), "vertex " + std::to_string(i) + ": expected 'x y z', found " +
                                                 std::to_string(tok.size()) + " value(s)");
    for (int k = 0; k < 3; ++k) {
      double x = 0;
      if (!parse_double(tok[k], x))
        throw ParseError(path, lines.number(), "vertex " + std::to_string(i) + ": '" + shown(tok[k]) + "' is not a number");
      if (!std::isfinite(x))
        throw ParseError(path, lines.number(), "vertex " + std::to_string(i) + " has a non-finite coordinate '" +
                                                   shown(tok[k]) + "'");
      xyz.push_back(x);
    }
  }
  FaceSink faces(report);
  faces.reserve(safe_reserve(nf, text.size() - lines.position(), 6));
  std::vector<int> idx;
  for (long long f = 0; f < nf; ++f) {
    if (!next_tokens())
      throw ParseError(path, lines.number(),
                       "file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces (truncated?)");
    auto face = [f] { return "face " + std::to_string(f); };
    // The first "face" line looking like a vertex line means the header's vertex count is too small.
    auto hint = [&]() -> std::string {
      double x;
      if (f != 0 || tok.size() != 3 || !std::all_of(tok.begin(), tok.end(), [&](std::string_view t) { return parse_double(t, x); }))
        return {};
      return " (a vertex line? the vertex count in the header, " + std::to_string(nv) + ", may be too small)";
    };
    long long n = 0;
    if (!parse_int(tok[0], n))
      throw ParseError(path, lines.number(), face() + ": vertex count '" + shown(tok[0]) + "' is not an integer" + hint());
    if (n < 3)
      throw ParseError(path, lines.number(), face() + " has " + std::to_string(n) + " vertices (at least 3 needed)" + hint());
    if (static_cast<long long>(tok.size()) - 1 < n)
      throw ParseError(path, lines.number(), face() + ": expects " + std::to_string(n) + " vertex indices, found " +
                                                 std::to_string(tok.size() - 1) + hint());
    idx.resize(static_cast<size_t>(n));
    for (long long k = 0; k < n; ++k) {
      long long v = 0;
      if (!parse_int(tok[static_cast<size_t>(k) + 1], v))
        throw ParseError(path, lines.number(), face() + ": vertex index '" + shown(tok[static_cast<size_t>(k) + 1]) +
                                                   "' is not an integer");
      if (v < 0 || v >= nv)
        throw ParseError(path, lines.number(), face() + " refers to vertex " + std::to_string(v) + ", but there are only " +
                                                   std::to_string(nv) + " vertices (0.." + std::to_string(nv - 1) + ")");
      idx[static_cast<size_t>(k)] = static_cast<int>(v);
    }
    // Values after the indices are an optional face colour: ignored.
    faces.add(idx.data(), static_cast<int>(n));
  }
  if (next_tokens())
    throw ParseError(path, lines.number(), "unexpected data after the last of " + std::to_string(nf) +
                                               " faces (is the face count in the header too small?)");
  require_faces(path, faces, report);
  return Mesh{to_points(xyz), faces.take()};
}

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
      const bool word = std::all_of(key.begin(), key.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
      });
      if (!word || !std::isalpha(static_cast<unsigned char>(key[0])))
        throw ParseError(path, number, "'" + shown(key) + "' is not an OBJ statement (not an OBJ file?)");
      if (key == "v") {
        const size_t i = xyz.size() / 3;
        if (tok.size() < 4)
          throw ParseError(path, number, "vertex " + std::to_string(i) + ": expected 'v x y z', found " +
                                             std::to_string(tok.size() - 1) + " value(s)");
        for (int k = 1; k <= 3; ++k) {
          double x = 0;
          if (!parse_double(tok[static_cast<size_t>(k)], x))
            throw ParseError(path, number, "vertex " + std::to_string(i) + ": '" + shown(tok[static_cast<size_t>(k)]) +
                                               "' is not a number");
          if (!std::isfinite(x))
            throw ParseError(path, number, "vertex " + std::to_string(i) + " has a non-finite coordinate '" +
                                               shown(tok[static_cast<size_t>(k)]) + "'");
          xyz.push_back(x);
        }
      } else if (key == "f" || key == "fo") {
        const size_t f = face_line.size();
        if (tok.size() < 4)
          throw ParseError(path, number, "face " + std::to_string(f) + " has " + std::to_string(tok.size() - 1) +
                                             " vertices (at least 3 needed)");
        const long long nv_now = static_cast<long long>(xyz.size() / 3);
        for (size_t k = 1; k < tok.size(); ++k) {
          const std::string_view c = tok[k].substr(0, tok[k].find('/'));
          long long v = 0;
          if (!parse_int(c, v) || v == 0)
            throw ParseError(path, number, "face " + std::to_string(f) + ": '" + shown(tok[k]) +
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
        throw ParseError(path, face_line[f], "face " + std::to_string(f) + " refers to vertex " + std::to_string(v + 1) +
                                                 " (1-based), but there are only " + std::to_string(nv) + " vertices");
      idx.push_back(static_cast<int>(v));
    }
    faces.add(idx.data(), static_cast<int>(idx.size()));
  }
  require_faces(path, faces, report);
  return Mesh{to_points(xyz), faces.take()};
}

// ---------------------------------------------------------------------------------------------------------
// PLY: ascii, binary_little_endian, binary_big_endian. Any elements and properties; we keep vertex x, y, z
// and the face list vertex_indices (or vertex_index); the rest is read and skipped.

enum class PlyType { Int8, Uint8, Int16, Uint16, Int32, Uint32, Float32, Float64 };

bool ply_type(std::string_view s, PlyType& t) {
  static const std::pair<std::string_view, PlyType> names[] = {
      {"char", PlyType::Int8},     {"int8", PlyType::Int8},       {"uchar", PlyType::Uint8},   {"uint8", PlyType::Uint8},
      {"short", PlyType::Int16},   {"int16", PlyType::Int16},     {"ushort", PlyType::Uint16}, {"uint16", PlyType::Uint16},
      {"int", PlyType::Int32},     {"int32", PlyType::Int32},     {"uint", PlyType::Uint32},   {"uint32", PlyType::Uint32},
      {"float", PlyType::Float32}, {"float32", PlyType::Float32}, {"double", PlyType::Float64}, {"float64", PlyType::Float64}};
  for (const auto& [n, ty] : names)
    if (n == s) {
      t = ty;
      return true;
    }
  return false;
}

size_t ply_size(PlyType t) {
  switch (t) {
    case PlyType::Int8:
    case PlyType::Uint8: return 1;
    case PlyType::Int16:
    case PlyType::Uint16: return 2;
    case PlyType::Int32:
    case PlyType::Uint32:
    case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 1;
}

struct PlyProperty {
  std::string name;
  bool is_list = false;
  PlyType count_type = PlyType::Uint8;
  PlyType type = PlyType::Float32;
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> props;
};

/// Reads scalars from the body: ascii tokens (tracking line numbers) or binary bytes of either byte order.
class PlyBody {
 public:
  enum class Format { Ascii, BinaryLE, BinaryBE };
  PlyBody(const std::string& path, std::string_view text, size_t start, int first_line, Format f)
      : path_(path), text_(text), pos_(start), line_(first_line), format_(f) {}

  /// Names the element instance being read, for error messages.
  void begin_instance(const std::string* element, long long index) {
    element_ = element;
    index_ = index;
  }
  std::string where() const { return *element_ + " " + std::to_string(index_); }

  /// Next value as a double.
  double read(PlyType t) {
    if (format_ == Format::Ascii) {
      const std::string_view tok = next_token();
      double x = 0;
      if (!parse_double(tok, x)) throw ParseError(path_, line_, where() + ": '" + shown(tok) + "' is not a number");
      return x;
    }
    const size_t n = ply_size(t);
    if (pos_ + n > text_.size()) throw ParseError(path_, 0, "file ends in " + where() + " (truncated?)");
    unsigned char b[8];
    std::memcpy(b, text_.data() + pos_, n);
    pos_ += n;
    const bool file_le = format_ == Format::BinaryLE;
    if (file_le != (std::endian::native == std::endian::little)) std::reverse(b, b + n);
    switch (t) {
      case PlyType::Int8: { int8_t v; std::memcpy(&v, b, 1); return v; }
      case PlyType::Uint8: return b[0];
      case PlyType::Int16: { int16_t v; std::memcpy(&v, b, 2); return v; }
      case PlyType::Uint16: { uint16_t v; std::memcpy(&v, b, 2); return v; }
      case PlyType::Int32: { int32_t v; std::memcpy(&v, b, 4); return v; }
      case PlyType::Uint32: { uint32_t v; std::memcpy(&v, b, 4); return v; }
      case PlyType::Float32: { float v; std::memcpy(&v, b, 4); return v; }
      case PlyType::Float64: { double v; std::memcpy(&v, b, 8); return v; }
    }
    return 0;
  }
  /// Ascii: an element instance is one line; throws if that line has unread values left.
  void end_instance() {
    if (format_ != Format::Ascii) return;
    if (tok_i_ < tok_.size())
      throw ParseError(path_, line_, where() + ": " + std::to_string(tok_.size() - tok_i_) +
                                         " value(s) more than the header's properties declare");
    tok_.clear();
    tok_i_ = 0;
  }
  int line() const { return format_ == Format::Ascii ? line_ : 0; }
  size_t bytes_left() const { return text_.size() - std::min(pos_, text_.size()); }
  bool at_end_of_data() {
    if (format_ != Format::Ascii) return pos_ >= text_.size();
    while (pos_ < text_.size()) {
      if (!std::isspace(static_cast<unsigned char>(text_[pos_]))) return false;
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    return true;
  }

 private:
  std::string_view next_token() {
    while (tok_i_ >= tok_.size()) {  // values of an instance are on one line; a new instance starts a line
      if (tok_i_ > 0 && !tok_.empty())
        throw ParseError(path_, line_, where() + ": the line ends before all properties were read");
      if (pos_ >= text_.size()) throw ParseError(path_, line_, "file ends in " + where() + " (truncated?)");
      const size_t end = text_.find('\n', pos_);
      const size_t stop = end == std::string_view::npos ? text_.size() : end;
      ++line_;
      tokenize(text_.substr(pos_, stop - pos_), tok_, false);
      tok_i_ = 0;
      pos_ = end == std::string_view::npos ? text_.size() : end + 1;
      if (!tok_.empty()) break;
    }
    return tok_[tok_i_++];
  }

  const std::string& path_;
  std::string_view text_;
  size_t pos_;
  int line_;
  Format format_;
  const std::string* element_ = nullptr;
  long long index_ = 0;
  std::vector<std::string_view> tok_;
  size_t tok_i_ = 0;
};

Mesh parse_ply(const std::string& path, std::string_view text, MeshReadReport& report) {
  if (text.empty()) throw ParseError(path, 0, "empty file");
  Lines lines(text);
  std::string_view line;
  std::vector<std::string_view> tok;
  if (!lines.next(line) || line != "ply") throw ParseError(path, 1, "not a PLY file (first line is not 'ply')");
  PlyBody::Format format = PlyBody::Format::Ascii;
  bool have_format = false, have_end = false;
  std::vector<PlyElement> elements;
  while (lines.next(line)) {
    tokenize(line, tok, false);
    if (tok.empty()) continue;
    const std::string_view key = tok[0];
    if (key == "comment" || key == "obj_info") continue;
    if (key == "end_header") {
      have_end = true;
      break;
    }
    if (key == "format") {
      if (tok.size() != 3) throw ParseError(path, lines.number(), "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      if (tok[1] == "ascii") format = PlyBody::Format::Ascii;
      else if (tok[1] == "binary_little_endian") format = PlyBody::Format::BinaryLE;
      else if (tok[1] == "binary_big_endian") format = PlyBody::Format::BinaryBE;
      else throw ParseError(path, lines.number(), "unknown PLY format '" + shown(tok[1]) + "'");
      have_format = true;
    } else if (key == "element") {
      long long c = 0;
      if (tok.size() != 3 || !parse_int(tok[2], c) || c < 0 || c > std::numeric_limits<int>::max())
        throw ParseError(path, lines.number(), "expected 'element NAME COUNT' with a non-negative count");
      elements.push_back({std::string(tok[1]), c, {}});
    } else if (key == "property") {
      if (elements.empty()) throw ParseError(path, lines.number(), "property before any element");
      PlyProperty p;
      if (tok.size() == 5 && tok[1] == "list") {
        p.is_list = true;
        if (!ply_type(tok[2], p.count_type) || !ply_type(tok[3], p.type))
          throw ParseError(path, lines.number(), "unknown type in '" + shown(line) + "'");
        if (p.count_type == PlyType::Float32 || p.count_type == PlyType::Float64)
          throw ParseError(path, lines.number(), "a list count must have an integer type");
        p.name = std::string(tok[4]);
      } else if (tok.size() == 3) {
        if (!ply_type(tok[1], p.type)) throw ParseError(path, lines.number(), "unknown type '" + shown(tok[1]) + "'");
        p.name = std::string(tok[2]);
      } else {
        throw ParseError(path, lines.number(), "expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
      }
      elements.back().props.push_back(p);
    } else {
      throw ParseError(path, lines.number(), "unknown header line '" + shown(line) + "'");
    }
  }
  if (!have_end) throw ParseError(path, lines.number(), "file ends in the header (no 'end_header')");
  if (!have_format) throw ParseError(path, lines.number(), "the header has no 'format' line");
  report.format = format == PlyBody::Format::Ascii      ? "PLY (ascii)"
                  : format == PlyBody::Format::BinaryLE ? "PLY (binary little endian)"
                                                        : "PLY (binary big endian)";
  // Locate vertex coordinates and the face index list.
  const PlyElement* vertex_el = nullptr;
  const PlyElement* face_el = nullptr;
  int px = -1, py = -1, pz = -1, pidx = -1;
  for (const auto& e : elements) {
    if (e.name == "vertex") {
      vertex_el = &e;
      for (size_t k = 0; k < e.props.size(); ++k) {
        if (e.props[k].is_list) continue;
        if (e.props[k].name == "x") px = static_cast<int>(k);
        if (e.props[k].name == "y") py = static_cast<int>(k);
        if (e.props[k].name == "z") pz = static_cast<int>(k);
      }
    } else if (e.name == "face") {
      face_el = &e;
      for (size_t k = 0; k < e.props.size(); ++k)
        if (e.props[k].is_list && (e.props[k].name == "vertex_indices" || e.props[k].name == "vertex_index"))
          pidx = static_cast<int>(k);
    }
  }
  if (!vertex_el || vertex_el->count == 0) throw ParseError(path, 0, "the header declares no vertices");
  if (px < 0 || py < 0 || pz < 0) throw ParseError(path, 0, "the vertex element lacks an x, y or z property");
  if (!face_el || face_el->count == 0 || pidx < 0)
    throw ParseError(path, 0, "the header declares no faces with 'vertex_indices' (point clouds are not meshes)");
  const long long nv = vertex_el->count;

  PlyBody body(path, text, lines.position(), lines.number(), format);
  std::vector<double> xyz;
  xyz.reserve(3 * safe_reserve(nv, body.bytes_left(), 6));
  FaceSink faces(report);
  std::vector<int> idx;
  for (const auto& e : elements) {
    const bool is_vertex = &e == vertex_el, is_face = &e == face_el;
    if (is_face) faces.reserve(safe_reserve(e.count, body.bytes_left(), 4));
    for (long long i = 0; i < e.count; ++i) {
      body.begin_instance(&e.name, i);
      double p[3] = {0, 0, 0};
      for (size_t k = 0; k < e.props.size(); ++k) {
        const PlyProperty& prop = e.props[k];
        const int ki = static_cast<int>(k);
        if (!prop.is_list) {
          const double x = body.read(prop.type);
          if (is_vertex && (ki == px || ki == py || ki == pz)) {
            if (!std::isfinite(x))
              throw ParseError(path, body.line(), "vertex " + std::to_string(i) + " has a non-finite coordinate");
            p[ki == px ? 0 : ki == py ? 1 : 2] = x;
          }
          continue;
        }
        const double cnt = body.read(prop.count_type);
        if (!(cnt >= 0) || cnt != std::floor(cnt) || cnt > 1e6)
          throw ParseError(path, body.line(), body.where() + ": bad list length " + std::to_string(cnt));
        const long long n = static_cast<long long>(cnt);
        const bool wanted = is_face && ki == pidx;
        if (wanted) {
          if (n < 3)
            throw ParseError(path, body.line(), body.where() + " has " + std::to_string(n) + " vertices (at least 3 needed)");
          idx.resize(static_cast<size_t>(n));
        }
        for (long long j = 0; j < n; ++j) {
          const double v = body.read(prop.type);
          if (!wanted) continue;
          if (v != std::floor(v))
            throw ParseError(path, body.line(), body.where() + ": vertex index " + std::to_string(v) + " is not an integer");
          if (v < 0 || v >= static_cast<double>(nv))
            throw ParseError(path, body.line(), body.where() + " refers to vertex " +
                                                    std::to_string(static_cast<long long>(v)) + ", but there are only " +
                                                    std::to_string(nv) + " vertices");
          idx[static_cast<size_t>(j)] = static_cast<int>(v);
        }
      }
      body.end_instance();
      if (is_vertex) xyz.insert(xyz.end(), p, p + 3);
      if (is_face) faces.add(idx.data(), static_cast<int>(idx.size()));
    }
  }
  if (!body.at_end_of_data() && format == PlyBody::Format::Ascii)
    throw ParseError(path, body.line() + 1, "unexpected data after the last element (are the header's counts too small?)");
  require_faces(path, faces, report);
  return Mesh{to_points(xyz), faces.take()};
}

// ---------------------------------------------------------------------------------------------------------
// STL through OpenMesh: an importer that only collects vertices and faces (no halfedge mesh).

class CollectingImporter : public OpenMesh::IO::BaseImporter {
 public:
  using VH = OpenMesh::VertexHandle;
  using HH = OpenMesh::HalfedgeHandle;
  using FH = OpenMesh::FaceHandle;
  using EH = OpenMesh::EdgeHandle;
  std::vector<double> xyz;
  std::vector<int> corners;
  std::vector<int> start{0};

  VH add_vertex(const OpenMesh::Vec3f& p) override { return push(p[0], p[1], p[2]); }
  VH add_vertex(const OpenMesh::Vec3d& p) override { return push(p[0], p[1], p[2]); }
  VH add_vertex() override { return push(0, 0, 0); }
  void set_point(VH v, const OpenMesh::Vec3f& p) override {
    if (v.idx() < 0 || static_cast<size_t>(v.idx()) >= xyz.size() / 3) return;
    for (int k = 0; k < 3; ++k) xyz[3 * static_cast<size_t>(v.idx()) + k] = p[k];
  }
  FH add_face(const VHandles& vs) override {
    for (const VH& v : vs) corners.push_back(v.idx());
    start.push_back(static_cast<int>(corners.size()));
    return FH(static_cast<int>(start.size()) - 2);
  }
  size_t n_vertices() const override { return xyz.size() / 3; }
  size_t n_faces() const override { return start.size() - 1; }
  size_t n_edges() const override { return 0; }

  // Everything else a reader may hand over is ignored.
  HH add_edge(VH, VH) override { return HH(); }
  FH add_face(HH) override { return FH(); }
  void add_face_texcoords(FH, VH, const std::vector<OpenMesh::Vec2f>&) override {}
  void add_face_texcoords(FH, VH, const std::vector<OpenMesh::Vec3f>&) override {}
  void set_face_texindex(FH, int) override {}
  void set_halfedge(VH, HH) override {}
  void set_normal(VH, const OpenMesh::Vec3f&) override {}
  void set_normal(VH, const OpenMesh::Vec3d&) override {}
  void set_color(VH, const OpenMesh::Vec3uc&) override {}
  void set_color(VH, const OpenMesh::Vec4uc&) override {}
  void set_color(VH, const OpenMesh::Vec3f&) override {}
  void set_color(VH, const OpenMesh::Vec4f&) override {}
  void set_texcoord(VH, const OpenMesh::Vec2f&) override {}
  void set_status(VH, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_next(HH, HH) override {}
  void set_face(HH, FH) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(HH, const OpenMesh::Vec2f&) override {}
  void set_texcoord(VH, const OpenMesh::Vec3f&) override {}
  void set_texcoord(HH, const OpenMesh::Vec3f&) override {}
  void set_status(HH, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_color(EH, const OpenMesh::Vec3uc&) override {}
  void set_color(EH, const OpenMesh::Vec4uc&) override {}
  void set_color(EH, const OpenMesh::Vec3f&) override {}
  void set_color(EH, const OpenMesh::Vec4f&) override {}
  void set_status(EH, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_normal(FH, const OpenMesh::Vec3f&) override {}
  void set_normal(FH, const OpenMesh::Vec3d&) override {}
  void set_color(FH, const OpenMesh::Vec3uc&) override {}
  void set_color(FH, const OpenMesh::Vec4uc&) override {}
  void set_color(FH, const OpenMesh::Vec3f&) override {}
  void set_color(FH, const OpenMesh::Vec4f&) override {}
  void set_status(FH, const OpenMesh::Attributes::StatusInfo&) override {}
  void add_texture_information(int, std::string) override {}

 private:
  VH push(double x, double y, double z) {
    xyz.push_back(x);
    xyz.push_back(y);
    xyz.push_back(z);
    return VH(static_cast<int>(xyz.size() / 3) - 1);
  }
};

/// Facets in an STL file: the binary header's count if the size matches it, else ascii "facet" keywords.
long long count_stl_facets(std::string_view data, bool& binary) {
  if (data.size() >= 84) {
    uint32_t n = 0;
    std::memcpy(&n, data.data() + 80, 4);
    if constexpr (std::endian::native == std::endian::big)
      n = (n >> 24) | ((n >> 8) & 0xff00u) | ((n << 8) & 0xff0000u) | (n << 24);
    if (84 + 50ull * n == data.size()) {
      binary = true;
      return n;
    }
  }
  binary = false;
  long long count = 0;
  for (size_t p = data.find("facet"); p != std::string_view::npos; p = data.find("facet", p + 5)) {
    const bool start_ok = p == 0 || std::isspace(static_cast<unsigned char>(data[p - 1]));
    const bool end_ok = p + 5 == data.size() || std::isspace(static_cast<unsigned char>(data[p + 5]));
    if (start_ok && end_ok) ++count;
  }
  return count;
}

std::mutex openmesh_mutex;  // OpenMesh's IOManager and its error stream are global

Mesh read_stl(const std::string& path, std::string_view data, MeshReadReport& report) {
  if (data.empty()) throw ParseError(path, 0, "empty file");
  bool binary = false;
  const long long facets = count_stl_facets(data, binary);
  report.format = binary ? "STL (binary)" : "STL (ascii)";
  const size_t first = data.find_first_not_of(" \t\r\n");
  if (!binary && (first == std::string_view::npos || data.substr(first, 5) != "solid"))
    throw ParseError(path, 0, "not an STL file: neither 'solid ...' text nor a binary STL of matching size (truncated?)");
  CollectingImporter imp;
  bool ok = false;
  {
    std::lock_guard<std::mutex> lock(openmesh_mutex);
    omerr().disable();
    omlog().disable();
    OpenMesh::IO::Options opt;
    if (binary) opt += OpenMesh::IO::Options::Binary;
    try {
      ok = OpenMesh::IO::IOManager().read(path, imp, opt);
    } catch (...) {
      ok = false;
    }
    omerr().enable();
    omlog().enable();
  }
  if (!ok) throw ParseError(path, 0, "OpenMesh could not read it as STL");
  if (imp.xyz.empty()) throw ParseError(path, 0, "contains no facets");
  const long long nv = static_cast<long long>(imp.xyz.size() / 3);
  for (long long i = 0; i < nv; ++i)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(imp.xyz[3 * static_cast<size_t>(i) + k]))
        throw ParseError(path, 0, "vertex " + std::to_string(i) + " has a non-finite coordinate");
  FaceSink faces(report);
  faces.reserve(imp.start.size());
  for (size_t f = 0; f + 1 < imp.start.size(); ++f) {
    const int n = static_cast<int>(imp.start[f + 1] - imp.start[f]);
    const int* idx = imp.corners.data() + imp.start[f];
    for (int k = 0; k < n; ++k)
      if (idx[k] < 0 || idx[k] >= nv) throw ParseError(path, 0, "facet " + std::to_string(f) + " refers to a missing vertex");
    if (n >= 3) faces.add(idx, n);
  }
  // OpenMesh joins identical positions itself and drops facets that become degenerate by it.
  report.joined_vertices = static_cast<int>(std::max<long long>(0, 3 * facets - nv));
  report.dropped_faces = static_cast<int>(
      std::max<long long>(report.dropped_faces, facets - static_cast<long long>(faces.triangle_count())));
  require_faces(path, faces, report);
  return Mesh{to_points(imp.xyz), faces.take()};
}

// ---------------------------------------------------------------------------------------------------------
// Everything else through Assimp, merged in world space.

struct PositionKey {
  uint64_t b[3];
  bool operator==(const PositionKey& o) const { return b[0] == o.b[0] && b[1] == o.b[1] && b[2] == o.b[2]; }
};
struct PositionHash {
  size_t operator()(const PositionKey& k) const {
    uint64_t h = 1469598103934665603ull;
    for (uint64_t x : k.b) h = (h ^ x) * 1099511628211ull ^ (x >> 29);
    return static_cast<size_t>(h);
  }
};
PositionKey key_of(double x, double y, double z) {
  PositionKey k;
  const double v[3] = {x == 0 ? 0.0 : x, y == 0 ? 0.0 : y, z == 0 ? 0.0 : z};  // -0 == +0
  for (int i = 0; i < 3; ++i) std::memcpy(&k.b[i], &v[i], 8);
  return k;
}

Mesh read_assimp(const std::string& path, MeshReadReport& report) {
  Assimp::Importer importer;
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_ValidateDataStructure;
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(path, flags);
  } catch (const std::bad_alloc&) {
    throw ParseError(path, 0, "Assimp ran out of memory reading it (corrupt counts?)");
  } catch (const std::exception& e) {
    throw ParseError(path, 0, std::string("Assimp failed: ") + e.what());
  }
  if (!scene) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "unreadable";
    throw ParseError(path, 0, "cannot read it: " + why);
  }
  if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) throw ParseError(path, 0, "the file holds an incomplete scene");
  if (!scene->mRootNode) throw ParseError(path, 0, "the scene has no node tree");
  const int fmt = importer.GetPropertyInteger("importerIndex", -1);
  const auto* desc = fmt >= 0 ? importer.GetImporterInfo(static_cast<size_t>(fmt)) : nullptr;
  report.format = std::string("Assimp: ") + (desc && desc->mName ? desc->mName : mesh_file_extension(path));
  report.source_meshes = 0;

  std::vector<double> xyz;
  std::unordered_map<PositionKey, int, PositionHash> index_of;
  FaceSink faces(report);
  std::vector<int> remap;
  int raw_vertices = 0;
  // Depth-first walk with the accumulated world transform.
  std::vector<std::pair<const aiNode*, Eigen::Matrix4d>> stack;
  stack.emplace_back(scene->mRootNode, Eigen::Matrix4d::Identity());
  while (!stack.empty()) {
    auto [node, parent] = stack.back();
    stack.pop_back();
    Eigen::Matrix4d local;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) local(r, c) = node->mTransformation[r][c];
    const Eigen::Matrix4d world = parent * local;
    for (unsigned m = 0; m < node->mNumMeshes; ++m) {
      if (node->mMeshes[m] >= scene->mNumMeshes) continue;
      const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
      if (!mesh || !mesh->mVertices) continue;
      ++report.source_meshes;
      remap.assign(mesh->mNumVertices, -1);
      for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        const aiFace& face = mesh->mFaces[f];
        if (face.mNumIndices != 3) {
          if (face.mNumIndices < 3) ++report.ignored_primitives;
          continue;
        }
        int idx[3];
        for (int k = 0; k < 3; ++k) {
          const unsigned v = face.mIndices[k];
          if (v >= mesh->mNumVertices) throw ParseError(path, 0, "mesh '" + std::string(mesh->mName.C_Str()) + "' face " +
                                                                     std::to_string(f) + " refers to a missing vertex");
          if (remap[v] < 0) {
            const aiVector3D& p = mesh->mVertices[v];
            const Eigen::Vector3d q = world.topLeftCorner<3, 3>() * Eigen::Vector3d(p.x, p.y, p.z) + world.topRightCorner<3, 1>();
            if (!q.allFinite())
              throw ParseError(path, 0, "mesh '" + std::string(mesh->mName.C_Str()) + "' vertex " + std::to_string(v) +
                                            " has a non-finite coordinate (in world space)");
            ++raw_vertices;
            const auto [it, inserted] = index_of.try_emplace(key_of(q.x(), q.y(), q.z()), static_cast<int>(xyz.size() / 3));
            if (inserted) xyz.insert(xyz.end(), {q.x(), q.y(), q.z()});
            remap[v] = it->second;
          }
          idx[k] = remap[v];
        }
        faces.add(idx, 3);
      }
    }
    for (unsigned c = node->mNumChildren; c-- > 0;)
      if (node->mChildren[c]) stack.emplace_back(node->mChildren[c], world);
  }
  report.joined_vertices = raw_vertices - static_cast<int>(xyz.size() / 3);
  if (xyz.empty()) throw ParseError(path, 0, "the scene contains no triangles");
  require_faces(path, faces, report);
  return Mesh{to_points(xyz), faces.take()};
}

bool assimp_can_read(const std::string& ext) {
  if (ext.empty()) return false;
  Assimp::Importer importer;
  return importer.IsExtensionSupported("." + ext);
}

// ---------------------------------------------------------------------------------------------------------
// Writing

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

std::string format_off(const Mesh& m) {
  std::string s;
  s.reserve(static_cast<size_t>(m.V.rows()) * 60 + static_cast<size_t>(m.F.rows()) * 24 + 64);
  s += "OFF\n";
  append_int(s, m.V.rows());
  s += ' ';
  append_int(s, m.F.rows());
  s += " 0\n";
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
    for (int k = 0; k < 3; ++k) {
      if (k) s += ' ';
      append_double(s, m.V(i, k));
    }
    s += '\n';
  }
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    s += '3';
    for (int k = 0; k < 3; ++k) {
      s += ' ';
      append_int(s, m.F(f, k));
    }
    s += '\n';
  }
  return s;
}

std::string format_obj(const Mesh& m) {
  std::string s;
  s.reserve(static_cast<size_t>(m.V.rows()) * 60 + static_cast<size_t>(m.F.rows()) * 24 + 64);
  s += "# written by ZooWorld\n";
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
    s += 'v';
    for (int k = 0; k < 3; ++k) {
      s += ' ';
      append_double(s, m.V(i, k));
    }
    s += '\n';
  }
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    s += 'f';
    for (int k = 0; k < 3; ++k) {
      s += ' ';
      append_int(s, static_cast<long long>(m.F(f, k)) + 1);
    }
    s += '\n';
  }
  return s;
}

template <class T>
void append_le(std::string& out, T v) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(b, b + sizeof(T));
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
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
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
    for (int k = 0; k < 3; ++k) {
      if (binary) {
        append_le<double>(s, m.V(i, k));
      } else {
        if (k) s += ' ';
        append_double(s, m.V(i, k));
      }
    }
    if (!binary) s += '\n';
  }
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    if (binary) {
      s += static_cast<char>(3);
      for (int k = 0; k < 3; ++k) append_le<int32_t>(s, m.F(f, k));
    } else {
      s += '3';
      for (int k = 0; k < 3; ++k) {
        s += ' ';
        append_int(s, m.F(f, k));
      }
      s += '\n';
    }
  }
  return s;
}

/// Writes `data` to `path` atomically (zoo/atomic_file.h), with the messages the mesh writers promise.
void write_atomically(const std::string& path, const std::string& data) {
  const fs::path target(path);
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw IoError(path + ": cannot write: directory '" + dir.string() + "' does not exist");
  if (fs::is_directory(target, ec)) throw IoError(path + ": cannot write: it is a directory");
  write_file_atomically(path, data);
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------

std::string mesh_file_extension(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  return ext.size() > 1 ? lower(ext.substr(1)) : std::string();
}

bool can_read_mesh_extension(const std::string& extension) {
  const std::string e = lower(extension);
  if (e == "off" || e == "obj" || e == "ply" || e == "stl") return true;
  return assimp_can_read(e);
}

Mesh read_mesh(const std::string& path, MeshReadReport* report_out) {
  const std::string ext = mesh_file_extension(path);
  MeshReadReport report;
  Mesh mesh;
  if (ext == "off" || ext == "obj" || ext == "ply" || ext == "stl") {
    const std::string data = read_bytes(path);
    if (ext == "off") mesh = parse_off(path, data, report);
    else if (ext == "obj") mesh = parse_obj(path, data, report);
    else if (ext == "ply") mesh = parse_ply(path, data, report);
    else mesh = read_stl(path, data, report);
  } else {
    std::error_code ec;
    if (!fs::exists(path, ec)) throw IoError(path + ": no such file");
    if (fs::is_directory(path, ec)) throw IoError(path + ": is a directory, not a mesh file");
    if (!assimp_can_read(ext))
      throw InvalidInput(path + ": unsupported mesh format '" + (ext.empty() ? std::string("(no extension)") : "." + ext) +
                         "' (OFF, OBJ, PLY, STL, or a format Assimp reads: FBX, glTF, GLB, DAE, 3DS, ...)");
    {
      std::ifstream probe(path, std::ios::binary);
      if (!probe) throw IoError(path + ": cannot open for reading: " + std::strerror(errno));
      if (probe.peek() == std::ifstream::traits_type::eof()) throw ParseError(path, 0, "empty file");
    }
    mesh = read_assimp(path, report);
  }
  validate_mesh(mesh, path);
  if (report_out) *report_out = report;
  return mesh;
}

void write_mesh(const std::string& path, const Mesh& mesh, const MeshWriteOptions& options) {
  const std::string ext = mesh_file_extension(path);
  if (ext != "off" && ext != "obj" && ext != "ply")
    throw InvalidInput(path + ": cannot write meshes as '" + (ext.empty() ? std::string("(no extension)") : "." + ext) +
                       "' (supported: .off, .obj, .ply)");
  validate_mesh(mesh, path);
  const std::string data = ext == "off" ? format_off(mesh) : ext == "obj" ? format_obj(mesh) : format_ply(mesh, options.binary);
  write_atomically(path, data);
}

}  // namespace zoo
