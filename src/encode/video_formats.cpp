#include "encode/video_formats.hpp"

#include "core/keyframes.hpp"
#include "encode/cinepak/cinepak_encoder.hpp"
#include "encode/ffmpeg_support.hpp"

extern "C" {
#include <libavutil/avutil.h>
}

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>

namespace cgem::encode {

namespace {

void setOption(AVDictionary*& opts, const char* key, const char* value, const char* who) {
    avCheck(av_dict_set(&opts, key, value, 0), "av_dict_set", who);
}
void setOption(AVDictionary*& opts, const char* key, std::int64_t value, const char* who) {
    avCheck(av_dict_set_int(&opts, key, value, 0), "av_dict_set_int", who);
}

// ---- H.264 (libx264) -------------------------------------------------------

// x264 frame threads. Fixed rather than "auto" (1.5 x cores) because x264's
// output depends on the thread count: a fixed count makes the same frames give
// the same bytes on every machine, not just on this one.
constexpr int kX264Threads = 4;

constexpr CrfRange kX264Crf{0, 51, 18};

void configureX264(AVCodecContext& ctx, AVDictionary*& opts, const VideoSettings& s) {
    setOption(opts, "preset", "medium", "libx264 options");
    setOption(opts, "profile", "high", "libx264 options");
    // Constant quality unless a bit rate was asked for (then ctx.bit_rate is set
    // and libx264 runs in average-bitrate mode).
    if (!s.bitRate) setOption(opts, "crf", s.crf.value_or(kX264Crf.defaultValue), "libx264 options");
    ctx.thread_count = kX264Threads;
}

// ---- H.265 (libx265) -------------------------------------------------------

// CRF 22 looks about like x264's CRF 18 (x265's scale runs some 4-6 higher for
// the same quality) at roughly two thirds of the size.
constexpr CrfRange kX265Crf{0, 51, 22};

// x265's output depends on its thread pool size and frame-thread count, which
// it otherwise derives from the core count; both fixed, re-encodes are
// byte-identical on any machine. info=0 drops the SEI that records the
// options, which includes the CPU feature mask; log-level=error keeps x265's
// own banner and statistics (not routed through av_log) off stderr.
constexpr const char* kX265Params = "pools=4:frame-threads=2:info=0:log-level=error";

void configureX265(AVCodecContext&, AVDictionary*& opts, const VideoSettings& s) {
    setOption(opts, "preset", "medium", "libx265 options");
    setOption(opts, "profile", "main", "libx265 options");
    if (!s.bitRate) setOption(opts, "crf", s.crf.value_or(kX265Crf.defaultValue), "libx265 options");
    setOption(opts, "x265-params", kX265Params, "libx265 options");
}

// ---- VP9 (libvpx-vp9) ------------------------------------------------------

// libvpx's constant-quality scale; 31 is Google's recommendation for 1080p VOD.
constexpr CrfRange kVp9Crf{0, 63, 31};

void configureVp9(AVCodecContext& ctx, AVDictionary*& opts, const VideoSettings& s) {
    // The realtime deadline at speed 5: on the lesson's frames (2 cores,
    // decomposition and cone sweep at 720p30) 3.5-5x faster than "good" at
    // cpu-used 2, PSNR within 0.02 dB of it, files 17-23 % larger; it made
    // VP9 most of the lesson's build time.
    setOption(opts, "deadline", "realtime", "libvpx-vp9 options");
    setOption(opts, "cpu-used", 5, "libvpx-vp9 options");
    // Row multithreading makes the output independent of the thread count
    // (checked: 2 and 4 threads give the same bytes); the count is fixed anyway.
    setOption(opts, "row-mt", 1, "libvpx-vp9 options");
    ctx.thread_count = 4;
    // crf with no bit rate is libvpx's constant-quality mode ("-b:v 0").
    if (!s.bitRate) setOption(opts, "crf", s.crf.value_or(kVp9Crf.defaultValue), "libvpx-vp9 options");
}

// ---- AV1 (libsvtav1) -------------------------------------------------------

// SVT-AV1's crf is 1..63 (0 means "unset" in FFmpeg 5.1's wrapper).
constexpr CrfRange kAv1Crf{1, 63, 32};

void configureSvtAv1(AVCodecContext&, AVDictionary*& opts, const VideoSettings& s) {
    // Preset 8 of 0..13 (13 fastest): quick, where 4-6 are several times
    // slower for a little better quality per byte.
    setOption(opts, "preset", 8, "libsvtav1 options");
    if (!s.bitRate) setOption(opts, "crf", s.crf.value_or(kAv1Crf.defaultValue), "libsvtav1 options");
    // SVT-AV1 prints its banner straight to stderr unless SVT_LOG says
    // otherwise; 1 = errors only. A value the user set is kept.
    ::setenv("SVT_LOG", "1", 0);
    // SVT-AV1 output does not depend on its thread count (checked: lp=1 and
    // lp=4 give the same bytes), so it keeps its default of all cores.
}

// ---- MPEG-4 Part 2 family (msmpeg4v3, DivX) --------------------------------

// A fixed quantizer is these codecs' constant-quality mode (ffmpeg's -q:v).
// 3 keeps thin lines and labels clean: about 1 Mbit/s for the cone sweep at
// 640x480 (48-49 dB PSNR).
constexpr CrfRange kMpeg4Quantizer{1, 31, 3, "quantizer (qscale, like ffmpeg -q:v)"};

void configureMpegVideo(AVCodecContext& ctx, AVDictionary*& opts, const VideoSettings& s, const char* who) {
    if (!s.bitRate) {
        ctx.flags |= AV_CODEC_FLAG_QSCALE;
        ctx.global_quality = FF_QP2LAMBDA * s.crf.value_or(kMpeg4Quantizer.defaultValue);
    }
    // Rate-distortion macroblock decisions: better pictures per byte, still fast.
    setOption(opts, "mbd", "rd", who);
    ctx.max_b_frames = 0;  // the AVI players these formats are for expect none
    ctx.thread_count = 1;  // slice threads would change the bitstream with the core count
}

void configureMsmpeg4(AVCodecContext& ctx, AVDictionary*& opts, const VideoSettings& s) {
    configureMpegVideo(ctx, opts, s, "msmpeg4 options");
}

void configureDivx(AVCodecContext& ctx, AVDictionary*& opts, const VideoSettings& s) {
    configureMpegVideo(ctx, opts, s, "mpeg4 options");
    // Four motion vectors per macroblock and AC prediction: MPEG-4 Simple
    // Profile tools every DivX decoder has.
    ctx.flags |= AV_CODEC_FLAG_4MV | AV_CODEC_FLAG_AC_PRED;
}

// ---- PNG -------------------------------------------------------------------

void configurePng(AVCodecContext& ctx, AVDictionary*& opts, const VideoSettings&) {
    // Each row gets the filter that compresses it best.
    setOption(opts, "pred", "mixed", "png options");
    // Frame threads: every PNG is independent, so the bytes do not depend on it.
    ctx.thread_count = 4;
}

// ---- Cinepak (encode/cinepak) ---------------------------------------------

std::unique_ptr<PacketEncoder> makeCinepakEncoder(const VideoSettings& s) {
    cinepak::EncoderOptions options;
    options.keyframeInterval = static_cast<int>(keyframeInterval(s.fps));  // the grid, as FFmpeg's encoders
    return std::make_unique<cinepak::CinepakEncoder>(s.width, s.height, options);
}

constexpr std::uint32_t fourcc(const char (&s)[5]) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(s[0])) |
           static_cast<std::uint32_t>(static_cast<unsigned char>(s[1])) << 8 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(s[2])) << 16 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(s[3])) << 24;
}

