// A whole pose, as in live posing and baking: ARAP on the pseudo mesh (10 warm-started iterations), the
// per-bone rigid fit and skinning (positions + normals) of the ~55k-vertex bear with its 28-bone skeleton.
// Target (issue 3): <= 1 ms per pose. Counters split the time into the three stages.
#include <benchmark/benchmark.h>

#include <cmath>

#include "bench_meshes.h"
#include "bench_rigs.h"
#include "zoo/rig.h"

namespace {

void BM_RigPose(benchmark::State& state) {
  const zoo::Mesh& m = state.range(0) ? zoo::bench::bear_50k() : zoo::bench::zoo_mesh("bear");
  const zoo::Skeleton sk = zoo::bench::bear_skeleton();
  zoo::RigOptions opt;
  opt.skinning = state.range(1) ? zoo::SkinningMethod::DualQuaternion : zoo::SkinningMethod::Linear;
  zoo::Rig rig = zoo::Rig::assemble(m, sk, zoo::build_pseudo_mesh(sk), zoo::bench::bear_weights(m), opt);
  std::vector<int> handles;
  for (const char* name : {"pelvis", "head_top", "hand.L", "hand.R", "foot.L", "foot.R"})
    handles.push_back(rig.pseudo_mesh().joint_vertex[sk.find(name)]);
  rig.set_handles(handles);
  const zoo::Points rest = rig.handle_positions();
  zoo::Points targets = rest;
  double arap = 0, fit = 0, skin = 0;
  int frame = 0;
  for (auto _ : state) {
    const double t = 0.1 * frame++;
    targets.row(1) = rest.row(1) + Eigen::RowVector3d(0.15 * std::sin(t), 0, 0.05 * std::cos(t));  // head turns
    targets.row(4) = rest.row(4) + Eigen::RowVector3d(0, 0.1 * (1 + std::sin(t)), 0.05);           // foot lifts
    const zoo::PoseStats s = rig.pose(targets);
    arap += s.arap_ms, fit += s.fit_ms, skin += s.skin_ms;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["arap_ms"] = arap / n;
  state.counters["fit_ms"] = fit / n;
  state.counters["skin_ms"] = skin / n;
  state.counters["vertices"] = static_cast<double>(m.V.rows());
  state.counters["pseudo_vertices"] = static_cast<double>(rig.pseudo_mesh().mesh.V.rows());
  state.SetLabel(opt.skinning == zoo::SkinningMethod::Linear ? "lbs" : "dqs");
}
BENCHMARK(BM_RigPose)
    ->ArgNames({"bear_50k", "dqs"})
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace
