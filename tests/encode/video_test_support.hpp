#pragma once
// Test helpers: synthetic frames, and an independent decoder (libavformat +
// libavcodec + libswscale) to read the encoder's output back as RGBA. The
// scratch folder and file reads are tests/support/'s.
#include "core/error.hpp"
#include "core/image.hpp"
#include "encode/ffmpeg_support.hpp"
#include "encode/frame_sink.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace cgem::encode::test {

// Smooth gradients that shift with the frame index plus a brighter square that
// moves; opaque. Smooth so 4:2:0 and H.264 errors stay small and predictable.
ImageRGBA8 makeFrame(int width, int height, int index);
std::vector<ImageRGBA8> makeFrames(int width, int height, int count);

// Opens path, writes every frame, finishes (expecting frames.size() written).
void encodeTo(const std::string& path, const VideoSettings& settings, const std::vector<ImageRGBA8>& frames);

// The message of the InputError fn throws ("" and a test failure otherwise).
template <class Fn>
std::string inputErrorOf(Fn fn) {
    try {
        fn();
    } catch (const InputError& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "expected InputError, got: " << e.what();
        return "";
    }
    ADD_FAILURE() << "expected InputError, nothing thrown";
    return "";
}

struct DecodedVideo {
    std::string formatName;
    AVCodecID codecId = AV_CODEC_ID_NONE;
    std::uint32_t codecTag = 0;  // FourCC as stored, 0 when the container has none
    int width = 0;
    int height = 0;
    AVPixelFormat pixFmt = AV_PIX_FMT_NONE;
    int profile = 0;
    AVRational avgFrameRate{0, 1};
    AVRational rFrameRate{0, 1};
    std::int64_t nbFrames = 0;  // from the container, 0 when it does not say
    AVColorSpace colorspace = AVCOL_SPC_UNSPECIFIED;
    AVColorPrimaries primaries = AVCOL_PRI_UNSPECIFIED;
    AVColorTransferCharacteristic transfer = AVCOL_TRC_UNSPECIFIED;
    AVColorRange range = AVCOL_RANGE_UNSPECIFIED;
    AVChromaLocation chromaLocation = AVCHROMA_LOC_UNSPECIFIED;
    std::vector<ImageRGBA8> frames;  // every decoded frame, converted to RGBA
};

// "DX50" for a FourCC; "" for 0.
std::string fourccText(std::uint32_t tag);

// Decodes every frame of the file's first video stream. Frames are converted
// with the matrix and range their tags say, FFmpeg's defaults when untagged.
DecodedVideo decodeVideo(const std::filesystem::path& file);

struct PixelError {
    double meanAbs = 0;
    int maxAbs = 0;
};
// Over the R, G and B channels of all pixels.
PixelError compareRgb(const ImageRGBA8& a, const ImageRGBA8& b);

// Every frame within maxMean / below maxAbs of the expected one.
void expectFramesClose(const std::vector<ImageRGBA8>& expected, const std::vector<ImageRGBA8>& actual, double maxMean,
                       int maxAbs);

}  // namespace cgem::encode::test
