#pragma once
// The camera as the project saves it: the `.zoo` file's top-level "editor" object (a key the core keeps
// verbatim in Project::extra) holds {"camera": {"target": [x, y, z], "distance": d, "yaw": deg, "pitch": deg}},
// so reopening a project restores the view. Editor state, not document data: moving the camera is not
// undoable and does not mark the document modified; it is written whenever the project is saved.
#include <nlohmann/json.hpp>

namespace zoo::ui {

class OrbitCamera;

/// The "camera" object of `camera`.
nlohmann::json camera_to_json(const OrbitCamera& camera);
/// Applies a "camera" object. False (the camera unchanged) when it is missing or malformed (not an
/// object, a value not a finite number, a distance <= 0).
bool camera_from_json(const nlohmann::json& j, OrbitCamera& camera);

}  // namespace zoo::ui
