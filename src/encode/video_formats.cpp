#include "encode/video_formats.hpp"

#include "encode/ffmpeg_support.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace cgem::encode {

namespace {

// x264 frame threads. Fixed rather than "auto" (1.5 x cores) because x264's
// output depends on the thread count: a fixed count makes the same frames give
// the same bytes on every machine, not just on this one.
constexpr int kX264Threads = 4;

constexpr CrfRange kX264Crf{0, 51, 18};

void configureX264(AVCodecContext& ctx, AVDictionary*& opts, const VideoSettings& s) {
    avCheck(av_dict_set(&opts, "preset", "medium", 0), "av_dict_set", "libx264 options");
    avCheck(av_dict_set(&opts, "profile", "high", 0), "av_dict_set", "libx264 options");
    // Constant quality unless a bit rate was asked for (then ctx.bit_rate is set
    // and libx264 runs in average-bitrate mode).
    if (ctx.bit_rate == 0)
        avCheck(av_dict_set_int(&opts, "crf", s.crf.value_or(kX264Crf.defaultValue), 0), "av_dict_set_int",
                "libx264 options");
    ctx.thread_count = kX264Threads;
}

const std::vector<ContainerSpec>& table() {
    static const std::vector<ContainerSpec> rows = {
        {
            ".mp4",
            {".mp4"},
            "mp4",
            // The index goes to the front so players can start before the download ends.
            "movflags=+faststart",
            {
                {{"h264", "libx264"}, "libx264", AV_PIX_FMT_YUV420P, &kX264Crf, true, 0, configureX264},
            },
        },
        {
            ".y4m",
            {".y4m"},
            "yuv4mpegpipe",
            "",
            {
                // FFmpeg 5.1's y4m muxer only takes wrapped AVFrames; the file
                // holds plain planar frames, which demux as "rawvideo". 4:2:0
                // because it is what nearly every y4m consumer reads.
                {{"rawvideo"}, "wrapped_avframe", AV_PIX_FMT_YUV420P, nullptr, false, 0, nullptr},
            },
        },
    };
    return rows;
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

std::string codecNames(const ContainerSpec& c) {
    std::string out;
    for (const CodecSpec& codec : c.codecs) {
        if (!out.empty()) out += ", ";
        out += codec.names.front();
    }
    return out;
}

}  // namespace

const ContainerSpec& stdoutContainer() {
    // Y4M because it needs no seeking and any player can read it from a pipe.
    static const ContainerSpec* y4m = [] {
        for (const ContainerSpec& c : table())
            if (std::string_view(c.muxer) == "yuv4mpegpipe") return &c;
        return static_cast<const ContainerSpec*>(nullptr);
    }();
    return *y4m;
}

const ContainerSpec* findContainer(const std::string& path) {
    if (path == kStdoutPath) return &stdoutContainer();
    const std::string ext = lower(std::filesystem::path(path).extension().string());
    if (ext.empty()) return nullptr;
    for (const ContainerSpec& c : table())
        if (std::find(c.extensions.begin(), c.extensions.end(), ext) != c.extensions.end()) return &c;
    return nullptr;
}

const CodecSpec* findCodec(const ContainerSpec& container, const std::string& name) {
    if (name.empty()) return &container.codecs.front();
    const std::string wanted = lower(name);
    for (const CodecSpec& codec : container.codecs)
        if (std::find(codec.names.begin(), codec.names.end(), wanted) != codec.names.end()) return &codec;
    return nullptr;
}

std::string supportedOutputsText() {
    std::string out = "supported: ";
    for (const ContainerSpec& c : table()) {
        out += c.label;
        out += " (" + codecNames(c) + "), ";
    }
    out += std::string(kStdoutPath) + " (y4m on standard output)";
    return out;
}

std::string supportedCodecsText(const ContainerSpec& container) {
    std::string out;
    for (const CodecSpec& codec : container.codecs) {
        if (!out.empty()) out += ", ";
        out += codec.names.front();
        if (codec.names.size() > 1) {
            out += " (also";
            for (std::size_t i = 1; i < codec.names.size(); ++i) {
                out += i == 1 ? " " : ", ";
                out += codec.names[i];
            }
            out += ")";
        }
    }
    return out;
}

}  // namespace cgem::encode
