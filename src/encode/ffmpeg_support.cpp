#include "encode/ffmpeg_support.hpp"

#include "core/error.hpp"
#include "encode/fd_io.hpp"

extern "C" {
#include <libavutil/error.h>
#include <libavutil/log.h>
}

#include <mutex>

namespace cgem::encode {

std::string avErrorText(int errnum) {
    char buf[AV_ERROR_MAX_STRING_SIZE] = {};
    if (av_strerror(errnum, buf, sizeof buf) < 0) return "error code " + std::to_string(errnum);
    return buf;
}

void throwAvError(std::string_view call, int errnum, std::string_view context) {
    std::string msg;
    if (!context.empty()) {
        msg += context;
        msg += ": ";
    }
    msg += call;
    msg += " failed: ";
    msg += avErrorText(errnum);
    throw RuntimeError(msg);
}

void OutputFormatContextDeleter::operator()(AVFormatContext* f) const {
    if (f->oformat && !(f->oformat->flags & AVFMT_NOFILE)) closeOutputIo(f);
    avformat_free_context(f);
}

void quietFfmpegLogging() {
    static std::once_flag once;
    std::call_once(once, [] { av_log_set_level(AV_LOG_ERROR); });
}

}  // namespace cgem::encode
