#pragma once
// Automatic skin weights by bone heat: Baran & Popović, "Automatic Rigging and Animation of 3D Characters"
// (SIGGRAPH 2007), as implemented in Pinocchio (attachment.cpp) and Blender's "automatic weights".
//
// The weight of bone b is the equilibrium temperature of the surface when bone b is held at 1 and every
// other bone at 0, each vertex exchanging heat with its nearest visible bone:
//
//     (−Δ + H) w_b = H p_b
//
//   H      diagonal, H_ii = c / d_i², d_i the distance from vertex i to the nearest bone segment VISIBLE
//          from i, c = BoneHeatOptions::heat_constant; H_ii = 0 where no bone is visible. d_i is clamped
//          below at 1e-4 of the bounding-box diagonal.
//   p_b(i) 1/k if bone b is one of the k visible bones nearest to vertex i (ties within a relative 1e-5
//          share), else 0. So Σ_b p_b = 1 wherever H_ii > 0 and, since Δ1 = 0, Σ_b w_b = 1 exactly.
//   Δ      the discrete Laplacian exactly as Pinocchio (attachment.cpp) builds it, so that c = 1 gives
//          Pinocchio's weights (the original prototype's attachment.out came from Pinocchio):
//            (Δw)_i = D_i Σ_j (cot α_ij + cot β_ij)(w_j − w_i),  D_i = 1 / Σ_{t∋i} 2·area(t) = 1 / (6 A_i)
//          with A_i the barycentric vertex area (one third of the incident triangle areas). Pinocchio's D_i
//          is the inverse of the sum of |cross products| over the vertex's fan: one third of the
//          Laplace–Beltrami operator's 1/(2 A_i) (Blender's "automatic weights" uses one half of it, i.e.
//          c = 1 in Blender is c = 2/3 here).
//
// Symmetric form that is factored. With L the symmetric PSD cotangent Laplacian of cotangent.h
// (L_ij = −½(cot α_ij + cot β_ij), L_ii = −Σ_j L_ij), −Δ = D·2L; multiplying the system by 1/(2D) gives
//
//     (L + 3 M H) w_b = 3 M H p_b,      M = diag(A_i),
//
// factored once (Eigen SimplicialLDLT, AMD ordering); then one back-substitution per bone, done four bones
// per pass over the factor, the passes OpenMP-parallel.
// In terms of the continuous operator (−Δ_LB = M⁻¹L) this is −Δ_LB w + 3H w = 3H p: Pinocchio's c = 1 is a
// heat constant of 3 for the Laplace–Beltrami operator.
//
// Visibility: bone b is visible from vertex i when the segment from the vertex to its closest point on b
// does not pierce the mesh. Tested with Embree 3 (rtcOccluded1 against all mesh triangles; the triangles
// around vertex i are ignored, the segment starts 1e-5·diagonal away from the vertex and stops the same
// distance short of the bone).
//
// Then each vertex's weights are clipped to [0, 1], weights below min_weight dropped, the K = influences
// largest kept and renormalised to sum to 1 (skin_weights_from_dense).
//
// Robustness rules (real meshes have holes, several components, genus, degenerate triangles), so that
// every vertex gets valid weights and no NaN ever comes out:
//   1. A vertex that sees no bone gets H_ii = 0: its weights come from its neighbours by diffusion
//      (as in Pinocchio), provided its connected component has some vertex that sees a bone.
//   2. Islands (connected components: vertices joined by triangles) weighted by distance. All vertices of
//      such an island take H_ii and p from their nearest bones by distance, ignoring visibility, so every
//      island is weighted from the bones nearest to it:
//      a. an island in which no vertex sees any bone (its block of the system would be singular). Isolated
//         vertices (in no triangle) are such islands: they get weight 1 on their nearest bone.
//      b. a loose part: when the mesh has several islands and some island holds a bone (a bone sample at
//         1/4, 1/2 or 3/4 of its length has a generalised winding number |w| >= 1/2 with respect to the
//         island, robust to holes), an island that holds no bone (floating eyes, a detached horn, teeth or a
//         tongue inside the head) is weighted by distance: by visibility it would take whatever bone a few of
//         its vertices see through a gap, or none. Islands holding bones (the body; separate closed parts
//         for the legs of a low-poly model) are weighted by visibility as usual.
//      c. a bone that no vertex sees (hidden behind internal faces) would get no weight: the vertices that
//         have it among their nearest bones by distance take their heat from those bones by distance.
//      BoneHeatStats lists the islands and bones so handled, and its `message` says what was done.
//   3. Degenerate triangles and slivers with an angle whose cotangent cotangent.h would clamp (|cot| >=
//      kMaxCot, an angle under ~0.006°) are left out of the Laplacian (their element matrix is not positive
//      semi-definite and they have no area to diffuse over) and out of the connectivity of rule 2; they
//      still block visibility. Vertex areas are floored at 1e-10 of the mean vertex area, so a vertex
//      whose triangles are all degenerate still anchors its own row (by rule 2 if it sees no bone).
//   4. If the factorisation fails or a solve gives a non-finite value, the system is rebuilt with the
//      clamped cotangent weights (WeightPolicy::Clamped, an M-matrix) and solved again.
//   5. A vertex whose clipped weights are all below min_weight (or still non-finite) gets weight 1 on its
//      nearest visible bone, or its nearest bone by distance if it sees none.
// Bones of zero length (parent and child joint at one point) are treated as points.
#include <string>
#include <vector>

