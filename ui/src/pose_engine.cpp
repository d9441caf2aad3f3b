#include "zoo/ui/pose_engine.h"

#include <chrono>

#include "zoo/ui/rig_pose_engine.h"

namespace zoo::ui {

bool same_rotations(const RotationTargets& a, const RotationTargets& b) {
  if (a.size() != b.size()) return false;
  for (auto i = a.begin(), k = b.begin(); i != a.end(); ++i, ++k)
    if (i->first != k->first || i->second.coeffs() != k->second.coeffs()) return false;
  return true;
}

void FollowHandlesEngine::rebuild(const Mesh& mesh, const Skeleton* skeleton, const ProgressCallback& progress) {
  report_progress(progress, 0.0, "rest pose");
  rest_joints_ = skeleton ? skeleton->positions() : Points(0, 3);
  rest_surface_ = mesh.V;
  surface_dirty_ = true;
  report_progress(progress, 1.0, "rest pose");
}

EngineStats FollowHandlesEngine::solve(const HandleTargets& targets, Points& joints, Points& surface) {
  const auto t0 = std::chrono::steady_clock::now();
  EngineStats st;
  if (joints.rows() == rest_joints_.rows()) {
    joints = rest_joints_;  // same size: a copy into the existing storage, no allocation
    for (const auto& [j, p] : targets)
      if (j >= 0 && j < joints.rows()) joints.row(j) = p.transpose();
  }
  if (surface_dirty_ && surface.rows() == rest_surface_.rows()) {
    surface = rest_surface_;
    surface_dirty_ = false;
    st.surface_changed = true;
  }
  st.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return st;
}

std::unique_ptr<PoseEngine> make_default_pose_engine() { return std::make_unique<RigPoseEngine>(); }

}  // namespace zoo::ui
