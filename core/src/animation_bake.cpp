#include "zoo/animation_bake.h"

#include <algorithm>
#include <string>

#include "zoo/error.h"

namespace zoo {

std::vector<int> track_handle_vertices(const Rig& rig, const AnimationClip& clip) {
  std::vector<int> out;
  const int nv = static_cast<int>(rig.pseudo_mesh().mesh.V.rows());
  for (size_t t = 0; t < clip.tracks.size(); ++t) {
    const AnimationTrack& tr = clip.tracks[t];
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
      if (out[a] == out[b])
        throw InvalidInput("animation: tracks " + std::to_string(a) + " and " + std::to_string(b) +
                           " move the same handle (pseudo vertex " + std::to_string(out[a]) + ")");
  return out;
}

BakedClip bake(Rig& rig, const AnimationClip& clip, int first, int last, const BakeOptions& options,
               const ProgressCallback& progress) {
  clip.validate();
  if (first > last)
    throw InvalidInput("bake: first frame " + std::to_string(first) + " is after the last frame " + std::to_string(last));
  if (options.iterations < 0 || options.first_iterations < 0) throw InvalidInput("bake: negative iteration count");
  const std::vector<int> tracked = track_handle_vertices(rig, clip);

  // Handle set: the rig's handles, then tracked ones it lacks. Un-keyed handles keep their current target.
  std::vector<int> handles = rig.handles();
  const Points current = rig.handle_positions();
  std::vector<int> track_of;  // per handle: track index or -1
  track_of.assign(handles.size(), -1);
  for (size_t t = 0; t < tracked.size(); ++t) {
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
  if (handles != rig.handles()) rig.set_handles(handles);
  rig.reset_pose();

  BakedClip out;
  out.first_frame = first;
  out.fps = clip.fps;
  out.frames.reserve(static_cast<size_t>(last - first + 1));
  const int start = std::min(first, clip.first_frame);
  const double total = static_cast<double>(last - start + 1);
  Points targets = still;
  for (int f = start; f <= last; ++f) {
    report_progress(progress, (f - start) / total, "posing frame " + std::to_string(f));
    for (size_t h = 0; h < handles.size(); ++h) {
      if (track_of[h] < 0) continue;
      if (auto v = clip.tracks[static_cast<size_t>(track_of[h])].evaluate(f))
        targets.row(static_cast<Eigen::Index>(h)) = v->transpose();
    }
    // Bones only: the ARAP solve on the pseudo mesh and the per-bone Kabsch fit give the bone transforms,
    // which is all an exporter needs. The surface is skinned only when it is kept (or when somebody asks the
    // rig for it afterwards: Rig skins lazily). Skinning a 50k surface used to be most of a frame's time.
    rig.pose_bones(targets, f == start ? options.first_iterations : options.iterations);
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
