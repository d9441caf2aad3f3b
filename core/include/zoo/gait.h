#pragma once
// Quadruped gaits generated from a labelled skeleton, as ordinary animation keys (docs/gaits.md).
//
//   BodyPlan plan = identify_body_plan(skeleton, up_direction(UpAxis::Y));
//   GaitOptions o;  o.gait = Gait::Trot;  o.cycles = 2;
//   AnimationClip clip = generate_gait(skeleton, plan, o);   // keys of feet, girdles, head, tail tip
//
// Each gait is Hildebrand's description: a duty factor (the fraction of the stride a foot is on the ground) and
// per-leg footfall phases (the fraction of the stride by which each foot's touch-down follows the left hind's).
// One phase drives everything: each foot is planted during stance (with root motion fixed in world space; in
// place it slides back at body speed) and follows an arc during swing (lift from the leg's reach); each girdle
// (pelvis, chest) travels forward and bobs so that it stays within reach of its planted feet (the pitch follows
// from the two girdles bobbing differently); the head counters the chest's bob; the tail tip follows the pelvis
// with a lag and sways once per stride. Keys are written for the foot end and the joint above it (so the foot
// keeps its rest orientation), the two girdle joints, the head and the tail tip; ARAP on the pseudo mesh poses
// the rest of the body (knees, spine, neck, tail) between them.
//
// The clip loops: frame first_frame + cycles·N continues into frame first_frame (N frames per cycle), equal up
// to the forward shift stride·cycles with root motion. Keys extend up to one cycle beyond both ends of the
// clip's range so that the smooth (Catmull-Rom) segments inside it are exactly periodic.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "zoo/animation.h"
#include "zoo/skeleton.h"
#include "zoo/skeleton_anatomy.h"

namespace zoo {

struct Project;

enum class Gait { Walk, Amble, Trot, Pace, Canter, Gallop, Bound };

/// A gait as in docs/gaits.md's table.
struct GaitPattern {
  Gait gait;
  const char* name;                ///< "walk", ...
  double duty;                     ///< fraction of the stride each foot is on the ground
  std::array<double, 4> footfall;  ///< touch-down phase per leg (LegId order LH, LF, RH, RF), in [0, 1)
  double froude;                   ///< default speed: v = sqrt(froude · g · leg reach) (dynamic similarity)
  double lift;                     ///< swing lift height / leg reach
  bool symmetrical;                ///< left and right half a stride apart (Hildebrand's symmetrical gaits)
};

const GaitPattern& gait_pattern(Gait gait);
/// Every gait, in the order of the enum.
const std::vector<Gait>& all_gaits();
/// "walk" ... "bound" (case-insensitive); InvalidInput listing the gaits otherwise.
Gait parse_gait(std::string_view name);

struct GaitOptions {
  Gait gait = Gait::Walk;
  int cycles = 1;              ///< strides in the clip, >= 1
  double stride = 0;           ///< stride length in mesh units (one full cycle); 0: from the leg reach
  double speed = 0;            ///< body speed in mesh units per second; 0: from the gait's Froude number
  double fps = 24;             ///< > 0
  bool in_place = false;       ///< body stays at the origin; stance feet slide back at body speed
  double metres_per_unit = 1;  ///< the mesh unit (for the default speed: gravity is 9.81 m/s²)
  int first_frame = 0;
};

struct GaitReport {
  BodyPlan plan;
  double leg_reach = 0;  ///< mean hip/shoulder-to-foot distance of the standing legs (mesh units)
  double stride = 0;     ///< mesh units
  double speed = 0;      ///< mesh units per second (after rounding the cycle to whole frames)
  int cycle_frames = 0;  ///< N
  double duty = 0;
  std::vector<std::string> keyed_joints;  ///< one track each, in track order
  std::vector<std::string> notes;         ///< the body plan's notes and the generator's warnings
};

/// Generates the gait's keys (see the header comment).
/// @param[in]  skeleton  the rig's skeleton (rest positions)
/// @param[in]  plan      identify_body_plan(skeleton, up)
/// @param[in]  options   validated here (InvalidInput naming the option)
/// @param[out] report    optional
/// @throws InvalidInput (bad options; a cycle of fewer than 4 frames: too fast for the fps)
AnimationClip generate_gait(const Skeleton& skeleton, const BodyPlan& plan, const GaitOptions& options,
                            GaitReport* report = nullptr);

/// Identifies the project's body plan (project.up), generates the gait and stores it as the project's
/// animation; the project's handles become exactly the keyed joints (at rest: other control points would pin
/// the body while it walks; report.notes says how many were dropped). metres_per_unit comes from the project.
/// @throws InvalidInput as identify_body_plan and generate_gait
GaitReport apply_gait(Project& project, GaitOptions options);

}  // namespace zoo
