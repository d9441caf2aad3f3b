#include "zoo/animation_json.h"

#include <cmath>
#include <string>

#include "animation_clip_fault.h"
#include "zoo/error.h"
#include "zoo/project.h"

namespace zoo {

namespace {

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

nlohmann::ordered_json animation_to_json(const AnimationClip& clip) {
  nlohmann::ordered_json j;
  j["fps"] = clip.fps;
  j["first_frame"] = clip.first_frame;
  j["last_frame"] = clip.last_frame;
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
    if (it.key() != "fps" && it.key() != "first_frame" && it.key() != "last_frame" && it.key() != "tracks")
      r.fail(pointer + "/" + it.key(), "unknown key (expected fps, first_frame, last_frame, tracks)");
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
  const auto [ptr, msg] = detail::clip_fault(c);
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

}  // namespace zoo
