#pragma once
// Small C++ helpers around the FFmpeg C API, shared by the encoder and its
// tests: owning pointers with the right free functions, and one way of turning
// a negative FFmpeg return code into a cgem::RuntimeError.
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/frame.h>
#include <libswscale/swscale.h>
}

#include <memory>
#include <string>
#include <string_view>

namespace cgem::encode {

// The text of an FFmpeg error code (av_err2str is a C compound literal and does
// not compile as C++).
std::string avErrorText(int errnum);

// Throws RuntimeError("<context>: <call> failed: <av_strerror text>").
[[noreturn]] void throwAvError(std::string_view call, int errnum, std::string_view context);

// Passes non-negative results through; any negative one becomes a RuntimeError
// naming the call.
inline int avCheck(int ret, std::string_view call, std::string_view context) {
    if (ret < 0) throwAvError(call, ret, context);
    return ret;
}

struct CodecContextDeleter {
    void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct FrameDeleter {
    void operator()(AVFrame* f) const { av_frame_free(&f); }
};
struct PacketDeleter {
    void operator()(AVPacket* p) const { av_packet_free(&p); }
};
struct SwsContextDeleter {
    void operator()(SwsContext* s) const { sws_freeContext(s); }
};
// Output contexts: also closes the AVIOContext we opened (avio_open2 or
// attachFdOutput), if finish() did not.
struct OutputFormatContextDeleter {
    void operator()(AVFormatContext* f) const;
};
// Demuxer contexts from avformat_open_input; `io` keeps a custom
// AVIOContext (openFileForDemuxer's) alive until the context is closed.
struct InputFormatContextDeleter {
    std::shared_ptr<void> io;
    void operator()(AVFormatContext* f) const { avformat_close_input(&f); }
};

using CodecContextPtr = std::unique_ptr<AVCodecContext, CodecContextDeleter>;
using FramePtr = std::unique_ptr<AVFrame, FrameDeleter>;
using PacketPtr = std::unique_ptr<AVPacket, PacketDeleter>;
using SwsContextPtr = std::unique_ptr<SwsContext, SwsContextDeleter>;
using OutputFormatContextPtr = std::unique_ptr<AVFormatContext, OutputFormatContextDeleter>;
using InputFormatContextPtr = std::unique_ptr<AVFormatContext, InputFormatContextDeleter>;

// Owns an AVDictionary; FFmpeg calls take &dict.d and may replace it.
struct Dictionary {
    AVDictionary* d = nullptr;
    Dictionary() = default;
    Dictionary(const Dictionary&) = delete;
    Dictionary& operator=(const Dictionary&) = delete;
    ~Dictionary() { av_dict_free(&d); }
};

// Lowers FFmpeg's global log level to errors, once per process, so encoder
// chatter (x264's banner and statistics) stays off stderr.
void quietFfmpegLogging();

}  // namespace cgem::encode
