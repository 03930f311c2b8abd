#pragma once
// Every limit and constant the layers share, defined once: the loader checks
// scene files against them, the CLI its options, the renderer its buffers.
#include <cstddef>
#include <numbers>

namespace cgem {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kRadPerDeg = kPi / 180.0;

inline constexpr int kMaxFrameSide = 16384;  // pixels per side of a frame
inline constexpr int kMaxFps = 240;  // frames per second
inline constexpr double kMaxDurationSec = 3600.0;  // one scene's length
inline constexpr std::size_t kMaxSceneFileBytes = 4u << 20;  // refused before parsing
// YAML nodes of a scene with every alias expanded: what the reader and the
// evaluator walk. A 4 MiB file without aliases has fewer.
inline constexpr std::size_t kMaxSceneNodes = 1u << 20;
// One caption's text as written (before ${...} values): a cue is read in a
// few seconds, and the subtitle encoders take a packet of at most 64 KiB of
// it escaped (WebVTT writes a '<' as 4 bytes), so a longer one would pass
// check and fail in the middle of a render.
inline constexpr std::size_t kMaxCaptionBytes = 1000;
// Shapes and texts one frame may draw, counting what copies draw on the way.
inline constexpr std::size_t kMaxDrawnItemsPerFrame = 1u << 18;

}  // namespace cgem
