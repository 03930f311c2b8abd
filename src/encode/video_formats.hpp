#pragma once
// The table of outputs openVideoOutput knows: which muxer a path selects, which
// codecs that container takes and how each is configured. Adding a format is
// meant to be one ContainerSpec/CodecSpec row plus, where a codec needs private
// options, one configure hook.
#include "encode/frame_sink.hpp"
#include "encode/packet_encoder.hpp"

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

// The range and default of what VideoSettings::crf sets for a codec.
struct CrfRange {
    int min = 0;
    int max = 0;
    int defaultValue = 0;
    // What the number sets when it is not a crf as such, for messages
    // ("quantizer (qscale, like ffmpeg -q:v)"); null for a crf.
    const char* meaning = nullptr;
};

// What one output's encoder may take, estimated from the frame size
// (CodecSpec::encoderBytesPerPixel): a 9440x9440 VP9 output took 10.1 GB for
// two frames. 3 GiB holds VP9 and AV1 at 4K, H.264 and HEVC past 8K.
inline constexpr std::int64_t kMaxEncoderBytes = std::int64_t{3} << 30;

struct CodecSpec {
    // What VideoSettings::codec accepts; names[0] is the one shown in messages.
    std::vector<std::string_view> names;
    const char* encoder = nullptr;  // avcodec_find_encoder_by_name; null with ownEncoder
    // Our own encoder instead of FFmpeg's, and the codec the stream then says
    // it holds (FFmpeg's decoders read it).
    PacketEncoderFactory ownEncoder = nullptr;
    AVCodecID ownCodecId = AV_CODEC_ID_NONE;
    // Who provides the encoder, for the message when this FFmpeg lacks it:
    // the external library FFmpeg links ("libx265"), or null for FFmpeg's own.
    const char* library = nullptr;
    const char* debianPackage = nullptr;  // the library's Debian 12 package ("libx265-199")
    AVPixelFormat pixFmt = AV_PIX_FMT_NONE;
    const CrfRange* crf = nullptr;  // null: the codec has no quality knob
    bool takesBitRate = false;
    // FourCC to store instead of the muxer's default (e.g. "DX50" for MPEG-4 in
    // AVI); 0 keeps the default.
    std::uint32_t codecTag = 0;
    // Where 4:2:0 chroma samples sit, written in the stream where the format
    // can say so and used by the RGB -> YUV conversion.
    AVChromaLocation chromaLocation = AVCHROMA_LOC_LEFT;
    // Size rules beyond the pixel format's chroma subsampling (0: none).
    int sizeMultiple = 0;  // width and height must be multiples of this
    int minSide = 0;  // width and height must be at least this
    int maxSide = 0;  // and below this
    int maxFps = 0;
    // The encoder's own memory for a frame size, bytes a pixel, as measured
    // (peak RSS of two 2048x2048 frames, less what a Y4M render takes):
    // VP9 at realtime speed 5 about 121, SVT-AV1 116, x265 24, x264 20.
    // openVideoOutput refuses a size whose estimate is over
    // kMaxEncoderBytes before it opens anything. 0: negligible.
    int encoderBytesPerPixel = 0;
    // GIF: frames are kept (as RGB24) until finish(), which builds one palette
    // for the clip and then encodes; at most this many bytes of them.
    std::int64_t bufferLimitBytes = 0;
    // Codec-specific setup after the generic fields are filled in: private
    // options go into opts (passed to avcodec_open2). May be null.
    void (*configure)(AVCodecContext& ctx, AVDictionary*& opts, const VideoSettings& settings) = nullptr;

    bool buffersFrames() const { return bufferLimitBytes > 0; }
};

struct ContainerSpec {
    std::string_view label;  // ".mp4", shown in messages
    std::vector<std::string_view> extensions;  // lower case, with the dot
    const char* muxer = nullptr;  // avformat short name
    // Whether concat joins parts of it (and so renders tag the file with
    // which frames it holds: part_tag.hpp). Not GIF (one palette for the
    // whole clip), an image sequence or Y4M (copy or cat those).
    bool joinable = false;
    // Captions (VideoSettings::captions) as a subtitle track, by this encoder
    // ("mov_text" in MP4, "webvtt" in WebM); null: the container has none.
    const char* subtitleEncoder = nullptr;
    // Whether a video of this container gets its captions as NAME.vtt beside
    // it (the HTML5 <track> file): the video files, not GIF, PNGs or Y4M.
    bool captionsBeside = false;
    // AVI numbers frames from its start and pads a later first timestamp with
    // empty frames: a part's timestamps start at 0 there (concat renumbers).
    bool timestampsFromZero = false;
    // Muxer options in av_dict_parse_string syntax ("key=value:key=value").
    const char* muxerOptions = "";
    std::vector<CodecSpec> codecs;  // codecs[0] is the container's default
    // An image sequence: the path names a directory ("DIR/") and the muxer
    // writes one file per frame, named by this av_get_frame_filename pattern.
    const char* framePattern = nullptr;

    bool isDirectory() const { return framePattern != nullptr; }
};

// The container that writes y4m to standard output when the path is "-".
inline constexpr std::string_view kStdoutPath = "-";

// The row for a path (by extension, case-insensitive; "-" means y4m; a path
// ending in '/' is a directory for an image sequence), or null.
const ContainerSpec* findContainer(const std::string& path);
const ContainerSpec& stdoutContainer();

// The codec row for a VideoSettings::codec name (empty: the default), or null.
const CodecSpec* findCodec(const ContainerSpec& container, const std::string& name);

// The containers with a codec of this name, "" when none: ".webm" for "vp9".
std::string containersTaking(const std::string& codecName);

// "supported: .mp4 (h264, hevc), ..., - (y4m on standard output)".
std::string supportedOutputsText();
// "h264 (also libx264), hevc (also h265, libx265)".
std::string supportedCodecsText(const ContainerSpec& container);

// "libx265 encoder: ... install ..." for a codec this FFmpeg build lacks.
std::string missingEncoderText(const CodecSpec& codec);

}  // namespace cgem::encode
