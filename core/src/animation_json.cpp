#include "zoo/animation_json.h"

#include <cmath>
#include <string>
#include <string_view>
#include <utility>

#include "animation_clip_fault.h"
#include "enum_names.h"
#include "zoo/error.h"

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
  Eigen::Vector2d pair(const nlohmann::json& j, const std::string& ptr) const {
    if (!j.is_array() || j.size() != 2) fail(ptr, "expected [frames, value], found " + type_of(j));
    return {number(j[0], ptr + "/0"), number(j[1], ptr + "/1")};
  }
  BezierHandle handle(const nlohmann::json& j, const std::string& ptr) const {
    if (!j.is_object()) fail(ptr, "expected an object, found " + type_of(j));
    BezierHandle h;
    for (auto m = j.begin(); m != j.end(); ++m)
      if (m.key() != "type" && m.key() != "left" && m.key() != "right")
        fail(ptr + "/" + m.key(), "unknown key (expected type, left, right)");
    const nlohmann::json& t = member(j, ptr, "type");
    const std::optional<HandleType> ht =
        detail::enum_value(detail::kHandleTypeNames, t.is_string() ? t.get<std::string>() : "");
    if (!ht) fail(ptr + "/type", "expected " + detail::enum_names(detail::kHandleTypeNames) + ", found " + type_of(t));
    h.type = *ht;
    const bool l = j.contains("left"), rr = j.contains("right");
    if (l != rr) fail(ptr, "expected both \"left\" and \"right\" or neither");
    if (l) {
      h.left = pair(j["left"], ptr + "/left");
      h.right = pair(j["right"], ptr + "/right");
    }
    return h;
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
  if (clip.loop) j["loop"] = true;
  j["tracks"] = nlohmann::ordered_json::array();
  for (const AnimationTrack& t : clip.tracks) {
    nlohmann::ordered_json jt;
    if (!t.joint.empty())
      jt["joint"] = t.joint;
    else
      jt["pseudo_vertex"] = t.pseudo_vertex;
    jt["keys"] = nlohmann::ordered_json::array();
    for (const auto& [name, list] : {std::pair{"keys", &t.keys}, std::pair{"bone_head_keys", &t.bone_head_keys}}) {
      if (list->empty() && std::string_view(name) != "keys") continue;
      jt[name] = nlohmann::ordered_json::array();
      for (const AnimationKey& k : *list) {
        nlohmann::ordered_json jk;
        jk["frame"] = k.frame;
        jk["position"] = {k.position.x(), k.position.y(), k.position.z()};
        jk["interpolation"] = interpolation_name(k.interpolation);
        if (k.handles != std::array<BezierHandle, 3>{}) {
          nlohmann::ordered_json jh = nlohmann::ordered_json::array();
          for (const BezierHandle& h : k.handles) {
            nlohmann::ordered_json o;
            o["type"] = handle_type_name(h.type);
            if (!h.left.isZero(0) || !h.right.isZero(0)) {
              o["left"] = {h.left.x(), h.left.y()};
              o["right"] = {h.right.x(), h.right.y()};
            }
            jh.push_back(std::move(o));
          }
          jk["handles"] = std::move(jh);
        }
        jt[name].push_back(std::move(jk));
      }
    }
    for (const auto& [name, list] :
         {std::pair{"rotation_keys", &t.rotation_keys}, std::pair{"bone_rotation_keys", &t.bone_rotation_keys}}) {
      if (list->empty()) continue;
      jt[name] = nlohmann::ordered_json::array();
      for (const RotationKey& k : *list) {
        nlohmann::ordered_json jk;
        jk["frame"] = k.frame;
        jk["rotation"] = {k.rotation.x(), k.rotation.y(), k.rotation.z(), k.rotation.w()};
        jk["interpolation"] = interpolation_name(k.interpolation);
        jt[name].push_back(std::move(jk));
      }
    }
    if (t.extrapolation != Extrapolation::Constant) jt["extrapolation"] = extrapolation_name(t.extrapolation);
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
        if (m.key() != "joint" && m.key() != "pseudo_vertex" && m.key() != "keys" && m.key() != "rotation_keys" &&
            m.key() != "bone_rotation_keys" && m.key() != "bone_head_keys" && m.key() != "extrapolation")
          r.fail(tp + "/" + m.key(),
                 "unknown key (expected joint, pseudo_vertex, keys, rotation_keys, "
                 "bone_rotation_keys, bone_head_keys, extrapolation)");
      if (auto je = jt.find("extrapolation"); je != jt.end()) {
        const std::optional<Extrapolation> e =
            detail::enum_value(detail::kExtrapolationNames, je->is_string() ? je->get<std::string>() : "");
        if (!e)
          r.fail(tp + "/extrapolation",
                 "expected " + detail::enum_names(detail::kExtrapolationNames) + ", found " + type_of(*je));
        tr.extrapolation = *e;
      }
      if (auto jj = jt.find("joint"); jj != jt.end()) {
        if (!jj->is_string() || jj->get<std::string>().empty())
          r.fail(tp + "/joint", "expected a joint name, found " + type_of(*jj));
        tr.joint = jj->get<std::string>();
      }
      if (auto jv = jt.find("pseudo_vertex"); jv != jt.end()) {
        tr.pseudo_vertex = r.integer(*jv, tp + "/pseudo_vertex");
        if (tr.pseudo_vertex < 0) r.fail(tp + "/pseudo_vertex", "expected a vertex index >= 0");
      }
      for (const auto& [list_name, list] :
           {std::pair{"keys", &tr.keys}, std::pair{"bone_head_keys", &tr.bone_head_keys}}) {
        if (list == &tr.bone_head_keys && !jt.contains(list_name)) continue;  // only "keys" is required
        const nlohmann::json& keys = r.member(jt, tp, list_name);
        if (!keys.is_array()) r.fail(tp + "/" + list_name, "expected an array, found " + type_of(keys));
        for (size_t k = 0; k < keys.size(); ++k) {
          const nlohmann::json& jk = keys[k];
          const std::string kp = tp + "/" + list_name + "/" + std::to_string(k);
          if (!jk.is_object()) r.fail(kp, "expected an object, found " + type_of(jk));
          AnimationKey key;
          key.frame = r.number(r.member(jk, kp, "frame"), kp + "/frame");
          const nlohmann::json& p = r.member(jk, kp, "position");
          if (!p.is_array() || p.size() != 3)
            r.fail(kp + "/position", "expected an array of 3 numbers, found " + type_of(p));
          for (int c3 = 0; c3 < 3; ++c3) key.position[c3] = r.number(p[c3], kp + "/position/" + std::to_string(c3));
          if (auto ji = jk.find("interpolation"); ji != jk.end()) {
            const std::string name = ji->is_string() ? ji->get<std::string>() : "";
            const std::optional<Interpolation> i = detail::enum_value(detail::kInterpolationNames, name);
            if (!i)
              r.fail(kp + "/interpolation",
                     "expected " + detail::enum_names(detail::kInterpolationNames) + ", found " + type_of(*ji));
            key.interpolation = *i;
          }
          if (auto jh = jk.find("handles"); jh != jk.end()) {
            if (!jh->is_array() || jh->size() != 3)
              r.fail(kp + "/handles", "expected an array of 3 handles (x, y, z), found " + type_of(*jh));
            for (size_t c3 = 0; c3 < 3; ++c3)
              key.handles[c3] = r.handle((*jh)[c3], kp + "/handles/" + std::to_string(c3));
          }
          for (auto m = jk.begin(); m != jk.end(); ++m)
            if (m.key() != "frame" && m.key() != "position" && m.key() != "interpolation" && m.key() != "handles")
              r.fail(kp + "/" + m.key(), "unknown key (expected frame, position, interpolation, handles)");
          list->push_back(key);
        }
      }
      for (const auto& [name, list] :
           {std::pair{"rotation_keys", &tr.rotation_keys}, std::pair{"bone_rotation_keys", &tr.bone_rotation_keys}}) {
        const auto jr = jt.find(name);
        if (jr == jt.end()) continue;
        if (!jr->is_array()) r.fail(tp + "/" + name, "expected an array, found " + type_of(*jr));
        for (size_t k = 0; k < jr->size(); ++k) {
          const nlohmann::json& jk = (*jr)[k];
          const std::string kp = tp + "/" + name + "/" + std::to_string(k);
          if (!jk.is_object()) r.fail(kp, "expected an object, found " + type_of(jk));
          for (auto m = jk.begin(); m != jk.end(); ++m)
            if (m.key() != "frame" && m.key() != "rotation" && m.key() != "interpolation")
              r.fail(kp + "/" + m.key(), "unknown key (expected frame, rotation, interpolation)");
          RotationKey key;
          key.frame = r.number(r.member(jk, kp, "frame"), kp + "/frame");
          const nlohmann::json& q = r.member(jk, kp, "rotation");
          if (!q.is_array() || q.size() != 4)
            r.fail(kp + "/rotation", "expected a quaternion [x, y, z, w], found " + type_of(q));
          double c4[4];
          for (size_t i = 0; i < 4; ++i) c4[i] = r.number(q[i], kp + "/rotation/" + std::to_string(i));
          key.rotation = Eigen::Quaterniond(c4[3], c4[0], c4[1], c4[2]);
          const double n = key.rotation.norm();
          if (!(n > 1e-12)) r.fail(kp + "/rotation", "the zero quaternion is not a rotation");
          if (std::abs(n - 1) > 1e-6) key.rotation.normalize();  // written unit; a hand-edited file may round
          if (auto ji = jk.find("interpolation"); ji != jk.end()) {
            const std::optional<Interpolation> i =
                detail::enum_value(detail::kInterpolationNames, ji->is_string() ? ji->get<std::string>() : "");
            if (!i)
              r.fail(kp + "/interpolation",
                     "expected " + detail::enum_names(detail::kInterpolationNames) + ", found " + type_of(*ji));
            key.interpolation = *i;
          }
          list->push_back(key);
        }
      }
      c.tracks.push_back(std::move(tr));
    }
  }
  const auto [ptr, msg] = detail::clip_fault(c);
  if (!msg.empty()) r.fail(pointer + ptr, msg);
  return c;
}

}  // namespace zoo
