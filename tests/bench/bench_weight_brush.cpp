// The weight brush (zoo/weight_brush.h) on the ~55k-vertex bear with its bone-heat weights (bench_rigs.h):
// one dab = find the vertices in the radius (grid), update one bone's weights with renormalisation and the K
// limit, X-mirror, and re-skin the changed vertices (Skinner::update_weights + apply on the subset, float
// positions and normals as the viewport does). Target (issue 14): a dab <= 4 ms CPU. Peer in the same run:
// the same dab followed by a full re-skin of all vertices. CPU time is the whole process's (all threads).
// Dabs walk over 64 surface points, alternating add and subtract, so every dab changes weights.
// Counters: vertices changed per dab (mirror included) and the radius as a share of the bounding-box diagonal.
#include <benchmark/benchmark.h>

#include "bench_meshes.h"
#include "bench_rigs.h"
#include "zoo/skinning.h"
#include "zoo/symmetry.h"
#include "zoo/weight_brush.h"

namespace zoo::bench {
namespace {

void run_dab(benchmark::State& state, double radius_share, BrushMode mode, bool full_reskin) {
  const Mesh& mesh = bear_50k();
  const Skeleton skeleton = bear_skeleton();
  SkinWeights w = bear_weights(mesh);
  SymmetryPlane plane;  // the bear is symmetric about x = 0 (bench_rigs.h)
  WeightBrush brush(mesh, skeleton, plane);
  const Points N = vertex_normals(mesh.V, mesh.F);
  Skinner skinner(mesh.V, w, &N, SkinningMethod::Linear);
  std::vector<Eigen::Isometry3d> T(static_cast<size_t>(skeleton.bone_count()), Eigen::Isometry3d::Identity());
  for (int b = 0; b < skeleton.bone_count(); ++b)
    T[b].linear() =
        Eigen::AngleAxisd(0.05 * (b + 1), Vec3(std::sin(b), std::cos(b), 0.5).normalized()).toRotationMatrix();
  std::vector<float> P(3 * static_cast<size_t>(mesh.vertex_count())), PN(P.size());
  skinner.apply(T, P.data(), PN.data());
  BrushSettings s;
  s.bone = skeleton.bone_of_joint(skeleton.find("chest"));
  s.radius = radius_share * bounding_box_diagonal(mesh.V);
  s.strength = 0.5;
  s.mirror = true;
  long long changed = 0, dabs = 0;
  for (auto _ : state) {
    const int k = static_cast<int>(dabs % 64);
    const Vec3 c = mesh.V.row((k * 7919) % mesh.vertex_count()).transpose();
    s.mode = mode == BrushMode::Add ? ((dabs / 64) % 2 ? BrushMode::Subtract : BrushMode::Add) : mode;
    const std::vector<int>& ch = brush.dab(w, c, s);
    skinner.update_weights(w, ch);
    if (full_reskin)
      skinner.apply(T, P.data(), PN.data());
    else
      skinner.apply(T, ch, P.data(), PN.data());
    benchmark::DoNotOptimize(P.data());
    changed += static_cast<long long>(ch.size());
    ++dabs;
  }
  state.counters["vertices"] = mesh.vertex_count();
  state.counters["changed_per_dab"] = dabs ? static_cast<double>(changed) / static_cast<double>(dabs) : 0;
  state.counters["radius_share"] = radius_share;
}

#define ZOO_DAB_BENCH(name, share, mode, full)                              \
  void name(benchmark::State& state) { run_dab(state, share, mode, full); } \
  BENCHMARK(name)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Repetitions(5)->ReportAggregatesOnly(true)

ZOO_DAB_BENCH(BM_BrushDab_Bear50k_Add_R5, 0.05, BrushMode::Add, false);
ZOO_DAB_BENCH(BM_BrushDab_Bear50k_Add_R10, 0.10, BrushMode::Add, false);
ZOO_DAB_BENCH(BM_BrushDab_Bear50k_Smooth_R10, 0.10, BrushMode::Smooth, false);
ZOO_DAB_BENCH(BM_BrushDab_Bear50k_Blur_R10, 0.10, BrushMode::Blur, false);
ZOO_DAB_BENCH(BM_BrushDab_Bear50k_Add_R10_FullReskin, 0.10, BrushMode::Add, true);

}  // namespace
}  // namespace zoo::bench
