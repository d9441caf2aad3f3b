#pragma once
// Bounds on frame numbers and frame ranges, by design: every frame number a file or a command line gives is
// checked against them before any work, so that no input makes baking run for hours, allocate without end or
// overflow an int (`--frames -2147483648:2147483647`, a key or a clip at frame 1e9).
//   |frame| <= kMaxFrameNumber   (10 million: 4.8 days at 24 fps)
//   a clip, an exported range, and the frames baked to reach one (from the clip's first frame, warm-started:
//   animation.h) hold at most kMaxClipFrames frames (100,000: 69 minutes at 24 fps)
#include <string>

namespace zoo {

inline constexpr long long kMaxFrameNumber = 10'000'000;
inline constexpr long long kMaxClipFrames = 100'000;

/// InvalidInput "WHAT: frame F is beyond ±10000000" unless |frame| <= kMaxFrameNumber.
void check_frame_number(long long frame, const std::string& what);

/// InvalidInput naming WHAT unless both ends pass check_frame_number, first <= last and the range holds at most
/// kMaxClipFrames frames. 64-bit arithmetic throughout: no overflow for any int input.
void check_frame_range(long long first, long long last, const std::string& what);

}  // namespace zoo
