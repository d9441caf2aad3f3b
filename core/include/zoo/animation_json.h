#pragma once
// The JSON form of an animation clip (zoo/animation_clip.h): what a `.zoo` project's "animation" object holds.
//
//   { "fps": 24, "first_frame": 0, "last_frame": 23,
//     "tracks": [ { "joint": "foot.L",            "keys": [ { "frame": 0, "position": [x, y, z],
//                                                              "interpolation": "smooth" }, ... ] },
//                 { "pseudo_vertex": 812,        "keys": [ ... ] } ] }
// "interpolation" is "constant" | "linear" | "smooth" (default "smooth"); frames are numbers (fractional
// allowed). Optional "loop": true marks a cycle (AnimationClip::loop; absent = false).
// Optional per key "handles": [hx, hy, hz], each {"type": "auto" | "auto-clamped" | "vector" | "aligned" | "free",
// "left": [frames, value], "right": [frames, value]} (offsets from the key; left/right written when not zero),
// written only when some handle differs from the default (auto, zero offsets); absent = the default.
// Optional per track "rotation_keys": [ { "frame": f, "rotation": [x, y, z, w] (unit quaternion, glTF order),
// "interpolation": "constant" | "linear" | "smooth" } ] and "extrapolation": "constant" | "linear" | "cyclic"
// (absent = constant). Files without them read exactly as before.
#include <nlohmann/json.hpp>

#include <string>

#include "zoo/animation_clip.h"

namespace zoo {

/// The clip as the project's "animation" JSON object (fixed key order).
nlohmann::ordered_json animation_to_json(const AnimationClip& clip);
/// Reads a clip; ParseError "SOURCE: /animation/tracks/2/keys/0/frame: expected a number, found \"x\"" naming the
/// JSON pointer (rooted at `pointer`), also for the faults validate() finds.
/// @param[in] j        the "animation" object
/// @param[in] source   file name for messages (e.g. the project path)
/// @param[in] pointer  JSON pointer of `j` in its file ("/animation")
AnimationClip animation_from_json(const nlohmann::json& j, const std::string& source = "animation",
                                  const std::string& pointer = "/animation");

}  // namespace zoo
