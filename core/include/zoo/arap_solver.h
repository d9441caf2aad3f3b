#pragma once
// As-Rigid-As-Possible deformation (Sorkine & Alexa 2007; spokes-and-rims energy of Chao et al. 2010),
// in the libigl spirit: precompute once per constrained set, then solve many times, cheaply.
//
//   ArapSolver arap;
//   arap.precompute(V, F, handles);          // weights, adjacency, sparse Cholesky of the free block
//   Points P = V;                            // initial guess (e.g. the previous pose: warm start)
//   ArapSolveStats s = arap.solve(targets, P, 10);
//
// Energies (p rest, p' deformed, e_ij = p_i − p_j, R_i ∈ SO(3) one per vertex):
//   spokes:           E = Σ_i Σ_{j∈N(i)} w_ij ‖e'_ij − R_i e_ij‖²,           w_ij = ½(cot α_ij + cot β_ij)
//   spokes-and-rims:  E = Σ_i Σ_{t∋i} Σ_{(j,k)∈t} c^t_jk ‖e'_jk − R_i e_jk‖², c^t_jk = ½ cot(angle of t opposite jk)
// Both are minimised by flip-flop: the local step fits every R_i exactly (the rotation maximising ⟨R, M_i⟩,
// M_i = Σ w e' eᵀ, warm-started from the previous R_i), the global step solves L p' = b for the free
// vertices with the constrained rows moved to the right-hand side. L is the (clamped) cotangent Laplacian
// of exactly the weights in the energy, so neither step can raise E: the energy never increases.
//
// Weights (see docs/arap.md): WeightPolicy::Auto (the default) keeps spokes-and-rims' signed cotangents
// (CGAL's weights): its energy is per triangle the linear-FEM Dirichlet energy of the deviation from a
// rotation, >= 0 for any positions even with obtuse triangles, and L_ff is positive definite (cotangent.h
// keeps slivers' stiffness positive semi-definite). Spokes get the relative floor (WeightPolicy::Clamped):
// a negative weight on a one-ring edge rewards stretching it, and on meshes with many obtuse triangles
// (zoo cow ~14%, the original's bear 16%) raw spokes prefer folded, flipped configurations.
//
// Threads: the local step and the right-hand side run in parallel (OpenMP) on meshes above a few thousand
// vertices; the three back-substitutions run fused in one pass over the Cholesky factor.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "zoo/cotangent.h"
#include "zoo/mesh.h"

namespace zoo {

enum class ArapEnergy {
  Spokes,         ///< Sorkine & Alexa 2007: one rotation per vertex over its one-ring edges
  SpokesAndRims,  ///< Chao et al. 2010: one rotation per vertex over all edges of its incident triangles
};

struct ArapOptions {
  ArapEnergy energy = ArapEnergy::SpokesAndRims;
  /// Auto (default): raw signed cotangents for spokes-and-rims (CGAL's weights; its energy stays >= 0 per
  /// triangle), clamped for spokes (raw spokes can flip triangles). options() reports the resolved policy.
  WeightPolicy weights = WeightPolicy::Auto;
  /// Meshes with at least this many vertices use both cores for the local step and the right-hand side.
  int parallel_threshold = 4000;
  /// The rotations of a solve's first global step. false (default, as CGAL's Surface_mesh_deformation): the
  /// rotations kept from the previous solve — identity after precompute() or reset_rotations(), so a solve
  /// from rest starts with the rest shape's rotations and the handles' displacement spreads smoothly.
  /// true: rotations fitted to the initial guess first (one more local step); right when the guess is
  /// already a good deformation and the kept rotations are not its own (surface refinement of a skinned
  /// pose, surface_refine.h).
  bool fit_initial_rotations = false;
};

/// ArapOptions with fit_initial_rotations: for solvers warm-started from a pose (the rig's pseudo mesh, the
/// surface refinement).
inline ArapOptions arap_options_fit_first() {
  ArapOptions o;
  o.fit_initial_rotations = true;
  return o;
}

struct ArapSolveStats {
  int iterations = 0;           ///< global steps done
  std::vector<double> energy;   ///< E before the first global step, then after each: iterations + 1 values
  double ms_total = 0;          ///< wall time of solve()
  double ms_per_iteration = 0;  ///< ms_total / iterations (0 if no iteration)
  double ms_global = 0;         ///< of ms_total: the global steps (right-hand side and back-substitution)
  double ms_local = 0;          ///< of ms_total: the local steps after them (rotation fits and energy)
  bool converged = false;       ///< stopped because the relative energy decrease fell below the tolerance
};

class ArapSolver {
 public:
  ArapSolver();
  ~ArapSolver();
  ArapSolver(ArapSolver&&) noexcept;
  ArapSolver& operator=(ArapSolver&&) noexcept;

