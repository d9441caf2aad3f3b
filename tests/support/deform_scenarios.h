#pragma once
// Large deformations used by the ARAP tests and benchmarks, defined for any mesh: the vertices in the
// lowest 6% slab of the mesh's longest axis stay put, the vertices in the highest 6% slab are turned by
// `angle` about an axis perpendicular to it (through the slab's centre) and lifted by a quarter of the
// longest extent: a strong bend, as when an animal turns its head or lifts its tail.
#include <Eigen/Geometry>
#include <vector>

#include "zoo/mesh.h"

namespace zoo::test {

struct DeformScenario {
  std::vector<int> handles;
  Points targets;  ///< #handles by 3
};

inline DeformScenario bend_scenario(const Points& V, double angle = 0.8, double slab = 0.06) {
  const Eigen::RowVector3d lo = V.colwise().minCoeff(), hi = V.colwise().maxCoeff();
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const int up = (axis + 1) % 3;  // perpendicular direction of the lift
  const double extent = hi[axis] - lo[axis];
  DeformScenario s;
  std::vector<int> moving;
  Vec3 centre = Vec3::Zero();
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    const double t = (V(i, axis) - lo[axis]) / extent;
    if (t <= slab) s.handles.push_back(static_cast<int>(i));
    if (t >= 1 - slab) moving.push_back(static_cast<int>(i)), centre += V.row(i).transpose();
  }
  centre /= static_cast<double>(moving.size());
  Vec3 rot_axis = Vec3::Zero();
  rot_axis[(axis + 2) % 3] = 1;
  Vec3 lift = Vec3::Zero();
  lift[up] = 0.25 * extent;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, rot_axis).toRotationMatrix();
  const size_t nfixed = s.handles.size();
  s.handles.insert(s.handles.end(), moving.begin(), moving.end());
  s.targets.resize(static_cast<Eigen::Index>(s.handles.size()), 3);
  for (size_t k = 0; k < s.handles.size(); ++k) {
    const Vec3 p = V.row(s.handles[k]).transpose();
    s.targets.row(static_cast<Eigen::Index>(k)) = (k < nfixed ? p : Vec3(R * (p - centre) + centre + lift)).transpose();
  }
  return s;
}

}  // namespace zoo::test
