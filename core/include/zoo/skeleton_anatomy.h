#pragma once
// The body plan of a quadruped skeleton: which chains are the four legs (front/hind, left/right), the spine
// between the two girdles, the neck/head chain and the tail. Used by the gait generator (gait.h) and by
// anything that needs to know "which joint is the left hind foot" without trusting the names.
//
//   BodyPlan plan = identify_body_plan(skeleton, up_direction(project.up));
//   const Leg& lh = plan.leg(LegId::LeftHind);   // lh.joints: hip ... foot end
//
// Method (docs/gaits.md, "Legs from the skeleton"):
//   1. Leaf chains: from each leaf up to (not including) the nearest joint with several children (or the root).
//      A leg is such a chain of at least two joints: girdle joint (hip / shoulder) ... foot end.
//   2. Legs by name when the project's convention (examples/zoo/skeletons.md) or a common variant marks
//      exactly two front chains (shoulder, upperarm, forearm, hand, finger, arm, ...) and two hind chains
//      (pelvis.L, thigh, shin, foot, toe, hip, ...). Otherwise geometrically: among the eight chains whose ends
//      are lowest (along up), the four that form two mirror-symmetric pairs (equal lengths, ends at equal
//      heights, both pairs across one plane, pair members branching near each other), lowest first.
//   3. The two girdles (where each pair branches off) and the spine path between them; beyond each girdle the
//      end subtree: the head end and the tail end. Which pair is in front: the names if they say so, else votes
//      of the end subtrees (joint names such as head/neck/snout vs tail, branching (ears, jaw, trunk), height)
//      and of the feet (toes point forward).
//   4. Forward: the horizontal direction from the hind to the fore girdle; if that is mostly vertical (a
//      sitting animal), the horizontal perpendicular to the pairs' left-right axis whose sign the head, the tail
//      and the toes vote for. left = up × forward (the animal's own left, as in the naming convention).
//   5. Left/right of each pair from the geometry. A side named .L/.R (or _L, Left, ...) that contradicts the
//      geometry is corrected and reported in BodyPlan::notes.
// Everything is in the skeleton's coordinates and works for any up direction (Y-up, Z-up, ...).
#include <array>
#include <string>
#include <vector>

#include "zoo/mesh.h"
#include "zoo/skeleton.h"

namespace zoo {

/// The four legs, in the order of a lateral-sequence walk's footfalls.
enum class LegId { LeftHind = 0, LeftFore = 1, RightHind = 2, RightFore = 3 };

/// "LH", "LF", "RH", "RF".
const char* leg_short_name(LegId leg);
/// "left hind", "left fore", ...
const char* leg_long_name(LegId leg);

struct Leg {
  std::vector<int> joints;  ///< girdle joint (hip / shoulder) first, foot end last (at least 2 joints)
  bool fore = false;
  bool left = false;
  double length = 0;  ///< sum of the bone lengths from joints.front() to joints.back()
  int foot() const { return joints.back(); }
  int girdle_joint() const { return joints.front(); }
};

struct BodyPlan {
  Vec3 up = Vec3::UnitY();       ///< unit
  Vec3 forward = Vec3::UnitX();  ///< unit, perpendicular to up: towards the head
  Vec3 left = -Vec3::UnitZ();    ///< unit: up × forward
  std::array<Leg, 4> legs;       ///< indexed by LegId
  int hind_girdle = -1;          ///< spine joint where the hind legs branch off (e.g. `pelvis`)
  int fore_girdle = -1;          ///< spine joint where the fore legs branch off (e.g. `chest`)
  std::vector<int> spine;        ///< hind_girdle ... fore_girdle (the tree path)
  std::vector<int> head_chain;   ///< beyond the fore girdle to the head end (neck ... snout); may be empty
  int head = -1;                 ///< the head joint (in head_chain), -1 without a head chain
  std::vector<int> tail_chain;   ///< beyond the hind girdle to the tail tip; may be empty
  bool legs_from_names = false;  ///< legs and front/hind came from the joint names (else geometry)
  /// Decisions and corrections, one sentence each (e.g. "leg 'shoulder.R' ... is on the animal's left ...").
  std::vector<std::string> notes;

  const Leg& leg(LegId id) const { return legs[static_cast<size_t>(id)]; }
  Leg& leg(LegId id) { return legs[static_cast<size_t>(id)]; }
};

/// The up direction of a project's up axis (+Y or +Z).
Vec3 up_direction(UpAxis up);

/// Identifies the body plan (see the header comment).
/// @param[in] skeleton  any skeleton
/// @param[in] up        the up direction (need not be unit; finite, non-zero)
/// @throws InvalidInput naming the fault: a zero/non-finite up; fewer than four leg chains (the message lists
///         the chains found); no two mirror-symmetric pairs among them.
BodyPlan identify_body_plan(const Skeleton& skeleton, const Vec3& up);

/// Splits a joint name into its side and the rest: "thigh.L" -> ('L', "thigh"), "Left_Hand" -> ('L', "hand"),
/// "spine.001" -> (0, "spine"). Recognised: suffixes .L .R _L _R -L -R (either case), prefixes/suffixes
/// left/right (any case, with or without a separator). The rest is lower case without trailing digits or
/// separators.
std::pair<char, std::string> split_side(const std::string& name);

}  // namespace zoo
