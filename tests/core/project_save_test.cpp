// A project and its weights sidecar land together (issue 15): killed at any step of a save, a reader finds the
// previous pair or the new one, never a mix; a save that fails at any step changes nothing; the next save
// removes what a killed one left; projects saved with the older sidecar name ("NAME.zoo.weights") still open.
// Faults are injected through atomic_file's step hook (tests/support/kill_at_step.h), not by timing.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "support/kill_at_step.h"
#include "support/test_support.h"
#include "support/tube_rig.h"
#include "zoo/atomic_file.h"
#include "zoo/error.h"
#include "zoo/mesh_io.h"
#include "zoo/project.h"
#include "zoo/rig.h"

namespace zoo {
namespace {

namespace fs = std::filesystem;
using test::names_in;
using test::read_file;
using test::TempDir;

/// Every file of a folder with its bytes (temporaries included).
std::map<std::string, std::string> folder_files(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::directory_iterator(dir))
    m[e.path().filename().string()] = e.is_regular_file() ? read_file(e.path().string()) : std::string("(folder)");
  return m;
}

/// A project folder (the project alone in it: the mesh lives in another folder) and two projects with imported
/// weights that differ: weights are only in the sidecar, so a project paired with the other's sidecar would
/// be refused (or, worse, use the wrong weights).
struct Fixture {
  TempDir dir;
  fs::path project_dir;
  std::string mesh_path, path;
  Project a, b;
  Fixture() {
    fs::create_directories(dir.path() / "mesh");
    project_dir = dir.path() / "project";
    fs::create_directories(project_dir);
    mesh_path = (dir.path() / "mesh" / "tube.off").string();
    path = (project_dir / "tube.zoo").string();
    write_mesh(mesh_path, test::kinked_tube_mesh());
    const Rig rig = Rig::build(read_mesh(mesh_path), test::kinked_tube_skeleton());
    a = project_from_rig(rig, mesh_path);
    b = a;
    SkinWeights wa = rig.weights(), wb = rig.weights();
    wb.bone.setZero();  // everything on the first bone: clearly other weights
    wb.weight.setZero();
    wb.weight.col(0).setOnes();
    set_project_weights(a, wa, WeightsSource::Imported, rig.surface());
    set_project_weights(b, wb, WeightsSource::Imported, rig.surface());
    b.animation = test::tube_clip();  // and another JSON
  }
};

/// Which of the two projects a reader finds at `path` ("a", "b"), or why it finds neither.
std::string which(const Fixture& f) {
  ProjectLoadReport rep;
  Project q;
  try {
    q = load_project(f.path, {}, &rep);
  } catch (const Error& e) {
    return std::string("error: ") + e.what();
  }
  if (!rep.warnings.empty()) return "warning: " + rep.warnings.front();
  if (!q.weights) return "no weights";
  const bool json_a = !q.animation.has_value(), json_b = q.animation.has_value();
  const bool weights_a = q.weights->weights.weight == f.a.weights->weights.weight;
  const bool weights_b = q.weights->weights.weight == f.b.weights->weights.weight;
  if (json_a && weights_a) return "a";
  if (json_b && weights_b) return "b";
  return "a mix: the JSON of " + std::string(json_a ? "a" : "b") + " with other weights";
}

TEST(ProjectSave, JsonAndWeightsLandTogetherWhereverTheWriterIsKilled) {
  Fixture f;
  save_project(f.path, f.a);
  const auto saved_a = folder_files(f.project_dir);
  ASSERT_EQ(saved_a.size(), 2u);  // tube.zoo and its sidecar
  int killed = 0;
  for (int n = 0; n < 100; ++n) {
    const bool died = test::run_killed_at(n, [&] { save_project(f.path, f.b); });
    const std::string found = which(f);
    if (!died) {
      EXPECT_EQ(found, "b") << "after the complete save";
      break;
    }
    ++killed;
    EXPECT_TRUE(found == "a" || found == "b") << "killed before step " << n << ": " << found;
    // The next save of the project removes what the killed one left (temporaries, an unreferenced sidecar).
    save_project(f.path, f.a);
    EXPECT_EQ(folder_files(f.project_dir), saved_a) << "left over after a kill before step " << n;
  }
  // Temporary, write and rename of the sidecar, the same for the JSON, removal of the old sidecar.
  EXPECT_GE(killed, 7);
}

TEST(ProjectSave, AFailedSaveChangesNothing) {
  Fixture f;
  save_project(f.path, f.a);
  const auto saved_a = folder_files(f.project_dir);
  int failed = 0;
  for (int n = 0; n < 100; ++n) {
    if (!test::run_failing_at(n, [&] { save_project(f.path, f.b); })) break;
    ++failed;
    EXPECT_EQ(folder_files(f.project_dir), saved_a) << "the save failed at step " << n;
    EXPECT_EQ(which(f), "a");
  }
  EXPECT_GE(failed, 6);  // create, write and rename of the sidecar and of the JSON
  EXPECT_EQ(which(f), "b");
  // A project path that is a folder, a missing folder, an invalid project: refused before any file changes.
  save_project(f.path, f.a);
  const std::string as_folder = (f.project_dir / "folder.zoo").string();
  fs::create_directory(as_folder);
  const auto before = folder_files(f.project_dir);
  EXPECT_THROW(save_project(as_folder, f.b), IoError);
  EXPECT_THROW(save_project((f.project_dir / "nope" / "x.zoo").string(), f.b), IoError);
  Project bad = f.b;
  bad.handles.push_back({"no such joint", -1, std::nullopt});
  EXPECT_THROW(save_project(f.path, bad), InvalidInput);
  EXPECT_EQ(folder_files(f.project_dir), before);
}

TEST(ProjectSave, TheSidecarIsNamedByItsContentAndUnchangedWeightsAreNotRewritten) {
  Fixture f;
  const std::string sp = save_project(f.path, f.a);
  const auto j = nlohmann::json::parse(read_file(f.path));
  const std::string checksum = j["weights"]["cache_checksum"].get<std::string>();
  EXPECT_EQ(sp, f.path + "." + checksum + ".weights");
  EXPECT_EQ(j["weights"]["cache"], "tube.zoo." + checksum + ".weights");
  EXPECT_EQ(weights_sidecar_files(f.path), std::vector<std::string>{sp});
  // Another pose, same weights: only the JSON is written.
  Project moved = f.a;
  moved.animation = test::tube_clip();
  std::vector<std::string> written;
  set_file_step_hook([&](FileStep s, const std::string& p) {
    if (s == FileStep::CreateTemporary) written.push_back(p);
  });
  EXPECT_EQ(save_project(f.path, moved), sp);
  set_file_step_hook({});
  EXPECT_EQ(written, std::vector<std::string>{f.path});
  // A project without weights: its sidecar goes once the JSON no longer names it.
  Project none = f.a;
  none.weights.reset();
  none.weights_source = WeightsSource::BoneHeat;
  EXPECT_EQ(save_project(f.path, none), "");
  EXPECT_EQ(names_in(f.project_dir), std::set<std::string>{"tube.zoo"});
  EXPECT_TRUE(nlohmann::json::parse(read_file(f.path))["weights"]["cache"].is_null());
}

TEST(ProjectSave, OldSidecarNameStillOpensAndTheNextSaveRemovesItWithKilledSavesTemporaries) {
  Fixture f;
  const std::string sp = save_project(f.path, f.a);
  // As an older ZooWorld saved it: "tube.zoo.weights", named by the JSON.
  const std::string legacy = weights_sidecar_path(f.path);
  EXPECT_EQ(legacy, f.path + ".weights");
  fs::rename(sp, legacy);
  auto j = nlohmann::ordered_json::parse(read_file(f.path));
  j["weights"]["cache"] = "tube.zoo.weights";
  test::write_file(f.path, j.dump(2));
  EXPECT_EQ(which(f), "a");
  EXPECT_EQ(weights_sidecar_files(f.path), std::vector<std::string>{legacy});
  // What killed saves (of a process that no longer runs) left: temporaries of the JSON, of both sidecar names,
  // and a sidecar no JSON refers to. A temporary of a save still running (this process) stays.
  const std::string dead = std::to_string(test::dead_pid()), alive = std::to_string(::getpid());
  const fs::path d = f.project_dir;
  const std::vector<std::string> leftovers{".tube.zoo.tmp-" + dead + "-1-1", ".tube.zoo.weights.tmp-" + dead + "-1-2",
                                           ".tube.zoo.0123456789abcdef.weights.tmp-" + dead + "-1-3",
                                           "tube.zoo.0123456789abcdef.weights", ".tube.zoo.tmp-" + alive + "-1-4"};
  for (const std::string& leftover : leftovers) test::write_file((d / leftover).string(), "left over");
  // Files of other projects in the folder are not touched.
  for (const char* other : {"tube.zoo2", "tube.zoo2.0123456789abcdef.weights", "other.zoo.weights"})
    test::write_file((d / other).string(), "another project's");
  const std::string sp2 = save_project(f.path, f.b);
  EXPECT_EQ(names_in(d),
            (std::set<std::string>{"tube.zoo", fs::path(sp2).filename().string(), ".tube.zoo.tmp-" + alive + "-1-4",
                                   "tube.zoo2", "tube.zoo2.0123456789abcdef.weights", "other.zoo.weights"}));
  EXPECT_EQ(which(f), "b");
}

}  // namespace
}  // namespace zoo
