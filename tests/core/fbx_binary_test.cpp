// Byte layout of the FBX binary writer and its reader. Ground truth: Blender's io_scene_fbx/encode_bin.py
// (tests/data/fbx/blender_encode_bin_golden.fbx was written by it, see make_golden.py there).
#include "zoo/fbx_binary.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <random>

#include "support/test_support.h"
#include "zoo/error.h"

using namespace std::string_view_literals;
using zoo::fbx::FbxBinaryWriter;
using zoo::fbx::FbxDocument;
using zoo::fbx::parse_fbx_binary;
using zoo::fbx::WriterOptions;

namespace {

template <class T>
T le_at(const std::string& s, std::size_t at) {
  T v;
  std::memcpy(&v, s.data() + at, sizeof(T));
  return v;
}

std::string le_bytes(std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); }

WriterOptions raw_options(std::uint32_t version = 7400) {
  WriterOptions o;
  o.version = version;
  o.compress_arrays = false;
  return o;
}

// The bytes of the only property of a one-record file: everything after "name" up to the record's end.
std::string single_property_bytes(const std::function<void(FbxBinaryWriter&)>& add) {
  FbxBinaryWriter w(raw_options());
  w.begin("P");
  add(w);
  w.end();
  const std::string f = w.finish();
  const auto end = le_at<std::uint32_t>(f, 27);
  EXPECT_EQ(le_at<std::uint32_t>(f, 31), 1u) << "one property";
  const auto plen = le_at<std::uint32_t>(f, 35);
  EXPECT_EQ(27 + 12 + 1 + 1 + plen, end) << "a lone record with properties has no null record";
  return f.substr(27 + 12 + 2, plen);
}

}  // namespace

TEST(FbxBinary, HeaderIsKaydaraMagicAndVersion) {
  FbxBinaryWriter w;
  const std::string f = w.finish();
  ASSERT_GE(f.size(), 27u);
  EXPECT_EQ(f.substr(0, 23), std::string("Kaydara FBX Binary  \0\x1a\0", 23));
  EXPECT_EQ(le_at<std::uint32_t>(f, 23), 7400u);
  // Empty file: the top-level null record (13 bytes in 7.4) follows the header directly.
  EXPECT_EQ(f.substr(27, 13), std::string(13, '\0'));

  FbxBinaryWriter w75(raw_options(7500));
  const std::string f75 = w75.finish();
  EXPECT_EQ(le_at<std::uint32_t>(f75, 23), 7500u);
  EXPECT_EQ(f75.substr(27, 25), std::string(25, '\0'));
  EXPECT_EQ(f75.substr(27 + 25, 16), std::string(zoo::fbx::kFooterId));
}

TEST(FbxBinary, ScalarPropertyEncodings) {
  EXPECT_EQ(single_property_bytes([](auto& w) { w.prop_bool(true); }), "C\x01"sv);
  EXPECT_EQ(single_property_bytes([](auto& w) { w.prop_bool(false); }), std::string("C\0", 2));
  EXPECT_EQ(single_property_bytes([](auto& w) { w.prop_int16(-2); }), "Y\xfe\xff"sv);
  EXPECT_EQ(single_property_bytes([](auto& w) { w.prop_int32(0x01020304); }), "I\x04\x03\x02\x01"sv);
  EXPECT_EQ(single_property_bytes([](auto& w) { w.prop_int64(-1); }), "L\xff\xff\xff\xff\xff\xff\xff\xff"sv);
  EXPECT_EQ(single_property_bytes([](auto& w) { w.prop_float(1.5f); }), std::string("F\0\0\xc0\x3f", 5));
  EXPECT_EQ(single_property_bytes([](auto& w) { w.prop_double(-2.25); }), std::string("D\0\0\0\0\0\0\x02\xc0", 9));
  EXPECT_EQ(single_property_bytes([](auto& w) { w.prop_string("cow\x00\x01Model"sv); }),
            std::string("S\x0a\0\0\0cow\0\x01Model", 15));
  EXPECT_EQ(single_property_bytes([](auto& w) { w.prop_raw("\x00\xff"sv); }), std::string("R\x02\0\0\0\0\xff", 7));
}

