#pragma once
// The automatic skeleton: from a bare animal mesh to a named skeleton (examples/zoo/skeletons.md convention).
//
// Method:
//   1. The curve skeleton of the mesh (curve_skeleton.h: repair, close holes, simplify, mean curvature flow).
//   2. A tree: cycles cut (genus > 0), short terminal spurs pruned (shorter than `spur_factor` × the local
//      radius), then its terminal branches (leaf → first junction).
//   3. The mesh's left/right symmetry plane (symmetry.h, containing the trial up direction).
//   4. The body plan: two left/right pairs of limb-like terminal branches (longer than their diameter; a limb
//      ending in toes counts as one branch to its lowest toe), mirror images across the plane (opposite sides,
//      about as far from it, similar lengths), whose feet lie lowest along the trial down direction and that
//      attach to two different places (girdles) of one spine. The spine is the tree path between the girdles;
//      beyond each girdle the longest way on is the head/neck or the tail. The head end is the one given by
//      `forward`; else, for an upright body (one pair's feet more than a quarter of the height above the
//      other's), the end beyond the raised pair; else the end whose distal half has the larger median radius,
//      weighted by its side branches (ears, horns, a trunk); other terminal branches on the head path are its
//      side branches (`ear` when they point more up than forward, else `horn`). Left is up × forward.
//   5. Up: the plan is searched with the given up and with the five other signed axes; the legs must point
//      down (mean cosine between girdle → foot and down). When another axis gives legs that point down
//      clearly better (by 0.3 or more), the geometry contradicts the given up: `suggested_up` says which, and
//      that axis is used (the message says so).
//   6. Joints along each path by arc length (the template's joints): hind leg hip `pelvis.L` just out of the
//      girdle, knee `thigh.L` at 40% of the rest, hock `shin.L` at 75%, `foot.L` at the foot; the front leg
//      `shoulder.L` / `upperarm.L` / `forearm.L` / `hand.L` likewise; `pelvis` at the hind girdle, `chest` at
//      the front one, `spine.001`, `spine.002` at thirds between them; `neck` (or `neck.001`...
//      for long necks), `head`, and the distal part beyond the head as `snout` or, when long, `trunk.001`...;
//      `tail.001`... (one per spine length / 4 of tail, up to 8). Every joint is then centred in the cross-
//      section perpendicular to its path (volume_snap.h) and snapped inside if it is not.
//   7. No quadruped body plan (fewer than two limb pairs, e.g. a biped whose arms are too thin for the flow,
//      a snake, a face mask): the message says why, and the skeleton is the fitted template `fallback` (when
//      not given: the biped template for a mesh taller than long with at least two limbs, the quadruped
//      template for one with four limb-like branches, none otherwise). With no template to fall back to,
//      auto_skeleton throws NoBodyPlan.
// A body plan whose front limbs do not reach the ground (their feet higher than 25% of the height above the
// hind feet) is upright: if its hips stand more than half a hind leg's length above the hind feet it stands on
// them, a biped, and gets the biped template (the message says so); else it sits (the sitting bear) and is
// reported as upright with the same names as a quadruped.
// Progress: the curve skeleton reports 0–80%, the analysis and snapping the rest; cancellable (Cancelled).
#include <optional>
#include <string>

#include "zoo/curve_skeleton.h"
#include "zoo/mesh.h"
#include "zoo/progress.h"
#include "zoo/skeleton.h"
#include "zoo/skeleton_template.h"
#include "zoo/symmetry.h"

namespace zoo {

/// No body plan was found and no template applies (the message says why).
class NoBodyPlan : public InvalidInput {
 public:
  using InvalidInput::InvalidInput;
};

struct AutoSkeletonOptions {
  Vec3 up = Vec3::UnitY();                   ///< the given up direction (axis-aligned or not)
  Vec3 forward = Vec3::Zero();               ///< where the head is, if known (zero: decided from the shape)
  bool trust_up = false;                     ///< true: never replace the given up by the geometry's
  std::optional<SkeletonTemplate> fallback;  ///< the template when no body plan is found (default: see above)
  CurveSkeletonOptions curve;                ///< simplification target, flow iterations
  double spur_factor = 0.75;                 ///< terminal branches shorter than this × local radius are noise
};

enum class BodyPlanKind { Quadruped, Upright, Template };

struct AutoSkeletonStats {
  CurveSkeletonStats curve;
  double symmetry_ms = 0, analysis_ms = 0, joints_ms = 0, total_ms = 0;
  int tree_nodes = 0, terminal_branches = 0;
};

struct AutoSkeletonResult {
  Skeleton skeleton;
  BodyPlanKind kind = BodyPlanKind::Template;
  std::string message;               ///< what was found (or why not), for the user
  Vec3 up = Vec3::UnitY();           ///< the up used
  Vec3 forward = Vec3::UnitX();      ///< the head direction found (or given)
  std::optional<Vec3> suggested_up;  ///< set when the geometry contradicts the given up (then also `up`)
  SymmetryPlane symmetry;
  int legs = 0;              ///< limbs found on the curve skeleton (4 for a body plan)
  double leg_alignment = 0;  ///< mean cosine of the legs with down
  AutoSkeletonStats stats;
};

/// The automatic skeleton of `mesh` (see the top of this file). Throws InvalidInput (bad mesh or options),
/// NoBodyPlan, Cancelled.
AutoSkeletonResult auto_skeleton(const Mesh& mesh, const AutoSkeletonOptions& options = {},
                                 const ProgressCallback& progress = {});

/// "quadruped", "upright", "template".
const char* body_plan_name(BodyPlanKind kind);

/// A signed axis' name for messages and the CLI: "+x", "-y", ...; for a non-axis direction "(x, y, z)".
std::string axis_name(const Vec3& direction);

}  // namespace zoo
