#pragma once
// An encoder of our own (rather than one of FFmpeg's): one compressed packet
// per frame, in order, no delay. FfmpegVideoSink muxes what it makes.
#include "core/image.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>

namespace cgem::encode {

struct VideoSettings;

class PacketEncoder {
public:
    virtual ~PacketEncoder() = default;
    struct Packet {
        const std::uint8_t* data = nullptr;  // valid until the next encode()
        std::size_t size = 0;
        bool keyframe = false;
    };
    virtual Packet encode(const ImageRGBA8& frame) = 0;
};

using PacketEncoderFactory = std::unique_ptr<PacketEncoder> (*)(const VideoSettings& settings);

}  // namespace cgem::encode
