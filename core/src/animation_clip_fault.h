#pragma once
// Internal: the first fault of an animation clip, shared by AnimationClip::validate (InvalidInput) and
// animation_from_json (ParseError naming the JSON pointer).
#include <string>
#include <utility>

#include "zoo/animation_clip.h"

namespace zoo::detail {

/// The first fault of a clip as (JSON pointer suffix below the clip, message), or two empty strings.
std::pair<std::string, std::string> clip_fault(const AnimationClip& clip);

}  // namespace zoo::detail
