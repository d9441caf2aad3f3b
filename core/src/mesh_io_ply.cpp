// The PLY reader (mesh_io.h): ascii, binary little and big endian.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "mesh_io_detail.h"

namespace zoo::detail {
namespace {

// ---------------------------------------------------------------------------------------------------------
// PLY: ascii, binary_little_endian, binary_big_endian. Any elements and properties; we keep vertex x, y, z
// and the face list vertex_indices (or vertex_index); the rest is read and skipped.

enum class PlyType { Int8, Uint8, Int16, Uint16, Int32, Uint32, Float32, Float64 };

bool ply_type(std::string_view s, PlyType& t) {
  static const std::pair<std::string_view, PlyType> names[] = {
      {"char", PlyType::Int8},      {"int8", PlyType::Int8},       {"uchar", PlyType::Uint8},
      {"uint8", PlyType::Uint8},    {"short", PlyType::Int16},     {"int16", PlyType::Int16},
      {"ushort", PlyType::Uint16},  {"uint16", PlyType::Uint16},   {"int", PlyType::Int32},
      {"int32", PlyType::Int32},    {"uint", PlyType::Uint32},     {"uint32", PlyType::Uint32},
      {"float", PlyType::Float32},  {"float32", PlyType::Float32}, {"double", PlyType::Float64},
      {"float64", PlyType::Float64}};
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
      if (!parse_double(tok, x)) throw ParseError(path_, line_, where() + ": " + not_a_number(tok));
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
      case PlyType::Int8: {
        int8_t v;
        std::memcpy(&v, b, 1);
        return v;
      }
      case PlyType::Uint8: return b[0];
      case PlyType::Int16: {
        int16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case PlyType::Uint16: {
        uint16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case PlyType::Int32: {
        int32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case PlyType::Uint32: {
        uint32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case PlyType::Float32: {
        float v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case PlyType::Float64: {
        double v;
        std::memcpy(&v, b, 8);
        return v;
      }
    }
    return 0;
  }
  /// Ascii: an element instance is one line; throws if that line has unread values left.
  void end_instance() {
    if (format_ != Format::Ascii) return;
    if (tok_i_ < tok_.size())
      throw ParseError(path_, line_,
                       where() + ": " + std::to_string(tok_.size() - tok_i_) +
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

/// The header: format, elements with their properties, and where the body starts.
struct PlyHeader {
  PlyBody::Format format = PlyBody::Format::Ascii;
  std::vector<PlyElement> elements;
  size_t body_start = 0;  ///< byte offset of the first body byte
  int body_line = 0;      ///< line number of end_header
};

/// Which element holds the vertices (and their x, y, z properties) and which the faces' index list.
struct PlyFields {
  const PlyElement* vertex = nullptr;
  const PlyElement* face = nullptr;
  int x = -1, y = -1, z = -1, indices = -1;
};

/// Stage 1: the header up to end_header. ParseError naming the line of a bad header line.
PlyHeader parse_ply_header(const std::string& path, std::string_view text) {
  Lines lines(text);
  std::string_view line;
  std::vector<std::string_view> tok;
  if (!lines.next(line) || line != "ply") throw ParseError(path, 1, "not a PLY file (first line is not 'ply')");
  PlyHeader h;
  bool have_format = false, have_end = false;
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
      if (tok.size() != 3)
        throw ParseError(path, lines.number(), "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      if (tok[1] == "ascii")
        h.format = PlyBody::Format::Ascii;
      else if (tok[1] == "binary_little_endian")
        h.format = PlyBody::Format::BinaryLE;
      else if (tok[1] == "binary_big_endian")
        h.format = PlyBody::Format::BinaryBE;
      else
        throw ParseError(path, lines.number(), "unknown PLY format '" + shown(tok[1]) + "'");
      have_format = true;
    } else if (key == "element") {
      long long c = 0;
      if (tok.size() != 3 || !parse_int(tok[2], c) || c < 0 || c > std::numeric_limits<int>::max())
        throw ParseError(path, lines.number(), "expected 'element NAME COUNT' with a non-negative count");
      h.elements.push_back({std::string(tok[1]), c, {}});
    } else if (key == "property") {
      if (h.elements.empty()) throw ParseError(path, lines.number(), "property before any element");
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
      h.elements.back().props.push_back(p);
    } else {
      throw ParseError(path, lines.number(), "unknown header line '" + shown(line) + "'");
    }
  }
  if (!have_end) throw ParseError(path, lines.number(), "file ends in the header (no 'end_header')");
  if (!have_format) throw ParseError(path, lines.number(), "the header has no 'format' line");
  h.body_start = lines.position();
  h.body_line = lines.number();
  return h;
}

/// Stage 2: locate the vertex coordinates and the face index list; ParseError if the file is no mesh.
PlyFields find_ply_fields(const std::string& path, const PlyHeader& h) {
  PlyFields f;
  for (const auto& e : h.elements) {
    if (e.name == "vertex") {
      f.vertex = &e;
      for (size_t k = 0; k < e.props.size(); ++k) {
        if (e.props[k].is_list) continue;
        if (e.props[k].name == "x") f.x = static_cast<int>(k);
        if (e.props[k].name == "y") f.y = static_cast<int>(k);
        if (e.props[k].name == "z") f.z = static_cast<int>(k);
      }
    } else if (e.name == "face") {
      f.face = &e;
      for (size_t k = 0; k < e.props.size(); ++k)
        if (e.props[k].is_list && (e.props[k].name == "vertex_indices" || e.props[k].name == "vertex_index"))
          f.indices = static_cast<int>(k);
    }
  }
  if (!f.vertex || f.vertex->count == 0) throw ParseError(path, 0, "the header declares no vertices");
  if (f.x < 0 || f.y < 0 || f.z < 0) throw ParseError(path, 0, "the vertex element lacks an x, y or z property");
  if (!f.face || f.face->count == 0 || f.indices < 0)
    throw ParseError(path, 0, "the header declares no faces with 'vertex_indices' (point clouds are not meshes)");
  return f;
}

/// Reads one list property: its length, then its values; the face index list is checked and kept in `idx`.
void read_ply_list(const std::string& path, PlyBody& body, const PlyProperty& prop, bool wanted, long long nv,
                   std::vector<int>& idx) {
  const double cnt = body.read(prop.count_type);
  if (!(cnt >= 0) || cnt != std::floor(cnt) || cnt > 1e6)
    throw ParseError(path, body.line(), body.where() + ": bad list length " + std::to_string(cnt));
  const long long n = static_cast<long long>(cnt);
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
      throw ParseError(path, body.line(),
                       body.where() + " refers to vertex " +
                           (std::abs(v) < 1e18 ? std::to_string(static_cast<long long>(v)) : shown(std::to_string(v))) +
                           ", but there are only " + std::to_string(nv) + " vertices");
    idx[static_cast<size_t>(j)] = static_cast<int>(v);
  }
}

}  // namespace

Mesh parse_ply(const std::string& path, std::string_view text, MeshReadReport& report) {
  if (text.empty()) throw ParseError(path, 0, "empty file");
  const PlyHeader header = parse_ply_header(path, text);
  report.format = header.format == PlyBody::Format::Ascii      ? "PLY (ascii)"
                  : header.format == PlyBody::Format::BinaryLE ? "PLY (binary little endian)"
                                                               : "PLY (binary big endian)";
  const PlyFields fields = find_ply_fields(path, header);
  const long long nv = fields.vertex->count;

  // Stage 3: the body, element by element in the header's order.
  PlyBody body(path, text, header.body_start, header.body_line, header.format);
  std::vector<double> xyz;
  xyz.reserve(3 * safe_reserve(nv, body.bytes_left(), 6));
  FaceSink faces(report);
  std::vector<int> idx;
  for (const auto& e : header.elements) {
    const bool is_vertex = &e == fields.vertex, is_face = &e == fields.face;
    if (is_face) faces.reserve(safe_reserve(e.count, body.bytes_left(), 4));
    for (long long i = 0; i < e.count; ++i) {
      body.begin_instance(&e.name, i);
      double p[3] = {0, 0, 0};
      for (size_t k = 0; k < e.props.size(); ++k) {
        const PlyProperty& prop = e.props[k];
        const int ki = static_cast<int>(k);
        if (prop.is_list) {
          read_ply_list(path, body, prop, is_face && ki == fields.indices, nv, idx);
          continue;
        }
        const double x = body.read(prop.type);
        if (is_vertex && (ki == fields.x || ki == fields.y || ki == fields.z)) {
          if (!std::isfinite(x))
            throw ParseError(path, body.line(), "vertex " + std::to_string(i) + " has a non-finite coordinate");
          p[ki == fields.x ? 0 : ki == fields.y ? 1 : 2] = x;
        }
      }
      body.end_instance();
      if (is_vertex) xyz.insert(xyz.end(), p, p + 3);
      if (is_face) faces.add(idx.data(), static_cast<int>(idx.size()));
    }
  }
  if (!body.at_end_of_data() && header.format == PlyBody::Format::Ascii)
    throw ParseError(path, body.line() + 1,
                     "unexpected data after the last element (are the header's counts too small?)");
  require_faces(path, faces, report);
  return Mesh{to_points(xyz), faces.take()};
}

}  // namespace zoo::detail
