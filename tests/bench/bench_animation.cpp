// Baking + export speed. Target (issue 5): baking + writing 120 frames of a ~50k-vertex rig to .glb in <= 1 s.
// The rig: the zoo bear subdivided once (~55k vertices, bench_meshes.h) with the 28-bone bench skeleton
// (bench_rigs.h), built once per process; the clip: a 120-frame walk-like cycle on the four feet and the head.
//   zoo_bench --benchmark_filter=Bake
#include <benchmark/benchmark.h>

#include <cmath>

#include "bench_meshes.h"
#include "bench_rigs.h"
#include <filesystem>
#include <unistd.h>

#include "zoo/animation.h"
#include "zoo/export_project.h"
#include "zoo/gltf_export.h"

namespace {

zoo::Rig& bench_rig() {
  static zoo::Rig rig = zoo::Rig::build(zoo::bench::bear_50k(), zoo::bench::bear_skeleton());
  return rig;
}

zoo::AnimationClip bench_clip(const zoo::Skeleton& sk) {
  zoo::AnimationClip c;
  c.fps = 24;
  c.first_frame = 0;
  c.last_frame = 119;
  int phase = 0;
  for (const char* name : {"foot.L", "hand.R", "foot.R", "hand.L", "head"}) {
    zoo::AnimationTrack t;
    t.joint = name;
    const zoo::Vec3 p = sk.joint(sk.find(name)).position;
    for (int f = 0; f <= 120; f += 6) {
      const double a = 2 * M_PI * (f / 24.0) + (phase % 2) * M_PI;
      t.keys.push_back(
          {static_cast<double>(f), p + zoo::Vec3(0, 0.04 * std::max(0.0, std::sin(a)), 0.06 * std::cos(a))});
    }
    c.tracks.push_back(t);
    ++phase;
  }
  return c;
}

// Bake only (Arg 0) or bake + build the .glb in memory (Arg 1).
void BM_BakeAndGlb(benchmark::State& state) {
  zoo::Rig& rig = bench_rig();
  const zoo::AnimationClip clip = bench_clip(rig.skeleton());
  std::size_t bytes = 0;
  for (auto _ : state) {
    const zoo::BakedClip baked = zoo::bake(rig, clip);
    if (state.range(0)) {
      const zoo::ExportScene scene =
          zoo::make_export_scene(rig, baked.frames, clip.fps, baked.first_frame, zoo::UpAxis::Y, 1.0, "bear",
                                 /*baked_vertices=*/false);
      bytes = zoo::glb_bytes(scene).size();
    }
    benchmark::DoNotOptimize(baked.frames.data());
  }
  state.counters["vertices"] = static_cast<double>(rig.surface().vertex_count());
  state.counters["bones"] = rig.skeleton().bone_count();
  state.counters["frames"] = clip.frame_count();
  state.counters["MB"] = static_cast<double>(bytes) / 1e6;
}
BENCHMARK(BM_BakeAndGlb)->Arg(0)->Arg(1)->ArgName("glb")->Unit(benchmark::kMillisecond)->Iterations(3);

// The whole export as File > Export and `zooworld-cli export` run it after the rig exists
// (zoo::export_animation): bake 120 frames (bones only), build the scene, write the file atomically to the temp
// folder. Arg 0: .glb, 1: .fbx. Counters: the stages of the last iteration, in ms. The issue 5 / 6 target is
// <= 1 s for the whole iteration (CPU time is the fairer number on a shared machine).
//   zoo_bench --benchmark_filter=ExportAnimation --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
void BM_ExportAnimation(benchmark::State& state) {
  zoo::Rig& rig = bench_rig();
  const zoo::AnimationClip clip = bench_clip(rig.skeleton());
  zoo::ExportOptions o;
  o.format = state.range(0) == 0 ? zoo::ExportFormat::Glb : zoo::ExportFormat::Fbx;
  o.path = (std::filesystem::temp_directory_path() /
            ("zoo_bench_export_" + std::to_string(::getpid()) + "." + zoo::export_format_extension(o.format)))
               .string();
  o.name = "bear";
  zoo::ExportReport rep;
  for (auto _ : state) rep = zoo::export_animation(rig, clip, zoo::UpAxis::Y, 1.0, o);
  state.counters["vertices"] = rep.vertex_count;
  state.counters["frames"] = rep.frame_count;
  state.counters["bake_ms"] = rep.bake_ms;
  state.counters["scene_ms"] = rep.scene_ms;
  state.counters["write_ms"] = rep.write_ms;
  state.counters["MB"] = static_cast<double>(std::filesystem::file_size(o.path)) / 1e6;
  std::filesystem::remove(o.path);
}
BENCHMARK(BM_ExportAnimation)->Arg(0)->Arg(1)->ArgName("fbx")->Unit(benchmark::kMillisecond);

}  // namespace
