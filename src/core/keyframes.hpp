#pragma once
// The keyframe grid every video output follows: a keyframe every 2 s, and an
// encoder restarted there, so a part rendered from a grid frame holds the
// single render's packets (render --frames, cgem plan, cgem concat).
#include <cstdint>

namespace cgem {

inline std::int64_t keyframeInterval(int fps) { return 2 * static_cast<std::int64_t>(fps); }

}  // namespace cgem
