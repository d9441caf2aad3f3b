#pragma once
// The JSON form of an animation clip (zoo/animation_clip.h): what a `.zoo` project's "animation" object holds.
//
//   { "fps": 24, "first_frame": 0, "last_frame": 23,
//     "tracks": [ { "joint": "foot.L",            "keys": [ { "frame": 0, "position": [x, y, z],
//                                                              "interpolation": "smooth" }, ... ] },
//                 { "pseudo_vertex": 812,        "keys": [ ... ] } ] }
// "interpolation" is "constant" | "linear" | "smooth" (default "smooth"); frames are numbers (fractional allowed).
#include <nlohmann/json.hpp>

#include <optional>
#include <string>

#include "zoo/animation_clip.h"

namespace zoo {

struct Project;

/// The clip as the project's "animation" JSON object (fixed key order).
nlohmann::ordered_json animation_to_json(const AnimationClip& clip);
/// Reads a clip; ParseError "SOURCE: /animation/tracks/2/keys/0/frame: expected a number, found \"x\"" naming the
/// JSON pointer (rooted at `pointer`), also for the faults validate() finds.
/// @param[in] j        the "animation" object
/// @param[in] source   file name for messages (e.g. the project path)
/// @param[in] pointer  JSON pointer of `j` in its file ("/animation")
AnimationClip animation_from_json(const nlohmann::json& j, const std::string& source = "animation",
                                  const std::string& pointer = "/animation");

/// The project's clip, or nullopt when it has none (animation null). ParseError as animation_from_json.
std::optional<AnimationClip> project_animation(const Project& project, const std::string& project_path = "project");
/// Stores the clip in project.animation (validated first).
void set_project_animation(Project& project, const AnimationClip& clip);

}  // namespace zoo