TEST(FbxBinary, ArrayPropertyEncodingsRaw) {
  const float f[] = {1.0f, -2.0f};
  EXPECT_EQ(single_property_bytes([&](auto& w) { w.prop_array(std::span<const float>(f)); }),
            "f" + le_bytes(2) + le_bytes(0) + le_bytes(8) + std::string("\0\0\x80\x3f\0\0\0\xc0", 8));
  const double d[] = {0.5};
  EXPECT_EQ(single_property_bytes([&](auto& w) { w.prop_array(std::span<const double>(d)); }),
            "d" + le_bytes(1) + le_bytes(0) + le_bytes(8) + std::string("\0\0\0\0\0\0\xe0\x3f", 8));
  const std::int32_t i[] = {-1, 2};
  EXPECT_EQ(single_property_bytes([&](auto& w) { w.prop_array(std::span<const std::int32_t>(i)); }),
            "i" + le_bytes(2) + le_bytes(0) + le_bytes(8) + std::string("\xff\xff\xff\xff\x02\0\0\0", 8));
  const std::int64_t l[] = {3};
  EXPECT_EQ(single_property_bytes([&](auto& w) { w.prop_array(std::span<const std::int64_t>(l)); }),
            "l" + le_bytes(1) + le_bytes(0) + le_bytes(8) + std::string("\x03\0\0\0\0\0\0\0", 8));
  const std::uint8_t b[] = {1, 0, 1};
  EXPECT_EQ(single_property_bytes([&](auto& w) { w.prop_bool_array(b); }),
            "b" + le_bytes(3) + le_bytes(0) + le_bytes(3) + std::string("\x01\0\x01", 3));
  EXPECT_EQ(single_property_bytes([&](auto& w) { w.prop_array(std::span<const std::int32_t>()); }),
            "i" + le_bytes(0) + le_bytes(0) + le_bytes(0));
}

TEST(FbxBinary, NestedRecordEndOffsetsAndNullRecords) {
  FbxBinaryWriter w(raw_options());
  w.begin("Parent");  // at 27
  w.prop_int32(5);
  w.begin("Child");  // child with a property and no children: no null record of its own
  w.prop_int16(1);
  w.end();
  w.begin("Leaf");  // no properties, last child: no null record (Blender's is_last rule)
  w.end();
  w.end();
  w.begin("Next");  // top level, last record
  w.end();
  const std::string f = w.finish();

  const std::size_t parent = 27;
  const std::size_t parent_props = parent + 12 + 1 + 6;  // header, name length, "Parent"
  EXPECT_EQ(le_at<std::uint32_t>(f, parent + 4), 1u);
  EXPECT_EQ(le_at<std::uint32_t>(f, parent + 8), 5u);  // 'I' + 4 bytes
  const std::size_t child = parent_props + 5;
  const std::size_t child_end = child + 12 + 1 + 5 + 3;
  EXPECT_EQ(le_at<std::uint32_t>(f, child), child_end);
  const std::size_t leaf = child_end;
  const std::size_t leaf_end = leaf + 12 + 1 + 4;
  EXPECT_EQ(le_at<std::uint32_t>(f, leaf), leaf_end) << "last empty child: no null record";
  EXPECT_EQ(le_at<std::uint32_t>(f, leaf + 4), 0u);
  const std::size_t parent_end = leaf_end + 13;
  EXPECT_EQ(le_at<std::uint32_t>(f, parent), parent_end);
  EXPECT_EQ(f.substr(leaf_end, 13), std::string(13, '\0')) << "null record closes Parent's children";
  const std::size_t next = parent_end;
  EXPECT_EQ(le_at<std::uint32_t>(f, next), next + 12 + 1 + 4);
  EXPECT_EQ(f.substr(next + 17, 13), std::string(13, '\0')) << "top-level null record";

  // An empty record that is *not* the last child gets a null record.
  FbxBinaryWriter w2(raw_options());
  w2.begin("P");
  w2.begin("E");
  w2.end();
  w2.begin("F");
  w2.prop_bool(true);
  w2.end();
  w2.end();
  const std::string g = w2.finish();
  const std::size_t e = 27 + 12 + 2;
  EXPECT_EQ(le_at<std::uint32_t>(g, e), e + 12 + 2 + 13);
  EXPECT_EQ(g.substr(e + 14, 13), std::string(13, '\0'));
}

