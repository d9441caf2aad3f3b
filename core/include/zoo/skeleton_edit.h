#pragma once
// Editing a skeleton by hand: the operations of the editor's skeleton edit mode as pure functions.
//
// Each takes a skeleton and returns the edited copy (a Skeleton validates itself: one root, no cycle, unique
// names), so the editor wraps every edit in one undo step and the CLI and tests call the same code. Joint
// indices stay those of the input for every joint that survives; a new joint is appended at the end. Where a
// joint is removed the later indices shift down by one (remap_after_removal says where each went).
//
// Mirror editing (animals are left/right symmetric): names follow the project's convention, a ".L" / ".R"
// suffix (mirror_name in symmetry.h), ".L" being the animal's own left (up × forward). The twin of a joint
// is found by name first, then geometrically (mirror_joint_map).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "zoo/skeleton.h"
#include "zoo/symmetry.h"

namespace zoo {

/// `base` if no joint has that name, else base + "." + 2, 3, ... (the suffix goes before a side suffix:
/// "leg.L" → "leg.2.L"), never an empty name or one with white space (those become "joint").
std::string unique_joint_name(const Skeleton* skeleton, std::string_view base);

/// A skeleton of one joint (no bone yet): the first click on a bare mesh.
Skeleton skeleton_with_root(const Vec3& position, std::string_view name = "root");

/// Appends a child of `parent` at `position` named unique_joint_name(name). Throws InvalidInput (bad parent,
/// non-finite position).
Skeleton add_child_joint(const Skeleton& skeleton, int parent, const Vec3& position, std::string_view name);

/// Inserts a joint in the middle of the bone ending at `child` (at fraction `t` from the parent, in (0, 1)):
/// the new joint (appended, named after the child: "<child>.mid") becomes the child's parent. Throws
/// InvalidInput for the root (no bone ends there) or t outside (0, 1).
Skeleton subdivide_bone(const Skeleton& skeleton, int child, double t = 0.5);

/// Removes `joint`; its children go to its parent. The root may be dissolved when it has exactly one child
/// (which becomes the root). Throws InvalidInput when that is impossible (a root with several children, the
/// last joint).
Skeleton dissolve_joint(const Skeleton& skeleton, int joint);

/// Removes `joint` and all its descendants. Throws InvalidInput for the root (that is the whole skeleton).
Skeleton delete_subtree(const Skeleton& skeleton, int joint);

/// The joints removed by delete_subtree(skeleton, joint): joint and its descendants, ascending.
std::vector<int> subtree_of(const Skeleton& skeleton, int joint);

/// Index map after removing the (ascending, distinct) `removed` joints: old index → new index, -1 for removed.
std::vector<int> remap_after_removal(int joint_count, const std::vector<int>& removed);

/// Which side of a skeleton is the source of Symmetrize.
enum class MirrorSource { Auto, Left, Right };

struct SymmetrizeReport {
  int created = 0;  ///< twins that did not exist
  int moved = 0;    ///< existing twins placed at the mirror image
  int centred = 0;  ///< joints without a side put onto the plane (only with centre_unsided)
  std::string message;
};

/// Skeleton ▸ Symmetrize: the side `source` (Auto: the side with more joints, left on a tie) is mirrored across
/// `plane` onto the other: a missing twin is created (named by mirror_name, parented to the twin of the
/// source joint's parent, or the parent itself when that has no side), an existing twin moves to the mirror
/// image. `centre_unsided`: joints without a side suffix are projected onto the plane. Joint indices of the
/// input are kept; created joints are appended. Throws InvalidInput when there is no sided joint.
Skeleton symmetrize(const Skeleton& skeleton, const SymmetryPlane& plane, MirrorSource source = MirrorSource::Auto,
                    bool centre_unsided = false, SymmetrizeReport* report = nullptr);

/// The side name a new joint at `position` gets in mirror editing: ".L" when it lies on the left side of the
/// plane, ".R" on the right, "" within `tolerance` of the plane. `left` is the direction of the animal's own
/// left (up × forward); its sign decides which half of the plane is left.
std::string side_suffix_at(const SymmetryPlane& plane, const Vec3& left, const Vec3& position, double tolerance);

/// The direction of the animal's left implied by the skeleton's own labels (mean of (p(.L) − p(.R)) over the
/// twin pairs, projected on the plane normal), or nullopt when the skeleton has no labelled pair.
std::optional<Vec3> left_from_labels(const Skeleton& skeleton, const SymmetryPlane& plane);

}  // namespace zoo
