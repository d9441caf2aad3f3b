#include "zoo/ui/rig_controller.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "zoo/error.h"
#include "zoo/ui/rig_builder.h"

namespace zoo::ui {

RigController::RigController(QObject* parent) : QObject(parent), builder_(new RigBuilder(this)) {
  // Connected first, so the rig is installed before anybody else hears of the finished build.
  connect(builder_, &RigBuilder::progress, this, &RigController::buildProgress);
  connect(builder_, &RigBuilder::finished, this, [this](std::shared_ptr<Rig> rig, double seconds) {
    if (rig && install(std::move(rig)))
      Q_EMIT buildFinished(seconds);
    else
      Q_EMIT buildDiscarded();
  });
  connect(builder_, &RigBuilder::failed, this, &RigController::buildFailed);
  connect(builder_, &RigBuilder::cancelled, this, &RigController::buildCancelled);
}

RigController::~RigController() = default;  // builder_ (a child) cancels and waits for its worker

QString RigController::name() const {
  return rig_ ? tr("ARAP (pseudo mesh) + skinning")
              : tr("ARAP (pseudo mesh) + skinning — rig not built yet (the control points follow the mouse)");
}

bool RigController::fits(const Rig& rig) const { return rest_skeleton_ && rig_fits(rig, rest_mesh_, *rest_skeleton_); }

void RigController::reset(const Mesh& mesh, const Skeleton* skeleton, const ProgressCallback& progress) {
  ++generation_;
  rest_mesh_ = mesh;
  rest_skeleton_ = skeleton ? std::optional<Skeleton>(*skeleton) : std::nullopt;
  rest_joints_ = skeleton ? skeleton->positions() : Points(0, 3);
  rest_surface_pending_ = true;
  if (rig_ && !fits(*rig_)) rig_.reset();
  if (synchronous_) build_now(progress);
  start_from_rest();
}

void RigController::start_from_rest() {
  handle_joints_.clear();
  rig_stats_ = {};
  if (rig_) {
    rig_->set_handles({});
    rig_->reset_pose();
  }
}

bool RigController::install(std::shared_ptr<Rig> rig) {
  if (!rig || !fits(*rig)) return false;
  ++generation_;
  rig_ = std::move(rig);
  start_from_rest();
  Q_EMIT rigChanged();
  return true;
}

void RigController::set_pseudo_mesh(PseudoMesh pseudo, const PseudoMeshOptions& options) {
  if (!rig_) return;
  rig_->set_pseudo_mesh(std::move(pseudo), options);
  ++generation_;
  handle_joints_.clear();
  Q_EMIT rigChanged();
}

void RigController::build(std::function<Rig(const ProgressCallback&)> make_rig) {
  builder_->start_job(std::move(make_rig));
  Q_EMIT buildStarted();
}

void RigController::cancel_build() { builder_->cancel(); }

bool RigController::building() const { return builder_->running(); }

void RigController::set_synchronous_builds(bool on, RigOptions options) {
  synchronous_ = on;
  sync_options_ = std::move(options);
  if (on && !rig_) {
    build_now();
    if (rig_) {
      start_from_rest();
      ++generation_;
      Q_EMIT rigChanged();
    }
  }
}

void RigController::build_now(const ProgressCallback& progress) {
  if (rig_ || !rest_skeleton_ || rest_skeleton_->bone_count() == 0 || rest_mesh_.vertex_count() == 0) return;
  rig_ = std::make_shared<Rig>(Rig::build(rest_mesh_, *rest_skeleton_, sync_options_, progress));
}

SolveStats RigController::follow_handles(const HandleTargets& targets, Points& joints, Points& surface) {
  const auto t0 = std::chrono::steady_clock::now();
  SolveStats st;
  if (joints.rows() == rest_joints_.rows()) {
    joints = rest_joints_;  // same size: a copy into the existing storage, no allocation
    for (const auto& [j, p] : targets)
      if (j >= 0 && j < joints.rows()) joints.row(j) = p.transpose();
  }
  if (rest_surface_pending_ && surface.rows() == rest_mesh_.V.rows()) {
    surface = rest_mesh_.V;
    rest_surface_pending_ = false;
    st.surface_changed = true;
  }
  st.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return st;
}

void RigController::sync_handles(const HandleTargets& targets) {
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

void RigController::sync_rotations() {
  std::vector<int> joints;
  const Skeleton& sk = rig_->skeleton();
  for (const auto& [j, q] : rotation_targets_)
    if (j >= 0 && j < sk.joint_count() && !sk.children(j).empty()) joints.push_back(j);
  if (joints != rig_->rotation_handles()) rig_->set_rotation_handles(joints);
  rotations_.resize(joints.size());
  for (size_t r = 0; r < joints.size(); ++r) rotations_[r] = rotation_targets_.at(joints[r]);
}

std::optional<Eigen::Quaterniond> RigController::bone_rotation(int joint) const {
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

int RigController::drag_refine_iterations() const {
  if (refine_iterations_ <= 0) return 0;
  if (refine_ms_per_iteration_ <= 0) return std::min(2, refine_iterations_);  // nothing measured yet
  const double room = kFrameBudgetMs - pose_ms_;
  const double fit = std::floor(room / refine_ms_per_iteration_);
  return std::clamp(std::isfinite(fit) ? static_cast<int>(std::min(fit, 1e6)) : 1, 1, refine_iterations_);
}

void RigController::choose_refine_iterations(bool interactive) {
  const int k = interactive ? drag_refine_iterations() : refine_iterations_;
  measure_refine_ = interactive;  // a cold solve's time includes a first factorisation: not a frame's
  if (rig_->options().refine_iterations != k) rig_->set_refine_iterations(k);
}

bool RigController::settle_surface(Points& surface) {
  if (!rig_ || refine_iterations_ <= 0 || surface.rows() != rig_->surface().vertex_count()) return false;
  if (rig_->options().refine_iterations == refine_iterations_) return false;  // already converged
  rig_->set_refine_iterations(refine_iterations_);  // the surface is skinned and refined again on demand
  surface = rig_->posed_surface();
  return true;
}

SolveStats RigController::finish(std::chrono::steady_clock::time_point t0, SolveStats st, Points& joints,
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

AnimationClip RigController::usable_tracks(const AnimationClip& clip) const {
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

std::vector<Points> RigController::bake_joint_positions(const AnimationClip& clip, const HandleTargets& handles) {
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

SolveStats RigController::solve_clip_frame(const AnimationClip& clip, int frame, const HandleTargets& handles,
                                           const HandleTargets& targets, Points& joints, Points& surface) {
  if (!rig_) return follow_handles(targets, joints, surface);
  const auto t0 = std::chrono::steady_clock::now();
  // The rig's handles and their current targets are what bake() starts from ("un-keyed handles keep their
  // current target"): a 0-iteration pose puts the handles exactly at the targets without solving.
  sync_handles(handles);
  sync_rotations();
  const AnimationClip usable = usable_tracks(clip);
  SolveStats st;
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

SolveStats RigController::solve(const HandleTargets& targets, Points& joints, Points& surface) {
  const auto t0 = std::chrono::steady_clock::now();
  SolveStats st;
  if (!rig_) return follow_handles(targets, joints, surface);  // until the rig is there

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
