// ARAP benchmarks: pseudo-mesh ARAP (interactive posing) and whole-surface ARAP (precompute, one iteration)
// on zoo meshes and a ~55k-vertex bear, beside CGAL's Surface_mesh_deformation on the same input when CGAL is
// installed. The deformation is deform_scenarios.h's bend (lowest slab fixed, highest slab turned + lifted).
//
//   build/release/tests/bench/zoo_bench --benchmark_filter=Arap
//
// Counters: vertices, factor_nnz (non-zeros of the Cholesky factor), flipped (triangles folded after
// the iterations from rest), edge_distortion (mean |l'/l − 1|), energy (after 30 iterations).
#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <memory>

#include "bench_meshes.h"
#include "support/deform_scenarios.h"
#include "support/test_skeletons.h"
#include "zoo/arap_solver.h"
#include "zoo/cotangent.h"
#include "zoo/deformation_metrics.h"
#include "zoo/error.h"
#include "zoo/primitives.h"
#include "zoo/pseudo_mesh.h"
#include "zoo/skeleton.h"

#ifdef ZOO_HAVE_CGAL
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_deformation.h>
#endif

namespace {

using zoo::ArapEnergy;
using zoo::ArapOptions;
using zoo::ArapSolver;
using zoo::Mesh;
using zoo::Points;

const char* kSurfaces[] = {"cow", "triceratops", "camel", "bear", "bear_50k"};

const Mesh& surface(int i) {
  const std::string name = kSurfaces[i];
  return name == "bear_50k" ? zoo::bench::bear_50k() : zoo::bench::zoo_mesh(name);
}

// Pseudo-mesh ARAP as in live posing: joint handles (feet pinned, head moved), 10 iterations per frame,
// warm-started from the previous frame.
void BM_ArapPseudoMesh(benchmark::State& state) {
  const zoo::Skeleton sk = zoo::test::quadruped();
  const zoo::PseudoMesh pm = zoo::build_pseudo_mesh(sk);
  std::vector<int> handles;
  for (const char* name : {"foot.L", "foot.R", "hand.L", "hand.R", "head", "pelvis"})
    handles.push_back(pm.joint_vertex[sk.find(name)]);
  ArapSolver arap;
  ArapOptions opt = zoo::arap_options_fit_first();  // as the rig: warm-started from the previous pose
  opt.energy = static_cast<ArapEnergy>(state.range(0));
  arap.precompute(pm.mesh.V, pm.mesh.F, handles, opt);
  Points targets(static_cast<Eigen::Index>(handles.size()), 3);
  for (size_t k = 0; k < handles.size(); ++k) targets.row(static_cast<Eigen::Index>(k)) = pm.mesh.V.row(handles[k]);
  Points P = pm.mesh.V;
  int frame = 0;
  for (auto _ : state) {
    targets.row(4) = pm.mesh.V.row(handles[4]) + Eigen::RowVector3d(0, 0.3 * std::sin(0.05 * frame), 0.2);
    ++frame;
    auto s = arap.solve(targets, P, 10);
    benchmark::DoNotOptimize(s.energy.back());
  }
  state.counters["vertices"] = static_cast<double>(pm.mesh.V.rows());
  state.counters["faces"] = static_cast<double>(pm.mesh.F.rows());
}
BENCHMARK(BM_ArapPseudoMesh)
    ->ArgName("energy")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

void BM_ArapSurfacePrecompute(benchmark::State& state) {
  const Mesh& m = surface(static_cast<int>(state.range(0)));
  const auto sc = zoo::test::bend_scenario(m.V);
  ArapOptions opt;
  opt.energy = static_cast<ArapEnergy>(state.range(1));
  for (auto _ : state) {
    ArapSolver arap;
    arap.precompute(m.V, m.F, sc.handles, opt);
    benchmark::DoNotOptimize(arap.vertex_count());
  }
  state.SetLabel(kSurfaces[state.range(0)]);
  state.counters["vertices"] = static_cast<double>(m.V.rows());
}

// Per-iteration time of a 10-iteration solve (what `deform --stats` reports as ms_per_iteration: the
// solve's extra local step for the initial guess is included), continuing from 20 iterations from rest.
void BM_ArapSurfaceIteration(benchmark::State& state) {
  const Mesh& m = surface(static_cast<int>(state.range(0)));
  const auto sc = zoo::test::bend_scenario(m.V);
  // The solve's extra local step for the initial guess is included (fit_initial_rotations: the same work
  // per call as before that option existed, so that timings compare across versions).
  ArapOptions opt = zoo::arap_options_fit_first();
  opt.energy = static_cast<ArapEnergy>(state.range(1));
  ArapSolver arap;
  arap.precompute(m.V, m.F, sc.handles, opt);
  Points P = m.V;
  arap.solve(sc.targets, P, 20);
  double energy = 0, ms_global = 0, ms_local = 0;
  for (auto _ : state) {
    auto s = arap.solve(sc.targets, P, 10);
    energy = s.energy.back();
    ms_global += s.ms_global / 10.0, ms_local += s.ms_local / 10.0;
    state.SetIterationTime(s.ms_total / 10.0 / 1000.0);
  }
  state.counters["global_ms"] = ms_global / static_cast<double>(state.iterations());  // per iteration
  state.counters["local_ms"] = ms_local / static_cast<double>(state.iterations());
  const auto q = zoo::measure_deformation(m.V, P, m.F);
  state.SetLabel(kSurfaces[state.range(0)]);
  state.counters["vertices"] = static_cast<double>(m.V.rows());
  state.counters["factor_nnz"] = static_cast<double>(arap.factor_nonzeros());
  state.counters["flipped"] = q.flipped_triangles;
  state.counters["edge_distortion"] = q.edge_distortion_mean;
  state.counters["energy"] = energy;
}

void surface_args(benchmark::internal::Benchmark* b) {
  b->ArgNames({"mesh", "energy"});
  for (int i = 0; i < 5; ++i)
    for (int e : {0, 1}) b->Args({i, e});
  b->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
}
BENCHMARK(BM_ArapSurfacePrecompute)->Apply(surface_args);
BENCHMARK(BM_ArapSurfaceIteration)->Apply(surface_args)->UseManualTime();

#ifdef ZOO_HAVE_CGAL
// CGAL 5.5 Surface_mesh_deformation on the same mesh and constraints (its default: spokes and rims,
// cotangent weights, Eigen SparseLU). Per-iteration time = deform(30) / 30 after preprocess.
using Kernel = CGAL::Simple_cartesian<double>;
using SM = CGAL::Surface_mesh<Kernel::Point_3>;

template <CGAL::Deformation_algorithm_tag Tag>
void cgal_iteration(benchmark::State& state) {
  const Mesh& m = surface(static_cast<int>(state.range(0)));
  const auto sc = zoo::test::bend_scenario(m.V);
  SM sm;
  std::vector<SM::Vertex_index> vh;
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    vh.push_back(sm.add_vertex(Kernel::Point_3(m.V(i, 0), m.V(i, 1), m.V(i, 2))));
  int skipped = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    if (sm.add_face(vh[m.F(f, 0)], vh[m.F(f, 1)], vh[m.F(f, 2)]) == SM::null_face()) ++skipped;
  using Deform = CGAL::Surface_mesh_deformation<SM, CGAL::Default, CGAL::Default, Tag>;
  Deform d(sm);
  d.insert_roi_vertices(sm.vertices().begin(), sm.vertices().end());
  for (int h : sc.handles) d.insert_control_vertex(vh[h]);
  d.preprocess();
  for (size_t k = 0; k < sc.handles.size(); ++k) {
    const auto r = static_cast<Eigen::Index>(k);
    d.set_target_position(vh[sc.handles[k]], Kernel::Point_3(sc.targets(r, 0), sc.targets(r, 1), sc.targets(r, 2)));
  }
  d.deform(29, 0.0);
  for (auto _ : state) d.deform(1, 0.0);
  Points P(m.V.rows(), 3);
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
    const auto& p = sm.point(vh[i]);
    P.row(i) << p.x(), p.y(), p.z();
  }
  const auto q = zoo::measure_deformation(m.V, P, m.F);
  state.SetLabel(std::string(kSurfaces[state.range(0)]) +
                 (skipped ? " (" + std::to_string(skipped) + " faces skipped)" : ""));
  state.counters["vertices"] = static_cast<double>(m.V.rows());
  state.counters["flipped"] = q.flipped_triangles;
  state.counters["edge_distortion"] = q.edge_distortion_mean;
}

