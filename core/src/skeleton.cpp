#include "zoo/skeleton.h"

#include <unordered_map>

#include "zoo/error.h"

namespace zoo {

Skeleton::Skeleton(std::vector<Joint> joints) : joints_(std::move(joints)) {
  const int n = static_cast<int>(joints_.size());
  if (n == 0) throw InvalidInput("skeleton: has no joints");
  std::unordered_map<std::string, int> by_name;
  for (int j = 0; j < n; ++j) {
    const Joint& J = joints_[j];
    if (J.name.empty()) throw InvalidInput("skeleton: joint " + std::to_string(j) + " has an empty name");
    if (!by_name.emplace(J.name, j).second) throw InvalidInput("skeleton: joint name '" + J.name + "' is used twice");
    if (!J.position.allFinite()) throw InvalidInput("skeleton: joint '" + J.name + "' has a non-finite position");
    if (J.parent < -1 || J.parent >= n)
      throw InvalidInput("skeleton: parent " + std::to_string(J.parent) + " of joint '" + J.name + "' is out of range");
    if (J.parent == j) throw InvalidInput("skeleton: joint '" + J.name + "' is its own parent");
    if (J.parent == -1) {
      if (root_ != -1)
        throw InvalidInput("skeleton: joints '" + joints_[root_].name + "' and '" + J.name +
                           "' both have no parent (exactly one root is allowed)");
      root_ = j;
    }
  }
  if (root_ == -1) throw InvalidInput("skeleton: no root joint (every joint has a parent, so there is a cycle)");

  children_.assign(n, {});
  for (int j = 0; j < n; ++j)
    if (joints_[j].parent >= 0) children_[joints_[j].parent].push_back(j);

  // Breadth-first from the root: every joint must be reached, otherwise some are on a cycle.
  order_.reserve(n);
  order_.push_back(root_);
  for (size_t k = 0; k < order_.size(); ++k)
    for (int c : children_[order_[k]]) order_.push_back(c);
  if (static_cast<int>(order_.size()) != n) {
    std::vector<char> seen(n, 0);
    for (int j : order_) seen[j] = 1;
    for (int j = 0; j < n; ++j)
      if (!seen[j]) throw InvalidInput("skeleton: joint '" + joints_[j].name + "' is on a parent cycle");
  }

  bone_of_joint_.assign(n, -1);
  for (int j = 0; j < n; ++j) {
    if (joints_[j].parent < 0) continue;
    bone_of_joint_[j] = static_cast<int>(bones_.size());
    bones_.push_back(Bone{joints_[j].parent, j});
  }
}

int Skeleton::find(std::string_view name) const {
  for (int j = 0; j < joint_count(); ++j)
    if (joints_[j].name == name) return j;
  return -1;
}

Points Skeleton::positions() const {
  Points P(joint_count(), 3);
  for (int j = 0; j < joint_count(); ++j) P.row(j) = joints_[j].position.transpose();
  return P;
}

Skeleton Skeleton::with_positions(const Points& P) const {
  if (P.rows() != joint_count())
    throw InvalidInput("skeleton: " + std::to_string(P.rows()) + " positions given for " +
                       std::to_string(joint_count()) + " joints");
  std::vector<Joint> js = joints_;
  for (int j = 0; j < joint_count(); ++j) js[j].position = P.row(j).transpose();
  return Skeleton(std::move(js));
}

double Skeleton::scale() const { return bounding_box_diagonal(positions()); }

double Skeleton::bone_length(int b) const {
  const Bone& B = bone(b);
  return (joints_[B.child_joint].position - joints_[B.parent_joint].position).norm();
}

int joint_far_outside(const Skeleton& skeleton, const Points& V, double* distance, double* diagonal) {
  if (V.rows() == 0) return -1;
  const Eigen::RowVector3d lo = V.colwise().minCoeff(), hi = V.colwise().maxCoeff();
  const double diag = bounding_box_diagonal(V);
  if (diagonal) *diagonal = diag;
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const Eigen::RowVector3d p = skeleton.joint(j).position.transpose();
    const double outside = (p - p.cwiseMax(lo).cwiseMin(hi)).norm();
    if (outside > diag) {
      if (distance) *distance = outside;
      return j;
    }
  }
  return -1;
}

}  // namespace zoo
