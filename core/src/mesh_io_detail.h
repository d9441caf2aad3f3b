#pragma once
// Internal to the mesh readers and writers (mesh_io*.cpp): the per-format parsers, which read from memory so
// that the fuzz targets (tests/fuzz/) call exactly what read_mesh calls, and the pieces they share: a line
// splitter with line numbers, a tokenizer, whole-token number parsing, a polygon sink that fan-triangulates
// and drops faces that repeat a vertex, and joining identical positions (STL soups, Assimp seams).
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "text_file_util.h"
#include "zoo/error.h"
#include "zoo/mesh.h"
#include "zoo/mesh_io.h"

namespace Assimp {
class Importer;
}
struct aiScene;

namespace zoo::detail {

// ---------------------------------------------------------------------------------------------------------
// The parsers. `path` is only used in messages; `data` is the whole file.

Mesh parse_off(const std::string& path, std::string_view data, MeshReadReport& report);
Mesh parse_obj(const std::string& path, std::string_view data, MeshReadReport& report);
Mesh parse_ply(const std::string& path, std::string_view data, MeshReadReport& report);
Mesh parse_stl(const std::string& path, std::string_view data, MeshReadReport& report);
/// Assimp reads the file itself (formats such as glTF refer to other files beside it).
Mesh read_assimp(const std::string& path, MeshReadReport& report);
bool assimp_can_read(const std::string& extension);
/// `importer.ReadFile(path, flags)` with every way it can fail as a ParseError naming the file: out of memory,
/// an exception, no scene (Assimp's message, capped), an incomplete scene, no node tree. The scene is owned by
/// `importer`.
const aiScene* read_assimp_scene(Assimp::Importer& importer, const std::string& path, unsigned flags);

/// The parser for `extension` ("off", "obj", "ply", "stl") applied to `data`; nullptr-free dispatch used by
/// read_mesh and the fuzz targets. InvalidInput for any other extension.
Mesh parse_mesh_data(const std::string& path, const std::string& extension, std::string_view data,
                     MeshReadReport& report);

/// The text of a mesh in each writable format (write_mesh writes it atomically).
std::string format_off(const Mesh& m);
std::string format_obj(const Mesh& m);
std::string format_ply(const Mesh& m, bool binary);

// ---------------------------------------------------------------------------------------------------------
// Shared pieces

/// Parses a whole token as a double (a leading '+' allowed). False if it is not a number or out of range
/// (1e999); NaN and infinities parse (the caller rejects them with a message naming the vertex).
bool parse_double(std::string_view t, double& out);

/// "'TOKEN' is not a number", or "'TOKEN' is not a finite number (beyond the range of a double)" for 1e999: the
/// end of a message for a token parse_double refused.
std::string not_a_number(std::string_view t);

/// Parses a whole token as a signed 64-bit integer (a leading '+' allowed).
bool parse_int(std::string_view t, long long& out);

/// Splits text into lines (LF or CRLF), numbering them from 1. A UTF-8 byte-order mark at the very start of
/// the text is skipped (editors on Windows write one).
class Lines {
 public:
  explicit Lines(std::string_view text, size_t start = 0);
  /// Next line (without terminator); false at the end of the text.
  bool next(std::string_view& line);
  int number() const { return number_; }
  size_t position() const { return pos_; }

 private:
  std::string_view text_;
  size_t pos_ = 0;
  int number_ = 0;
};

/// Splits a line into blank-separated tokens, after cutting a '#' comment if `hash_comments`.
void tokenize(std::string_view line, std::vector<std::string_view>& tokens, bool hash_comments);

/// How many items to reserve for `count` announced by a header, given the bytes left to hold them
/// (never trust a count in a possibly truncated or hostile file with a huge allocation).
size_t safe_reserve(long long count, size_t bytes_left, size_t min_bytes_per_item);

/// Collects polygons, fan-triangulates them and drops those that use one vertex twice.
class FaceSink {
 public:
  explicit FaceSink(MeshReadReport& report) : report_(report) {}
  void reserve(size_t triangles) { tris_.reserve(triangles * 3); }
  /// `idx` are 0-based indices already checked to be in range.
  void add(const int* idx, int n);
  size_t triangle_count() const { return tris_.size() / 3; }
  Triangles take() const;

 private:
  MeshReadReport& report_;
  std::vector<int> tris_;
};

/// #xyz/3 by 3 points from a flat x y z list.
Points to_points(const std::vector<double>& xyz);

/// ParseError naming `path` if no face is left (saying why when faces were dropped).
void require_faces(const std::string& path, const FaceSink& faces, const MeshReadReport& report);

/// Joins vertices by exact position (-0 == +0): index() returns the existing index of an identical position
/// or appends it to `xyz`.
class PositionWelder {
 public:
  explicit PositionWelder(std::vector<double>& xyz) : xyz_(xyz) {}
  int index(double x, double y, double z);

 private:
  struct Key {
    uint64_t b[3];
    bool operator==(const Key& o) const { return b[0] == o.b[0] && b[1] == o.b[1] && b[2] == o.b[2]; }
  };
  struct Hash {
    size_t operator()(const Key& k) const;
  };
  std::vector<double>& xyz_;
  std::unordered_map<Key, int, Hash> index_of_;
};

}  // namespace zoo::detail