  /// Builds the weights and adjacency, and factors the free block of L.
  /// @param[in] V            #V by 3 rest positions (finite)
  /// @param[in] F            #F by 3 triangles (indices into V; non-manifold edges allowed)
  /// @param[in] constrained  #C distinct vertex indices whose positions solve() prescribes (#C >= 1)
  /// @param[in] options      energy and weight policy
  /// Vertices of a connected component without any constrained vertex are held at their initial-guess
  /// position (the problem is otherwise singular there); held_vertices() lists them.
  /// Throws InvalidInput naming the fault (non-finite vertex, bad index, duplicate or no constraint).
  void precompute(const Points& V, const Triangles& F, const std::vector<int>& constrained,
                  const ArapOptions& options = {});

  /// Changes the constrained set, keeping weights and adjacency: only the factorisation is redone.
  void set_constrained(const std::vector<int>& constrained);

  /// Soft constraints: the energy gains Σ_i λ_i |p_i − q_i|² over the free vertices, with λ_i = s_i · L_ii
  /// (s_i = 1 pulls vertex i towards q_i as hard as all its edges together hold it to its neighbours).
  /// `s`: #V finite weights >= 0 (all zero or empty: none). The weights enter the factorisation (refactors,
  /// as set_constrained); the targets (set_soft_targets) may change every solve without refactoring.
  /// Throws InvalidInput on a wrong size or a negative / non-finite weight.
  void set_soft_weights(const std::vector<double>& s);
  /// The soft constraints' targets q: #V by 3, finite (the rest positions until set).
  void set_soft_targets(const Points& Q);

  /// Runs flip-flop iterations.
  /// @param[in]     targets        #C by 3 positions of the constrained vertices, in the order given to precompute
  /// @param[in,out] P              #V by 3 initial guess on input (constrained rows are overwritten by the
  ///                               targets), the deformed positions on output
  /// @param[in]     max_iterations global steps at most (>= 0)
  /// @param[in]     tolerance      stop when (E_prev − E) <= tolerance · E_prev (0: run all iterations)
  /// Allocation-free after the first call. Rotations are kept between calls (warm start).
  /// Throws InvalidInput on a non-finite target or initial guess, or on wrong sizes.
  ArapSolveStats solve(const Points& targets, Points& P, int max_iterations = 10, double tolerance = 0.0);

  /// Energy of positions P with their best-fitting rotations, soft constraints included (does not change the
  /// solver's state).
  double energy(const Points& P) const;

  /// Per-vertex rotations of the last solve (#V, identity before the first).
  const std::vector<Eigen::Matrix3d>& rotations() const;
  /// Forget the warm start: rotations back to identity.
  void reset_rotations();
  /// The quaternions the next local step starts its rotation fits from (with rotations(): the whole warm start
  /// a later solve() continues from besides the positions).
  const std::vector<Eigen::Quaterniond>& rotation_quaternions() const;
  /// Restores a warm start saved from rotations() and rotation_quaternions() (#V each; InvalidInput otherwise).
  void set_rotations(const std::vector<Eigen::Matrix3d>& R, const std::vector<Eigen::Quaterniond>& Q);

  int vertex_count() const;
  const std::vector<int>& constrained() const;
  const std::vector<int>& held_vertices() const;
  double precompute_ms() const;  ///< time of the last precompute / set_constrained
  long factor_nonzeros() const;  ///< strictly-lower non-zeros of the Cholesky factor (fill-in diagnostic)
  const ArapOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Fits the rotation R ∈ SO(3) maximising ⟨R, M⟩_F = tr(Rᵀ M) (det R = +1 always), starting from R.
/// Warm-started Newton ascent on SO(3) (Müller et al. 2016's step where the Hessian is indefinite) with an
/// exact SVD fallback; exposed for tests.
void fit_rotation(const Eigen::Matrix3d& M, Eigen::Matrix3d& R);

/// The same for `count` matrices at once, four per SIMD pass (what the solver's local step uses): q[k] is
/// the warm start of M[k] and its result, R[k] the result's matrix. Zero or non-finite M keep their q.
void fit_rotations(int count, const Eigen::Matrix3d* M, Eigen::Quaterniond* q, Eigen::Matrix3d* R);

}  // namespace zoo
