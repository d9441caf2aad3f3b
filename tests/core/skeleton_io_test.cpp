// Skeleton files: the original's text format (every quirk, every error) and Pinocchio's skeleton.out.
#include "zoo/skeleton_io.h"

#include <filesystem>

#include "support/test_support.h"
#include "zoo/error.h"

namespace {

using zoo::ParseError;
using zoo::Skeleton;
using zoo::Vec3;
using zoo::test::TempDir;
using zoo::test::write_file;

const std::string kData = ZOO_TEST_DATA_DIR;

// Parses `text` as the text format and returns the ParseError message ("" if it parsed).
std::string text_error(const std::string& text) {
  try {
    zoo::parse_skeleton_text(text, "sk.txt");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}

std::string pinocchio_error(const std::string& text) {
  try {
    zoo::parse_pinocchio_skeleton(text, "skeleton.out");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(SkeletonText, ReadsTheSmallFileWithEveryQuirk) {
  // Header line, names with spaces, lines out of index order, parents after their children, and a name with
  // a numeric token ("toe 2") whose line has two readings.
  const Skeleton s = zoo::read_skeleton(kData + "/skeleton_small.txt");
  ASSERT_EQ(s.joint_count(), 6);
  const char* names[] = {"starting point", "spine.001", "left knee", "left foot", "head", "toe 2"};
  for (int j = 0; j < 6; ++j) EXPECT_EQ(s.joint(j).name, names[j]) << j;
  EXPECT_EQ(s.root(), 0);
  EXPECT_EQ(s.joint(0).parent, -1);
  EXPECT_EQ(s.joint(1).parent, 0);
  EXPECT_EQ(s.joint(2).parent, 0);
  EXPECT_EQ(s.joint(3).parent, 2);  // "left foot" comes first in the file, its parent later
  EXPECT_EQ(s.joint(4).parent, 1);
  EXPECT_EQ(s.joint(5).parent, 3);
  EXPECT_EQ(s.joint(5).position, Vec3(0.2, -0.3, 0.0));
  EXPECT_EQ(s.joint(4).position, Vec3(0, 1, 1.25));
  EXPECT_EQ(s.joint(3).position, Vec3(0.2, -0.1, 0.0));
  EXPECT_EQ(s.bone_count(), 5);
  // Bones in joint order, skipping the root.
  EXPECT_EQ(s.bone(0).child_joint, 1);
  EXPECT_EQ(s.bone(4).child_joint, 5);
  EXPECT_EQ(zoo::detect_skeleton_format(zoo::test::read_file(kData + "/skeleton_small.txt")),
            zoo::SkeletonFormat::Text);
}

TEST(SkeletonText, HeaderIsOptionalAndBlankCommentCrlfBomTabsAreIgnored) {
  const Skeleton a = zoo::parse_skeleton_text("0 root 0 0 0\n1 tip 0 0 1 root\n", "a.txt");
  const Skeleton b = zoo::parse_skeleton_text(
      "\xEF\xBB\xBFNode_Name X Y Z Previous_Node_Name\r\n\r\n# a comment\r\n1\ttip  0 0 1\troot\r\n   0 root 0 0 0\r\n",
      "b.txt");
  ASSERT_EQ(a.joint_count(), 2);
  ASSERT_EQ(b.joint_count(), 2);
  for (int j = 0; j < 2; ++j) {
    EXPECT_EQ(a.joint(j).name, b.joint(j).name);
    EXPECT_EQ(a.joint(j).parent, b.joint(j).parent);
    EXPECT_EQ(a.joint(j).position, b.joint(j).position);
  }
  EXPECT_EQ(b.joint(1).name, "tip");
}

TEST(SkeletonText, IndicesWithGapsKeepTheirOrder) {
  const Skeleton s = zoo::parse_skeleton_text("7 c 0 0 2 b\n0 a 0 0 0\n5 b 0 0 1 a\n", "g.txt");
  ASSERT_EQ(s.joint_count(), 3);
  EXPECT_EQ(s.joint(0).name, "a");
  EXPECT_EQ(s.joint(1).name, "b");
  EXPECT_EQ(s.joint(2).name, "c");
  EXPECT_EQ(s.joint(2).parent, 1);
}

TEST(SkeletonText, SplitRuleResolvesNumericTokensInNames) {
  // Root with a numeric suffix: "bone 1" at (2, 3, 4), not "bone" at (1, 2, 3) with parent "4".
  {
    const Skeleton s = zoo::parse_skeleton_text("0 bone 1 2 3 4\n1 tip 0 0 1 bone 1\n", "r.txt");
    EXPECT_EQ(s.joint(0).name, "bone 1");
    EXPECT_EQ(s.joint(0).position, Vec3(2, 3, 4));
    EXPECT_EQ(s.joint(1).parent, 0);
  }
  // Several numeric tokens: the split whose parent resolves wins ("a 1 2" under "r").
  {
    const Skeleton s = zoo::parse_skeleton_text("0 r 0 0 0\n1 a 1 2 3 4 5 r\n", "m.txt");
    EXPECT_EQ(s.joint(1).name, "a 1 2");
    EXPECT_EQ(s.joint(1).position, Vec3(3, 4, 5));
    EXPECT_EQ(s.joint(1).parent, 0);
  }
  // Two ambiguous lines resolve each other: the root "r 5" and its child "c 0" whose parent is "r 5".
  {
    const Skeleton s = zoo::parse_skeleton_text("1 c 0 1 2 3 r 5\n0 r 5 0 0 0\n", "mutual.txt");
    EXPECT_EQ(s.joint(0).name, "r 5");
    EXPECT_EQ(s.joint(0).position, Vec3(0, 0, 0));
    EXPECT_EQ(s.joint(1).name, "c 0");
    EXPECT_EQ(s.joint(1).position, Vec3(1, 2, 3));
    EXPECT_EQ(s.joint(1).parent, 0);
  }
  // A resolving parent beats a root reading of the same line (rightmost would make it a second root).
  {
    const Skeleton s = zoo::parse_skeleton_text("0 r 4 5 6 0 0 0\n1 c 1 2 3 r 4 5 6\n", "p.txt");
    EXPECT_EQ(s.joint(0).name, "r 4 5 6");
    EXPECT_EQ(s.joint(1).name, "c");
    EXPECT_EQ(s.joint(1).position, Vec3(1, 2, 3));
    EXPECT_EQ(s.joint(1).parent, 0);
  }
  // Exponents and signs are numbers.
  {
    const Skeleton s = zoo::parse_skeleton_text("0 r +1e-3 -2.5E2 .5\n", "e.txt");
    EXPECT_EQ(s.joint(0).position, Vec3(1e-3, -250, 0.5));
  }
}

struct ErrorCase {
  const char* what;
  std::string text;
  std::vector<std::string> expected;  // substrings of the message
};

TEST(SkeletonText, EveryErrorNamesFileLineAndFault) {
  const std::vector<ErrorCase> cases = {
      {"unknown parent",
       "0 root 0 0 0\n1 spine 0 0 1 root\n2 thigh.L 1 0 0 spine.099\n",
       {"sk.txt:3:", "parent 'spine.099' of joint 'thigh.L' is not defined"}},
      {"duplicate name",
       "0 root 0 0 0\n1 leg 0 0 1 root\n2 leg 0 0 2 root\n",
       {"sk.txt:3:", "joint name 'leg' is used twice", "line 2"}},
      {"duplicate index",
       "0 root 0 0 0\n1 a 0 0 1 root\n1 b 0 0 2 root\n",
       {"sk.txt:3:", "joint index 1 is used twice", "line 2"}},
      {"cycle",
       "0 root 0 0 0\n1 a 0 0 1 c\n2 b 0 0 2 a\n3 c 0 0 3 b\n",
       {"sk.txt:2:", "parent cycle", "'a' -> 'c' -> 'b' -> 'a'"}},
      {"own parent", "0 root 0 0 0\n1 a 0 0 1 a\n", {"sk.txt:2:", "joint 'a' is its own parent"}},
      {"second root",
       "0 root 0 0 0\n1 a 0 0 1 root\n2 other root 5 5 5\n",
       {"sk.txt:3:", "joint 'other root' has no parent", "'root' (line 1)", "exactly one root"}},
      {"no root", "0 a 0 0 0 b\n1 b 0 0 1 a\n", {"sk.txt:1:", "no root joint", "'a' -> 'b' -> 'a'"}},
      {"nan", "0 root 0 0 0\n1 a 0 nan 1 root\n", {"sk.txt:2:", "non-finite y coordinate 'nan' of joint 'a'"}},
      {"inf", "0 root 0 0 0\n1 a 0 0 -inf root\n", {"sk.txt:2:", "non-finite z coordinate '-inf'"}},
      {"overflow", "0 root 1e999 0 0\n", {"sk.txt:1:", "non-finite x coordinate '1e999'"}},
      {"missing fields", "0 root 0 0 0\n1 a 0 1\n", {"sk.txt:2:", "missing fields", "'1 a 0 1'"}},
      {"non-numeric coordinate",
       "0 root 0 0 0\n1 a 0 one 1 root\n",
       {"sk.txt:2:", "non-numeric coordinates", "'1 a 0 one 1 root'"}},
      {"garbage", "0 root 0 0 0\nhello there, this is not a joint\n", {"sk.txt:2:", "garbage", "hello there"}},
      {"garbage first line", "this is not a header\n0 root 0 0 0\n", {"sk.txt:1:", "garbage"}},
      {"fractional index", "0 root 0 0 0\n1.5 a 0 0 1 root\n", {"sk.txt:2:", "'1.5' is not a whole number"}},
      {"negative index", "-1 root 0 0 0\n", {"sk.txt:1:", "out of range"}},
      {"empty file", "", {"sk.txt:", "no joints (empty skeleton file)"}},
      {"blank lines only", "\n   \n\t\n", {"sk.txt:", "no joints"}},
      {"header only", "node_name x y z previous_node_name\n", {"sk.txt:", "no joints"}},
  };
  for (const auto& c : cases) {
    const std::string msg = text_error(c.text);
    ASSERT_FALSE(msg.empty()) << c.what << ": no error";
    for (const auto& e : c.expected) EXPECT_NE(msg.find(e), std::string::npos) << c.what << ": '" << msg << "'";
  }
}

TEST(SkeletonText, ParseErrorCarriesFileAndLine) {
  try {
    zoo::parse_skeleton_text("0 root 0 0 0\n\n\n1 a 0 0 1 nobody\n", "bear.txt");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "bear.txt");
    EXPECT_EQ(e.line(), 4);  // blank lines count
    EXPECT_STREQ(e.what(), "bear.txt:4: parent 'nobody' of joint 'a' is not defined");
  }
}

TEST(SkeletonText, MissingFileIsIoError) {
  EXPECT_THROW(zoo::read_skeleton("/nonexistent/dir/skeleton.txt"), zoo::IoError);
  EXPECT_THROW(zoo::read_skeleton_text("/nonexistent/dir/skeleton.txt"), zoo::IoError);
  EXPECT_THROW(zoo::read_pinocchio_skeleton("/nonexistent/dir/skeleton.out"), zoo::IoError);
}

TEST(SkeletonText, WriteReadRoundTripIsExact) {
  TempDir dir;
  const Skeleton s = zoo::read_skeleton(kData + "/skeleton_small.txt");
  // Positions that need all 17 digits.
  zoo::Points P = s.positions();
  P(1, 0) = 0.1 + 0.2;
  P(2, 1) = -1.0 / 3.0;
  P(3, 2) = 6.02214076e23;
  P(4, 0) = 5e-324;
  const Skeleton t = s.with_positions(P);
  const std::string path = dir.file("out.txt");
  zoo::write_skeleton(path, t);
  const std::string text = zoo::test::read_file(path);
  EXPECT_EQ(text.rfind("node_name x y z previous_node_name\n", 0), 0u) << text;
  EXPECT_NE(text.find("\n0 starting point "), std::string::npos) << text;
  const Skeleton u = zoo::read_skeleton(path);
  ASSERT_EQ(u.joint_count(), t.joint_count());
  for (int j = 0; j < t.joint_count(); ++j) {
    EXPECT_EQ(u.joint(j).name, t.joint(j).name);
    EXPECT_EQ(u.joint(j).parent, t.joint(j).parent);
    EXPECT_EQ(u.joint(j).position, t.joint(j).position) << j;  // bit-exact
  }
  // No temporary file is left beside the target.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);
}

TEST(SkeletonText, WriteIsAtomicAndFailsCleanly) {
  TempDir dir;
  const Skeleton s = zoo::read_skeleton(kData + "/skeleton_small.txt");
  const std::string path = dir.file("sk.txt");
  write_file(path, "old content");
  zoo::write_skeleton(path, s);  // replaces an existing file
  EXPECT_EQ(zoo::read_skeleton(path).joint_count(), 6);
  EXPECT_THROW(zoo::write_skeleton(dir.file("no/such/dir/sk.txt"), s), zoo::IoError);
  // An unwritable name leaves the old file untouched.
  std::vector<zoo::Joint> js = s.joints();
  js[2].name = "two  spaces";
  EXPECT_THROW(zoo::write_skeleton(path, Skeleton(js)), zoo::InvalidInput);
  js[2].name = "tab\there";
  EXPECT_THROW(zoo::write_skeleton(path, Skeleton(js)), zoo::InvalidInput);
  js[2].name = " leading";
  EXPECT_THROW(zoo::write_skeleton(path, Skeleton(js)), zoo::InvalidInput);
  EXPECT_EQ(zoo::read_skeleton(path).joint(2).name, "left knee");
}

TEST(SkeletonText, WriterRefusesNamesThatWouldReadBackDifferently) {
  // Joint "x" at (1, 2, 3) under "4 5 6 r" is written as "2 x 1 2 3 4 5 6 r", which the split rule reads as
  // "x 1 2 3" at (4, 5, 6) under "r" (both parents exist; the longest name wins): the writer must refuse.
  std::vector<zoo::Joint> js(3);
  js[0] = {"r", Vec3(0, 0, 0), -1};
  js[1] = {"4 5 6 r", Vec3(0, 0, 1), 0};
  js[2] = {"x", Vec3(1, 2, 3), 1};
  const Skeleton s(js);
  TempDir dir;
  try {
    zoo::write_skeleton(dir.file("x.txt"), s);
    FAIL() << "ambiguous skeleton was written";
  } catch (const zoo::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("'x'"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.txt")));
}

TEST(SkeletonText, NamesWithNumericTokensRoundTrip) {
  std::vector<zoo::Joint> js(4);
  js[0] = {"starting point", Vec3(0, 0, 1), -1};
  js[1] = {"toe 2", Vec3(0.5, 0, 0), 0};
  js[2] = {"3 little pigs", Vec3(1, 0, 0), 1};
  js[3] = {"tail 1.5", Vec3(0, -1, 1), 0};
  const Skeleton s(js);
  const Skeleton t = zoo::parse_skeleton_text(zoo::format_skeleton_text(s), "rt.txt");
  for (int j = 0; j < 4; ++j) {
    EXPECT_EQ(t.joint(j).name, s.joint(j).name);
    EXPECT_EQ(t.joint(j).parent, s.joint(j).parent);
    EXPECT_EQ(t.joint(j).position, s.joint(j).position);
  }
}

// ---------------------------------------------------------------------------------------------------------

TEST(SkeletonPinocchio, ReadsSkeletonOut) {
  const std::string path = kData + "/skeleton_small.out";
  EXPECT_EQ(zoo::detect_skeleton_format(zoo::test::read_file(path)), zoo::SkeletonFormat::Pinocchio);
  for (const Skeleton& s : {zoo::read_skeleton(path), zoo::read_pinocchio_skeleton(path)}) {
    ASSERT_EQ(s.joint_count(), 5);
    EXPECT_EQ(s.joint(0).name, "joint0");
    EXPECT_EQ(s.joint(4).name, "joint4");
    EXPECT_EQ(s.root(), 0);
    EXPECT_EQ(s.joint(3).parent, 2);
    EXPECT_EQ(s.joint(4).parent, 1);
    EXPECT_EQ(s.joint(4).position, Vec3(0, 1, 1.25));
    EXPECT_EQ(s.bone_count(), 4);
  }
}

TEST(SkeletonPinocchio, OutOfOrderAndParentAfterChild) {
  const Skeleton s = zoo::parse_pinocchio_skeleton("2 0 0 2 1\n0 0 0 0 -1\n1 0 0 1 0\n", "o.out");
  EXPECT_EQ(s.joint(2).parent, 1);
  EXPECT_EQ(s.joint(2).name, "joint2");
}

TEST(SkeletonPinocchio, EveryErrorNamesFileLineAndFault) {
  const std::vector<ErrorCase> cases = {
      {"unknown parent", "0 0 0 0 -1\n1 0 0 1 7\n", {"skeleton.out:2:", "parent index 7 of joint 1 is not defined"}},
      {"duplicate index", "0 0 0 0 -1\n1 0 0 1 0\n1 0 0 2 0\n", {"skeleton.out:3:", "joint index 1 is used twice"}},
      {"second root", "0 0 0 0 -1\n1 0 0 1 -1\n", {"skeleton.out:2:", "exactly one root"}},
      {"no root / cycle", "0 0 0 0 1\n1 0 0 1 0\n", {"skeleton.out:1:", "no root joint", "parent cycle"}},
      {"cycle", "0 0 0 0 -1\n1 0 0 1 2\n2 0 0 2 1\n", {"skeleton.out:2:", "parent cycle"}},
      {"own parent", "0 0 0 0 -1\n1 0 0 1 1\n", {"skeleton.out:2:", "its own parent"}},
      {"non-finite", "0 0 0 0 -1\n1 0 nan 1 0\n", {"skeleton.out:2:", "non-finite y coordinate"}},
      {"missing fields", "0 0 0 0 -1\n1 0 0 1\n", {"skeleton.out:2:", "missing fields", "5 fields"}},
      {"too many fields", "0 0 0 0 -1 3\n", {"skeleton.out:1:", "too many fields"}},
      {"bad parent", "0 0 0 0 -1\n1 0 0 1 -2\n", {"skeleton.out:2:", "parent index '-2'"}},
      {"garbage", "0 0 0 0 -1\nfoo bar\n", {"skeleton.out:2:", "garbage"}},
      {"non-number", "0 0 0 0 -1\n1 0 x 1 0\n", {"skeleton.out:2:", "coordinate 'x' of joint 1 is not a number"}},
      {"empty", "", {"skeleton.out:", "no joints"}},
  };
  for (const auto& c : cases) {
    const std::string msg = pinocchio_error(c.text);
    ASSERT_FALSE(msg.empty()) << c.what << ": no error";
    for (const auto& e : c.expected) EXPECT_NE(msg.find(e), std::string::npos) << c.what << ": '" << msg << "'";
  }
}

TEST(SkeletonPinocchio, WriteReadRoundTrip) {
  TempDir dir;
  const Skeleton s = zoo::read_skeleton(kData + "/skeleton_small.txt");
  zoo::write_pinocchio_skeleton(dir.file("skeleton.out"), s);
  const Skeleton t = zoo::read_skeleton(dir.file("skeleton.out"));
  ASSERT_EQ(t.joint_count(), s.joint_count());
  for (int j = 0; j < s.joint_count(); ++j) {
    EXPECT_EQ(t.joint(j).parent, s.joint(j).parent);
    EXPECT_EQ(t.joint(j).position, s.joint(j).position);
  }
}

TEST(SkeletonFormatDetection, TextUnlessEveryLineIsFiveNumbers) {
  EXPECT_EQ(zoo::detect_skeleton_format("0 0 0 0 -1\n1 0 0 1 0\n"), zoo::SkeletonFormat::Pinocchio);
  EXPECT_EQ(zoo::detect_skeleton_format("0 0 0 0 -1\n1 a 0 1 0 root\n"), zoo::SkeletonFormat::Text);
  EXPECT_EQ(zoo::detect_skeleton_format("node_name x y z previous_node_name\n0 r 0 0 0\n"), zoo::SkeletonFormat::Text);
  EXPECT_EQ(zoo::detect_skeleton_format("0 0.5 0 0 -1\n1 0 0 1 0.5\n"), zoo::SkeletonFormat::Text);
  EXPECT_EQ(zoo::detect_skeleton_format(""), zoo::SkeletonFormat::Text);
}

}  // namespace
