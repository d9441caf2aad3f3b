// zooworld-cli pseudo, end to end.
#include <algorithm>
#include <filesystem>

#include "support/test_support.h"
#include "zoo/mesh_io.h"
#include "zoo/pseudo_mesh.h"
#include "zoo/skeleton_io.h"

namespace {

using zoo::test::run_cli;
using zoo::test::TempDir;

const std::string kData = ZOO_TEST_DATA_DIR;

std::string q(const std::string& s) { return "'" + s + "'"; }

TEST(CliPseudo, WritesMeshAndMatchFileBesideItAndPrintsCounts) {
  TempDir dir;
  const std::string out = dir.file("small_pseudo.off");
  const auto r = run_cli("pseudo " + q(kData + "/skeleton_small.txt") + " -o " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const zoo::Mesh m = zoo::read_mesh(out);
  const zoo::Skeleton s = zoo::read_skeleton(kData + "/skeleton_small.txt");
  EXPECT_NE(r.out.find("vertices  " + std::to_string(m.vertex_count()) + "\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("faces     " + std::to_string(m.face_count()) + "\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("6 joints, 5 bones"), std::string::npos) << r.out;
  // Same mesh as the library builds.
  const zoo::PseudoMesh pm = zoo::build_pseudo_mesh(s);
  EXPECT_EQ(m.V, pm.mesh.V);
  EXPECT_EQ(m.F, pm.mesh.F);
  // Match file beside it, with the original's layout; every joint sits on its vertex.
  const std::string match = dir.file("small_pseudo.match");
  ASSERT_TRUE(std::filesystem::exists(match));
  EXPECT_EQ(zoo::test::read_file(match).rfind("6\n0 0\n1 1\n", 0), 0u);
  const zoo::PseudoMesh back = zoo::read_pseudo_mesh(out, match, s);
  for (int j = 0; j < s.joint_count(); ++j)
    EXPECT_EQ(zoo::Vec3(back.mesh.V.row(back.joint_vertex[j])), s.joint(j).position);
}

TEST(CliPseudo, DeltaBoneDeltaMatchAndJsonOptions) {
  TempDir dir;
  const std::string out = dir.file("p.ply"), match = dir.file("joints.txt");
  const auto r = run_cli("pseudo " + q(kData + "/skeleton_small.txt") + " --delta 0.05 --bone-delta " +
                         q("left foot=0.08") + " --match " + q(match) + " -o " + q(out) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"delta\":0.05"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"bones\":5"), std::string::npos) << r.out;
  ASSERT_TRUE(std::filesystem::exists(match));
  EXPECT_FALSE(std::filesystem::exists(dir.file("p.match")));
  const zoo::Skeleton s = zoo::read_skeleton(kData + "/skeleton_small.txt");
  const zoo::PseudoMesh pm = zoo::read_pseudo_mesh(out, match, s);
  // Ring vertices of the bone ending at "left foot" lie 0.08 from its joints, all others 0.05.
  const int foot_bone = s.bone_of_joint(s.find("left foot"));
  for (int b = 0; b < s.bone_count(); ++b)
    for (int v : pm.bone_vertices[b]) {
      if (v < s.joint_count()) continue;
      const zoo::Vec3 x = pm.mesh.V.row(v);
      const double d = std::min((x - s.joint(s.bone(b).parent_joint).position).norm(),
                                (x - s.joint(s.bone(b).child_joint).position).norm());
      EXPECT_NEAR(d, b == foot_bone ? 0.08 : 0.05, 1e-12) << "bone " << b;
    }
}

TEST(CliPseudo, ReadsPinocchioSkeletonOut) {
  TempDir dir;
  const auto r = run_cli("pseudo " + q(kData + "/skeleton_small.out") + " -o " + q(dir.file("p.off")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("5 joints, 4 bones"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir.file("p.match")));
}

TEST(CliPseudo, ErrorsGoToStderrWithNonZeroExit) {
  TempDir dir;
  const std::string bad = dir.file("bad.txt");
  zoo::test::write_file(bad, "0 root 0 0 0\n1 leg 0 0 1 hip\n");
  auto r = run_cli("pseudo " + q(bad) + " -o " + q(dir.file("p.off")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.txt:2: parent 'hip' of joint 'leg' is not defined"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("p.off")));

  r = run_cli("pseudo " + q(kData + "/skeleton_small.txt"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("missing -o"), std::string::npos) << r.err;

  r = run_cli("pseudo " + q(kData + "/skeleton_small.txt") + " --delta -1 -o " + q(dir.file("p.off")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--delta"), std::string::npos) << r.err;

  r = run_cli("pseudo " + q(kData + "/skeleton_small.txt") + " --bone-delta nosuch=0.1 -o " + q(dir.file("p.off")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no joint 'nosuch'"), std::string::npos) << r.err;

  r = run_cli("pseudo " + q(kData + "/skeleton_small.txt") + " --bogus 1 -o " + q(dir.file("p.off")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("unknown option --bogus"), std::string::npos) << r.err;

  r = run_cli("pseudo /nonexistent/skeleton.txt -o " + q(dir.file("p.off")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent/skeleton.txt"), std::string::npos) << r.err;

  r = run_cli("pseudo " + q(kData + "/skeleton_small.txt") + " -o " + q(dir.file("no/such/dir/p.off")));
  EXPECT_EQ(r.exit_code, 1);
}

TEST(CliPseudo, HelpDescribesTheMatchFile) {
  const auto r = run_cli("pseudo --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--match"), std::string::npos);
  EXPECT_NE(r.out.find(".match"), std::string::npos);
  EXPECT_NE(r.out.find("--delta"), std::string::npos);
}

}  // namespace
