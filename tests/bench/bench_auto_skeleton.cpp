// The automatic skeleton (zoo/auto_skeleton.h) on the zoo bear (13.8k vertices) and the bear subdivided once
// (~55k vertices). Targets (issue 11): <= 2 s for the bear, <= 5 s for ~50k vertices, on the 2-core machine.
// Peer: CGAL's mean curvature flow on the whole bear, not simplified (what the pipeline avoids; measured in
// the issue at 8.2 s on a 50k bear). Counters: the stages of the last run, in ms.
#include <benchmark/benchmark.h>

#include "bench_meshes.h"
#include "zoo/auto_skeleton.h"
#include "zoo/curve_skeleton.h"

namespace zoo::bench {
namespace {

void run_auto(benchmark::State& state, const Mesh& mesh) {
  AutoSkeletonResult res;
  for (auto _ : state) {
    res = auto_skeleton(mesh, {});
    benchmark::DoNotOptimize(res.skeleton.joint_count());
  }
  const AutoSkeletonStats& s = res.stats;
  state.counters["vertices"] = mesh.vertex_count();
  state.counters["joints"] = res.skeleton.joint_count();
  state.counters["repair_ms"] = s.curve.repair_ms;
  state.counters["simplify_ms"] = s.curve.simplify_ms;
  state.counters["flow_ms"] = s.curve.flow_ms;
  state.counters["symmetry_ms"] = s.symmetry_ms;
  state.counters["analysis_ms"] = s.analysis_ms;
  state.counters["joints_ms"] = s.joints_ms;
}

void BM_AutoSkeleton_Bear(benchmark::State& state) { run_auto(state, zoo_mesh("bear")); }
void BM_AutoSkeleton_Bear50k(benchmark::State& state) { run_auto(state, bear_50k()); }

// The peer: the flow on every vertex of the bear (target above the vertex count: no simplification).
void BM_CgalFlowUnsimplified_Bear(benchmark::State& state) {
  const Mesh& mesh = zoo_mesh("bear");
  CurveSkeletonOptions opt;
  opt.target_vertices = mesh.vertex_count() + 1;
  CurveSkeletonStats st;
  for (auto _ : state) {
    CurveSkeleton cs = compute_curve_skeleton(mesh, opt, {}, &st);
    benchmark::DoNotOptimize(cs.nodes.data());
  }
  state.counters["vertices"] = mesh.vertex_count();
  state.counters["flow_ms"] = st.flow_ms;
}

BENCHMARK(BM_AutoSkeleton_Bear)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_AutoSkeleton_Bear50k)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_CgalFlowUnsimplified_Bear)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

}  // namespace
}  // namespace zoo::bench
