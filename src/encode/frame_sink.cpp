#include "encode/frame_sink.hpp"

#include "core/error.hpp"
#include "encode/ffmpeg_video_sink.hpp"
#include "encode/video_formats.hpp"

extern "C" {
#include <libavutil/pixdesc.h>
}

#include <filesystem>
#include <unistd.h>

namespace cgem::encode {

namespace {

std::string sizeText(int w, int h) {
    return std::to_string(w) + "x" + std::to_string(h);
}

// Everything the user can get wrong is caught here, before a file is created.
void validate(const ContainerSpec& container, const CodecSpec& codec, const VideoSettings& s) {
    const std::string what = std::string(container.label) + " (" + std::string(codec.names.front()) + ")";
    if (s.width <= 0 || s.height <= 0)
        throw InputError("video size must be positive, got " + sizeText(s.width, s.height));
    if (s.fps <= 0) throw InputError("video frame rate must be positive, got " + std::to_string(s.fps));

    if (const AVPixFmtDescriptor* d = av_pix_fmt_desc_get(codec.pixFmt)) {
        const int stepW = 1 << d->log2_chroma_w;
        const int stepH = 1 << d->log2_chroma_h;
        if (s.width % stepW != 0 || s.height % stepH != 0) {
            const std::string need = stepW == 2 && stepH == 2 ? std::string("even width and height")
                                     : "width a multiple of " + std::to_string(stepW) +
                                           " and height a multiple of " + std::to_string(stepH);
            throw InputError(what + " output uses " + av_get_pix_fmt_name(codec.pixFmt) + ", which needs " + need +
                             "; got " + sizeText(s.width, s.height));
        }
    }

    if (s.crf) {
        if (!codec.crf) throw InputError(what + " output has no crf setting");
        if (*s.crf < codec.crf->min || *s.crf > codec.crf->max)
            throw InputError("crf for " + what + " must be in " + std::to_string(codec.crf->min) + ".." +
                             std::to_string(codec.crf->max) + ", got " + std::to_string(*s.crf));
    }
    if (s.bitRate) {
        if (!codec.takesBitRate) throw InputError(what + " output takes no bit rate");
        if (s.crf) throw InputError(what + ": give either a crf or a bit rate, not both");
        if (*s.bitRate < 1000) throw InputError("bit rate must be at least 1000 bits per second, got " +
                                                 std::to_string(*s.bitRate));
    }
}

}  // namespace

std::unique_ptr<FrameSink> openVideoOutput(const std::string& path, const VideoSettings& settings) {
    quietFfmpegLogging();
    const ContainerSpec* container = findContainer(path);
    if (!container) {
        const std::string ext = std::filesystem::path(path).extension().string();
        throw InputError("cannot write video to \"" + path + "\": " +
                         (ext.empty() ? std::string("no file extension") : "unknown extension \"" + ext + "\"") +
                         "; " + supportedOutputsText());
    }
    const CodecSpec* codec = findCodec(*container, settings.codec);
    if (!codec)
        throw InputError("codec \"" + settings.codec + "\" is not available for " + std::string(container->label) +
                         " output; supported: " + supportedCodecsText(*container));
    validate(*container, *codec, settings);
    if (path == kStdoutPath && ::isatty(STDOUT_FILENO))
        throw InputError("refusing to write video to a terminal: redirect standard output or pipe it (e.g. | ffplay -)");
    return std::make_unique<FfmpegVideoSink>(path, *container, *codec, settings);
}

bool isVideoPath(const std::string& path) {
    return findContainer(path) != nullptr;
}

}  // namespace cgem::encode
