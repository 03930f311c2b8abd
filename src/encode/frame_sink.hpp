#pragma once
// Video outputs. An encoder consumes finished RGBA images, one per frame, in
// order; it knows nothing of scenes or rendering.
#include "core/image.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace cgem::encode {

struct VideoSettings {
    int width = 0;
    int height = 0;
    int fps = 30;
    std::string codec;                 // empty: the container's default codec
    std::optional<int> crf;            // quality override where the codec has one
    std::optional<std::int64_t> bitRate;  // bits per second, where the codec takes one
};

// Something that takes frames: open in the factory, write() each frame, then
// finish(). Destroying a sink without finish() abandons the output: nothing is
// left under the final name.
class FrameSink {
public:
    virtual ~FrameSink() = default;
    virtual void write(const ImageRGBA8& frame) = 0;
    // Flushes the encoder, writes the trailer and moves the file into place.
    virtual void finish() = 0;
    // Frames accepted so far.
    virtual std::int64_t framesWritten() const = 0;
};

// Opens an output chosen by the path: ".mp4" (H.264), ".y4m" (raw
// yuv4mpegpipe), or "-" (y4m on standard output). Throws cgem::InputError for
// an unknown extension or codec (the message lists the supported choices) and
// cgem::RuntimeError when FFmpeg fails.
std::unique_ptr<FrameSink> openVideoOutput(const std::string& path, const VideoSettings& settings);

// True when openVideoOutput knows this path's extension (or it is "-").
bool isVideoPath(const std::string& path);

}  // namespace cgem::encode
