#include "encode/frame_sink.hpp"

#include "core/error.hpp"
#include "encode/ffmpeg_video_sink.hpp"
#include "encode/video_formats.hpp"

extern "C" {
#include <libavutil/pixdesc.h>
}

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

namespace cgem::encode {

namespace fs = std::filesystem;

namespace {

std::string sizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

std::string mebibytes(std::int64_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

// The frame size and rate the codec's rules allow; `what` names the output.
void validateSize(const std::string& what, const CodecSpec& codec, const VideoSettings& s) {
    if (s.width <= 0 || s.height <= 0)
        throw InputError("video size must be positive, got " + sizeText(s.width, s.height));
    if (s.fps <= 0) throw InputError("video frame rate must be positive, got " + std::to_string(s.fps));

    if (const AVPixFmtDescriptor* d = av_pix_fmt_desc_get(codec.pixFmt); d && !(d->flags & AV_PIX_FMT_FLAG_PAL)) {
        const int stepW = 1 << d->log2_chroma_w;
        const int stepH = 1 << d->log2_chroma_h;
        if (s.width % stepW != 0 || s.height % stepH != 0) {
            const std::string need = stepW == 2 && stepH == 2
                                         ? std::string("even width and height")
                                         : "width a multiple of " + std::to_string(stepW) +
                                               " and height a multiple of " + std::to_string(stepH);
            throw InputError(what + " output uses " + av_get_pix_fmt_name(codec.pixFmt) + ", which needs " + need +
                             "; got " + sizeText(s.width, s.height));
        }
    }
    if (codec.sizeMultiple > 1 && (s.width % codec.sizeMultiple != 0 || s.height % codec.sizeMultiple != 0))
        throw InputError(what + " output needs width and height that are multiples of " +
                         std::to_string(codec.sizeMultiple) + "; got " + sizeText(s.width, s.height) +
                         " (e.g. --size 640x480)");
    if (codec.minSide > 0 && (s.width < codec.minSide || s.height < codec.minSide))
        throw InputError(what + " output needs at least " + sizeText(codec.minSide, codec.minSide) + "; got " +
                         sizeText(s.width, s.height));
    if (codec.maxSide > 0 && (s.width >= codec.maxSide || s.height >= codec.maxSide))
        throw InputError(what + " output needs width and height below " + std::to_string(codec.maxSide) + "; got " +
                         sizeText(s.width, s.height));
    if (codec.maxFps > 0 && s.fps > codec.maxFps)
        throw InputError(what + " output plays at most " + std::to_string(codec.maxFps) + " fps (GIF delays are " +
                         "whole hundredths of a second; browsers slow shorter ones down); got " +
                         std::to_string(s.fps) + ": use --fps " + std::to_string(codec.maxFps) + " or less, " +
                         "ideally one that divides 100 (10, 20, 25, 50)");
}

// What an output that keeps its frames until the end (GIF) cannot do.
void validateBuffering(const std::string& what, const CodecSpec& codec, const VideoSettings& s) {
    if (codec.buffersFrames() && s.firstFrame != 0)
        throw InputError(what +
                         " output builds one palette from the whole clip, so it cannot be rendered in parts "
                         "(--frames): render it whole, or render parts as .mp4, .webm or .avi");
    if (codec.buffersFrames() && s.frameCount) {
        const std::int64_t bytes = *s.frameCount * s.width * s.height * 3;
        if (bytes > codec.bufferLimitBytes)
            throw InputError(what + " output keeps every frame until the end to build the clip's palette, at most " +
                             mebibytes(codec.bufferLimitBytes) + "; " + std::to_string(*s.frameCount) + " frames of " +
                             sizeText(s.width, s.height) + " need " + mebibytes(bytes) +
                             ": use a smaller --size or --fps, or .mp4/.webm");
    }
}

// --crf and --bitrate, where the codec has them.
void validateQuality(const std::string& what, const CodecSpec& codec, const VideoSettings& s) {
    if (s.crf) {
        if (!codec.crf)
            throw InputError(what + " output has no quality (--crf) setting" +
                             (codec.takesBitRate ? std::string("; it takes a bit rate") : std::string()));
        if (*s.crf < codec.crf->min || *s.crf > codec.crf->max)
            throw InputError(
                "crf for " + what +
                (codec.crf->meaning ? std::string(", which sets its ") + codec.crf->meaning + "," : std::string()) +
                " must be in " + std::to_string(codec.crf->min) + ".." + std::to_string(codec.crf->max) + ", got " +
                std::to_string(*s.crf));
    }
    if (s.bitRate) {
        if (!codec.takesBitRate) throw InputError(what + " output takes no bit rate");
        if (s.crf) throw InputError(what + ": give either a crf or a bit rate, not both");
        if (*s.bitRate < 1000)
            throw InputError("bit rate must be at least 1000 bits per second, got " + std::to_string(*s.bitRate));
    }
}

// Everything the user can get wrong is caught here, before a file is created.
void validate(const ContainerSpec& container, const CodecSpec& codec, const VideoSettings& s) {
    const std::string what = std::string(container.label) + " (" + std::string(codec.names.front()) + ")";
    validateSize(what, codec, s);
    validateBuffering(what, codec, s);
    validateQuality(what, codec, s);
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// "theora:out/x.webm" is a path (theora is no codec here) whose directory
// "theora:out" will not exist; say what the prefix may have been meant as.
void checkCodecLikePrefix(const std::string& path, const ContainerSpec& container) {
    const auto colon = path.find(':');
    if (colon == std::string::npos || colon == 0 || path.find('/') < colon) return;
    const std::string prefix = path.substr(0, colon);
    for (const char c : prefix)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') return;
    std::string text = path;
    while (text.size() > 1 && text.back() == '/') text.pop_back();
    fs::path dir = fs::path(text).parent_path();
    if (dir.empty()) dir = ".";
    std::error_code ec;
    if (fs::is_directory(dir, ec)) return;
    throw InputError("output directory does not exist: " + dir.string() + " (for " + path + "); if \"" + prefix +
                     "\" is meant as a codec (CODEC:PATH), " + std::string(container.label) +
                     " takes: " + supportedCodecsText(container));
}

}  // namespace

std::unique_ptr<FrameSink> openVideoOutput(const std::string& path, const VideoSettings& settings) {
    quietFfmpegLogging();
    const ContainerSpec* container = findContainer(path);
    if (!container) {
        const std::string ext = std::filesystem::path(path).extension().string();
        throw InputError("cannot write video to \"" + path + "\": " +
                         (ext.empty() ? std::string("no file extension") : "unknown extension \"" + ext + "\"") + "; " +
                         supportedOutputsText());
    }
    const CodecSpec* codec = findCodec(*container, settings.codec);
    if (!codec) {
        const std::string elsewhere = containersTaking(settings.codec);
        throw InputError(
            "codec \"" + settings.codec + "\" is not available for " + std::string(container->label) +
            " output; supported: " + supportedCodecsText(*container) +
            (elsewhere.empty() ? "; " + supportedOutputsText() : "; \"" + settings.codec + "\" is for " + elsewhere));
    }
    checkCodecLikePrefix(path, *container);
    validate(*container, *codec, settings);
    if (!codec->ownEncoder && !avcodec_find_encoder_by_name(codec->encoder))
        throw RuntimeError("cannot write " + path + ": " + missingEncoderText(*codec));
    if (const std::int64_t need = std::int64_t{codec->encoderBytesPerPixel} * settings.width * settings.height;
        need > kMaxEncoderBytes) {
        char gb[32], limit[32];
        std::snprintf(gb, sizeof gb, "%.1f", static_cast<double>(need) / 1e9);
        std::snprintf(limit, sizeof limit, "%.1f", static_cast<double>(kMaxEncoderBytes) / 1e9);
        throw InputError("cannot write " + path + ": " + std::string(codec->names.front()) + " at " +
                         std::to_string(settings.width) + "x" + std::to_string(settings.height) + " needs about " + gb +
                         " GB of encoder memory (" + std::to_string(codec->encoderBytesPerPixel) +
                         " bytes a pixel), over the " + limit + " GB an output may take: use a smaller --size" +
                         (codec->encoderBytesPerPixel > 40 ? " or .mp4 (H.264 needs a fifth of it)" : ""));
    }
    if (path == kStdoutPath && ::isatty(STDOUT_FILENO))
        throw InputError(
            "refusing to write video to a terminal: redirect standard output or pipe it (e.g. | ffplay -)");
    return std::make_unique<FfmpegVideoSink>(path, *container, *codec, settings);
}

bool captionsBesideVideo(const std::string& path) {
    const ContainerSpec* c = findContainer(path);
    return c && c->captionsBeside && path != kStdoutPath;
}

std::string captionsPathFor(const std::string& videoPath) {
    return std::filesystem::path(videoPath).replace_extension(".vtt").string();
}

bool isVideoPath(const std::string& path) { return findContainer(path) != nullptr; }

OutputRequest parseOutputArgument(const std::string& argument) {
    const auto colon = argument.find(':');
    if (colon != std::string::npos && colon + 1 < argument.size()) {
        const std::string prefix = argument.substr(0, colon);
        if (isCodecName(prefix)) return {argument.substr(colon + 1), lower(prefix)};
    }
    return {argument, ""};
}

std::int64_t parseBitRate(const std::string& text) {
    const auto bad = [&] {
        return InputError("bit rate: expected bits per second like 2500000, 2500k or 2.5M; got '" + text + "'");
    };
    double value = 0;
    const char* begin = text.data();
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(begin, end, value, std::chars_format::fixed);
    if (ec != std::errc() || ptr == begin) throw bad();
    double scale = 1;
    if (ptr != end) {
        if (ptr + 1 != end) throw bad();
        switch (*ptr) {
            case 'k':
            case 'K': scale = 1e3; break;
            case 'm':
            case 'M': scale = 1e6; break;
            default: throw bad();
        }
    }
    const double bits = value * scale;
    if (!std::isfinite(bits) || bits < 1000 || bits > 1e12)
        throw InputError("bit rate must be between 1k and 1000000M bits per second; got '" + text + "'");
    return static_cast<std::int64_t>(std::llround(bits));
}

}  // namespace cgem::encode
