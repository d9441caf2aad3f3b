#include "zoo/animation_bake.h"

#include <algorithm>
#include <cstring>
#include <optional>
#include <string>
#include <utility>

#include "animation_loop_settle.h"
#include "animation_rigid_motion.h"
#include "zoo/error.h"
#include "zoo/frame_limits.h"

namespace zoo {

namespace {

bool same_bits(const Points& a, const Points& b) {
  // An empty matrix's data() is null, which memcmp must not get even for 0 bytes (UBSan).
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         (a.size() == 0 || std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0);
}

bool same_rotations(const std::vector<Eigen::Quaterniond>& a, const std::vector<Eigen::Quaterniond>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::memcmp(a[i].coeffs().data(), b[i].coeffs().data(), 4 * sizeof(double)) != 0) return false;
  return true;
}

/// The states of the frames of one run of identical targets, to find the first one that repeats an earlier
/// one bit for bit (a cycle of at most kWindow frames; 1 for a fixed point).
class RepeatedPoses {
 public:
  static constexpr int kWindow = 64;
  void clear() {
    states_.clear();
    first_ = 0;
    period_ = 0;
  }
  /// Adds the state after the run's next frame; the cycle's period if it repeats a kept state, else 0.
  int add(Rig::PoseState s) {
    const std::uint64_t h = s.hash();
    for (size_t k = states_.size(); k-- > 0;)
      if (states_[k].second == h && states_[k].first.same_bits(s)) {
        period_ = static_cast<int>(states_.size() - k);
        first_ = k;
        return period_;
      }
    if (states_.size() == kWindow) states_.erase(states_.begin());
    states_.emplace_back(std::move(s), h);
    return 0;
  }
  /// Once add() found the cycle: the state j >= 1 frames after the frame that closed it.
  const Rig::PoseState& state_at(int j) const { return states_[first_ + static_cast<size_t>(j % period_)].first; }

 private:
  std::vector<std::pair<Rig::PoseState, std::uint64_t>> states_;
  size_t first_ = 0;
  int period_ = 0;
};

}  // namespace

std::vector<int> track_handle_vertices(const Rig& rig, const AnimationClip& clip) {
  std::vector<int> out;
  const int nv = static_cast<int>(rig.pseudo_mesh().mesh.V.rows());
  for (size_t t = 0; t < clip.tracks.size(); ++t) {
    const AnimationTrack& tr = clip.tracks[t];
    if (tr.keys.empty() && !tr.rotation_keys.empty()) {  // rotates its joint, does not hold its position
      if (rig.skeleton().find(tr.joint) < 0)
        throw InvalidInput("animation: track " + std::to_string(t) + ": joint '" + tr.joint +
                           "' is not in the rig's skeleton");
      out.push_back(-1);
      continue;
    }
    if (!tr.joint.empty()) {
      const int j = rig.skeleton().find(tr.joint);
      if (j < 0)
        throw InvalidInput("animation: track " + std::to_string(t) + ": joint '" + tr.joint +
                           "' is not in the rig's skeleton");
      out.push_back(rig.pseudo_mesh().joint_vertex[j]);
    } else {
      if (tr.pseudo_vertex < 0 || tr.pseudo_vertex >= nv)
        throw InvalidInput("animation: track " + std::to_string(t) + ": pseudo vertex " +
                           std::to_string(tr.pseudo_vertex) + " is not in the pseudo mesh (" + std::to_string(nv) +
                           " vertices)");
      out.push_back(tr.pseudo_vertex);
    }
  }
  for (size_t a = 0; a < out.size(); ++a)
    for (size_t b = a + 1; b < out.size(); ++b)
      if (out[a] >= 0 && out[a] == out[b])
        throw InvalidInput("animation: tracks " + std::to_string(a) + " and " + std::to_string(b) +
                           " move the same handle (pseudo vertex " + std::to_string(out[a]) + ")");
  return out;
}

