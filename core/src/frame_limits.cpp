#include "zoo/frame_limits.h"

#include "zoo/error.h"

namespace zoo {

void check_frame_number(long long frame, const std::string& what) {
  if (frame < -kMaxFrameNumber || frame > kMaxFrameNumber)
    throw InvalidInput(what + ": frame " + std::to_string(frame) + " is beyond ±" + std::to_string(kMaxFrameNumber));
}

void check_frame_range(long long first, long long last, const std::string& what) {
  check_frame_number(first, what);
  check_frame_number(last, what);
  if (first > last)
    throw InvalidInput(what + ": first frame " + std::to_string(first) + " is after the last frame " +
                       std::to_string(last));
  if (last - first + 1 > kMaxClipFrames)
    throw InvalidInput(what + ": frames " + std::to_string(first) + ".." + std::to_string(last) + " are " +
                       std::to_string(last - first + 1) + " frames; at most " + std::to_string(kMaxClipFrames) +
                       " are baked or exported at once");
}

}  // namespace zoo
