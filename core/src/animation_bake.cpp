#include "zoo/animation_bake.h"

#include <algorithm>
#include <string>

#include "zoo/error.h"
#include "zoo/frame_limits.h"

namespace zoo {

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
    still.row(static_cast<Eigen::Index>(h)) =
        h < static_cast<size_t>(current.rows()) ? Vec3(current.row(static_cast<Eigen::Index>(h)).transpose())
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
  if (clip.loop && start == clip.first_frame) {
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
    Points previous;
    for (int pass = 0; pass < std::max(options.loop_passes, 1); ++pass) {
      report_progress(progress, 0.0, "settling the loop (pass " + std::to_string(pass + 1) + ")");
      if (pass > 0) rig.translate_pose(-shift);
      for (int f = clip.first_frame; f <= clip.last_frame; ++f) {
        set_targets(f);
        rig.pose_bones(targets, rotations, pass == 0 && f == clip.first_frame ? options.first_iterations : options.iterations);
      }
      const Points& P = rig.posed_pseudo();
      if (!P.allFinite()) throw InvalidInput("bake: the looping clip's pose is not finite (the pose did not converge)");
      if (pass > 0 && (P - previous).cwiseAbs().maxCoeff() <= options.loop_tolerance * diagonal) break;
      previous = P;
    }
    settled = true;
    rig.translate_pose(-shift);  // frame first_frame continues from last_frame as frame last_frame + 1 would
  }
  for (int f = start; f <= last; ++f) {
    report_progress(progress, (f - start) / total, "posing frame " + std::to_string(f));
    set_targets(f);
    // Bones only: the ARAP solve on the pseudo mesh and the per-bone Kabsch fit give the bone transforms,
    // which is all an exporter needs. The surface is skinned only when it is kept (or when somebody asks the
    // rig for it afterwards: Rig skins lazily). Skinning a 50k surface used to be most of a frame's time.
    rig.pose_bones(targets, rotations, f == start && !settled ? options.first_iterations : options.iterations);
    if (f >= first) {
      // Finite bone transforms give a finite surface (the rest surface and the weights are finite), so this
      // is the check the surface test was, without skinning.
      const std::vector<Eigen::Isometry3d>& T = rig.bone_transforms();
      for (size_t b = 0; b < T.size(); ++b)
        if (!T[b].matrix().allFinite())
          throw InvalidInput("bake: frame " + std::to_string(f) + ": the transform of bone " + std::to_string(b) +
                             " is not finite (the pose did not converge)");
      out.frames.push_back(T);
      if (options.keep_surfaces) {
        const Points& P = rig.posed_surface();
        if (!P.allFinite()) throw InvalidInput("bake: frame " + std::to_string(f) + ": the posed surface is not finite");
        out.surfaces.push_back(P);
      }
    }
  }
  report_progress(progress, 1.0, "posed");
  return out;
}

}  // namespace zoo