BakedClip bake(Rig& rig, const AnimationClip& clip, int first, int last, const BakeOptions& options,
               const ProgressCallback& progress) {
  clip.validate();
  // Bounded by design (zoo/frame_limits.h): the range, and the frames posed to reach it (from the clip's first
  // frame, warm-started), hold at most kMaxClipFrames frames; 64-bit arithmetic, no overflow.
  check_frame_range(first, last, "bake");
  check_frame_range(std::min(first, clip.first_frame), last, "bake (frames posed from the clip's first frame)");
  if (options.iterations < 0 || options.first_iterations < 0) throw InvalidInput("bake: negative iteration count");
  const std::vector<int> tracked = track_handle_vertices(rig, clip);

  // Handle set: the rig's handles, then tracked ones it lacks. Un-keyed handles keep their current target.
  std::vector<int> handles = rig.handles();
  const Points current = rig.handle_positions();
  std::vector<int> track_of;  // per handle: track index or -1
  track_of.assign(handles.size(), -1);
  for (size_t t = 0; t < tracked.size(); ++t) {
    if (tracked[t] < 0) continue;
    auto it = std::find(handles.begin(), handles.end(), tracked[t]);
    if (it == handles.end()) {
      handles.push_back(tracked[t]);
      track_of.push_back(static_cast<int>(t));
    } else {
      track_of[static_cast<size_t>(it - handles.begin())] = static_cast<int>(t);
    }
  }
  Points still(static_cast<Eigen::Index>(handles.size()), 3);
  for (size_t h = 0; h < handles.size(); ++h)
    still.row(static_cast<Eigen::Index>(h)) = h < static_cast<size_t>(current.rows())
                                                  ? Vec3(current.row(static_cast<Eigen::Index>(h)).transpose())
                                                  : Vec3(rig.pseudo_mesh().mesh.V.row(handles[h]).transpose());
  // Rotation handles likewise: the rig's own (keeping their rotations), then the joints of tracks with rotation keys.
  std::vector<int> rot_joints = rig.rotation_handles();
  std::vector<Eigen::Quaterniond> rotations = rig.handle_rotations();
  std::vector<int> rot_track_of(rot_joints.size(), -1);
  for (size_t t = 0; t < clip.tracks.size(); ++t) {
    const AnimationTrack& tr = clip.tracks[t];
    if (tr.rotation_keys.empty()) continue;
    const int j = rig.skeleton().find(tr.joint);  // known: track_handle_vertices checked it
    if (rig.skeleton().children(j).empty())
      throw InvalidInput("animation: track " + std::to_string(t) + ": joint '" + tr.joint +
                         "' has rotation keys but no child bone to rotate (a leaf joint)");
    auto it = std::find(rot_joints.begin(), rot_joints.end(), j);
    if (it == rot_joints.end()) {
      rot_joints.push_back(j);
      rotations.push_back(Eigen::Quaterniond::Identity());
      rot_track_of.push_back(static_cast<int>(t));
    } else {
      rot_track_of[static_cast<size_t>(it - rot_joints.begin())] = static_cast<int>(t);
    }
  }
  if (handles != rig.handles()) rig.set_handles(handles);
  if (rot_joints != rig.rotation_handles()) rig.set_rotation_handles(rot_joints);
  rig.reset_pose();

  BakedClip out;
  out.first_frame = first;
  out.fps = clip.fps;
  out.frames.reserve(static_cast<size_t>(last - first + 1));
  const int start = std::min(first, clip.first_frame);
  const double total = static_cast<double>(last - start + 1);
  Points targets = still;
  auto set_targets = [&](int f) {
    for (size_t h = 0; h < handles.size(); ++h) {
      if (track_of[h] < 0) continue;
      if (auto v = clip.tracks[static_cast<size_t>(track_of[h])].evaluate(f))
        targets.row(static_cast<Eigen::Index>(h)) = v->transpose();
    }
    for (size_t r = 0; r < rot_joints.size(); ++r) {
      if (rot_track_of[r] < 0) continue;
      if (auto q = clip.tracks[static_cast<size_t>(rot_track_of[r])].evaluate_rotation(f)) rotations[r] = *q;
    }
  };
  // A looping clip: settle into the periodic steady state first (see the header), so that frame first_frame is
  // posed from the pose of last_frame as frame last_frame + 1 would be.
  bool settled = false;
  Vec3 shift = Vec3::Zero();  // frame last_frame + 1 = frame first_frame + shift (root motion), if every handle agrees
  // A rigid bone motion (see the header) is played as keyed: no solve, no loop to settle.
  const std::optional<detail::RigidBoneMotion> rigid = detail::RigidBoneMotion::of(rig.skeleton(), clip);
  if (!rigid && clip.loop && start == clip.first_frame) {
    const Points& rest = rig.pseudo_mesh().mesh.V;
    const double diagonal = (rest.colwise().maxCoeff() - rest.colwise().minCoeff()).norm();
    bool uniform = true;
    for (size_t h = 0; h < handles.size(); ++h) {
      const AnimationTrack* tr = track_of[h] >= 0 ? &clip.tracks[static_cast<size_t>(track_of[h])] : nullptr;
      const auto a = tr ? tr->evaluate(clip.first_frame) : std::nullopt;
      const auto b = tr ? tr->evaluate(clip.last_frame + 1) : std::nullopt;
      const Vec3 d = a && b ? Vec3(*b - *a) : Vec3::Zero();
      if (h == 0) shift = d;
      uniform = uniform && (d - shift).norm() <= 1e-9 * diagonal;
    }
    if (!uniform) shift.setZero();
    detail::LoopSettleOptions settle;
    settle.max_passes = options.loop_passes;
    settle.tolerance = options.loop_tolerance * diagonal;
    settle.history = options.loop_history;
    settle.shift = shift;
    const detail::LoopSettleResult r = detail::settle_loop(
        rig, clip.first_frame, clip.last_frame, settle,
        [&](int f, int pass) {
          set_targets(f);
          rig.pose_bones(targets, rotations,
                         pass == 0 && f == clip.first_frame ? options.first_iterations : options.iterations);
        },
        progress);
    out.solves += r.solves;
    out.loop_passes = r.passes;
    settled = true;  // the rig is where frame first_frame continues from last_frame as frame last_frame + 1 would
  }
  auto keep_frame = [&](int f) {
    // Finite bone transforms give a finite surface (the rest surface and the weights are finite), so this
    // is the check the surface test was, without skinning.
    const std::vector<Eigen::Isometry3d>& T = rig.bone_transforms();
    for (size_t b = 0; b < T.size(); ++b)
      if (!T[b].matrix().allFinite())
        throw InvalidInput("bake: frame " + std::to_string(f) + ": the transform of bone " + std::to_string(b) +
                           " is not finite (the pose did not converge)");
    out.frames.push_back(T);
    if (options.keep_joints) out.joints.push_back(rig.posed_joints());
    if (options.keep_surfaces) {
      const Points& P = rig.posed_surface();
      if (!P.allFinite()) throw InvalidInput("bake: frame " + std::to_string(f) + ": the posed surface is not finite");
      out.surfaces.push_back(P);
    }
  };
  if (rigid) {
    for (int f = first; f <= last; ++f) {
      if (f % 256 == 0) report_progress(progress, (f - first) / total, "posing frame " + std::to_string(f));
      rig.set_bone_pose(rigid->at(f));
      keep_frame(f);
    }
    report_progress(progress, 1.0, "posed");
    return out;
  }
  // A run of frames with the same targets (a held pose: before the first key, after the last, a constant key)
  // poses the same deterministic solve again and again from the previous frame's state; once a state repeats
  // bit for bit (the solve has converged to a fixed point, or a short cycle of rounding), every later frame of
  // the run is known without solving it. The frames are exactly those of posing every one.
  RepeatedPoses run;
  Points previous_targets;
  std::vector<Eigen::Quaterniond> previous_rotations;
  for (int f = start; f <= last; ++f) {
    report_progress(progress, (f - start) / total, "posing frame " + std::to_string(f));
    set_targets(f);
    if (!options.skip_repeated_poses || f == start || !same_bits(targets, previous_targets) ||
        !same_rotations(rotations, previous_rotations))
      run.clear();
    previous_targets = targets;
    previous_rotations = rotations;
    // Bones only: the ARAP solve on the pseudo mesh and the per-bone Kabsch fit give the bone transforms,
    // which is all an exporter needs. The surface is skinned only when it is kept (or when somebody asks the
    // rig for it afterwards: Rig skins lazily). Skinning a 50k surface used to be most of a frame's time.
    rig.pose_bones(targets, rotations, f == start && !settled ? options.first_iterations : options.iterations);
    ++out.solves;
    if (f >= first) keep_frame(f);
    if (!options.skip_repeated_poses) continue;
    const int period = run.add(rig.pose_state());
    if (period == 0) continue;
    // Frames f + 1 .. g have the same targets as f (g: the run's last frame up to `last`); frame f + j is in
    // the state of frame f + j - period·⌈j / period⌉ of the cycle.
    int g = f;
    while (g < last) {
      set_targets(g + 1);
      if (!same_bits(targets, previous_targets) || !same_rotations(rotations, previous_rotations)) break;
      ++g;
    }
    targets = previous_targets;
    rotations = previous_rotations;
    for (int h = f + 1; h <= g; ++h) {
      if (h < first && h != g) continue;  // only the run's last state matters before the returned range
      if (h % 4096 == 0) report_progress(progress, (h - start) / total, "posing frame " + std::to_string(h));
      rig.set_pose_state(run.state_at(h - f));
      if (h >= first) keep_frame(h);
    }
    f = g;
    run.clear();
  }
  report_progress(progress, 1.0, "posed");
  return out;
}

}  // namespace zoo