void BM_CgalArapIteration_SpokesAndRims(benchmark::State& state) { cgal_iteration<CGAL::SPOKES_AND_RIMS>(state); }
void BM_CgalArapIteration_Spokes(benchmark::State& state) { cgal_iteration<CGAL::ORIGINAL_ARAP>(state); }
void cgal_args(benchmark::internal::Benchmark* b) {
  b->ArgName("mesh");
  for (int i = 0; i < 5; ++i) b->Arg(i);
  b->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
}
BENCHMARK(BM_CgalArapIteration_SpokesAndRims)->Apply(cgal_args);
BENCHMARK(BM_CgalArapIteration_Spokes)->Apply(cgal_args);

void BM_CgalArapPreprocess(benchmark::State& state) {
  const Mesh& m = surface(static_cast<int>(state.range(0)));
  const auto sc = zoo::test::bend_scenario(m.V);
  for (auto _ : state) {
    state.PauseTiming();
    SM sm;
    std::vector<SM::Vertex_index> vh;
    for (Eigen::Index i = 0; i < m.V.rows(); ++i)
      vh.push_back(sm.add_vertex(Kernel::Point_3(m.V(i, 0), m.V(i, 1), m.V(i, 2))));
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) sm.add_face(vh[m.F(f, 0)], vh[m.F(f, 1)], vh[m.F(f, 2)]);
    state.ResumeTiming();
    CGAL::Surface_mesh_deformation<SM> d(sm);
    d.insert_roi_vertices(sm.vertices().begin(), sm.vertices().end());
    for (int h : sc.handles) d.insert_control_vertex(vh[h]);
    benchmark::DoNotOptimize(d.preprocess());
  }
  state.SetLabel(kSurfaces[state.range(0)]);
}
BENCHMARK(BM_CgalArapPreprocess)->Apply(cgal_args);
#endif

