// Bounds by design (issue 15): frame numbers and ranges (zoo/frame_limits.h), the project JSON's nesting depth,
// string length and numbers beyond a double: errors naming the file and the line, before any work.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "support/test_support.h"
#include "zoo/animation_clip.h"
#include "zoo/error.h"
#include "zoo/export_range.h"
#include "zoo/frame_limits.h"
#include "zoo/project.h"

namespace {

using zoo::test::message_of;
using zoo::test::TempDir;
using zoo::test::write_file;

TEST(FrameLimits, RangesAreCheckedWithoutOverflow) {
  EXPECT_NO_THROW(zoo::check_frame_range(0, 23, "x"));
  EXPECT_NO_THROW(zoo::check_frame_range(-100, zoo::kMaxClipFrames - 101, "x"));
  const std::string m =
      message_of<zoo::InvalidInput>([] { zoo::check_frame_range(-2147483648LL, 2147483647LL, "--frames"); });
  EXPECT_EQ(m.rfind("--frames: frame -2147483648 is beyond", 0), 0u) << m;
  EXPECT_NE(message_of<zoo::InvalidInput>([] { zoo::check_frame_range(0, 1000000, "x"); }).find("at most 100000"),
            std::string::npos);
  EXPECT_THROW(zoo::check_frame_range(5, 2, "x"), zoo::InvalidInput);
  EXPECT_THROW(zoo::check_frame_number(zoo::kMaxFrameNumber + 1, "x"), zoo::InvalidInput);
}

TEST(ExportRange, TheFirstRowThatNoFloat32FileHoldsIsFound) {
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(4, 3);
  P(3, 1) = 1e15;  // the bound itself is inside
  EXPECT_EQ(zoo::first_row_beyond_export_range(P, 1.0), -1);
  EXPECT_EQ(zoo::first_row_beyond_export_range(P, 2.0), 3);    // 2e15 m
  EXPECT_EQ(zoo::first_row_beyond_export_range(P, 0.01), -1);  // a unit below a metre never lifts the bound
  P(2, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(zoo::first_row_beyond_export_range(P, 1.0), 2);
  EXPECT_EQ(zoo::export_range_fault(P, 2, 1.0), "is not finite");
  P(1, 2) = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(zoo::first_row_beyond_export_range(P, 1.0), 1);
  P(0, 0) = -1e300;
  EXPECT_EQ(zoo::first_row_beyond_export_range(P, 1.0), 0);
  EXPECT_EQ(message_of<zoo::InvalidInput>([&] { zoo::check_export_range(P, 1.0, "frame 3, bone 'tip'"); }),
            "frame 3, bone 'tip' reaches 1e+300 m, beyond the ±1e15 m that a file can hold as finite float32");
}

TEST(FrameLimits, ClipsBeyondTheBoundsAreInvalid) {
  zoo::AnimationClip clip;
  clip.first_frame = 0;
  clip.last_frame = 1000000000;
  EXPECT_NE(message_of<zoo::InvalidInput>([&] { clip.validate(); }).find("/last_frame"), std::string::npos);
  clip.first_frame = -1000000000;
  clip.last_frame = 10;
  EXPECT_NE(message_of<zoo::InvalidInput>([&] { clip.validate(); }).find("/first_frame"), std::string::npos);
}

TEST(ProjectJsonBounds, DeepNestingLongStringsAndHugeNumbersAreParseErrorsWithTheLine) {
  TempDir dir;
  const std::string p = dir.file("bad.zoo");
  auto error_of = [&](const std::string& text) {
    write_file(p, text);
    return message_of<zoo::ParseError>([&] { (void)zoo::load_project(p); });
  };
  // 150k levels: once a stack overflow in the recursive JSON copy; now refused in one pass before parsing.
  std::string deep = "{\n\"format\": \"zooworld-project\",\n\"x\": ";
  deep += std::string(150000, '[') + std::string(150000, ']') + "}";
  std::string m = error_of(deep);
  EXPECT_EQ(m.rfind(p + ":3: column 105: JSON nested more than 100 levels deep", 0), 0u) << m;
  m = error_of("{\"format\": \"zooworld-project\",\n \"mesh\": \"" + std::string(2 << 20, 'm') + "\"}");
  EXPECT_EQ(m.rfind(p + ":2: column 10: a string longer than", 0), 0u) << m.substr(0, 200);
  EXPECT_LT(m.size(), 300u);
  // A number beyond a double: once "internal error: [json.exception.out_of_range.406]".
  m = error_of("{\"format\": \"zooworld-project\",\n \"version\": 1,\n \"metres_per_unit\": 1e999}");
  EXPECT_EQ(m, p + ":3: column 21: the number '1e999' is beyond the range of a double (not a finite number)");
}

}  // namespace
