// Import of a rigged asset (zoo/rig_import.h). Target (issue 14): importing the 55k bear's walk .glb <= 1 s.
//   zoo_bench --benchmark_filter=RigImport
// The file: the ~55k-vertex bear (bench_meshes.h) with the 28-bone bench skeleton and its bone-heat weights, a
// 24-frame walk (feet, hands and head keyed) baked and written by ZooWorld's glTF exporter once per process.
// BM_RigImport is the whole import (Assimp's read, surface, skeleton, weights, 24 frames sampled into keys); its
// peer in the same run, BM_RigImportMeshOnly, is read_mesh of the same file (Assimp's read of the geometry alone,
// what opening it as a plain mesh costs). BM_ImportedClipFrame/0 is `pose --frame 12` of the imported clip (a
// rigid bone motion: no ARAP), /1 the same after an edit (ARAP). Reports the median of 5 repetitions.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>

#include "bench_meshes.h"
#include "bench_rigs.h"
#include "zoo/animation_bake.h"
#include "zoo/gltf_export.h"
#include "zoo/mesh_io.h"
#include "zoo/pseudo_mesh.h"
#include "zoo/rig.h"
#include "zoo/rig_import.h"

namespace {

const std::string& bear_walk_glb() {
  static const std::string path = [] {
    const zoo::Mesh& mesh = zoo::bench::bear_50k();
    const zoo::Skeleton sk = zoo::bench::bear_skeleton();
    zoo::Rig rig = zoo::Rig::assemble(mesh, sk, zoo::build_pseudo_mesh(sk), zoo::bench::bear_weights(mesh));
    zoo::AnimationClip clip;
    clip.fps = 24;
    clip.first_frame = 0;
    clip.last_frame = 23;
    auto track = [&](const char* joint, const zoo::Vec3& swing) {
      zoo::AnimationTrack t;
      t.joint = joint;
      const zoo::Vec3 rest = sk.joint(sk.find(joint)).position;
      for (int f : {0, 6, 12, 18, 23}) {
        zoo::AnimationKey k;
        k.frame = f;
        k.position = rest + swing * std::sin(f * 3.14159265358979 / 12);
        t.set_key(k);
      }
      clip.tracks.push_back(t);
    };
    track("foot.L", {0, 0.05, 0.15});
    track("foot.R", {0, 0.05, -0.15});
    track("hand.L", {0, 0.03, -0.1});
    track("hand.R", {0, 0.03, 0.1});
    track("head", {0.03, 0, 0.02});
    const zoo::BakedClip baked = zoo::bake(rig, clip);
    const zoo::ExportScene s = zoo::make_export_scene(rig, baked.frames, baked.fps, baked.first_frame, zoo::UpAxis::Y,
                                                      1.0, "bear_walk", false);
    const std::string p =
        (std::filesystem::temp_directory_path() / ("zoo_bench_bear_walk_" + std::to_string(::getpid()) + ".glb"))
            .string();
    zoo::write_gltf(p, s);
    std::atexit([] { std::filesystem::remove(bear_walk_glb()); });
    return p;
  }();
  return path;
}

void BM_RigImport(benchmark::State& state) {
  const std::string& path = bear_walk_glb();
  zoo::RigImport in;
  for (auto _ : state) {
    in = zoo::import_rigged(path);
    benchmark::DoNotOptimize(in.weights.weight.data());
  }
  state.counters["vertices"] = static_cast<double>(in.surface.V.rows());
  state.counters["bones"] = in.skeleton.bone_count();
  state.counters["frames"] = in.clip ? in.clip->frame_count() : 0;
  state.counters["MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
}
BENCHMARK(BM_RigImport)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_RigImportMeshOnly(benchmark::State& state) {
  const std::string& path = bear_walk_glb();
  for (auto _ : state) {
    const zoo::Mesh m = zoo::read_mesh(path);
    benchmark::DoNotOptimize(m.V.data());
  }
}
BENCHMARK(BM_RigImportMeshOnly)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

/// One frame of the imported walk posed as `pose --frame 12` poses it (bake of that frame, the surface skinned):
/// arg 0 the imported clip as it is (a rigid bone motion, played without ARAP), arg 1 the same clip with one
/// joint's key moved (an edit: ARAP from the clip's first frame to frame 12), its peer in the same run.
void BM_ImportedClipFrame(benchmark::State& state) {
  static const zoo::RigImport in = zoo::import_rigged(bear_walk_glb());
  zoo::Rig rig = zoo::Rig::assemble(in.surface, in.skeleton, zoo::build_pseudo_mesh(in.skeleton), in.weights);
  zoo::AnimationClip clip = *in.clip;
  if (state.range(0) == 1) {
    zoo::AnimationTrack& t = clip.tracks.back();
    zoo::AnimationKey k = t.keys[6];
    k.position += zoo::Vec3(0.01, 0, 0);
    t.set_key(k);
  }
  long long solves = 0;
  for (auto _ : state) {
    solves = zoo::bake(rig, clip, 12, 12).solves;
    benchmark::DoNotOptimize(rig.posed_surface().data());
  }
  state.counters["solves"] = static_cast<double>(solves);
}
BENCHMARK(BM_ImportedClipFrame)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace
