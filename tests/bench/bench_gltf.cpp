// glTF export speed. Target (issue 5): 120 frames of a ~50k-vertex rig with ~28 bones written to .glb in <= 1 s
// (the same scene as bench_fbx.cpp: bench_export_rig.h).
//   zoo_bench --benchmark_filter=Gl
// Reports the median of 5 repetitions (BM_GltfWrite_median).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <unistd.h>

#include "bench_export_rig.h"
#include "zoo/gltf_export.h"

namespace {

void set_counters(benchmark::State& state, std::size_t bytes) {
  const zoo::ExportScene& s = zoo::bench::big_export_rig();
  state.counters["vertices"] = static_cast<double>(s.V.rows());
  state.counters["bones"] = s.bone_count();
  state.counters["frames"] = s.frame_count();
  state.counters["MB"] = static_cast<double>(bytes) / 1e6;
}

std::string temp_path(const std::string& ext) {
  return (std::filesystem::temp_directory_path() / ("zoo_bench_gltf_" + std::to_string(::getpid()) + ext)).string();
}

// The whole export to .glb (Arg 0) or .gltf + .bin (Arg 1): build in memory, write atomically.
void BM_GltfWrite(benchmark::State& state) {
  const zoo::ExportScene& s = zoo::bench::big_export_rig();
  const bool separate = state.range(0) != 0;
  const std::string path = temp_path(separate ? ".gltf" : ".glb");
  const std::string bin = temp_path(".bin");
  for (auto _ : state) zoo::write_gltf(path, s);
  std::size_t bytes = std::filesystem::file_size(path);
  if (separate) bytes += std::filesystem::file_size(bin);
  set_counters(state, bytes);
  std::filesystem::remove(path);
  if (separate) std::filesystem::remove(bin);
}
BENCHMARK(BM_GltfWrite)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("gltf_bin")
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// In memory only: the .glb bytes.
void BM_GlbBytes(benchmark::State& state) {
  const zoo::ExportScene& s = zoo::bench::big_export_rig();
  std::size_t size = 0;
  for (auto _ : state) {
    const std::string bytes = zoo::glb_bytes(s);
    size = bytes.size();
    benchmark::DoNotOptimize(bytes.data());
  }
  set_counters(state, size);
}
BENCHMARK(BM_GlbBytes)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace
