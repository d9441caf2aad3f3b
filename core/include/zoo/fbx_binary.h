#pragma once
// Binary FBX at the record level: a writer that produces exactly the byte layout of Blender's FBX add-on
// (io_scene_fbx/encode_bin.py, which mimics Autodesk's FBX SDK), and a reader that parses a file back into a
// node tree (for tests, diagnostics and `zooworld-cli` inspection). Knows nothing about scenes: see
// zoo/fbx_export.h for what the records mean.
//
// Layout (little endian):
//   header   "Kaydara FBX Binary  \0" 0x1A 0x00, uint32 version                               (27 bytes)
//   record   end_offset, property_count, property_bytes   (uint32 each in 7.4, uint64 in 7.5)
//            uint8 name length, name, properties, child records,
//            a null record (13 zero bytes in 7.4, 25 in 7.5) closing the child list
//   property type code + payload: C bool(1) Y int16 I int32 L int64 F float D double,
//            S string / R raw bytes (uint32 length + bytes),
//            f d l i b arrays (uint32 count, uint32 encoding 0 = raw / 1 = zlib, uint32 byte length, data)
//   top level: the top-level records followed by one null record, then the footer.
//
// Null-record rule (Blender's encode_bin.py, which reads back in Blender, Assimp and the FBX SDK): a record
// with children ends with a null record; a record without children gets one only when it has no properties
// (or is named AnimationStack / AnimationLayer) and is not the last child of its parent. Readers do not care
// which records carry one: end_offset says where each record ends.
//
// Version: 7400 by default. Blender 3.4 writes 7.4 and reads 7.1 to 7.7; Assimp 5.2 reads both 7.4 and
// 7.5. 7.5 only matters above 4 GiB.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace zoo::fbx {

/// "Kaydara FBX Binary  \0\x1a\0" (23 bytes, the version follows).
inline constexpr std::string_view kBinaryMagic{"Kaydara FBX Binary  \0\x1a\0", 23};
/// Blender's fixed FileId (16 bytes). The footer id below belongs to this FileId / CreationTime pair.
inline constexpr std::string_view kFileId{"\x28\xb3\x2a\xeb\xb6\x24\xcc\xc2\xbf\xc8\xb0\x2a\xa9\x2b\xfc\xf1", 16};
/// Blender's fixed root-level CreationTime string.
inline constexpr std::string_view kCreationTime{"1970-01-01 10:00:00:000"};
/// First 16 footer bytes (Blender's _FOOT_ID).
inline constexpr std::string_view kFooterId{"\xfa\xbc\xab\x09\xd0\xc8\xd4\x66\xb1\x76\xfb\x83\x1c\xf7\x26\x7e", 16};
/// Last 16 footer bytes (the same in every FBX file).
inline constexpr std::string_view kFooterMagic{"\xf8\x5a\x8c\x6a\xde\xf5\xd9\x7e\xec\xe9\x0c\xe3\x75\x8f\x29\x0b", 16};
/// Separator between an object's name and its class in FBX object names: "cow\x00\x01Model".
inline constexpr std::string_view kNameClassSeparator{"\x00\x01", 2};

/// Options of FbxBinaryWriter.
struct WriterOptions {
  std::uint32_t version = 7400;          ///< 7100..7400 (32-bit records) or 7500+ (64-bit records)
  bool compress_arrays = true;           ///< zlib-compress arrays whose raw size exceeds compress_threshold
  std::size_t compress_threshold = 128;  ///< raw bytes; Blender and the FBX converter use 128
  int compression_level = 1;             ///< zlib level 1..9; Blender uses 1
};

/// Streams FBX records into an in-memory buffer. Usage:
///   FbxBinaryWriter w;               // header written
///   w.begin("Model"); w.prop_int64(id); w.prop_string("cow\x00\x01Model"sv); w.prop_string("Mesh");
///     w.begin("Version"); w.prop_int32(232); w.end();
///   w.end();
///   std::string bytes = w.finish();  // top-level null record + footer
/// Properties of a record must all be added before its first child. Throws std::logic_error on misuse
/// (property after a child, unbalanced begin/end, name longer than 255 bytes) and zoo::InvalidInput when a
/// 7.4 file would pass 4 GiB.
class FbxBinaryWriter {
 public:
  explicit FbxBinaryWriter(const WriterOptions& options = {});

  /// Opens a record named `name` (1..255 bytes) as a child of the open record (or at top level).
  void begin(std::string_view name);
  /// Closes the open record: writes its end offset and, by the rule above, its null record.
  void end();

  // Scalar properties of the open record.
  void prop_bool(bool v);                 ///< C
  void prop_int16(std::int16_t v);        ///< Y
  void prop_int32(std::int32_t v);        ///< I
  void prop_int64(std::int64_t v);        ///< L
  void prop_float(float v);               ///< F
  void prop_double(double v);             ///< D
  void prop_string(std::string_view v);   ///< S (may contain NUL bytes, e.g. name + kNameClassSeparator + class)
  void prop_raw(std::string_view bytes);  ///< R
  // Array properties (n elements from data). Compressed per WriterOptions.
  void prop_array(std::span<const float> v);              ///< f
  void prop_array(std::span<const double> v);             ///< d
  void prop_array(std::span<const std::int32_t> v);       ///< i
  void prop_array(std::span<const std::int64_t> v);       ///< l
  void prop_bool_array(std::span<const std::uint8_t> v);  ///< b (one byte per bool, 0 or 1)

