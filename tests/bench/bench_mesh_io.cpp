// Mesh reading, writing and statistics on the zoo bear and its ~55k-vertex subdivision.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>
#include <map>

#include "bench_meshes.h"
#include "zoo/mesh_io.h"
#include "zoo/mesh_stats.h"

namespace zoo::bench {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("zoo_bench_" + std::to_string(::getpid()) + "_" + name)).string();
}

// Writes the 55k bear once per format; the read benchmarks parse that file.
struct TempFiles {
  std::map<std::string, std::string> files;
  ~TempFiles() {
    for (const auto& [ext, p] : files) std::filesystem::remove(p);
  }
};

const std::string& bear_50k_file(const std::string& ext) {
  static TempFiles temp;
  auto& files = temp.files;
  auto it = files.find(ext);
  if (it == files.end()) {
    const std::string p = temp_path("bear50k." + ext);
    write_mesh(p, bear_50k());
    it = files.emplace(ext, p).first;
  }
  return it->second;
}

void BM_ReadMesh(benchmark::State& state, const std::string& ext) {
  const std::string& path = bear_50k_file(ext);
  for (auto _ : state) {
    Mesh m = read_mesh(path);
    benchmark::DoNotOptimize(m.V.data());
  }
  state.counters["vertices"] = static_cast<double>(bear_50k().V.rows());
  state.counters["MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
}
BENCHMARK_CAPTURE(BM_ReadMesh, bear50k_off, std::string("off"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadMesh, bear50k_obj, std::string("obj"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadMesh, bear50k_ply, std::string("ply"))->Unit(benchmark::kMillisecond);

void BM_WriteMeshOff(benchmark::State& state) {
  const Mesh& m = bear_50k();
  const std::string p = temp_path("write.off");
  for (auto _ : state) write_mesh(p, m);
  std::filesystem::remove(p);
  state.counters["vertices"] = static_cast<double>(m.V.rows());
}
BENCHMARK(BM_WriteMeshOff)->Unit(benchmark::kMillisecond);

void BM_MeshStats(benchmark::State& state, const Mesh* (*get)()) {
  const Mesh& m = *get();
  for (auto _ : state) {
    MeshStats s = compute_mesh_stats(m);
    benchmark::DoNotOptimize(s.edges);
  }
  state.counters["vertices"] = static_cast<double>(m.V.rows());
}
BENCHMARK_CAPTURE(
    BM_MeshStats, bear, +[]() -> const Mesh* { return &zoo_mesh("bear"); })
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(
    BM_MeshStats, bear50k, +[]() -> const Mesh* { return &bear_50k(); })
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace zoo::bench
