#include "zoo/fbx_binary.h"

#include <zlib.h>

#include <atomic>
#include <bit>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "zoo/atomic_file.h"
#include "zoo/error.h"
#include "zoo/util.h"

namespace zoo::fbx {

static_assert(std::endian::native == std::endian::little, "the FBX writer assumes a little-endian host");

namespace {

template <class T>
void append_le(std::string& buf, T v) {
  static_assert(std::is_trivially_copyable_v<T>);
  char bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T));
  buf.append(bytes, sizeof(T));
}

bool always_gets_null_record(std::string_view name) { return name == "AnimationStack" || name == "AnimationLayer"; }

}  // namespace

// ------------------------------------------------------------------------------------------------ writer

FbxBinaryWriter::FbxBinaryWriter(const WriterOptions& options) : options_(options) {
  if (options_.version < 7100 || options_.version > 7700)
    throw InvalidInput("FBX writer: unsupported version " + std::to_string(options_.version) + " (7100..7700)");
  if (options_.compression_level < 1 || options_.compression_level > 9)
    throw InvalidInput("FBX writer: zlib level must be 1..9");
  wide_ = options_.version >= 7500;
  buf_.reserve(1 << 16);
  buf_.append(kBinaryMagic);
  append_le<std::uint32_t>(buf_, options_.version);
}

void FbxBinaryWriter::put_header_field(std::size_t at, std::uint64_t value) {
  if (wide_) {
    std::memcpy(buf_.data() + at, &value, 8);
  } else {
    if (value > std::numeric_limits<std::uint32_t>::max())
      throw InvalidInput("FBX writer: a 7.4 file cannot pass 4 GiB (record offset " + std::to_string(value) +
                         "); write FBX 7.5");
    const auto v32 = static_cast<std::uint32_t>(value);
    std::memcpy(buf_.data() + at, &v32, 4);
  }
}

void FbxBinaryWriter::flush_pending_null() {
  if (!pending_null_) return;
  pending_null_ = false;
  // The previous sibling turned out not to be the last child: it gets its null record after all.
  buf_.append(null_record_bytes(), '\0');
  put_header_field(pending_header_, buf_.size());
}

void FbxBinaryWriter::seal(Open& rec) {
  if (rec.sealed) return;
  rec.sealed = true;
  const std::size_t w = header_field_bytes();
  put_header_field(rec.header + w, rec.prop_count);
  // The property list starts after the three fields and the name; props_begin points there.
  put_header_field(rec.header + 2 * w, buf_.size() - rec.props_begin);
}

void FbxBinaryWriter::begin(std::string_view name) {
  if (name.empty() || name.size() > 255)
    throw std::logic_error("FBX writer: record name must be 1..255 bytes: '" + std::string(name) + "'");
  flush_pending_null();
  if (!open_.empty()) {
    Open& parent = open_.back();
    seal(parent);
    parent.has_children = true;
  }
  Open rec;
  rec.header = buf_.size();
  buf_.append(3 * header_field_bytes(), '\0');
  buf_.push_back(static_cast<char>(static_cast<unsigned char>(name.size())));
  buf_.append(name);
  rec.props_begin = buf_.size();
  rec.always_null = always_gets_null_record(name);
  open_.push_back(rec);
}

void FbxBinaryWriter::end() {
  if (open_.empty()) throw std::logic_error("FBX writer: end() without begin()");
  Open rec = open_.back();
  open_.pop_back();
  if (rec.has_children) {
    // Its last child may be waiting for a sibling: there is none, so no null record for that child.
    pending_null_ = false;
    seal(rec);
    buf_.append(null_record_bytes(), '\0');
    put_header_field(rec.header, buf_.size());
    return;
  }
  seal(rec);
  put_header_field(rec.header, buf_.size());
  if (rec.prop_count == 0 || rec.always_null) {
    pending_null_ = true;
    pending_header_ = rec.header;
  }
}

void FbxBinaryWriter::start_property(char type) {
  if (open_.empty()) throw std::logic_error("FBX writer: property outside a record");
  Open& rec = open_.back();
  if (rec.sealed) throw std::logic_error("FBX writer: property added after a child record");
  ++rec.prop_count;
  buf_.push_back(type);
}

