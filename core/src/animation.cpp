#include "zoo/animation.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "zoo/error.h"
#include "zoo/project.h"

namespace zoo {

const char* interpolation_name(Interpolation i) {
  switch (i) {
    case Interpolation::Constant: return "constant";
    case Interpolation::Linear: return "linear";
    case Interpolation::Smooth: return "smooth";
  }
  return "smooth";
}

// ---- tracks ---------------------------------------------------------------------------------------------

void AnimationTrack::set_key(const AnimationKey& key) {
  if (!std::isfinite(key.frame) || !key.position.allFinite())
    throw InvalidInput("animation: key of " + label() + " at frame " + std::to_string(key.frame) + " is not finite");
  auto it = std::lower_bound(keys.begin(), keys.end(), key.frame,
                             [](const AnimationKey& k, double f) { return k.frame < f; });
  if (it != keys.end() && it->frame == key.frame)
    *it = key;
  else
    keys.insert(it, key);
}

std::string AnimationTrack::label() const {
  if (!joint.empty()) return "joint '" + joint + "'";
  return "pseudo vertex " + std::to_string(pseudo_vertex);
}

namespace {

/// Catmull-Rom tangent (per frame) at key k; zero at the ends (clamped).
Vec3 tangent(const std::vector<AnimationKey>& keys, size_t k) {
  if (k == 0 || k + 1 >= keys.size()) return Vec3::Zero();
  return (keys[k + 1].position - keys[k - 1].position) / (keys[k + 1].frame - keys[k - 1].frame);
}

}  // namespace

std::optional<Vec3> AnimationTrack::evaluate(double frame) const {
  if (keys.empty()) return std::nullopt;
  if (!(frame > keys.front().frame)) return keys.front().position;  // also NaN
  if (frame >= keys.back().frame) return keys.back().position;
  // Segment k: keys[k].frame <= frame < keys[k + 1].frame.
  auto it = std::upper_bound(keys.begin(), keys.end(), frame, [](double f, const AnimationKey& k) { return f < k.frame; });
  const size_t k = static_cast<size_t>(it - keys.begin()) - 1;
  const AnimationKey& a = keys[k];
  const AnimationKey& b = keys[k + 1];
  const double dt = b.frame - a.frame;
  const double s = (frame - a.frame) / dt;
  switch (a.interpolation) {
    case Interpolation::Constant: return a.position;
    case Interpolation::Linear: return Vec3((1 - s) * a.position + s * b.position);
    case Interpolation::Smooth: {
      const double s2 = s * s, s3 = s2 * s;
      const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
      return Vec3(h00 * a.position + h10 * dt * tangent(keys, k) + h01 * b.position + h11 * dt * tangent(keys, k + 1));
    }
  }
  return a.position;
}

// ---- clip -----------------------------------------------------------------------------------------------

const AnimationTrack* AnimationClip::find_joint(const std::string& joint) const {
  for (const AnimationTrack& t : tracks)
    if (!t.joint.empty() && t.joint == joint) return &t;
  return nullptr;
}
AnimationTrack* AnimationClip::find_joint(const std::string& joint) {
  return const_cast<AnimationTrack*>(static_cast<const AnimationClip&>(*this).find_joint(joint));
}

namespace {

/// The first fault of a clip as (JSON pointer suffix, message), or empty.
std::pair<std::string, std::string> clip_fault(const AnimationClip& c) {
  if (!std::isfinite(c.fps) || c.fps <= 0) return {"/fps", "expected a positive number, found " + std::to_string(c.fps)};
  if (c.last_frame < c.first_frame)
    return {"/last_frame", "last frame " + std::to_string(c.last_frame) + " is before the first frame " +
                               std::to_string(c.first_frame)};
  std::set<std::string> joints;
  std::set<int> vertices;
  for (size_t t = 0; t < c.tracks.size(); ++t) {
    const AnimationTrack& tr = c.tracks[t];
    const std::string tp = "/tracks/" + std::to_string(t);
    if (tr.joint.empty() && tr.pseudo_vertex < 0)
      return {tp, "a track names no handle (expected \"joint\" or a \"pseudo_vertex\" >= 0)"};
    if (!tr.joint.empty() && tr.pseudo_vertex >= 0)
      return {tp, "a track names both joint '" + tr.joint + "' and pseudo vertex " + std::to_string(tr.pseudo_vertex)};
    if (!tr.joint.empty() ? !joints.insert(tr.joint).second : !vertices.insert(tr.pseudo_vertex).second)
      return {tp, "a second track for " + tr.label()};
    for (size_t k = 0; k < tr.keys.size(); ++k) {
      const AnimationKey& key = tr.keys[k];
      const std::string kp = tp + "/keys/" + std::to_string(k);
      if (!std::isfinite(key.frame)) return {kp + "/frame", "not a finite number"};
      if (!key.position.allFinite()) return {kp + "/position", "not finite"};
      if (k > 0 && !(key.frame > tr.keys[k - 1].frame))
        return {kp + "/frame", "frame " + std::to_string(key.frame) + " of " + tr.label() +
                                   " is not after the previous key's frame " + std::to_string(tr.keys[k - 1].frame)};
    }
  }
  return {};
}

std::string type_of(const nlohmann::json& j) {
  std::string d = j.dump();
  if (d.size() > 40) d = d.substr(0, 37) + "...";
  return d;
}

struct Reader {
  std::string source;
  [[noreturn]] void fail(const std::string& ptr, const std::string& msg) const {
    throw ParseError(source, 0, ptr + ": " + msg);
  }
  const nlohmann::json& member(const nlohmann::json& obj, const std::string& ptr, const char* key) const {
    auto it = obj.find(key);
    if (it == obj.end()) fail(ptr, std::string("missing \"") + key + "\"");
    return *it;
  }
  double number(const nlohmann::json& j, const std::string& ptr) const {
    if (!j.is_number()) fail(ptr, "expected a number, found " + type_of(j));
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(ptr, "expected a finite number");
    return v;
  }
  int integer(const nlohmann::json& j, const std::string& ptr) const {
    if (!j.is_number_integer()) fail(ptr, "expected an integer, found " + type_of(j));
    const auto v = j.get<long long>();
    if (v < -1000000000LL || v > 1000000000LL) fail(ptr, "integer out of range: " + std::to_string(v));
    return static_cast<int>(v);
  }
};

}  // namespace

void AnimationClip::validate() const {
  const auto [ptr, msg] = clip_fault(*this);
  if (!msg.empty()) throw InvalidInput("animation: " + ptr + ": " + msg);
}

nlohmann::ordered_json animation_to_json(const AnimationClip& clip) {
  nlohmann::ordered_json j;
  j["fps"] = clip.fps;
  j["first_frame"] = clip.first_frame;
  j["last_frame"] = clip.last_frame;
  if (clip.loop) j["loop"] = true;
  j["tracks"] = nlohmann::ordered_json::array();
  for (const AnimationTrack& t : clip.tracks) {
    nlohmann::ordered_json jt;
    if (!t.joint.empty())
      jt["joint"] = t.joint;
    else
      jt["pseudo_vertex"] = t.pseudo_vertex;
    jt["keys"] = nlohmann::ordered_json::array();
    for (const AnimationKey& k : t.keys) {
      nlohmann::ordered_json jk;
      jk["frame"] = k.frame;
      jk["position"] = {k.position.x(), k.position.y(), k.position.z()};
      jk["interpolation"] = interpolation_name(k.interpolation);
      jt["keys"].push_back(std::move(jk));
    }
    j["tracks"].push_back(std::move(jt));
  }
  return j;
}

AnimationClip animation_from_json(const nlohmann::json& j, const std::string& source, const std::string& pointer) {
  const Reader r{source};
  if (!j.is_object()) r.fail(pointer, "expected an object, found " + type_of(j));
  AnimationClip c;
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key() != "fps" && it.key() != "first_frame" && it.key() != "last_frame" && it.key() != "tracks" &&
        it.key() != "loop")
      r.fail(pointer + "/" + it.key(), "unknown key (expected fps, first_frame, last_frame, loop, tracks)");
  if (auto it = j.find("loop"); it != j.end()) {
    if (!it->is_boolean()) r.fail(pointer + "/loop", "expected true or false, found " + type_of(*it));
    c.loop = it->get<bool>();
  }
  c.fps = r.number(r.member(j, pointer, "fps"), pointer + "/fps");
  c.first_frame = r.integer(r.member(j, pointer, "first_frame"), pointer + "/first_frame");
  c.last_frame = r.integer(r.member(j, pointer, "last_frame"), pointer + "/last_frame");
  if (auto it = j.find("tracks"); it != j.end()) {
    const std::string tsp = pointer + "/tracks";
    if (!it->is_array()) r.fail(tsp, "expected an array, found " + type_of(*it));
    for (size_t t = 0; t < it->size(); ++t) {
      const nlohmann::json& jt = (*it)[t];
      const std::string tp = tsp + "/" + std::to_string(t);
      if (!jt.is_object()) r.fail(tp, "expected an object, found " + type_of(jt));
      AnimationTrack tr;
      for (auto m = jt.begin(); m != jt.end(); ++m)
        if (m.key() != "joint" && m.key() != "pseudo_vertex" && m.key() != "keys")
          r.fail(tp + "/" + m.key(), "unknown key (expected joint, pseudo_vertex, keys)");
      if (auto jj = jt.find("joint"); jj != jt.end()) {
        if (!jj->is_string() || jj->get<std::string>().empty())
          r.fail(tp + "/joint", "expected a joint name, found " + type_of(*jj));
        tr.joint = jj->get<std::string>();
      }
      if (auto jv = jt.find("pseudo_vertex"); jv != jt.end()) {
        tr.pseudo_vertex = r.integer(*jv, tp + "/pseudo_vertex");
        if (tr.pseudo_vertex < 0) r.fail(tp + "/pseudo_vertex", "expected a vertex index >= 0");
      }
      const nlohmann::json& keys = r.member(jt, tp, "keys");
      if (!keys.is_array()) r.fail(tp + "/keys", "expected an array, found " + type_of(keys));
      for (size_t k = 0; k < keys.size(); ++k) {
        const nlohmann::json& jk = keys[k];
        const std::string kp = tp + "/keys/" + std::to_string(k);
        if (!jk.is_object()) r.fail(kp, "expected an object, found " + type_of(jk));
        AnimationKey key;
        key.frame = r.number(r.member(jk, kp, "frame"), kp + "/frame");
        const nlohmann::json& p = r.member(jk, kp, "position");
        if (!p.is_array() || p.size() != 3) r.fail(kp + "/position", "expected an array of 3 numbers, found " + type_of(p));
        for (int c3 = 0; c3 < 3; ++c3) key.position[c3] = r.number(p[c3], kp + "/position/" + std::to_string(c3));
        if (auto ji = jk.find("interpolation"); ji != jk.end()) {
          const std::string name = ji->is_string() ? ji->get<std::string>() : "";
          if (name == "constant")
            key.interpolation = Interpolation::Constant;
          else if (name == "linear")
            key.interpolation = Interpolation::Linear;
          else if (name == "smooth")
            key.interpolation = Interpolation::Smooth;
          else
            r.fail(kp + "/interpolation", "expected \"constant\", \"linear\" or \"smooth\", found " + type_of(*ji));
        }
        for (auto m = jk.begin(); m != jk.end(); ++m)
          if (m.key() != "frame" && m.key() != "position" && m.key() != "interpolation")
            r.fail(kp + "/" + m.key(), "unknown key (expected frame, position, interpolation)");
        tr.keys.push_back(key);
      }
      c.tracks.push_back(std::move(tr));
    }
  }
  const auto [ptr, msg] = clip_fault(c);
  if (!msg.empty()) r.fail(pointer + ptr, msg);
  return c;
}

std::optional<AnimationClip> project_animation(const Project& project, const std::string& project_path) {
  if (project.animation.is_null()) return std::nullopt;
  return animation_from_json(project.animation, project_path, "/animation");
}

void set_project_animation(Project& project, const AnimationClip& clip) {
  clip.validate();
  project.animation = nlohmann::json::parse(animation_to_json(clip).dump());
}

// ---- baking ---------------------------------------------------------------------------------------------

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
  auto set_targets = [&](int f) {
    for (size_t h = 0; h < handles.size(); ++h) {
      if (track_of[h] < 0) continue;
      if (auto v = clip.tracks[static_cast<size_t>(track_of[h])].evaluate(f))
        targets.row(static_cast<Eigen::Index>(h)) = v->transpose();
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
        rig.pose_bones(targets, pass == 0 && f == clip.first_frame ? options.first_iterations : options.iterations);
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
    rig.pose_bones(targets, f == start && !settled ? options.first_iterations : options.iterations);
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