TEST(FbxBinary, Version75Uses64BitFieldsAnd25ByteNullRecords) {
  FbxBinaryWriter w(raw_options(7500));
  w.begin("A");
  w.prop_int32(1);
  w.begin("B");
  w.end();
  w.end();
  const std::string f = w.finish();
  const std::size_t a = 27;
  const std::size_t b = a + 24 + 2 + 5;
  const std::size_t b_end = b + 24 + 2;
  EXPECT_EQ(le_at<std::uint64_t>(f, a + 8), 1u);
  EXPECT_EQ(le_at<std::uint64_t>(f, a + 16), 5u);
  EXPECT_EQ(le_at<std::uint64_t>(f, b), b_end);
  EXPECT_EQ(le_at<std::uint64_t>(f, a), b_end + 25);
  EXPECT_EQ(f.substr(b_end, 25), std::string(25, '\0'));
  const FbxDocument doc = parse_fbx_binary(f);
  EXPECT_EQ(doc.version, 7500u);
  ASSERT_EQ(doc.nodes.size(), 1u);
  ASSERT_EQ(doc.nodes[0].children.size(), 1u);
  EXPECT_EQ(doc.nodes[0].children[0].name, "B");
  EXPECT_TRUE(doc.footer_matches_blender);
}

TEST(FbxBinary, CompressedArrayRoundTrip) {
  std::vector<double> v(1000);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = std::sin(0.01 * static_cast<double>(i));
  std::vector<std::int32_t> idx(5000);
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<std::int32_t>(i % 97) - 40;
  FbxBinaryWriter w;  // default: compress above 128 bytes, zlib level 1
  w.begin("Data");
  w.prop_array(std::span<const double>(v));
  w.prop_array(std::span<const std::int32_t>(idx));
  const std::int32_t small[] = {1, 2, 3};
  w.prop_array(std::span<const std::int32_t>(small));  // 12 bytes: stays raw
  w.end();
  const std::string f = w.finish();

  // First array: type, count, encoding 1, compressed length, then zlib data that inflates to the doubles.
  const std::size_t p = 27 + 12 + 1 + 4;
  ASSERT_EQ(f[p], 'd');
  EXPECT_EQ(le_at<std::uint32_t>(f, p + 1), 1000u);
  EXPECT_EQ(le_at<std::uint32_t>(f, p + 5), 1u) << "encoding 1 = zlib";
  const auto clen = le_at<std::uint32_t>(f, p + 9);
  EXPECT_LT(clen, 8000u);
  std::vector<double> inflated(1000);
  uLongf out_len = 8000;
  ASSERT_EQ(uncompress(reinterpret_cast<Bytef*>(inflated.data()), &out_len,
                       reinterpret_cast<const Bytef*>(f.data() + p + 13), clen),
            Z_OK);
  EXPECT_EQ(out_len, 8000u);
  EXPECT_EQ(inflated, v);

  const FbxDocument doc = parse_fbx_binary(f);
  ASSERT_EQ(doc.nodes.size(), 1u);
  const auto& props = doc.nodes[0].props;
  ASSERT_EQ(props.size(), 3u);
  EXPECT_EQ(std::get<std::vector<double>>(props[0].value), v);
  EXPECT_EQ(std::get<std::vector<std::int32_t>>(props[1].value), idx);
  EXPECT_EQ(std::get<std::vector<std::int32_t>>(props[2].value), std::vector<std::int32_t>({1, 2, 3}));
}

TEST(FbxBinary, FooterIsBlenders) {
  for (int extra = 0; extra < 20; ++extra) {  // every padding length
    FbxBinaryWriter w;
    w.begin("X");
    w.prop_string(std::string(static_cast<std::size_t>(extra), 'a'));
    w.end();
    const std::string f = w.finish();
    const std::size_t body = 27 + 12 + 2 + 5 + static_cast<std::size_t>(extra) + 13;
    std::string expect(zoo::fbx::kFooterId);
    expect.append(4, '\0');
    std::size_t pad = ((body + 20 + 15) & ~std::size_t{15}) - (body + 20);
    if (pad == 0) pad = 16;
    expect.append(pad, '\0');
    expect += le_bytes(7400);
    expect.append(120, '\0');
    expect.append(zoo::fbx::kFooterMagic);
    ASSERT_EQ(f.size(), body + expect.size());
    EXPECT_EQ(f.substr(body), expect) << "string of " << extra;
  }
}