void FbxBinaryWriter::prop_bool(bool v) {
  start_property('C');
  buf_.push_back(v ? 1 : 0);
}
void FbxBinaryWriter::prop_int16(std::int16_t v) {
  start_property('Y');
  append_le(buf_, v);
}
void FbxBinaryWriter::prop_int32(std::int32_t v) {
  start_property('I');
  append_le(buf_, v);
}
void FbxBinaryWriter::prop_int64(std::int64_t v) {
  start_property('L');
  append_le(buf_, v);
}
void FbxBinaryWriter::prop_float(float v) {
  start_property('F');
  append_le(buf_, v);
}
void FbxBinaryWriter::prop_double(double v) {
  start_property('D');
  append_le(buf_, v);
}
void FbxBinaryWriter::prop_string(std::string_view v) {
  if (v.size() > std::numeric_limits<std::uint32_t>::max()) throw InvalidInput("FBX writer: string over 4 GiB");
  start_property('S');
  append_le<std::uint32_t>(buf_, static_cast<std::uint32_t>(v.size()));
  buf_.append(v);
}
void FbxBinaryWriter::prop_raw(std::string_view v) {
  if (v.size() > std::numeric_limits<std::uint32_t>::max()) throw InvalidInput("FBX writer: raw data over 4 GiB");
  start_property('R');
  append_le<std::uint32_t>(buf_, static_cast<std::uint32_t>(v.size()));
  buf_.append(v);
}

void FbxBinaryWriter::put_array(char type, const void* data, std::size_t count, std::size_t stride) {
  const std::size_t raw = count * stride;
  if (count > std::numeric_limits<std::uint32_t>::max() || raw > std::numeric_limits<std::uint32_t>::max())
    throw InvalidInput("FBX writer: array of " + std::to_string(count) + " elements is too large for FBX");
  start_property(type);
  const auto* bytes = static_cast<const Bytef*>(data);
  append_le<std::uint32_t>(buf_, static_cast<std::uint32_t>(count));
  if (options_.compress_arrays && raw > options_.compress_threshold) {
    uLongf out_len = compressBound(static_cast<uLong>(raw));
    scratch_.resize(out_len);
    const int rc = compress2(reinterpret_cast<Bytef*>(scratch_.data()), &out_len, bytes, static_cast<uLong>(raw),
                             options_.compression_level);
    if (rc != Z_OK) throw IoError("FBX writer: zlib compression failed (" + std::to_string(rc) + ")");
    append_le<std::uint32_t>(buf_, 1);
    append_le<std::uint32_t>(buf_, static_cast<std::uint32_t>(out_len));
    buf_.append(scratch_.data(), out_len);
  } else {
    append_le<std::uint32_t>(buf_, 0);
    append_le<std::uint32_t>(buf_, static_cast<std::uint32_t>(raw));
    if (raw) buf_.append(reinterpret_cast<const char*>(bytes), raw);
  }
}

void FbxBinaryWriter::prop_array(std::span<const float> v) { put_array('f', v.data(), v.size(), 4); }
void FbxBinaryWriter::prop_array(std::span<const double> v) { put_array('d', v.data(), v.size(), 8); }
void FbxBinaryWriter::prop_array(std::span<const std::int32_t> v) { put_array('i', v.data(), v.size(), 4); }
void FbxBinaryWriter::prop_array(std::span<const std::int64_t> v) { put_array('l', v.data(), v.size(), 8); }
void FbxBinaryWriter::prop_bool_array(std::span<const std::uint8_t> v) { put_array('b', v.data(), v.size(), 1); }

std::string FbxBinaryWriter::finish() {
  if (!open_.empty())
    throw std::logic_error("FBX writer: finish() with " + std::to_string(open_.size()) + " open records");
  pending_null_ = false;  // the last top-level record gets no null record of its own
  buf_.append(null_record_bytes(), '\0');
  // Footer, exactly as encode_bin.write(): id, 4 zero bytes, padding to 16 (a full 16 if aligned),
  // version, 120 zero bytes, magic.
  buf_.append(kFooterId);
  buf_.append(4, '\0');
  const std::size_t ofs = buf_.size();
  std::size_t pad = ((ofs + 15) & ~std::size_t{15}) - ofs;
  if (pad == 0) pad = 16;
  buf_.append(pad, '\0');
  append_le<std::uint32_t>(buf_, options_.version);
  buf_.append(120, '\0');
  buf_.append(kFooterMagic);
  if (!wide_ && buf_.size() > std::numeric_limits<std::uint32_t>::max())
    throw InvalidInput("FBX writer: a 7.4 file cannot pass 4 GiB; write FBX 7.5");
  std::string out;
  out.swap(buf_);
  return out;
}

// ------------------------------------------------------------------------------------------------ reader

namespace {

class Parser {
 public:
  Parser(std::string_view bytes, const std::string& source) : b_(bytes), source_(source) {}

