// FBX export speed. Target (issue 6): 120 frames of a ~50k-vertex rig with ~28 bones written in <= 1 s.
//   zoo_bench --benchmark_filter=Fbx
// Reports the median of 5 repetitions (BM_FbxWrite_median).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <unistd.h>

#include "bench_export_rig.h"
#include "zoo/fbx_export.h"

namespace {

const zoo::ExportScene& big_rig() { return zoo::bench::big_export_rig(); }  // shared with bench_gltf.cpp

void set_counters(benchmark::State& state, std::size_t bytes) {
  const zoo::ExportScene& s = big_rig();
  state.counters["vertices"] = static_cast<double>(s.V.rows());
  state.counters["bones"] = s.bone_count();
  state.counters["frames"] = s.frame_count();
  state.counters["MB"] = static_cast<double>(bytes) / 1e6;
}

// The whole export: build the file in memory, write it atomically to disk.
void BM_FbxWrite(benchmark::State& state) {
  const zoo::ExportScene& s = big_rig();
  const std::string path =
      (std::filesystem::temp_directory_path() / ("zoo_bench_fbx_" + std::to_string(::getpid()) + ".fbx")).string();
  for (auto _ : state) zoo::write_fbx(path, s);
  set_counters(state, std::filesystem::file_size(path));
  std::filesystem::remove(path);
}
BENCHMARK(BM_FbxWrite)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

// In memory only, and without zlib (what compression costs).
void BM_FbxBytes(benchmark::State& state) {
  const zoo::ExportScene& s = big_rig();
  zoo::FbxExportOptions o;
  o.compress_arrays = state.range(0) != 0;
  std::size_t size = 0;
  for (auto _ : state) {
    const std::string bytes = zoo::fbx_bytes(s, o);
    size = bytes.size();
    benchmark::DoNotOptimize(bytes.data());
  }
  set_counters(state, size);
}
BENCHMARK(BM_FbxBytes)
    ->Arg(1)
    ->Arg(0)
    ->ArgName("zlib")
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace
