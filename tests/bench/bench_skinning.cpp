// Skinning (zoo/skinning.h): LBS and DQS, double (Points) and float (viewport buffers), positions alone and
// positions + normals, on the zoo bear (13.8k vertices) and the subdivided bear (~55k vertices), 4
// influences of bone-heat weights with the 28-bone bear skeleton. Target (issue 3): ~50k vertices x 4
// influences <= 0.5 ms (LBS).
#include <benchmark/benchmark.h>

#include <vector>

#include "bench_meshes.h"
#include "bench_rigs.h"
#include "zoo/skinning.h"

namespace zoo::bench {
namespace {

// A pose: every bone turned a little about its own axis-ish direction, and shifted.
std::vector<Eigen::Isometry3d> some_pose(int bones) {
  std::vector<Eigen::Isometry3d> T(static_cast<size_t>(bones));
  for (int b = 0; b < bones; ++b) {
    T[b] = Eigen::Isometry3d::Identity();
    T[b].linear() =
        Eigen::AngleAxisd(0.05 * (b + 1), Vec3(std::sin(b), std::cos(b), 0.5).normalized()).toRotationMatrix();
    T[b].translation() = Vec3(0.01 * b, -0.02 * b, 0.005 * b);
  }
  return T;
}

enum class Out { Positions, PositionsNormals };

void run_double(benchmark::State& state, const Mesh& mesh, SkinningMethod method, Out out) {
  const SkinWeights& w = bear_weights(mesh);
  const Points N = vertex_normals(mesh.V, mesh.F);
  Skinner skinner(mesh.V, w, &N, method);
  const auto T = some_pose(bear_skeleton().bone_count());
  Points P(mesh.vertex_count(), 3), PN(mesh.vertex_count(), 3);
  for (auto _ : state) {
    skinner.apply(T, P, out == Out::PositionsNormals ? &PN : nullptr);
    benchmark::DoNotOptimize(P.data());
    benchmark::ClobberMemory();
  }
  state.counters["vertices"] = mesh.vertex_count();
  state.counters["influences"] = skinner.influences();
  state.SetItemsProcessed(state.iterations() * mesh.vertex_count());
}

void run_float(benchmark::State& state, const Mesh& mesh, SkinningMethod method, Out out) {
  const SkinWeights& w = bear_weights(mesh);
  const Points N = vertex_normals(mesh.V, mesh.F);
  Skinner skinner(mesh.V, w, &N, method);
  const auto T = some_pose(bear_skeleton().bone_count());
  std::vector<float> P(3 * static_cast<size_t>(mesh.vertex_count())), PN(P.size());
  for (auto _ : state) {
    skinner.apply(T, P.data(), out == Out::PositionsNormals ? PN.data() : nullptr);
    benchmark::DoNotOptimize(P.data());
    benchmark::ClobberMemory();
  }
  state.counters["vertices"] = mesh.vertex_count();
  state.counters["influences"] = skinner.influences();
  state.SetItemsProcessed(state.iterations() * mesh.vertex_count());
}

#define ZOO_SKIN_BENCH(name, fn, mesh, method, out)                    \
  void name(benchmark::State& state) { fn(state, mesh, method, out); } \
  BENCHMARK(name)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true)

ZOO_SKIN_BENCH(BM_Skin_Bear50k_LBS_Double, run_double, bear_50k(), SkinningMethod::Linear, Out::Positions);
ZOO_SKIN_BENCH(BM_Skin_Bear50k_LBS_Double_Normals, run_double, bear_50k(), SkinningMethod::Linear,
               Out::PositionsNormals);
ZOO_SKIN_BENCH(BM_Skin_Bear50k_DQS_Double, run_double, bear_50k(), SkinningMethod::DualQuaternion, Out::Positions);
ZOO_SKIN_BENCH(BM_Skin_Bear50k_DQS_Double_Normals, run_double, bear_50k(), SkinningMethod::DualQuaternion,
               Out::PositionsNormals);
ZOO_SKIN_BENCH(BM_Skin_Bear50k_LBS_Float, run_float, bear_50k(), SkinningMethod::Linear, Out::Positions);
ZOO_SKIN_BENCH(BM_Skin_Bear50k_LBS_Float_Normals, run_float, bear_50k(), SkinningMethod::Linear, Out::PositionsNormals);
ZOO_SKIN_BENCH(BM_Skin_Bear50k_DQS_Float, run_float, bear_50k(), SkinningMethod::DualQuaternion, Out::Positions);
ZOO_SKIN_BENCH(BM_Skin_Bear50k_DQS_Float_Normals, run_float, bear_50k(), SkinningMethod::DualQuaternion,
               Out::PositionsNormals);
ZOO_SKIN_BENCH(BM_Skin_Bear_LBS_Double, run_double, zoo_mesh("bear"), SkinningMethod::Linear, Out::Positions);
ZOO_SKIN_BENCH(BM_Skin_Bear_DQS_Double, run_double, zoo_mesh("bear"), SkinningMethod::DualQuaternion, Out::Positions);

}  // namespace
}  // namespace zoo::bench
