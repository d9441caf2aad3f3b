#include "zoo/mesh_io.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>

#include "support/test_support.h"
#include "zoo/error.h"
#include "zoo/primitives.h"

namespace zoo {
namespace {

using test::message_of;
using test::read_file;
using test::TempDir;
using test::write_file;

// Line of the ParseError thrown by reading `path` (-1 if none).
int parse_error_line(const std::string& path) {
  try {
    read_mesh(path);
  } catch (const ParseError& e) {
    return e.line();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a ParseError: " << e.what();
  }
  return -1;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// ------------------------------------------------------------------------------------------------ OFF

TEST(MeshIoOff, ReadsTheZooBear) {
  ZOO_REQUIRE_ZOO_MESH("bear");
  MeshReadReport rep;
  const Mesh m = read_mesh(test::zoo_mesh("bear"), &rep);
  EXPECT_EQ(m.vertex_count(), 13826);
  EXPECT_EQ(m.face_count(), 27648);
  EXPECT_EQ(rep.format, "OFF");
  EXPECT_EQ(rep.dropped_faces, 0);
  // First vertex line of the file: -0.571085 -0.424564 0.319222
  EXPECT_EQ(m.V(0, 0), -0.571085);
  EXPECT_EQ(m.V(0, 1), -0.424564);
  EXPECT_EQ(m.V(0, 2), 0.319222);
}

TEST(MeshIoOff, AcceptsCommentsBlankLinesCrlfColoursPolygonsAndCountsOnTheHeaderLine) {
  TempDir dir;
  const std::string p = dir.file("quirks.off");
  write_file(p,
             "# a comment before the header\r\n"
             "OFF 5 4 0   # counts on the header line\r\n"
             "\r\n"
             "0 0 0\r\n"
             "1 0 0 # trailing comment\r\n"
             "  1 1 0   \r\n"
             "\t0 1 0 0.5 0.5 0.5\r\n"  // extra vertex columns (colour) are ignored
             "0.5 0.5 1e0\r\n"
             "# faces\r\n"
             "4 0 1 2 3 255 0 0\r\n"  // quad with a colour: 2 triangles
             "3 0 1 4\r\n"
             "3 1 1 4\r\n"  // degenerate: dropped
             "5 0 1 2 3 4\r\n"
             "\r\n");
  MeshReadReport rep;
  const Mesh m = read_mesh(p, &rep);
  ASSERT_EQ(m.vertex_count(), 5);
  EXPECT_EQ(m.face_count(), 2 + 1 + 3);
  EXPECT_EQ(rep.triangulated_polygons, 2);
  EXPECT_EQ(rep.dropped_faces, 1);
  EXPECT_EQ(m.V(4, 2), 1.0);
  // Fan triangulation from the first vertex, in order.
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 2, 3));
  EXPECT_EQ(m.F.row(2), Eigen::RowVector3i(0, 1, 4));
  EXPECT_EQ(m.F.row(5), Eigen::RowVector3i(0, 3, 4));
}

TEST(MeshIoOff, AcceptsCountsOnTheirOwnLineAfterComments) {
  TempDir dir;
  const std::string p = dir.file("a.off");
  write_file(p, "OFF\n# comment\n\n3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const Mesh m = read_mesh(p);
  EXPECT_EQ(m.vertex_count(), 3);
  EXPECT_EQ(m.face_count(), 1);
}

TEST(MeshIoOff, KeepsNonManifoldFaces) {
  // Three triangles sharing the edge 0-1: an OpenMesh halfedge mesh would drop the third.
  TempDir dir;
  const std::string p = dir.file("fin.off");
  write_file(p, "OFF\n5 3 0\n0 0 0\n1 0 0\n0.5 1 0\n0.5 -1 0\n0.5 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n");
  const Mesh m = read_mesh(p);
  EXPECT_EQ(m.face_count(), 3);
}

TEST(MeshIoOff, MissingFileIsAnIoErrorNamingThePath) {
  const std::string p = "/nonexistent/dir/cow.off";
  const std::string msg = message_of<IoError>([&] { read_mesh(p); });
  EXPECT_TRUE(contains(msg, p)) << msg;
}

TEST(MeshIoOff, EmptyGarbageAndHeaderErrors) {
  TempDir dir;
  write_file(dir.file("empty.off"), "");
  EXPECT_TRUE(contains(message_of<ParseError>([&] { read_mesh(dir.file("empty.off")); }), "empty.off"));
  write_file(dir.file("blank.off"), "\n  \n# only a comment\n");
  EXPECT_THROW(read_mesh(dir.file("blank.off")), ParseError);
  write_file(dir.file("garbage.off"), std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
  EXPECT_EQ(parse_error_line(dir.file("garbage.off")), 1);
  write_file(dir.file("words.off"), "hello world\n");
  EXPECT_TRUE(contains(message_of<ParseError>([&] { read_mesh(dir.file("words.off")); }), "words.off:1:"));
  write_file(dir.file("nocounts.off"), "OFF\n");
  EXPECT_THROW(read_mesh(dir.file("nocounts.off")), ParseError);
  write_file(dir.file("negcount.off"), "OFF\n-3 1 0\n");
  EXPECT_EQ(parse_error_line(dir.file("negcount.off")), 2);
  write_file(dir.file("badcount.off"), "OFF\n3 one 0\n");
  EXPECT_EQ(parse_error_line(dir.file("badcount.off")), 2);
  write_file(dir.file("binary.off"), "OFF BINARY\n");
  EXPECT_TRUE(contains(message_of<ParseError>([&] { read_mesh(dir.file("binary.off")); }), "binary"));
  write_file(dir.file("nofaces.off"), "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n");
  EXPECT_THROW(read_mesh(dir.file("nofaces.off")), ParseError);
}

TEST(MeshIoOff, TruncatedFilesNameWhatIsMissing) {
  TempDir dir;
  const std::string p = dir.file("t.off");
  write_file(p, "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n");  // one vertex and both faces missing
  std::string msg = message_of<ParseError>([&] { read_mesh(p); });
  EXPECT_TRUE(contains(msg, "3 of 4 vertices")) << msg;
  write_file(p, "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n");  // second face missing
  msg = message_of<ParseError>([&] { read_mesh(p); });
  EXPECT_TRUE(contains(msg, "1 of 2 faces")) << msg;
  write_file(p, "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1");  // cut inside a face line
  EXPECT_EQ(parse_error_line(p), 8);
}

TEST(MeshIoOff, WrongCountsAreCaught) {
  TempDir dir;
  const std::string p = dir.file("c.off");
  // Face count too small: the extra face line is reported.
  write_file(p, "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 2 3\n");
  EXPECT_EQ(parse_error_line(p), 8);
  // Vertex count too small: the last vertex line is read as a face and rejected, with a hint.
  write_file(p, "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 2 3\n");
  const std::string msg = message_of<ParseError>([&] { read_mesh(p); });
  EXPECT_TRUE(contains(msg, "c.off:6:")) << msg;
  EXPECT_TRUE(contains(msg, "too small")) << msg;
  // Vertex count too large: faces are read as vertices, and the file ends early.
  write_file(p, "OFF\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 2 3\n");
  EXPECT_THROW(read_mesh(p), ParseError);
  // A face with fewer indices than it announces.
  write_file(p, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n");
  EXPECT_EQ(parse_error_line(p), 6);
}

TEST(MeshIoOff, NonFiniteCoordinateNamesTheVertexAndLine) {
  TempDir dir;
  const std::string p = dir.file("nan.off");
  write_file(p, "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n");
  const std::string msg = message_of<ParseError>([&] { read_mesh(p); });
  EXPECT_TRUE(contains(msg, "nan.off:4:")) << msg;
  EXPECT_TRUE(contains(msg, "vertex 1")) << msg;
  write_file(p, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 inf\n3 0 1 2\n");
  EXPECT_EQ(parse_error_line(p), 5);
  write_file(p, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 1e999\n3 0 1 2\n");  // overflows a double
  EXPECT_EQ(parse_error_line(p), 5);
  write_file(p, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 zero\n3 0 1 2\n");
  EXPECT_TRUE(contains(message_of<ParseError>([&] { read_mesh(p); }), "'zero' is not a number"));
}

TEST(MeshIoOff, IndexOutOfRangeNamesTheFaceAndLine) {
  TempDir dir;
  const std::string p = dir.file("range.off");
  write_file(p, "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 3\n");
  std::string msg = message_of<ParseError>([&] { read_mesh(p); });
  EXPECT_TRUE(contains(msg, "range.off:7:")) << msg;
  EXPECT_TRUE(contains(msg, "face 1")) << msg;
  EXPECT_TRUE(contains(msg, "vertex 3")) << msg;
  write_file(p, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n");
  EXPECT_EQ(parse_error_line(p), 6);
  write_file(p, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1.5 2\n");
  EXPECT_EQ(parse_error_line(p), 6);
  write_file(p, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n");  // a "face" with 2 vertices
  EXPECT_EQ(parse_error_line(p), 6);
}

TEST(MeshIoOff, AllFacesDegenerateIsAnError) {
  TempDir dir;
  const std::string p = dir.file("deg.off");
  write_file(p, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 0 2\n");
  EXPECT_TRUE(contains(message_of<ParseError>([&] { read_mesh(p); }), "degenerate"));
}

// ------------------------------------------------------------------------------------------------ OBJ

TEST(MeshIoObj, ReadsPolygonsSlashFormsNegativeIndicesAndSkipsTheRest) {
  TempDir dir;
  const std::string p = dir.file("a.obj");
  write_file(p,
             "# exported\r\n"
             "mtllib a.mtl\r\n"
             "o thing\r\n"
             "v 0 0 0\r\n"
             "v 1 0 0 1.0\r\n"          // w ignored
             "v 1 1 0 0.2 0.3 0.4\r\n"  // vertex colour ignored
             "v 0 1 0\r\n"
             "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\n"
             "usemtl skin\ns 1\ng body\n"
             "f 1/1/1 2/2/1 3/3/1 4//1\n"  // quad, slash forms
             "f -4 -3 -1\n"                // relative indices: 1 2 4
             "f 1 1 2\n"                   // degenerate: dropped
             "l 1 2\n"
             "p 3\n");
  MeshReadReport rep;
  const Mesh m = read_mesh(p, &rep);
  EXPECT_EQ(rep.format, "OBJ");
  ASSERT_EQ(m.vertex_count(), 4);
  ASSERT_EQ(m.face_count(), 3);
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 2, 3));
  EXPECT_EQ(m.F.row(2), Eigen::RowVector3i(0, 1, 3));
  EXPECT_EQ(rep.triangulated_polygons, 1);
  EXPECT_EQ(rep.dropped_faces, 1);
  EXPECT_EQ(rep.ignored_primitives, 2);
  EXPECT_EQ(m.V(1, 0), 1.0);
  EXPECT_EQ(m.V(2, 2), 0.0);
}

TEST(MeshIoObj, Errors) {
  TempDir dir;
  const std::string p = dir.file("e.obj");
  write_file(p, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n");
  std::string msg = message_of<ParseError>([&] { read_mesh(p); });
  EXPECT_TRUE(contains(msg, "e.obj:5:")) << msg;
  EXPECT_TRUE(contains(msg, "face 1")) << msg;
  write_file(p, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");  // OBJ is 1-based
  EXPECT_EQ(parse_error_line(p), 4);
  write_file(p, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 1 2\n");  // relative before the first vertex
  EXPECT_EQ(parse_error_line(p), 4);
  write_file(p, "v 0 0 0\nv 1 NaN 0\nv 0 1 0\nf 1 2 3\n");
  msg = message_of<ParseError>([&] { read_mesh(p); });
  EXPECT_TRUE(contains(msg, "e.obj:2:") && contains(msg, "vertex 1")) << msg;
  write_file(p, "v 0 0\n");
  EXPECT_EQ(parse_error_line(p), 1);
  write_file(p, "");
  EXPECT_THROW(read_mesh(p), ParseError);
  write_file(p, std::string("\x7f\x45LF\x02\x01\x01\0\0\0", 10));
  EXPECT_EQ(parse_error_line(p), 1);
  write_file(p, "just some words\n");
  EXPECT_THROW(read_mesh(p), ParseError);
  write_file(p, "v 0 0 0\nv 1 0 0\nv 0 1 0\n");  // no faces
  EXPECT_THROW(read_mesh(p), ParseError);
  write_file(p, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n");
  EXPECT_EQ(parse_error_line(p), 4);
}

// ------------------------------------------------------------------------------------------------ PLY

TEST(MeshIoPly, ReadsAsciiWithExtraPropertiesAndElements) {
  TempDir dir;
  const std::string p = dir.file("a.ply");
  write_file(p,
             "ply\r\nformat ascii 1.0\r\ncomment made by hand\r\n"
             "element vertex 4\r\nproperty float y\r\nproperty float x\r\nproperty uchar red\r\nproperty double z\r\n"
             "element face 2\r\nproperty uchar flags\r\nproperty list uchar int vertex_indices\r\n"
             "property list uchar float texcoord\r\n"
             "element edge 1\r\nproperty int vertex1\r\nproperty int vertex2\r\n"
             "end_header\r\n"
             "0 0 255 0\r\n0 1 0 0\r\n1 1 0 0\r\n1 0 0 0.25\r\n"
             "7 4 0 1 2 3 2 0.5 0.5\r\n"
             "0 3 0 1 3 0\r\n"
             "0 1\r\n");
  MeshReadReport rep;
  const Mesh m = read_mesh(p, &rep);
  EXPECT_EQ(rep.format, "PLY (ascii)");
  ASSERT_EQ(m.vertex_count(), 4);
  EXPECT_EQ(m.face_count(), 3);
  EXPECT_EQ(m.V(1, 0), 1.0);  // x is the second property
  EXPECT_EQ(m.V(2, 1), 1.0);
  EXPECT_EQ(m.V(3, 2), 0.25);
  EXPECT_EQ(rep.triangulated_polygons, 1);
}

// Binary PLY bytes with the given byte order: float x y z, uchar/int face lists.
std::string binary_ply(bool little, const std::vector<float>& xyz, const std::vector<std::vector<int>>& faces,
                       size_t cut = 0) {
  std::string s = std::string("ply\nformat ") + (little ? "binary_little_endian" : "binary_big_endian") +
                  " 1.0\nelement vertex " + std::to_string(xyz.size() / 3) +
                  "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                  std::to_string(faces.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  auto put = [&](const void* p, size_t n) {
    std::string b(static_cast<const char*>(p), n);
    if (!little) std::reverse(b.begin(), b.end());  // the test machine is little endian
    s += b;
  };
  for (float x : xyz) put(&x, 4);
  for (const auto& f : faces) {
    s += static_cast<char>(f.size());
    for (int i : f) put(&i, 4);
  }
  if (cut) s.resize(s.size() - cut);
  return s;
}

TEST(MeshIoPly, ReadsBinaryOfBothByteOrders) {
  TempDir dir;
  const std::vector<float> xyz = {0, 0, 0, 1.5f, 0, 0, 0, 2.25f, 0, 0, 0, -3};
  const std::vector<std::vector<int>> faces = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3, 1}};
  for (bool little : {true, false}) {
    const std::string p = dir.file(little ? "le.ply" : "be.ply");
    write_file(p, binary_ply(little, xyz, faces));
    MeshReadReport rep;
    const Mesh m = read_mesh(p, &rep);
    EXPECT_EQ(rep.format, little ? "PLY (binary little endian)" : "PLY (binary big endian)");
    ASSERT_EQ(m.vertex_count(), 4);
    ASSERT_EQ(m.face_count(), 4);
    EXPECT_EQ(m.V(1, 0), 1.5);
    EXPECT_EQ(m.V(2, 1), 2.25);
    EXPECT_EQ(m.V(3, 2), -3.0);
    EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 3, 1));
  }
}

TEST(MeshIoPly, Errors) {
  TempDir dir;
  const std::string p = dir.file("e.ply");
  const std::vector<float> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  write_file(p, binary_ply(true, xyz, {{0, 1, 2}}, 3));  // truncated binary
  std::string msg = message_of<ParseError>([&] { read_mesh(p); });
  EXPECT_TRUE(contains(msg, "face 0") && contains(msg, "truncated")) << msg;
  write_file(p, binary_ply(true, xyz, {{0, 1, 7}}));
  msg = message_of<ParseError>([&] { read_mesh(p); });
  EXPECT_TRUE(contains(msg, "face 0") && contains(msg, "vertex 7")) << msg;
  write_file(p, binary_ply(true, {0, 0, 0, 1, std::nanf(""), 0, 0, 1, 0}, {{0, 1, 2}}));
  msg = message_of<ParseError>([&] { read_mesh(p); });
  EXPECT_TRUE(contains(msg, "vertex 1")) << msg;
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  write_file(p, head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
  EXPECT_EQ(parse_error_line(p), 13);
  write_file(p, head + "0 0 0\n1 0\n0 1 0\n3 0 1 2\n");  // short vertex line
  EXPECT_EQ(parse_error_line(p), 11);
  write_file(p, head + "0 0 0\n1 0 0\n0 1 0\n");  // face missing
  EXPECT_THROW(read_mesh(p), ParseError);
  write_file(p, head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n");  // more data than declared
  EXPECT_EQ(parse_error_line(p), 14);
  write_file(p, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n");  // no end_header
  EXPECT_THROW(read_mesh(p), ParseError);
  write_file(p, "ply\nformat ascii 1.0\nelement vertex 3\nproperty flaot x\nend_header\n");
  EXPECT_EQ(parse_error_line(p), 4);
  write_file(p, "not a ply\n");
  EXPECT_EQ(parse_error_line(p), 1);
  write_file(p, "");
  EXPECT_THROW(read_mesh(p), ParseError);
}

// ------------------------------------------------------------------------------------------------ round trips

Mesh awkward_mesh() {
  Mesh m = make_sphere(1.0, 8, 12);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    for (int k = 0; k < 3; ++k) m.V(i, k) = m.V(i, k) * (1 + 1e-3 * u(rng)) + u(rng) * 1e-9;
  // Values with no short decimal form, extremes, and a negative zero.
  m.V(0, 0) = 0.1;
  m.V(0, 1) = 1.0 / 3.0;
  m.V(0, 2) = -0.0;
  m.V(1, 0) = 1e-300;
  m.V(1, 1) = -1.7976931348623157e308;
  m.V(1, 2) = 4.9406564584124654e-324;  // smallest subnormal
  m.V(2, 0) = 123456789.123456789;
  return m;
}

void expect_identical(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.V.rows(), b.V.rows());
  ASSERT_EQ(a.F.rows(), b.F.rows());
  for (Eigen::Index i = 0; i < a.V.rows(); ++i)
    for (int k = 0; k < 3; ++k)
      ASSERT_EQ(std::memcmp(&a.V(i, k), &b.V(i, k), sizeof(double)), 0)
          << "vertex " << i << " coordinate " << k << ": " << a.V(i, k) << " vs " << b.V(i, k);
  EXPECT_TRUE((a.F.array() == b.F.array()).all());
}

TEST(MeshIoRoundTrip, OffObjPlyAreBitExact) {
  TempDir dir;
  const Mesh m = awkward_mesh();
  for (const char* name : {"r.off", "r.obj", "r.ply", "R.OFF"}) {
    const std::string p = dir.file(name);
    write_mesh(p, m);
    SCOPED_TRACE(name);
    expect_identical(m, read_mesh(p));
  }
  const std::string p = dir.file("rb.ply");
  write_mesh(p, m, MeshWriteOptions{true});
  MeshReadReport rep;
  expect_identical(m, read_mesh(p, &rep));
  EXPECT_EQ(rep.format, "PLY (binary little endian)");
}

TEST(MeshIoRoundTrip, ZooCowThroughEveryWriter) {
  ZOO_REQUIRE_ZOO_MESH("cow");
  TempDir dir;
  const Mesh cow = read_mesh(test::zoo_mesh("cow"));
  for (const char* name : {"cow.off", "cow.obj", "cow.ply"}) {
    write_mesh(dir.file(name), cow);
    expect_identical(cow, read_mesh(dir.file(name)));
  }
}

// ------------------------------------------------------------------------------------------------ STL

void put_f32(std::string& s, float x) { s.append(reinterpret_cast<const char*>(&x), 4); }

TEST(MeshIoStl, BinarySoupIsJoined) {
  TempDir dir;
  const std::string p = dir.file("soup.stl");
  // A unit square as two facets (6 corners, 4 distinct), plus one facet that is degenerate.
  const float tris[3][9] = {{0, 0, 0, 1, 0, 0, 1, 1, 0}, {0, 0, 0, 1, 1, 0, 0, 1, 0}, {1, 0, 0, 1, 0, 0, 0, 1, 0}};
  std::string s(80, ' ');
  const uint32_t n = 3;
  s.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tris) {
    for (int k = 0; k < 3; ++k) put_f32(s, k == 2 ? 1.f : 0.f);
    for (float x : t) put_f32(s, x);
    s.append(2, '\0');
  }
  write_file(p, s);
  MeshReadReport rep;
  const Mesh m = read_mesh(p, &rep);
  EXPECT_EQ(rep.format, "STL (binary)");
  EXPECT_EQ(m.vertex_count(), 4);
  EXPECT_EQ(m.face_count(), 2);
  EXPECT_EQ(rep.joined_vertices, 9 - 4);
  EXPECT_EQ(rep.dropped_faces, 1);
}

TEST(MeshIoStl, AsciiSoupIsJoined) {
  TempDir dir;
  const std::string p = dir.file("tet.stl");
  // A closed tetrahedron as 4 facets: 12 corners, 4 distinct vertices.
  const float v[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int f[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  std::string s = "solid tet\n";
  for (const auto& t : f) {
    s += "  facet normal 0 0 0\n    outer loop\n";
    for (int k = 0; k < 3; ++k)
      s += "      vertex " + std::to_string(v[t[k]][0]) + " " + std::to_string(v[t[k]][1]) + " " +
           std::to_string(v[t[k]][2]) + "\n";
    s += "    endloop\n  endfacet\n";
  }
  s += "endsolid tet\n";
  write_file(p, s);
  MeshReadReport rep;
  const Mesh m = read_mesh(p, &rep);
  EXPECT_EQ(rep.format, "STL (ascii)");
  EXPECT_EQ(m.vertex_count(), 4);
  EXPECT_EQ(m.face_count(), 4);
  EXPECT_EQ(rep.joined_vertices, 8);
  // Closed: every edge in exactly two facets, i.e. V - E + F = 4 - 6 + 4 = 2 with E = 3F/2.
  EXPECT_EQ(m.vertex_count() - 3 * m.face_count() / 2 + m.face_count(), 2);
}

TEST(MeshIoStl, EmptyAndGarbage) {
  TempDir dir;
  write_file(dir.file("e.stl"), "");
  EXPECT_THROW(read_mesh(dir.file("e.stl")), ParseError);
  write_file(dir.file("s.stl"), "solid nothing\nendsolid nothing\n");
  EXPECT_THROW(read_mesh(dir.file("s.stl")), ParseError);
  write_file(dir.file("g.stl"), std::string(200, '\x13'));
  EXPECT_THROW(read_mesh(dir.file("g.stl")), ParseError);
  std::string truncated(80, ' ');  // announces 5 facets, holds 1
  const uint32_t n = 5;
  truncated.append(reinterpret_cast<const char*>(&n), 4);
  truncated.append(50, '\0');
  write_file(dir.file("t.stl"), truncated);
  EXPECT_THROW(read_mesh(dir.file("t.stl")), ParseError);
}

// ------------------------------------------------------------------------------------------------ Assimp

// A unit quad instanced by two nodes: under parent (translate 10,0,0) ∘ child (scale 2), and under a node
// translated by (0,0,5).
const char* kCollada = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries>
    <geometry id="quad" name="quad">
      <mesh>
        <source id="quad-pos">
          <float_array id="quad-pos-array" count="12">0 0 0 1 0 0 1 1 0 0 1 0</float_array>
          <technique_common>
            <accessor source="#quad-pos-array" count="4" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="quad-vtx"><input semantic="POSITION" source="#quad-pos"/></vertices>
        <polylist count="1"><input semantic="VERTEX" source="#quad-vtx" offset="0"/><vcount>4</vcount><p>0 1 2 3</p></polylist>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene" name="scene">
      <node id="parent" name="parent">
        <translate>10 0 0</translate>
        <node id="child" name="child">
          <scale>2 2 2</scale>
          <instance_geometry url="#quad"/>
        </node>
      </node>
      <node id="other" name="other">
        <translate>0 0 5</translate>
        <instance_geometry url="#quad"/>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";

bool has_vertex(const Mesh& m, const Vec3& p, double tol = 1e-6) {
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    if ((m.V.row(i).transpose() - p).norm() < tol) return true;
  return false;
}

TEST(MeshIoAssimp, ColladaNodesAreAppliedAndMeshesMerged) {
  TempDir dir;
  const std::string p = dir.file("scene.dae");
  write_file(p, kCollada);
  MeshReadReport rep;
  const Mesh m = read_mesh(p, &rep);
  EXPECT_EQ(rep.source_meshes, 2);
  EXPECT_EQ(m.vertex_count(), 8);
  EXPECT_EQ(m.face_count(), 4);
  for (const Vec3& q : {Vec3(10, 0, 0), Vec3(12, 0, 0), Vec3(12, 2, 0), Vec3(10, 2, 0), Vec3(0, 0, 5), Vec3(1, 1, 5)})
    EXPECT_TRUE(has_vertex(m, q)) << q.transpose();
  EXPECT_FALSE(has_vertex(m, Vec3(1, 1, 0)));  // the untransformed quad must not appear
}

// One triangle (0,0,0) (1,0,0) (0,1,0) under translation (0,0,-3) ∘ [rotation 90° about Z, scale 2].
const char* kGltf = R"({
  "asset": {"version": "2.0"},
  "scene": 0,
  "scenes": [{"nodes": [0]}],
  "nodes": [{"translation": [0, 0, -3], "children": [1]},
            {"mesh": 0, "rotation": [0, 0, 0.70710678118654752, 0.70710678118654752], "scale": [2, 2, 2]}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
  "buffers": [{"byteLength": 44,
               "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIAAAA="}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}]
})";

TEST(MeshIoAssimp, GltfNodeTransformsAreApplied) {
  TempDir dir;
  const std::string p = dir.file("tri.gltf");
  write_file(p, kGltf);
  MeshReadReport rep;
  const Mesh m = read_mesh(p, &rep);
  ASSERT_EQ(m.vertex_count(), 3);
  ASSERT_EQ(m.face_count(), 1);
  EXPECT_TRUE(has_vertex(m, Vec3(0, 0, -3)));
  EXPECT_TRUE(has_vertex(m, Vec3(0, 2, -3)));
  EXPECT_TRUE(has_vertex(m, Vec3(-2, 0, -3)));
  EXPECT_TRUE(contains(rep.format, "Assimp")) << rep.format;
}

TEST(MeshIoAssimp, BrokenFilesAreParseErrors) {
  TempDir dir;
  write_file(dir.file("bad.gltf"), "{ \"asset\": ");
  EXPECT_TRUE(contains(message_of<ParseError>([&] { read_mesh(dir.file("bad.gltf")); }), "bad.gltf"));
  write_file(dir.file("empty.glb"), "");
  EXPECT_THROW(read_mesh(dir.file("empty.glb")), ParseError);
  write_file(dir.file("junk.dae"), "<COLLADA><oops");
  EXPECT_THROW(read_mesh(dir.file("junk.dae")), ParseError);
  EXPECT_THROW(read_mesh(dir.file("missing.fbx")), IoError);
}

TEST(MeshIo, UnsupportedExtensions) {
  TempDir dir;
  write_file(dir.file("mesh.xyz123"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_TRUE(contains(message_of<InvalidInput>([&] { read_mesh(dir.file("mesh.xyz123")); }), "mesh.xyz123"));
  write_file(dir.file("noext"), "OFF\n");
  EXPECT_THROW(read_mesh(dir.file("noext")), InvalidInput);
  EXPECT_THROW(write_mesh(dir.file("out.stl"), make_box(Vec3(1, 1, 1))), InvalidInput);
  EXPECT_TRUE(can_read_mesh_extension("OFF"));
  EXPECT_TRUE(can_read_mesh_extension("fbx"));
  EXPECT_TRUE(can_read_mesh_extension("glb"));
  EXPECT_FALSE(can_read_mesh_extension("xyz123"));
  EXPECT_EQ(mesh_file_extension("/a/b.c/Cow.OFF"), "off");
  EXPECT_EQ(mesh_file_extension("/a/b.c/cow"), "");
}

// ------------------------------------------------------------------------------------------------ robustness

// Random damage (truncation, flipped/inserted/deleted bytes) to small valid files: every outcome is either a
// valid mesh or a zoo::Error — never another exception, a crash or a NaN (the ASan/UBSan CI job runs this too).
TEST(MeshIoRobustness, DamagedFilesNeverCrash) {
  TempDir dir;
  std::string stl_binary(80, ' ');
  {
    const uint32_t n = 2;
    stl_binary.append(reinterpret_cast<const char*>(&n), 4);
    const float tris[2][9] = {{0, 0, 0, 1, 0, 0, 1, 1, 0}, {0, 0, 0, 1, 1, 0, 0, 1, 0}};
    for (const auto& t : tris) {
      for (int k = 0; k < 3; ++k) put_f32(stl_binary, 0.f);
      for (float x : t) put_f32(stl_binary, x);
      stl_binary.append(2, '\0');
    }
  }
  const std::vector<std::pair<std::string, std::string>> seeds = {
      {"off",
       "OFF\n# c\n5 4 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0 1 1 1\n0.5 0.5 1\n4 0 1 2 3\n3 0 1 4\n3 1 2 4 255 0 0\n3 2 3 4\n"},
      {"obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1 4/1\nf -1 -2 -3\nl 1 2\n"},
      {"ply",
       "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 2\n"
       "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n3 0 1 3\n"},
      {"ply", binary_ply(true, {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, {{0, 1, 2, 3}, {0, 1, 3}})},
      {"stl",
       "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
       "facet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n"},
      {"stl", stl_binary}};
  const std::string alphabet("0123456789-+.e nNaAiI#\n\r\t/\xff\0", 28);
  std::mt19937 rng(2024);
  int read_ok = 0, rejected = 0;
  for (const auto& [ext, base] : seeds) {
    for (int it = 0; it < 400; ++it) {
      // A new name each time: rewriting one file in place makes ext4 flush it (auto_da_alloc), ~5 ms a time.
      const std::string p = dir.file("damaged" + std::to_string(it) + "." + ext);
      std::string s = base;
      for (int m = 0, n = 1 + static_cast<int>(rng() % 4); m < n && !s.empty(); ++m) {
        const size_t pos = rng() % s.size();
        switch (rng() % 5) {
          case 0: s.resize(pos); break;
          case 1: s[pos] = alphabet[rng() % alphabet.size()]; break;
          case 2: s.insert(pos, 1, alphabet[rng() % alphabet.size()]); break;
          case 3: s.erase(pos, 1 + rng() % 8); break;
          default: s[pos] = static_cast<char>(rng()); break;
        }
      }
      write_file(p, s);
      try {
        const Mesh m = read_mesh(p);
        ASSERT_TRUE(m.V.allFinite());
        ASSERT_NO_THROW(validate_mesh(m));
        ++read_ok;
      } catch (const Error&) {
        ++rejected;
      } catch (const std::exception& e) {
        FAIL() << ext << " iteration " << it << ": not a zoo::Error: " << e.what();
      }
      std::filesystem::remove(p);
    }
  }
  EXPECT_GT(read_ok, 0);
  EXPECT_GT(rejected, 0);
}

// ------------------------------------------------------------------------------------------------ atomic writes

std::vector<std::string> files_in(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(MeshIoWrite, MissingDirectoryIsAnIoError) {
  TempDir dir;
  const std::string p = dir.file("no/such/dir/out.off");
  EXPECT_TRUE(contains(message_of<IoError>([&] { write_mesh(p, make_box(Vec3(1, 1, 1))); }), "out.off"));
  EXPECT_THROW(write_mesh(dir.path().string(), make_box(Vec3(1, 1, 1))), InvalidInput);  // no extension
  std::filesystem::create_directory(dir.file("isdir.off"));
  EXPECT_THROW(write_mesh(dir.file("isdir.off"), make_box(Vec3(1, 1, 1))), IoError);
}

TEST(MeshIoWrite, InvalidMeshIsRejectedAndTheOldFileKept) {
  TempDir dir;
  const std::string p = dir.file("keep.off");
  write_mesh(p, make_box(Vec3(1, 1, 1)));
  const std::string before = read_file(p);
  Mesh bad = make_box(Vec3(1, 1, 1));
  bad.V(3, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(write_mesh(p, bad), InvalidInput);
  EXPECT_EQ(read_file(p), before);
  EXPECT_EQ(files_in(dir.path()), std::vector<std::string>{"keep.off"});
}

TEST(MeshIoWrite, FailedWriteLeavesThePreviousFileIntact) {
  // Make the write itself fail half-way: a child process limits its file size (RLIMIT_FSIZE applies to
  // root too), then overwrites an existing small file with a big mesh.
  TempDir dir;
  const std::string p = dir.file("target.obj");
  const Mesh small = make_box(Vec3(1, 1, 1));
  write_mesh(p, small);
  const std::string before = read_file(p);
  const Mesh big = make_sphere(1.0, 100, 100);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    signal(SIGXFSZ, SIG_IGN);
    struct rlimit lim;
    getrlimit(RLIMIT_FSIZE, &lim);
    lim.rlim_cur = 4096;
    setrlimit(RLIMIT_FSIZE, &lim);
    int code = 1;
    try {
      write_mesh(p, big);
      code = 2;  // should have failed
    } catch (const IoError&) {
      code = 0;
    } catch (...) {
      code = 3;
    }
    _exit(code);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "2: the write did not fail, 3: wrong exception";
  EXPECT_EQ(read_file(p), before);                                          // old content intact
  EXPECT_EQ(files_in(dir.path()), std::vector<std::string>{"target.obj"});  // no temporary left
  expect_identical(small, read_mesh(p));
  // And without the limit the same write succeeds and replaces the file.
  write_mesh(p, big);
  expect_identical(big, read_mesh(p));
  EXPECT_EQ(files_in(dir.path()), std::vector<std::string>{"target.obj"});
}

}  // namespace
}  // namespace zoo