#include "zoo/mesh.h"
#include "zoo/progress.h"
#include "zoo/skeleton.h"
#include "zoo/skin_weights.h"

namespace zoo {

struct BoneHeatOptions {
  /// K: influences kept per vertex, 1..kMaxInfluences.
  int influences = 4;
  /// Weights below this (after clipping to [0, 1]) are dropped before renormalising, in [0, 1).
  double min_weight = 0.01;
  /// c in H_ii = c / d_i² (> 0), in Pinocchio's normalisation of Δ (see above): 1 as in Pinocchio. Larger
  /// values give sharper transitions at the joints, smaller ones smoother.
  double heat_constant = 1.0;
  /// Test bone visibility with Embree. false: every bone counts as visible (nearest bone by distance).
  bool visibility = true;
};

/// An island weighted from its nearest bones by distance (rule 2).
struct BoneHeatIsland {
  int vertices = 0;
  bool sees_bone = false;          ///< false: rule 2a (no vertex sees a bone)
  bool holds_bone = false;         ///< false with sees_bone: rule 2b (a loose part)
  std::vector<int> nearest_bones;  ///< up to 3 bones its vertices are nearest to, most vertices first
};

/// What compute_bone_heat_weights did (for --stats, logs and tests).
struct BoneHeatStats {
  int vertices = 0;
  int bones = 0;
  int components = 0;                   ///< connected components (isolated vertices count; rule 3 triangles don't join)
  int degenerate_triangles = 0;         ///< triangles left out of the Laplacian (rule 3)
  int vertices_seeing_no_bone = 0;      ///< rule 1
  int fallback_components = 0;          ///< components handled by rule 2
  int fallback_component_vertices = 0;  ///< vertices in those components
  int fallback_vertices = 0;            ///< vertices handled by rule 5
  int loose_islands = 0;                ///< islands handled by rule 2b (also counted in fallback_components)
  std::vector<BoneHeatIsland> islands_by_distance;  ///< rules 2a and 2b, in island order
  std::vector<int> bones_seen_by_none;              ///< rule 2c
  std::vector<int> unweighted_bones;  ///< bones with no weight on any vertex in the result (every vertex is
                                      ///< nearer to other bones, or their weight fell below min_weight / top K)
  std::string message;                ///< one paragraph naming what rules 2, 4 and 5 did; empty if nothing
  bool clamped_laplacian = false;     ///< rule 4 was needed
  bool visibility_tested = false;     ///< Embree was used (false if disabled or Embree failed to start)
  long long visibility_rays = 0;      ///< segment tests cast
  double seconds_visibility = 0;      ///< distances + visibility
  double seconds_factor = 0;          ///< assembly + factorisation
  double seconds_solve = 0;           ///< all back-substitutions
  double seconds_total = 0;
};

/// Bone-heat skin weights.
/// @param[in]  mesh      #V by 3 positions, #F by 3 triangles (validated with validate_mesh)
/// @param[in]  skeleton  at least one bone, in mesh coordinates; bones numbered as in skeleton.h
/// @param[in]  options   see BoneHeatOptions
/// @param[in]  progress  called on the calling thread with stages "visibility" (every 16k vertices),
///                       "factorising", "bone b/B" (after each round of solves: 4 bones per thread) and
///                       "done"; returning false cancels (throws Cancelled at that point)
/// @param[out] stats     optional: counts and timings
/// @return #V by K weights satisfying validate_skin_weights(w, #V, skeleton.bone_count())
/// Throws InvalidInput for an invalid mesh, a skeleton without bones or options out of range;
/// Cancelled if progress asked to stop.
/// The message of `stats` (as stored in BoneHeatStats::message): islands weighted by distance with their
/// bones, hidden bones, bones left without weight, the clamped Laplacian and one-hot vertices, by name.
std::string bone_heat_message(const BoneHeatStats& stats, const Skeleton& skeleton);

SkinWeights compute_bone_heat_weights(const Mesh& mesh, const Skeleton& skeleton, const BoneHeatOptions& options = {},
                                      const ProgressCallback& progress = {}, BoneHeatStats* stats = nullptr);

}  // namespace zoo
