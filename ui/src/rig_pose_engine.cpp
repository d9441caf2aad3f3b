#include "zoo/ui/rig_pose_engine.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "zoo/error.h"

namespace zoo::ui {

RigPoseEngine::RigPoseEngine(std::shared_ptr<Rig> rig, bool build_in_rebuild, RigOptions options)
    : rig_(std::move(rig)), build_in_rebuild_(build_in_rebuild), options_(std::move(options)) {}

const char* RigPoseEngine::name() const {
  return rig_ ? "ARAP (pseudo mesh) + skinning" : "ARAP (pseudo mesh) + skinning — rig not built yet";
}

void RigPoseEngine::rebuild(const Mesh& mesh, const Skeleton* skeleton, const ProgressCallback& progress) {
  no_rig_.rebuild(mesh, skeleton);
  handle_joints_.clear();
  rig_stats_ = {};
  if (rig_ && (!skeleton || !rig_fits(*rig_, mesh, *skeleton))) rig_.reset();
  if (!rig_ && build_in_rebuild_ && skeleton && skeleton->bone_count() > 0 && mesh.vertex_count() > 0)
    rig_ = std::make_shared<Rig>(Rig::build(mesh, *skeleton, options_, progress));
  if (rig_) {
    rig_->set_handles({});
    rig_->reset_pose();
  }
}

void RigPoseEngine::sync_handles(const HandleTargets& targets) {
  // The handle set: a refactorisation only when it changed.
  const std::vector<int>& jv = rig_->pseudo_mesh().joint_vertex;
  bool same = handle_joints_.size() == targets.size();
  if (same) {
    size_t i = 0;
    for (const auto& kv : targets)
      if (handle_joints_[i++] != kv.first) {
        same = false;
        break;
      }
  }
  if (!same) {
    handle_joints_.clear();
    std::vector<int> verts;
    for (const auto& kv : targets) {
      if (kv.first < 0 || kv.first >= static_cast<int>(jv.size())) continue;
      handle_joints_.push_back(kv.first);
      verts.push_back(jv[static_cast<size_t>(kv.first)]);
    }
    rig_->set_handles(std::move(verts));
    targets_.resize(static_cast<Eigen::Index>(handle_joints_.size()), 3);
  }
  {
    Eigen::Index i = 0;
    for (const auto& [j, p] : targets)
      if (j >= 0 && j < static_cast<int>(jv.size())) targets_.row(i++) = p.transpose();
  }
}

void RigPoseEngine::sync_rotations() {
  std::vector<int> joints;
  const Skeleton& sk = rig_->skeleton();
  for (const auto& [j, q] : rotation_targets_)
    if (j >= 0 && j < sk.joint_count() && !sk.children(j).empty()) joints.push_back(j);
  if (joints != rig_->rotation_handles()) rig_->set_rotation_handles(joints);
  rotations_.resize(joints.size());
  for (size_t r = 0; r < joints.size(); ++r) rotations_[r] = rotation_targets_.at(joints[r]);
}

std::optional<Eigen::Quaterniond> RigPoseEngine::bone_rotation(int joint) const {
  if (!rig_ || joint < 0 || joint >= rig_->skeleton().joint_count()) return std::nullopt;
  if (const int r = rig_->rotation_handle_of_joint(joint); r >= 0) return rig_->handle_rotations()[size_t(r)];
  const std::vector<int>& children = rig_->skeleton().children(joint);
  if (children.empty()) return std::nullopt;
  const int bone = rig_->skeleton().bone_of_joint(children.front());
  if (bone < 0 || bone >= static_cast<int>(rig_->bone_transforms().size())) return std::nullopt;
  return Eigen::Quaterniond(rig_->bone_transforms()[size_t(bone)].linear()).normalized();
}

namespace {
double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

int RigPoseEngine::drag_refine_iterations() const {
  if (refine_iterations_ <= 0) return 0;
  if (refine_ms_per_iteration_ <= 0) return std::min(2, refine_iterations_);  // nothing measured yet
  const double room = kFrameBudgetMs - pose_ms_;
  const double fit = std::floor(room / refine_ms_per_iteration_);
  return std::clamp(std::isfinite(fit) ? static_cast<int>(std::min(fit, 1e6)) : 1, 1, refine_iterations_);
}

void RigPoseEngine::choose_refine_iterations(bool interactive) {
  const int k = interactive ? drag_refine_iterations() : refine_iterations_;
  measure_refine_ = interactive;  // a cold solve's time includes a first factorisation: not a frame's
  if (rig_->options().refine_iterations != k) rig_->set_refine_iterations(k);
}

bool RigPoseEngine::settle_surface(Points& surface) {
  if (!rig_ || refine_iterations_ <= 0 || surface.rows() != rig_->surface().vertex_count()) return false;
  if (rig_->options().refine_iterations == refine_iterations_) return false;  // already converged
  rig_->set_refine_iterations(refine_iterations_);  // the surface is skinned and refined again on demand
  surface = rig_->posed_surface();
  return true;
}

EngineStats RigPoseEngine::finish(std::chrono::steady_clock::time_point t0, EngineStats st, Points& joints,
                                  Points& surface) {
  if (joints.rows() == rig_->posed_joints().rows()) joints = rig_->posed_joints();
  if (surface.rows() == rig_->surface().vertex_count()) {  // (not posed_surface(): that would skin it here)
    const double before = ms_since(t0);
    const auto ts = std::chrono::steady_clock::now();
    surface = rig_->posed_surface();  // skinning, and the refinement when on
    const int k = rig_->options().refine_iterations;
    st.refine_iterations = k;
    if (k > 0 && measure_refine_) {
      refine_ms_per_iteration_ = ms_since(ts) / k;
      pose_ms_ = before;
    }
    st.surface_changed = true;
  }
  st.solve_ms = ms_since(t0);
  return st;
}

AnimationClip RigPoseEngine::usable_tracks(const AnimationClip& clip) const {
  AnimationClip usable = clip;
  usable.tracks.clear();
  const int pseudo_n = static_cast<int>(rig_->pseudo_mesh().mesh.V.rows());
  for (const AnimationTrack& t : clip.tracks) {
    const bool ok =
        t.joint.empty() ? (t.pseudo_vertex >= 0 && t.pseudo_vertex < pseudo_n) : rig_->skeleton().find(t.joint) >= 0;
    if (ok) usable.tracks.push_back(t);
  }
  return usable;
}

std::vector<Points> RigPoseEngine::bake_joint_positions(const AnimationClip& clip, const HandleTargets& handles) {
  if (!rig_) return {};
  // The rig's pose, handles and rotation handles are put back afterwards: the document's pose stays as it is.
  const Rig::PoseState saved = rig_->pose_state();
  const std::vector<int> saved_handles = rig_->handles(), saved_rotations = rig_->rotation_handles();
  BakedClip baked;
  try {
    sync_handles(handles);
    sync_rotations();
    rig_->pose(targets_, rotations_, 0);
    BakeOptions options;
    options.keep_joints = true;
    baked = bake(*rig_, usable_tracks(clip), clip.first_frame, clip.last_frame, options);
  } catch (const Error&) {
    baked = {};
  }
  if (rig_->rotation_handles() != saved_rotations) rig_->set_rotation_handles(saved_rotations);
  if (rig_->handles() != saved_handles) rig_->set_handles(saved_handles);
  try {
    rig_->set_pose_state(saved);
  } catch (const Error&) {
    rig_->reset_pose();
  }
  handle_joints_.assign(1, -2);  // the next solve sets its handles again

  return std::move(baked.joints);
}

EngineStats RigPoseEngine::solve_clip_frame(const AnimationClip& clip, int frame, const HandleTargets& handles,
                                            const HandleTargets& targets, Points& joints, Points& surface) {
  if (!rig_) return PoseEngine::solve_clip_frame(clip, frame, handles, targets, joints, surface);
  const auto t0 = std::chrono::steady_clock::now();
  // The rig's handles and their current targets are what bake() starts from ("un-keyed handles keep their
  // current target"): a 0-iteration pose puts the handles exactly at the targets without solving.
  sync_handles(handles);
  sync_rotations();
  const AnimationClip usable = usable_tracks(clip);
  EngineStats st;
  try {
    rig_->pose(targets_, rotations_, 0);
    bake(*rig_, usable, frame, frame);
  } catch (const Error&) {
    // An invalid clip or target (the document validates its edits; belt and braces): the rest pose.
    rig_->reset_pose();
  }
  // bake() may have added tracked joints to the rig's handles: the next solve() sets them again.
  if (rig_->handles().size() != handle_joints_.size()) handle_joints_.assign(1, -2);
  choose_refine_iterations(false);  // a clip frame at rest on the timeline: converged
  return finish(t0, st, joints, surface);
}

EngineStats RigPoseEngine::solve(const HandleTargets& targets, Points& joints, Points& surface) {
  const auto t0 = std::chrono::steady_clock::now();
  EngineStats st;
  if (!rig_) return no_rig_.solve(targets, joints, surface);  // follow handles until the rig is there

  sync_handles(targets);
  sync_rotations();

  int iterations = -1;
  if (!interactive_) {
    rig_->reset_pose();  // the pose depends on the targets only (undo / redo give back exactly what was)
    iterations = rig_->options().iterations * kColdIterationFactor;
  }
  try {
    rig_stats_ = rig_->pose(targets_, rotations_, iterations);
  } catch (const InvalidInput&) {
    // A non-finite target: the pose is unchanged (the document filters those; belt and braces).
  }
  st.iterations = rig_stats_.iterations;
  choose_refine_iterations(interactive_);
  return finish(t0, st, joints, surface);
}

}  // namespace zoo::ui