  FbxDocument parse() {
    FbxDocument doc;
    if (b_.size() < 27 || b_.substr(0, kBinaryMagic.size()) != kBinaryMagic)
      fail(0, "not a binary FBX file (missing \"Kaydara FBX Binary\" header)");
    doc.version = read<std::uint32_t>(23);
    if (doc.version < 7000 || doc.version > 9999) fail(23, "implausible FBX version " + std::to_string(doc.version));
    wide_ = doc.version >= 7500;
    null_len_ = wide_ ? 25 : 13;
    std::size_t pos = 27;
    for (;;) {
      if (pos + header_len() > b_.size()) fail(pos, "file ends before the top-level null record");
      if (is_null_record(pos)) {
        pos += null_len_;
        break;
      }
      FbxNode node;
      pos = read_node(pos, b_.size(), 0, node);
      doc.nodes.push_back(std::move(node));
    }
    doc.footer_matches_blender = footer_matches(pos, doc.version);
    return doc;
  }

 private:
  [[noreturn]] void fail(std::size_t at, const std::string& what) const {
    throw ParseError(source_, 0, "byte " + std::to_string(at) + ": " + what);
  }

  template <class T>
  T read(std::size_t at) const {
    if (at > b_.size() || b_.size() - at < sizeof(T)) fail(at, "unexpected end of file");
    T v;
    std::memcpy(&v, b_.data() + at, sizeof(T));
    return v;
  }

  std::size_t header_len() const { return wide_ ? 24 : 12; }
  std::uint64_t read_field(std::size_t at) const {
    return wide_ ? read<std::uint64_t>(at) : static_cast<std::uint64_t>(read<std::uint32_t>(at));
  }
  bool is_null_record(std::size_t at) const {
    if (at + null_len_ > b_.size()) return false;
    for (std::size_t i = 0; i < null_len_; ++i)
      if (b_[at + i] != '\0') return false;
    return true;
  }

  std::size_t read_node(std::size_t pos, std::size_t limit, int depth, FbxNode& node) {
    if (depth > 64) fail(pos, "records nested deeper than 64");
    const std::size_t start = pos;
    const std::uint64_t end = read_field(pos);
    const std::uint64_t nprops = read_field(pos + (wide_ ? 8 : 4));
    const std::uint64_t props_len = read_field(pos + (wide_ ? 16 : 8));
    pos += header_len();
    const auto name_len = static_cast<unsigned char>(read<char>(pos));
    pos += 1;
    if (pos + name_len > b_.size()) fail(pos, "record name runs past the end of the file");
    node.name.assign(b_.data() + pos, name_len);
    pos += name_len;
    node.offset = start;
    node.end_offset = end;
    if (end > limit || end < pos)
      fail(start, "record '" + node.name + "' ends at " + std::to_string(end) + ", outside its parent (" +
                      std::to_string(pos) + ".." + std::to_string(limit) + ")");
    if (props_len > end - pos) fail(start, "properties of record '" + node.name + "' run past the record");
    const std::size_t props_end = pos + static_cast<std::size_t>(props_len);
    if (nprops > props_len) fail(start, "record '" + node.name + "' claims more properties than bytes");
    node.props.reserve(static_cast<std::size_t>(nprops));
    for (std::uint64_t i = 0; i < nprops; ++i) {
      FbxProperty p;
      pos = read_property(pos, props_end, p, node.name);
      node.props.push_back(std::move(p));
    }
    if (pos != props_end)
      fail(pos, "record '" + node.name + "': property list length mismatch (" + std::to_string(props_end - start) +
                    " expected)");
    if (pos < end) {
      if (end - pos < null_len_) fail(pos, "record '" + node.name + "': no room for its null record");
      while (pos < end - null_len_) {
        FbxNode child;
        pos = read_node(pos, end - null_len_, depth + 1, child);
        node.children.push_back(std::move(child));
      }
      if (pos != end - null_len_ || !is_null_record(pos))
        fail(pos, "record '" + node.name + "': failed to read the nested block null record");
      pos += null_len_;
      node.has_null_record = true;
    }
    if (pos != end) fail(pos, "record '" + node.name + "': end offset not reached");
    return pos;
  }

