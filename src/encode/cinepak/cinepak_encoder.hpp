#pragma once
// A Cinepak (FourCC cvid) encoder of our own: RGBA frames in, one Cinepak
// frame per call out, and the picture a decoder shows after it. It knows
// nothing of containers; FfmpegVideoSink muxes what it returns.
//
// The format (Tim Ferguson's "Cinepak (CVID) stream format" and FFmpeg's
// libavcodec/cinepak.c decoder): a frame is horizontal strips; each strip has
// a 256-entry V1 and a 256-entry V4 codebook of 2x2 YUV blocks; each 4x4 block
// is one V1 entry stretched over it, four V4 entries, or (between keyframes)
// left as the previous frame had it.
//
// How this encoder chooses: per strip and frame, k-means codebooks trained
// on the blocks worth coding (all of them on a keyframe, on others only those
// that changed by more than the bits of coding them are worth), then for each
// block the cheapest of skip, V1 and V4 by squared RGB error + lambda * bits,
// error measured on what the decoder will actually show. Codebooks go out in
// full with only the entries used, so a frame where little changed is small.
// Integer arithmetic throughout: the same frames give the same bytes.
#include "core/image.hpp"
#include "encode/packet_encoder.hpp"

#include <cstdint>
#include <vector>

namespace cgem::encode::cinepak {

struct EncoderOptions {
    int keyframeInterval = 60;  // a keyframe every this many frames (the first is one)
    // Rate-distortion trade: squared RGB error (summed over a block's pixels
    // and channels) one bit is worth. Larger: smaller files, more error.
    int lambda = 64;
    int stripRows = 160;  // rows per strip (a multiple of 4; fewer in the last)
    int iterations = 6;  // k-means rounds per codebook
};

// Width and height below this (the frame's 24-bit size then always fits).
inline constexpr int kSideLimit = 4096;

class CinepakEncoder final : public PacketEncoder {
public:
    // Width and height must be positive multiples of 4, below kSideLimit.
    CinepakEncoder(int width, int height, const EncoderOptions& options = {});

    // One Cinepak frame; a keyframe every options.keyframeInterval frames.
    Packet encode(const ImageRGBA8& image) override;

    // What a decoder shows after the last encode(): RGB24, rows top to bottom.
    const std::vector<std::uint8_t>& reconstruction() const { return recon_; }

    int strips() const { return static_cast<int>(strips_.size()); }

private:
    struct Strip {
        int top = 0;
        int rows = 0;
    };
    void encodeStrip(const ImageRGBA8& image, const Strip& strip, bool keyframe);

    int width_;
    int height_;
    EncoderOptions options_;
    std::vector<Strip> strips_;
    std::int64_t frameIndex_ = 0;
    std::vector<std::uint8_t> recon_;
    std::vector<std::uint8_t> out_;
};

}  // namespace cgem::encode::cinepak