TEST(FbxBinary, IdenticalToBlendersEncodeBin) {
  const std::string golden =
      zoo::test::read_file(std::string(ZOO_TEST_DATA_DIR) + "/fbx/blender_encode_bin_golden.fbx");
  ASSERT_FALSE(golden.empty()) << "tests/data/fbx/blender_encode_bin_golden.fbx missing";

  FbxBinaryWriter w;  // default options, as encode_bin: arrays <= 128 bytes stay raw
  auto rec_i32 = [&](std::string_view n, std::int32_t v) {
    w.begin(n);
    w.prop_int32(v);
    w.end();
  };
  w.begin("FBXHeaderExtension");
  rec_i32("FBXHeaderVersion", 1003);
  rec_i32("FBXVersion", 7400);
  w.begin("Empty");
  w.end();
  w.begin("Types");
  w.prop_bool(true);
  w.prop_int16(-2);
  w.prop_int32(-3);
  w.prop_int64(std::int64_t{1} << 40);
  w.prop_float(1.5f);
  w.prop_double(-2.25);
  w.prop_string("cow\x00\x01Model"sv);
  w.prop_raw("\x00\xff\x10"sv);
  w.end();
  w.end();
  w.begin("FileId");
  w.prop_raw(zoo::fbx::kFileId);
  w.end();
  w.begin("CreationTime");
  w.prop_string(zoo::fbx::kCreationTime);
  w.end();
  w.begin("Arrays");
  const float fl[] = {1.0f, 2.5f, -3.0f};
  const double db[] = {0.1, 0.2};
  const std::int32_t in[] = {0, -1, 2147483647};
  const std::int64_t lo[] = {-5, std::int64_t{1} << 50};
  const std::uint8_t bo[] = {1, 0, 1};
  std::vector<double> sixteen(16);
  for (int i = 0; i < 16; ++i) sixteen[static_cast<std::size_t>(i)] = i;
  w.begin("Floats");
  w.prop_array(std::span<const float>(fl));
  w.end();
  w.begin("Doubles");
  w.prop_array(std::span<const double>(db));
  w.end();
  w.begin("Ints");
  w.prop_array(std::span<const std::int32_t>(in));
  w.end();
  w.begin("Longs");
  w.prop_array(std::span<const std::int64_t>(lo));
  w.end();
  w.begin("Bools");
  w.prop_bool_array(bo);
  w.end();
  w.begin("NoInts");
  w.prop_array(std::span<const std::int32_t>());
  w.end();
  w.begin("Sixteen");
  w.prop_array(std::span<const double>(sixteen));
  w.end();
  w.end();
  w.begin("Objects");
  w.begin("AnimationStack");
  w.prop_int64(7);
  w.prop_string(
      "Take\x00\x01"
      "AnimStack"sv);
  w.prop_string("");
  w.end();
  w.begin("AnimationLayer");
  w.prop_int64(8);
  w.prop_string(
      "Take\x00\x01"
      "AnimLayer"sv);
  w.prop_string("");
  w.end();
  w.begin("AnimationLayer");
  w.prop_int64(9);
  w.prop_string("");
  w.prop_string("");
  w.end();
  w.begin("Model");
  w.prop_int64(10);
  w.end();
  w.end();
  w.begin("Nested");
  w.begin("A");
  w.begin("B");
  rec_i32("C", 1);
  w.end();
  w.end();
  w.begin("Empty2");
  w.end();
  w.end();
  w.begin("Last");
  w.end();
  const std::string mine = w.finish();

  ASSERT_EQ(mine.size(), golden.size());
  for (std::size_t i = 0; i < mine.size(); ++i)
    ASSERT_EQ(static_cast<int>(static_cast<unsigned char>(mine[i])),
              static_cast<int>(static_cast<unsigned char>(golden[i])))
        << "first difference at byte " << i;

  // And the reader sees the tree encode_bin wrote.
  const FbxDocument doc = parse_fbx_binary(golden, "golden");
  EXPECT_EQ(doc.version, 7400u);
  EXPECT_TRUE(doc.footer_matches_blender);
  ASSERT_EQ(doc.nodes.size(), 7u);
  EXPECT_EQ(doc.nodes[0].name, "FBXHeaderExtension");
  const auto* types = doc.nodes[0].find("Types");
  ASSERT_NE(types, nullptr);
  ASSERT_EQ(types->props.size(), 8u);
  EXPECT_EQ(types->props[0].as_int(), 1);
  EXPECT_EQ(types->props[1].as_int(), -2);
  EXPECT_EQ(types->props[2].as_int(), -3);
  EXPECT_EQ(types->props[3].as_int(), std::int64_t{1} << 40);
  EXPECT_EQ(types->props[4].as_double(), 1.5);
  EXPECT_EQ(types->props[5].as_double(), -2.25);
  EXPECT_EQ(types->props[6].as_string(), "cow\x00\x01Model"sv);
  EXPECT_EQ(types->props[7].type, 'R');
  EXPECT_EQ(doc.find("FileId")->prop(0).as_string(), zoo::fbx::kFileId);
  const auto* arrays = doc.find("Arrays");
  ASSERT_NE(arrays, nullptr);
  EXPECT_EQ(arrays->find("Longs")->prop(0).as_ints(), std::vector<std::int64_t>({-5, std::int64_t{1} << 50}));
  EXPECT_EQ(arrays->find("Bools")->prop(0).as_ints(), std::vector<std::int64_t>({1, 0, 1}));
  EXPECT_TRUE(arrays->find("NoInts")->prop(0).as_ints().empty());
  EXPECT_EQ(doc.find("Objects")->find_all("AnimationLayer").size(), 2u);
  EXPECT_TRUE(doc.nodes[0].find("Empty")->has_null_record);
  EXPECT_FALSE(doc.find("Nested")->find("Empty2")->has_null_record);
}

