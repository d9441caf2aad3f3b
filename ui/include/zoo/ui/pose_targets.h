#pragma once
// What the editor poses with: the handle targets and rotation handles the document holds (its data), and what
// one solve of them cost (the status bar's numbers). The rig controller (rig_controller.h) turns them into
// posed joints and a posed surface.
#include <Eigen/Geometry>
#include <map>

#include "zoo/mesh.h"

namespace zoo::ui {

/// Handle targets: joint index → where that joint is held (mesh coordinates). The keys are the handle set
/// (the original's "control points").
using HandleTargets = std::map<int, Vec3>;
/// Rotation handles: joint index → absolute rotation (rest → posed, unit, mesh coordinates) of the bones
/// starting at that joint, about the joint: the rig's rotation handles (zoo/rig.h), the rotate tool's data.
using RotationTargets = std::map<int, Eigen::Quaterniond>;

/// Equal joints and bit-identical quaternions (Eigen has no operator== for quaternions).
inline bool same_rotations(const RotationTargets& a, const RotationTargets& b) {
  if (a.size() != b.size()) return false;
  for (auto i = a.begin(), k = b.begin(); i != a.end(); ++i, ++k)
    if (i->first != k->first || i->second.coeffs() != k->second.coeffs()) return false;
  return true;
}

/// What one solve cost and did (the rig's own breakdown of a pose is zoo::PoseStats).
struct SolveStats {
  double solve_ms = 0.0;         ///< wall time of the solve
  int iterations = 0;            ///< ARAP iterations (0 without a rig: the handles are simply placed)
  bool surface_changed = false;  ///< false: the posed surface is the same as before (no re-upload needed)
  int refine_iterations = 0;     ///< whole-surface ARAP iterations of the surface refinement (0: none)
};

}  // namespace zoo::ui