  template <class T>
  std::vector<T> read_array(std::size_t& pos, std::size_t limit, const std::string& where) {
    const auto count = read<std::uint32_t>(pos);
    const auto encoding = read<std::uint32_t>(pos + 4);
    const auto len = read<std::uint32_t>(pos + 8);
    const std::size_t at = pos;
    pos += 12;
    if (len > limit - std::min(limit, pos)) fail(at, where + ": array data runs past its record");
    const std::uint64_t raw = std::uint64_t{count} * sizeof(T);
    std::vector<T> out;
    if (encoding == 0) {
      if (raw != len)
        fail(at, where + ": raw array of " + std::to_string(count) + " elements has " + std::to_string(len) + " bytes");
      out.resize(count);
      if (raw) std::memcpy(out.data(), b_.data() + pos, static_cast<std::size_t>(raw));
    } else if (encoding == 1) {
      // deflate cannot expand data more than ~1032:1; refuse absurd claims before allocating.
      if (raw > std::uint64_t{len} * 1100 + 1024) fail(at, where + ": compressed array claims an implausible size");
      out.resize(count);
      uLongf out_len = static_cast<uLongf>(raw);
      const int rc = uncompress(reinterpret_cast<Bytef*>(out.data()), &out_len,
                                reinterpret_cast<const Bytef*>(b_.data() + pos), len);
      if (rc != Z_OK || out_len != raw)
        fail(at, where + ": bad zlib data (" + std::to_string(rc) + ", " + std::to_string(out_len) + " of " +
                     std::to_string(raw) + " bytes)");
    } else {
      fail(at, where + ": unknown array encoding " + std::to_string(encoding));
    }
    pos += len;
    return out;
  }

  std::size_t read_property(std::size_t pos, std::size_t limit, FbxProperty& p, const std::string& node) {
    if (pos >= limit) fail(pos, "record '" + node + "': property runs past the property list");
    p.type = b_[pos];
    const std::string where = "record '" + node + "' property type '" + std::string(1, p.type) + "'";
    ++pos;
    auto need = [&](std::size_t n) {
      if (pos > limit || limit - pos < n) fail(pos, where + " runs past the property list");
    };
    switch (p.type) {
      case 'C':
        need(1);
        p.value = b_[pos] != 0;
        return pos + 1;
      case 'Y':
        need(2);
        p.value = read<std::int16_t>(pos);
        return pos + 2;
      case 'I':
        need(4);
        p.value = read<std::int32_t>(pos);
        return pos + 4;
      case 'L':
        need(8);
        p.value = read<std::int64_t>(pos);
        return pos + 8;
      case 'F':
        need(4);
        p.value = read<float>(pos);
        return pos + 4;
      case 'D':
        need(8);
        p.value = read<double>(pos);
        return pos + 8;
      case 'S':
      case 'R': {
        need(4);
        const auto len = read<std::uint32_t>(pos);
        pos += 4;
        need(len);
        p.value = std::string(b_.data() + pos, len);
        return pos + len;
      }
      case 'f':
        need(12);
        p.value = read_array<float>(pos, limit, where);
        return pos;
      case 'd':
        need(12);
        p.value = read_array<double>(pos, limit, where);
        return pos;
      case 'i':
        need(12);
        p.value = read_array<std::int32_t>(pos, limit, where);
        return pos;
      case 'l':
        need(12);
        p.value = read_array<std::int64_t>(pos, limit, where);
        return pos;
      case 'b':
      case 'c':
        need(12);
        p.value = read_array<std::uint8_t>(pos, limit, where);
        return pos;
      default:
        fail(pos - 1,
             "record '" + node + "': unknown property type code " + std::to_string(static_cast<unsigned char>(p.type)));
    }
  }

  bool footer_matches(std::size_t pos, std::uint32_t version) const {
    std::string expect;
    expect.append(kFooterId);
    expect.append(4, '\0');
    const std::size_t ofs = pos + expect.size();
    std::size_t pad = ((ofs + 15) & ~std::size_t{15}) - ofs;
    if (pad == 0) pad = 16;
    expect.append(pad, '\0');
    append_le<std::uint32_t>(expect, version);
    expect.append(120, '\0');
    expect.append(kFooterMagic);
    return b_.substr(pos) == expect;
  }

  std::string_view b_;
  const std::string& source_;
  bool wide_ = false;
  std::size_t null_len_ = 13;
};

[[noreturn]] void wrong_type(char type, const char* wanted) {
  throw InvalidInput(std::string("FBX property of type '") + type + "' is not " + wanted);
}

}  // namespace

std::int64_t FbxProperty::as_int() const {
  switch (type) {
    case 'C': return std::get<bool>(value) ? 1 : 0;
    case 'Y': return std::get<std::int16_t>(value);
    case 'I': return std::get<std::int32_t>(value);
    case 'L': return std::get<std::int64_t>(value);
    default: wrong_type(type, "an integer");
  }
}