TEST(FbxBinary, ReaderRoundTripAllTypes) {
  for (std::uint32_t version : {7400u, 7500u}) {
    FbxBinaryWriter w(WriterOptions{version});
    w.begin("Root");
    w.prop_bool(false);
    w.prop_int16(32767);
    w.prop_int32(-2147483647 - 1);
    w.prop_int64(-(std::int64_t{1} << 62));
    w.prop_float(-0.125f);
    w.prop_double(1e300);
    w.prop_string("");
    w.prop_raw(std::string(300, '\x7f'));
    std::vector<float> f(100, 0.25f);
    std::vector<std::int64_t> l(40);
    for (std::size_t i = 0; i < l.size(); ++i) l[i] = static_cast<std::int64_t>(i) * 46186158000LL;
    w.prop_array(std::span<const float>(f));
    w.prop_array(std::span<const std::int64_t>(l));
    for (int k = 0; k < 3; ++k) {
      w.begin("Kid");
      w.prop_int32(k);
      if (k == 1) {
        w.begin("Grandkid");
        w.end();
        w.begin("Grandkid");
        w.end();
      }
      w.end();
    }
    w.end();
    w.begin("Tail");
    w.prop_string("end");
    w.end();
    const FbxDocument doc = parse_fbx_binary(w.finish());
    EXPECT_EQ(doc.version, version);
    EXPECT_TRUE(doc.footer_matches_blender);
    ASSERT_EQ(doc.nodes.size(), 2u);
    const auto& r = doc.nodes[0];
    ASSERT_EQ(r.props.size(), 10u);
    EXPECT_EQ(r.props[0].as_int(), 0);
    EXPECT_EQ(r.props[1].as_int(), 32767);
    EXPECT_EQ(r.props[2].as_int(), -2147483647LL - 1);
    EXPECT_EQ(r.props[3].as_int(), -(std::int64_t{1} << 62));
    EXPECT_EQ(r.props[4].as_double(), -0.125);
    EXPECT_EQ(r.props[5].as_double(), 1e300);
    EXPECT_EQ(r.props[6].as_string(), "");
    EXPECT_EQ(r.props[7].as_string(), std::string(300, '\x7f'));
    EXPECT_EQ(std::get<std::vector<float>>(r.props[8].value), f);
    EXPECT_EQ(r.props[9].as_ints(), l);
    ASSERT_EQ(r.children.size(), 3u);
    EXPECT_EQ(r.children[1].find_all("Grandkid").size(), 2u);
    EXPECT_EQ(r.children[2].prop(0).as_int(), 2);
    EXPECT_EQ(doc.nodes[1].prop(0).as_string(), "end");
    EXPECT_THROW(r.prop(10), zoo::InvalidInput);
    EXPECT_THROW(r.props[6].as_int(), zoo::InvalidInput);
    EXPECT_NE(zoo::fbx::dump_fbx(doc).find("Grandkid:"), std::string::npos);
  }
}