// ---------------------------------------------------------------------------------------------------------
// Weight policies against each other and CGAL (docs/arap.md's table): every zoo animal and the 55k bear,
// the bend of deform_scenarios.h from rest, spokes-and-rims; after 10, 30 and 100 iterations the weight-free
// triangle distortion (deformation_metrics.h), flipped triangles and the constraint error (max distance of
// a handle from its target / bounding-box diagonal); ms_per_iteration over the 100.
//   zoo_bench --benchmark_filter='ArapWeights' --benchmark_format=json
const char* kZoo[] = {"armadillo", "bear", "bull", "camel", "cow",         "dino",    "diplodocus",
                      "elephant",  "elk",  "lion", "pig",   "triceratops", "bear_50k"};
constexpr int kZooCount = 13;
const Mesh& zoo_surface(int i) {
  const std::string name = kZoo[i];
  return name == "bear_50k" ? zoo::bench::bear_50k() : zoo::bench::zoo_mesh(name);
}

template <class Solve>  // Solve(iterations) advances the solver by that many and returns its positions
void weights_counters(benchmark::State& state, const Mesh& m, const zoo::test::DeformScenario& sc, Solve solve) {
  const double diag = zoo::bounding_box_diagonal(m.V);
  int done = 0;
  for (int its : {10, 30, 100}) {
    const Points P = solve(its - done);
    done = its;
    const auto q = zoo::measure_deformation(m.V, P, m.F);
    double err = 0;
    for (size_t k = 0; k < sc.handles.size(); ++k)
      err = std::max(err, (P.row(sc.handles[k]) - sc.targets.row(static_cast<Eigen::Index>(k))).norm());
    const std::string at = std::to_string(its);
    state.counters["dist" + at] = q.triangle_distortion_mean;
    state.counters["flips" + at] = q.flipped_triangles;
    state.counters["cerr" + at] = err / diag;
  }
}