  /// Number of bytes written so far (the offset the next record would start at).
  std::size_t size() const { return buf_.size(); }
  /// Depth of open records (0 at top level).
  int depth() const { return static_cast<int>(open_.size()); }

  /// Closes the top level (null record) and appends Blender's footer; returns the whole file.
  /// The writer is empty afterwards. Throws std::logic_error if records are still open.
  std::string finish();

 private:
  struct Open {
    std::size_t header = 0;       ///< offset of the record's end_offset field
    std::size_t props_begin = 0;  ///< offset of the first property
    std::uint64_t prop_count = 0;
    bool sealed = false;  ///< property count / length written (a child was started or end() called)
    bool has_children = false;
    bool always_null = false;  ///< AnimationStack / AnimationLayer quirk
  };
  void start_property(char type);
  void seal(Open& rec);
  void put_header_field(std::size_t at, std::uint64_t value);
  void put_array(char type, const void* data, std::size_t count, std::size_t stride);
  void flush_pending_null();
  std::size_t header_field_bytes() const { return wide_ ? 8 : 4; }
  std::size_t null_record_bytes() const { return wide_ ? 25 : 13; }

  WriterOptions options_;
  bool wide_ = false;
  std::string buf_;
  std::vector<Open> open_;
  /// A just-closed childless record that gets a null record only if a sibling follows (Blender's is_last rule).
  bool pending_null_ = false;
  std::size_t pending_header_ = 0;
  std::string scratch_;  ///< compression buffer, reused
};

/// One property of a parsed record. `type` is the FBX type code; S and R are both std::string, b and c
/// both std::vector<std::uint8_t>.
struct FbxProperty {
  char type = 0;
  std::variant<bool, std::int16_t, std::int32_t, std::int64_t, float, double, std::string, std::vector<float>,
               std::vector<double>, std::vector<std::int32_t>, std::vector<std::int64_t>, std::vector<std::uint8_t>>
      value;

  bool is_array() const {
    return type == 'f' || type == 'd' || type == 'i' || type == 'l' || type == 'b' || type == 'c';
  }
  /// Integer value of C, Y, I or L; throws InvalidInput otherwise.
  std::int64_t as_int() const;
  /// Numeric value of C, Y, I, L, F or D; throws InvalidInput otherwise.
  double as_double() const;
  /// Bytes of S or R; throws InvalidInput otherwise.
  const std::string& as_string() const;
  /// Elements of an f, d, i or l array converted to double; throws InvalidInput otherwise.
  std::vector<double> as_doubles() const;
  /// Elements of an i or l array (or a b / c array) as int64; throws InvalidInput otherwise.
  std::vector<std::int64_t> as_ints() const;
};

/// One parsed record.
struct FbxNode {
  std::string name;
  std::vector<FbxProperty> props;
  std::vector<FbxNode> children;
  std::uint64_t offset = 0;      ///< byte offset of the record in the file
  std::uint64_t end_offset = 0;  ///< its end_offset field
  bool has_null_record = false;  ///< the record ended with a null record

  /// First child named `child`, or nullptr.
  const FbxNode* find(std::string_view child) const;
  /// All children named `child`.
  std::vector<const FbxNode*> find_all(std::string_view child) const;
  /// Property i; throws InvalidInput naming the record if it does not exist.
  const FbxProperty& prop(std::size_t i) const;
};

/// A parsed file: version, top-level records and what the footer looked like.
struct FbxDocument {
  std::uint32_t version = 0;
  std::vector<FbxNode> nodes;  ///< top-level records
  /// The bytes after the top-level null record are exactly Blender's footer for this version.
  bool footer_matches_blender = false;
  const FbxNode* find(std::string_view name) const;
};

/// Parses a binary FBX file. Throws IoError if it cannot be read and ParseError("FILE", 0, "byte N: ...") on
/// malformed content (bad magic, a record or array running past its parent or the file, a bad null record,
/// bad zlib data, an unknown property type, nesting deeper than 64). Never reads out of bounds.
FbxDocument read_fbx_binary(const std::string& path);
/// Same for bytes in memory; `source` names them in error messages.
FbxDocument parse_fbx_binary(std::string_view bytes, const std::string& source = "<memory>");

/// Human-readable indented dump of a parsed tree (like Blender's fbx2json): one line per record with its
/// properties; arrays show their length and the first `max_array_items` elements.
std::string dump_fbx(const FbxDocument& doc, std::size_t max_array_items = 6);

/// Writes bytes to `path` atomically: a temporary file in the same directory, flushed and renamed over
/// `path`. On any failure the temporary is removed, `path` is untouched and IoError names it.
void write_file_atomically(const std::string& path, std::string_view bytes);

}  // namespace zoo::fbx
