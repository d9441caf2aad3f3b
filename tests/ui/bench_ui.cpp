// zoo_ui_bench: the CPU part of the viewport's live surface upload (Google Benchmark; not part of the test
// run). Per drag frame the viewport converts the posed surface to floats and recomputes smooth normals
// (SurfaceBuffers::update) before glBufferSubData. Run: build-*/tests/ui/zoo_ui_bench
#include <benchmark/benchmark.h>

#include "zoo/mesh_io.h"
#include "zoo/primitives.h"
#include "zoo/ui/surface_buffers.h"

namespace {

void run(benchmark::State& state, const zoo::Mesh& m) {
  zoo::ui::SurfaceBuffers b;
  b.set_topology(m.F, m.vertex_count());
  zoo::Points V = m.V;
  double t = 0;
  for (auto _ : state) {
    V(0, 0) = t;  // a different surface every frame
    t += 1e-6;
    b.update(V);
    benchmark::DoNotOptimize(b.normals().data());
  }
  state.counters["vertices"] = m.vertex_count();
  state.counters["triangles"] = m.face_count();
}

void BM_SurfaceUpdate_Sphere50k(benchmark::State& state) {
  static const zoo::Mesh m = zoo::make_sphere(1.0, 160, 320);  // 50,882 vertices, 101,760 triangles
  run(state, m);
}
BENCHMARK(BM_SurfaceUpdate_Sphere50k)->Unit(benchmark::kMillisecond);

void BM_SurfaceUpdate_Armadillo(benchmark::State& state) {
  static const zoo::Mesh m = [] {
    try {
      return zoo::read_mesh(std::string(ZOO_ZOO_MESH_DIR) + "/armadillo.off");
    } catch (const std::exception&) {
      return zoo::make_sphere(1.0, 110, 236);
    }
  }();
  run(state, m);
}
BENCHMARK(BM_SurfaceUpdate_Armadillo)->Unit(benchmark::kMillisecond);

void BM_SurfaceTopology_Sphere50k(benchmark::State& state) {
  static const zoo::Mesh m = zoo::make_sphere(1.0, 160, 320);
  for (auto _ : state) {
    zoo::ui::SurfaceBuffers b;
    b.set_topology(m.F, m.vertex_count());
    benchmark::DoNotOptimize(b.indices().data());
  }
}
BENCHMARK(BM_SurfaceTopology_Sphere50k)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
