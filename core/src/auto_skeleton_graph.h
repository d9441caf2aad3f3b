#pragma once
// The automatic skeleton's analysis of a curve skeleton (internal to core): a tree, its terminal branches and
// the quadruped body plan found on it (auto_skeleton.h describes the method).
#include <optional>
#include <string>
#include <vector>

#include "zoo/curve_skeleton.h"
#include "zoo/symmetry.h"

namespace zoo::detail {

/// The curve skeleton as a tree: cycles cut at their thinnest edge (a maximum spanning tree by radius),
/// only the largest connected piece kept, short terminal spurs pruned.
struct SkeletonTree {
  Points nodes;
  std::vector<double> radius;
  std::vector<std::vector<int>> adj;
  int node_count() const { return static_cast<int>(nodes.rows()); }
  /// Tree path from a to b (both included).
  std::vector<int> path(int a, int b) const;
  /// Arc length of a node path.
  double length(const std::vector<int>& path) const;
};

/// `spur_factor`: a terminal branch shorter than spur_factor × the radius where it attaches is pruned.
SkeletonTree make_tree(const CurveSkeleton& cs, double spur_factor);

/// A path from a junction (or any inner node) to a leaf.
struct Branch {
  std::vector<int> nodes;  ///< attach node first, leaf last
  double length = 0;
};

/// Every terminal branch: from each leaf up to the first node of degree >= 3.
std::vector<Branch> terminal_branches(const SkeletonTree& tree);

/// A limb is longer than it is thick: the branch's length is at least its diameter (twice the median radius
/// of its nodes beyond the attach node). A bump of a thick part (the lumps of a head, a face mask's folds)
/// is not. `stubs`: the length counts the tip's radius as well (how far the protrusion reaches beyond the
/// flow's tip, which the flow pulls back from the surface by about that radius): short thick legs (ball feet,
/// a pig's trotters) pass; tried only where no body plan is found without it.
bool limb_like(const SkeletonTree& tree, const Branch& branch, bool stubs = false);

/// Limbs that end in toes (claws, hooves split in two): where only terminal branches that are not limb-like
/// and point down (along `down`) leave a junction, besides the one way back to the body, the path from the
/// body's junction through it to the lowest toe's tip, as one branch (attach node first).
std::vector<Branch> limbs_with_toes(const SkeletonTree& tree, const std::vector<Branch>& branches, const Vec3& down);

struct Leg {
  Branch path;      ///< girdle node (on the spine) first, foot last
  double stem = 0;  ///< arc length from the girdle to where the leg's own branch begins
  bool left = false;
  bool stub = false;  ///< of a plan found only with `stubs` (short thick legs): its end is its lowest part
};

struct BodyPlan {
  int hind_girdle = -1, front_girdle = -1;  ///< spine nodes where the leg pairs attach
  std::vector<int> spine;                   ///< tree path hind girdle → front girdle
  std::vector<int> head;                    ///< front girdle → head tip (the longest way on), girdle first
  std::vector<int> tail;                    ///< hind girdle → tail tip, girdle first (may be just the girdle)
  Leg legs[4];                              ///< hind left, hind right, front left, front right
  std::vector<Branch> head_branches;        ///< other terminal branches attached to the head path
  Vec3 down = Vec3::Zero(), forward = Vec3::Zero();
  double score = 0;  ///< how well the legs point along `down` (mean cosine), [-1, 1]
  std::string note;  ///< what decided the head end
};

/// The quadruped body plan for a trial `down` direction, or nullopt (with the reason in *why): the two
/// symmetric pairs of terminal branches whose feet lie lowest along down, on two different girdles.
/// `forward_hint` (non-zero) decides the head end; otherwise the end with the thicker distal part and more
/// side branches is the head. `stubs`: limbs as limb_like(..., true) judges them.
std::optional<BodyPlan> find_body_plan(const SkeletonTree& tree, const std::vector<Branch>& branches,
                                       const SymmetryPlane& plane, const Vec3& down, const Vec3& forward_hint,
                                       std::string* why, bool stubs = false);

}  // namespace zoo::detail
