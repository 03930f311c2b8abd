#pragma once
// The table of outputs openVideoOutput knows: which muxer a path selects, which
// codecs that container takes and how each is configured. Adding a format is
// meant to be one ContainerSpec/CodecSpec row plus, where a codec needs private
// options, one configure hook.
#include "encode/frame_sink.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavutil/dict.h>
#include <libavutil/pixfmt.h>
}

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace cgem::encode {

struct CrfRange {
    int min = 0;
    int max = 0;
    int defaultValue = 0;
};

struct CodecSpec {
    // What VideoSettings::codec accepts; names[0] is the one shown in messages.
    std::vector<std::string_view> names;
    const char* encoder = nullptr;  // avcodec_find_encoder_by_name
    AVPixelFormat pixFmt = AV_PIX_FMT_NONE;
    const CrfRange* crf = nullptr;  // null: the codec has no quality knob
    bool takesBitRate = false;
    // FourCC to store instead of the muxer's default (e.g. "DX50" for MPEG-4 in
    // AVI); 0 keeps the default.
    std::uint32_t codecTag = 0;
    // Codec-specific setup after the generic fields are filled in: private
    // options go into opts (passed to avcodec_open2). May be null.
    void (*configure)(AVCodecContext& ctx, AVDictionary*& opts, const VideoSettings& settings) = nullptr;
};

struct ContainerSpec {
    std::string_view label;                    // ".mp4", shown in messages
    std::vector<std::string_view> extensions;  // lower case, with the dot
    const char* muxer = nullptr;               // avformat short name
    // Muxer options in av_dict_parse_string syntax ("key=value:key=value").
    const char* muxerOptions = "";
    std::vector<CodecSpec> codecs;  // codecs[0] is the container's default
};

// The container that writes y4m to standard output when the path is "-".
inline constexpr std::string_view kStdoutPath = "-";

// The row for a path (by extension, case-insensitive; "-" means y4m), or null.
const ContainerSpec* findContainer(const std::string& path);
const ContainerSpec& stdoutContainer();

// The codec row for a VideoSettings::codec name (empty: the default), or null.
const CodecSpec* findCodec(const ContainerSpec& container, const std::string& name);

// "…; supported: .mp4 (h264), .y4m (rawvideo), - (y4m on standard output)".
std::string supportedOutputsText();
// "h264 (also libx264)".
std::string supportedCodecsText(const ContainerSpec& container);

}  // namespace cgem::encode
