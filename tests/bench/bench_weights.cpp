// Bone-heat skin weights (zoo/bone_heat.h) on the zoo bear (13.8k vertices) and the bear subdivided once
// (~55k vertices), both with the 28-bone bear skeleton. Target (issue 3): ~50k vertices x ~28 bones <= 2 s.
// Counters: the stage times of the last run (visibility = distances + Embree segment tests, factor =
// Laplacian assembly + LDLT, solve = one back-substitution per bone) and the rays cast.
#include <benchmark/benchmark.h>

#include "bench_meshes.h"
#include "bench_rigs.h"
#include "zoo/bone_heat.h"

namespace zoo::bench {
namespace {

void run_bone_heat(benchmark::State& state, const Mesh& mesh, bool visibility) {
  const Skeleton skeleton = bear_skeleton();
  BoneHeatOptions opt;
  opt.visibility = visibility;
  BoneHeatStats st;
  for (auto _ : state) {
    SkinWeights w = compute_bone_heat_weights(mesh, skeleton, opt, {}, &st);
    benchmark::DoNotOptimize(w.weight.data());
  }
  state.counters["vertices"] = st.vertices;
  state.counters["bones"] = st.bones;
  state.counters["visibility_s"] = st.seconds_visibility;
  state.counters["factor_s"] = st.seconds_factor;
  state.counters["solve_s"] = st.seconds_solve;
  state.counters["rays"] = static_cast<double>(st.visibility_rays);
  state.counters["no_bone_seen"] = st.vertices_seeing_no_bone;
}

void BM_BoneHeat_Bear(benchmark::State& state) { run_bone_heat(state, zoo_mesh("bear"), true); }
void BM_BoneHeat_Bear50k(benchmark::State& state) { run_bone_heat(state, bear_50k(), true); }
void BM_BoneHeat_Bear50k_NoVisibility(benchmark::State& state) { run_bone_heat(state, bear_50k(), false); }

BENCHMARK(BM_BoneHeat_Bear)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_BoneHeat_Bear50k)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_BoneHeat_Bear50k_NoVisibility)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

}  // namespace
}  // namespace zoo::bench
