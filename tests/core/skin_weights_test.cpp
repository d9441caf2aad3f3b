#include "zoo/skin_weights.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "support/test_support.h"
#include "zoo/error.h"

namespace zoo {
namespace {

using test::TempDir;
using test::write_file;

Eigen::MatrixXd example_dense() {
  Eigen::MatrixXd W(4, 5);
  W << 0.1, 0.2, 0.3, 0.4, 0.0,   //
      0.0, 0.0, 1.0, 0.0, 0.0,    //
      0.5, 0.5, 0.0, 0.0, 0.0,    //
      0.05, 0.6, 0.0, 0.3, 0.05;  //
  return W;
}

TEST(SkinWeights, FromDenseKeepsTheLargestSortedAndRenormalised) {
  const SkinWeights w = skin_weights_from_dense(example_dense(), 2);
  EXPECT_EQ(w.influences, 2);
  ASSERT_EQ(w.vertex_count(), 4);
  ASSERT_EQ(w.bone.cols(), 2);
  // Row 0: 0.4 (bone 3) and 0.3 (bone 2), renormalised to 4/7, 3/7.
  EXPECT_EQ(w.bone(0, 0), 3);
  EXPECT_EQ(w.bone(0, 1), 2);
  EXPECT_NEAR(w.weight(0, 0), 4.0 / 7.0, 1e-15);
  EXPECT_NEAR(w.weight(0, 1), 3.0 / 7.0, 1e-15);
  // Row 1: a single bone, padded with bone 0 / weight 0.
  EXPECT_EQ(w.bone(1, 0), 2);
  EXPECT_EQ(w.weight(1, 0), 1.0);
  EXPECT_EQ(w.bone(1, 1), 0);
  EXPECT_EQ(w.weight(1, 1), 0.0);
  // Row 2: tie broken towards the lower bone index.
  EXPECT_EQ(w.bone(2, 0), 0);
  EXPECT_EQ(w.bone(2, 1), 1);
  EXPECT_DOUBLE_EQ(w.weight(2, 0), 0.5);
  EXPECT_NO_THROW(validate_skin_weights(w, 4, 5));
}

TEST(SkinWeights, MinWeightDropsSmallEntriesButKeepsTheLargest) {
  const SkinWeights w = skin_weights_from_dense(example_dense(), 4, 0.1);
  // Row 3: 0.05 entries dropped: 0.6 / 0.9 and 0.3 / 0.9.
  EXPECT_NEAR(w.weight(3, 0), 0.6 / 0.9, 1e-15);
  EXPECT_NEAR(w.weight(3, 1), 0.3 / 0.9, 1e-15);
  EXPECT_EQ(w.weight(3, 2), 0.0);
  EXPECT_EQ(w.weight(3, 3), 0.0);
  // A row entirely below min_weight keeps its largest entry.
  Eigen::MatrixXd tiny(1, 3);
  tiny << 1e-4, 3e-4, 2e-4;
  const SkinWeights t = skin_weights_from_dense(tiny, 4, 0.01);
  EXPECT_EQ(t.bone(0, 0), 1);
  EXPECT_EQ(t.weight(0, 0), 1.0);
  EXPECT_NO_THROW(validate_skin_weights(t, 1, 3));
}

TEST(SkinWeights, DenseRoundTrip) {
  Eigen::MatrixXd W = example_dense();
  const SkinWeights w = skin_weights_from_dense(W, 4);
  const Eigen::MatrixXd D = skin_weights_to_dense(w, 5);
  for (int i = 0; i < W.rows(); ++i) W.row(i) /= W.row(i).sum();
  EXPECT_LT((D - W).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_THROW(skin_weights_to_dense(w, 3), InvalidInput);  // bone 3 and 4 out of range
}

TEST(SkinWeights, FromDenseRejectsBadInput) {
  Eigen::MatrixXd W = example_dense();
  W(2, 1) = std::numeric_limits<double>::quiet_NaN();
  try {
    skin_weights_from_dense(W, 4);
    FAIL() << "NaN accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 2, bone 1"), std::string::npos) << e.what();
  }
  W = example_dense();
  W(0, 0) = -0.1;
  EXPECT_THROW(skin_weights_from_dense(W, 4), InvalidInput);
  W = example_dense();
  W.row(1).setZero();
  EXPECT_THROW(skin_weights_from_dense(W, 4), InvalidInput);
  EXPECT_THROW(skin_weights_from_dense(example_dense(), 0), InvalidInput);
  EXPECT_THROW(skin_weights_from_dense(example_dense(), kMaxInfluences + 1), InvalidInput);
}

TEST(SkinWeights, ValidateNamesEachFault) {
  const SkinWeights good = skin_weights_from_dense(example_dense(), 3);
  EXPECT_NO_THROW(validate_skin_weights(good, 4, 5));
  auto expect_fault = [&](SkinWeights w, int nv, int nb, const std::string& needle) {
    try {
      validate_skin_weights(w, nv, nb, "w");
      ADD_FAILURE() << "accepted; expected: " << needle;
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_fault(good, 5, 5, "rows");
  expect_fault(good, 4, 3, "bone index");
  SkinWeights w = good;
  w.weight(1, 0) = 0.7;  // row 1 sums to 0.7
  expect_fault(w, 4, 5, "vertex 1: weights sum");
  w = good;
  std::swap(w.weight(0, 0), w.weight(0, 1));
  expect_fault(w, 4, 5, "vertex 0: weights are not sorted");
  w = good;
  w.weight(2, 0) = std::numeric_limits<double>::infinity();
  expect_fault(w, 4, 5, "vertex 2");
  w = good;
  w.bone(1, 2) = 4;  // padding slot with a bone
  expect_fault(w, 4, 5, "padding");
  w = good;
  w.bone(2, 1) = w.bone(2, 0);
  expect_fault(w, 4, 5, "used twice");
  w = good;
  w.influences = 9;
  expect_fault(w, 4, 5, "influences");
}

TEST(Attachment, RoundTripIsExact) {
  TempDir dir;
  // Weights with awkward decimals.
  Eigen::MatrixXd W(3, 4);
  W << 1.0 / 3, 2.0 / 3, 0, 0,  //
      0.1, 0.2, 0.3, 0.4,       //
      0, 0, 0, 1;
  const SkinWeights w = skin_weights_from_dense(W, 4);
  const std::string path = dir.file("attachment.out");
  write_attachment(path, w, 4);
  const std::string text = test::read_file(path);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3);
  EXPECT_EQ(text.substr(text.rfind('\n', text.size() - 2) + 1), "0 0 0 1\n");
  const SkinWeights r = read_attachment(path, 3, 4, 4);
  ASSERT_EQ(r.vertex_count(), 3);
  EXPECT_EQ(r.bone, w.bone);
  EXPECT_LT((r.weight - w.weight).cwiseAbs().maxCoeff(), 1e-15);
  // Inferred bone count, fewer influences.
  const SkinWeights r2 = read_attachment(path, 3, -1, 2);
  EXPECT_EQ(r2.influences, 2);
  EXPECT_EQ(r2.bone(1, 0), 3);
  EXPECT_NEAR(r2.weight(1, 0), 0.4 / 0.7, 1e-15);
  // No temporary file is left behind.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) ++files, (void)e;
  EXPECT_EQ(files, 1);
}

TEST(Attachment, ReadsPinocchioStyleTextAndRenormalises) {
  TempDir dir;
  const std::string path = dir.file("a.out");
  // Pinocchio writes rounded weights with a trailing space; Windows line ends and trailing blank lines too.
  write_file(path, "0.5 0.5 0 \r\n1e-05 0.99999 0 \r\n0.3333 0.3333 0.3333\n\n\n");
  const SkinWeights w = read_attachment(path, 3, 3, 4);
  EXPECT_NO_THROW(validate_skin_weights(w, 3, 3));
  EXPECT_NEAR(w.weight(2, 0), 1.0 / 3, 1e-15);
  EXPECT_EQ(w.bone(1, 0), 1);
  // min_weight drops the 1e-05.
  const SkinWeights d = read_attachment(path, 3, 3, 4, 1e-3);
  EXPECT_EQ(d.weight(1, 0), 1.0);
  EXPECT_EQ(d.weight(1, 1), 0.0);
}

// Expects read_attachment to throw a ParseError at `line` whose message contains `needle`.
void expect_parse_error(const std::string& text, int vertices, int bones, int line, const std::string& needle) {
  TempDir dir;
  const std::string path = dir.file("bad.out");
  write_file(path, text);
  try {
    read_attachment(path, vertices, bones);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    const std::string prefix = line > 0 ? path + ":" + std::to_string(line) + ": " : path + ": ";
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
  }
}

TEST(Attachment, ErrorsNameTheLine) {
  expect_parse_error("1 0\n0 1 0\n1 0\n", 3, 2, 2, "has 3 weights, expected 2");
  expect_parse_error("1 0\n1\n", 2, 2, 2, "has 1 weights, expected 2");
  expect_parse_error("1 0\n0 nan\n", 2, 2, 2, "not finite");
  expect_parse_error("1 0\ninf 0\n", 2, 2, 2, "not finite");
  expect_parse_error("1 0\n0 1\n0.5 -0.5\n", 3, 2, 3, "negative");
  expect_parse_error("1 0\n0 x1\n", 2, 2, 2, "not a number");
  expect_parse_error("1 0\n0 0.5.5\n", 2, 2, 2, "not a number");
  expect_parse_error("1 0\n0 0\n", 2, 2, 2, "all weights are 0");
  expect_parse_error("1 0\n0 1\n", 3, 2, 2, "ends after 2 lines of weights, expected 3");
  expect_parse_error("", 1, 2, 0, "ends after 0 lines");
  expect_parse_error("1 0\n0 1\n1 0\n", 2, 2, 3, "more lines than the mesh has vertices (2)");
  expect_parse_error("1 0\n\n0 1\n", 2, 2, 2, "empty line");
  // Inferred column count: later lines must match the first.
  expect_parse_error("1 0 0\n0 1\n", 2, -1, 2, "has 2 weights, expected 3");
}

TEST(Attachment, IoErrors) {
  TempDir dir;
  EXPECT_THROW(read_attachment(dir.file("missing.out"), 3, 2), IoError);
  const SkinWeights w = skin_weights_from_dense(example_dense(), 4);
  EXPECT_THROW(write_attachment(dir.file("no/such/dir/a.out"), w, 5), IoError);
  EXPECT_THROW(write_attachment(dir.file("a.out"), w, 3), InvalidInput);  // bone 3, 4 out of range
  EXPECT_FALSE(std::filesystem::exists(dir.file("a.out")));
}

TEST(Attachment, FailedWriteLeavesThePreviousFile) {
  TempDir dir;
  const std::string path = dir.file("a.out");
  write_file(path, "previous\n");
  SkinWeights bad = skin_weights_from_dense(example_dense(), 4);
  bad.weight(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(write_attachment(path, bad, 5), InvalidInput);
  EXPECT_EQ(test::read_file(path), "previous\n");
}

}  // namespace
}  // namespace zoo