void arap_weights(benchmark::State& state, bool fit_initial_rotations) {
  const Mesh& m = zoo_surface(static_cast<int>(state.range(0)));
  const auto policy = static_cast<zoo::WeightPolicy>(state.range(1));
  const auto sc = zoo::test::bend_scenario(m.V);
  for (auto _ : state) {
    ArapOptions opt;
    opt.weights = policy;
    opt.fit_initial_rotations = fit_initial_rotations;
    ArapSolver arap;
    try {
      arap.precompute(m.V, m.F, sc.handles, opt);
    } catch (const zoo::Error& e) {
      state.SkipWithError(e.what());
      break;
    }
    Points P = m.V;
    double ms = 0;
    weights_counters(state, m, sc, [&](int its) {
      ms += arap.solve(sc.targets, P, its).ms_total;
      return P;
    });
    state.counters["ms_per_iteration"] = ms / 100.0;
  }
  state.SetLabel(std::string(kZoo[state.range(0)]) + " " + zoo::weight_policy_name(policy) +
                 (fit_initial_rotations ? " fit-first" : ""));
}
void BM_ArapWeights(benchmark::State& state) { arap_weights(state, false); }
// The solver's old start (rotations fitted to the initial guess before the first global step), clamped weights.
void BM_ArapWeightsFitFirst(benchmark::State& state) { arap_weights(state, true); }
BENCHMARK(BM_ArapWeightsFitFirst)
    ->ArgNames({"mesh", "weights"})
    ->ArgsProduct({benchmark::CreateDenseRange(0, kZooCount - 1, 1), {static_cast<long>(zoo::WeightPolicy::Clamped)}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ArapWeights)
    ->ArgNames({"mesh", "weights"})
    ->ArgsProduct({benchmark::CreateDenseRange(0, kZooCount - 1, 1), benchmark::CreateDenseRange(0, 5, 1)})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

#ifdef ZOO_HAVE_CGAL
void BM_CgalArapWeights(benchmark::State& state) {
  const Mesh& m = zoo_surface(static_cast<int>(state.range(0)));
  const auto sc = zoo::test::bend_scenario(m.V);
  for (auto _ : state) {
    SM sm;
    std::vector<SM::Vertex_index> vh;
    for (Eigen::Index i = 0; i < m.V.rows(); ++i)
      vh.push_back(sm.add_vertex(Kernel::Point_3(m.V(i, 0), m.V(i, 1), m.V(i, 2))));
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) sm.add_face(vh[m.F(f, 0)], vh[m.F(f, 1)], vh[m.F(f, 2)]);
    CGAL::Surface_mesh_deformation<SM> d(sm);
    d.insert_roi_vertices(sm.vertices().begin(), sm.vertices().end());
    for (int h : sc.handles) d.insert_control_vertex(vh[h]);
    d.preprocess();
    for (size_t k = 0; k < sc.handles.size(); ++k) {
      const auto r = static_cast<Eigen::Index>(k);
      d.set_target_position(vh[sc.handles[k]], Kernel::Point_3(sc.targets(r, 0), sc.targets(r, 1), sc.targets(r, 2)));
    }
    double ms = 0;
    weights_counters(state, m, sc, [&](int its) {
      const auto t0 = std::chrono::steady_clock::now();
      d.deform(its, 0.0);
      ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      Points P(m.V.rows(), 3);
      for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
        const auto& p = sm.point(vh[i]);
        P.row(i) << p.x(), p.y(), p.z();
      }
      return P;
    });
    state.counters["ms_per_iteration"] = ms / 100.0;
  }
  state.SetLabel(std::string(kZoo[state.range(0)]) + " CGAL");
}
BENCHMARK(BM_CgalArapWeights)
    ->ArgName("mesh")
    ->DenseRange(0, kZooCount - 1, 1)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
#endif

}  // namespace
