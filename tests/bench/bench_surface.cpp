// Surface ARAP beyond the solver's own loop (docs/arap.md):
//  - the sparse solvers side by side on the ARAP Laplacian's free block (the bend of deform_scenarios.h):
//    Eigen's SimplicialLDLT, CHOLMOD (supernodal, BLAS), SupernodalLdlt from Eigen's factor and from
//    CHOLMOD's; precompute (ordering + factorisation + restructuring) and one solve with 3 right-hand sides.
//    Threads: OMP_NUM_THREADS=1|2 with OPENBLAS_NUM_THREADS the same (CHOLMOD's BLAS).
//      OMP_NUM_THREADS=2 OPENBLAS_NUM_THREADS=2 zoo_bench --benchmark_filter='Ldlt'
//  - a refined frame on the 55k bear (pose + skin + refinement), target <= 33 ms on 2 cores;
//  - a 90° knee and elbow of the zoo bear: LBS, DQS and refined (tests/joint_bend.h).
#include <benchmark/benchmark.h>

#include <Eigen/SparseCholesky>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>

#include "bench_meshes.h"
#include "bench_rigs.h"
#include "support/deform_scenarios.h"
#include "support/joint_bend.h"
#include "zoo/arap_solver.h"
#include "zoo/cholmod_ldlt.h"
#include "zoo/cotangent.h"
#include "zoo/error.h"
#include "zoo/mesh_io.h"
#include "zoo/project.h"
#include "zoo/rig.h"
#include "zoo/supernodal_ldlt.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace {

using Sparse = Eigen::SparseMatrix<double>;

int threads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

const zoo::Mesh& solver_mesh(int i) { return i ? zoo::bench::bear_50k() : zoo::bench::zoo_mesh("bear"); }

// The free block L_ff of the bend's constraints, with the solver's default weights.
const Sparse& free_block(int mesh) {
  static std::map<int, Sparse> cache;
  auto it = cache.find(mesh);
  if (it != cache.end()) return it->second;
  const zoo::Mesh& m = solver_mesh(mesh);
  const auto sc = zoo::test::bend_scenario(m.V);
  const Sparse L = zoo::cotangent_laplacian(m.V, m.F, zoo::ArapOptions{}.weights);
  std::vector<int> index(m.V.rows(), 0);
  for (int h : sc.handles) index[h] = -1;
  int n = 0;
  for (int& x : index)
    if (x == 0) x = n++;
  std::vector<Eigen::Triplet<double>> t;
  for (int k = 0; k < L.outerSize(); ++k)
    for (Sparse::InnerIterator e(L, k); e; ++e)
      if (index[e.row()] >= 0 && index[e.col()] >= 0) t.emplace_back(index[e.row()], index[e.col()], e.value());
  Sparse A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return cache.emplace(mesh, std::move(A)).first->second;
}

const char* kSolvers[] = {"eigen-simplicial", "cholmod", "supernodal(eigen)", "supernodal(cholmod)"};

void label(benchmark::State& state) {
  state.SetLabel(std::string(state.range(0) ? "bear_50k " : "bear ") + kSolvers[state.range(1)] +
                 " threads=" + std::to_string(threads()));
  state.counters["n"] = static_cast<double>(free_block(static_cast<int>(state.range(0))).rows());
}

void supernodal_from_cholmod(const Sparse& A, zoo::SupernodalLdlt& s) {
  zoo::CholmodLdlt c;
  Sparse L;
  Eigen::VectorXd D;
  Eigen::VectorXi P;
  if (!c.compute(A) || !c.ldlt_factor(L, D, P)) throw zoo::Error("CHOLMOD failed");
  s.compute_from_factor(L, D, P);
}

