#pragma once
// A skeleton: named joints with rest positions and one parent each (the root has none).
// Bones go from a joint to each of its children; bone b is identified by its child joint,
// and bones are numbered in joint order, skipping the root (Pinocchio's "sequence of bone formation"
// for skeletons whose root is joint 0).
#include <string>
#include <string_view>
#include <vector>

#include "zoo/mesh.h"

namespace zoo {

struct Joint {
  std::string name;
  Vec3 position = Vec3::Zero();                   ///< rest position, in mesh coordinates
  int parent = -1;                                ///< index into Skeleton::joints(), -1 for the root
  bool operator==(const Joint&) const = default;  ///< name, position (bit for bit) and parent
};

struct Bone {
  int parent_joint = -1;  ///< where the bone starts
  int child_joint = -1;   ///< where the bone ends; identifies the bone
};

class Skeleton {
 public:
  Skeleton() = default;
  /// Validates and takes the joints. Throws InvalidInput naming the fault: no joint, no root or a second
  /// root, parent index out of range, cycle, duplicate or empty name, non-finite position.
  explicit Skeleton(std::vector<Joint> joints);

  int joint_count() const { return static_cast<int>(joints_.size()); }
  int bone_count() const { return static_cast<int>(bones_.size()); }
  bool empty() const { return joints_.empty(); }

  const std::vector<Joint>& joints() const { return joints_; }
  const Joint& joint(int j) const { return joints_.at(static_cast<size_t>(j)); }
  const std::vector<Bone>& bones() const { return bones_; }
  const Bone& bone(int b) const { return bones_.at(static_cast<size_t>(b)); }

  int root() const { return root_; }
  const std::vector<int>& children(int j) const { return children_.at(static_cast<size_t>(j)); }
  /// Joint index by name, or -1.
  int find(std::string_view name) const;
  /// Bone whose child joint is j, or -1 for the root.
  int bone_of_joint(int j) const { return bone_of_joint_.at(static_cast<size_t>(j)); }
  /// Joint indices with every parent before its children (root first).
  const std::vector<int>& topological_order() const { return order_; }

  /// Rest positions as a #joints by 3 matrix.
  Points positions() const;
  /// A copy with the given rest positions (#joints by 3).
  Skeleton with_positions(const Points& P) const;
  /// Diagonal of the joints' bounding box (a length scale for defaults such as the pseudo-mesh delta).
  double scale() const;
  /// Length of bone b at rest.
  double bone_length(int b) const;

  /// The same joints in the same order (names, positions bit for bit, parents); bones and the rest follow.
  bool operator==(const Skeleton& other) const { return joints_ == other.joints_; }

 private:
  std::vector<Joint> joints_;
  std::vector<Bone> bones_;
  std::vector<std::vector<int>> children_;
  std::vector<int> bone_of_joint_;
  std::vector<int> order_;
  int root_ = -1;
};

/// Whether a skeleton was made for this mesh (and unit): the first joint lying farther outside the bounding
/// box of V than the box's diagonal, or -1 (also for an empty V). A skeleton of another mesh, or in other units,
/// lands far away; the editor refuses it with a message naming the joint.
/// @param[out] distance  optional: how far that joint lies outside the box
/// @param[out] diagonal  optional: the box's diagonal
int joint_far_outside(const Skeleton& skeleton, const Points& V, double* distance = nullptr,
                      double* diagonal = nullptr);

}  // namespace zoo