TEST(FbxBinary, WriterRejectsMisuse) {
  FbxBinaryWriter w;
  EXPECT_THROW(w.prop_int32(1), std::logic_error) << "property outside a record";
  EXPECT_THROW(w.end(), std::logic_error);
  EXPECT_THROW(w.begin(""), std::logic_error);
  EXPECT_THROW(w.begin(std::string(256, 'n')), std::logic_error);
  w.begin("A");
  w.begin("B");
  w.end();
  EXPECT_THROW(w.prop_int32(1), std::logic_error) << "property after a child";
  EXPECT_THROW(w.finish(), std::logic_error) << "record still open";
  EXPECT_THROW(FbxBinaryWriter{WriterOptions{6100}}, zoo::InvalidInput);
}

TEST(FbxBinary, ReaderRejectsMalformedFilesWithoutCrashing) {
  FbxBinaryWriter w;
  w.begin("Objects");
  w.begin("Geometry");
  w.prop_int64(1);
  std::vector<double> v(64, 1.5);
  w.prop_array(std::span<const double>(v));  // compressed
  w.end();
  w.begin("Model");
  w.prop_string("m");
  w.end();
  w.end();
  const std::string good = w.finish();
  ASSERT_NO_THROW(parse_fbx_binary(good));

  EXPECT_THROW(parse_fbx_binary("Kaydara FBX Ascii"), zoo::ParseError);
  EXPECT_THROW(parse_fbx_binary(good.substr(0, 60), "cut.fbx"), zoo::ParseError);
  try {
    parse_fbx_binary(good.substr(0, 60), "cut.fbx");
  } catch (const zoo::ParseError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cut.fbx: byte ", 0), 0u) << e.what();
  }
  std::string bad_end = good;
  const std::uint32_t huge = 1u << 30;
  std::memcpy(bad_end.data() + 27, &huge, 4);
  EXPECT_THROW(parse_fbx_binary(bad_end), zoo::ParseError);
  std::string bad_type = good;
  bad_type[27 + 12 + 1 + 7 + 12 + 1 + 8] = 'Q';  // Geometry's first property type code
  EXPECT_THROW(parse_fbx_binary(bad_type), zoo::ParseError);

  // Every single-byte corruption either parses or throws a zoo::Error: never crashes or reads out of bounds.
  std::mt19937 rng(7);
  int thrown = 0;
  for (std::size_t i = 0; i < good.size(); ++i) {
    std::string c = good;
    c[i] = static_cast<char>(c[i] ^ static_cast<char>(1 + rng() % 255));
    try {
      parse_fbx_binary(c);
    } catch (const zoo::Error&) {
      ++thrown;
    }
  }
  EXPECT_GT(thrown, 50);
}

TEST(FbxBinary, AtomicWriteReplacesOrLeavesUntouched) {
  zoo::test::TempDir dir;
  const std::string path = dir.file("a.fbx");
  zoo::fbx::write_file_atomically(path, "first");
  EXPECT_EQ(zoo::test::read_file(path), "first");
  zoo::fbx::write_file_atomically(path, "second");
  EXPECT_EQ(zoo::test::read_file(path), "second");
  EXPECT_THROW(zoo::fbx::write_file_atomically(dir.file("missing/b.fbx"), "x"), zoo::IoError);
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1u) << "no temporary file left behind";
}