void BM_LdltPrecompute(benchmark::State& state) {
  const Sparse& A = free_block(static_cast<int>(state.range(0)));
  const int solver = static_cast<int>(state.range(1));
  if (solver % 2 == 1 && !zoo::CholmodLdlt::available()) return state.SkipWithError("no CHOLMOD");
  for (auto _ : state) {
    if (solver == 0) {
      Eigen::SimplicialLDLT<Sparse, Eigen::Lower, Eigen::AMDOrdering<int>> f(A);
      benchmark::DoNotOptimize(f.info());
    } else if (solver == 1) {
      zoo::CholmodLdlt f;
      benchmark::DoNotOptimize(f.compute(A));
    } else if (solver == 2) {
      zoo::SupernodalLdlt f;
      benchmark::DoNotOptimize(f.compute(A));
    } else {
      zoo::SupernodalLdlt f;
      supernodal_from_cholmod(A, f);
      benchmark::DoNotOptimize(f.size());
    }
  }
  label(state);
}

void BM_LdltSolve(benchmark::State& state) {
  const Sparse& A = free_block(static_cast<int>(state.range(0)));
  const int solver = static_cast<int>(state.range(1));
  if (solver % 2 == 1 && !zoo::CholmodLdlt::available()) return state.SkipWithError("no CHOLMOD");
  const Eigen::Index n = A.rows();
  Eigen::Matrix<double, Eigen::Dynamic, 3> B = Eigen::Matrix<double, Eigen::Dynamic, 3>::Random(n, 3), X;
  std::vector<double> Y(4 * static_cast<size_t>(n));
  Eigen::SimplicialLDLT<Sparse, Eigen::Lower, Eigen::AMDOrdering<int>> eigen;
  zoo::CholmodLdlt chol;
  zoo::SupernodalLdlt sup;
  if (solver == 0) eigen.compute(A);
  if (solver == 1) chol.compute(A);
  if (solver == 2) sup.compute(A);
  if (solver == 3) supernodal_from_cholmod(A, sup);
  for (auto _ : state) {
    if (solver == 0) {
      X = eigen.solve(B);
    } else if (solver == 1) {
      X = B;
      chol.solve(X);
    } else {
      for (Eigen::Index r = 0; r < n; ++r)
        for (int c = 0; c < 3; ++c) Y[4 * sup.permutation()[r] + c] = B(r, c);
      sup.solve(Y.data(), threads() > 1);
    }
    benchmark::DoNotOptimize(solver >= 2 ? Y.data() : X.data());
  }
  if (solver >= 2) state.counters["factor_nnz"] = static_cast<double>(sup.nonzeros());
  label(state);
}
void ldlt_args(benchmark::internal::Benchmark* b) {
  b->ArgNames({"bear_50k", "solver"})->ArgsProduct({{0, 1}, {0, 1, 2, 3}});
  b->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
}
BENCHMARK(BM_LdltPrecompute)->Apply(ldlt_args);
BENCHMARK(BM_LdltSolve)->Apply(ldlt_args);

// A refined frame on the 55k bear as while dragging: the head handle moves every frame, the feet are fixed
// (pins), refine_iterations warm-started iterations after skinning. The refiner's precompute happens
// before the timing (once per rig).
void BM_RefinedFrame(benchmark::State& state) {
  const zoo::Mesh& m = zoo::bench::bear_50k();
  const zoo::Skeleton sk = zoo::bench::bear_skeleton();
  zoo::RigOptions opt;
  opt.refine_iterations = static_cast<int>(state.range(0));
  zoo::Rig rig = zoo::Rig::assemble(m, sk, zoo::build_pseudo_mesh(sk), zoo::bench::bear_weights(m), opt);
  std::vector<int> handles;
  for (const char* name : {"pelvis", "head_top", "foot.L", "foot.R"})
    handles.push_back(rig.pseudo_mesh().joint_vertex[sk.find(name)]);
  rig.set_handles(handles);
  const zoo::Points rest = rig.handle_positions();
  zoo::Points targets = rest;
  rig.pose(targets);  // builds the refiner
  int frame = 0;
  double arap = 0, skin = 0;
  for (auto _ : state) {
    const double t = 0.1 * frame++;
    targets.row(1) = rest.row(1) + Eigen::RowVector3d(0.2 * std::sin(t), 0, 0.1 * std::cos(t));
    const zoo::PoseStats s = rig.pose(targets);
    arap += s.arap_ms, skin += s.skin_ms;
  }
  state.counters["pseudo_arap_ms"] = arap / static_cast<double>(state.iterations());
  state.counters["skin_and_refine_ms"] = skin / static_cast<double>(state.iterations());
  state.counters["vertices"] = static_cast<double>(m.V.rows());
  state.SetLabel("threads=" + std::to_string(threads()));
}
BENCHMARK(BM_RefinedFrame)
    ->ArgName("refine")
    ->Arg(0)
    ->Arg(2)
    ->Arg(4)
    ->Arg(8)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// 90° knee and elbow of the zoo bear (Y-up) and the zoo cow turned to Z-up (tests/support/joint_bend.h):
