// Files that belong together land together (issue 15): a writer killed at any step of a .gltf + .bin export
// leaves the old pair or the new pair, never a mix, and the next save removes what the killed one left. The
// kill is simulated deterministically: a forked child runs the save with atomic_file's step hook, which exits
// the process (no cleanup, no destructors: like kill -9) just before its n-th file-system step; n runs over
// every step until the save completes (tests/support/kill_at_step.h).
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "support/export_test_scenes.h"
#include "support/kill_at_step.h"
#include "support/test_support.h"
#include "zoo/atomic_file.h"
#include "zoo/error.h"
#include "zoo/gltf_export.h"
#include "zoo/mesh_sequence_export.h"

namespace {

namespace fs = std::filesystem;
using zoo::test::names_in;
using zoo::test::read_file;
using zoo::test::run_killed_at;
using zoo::test::TempDir;
using zoo::test::TubeSceneOptions;

struct GltfState {
  std::string json, bin;
};

/// The .gltf and the .bin it refers to, as a reader would find them (ADD_FAILURE if the .bin is missing).
GltfState read_pair(const fs::path& dir, const std::string& gltf) {
  GltfState s;
  s.json = read_file((dir / gltf).string());
  const auto j = nlohmann::json::parse(s.json);
  const std::string uri = j.at("buffers").at(0).at("uri").get<std::string>();
  EXPECT_TRUE(fs::exists(dir / uri)) << gltf << " refers to " << uri << ", which is not there";
  s.bin = read_file((dir / uri).string());
  EXPECT_EQ(s.bin.size(), j.at("buffers").at(0).at("byteLength").get<size_t>());
  return s;
}

TEST(AtomicPair, GltfAndBinLandTogetherWhereverTheWriterIsKilled) {
  TempDir dir;
  const std::string gltf = dir.file("walk.gltf");
  TubeSceneOptions a_opt, b_opt;
  a_opt.frames = 4;
  b_opt.frames = 7;
  const zoo::ExportScene a = zoo::test::make_tube_scene(a_opt), b = zoo::test::make_tube_scene(b_opt);
  zoo::write_gltf(gltf, b);
  const GltfState new_pair = read_pair(dir.path(), "walk.gltf");
  zoo::write_gltf(gltf, a);
  const GltfState old_pair = read_pair(dir.path(), "walk.gltf");
  ASSERT_NE(old_pair.bin, new_pair.bin);
  ASSERT_EQ(names_in(dir.path()).size(), 2u) << "the first save removed the .bin of the one before";

  int killed = 0;
  for (int n = 0; n < 100; ++n) {
    const bool died = run_killed_at(n, [&] { zoo::write_gltf(gltf, b); });
    // What a reader finds now: entirely the old pair, or entirely the new one.
    const GltfState now = read_pair(dir.path(), "walk.gltf");
    const bool is_old = now.json == old_pair.json && now.bin == old_pair.bin;
    const bool is_new = now.json == new_pair.json && now.bin == new_pair.bin;
    EXPECT_TRUE(is_old || is_new) << "killed before step " << n << ": a mixed pair";
    if (!died) {
      EXPECT_TRUE(is_new);
      break;
    }
    ++killed;
    // The next save of that file removes what the killed one left (temporaries, an unreferenced .bin).
    zoo::write_gltf(gltf, a);
    EXPECT_EQ(read_pair(dir.path(), "walk.gltf").json, old_pair.json);
    EXPECT_EQ(names_in(dir.path()).size(), 2u) << "left over after a kill before step " << n;
  }
  // Temporary, write and rename of the .bin, the same for the .gltf, removal of the old .bin.
  EXPECT_GE(killed, 7);
}

TEST(AtomicPair, FailedMainFileRemovesTheNewSidecarAndChangesNothing) {
  TempDir dir;
  const std::string gltf = dir.file("walk.gltf");
  zoo::write_gltf(gltf, zoo::test::make_tube_scene({}));
  const GltfState before = read_pair(dir.path(), "walk.gltf");
  const auto names = names_in(dir.path());
  TubeSceneOptions other;
  other.frames = 9;
  int steps = 0;  // the .gltf's rename fails (here: a throwing hook, as a full disk would)
  zoo::set_file_step_hook([&](zoo::FileStep s, const std::string& p) {
    ++steps;
    if (s == zoo::FileStep::Rename && p == gltf) throw zoo::IoError(p + ": simulated failure");
  });
  EXPECT_THROW(zoo::write_gltf(gltf, zoo::test::make_tube_scene(other)), zoo::IoError);
  zoo::set_file_step_hook({});
  EXPECT_GT(steps, 2);
  EXPECT_EQ(read_pair(dir.path(), "walk.gltf").json, before.json);
  EXPECT_EQ(names_in(dir.path()), names);
}

TEST(AtomicFile, TemporariesOfKilledSavesAreRemovedByTheNextSave) {
  TempDir dir;
  const std::string f = dir.file("a.txt");
  // Killed once the temporary is complete, before its rename.
  int kill_at = 2;  // step 0: create the temporary, step 1: write it, step 2: rename it
  ASSERT_TRUE(run_killed_at(kill_at, [&] { zoo::write_file_atomically(f, "new"); }));
  EXPECT_EQ(names_in(dir.path()).size(), 1u) << "the killed save left its temporary";
  EXPECT_FALSE(fs::exists(f));
  // A temporary of a process that still runs (this one) is left alone; the dead one's goes.
  const std::string mine = dir.file(".a.txt.tmp-" + std::to_string(getpid()) + "-1-1");
  zoo::test::write_file(mine, "in progress");
  zoo::write_file_atomically(f, "second");
  EXPECT_EQ(read_file(f), "second");
  EXPECT_EQ(names_in(dir.path()), (std::set<std::string>{"a.txt", ".a.txt.tmp-" + std::to_string(getpid()) + "-1-1"}));
}

TEST(ExportBounds, HugeFiniteValuesAreRefusedNamingBoneAndFrame) {
  TempDir dir;
  const zoo::ExportScene good = zoo::test::make_tube_scene({});
  zoo::ExportScene far_key = good;
  far_key.frames[2][1].translation().x() = 1e300;  // finite in double, ±Inf in float32
  for (const std::string ext : {".glb", ".gltf"}) {
    try {
      zoo::write_gltf(dir.file("out" + ext), far_key);
      ADD_FAILURE() << ext << " accepted a translation of 1e300";
    } catch (const zoo::InvalidInput& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("frame " + std::to_string(good.first_frame + 2) + ", bone '" + good.bones[1].name + "'"),
                std::string::npos)
          << m;
    }
  }
  zoo::ExportScene far_mesh = good;
  far_mesh.V(0, 1) = -1e200;
  EXPECT_THROW(zoo::write_gltf(dir.file("mesh.glb"), far_mesh), zoo::InvalidInput);
  EXPECT_TRUE(names_in(dir.path()).empty()) << "nothing written";
}

}  // namespace