double FbxProperty::as_double() const {
  switch (type) {
    case 'F': return std::get<float>(value);
    case 'D': return std::get<double>(value);
    case 'C':
    case 'Y':
    case 'I':
    case 'L': return static_cast<double>(as_int());
    default: wrong_type(type, "a number");
  }
}

const std::string& FbxProperty::as_string() const {
  if (type != 'S' && type != 'R') wrong_type(type, "a string");
  return std::get<std::string>(value);
}

std::vector<double> FbxProperty::as_doubles() const {
  auto conv = [](const auto& v) { return std::vector<double>(v.begin(), v.end()); };
  switch (type) {
    case 'f': return conv(std::get<std::vector<float>>(value));
    case 'd': return std::get<std::vector<double>>(value);
    case 'i': return conv(std::get<std::vector<std::int32_t>>(value));
    case 'l': return conv(std::get<std::vector<std::int64_t>>(value));
    default: wrong_type(type, "a numeric array");
  }
}

std::vector<std::int64_t> FbxProperty::as_ints() const {
  auto conv = [](const auto& v) { return std::vector<std::int64_t>(v.begin(), v.end()); };
  switch (type) {
    case 'i': return conv(std::get<std::vector<std::int32_t>>(value));
    case 'l': return std::get<std::vector<std::int64_t>>(value);
    case 'b':
    case 'c': return conv(std::get<std::vector<std::uint8_t>>(value));
    default: wrong_type(type, "an integer array");
  }
}

const FbxNode* FbxNode::find(std::string_view child) const {
  for (const FbxNode& c : children)
    if (c.name == child) return &c;
  return nullptr;
}

std::vector<const FbxNode*> FbxNode::find_all(std::string_view child) const {
  std::vector<const FbxNode*> out;
  for (const FbxNode& c : children)
    if (c.name == child) out.push_back(&c);
  return out;
}

const FbxProperty& FbxNode::prop(std::size_t i) const {
  if (i >= props.size())
    throw InvalidInput("FBX record '" + name + "' at byte " + std::to_string(offset) + " has no property " +
                       std::to_string(i));
  return props[i];
}

const FbxNode* FbxDocument::find(std::string_view name) const {
  for (const FbxNode& n : nodes)
    if (n.name == name) return &n;
  return nullptr;
}

FbxDocument parse_fbx_binary(std::string_view bytes, const std::string& source) {
  return Parser(bytes, source).parse();
}

FbxDocument read_fbx_binary(const std::string& path) {
  return parse_fbx_binary(read_file_bytes(path, "FBX file"), path);
}

// ------------------------------------------------------------------------------------------------ dump

namespace {

std::string printable(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c == 0 && i + 1 < s.size() && s[i + 1] == '\x01') {
      out += "::";  // name/class separator
      ++i;
    } else if (c < 32 || c >= 127 || c == '"' || c == '\\') {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

void dump_node(std::ostringstream& os, const FbxNode& n, int depth, std::size_t max_items) {
  os << std::string(2 * depth, ' ') << n.name << ":";
  for (const FbxProperty& p : n.props) {
    os << ' ';
    if (p.is_array()) {
      std::vector<double> v;
      if (p.type == 'b' || p.type == 'c') {
        const auto iv = p.as_ints();
        v.assign(iv.begin(), iv.end());
      } else {
        v = p.as_doubles();
      }
      os << p.type << '[' << v.size() << "]{";
      for (std::size_t i = 0; i < v.size() && i < max_items; ++i) os << (i ? "," : "") << v[i];
      if (v.size() > max_items) os << ",...";
      os << '}';
    } else if (p.type == 'S') {
      os << '"' << printable(p.as_string()) << '"';
    } else if (p.type == 'R') {
      os << "R[" << p.as_string().size() << "]";
    } else if (p.type == 'F' || p.type == 'D') {
      os << p.as_double();
    } else {
      os << p.as_int();
    }
  }
  os << '\n';
  for (const FbxNode& c : n.children) dump_node(os, c, depth + 1, max_items);
}

}  // namespace

std::string dump_fbx(const FbxDocument& doc, std::size_t max_array_items) {
  std::ostringstream os;
  os.precision(9);
  os << "FBX " << doc.version << (doc.footer_matches_blender ? " (footer as Blender writes it)" : " (other footer)")
     << '\n';
  for (const FbxNode& n : doc.nodes) dump_node(os, n, 0, max_array_items);
  return os.str();
}

// ------------------------------------------------------------------------------------------------ atomic file

void write_file_atomically(const std::string& path, std::string_view bytes) {
  zoo::write_file_atomically(path, bytes);  // shared with the other exporters (atomic_file.h)
}

}  // namespace zoo::fbx