// GIF keeps every frame (RGB24) until finish(): 1 GiB is 1165 frames of
// 640x480, 38 s at 30 fps, far more than a slide GIF needs.
constexpr std::int64_t kGifBufferLimit = std::int64_t{1} << 30;

const std::vector<ContainerSpec>& table() {
    static const std::vector<ContainerSpec> rows = {
        {
            .label = ".mp4",
            .extensions = {".mp4"},
            .muxer = "mp4",
            .joinable = true,
            .subtitleEncoder = "mov_text",
            .captionsBeside = true,
            // The index goes to the front so players can start before the download ends.
            .muxerOptions = "movflags=+faststart",
            .codecs =
                {
                    {.names = {"h264", "libx264"},
                     .encoder = "libx264",
                     .library = "libx264",
                     .debianPackage = "libx264-164",
                     .pixFmt = AV_PIX_FMT_YUV420P,
                     .crf = &kX264Crf,
                     .takesBitRate = true,
                     .encoderBytesPerPixel = 24,
                     .configure = configureX264},
                    // hvc1 rather than FFmpeg's default hev1: parameter sets
                    // only in the sample description, which Apple's players require.
                    {.names = {"hevc", "h265", "libx265"},
                     .encoder = "libx265",
                     .library = "libx265",
                     .debianPackage = "libx265-199",
                     .pixFmt = AV_PIX_FMT_YUV420P,
                     .crf = &kX265Crf,
                     .takesBitRate = true,
                     .codecTag = fourcc("hvc1"),
                     .encoderBytesPerPixel = 28,
                     .configure = configureX265},
                },
        },
        {
            .label = ".webm",
            .extensions = {".webm"},
            .muxer = "webm",
            .joinable = true,
            .subtitleEncoder = "webvtt",
            .captionsBeside = true,
            .codecs =
                {
                    {.names = {"vp9", "libvpx-vp9"},
                     .encoder = "libvpx-vp9",
                     .library = "libvpx",
                     .debianPackage = "libvpx7",
                     .pixFmt = AV_PIX_FMT_YUV420P,
                     .crf = &kVp9Crf,
                     .takesBitRate = true,
                     .encoderBytesPerPixel = 124,
                     .configure = configureVp9},
                    {.names = {"av1", "libsvtav1", "svt-av1"},
                     .encoder = "libsvtav1",
                     .library = "libsvtav1",
                     .debianPackage = "libsvtav1enc1",
                     .pixFmt = AV_PIX_FMT_YUV420P,
                     .crf = &kAv1Crf,
                     .takesBitRate = true,
                     .minSide = 64,  // SVT-AV1: "Source Width/Height must be at least 64"
                     .encoderBytesPerPixel = 120,
                     .configure = configureSvtAv1},
                },
        },
        {
            .label = ".avi",
            .extensions = {".avi"},
            .muxer = "avi",
            .joinable = true,
            .captionsBeside = true,  // AVI has no text track players agree on
            .timestampsFromZero = true,
            .codecs =
                {
                    // Cinepak codes RGB in 4x4 blocks. Our own encoder
                    // (encode/cinepak): FFmpeg's takes about a second a
                    // 640x480 frame; ours is some hundred times faster at
                    // the same quality (scripts/studies/cinepak-study.sh).
                    {.names = {"cinepak", "cvid"},
                     .ownEncoder = &makeCinepakEncoder,
                     .ownCodecId = AV_CODEC_ID_CINEPAK,
                     .pixFmt = AV_PIX_FMT_RGB24,
                     .codecTag = fourcc("cvid"),
                     .sizeMultiple = 4,
                     .maxSide = cinepak::kSideLimit},
                    // "Microsoft MPEG-4" v3; FFmpeg's AVI muxer tags it MP43.
                    // H.263-derived, so chroma sits between luma samples.
                    {.names = {"msmpeg4v3", "msmpeg4", "mp43"},
                     .encoder = "msmpeg4",
                     .pixFmt = AV_PIX_FMT_YUV420P,
                     .crf = &kMpeg4Quantizer,
                     .takesBitRate = true,
                     .codecTag = fourcc("MP43"),
                     .chromaLocation = AVCHROMA_LOC_CENTER,
                     .configure = configureMsmpeg4},
                    // MPEG-4 Part 2 tagged as DivX 5 (FFmpeg's default tag is FMP4).
                    {.names = {"divx", "dx50", "mpeg4"},
                     .encoder = "mpeg4",
                     .pixFmt = AV_PIX_FMT_YUV420P,
                     .crf = &kMpeg4Quantizer,
                     .takesBitRate = true,
                     .codecTag = fourcc("DX50"),
                     .maxSide = 8192,  // FFmpeg's mpeg4 encoder refuses 8192 and up (avcodec_open2: EINVAL)
                     .configure = configureDivx},
                },
        },
        {
            .label = ".gif",
            .extensions = {".gif"},
            .muxer = "gif",
            .muxerOptions = "loop=0",  // loop forever
            .codecs =
                {
                    // GIF delays are whole centiseconds and browsers slow
                    // delays under 2 cs down to 10 cs: at most 50 fps.
                    {.names = {"gif"},
                     .encoder = "gif",
                     .pixFmt = AV_PIX_FMT_PAL8,
                     .maxFps = 50,
                     .bufferLimitBytes = kGifBufferLimit},
                },
        },
        {
            .label = "DIR/",
            .extensions = {},
            .muxer = "image2",
            // Frame i is frame_<i>.png, counting from 0 like the timestamps.
            .muxerOptions = "start_number=0",
            .codecs =
                {
                    // RGBA like the stills `cgem still` writes.
                    {.names = {"png"}, .encoder = "png", .pixFmt = AV_PIX_FMT_RGBA, .configure = configurePng},
                },
            .framePattern = "frame_%05d.png",
        },
        {
            .label = ".y4m",
            .extensions = {".y4m"},
            .muxer = "yuv4mpegpipe",
            .codecs =
                {
                    // FFmpeg 5.1's y4m muxer only takes wrapped AVFrames; the file
                    // holds plain planar frames, which demux as "rawvideo". 4:2:0
                    // because it is what nearly every y4m consumer reads.
                    {.names = {"rawvideo"}, .encoder = "wrapped_avframe", .pixFmt = AV_PIX_FMT_YUV420P},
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

std::string versionText(unsigned v) {
    return std::to_string(AV_VERSION_MAJOR(v)) + "." + std::to_string(AV_VERSION_MINOR(v)) + "." +
           std::to_string(AV_VERSION_MICRO(v));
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
    if (!path.empty() && path.back() == '/') {
        for (const ContainerSpec& c : table())
            if (c.isDirectory()) return &c;
        return nullptr;
    }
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

CodecChoice codecFor(const std::string& path, const std::string& codec) {
    const ContainerSpec* container = findContainer(path);
    if (!container) return {false, ""};
    const CodecSpec* spec = findCodec(*container, codec);
    return {true, spec ? std::string(spec->names.front()) : std::string()};
}

bool isCodecName(const std::string& name) {
    if (name.empty()) return false;
    for (const ContainerSpec& c : table())
        if (findCodec(c, name)) return true;
    return false;
}

std::string containersTaking(const std::string& codecName) {
    std::string out;
    if (codecName.empty()) return out;
    for (const ContainerSpec& c : table()) {
        if (!findCodec(c, codecName)) continue;
        if (!out.empty()) out += ", ";
        out += c.label;
    }
    return out;
}

std::string supportedOutputsText() {
    std::string out = "supported: ";
    for (const ContainerSpec& c : table()) {
        out += c.label;
        out += " (";
        out += codecNames(c);
        out += "), ";
    }
    out += kStdoutPath;
    out += " (y4m on standard output)";
    return out;
}

std::string codecChoicesText() {
    std::string out;
    for (const ContainerSpec& c : table()) {
        if (!out.empty()) out += ", ";
        out += c.label;
        for (std::size_t i = 0; i < c.codecs.size(); ++i) {
            out += i == 0 ? " " : "|";
            out += c.codecs[i].names.front();
        }
    }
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

std::string missingEncoderText(const CodecSpec& codec) {
    const std::string debianLibavcodec = "libavcodec" + std::to_string(LIBAVCODEC_VERSION_MAJOR);
    std::string msg =
        "this FFmpeg (libavcodec " + versionText(avcodec_version()) + ") has no \"" + codec.encoder + "\" encoder; ";
    if (codec.library) {
        msg += "Debian 12's " + debianLibavcodec + " has it, built with " + codec.library + " (package " +
               codec.debianPackage + "): install " + debianLibavcodec + " and " + codec.debianPackage +
               " (scripts/install-deps.sh does), or use an FFmpeg configured with --enable-" + codec.library;
    } else {
        msg += "it is part of FFmpeg itself, so this is a reduced build: install Debian 12's " + debianLibavcodec +
               " (scripts/install-deps.sh does)";
    }
    return msg;
}

}  // namespace cgem::encode
