// Gait generation and baking. Targets (issue 13): generating a 2-cycle walk for a 30-joint skeleton <= 50 ms;
// baking and exporting it (.glb in memory) at 24 fps for the 14k zoo bear <= 0.5 s. The peer in the same run:
// baking + exporting the hand-keyed 24-frame example clip examples/zoo/bear_walk.zoo on the same rig.
//   zoo_bench --benchmark_filter=Gait
#include <benchmark/benchmark.h>

#include "support/test_skeletons.h"
#include "zoo/animation.h"
#include "zoo/gait.h"
#include "zoo/gltf_export.h"
#include "zoo/mesh_io.h"
#include "zoo/project.h"
#include "zoo/rig.h"
#include "zoo/skeleton_io.h"

namespace {

/// The test quadruped (26 joints) with a snout tip, two ears and a fourth tail joint: 30 joints.
zoo::Skeleton skeleton30() {
  std::vector<zoo::Joint> j = zoo::test::quadruped().joints();
  auto find = [&](const char* n) {
    return static_cast<int>(std::find_if(j.begin(), j.end(), [&](const zoo::Joint& x) { return x.name == n; }) -
                            j.begin());
  };
  const int snout = find("snout"), head = find("head"), tail = find("tail.3");
  j.push_back({"snout.tip", j[static_cast<size_t>(snout)].position + zoo::Vec3(0.15, 0, -0.05), snout});
  j.push_back({"ear.L", j[static_cast<size_t>(head)].position + zoo::Vec3(-0.05, 0.12, 0.1), head});
  j.push_back({"ear.R", j[static_cast<size_t>(head)].position + zoo::Vec3(-0.05, -0.12, 0.1), head});
  j.push_back({"tail.4", j[static_cast<size_t>(tail)].position + zoo::Vec3(-0.3, 0, -0.15), tail});
  return zoo::Skeleton(j);
}

void BM_GaitGenerateWalk30(benchmark::State& state) {
  const zoo::Skeleton s = skeleton30();
  zoo::GaitOptions o;
  o.cycles = 2;
  std::size_t keys = 0;
  for (auto _ : state) {
    const zoo::BodyPlan plan = zoo::identify_body_plan(s, zoo::Vec3::UnitZ());
    const zoo::AnimationClip clip = zoo::generate_gait(s, plan, o);
    keys = 0;
    for (const auto& t : clip.tracks) keys += t.keys.size();
    benchmark::DoNotOptimize(clip.tracks.data());
  }
  state.counters["joints"] = s.joint_count();
  state.counters["keys"] = static_cast<double>(keys);
}
BENCHMARK(BM_GaitGenerateWalk30)->Unit(benchmark::kMillisecond);

zoo::Rig& bear_rig() {
  static zoo::Rig rig = zoo::Rig::build(zoo::read_mesh(std::string(ZOO_ZOO_MESH_DIR) + "/bear.off"),
                                        zoo::read_skeleton(std::string(ZOO_SOURCE_DIR) + "/examples/zoo/bear.txt"));
  return rig;
}

void bake_and_export(benchmark::State& state, const zoo::AnimationClip& clip, const zoo::BakeOptions& options = {}) {
  zoo::Rig& rig = bear_rig();
  std::size_t bytes = 0;
  int frames = 0, passes = 0;
  long long solves = 0;
  for (auto _ : state) {
    const zoo::BakedClip baked = zoo::bake(rig, clip, options);
    const zoo::ExportScene scene = zoo::make_export_scene(rig, baked.frames, clip.fps, baked.first_frame,
                                                          zoo::UpAxis::Y, 1.0, "bear", /*baked_vertices=*/false);
    bytes = zoo::glb_bytes(scene).size();
    frames = baked.frame_count();
    passes = baked.loop_passes;
    solves = baked.solves;
  }
  state.counters["settle_passes"] = passes;
  state.counters["solves"] = static_cast<double>(solves);
  state.counters["vertices"] = rig.surface().vertex_count();
  state.counters["frames"] = frames;
  state.counters["glb_MB"] = static_cast<double>(bytes) / 1e6;
}

zoo::AnimationClip bear_walk() {
  zoo::GaitOptions o;
  o.cycles = 2;
  o.fps = 24;
  const zoo::Skeleton& s = bear_rig().skeleton();
  return zoo::generate_gait(s, zoo::identify_body_plan(s, zoo::Vec3::UnitY()), o);
}

// The generated 2-cycle walk at 24 fps (a looping clip: baking includes the settle passes, accelerated).
void BM_GaitBakeExportBearWalk(benchmark::State& state) { bake_and_export(state, bear_walk()); }
BENCHMARK(BM_GaitBakeExportBearWalk)->Unit(benchmark::kMillisecond);

// Peer: the same walk settled by plain repetition of the passes (BakeOptions::loop_history 0, what bake() did
// before the acceleration).
void BM_GaitPeerBakeExportBearWalkPlainSettle(benchmark::State& state) {
  zoo::BakeOptions o;
  o.loop_history = 0;
  bake_and_export(state, bear_walk(), o);
}
BENCHMARK(BM_GaitPeerBakeExportBearWalkPlainSettle)->Unit(benchmark::kMillisecond);

// Peer: the hand-keyed example walk (24 frames, 6 tracks, not looping) on the same rig.
void BM_GaitPeerBakeExportHandKeyed(benchmark::State& state) {
  const zoo::Project p = zoo::load_project(std::string(ZOO_SOURCE_DIR) + "/examples/zoo/bear_walk.zoo");
  bake_and_export(state, *p.animation);
}
BENCHMARK(BM_GaitPeerBakeExportHandKeyed)->Unit(benchmark::kMillisecond);

}  // namespace