// LBS, DQS and refined, with the free band (SurfaceRefineOptions::band, in limb radii; 0: no band, the
// weights alone decide) and the iterations as arguments.
void BM_JointBendQuality(benchmark::State& state) {
  static std::map<int, zoo::Rig> rigs;
  const auto animal = static_cast<zoo::test::BendAnimal>(state.range(0));
  auto it = rigs.find(static_cast<int>(state.range(0)));
  if (it == rigs.end()) it = rigs.emplace(static_cast<int>(state.range(0)), zoo::test::bend_rig(animal)).first;
  const zoo::Rig& rig = it->second;
  const char* joint = state.range(1) ? "upperarm.L" : "thigh.L";
  const auto bend = zoo::test::bend_joint(rig.skeleton(), rig.skeleton().find(joint), M_PI / 2);
  zoo::test::BendComparison c;
  zoo::SurfaceRefineOptions ro;
  ro.band = state.range(2) ? static_cast<double>(state.range(2)) / 100.0 : std::numeric_limits<double>::infinity();
  ro.dominant_weight = static_cast<double>(state.range(4)) / 100.0;
  if (state.range(5)) ro.arap.energy = zoo::ArapEnergy::Spokes;
  for (auto _ : state)
    c = zoo::test::compare_bend(rig.surface(), rig.weights(), bend, static_cast<int>(state.range(3)), ro);
  for (auto [name, q] : {std::pair{"lbs", c.lbs}, std::pair{"dqs", c.dqs}, std::pair{"refined", c.refined},
                         std::pair{"dqsref", c.dqs_refined}}) {
    state.counters[std::string(name) + "_volume"] = q.volume_ratio;
    state.counters[std::string(name) + "_distortion"] = q.joint_distortion;
    state.counters[std::string(name) + "_intersections"] = q.self_intersections;
  }
  state.counters["free"] = c.free_vertices;
  state.SetLabel(std::string(zoo::test::bend_animal_name(animal)) + " " + joint +
                 (state.range(1) ? " (elbow)" : " (knee)"));
  // ZOO_WRITE_BEND_DIR=DIR: the three surfaces as DIR/ANIMAL_{knee,elbow}_{lbs,dqs,refined}.obj (README's
  // pictures), for the default options.
  if (const char* dir = std::getenv("ZOO_WRITE_BEND_DIR");
      dir && state.range(2) == 0 && state.range(3) == 50 && state.range(4) == 95) {
    const std::string base = std::string(dir) + "/" +
                             (state.range(0) == 0   ? "bear"
                              : state.range(0) == 1 ? "cow"
                                                    : "elephant") +
                             "_" + (state.range(1) ? "elbow" : "knee");
    zoo::write_mesh(base + "_lbs.obj", {c.lbs_surface, rig.surface().F});
    zoo::write_mesh(base + "_dqs.obj", {c.dqs_surface, rig.surface().F});
    zoo::write_mesh(base + "_refined.obj", {c.refined_surface, rig.surface().F});
  }
}
BENCHMARK(BM_JointBendQuality)
    ->ArgNames({"animal", "elbow", "band%", "iterations", "dominant%", "spokes"})
    ->ArgsProduct({{0, 1, 2}, {0, 1}, {0, 10}, {50}, {95, 80}, {0}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
