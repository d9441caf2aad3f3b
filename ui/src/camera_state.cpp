#include "zoo/ui/camera_state.h"

#include "zoo/ui/camera.h"

namespace zoo::ui {

nlohmann::json camera_to_json(const OrbitCamera& c) {
  return {{"target", {c.target().x(), c.target().y(), c.target().z()}},
          {"distance", c.distance()},
          {"yaw", c.yaw_degrees()},
          {"pitch", c.pitch_degrees()}};
}

bool camera_from_json(const nlohmann::json& j, OrbitCamera& camera) {
  if (!j.is_object()) return false;
  const auto number = [&](const char* key, double* out) {
    auto it = j.find(key);
    if (it == j.end() || !it->is_number()) return false;
    *out = it->get<double>();
    return true;
  };
  double d = 0, yaw = 0, pitch = 0;
  if (!number("distance", &d) || !number("yaw", &yaw) || !number("pitch", &pitch)) return false;
  auto t = j.find("target");
  if (t == j.end() || !t->is_array() || t->size() != 3) return false;
  Vec3 target;
  for (int k = 0; k < 3; ++k) {
    if (!(*t)[static_cast<size_t>(k)].is_number()) return false;
    target[k] = (*t)[static_cast<size_t>(k)].get<double>();
  }
  return camera.set_view(target, d, yaw, pitch);
}

}  // namespace zoo::ui
