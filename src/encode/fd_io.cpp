#include "encode/fd_io.hpp"

#include "core/error.hpp"
#include "encode/ffmpeg_support.hpp"

extern "C" {
#include <libavutil/mem.h>
}

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fcntl.h>
#include <memory>
#include <new>
#include <sys/stat.h>
#include <unistd.h>

namespace cgem::encode {

namespace {

// FFmpeg 7 made the write callback's buffer const.
#if LIBAVFORMAT_VERSION_MAJOR >= 61
using WriteBuffer = const std::uint8_t*;
#else
using WriteBuffer = std::uint8_t*;
#endif

constexpr int kBufferSize = 1 << 16;

// What an AVIOContext over a descriptor reads, writes and seeks. Writes go at
// the descriptor's own offset; a reader keeps its own with pread, so the
// faststart pass can read while the writer's offset stays where the muxer put it.
struct FdState {
    int fd = -1;
    std::int64_t readPos = -1;  // -1: this context writes
    bool ownsFd = false;  // a frame file of a sequence, closed with its context
};

int writePacket(void* opaque, WriteBuffer buf, int size) {
    const int fd = static_cast<FdState*>(opaque)->fd;
    int done = 0;
    while (done < size) {
        const ssize_t n = ::write(fd, buf + done, static_cast<std::size_t>(size - done));
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return AVERROR(errno);
        if (n == 0) return AVERROR(ENOSPC);
        done += static_cast<int>(n);
    }
    return done;
}

int readPacket(void* opaque, std::uint8_t* buf, int size) {
    auto* state = static_cast<FdState*>(opaque);
    for (;;) {
        const ssize_t n = ::pread(state->fd, buf, static_cast<std::size_t>(size), state->readPos);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return AVERROR(errno);
        if (n == 0) return AVERROR_EOF;
        state->readPos += n;
        return static_cast<int>(n);
    }
}

std::int64_t seekTo(void* opaque, std::int64_t offset, int whence) {
    auto* state = static_cast<FdState*>(opaque);
    whence &= ~AVSEEK_FORCE;
    if (whence == AVSEEK_SIZE) {
        struct stat st {};
        return ::fstat(state->fd, &st) == 0 ? static_cast<std::int64_t>(st.st_size) : AVERROR(errno);
    }
    if (state->readPos < 0) {
        const off_t at = ::lseek(state->fd, static_cast<off_t>(offset), whence);
        return at < 0 ? AVERROR(errno) : static_cast<std::int64_t>(at);
    }
    std::int64_t base = 0;
    if (whence == SEEK_CUR)
        base = state->readPos;
    else if (whence == SEEK_END)
        base = seekTo(opaque, 0, AVSEEK_SIZE);
    else if (whence != SEEK_SET)
        return AVERROR(EINVAL);
    if (base < 0) return base;
    if (base + offset < 0) return AVERROR(EINVAL);
    state->readPos = base + offset;
    return state->readPos;
}

AVIOContext* contextOver(FdState* state, bool write) {
    auto* buffer = static_cast<unsigned char*>(av_malloc(kBufferSize));
    if (!buffer) return nullptr;
    AVIOContext* pb = avio_alloc_context(buffer, kBufferSize, write ? 1 : 0, state, write ? nullptr : &readPacket,
                                         write ? &writePacket : nullptr, &seekTo);
    if (!pb) av_free(buffer);
    return pb;
}

// Frees a context contextOver made, its buffer and its state.
int freeContext(AVIOContext** pb) {
    if (!*pb) return 0;
    if ((*pb)->write_flag) avio_flush(*pb);
    int error = (*pb)->error;
    auto* state = static_cast<FdState*>((*pb)->opaque);
    if (state->ownsFd && ::close(state->fd) != 0 && error >= 0) error = AVERROR(errno);
    delete state;
    av_freep(&(*pb)->buffer);
    avio_context_free(pb);
    return error;
}

// The muxer's own file, opened again for reading (faststart); nothing else.
int openForMuxer(AVFormatContext* s, AVIOContext** pb, const char* url, int flags, AVDictionary** /*options*/) {
    const auto* writer = static_cast<const FdState*>(s->opaque);
    if (!writer || (flags & AVIO_FLAG_WRITE) || !s->url || std::strcmp(url, s->url) != 0) return AVERROR(EPERM);
    auto* state = new (std::nothrow) FdState{writer->fd, 0};
    if (!state) return AVERROR(ENOMEM);
    *pb = contextOver(state, false);
    if (!*pb) {
        delete state;
        return AVERROR(ENOMEM);
    }
    return 0;
}

int closeForMuxer(AVFormatContext* /*s*/, AVIOContext* pb) { return freeContext(&pb); }

// A new frame file in the sequence's directory, created through its
// descriptor, by the name's last component alone.
int openInDirectory(AVFormatContext* s, AVIOContext** pb, const char* url, int flags, AVDictionary** /*options*/) {
    const int dirFd = static_cast<int>(reinterpret_cast<std::intptr_t>(s->opaque)) - 1;
    if (dirFd < 0 || !(flags & AVIO_FLAG_WRITE) || (flags & AVIO_FLAG_READ)) return AVERROR(EPERM);
    const char* slash = std::strrchr(url, '/');
    const char* name = slash ? slash + 1 : url;
    if (*name == '\0' || std::strcmp(name, ".") == 0 || std::strcmp(name, "..") == 0) return AVERROR(EINVAL);
    const int fd = ::openat(dirFd, name, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd < 0) return AVERROR(errno);
    auto* state = new (std::nothrow) FdState{fd, -1, true};
    if (!state || !(*pb = contextOver(state, true))) {
        ::close(fd);
        delete state;
        return AVERROR(ENOMEM);
    }
    return 0;
}

}  // namespace

void attachFdOutput(AVFormatContext* format, int fd, const std::string& displayName) {
    auto* state = new (std::nothrow) FdState{fd, -1};
    if (!state) throwAvError("avio_alloc_context", AVERROR(ENOMEM), displayName);
    format->pb = contextOver(state, true);
    if (!format->pb) {
        delete state;
        throwAvError("avio_alloc_context", AVERROR(ENOMEM), displayName);
    }
    format->flags |= AVFMT_FLAG_CUSTOM_IO;
    format->opaque = state;  // io_open's way to the descriptor (nested muxers share opaque)
    format->io_open = &openForMuxer;
    format->io_close2 = &closeForMuxer;
}

void attachFdDirectory(AVFormatContext* format, int dirFd) {
    // The descriptor itself is the opaque value (plus one, so 0 stays "none"):
    // nothing to allocate, nothing to free with the context.
    // NOLINTNEXTLINE(performance-no-int-to-ptr): a number, never dereferenced
    format->opaque = reinterpret_cast<void*>(static_cast<std::intptr_t>(dirFd) + 1);
    format->io_open = &openInDirectory;
    format->io_close2 = &closeForMuxer;
}

namespace {

int refuseEveryName(AVFormatContext*, AVIOContext**, const char*, int, AVDictionary**) { return AVERROR(EPERM); }

// What an input context's deleter must free besides itself: the AVIOContext
// made here (avformat_close_input leaves a custom one to its owner).
struct InputIo {
    AVIOContext* pb = nullptr;
    ~InputIo() { freeContext(&pb); }
};

}  // namespace

InputFormatContextPtr openFileForDemuxer(const std::string& path, const char* demuxer) {
    const AVInputFormat* format = av_find_input_format(demuxer);
    if (!format) throw RuntimeError("this FFmpeg build has no " + std::string(demuxer) + " demuxer");
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) throw InputError("cannot open " + path + ": " + std::strerror(errno));
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        throw InputError("cannot open " + path + ": not a regular file");
    }
    auto* state = new (std::nothrow) FdState{fd, 0, true};
    AVIOContext* pb = state ? contextOver(state, false) : nullptr;
    if (!pb) {
        ::close(fd);
        delete state;
        throw RuntimeError("cannot open " + path + ": out of memory");
    }
    auto io = std::make_shared<InputIo>();
    io->pb = pb;
    AVFormatContext* ctx = avformat_alloc_context();
    if (!ctx) throw RuntimeError("cannot open " + path + ": out of memory");
    ctx->pb = pb;
    ctx->flags |= AVFMT_FLAG_CUSTOM_IO;
    ctx->io_open = &refuseEveryName;
    const int ret = avformat_open_input(&ctx, path.c_str(), format, nullptr);  // frees ctx on failure
    if (ret < 0) throw InputError("cannot read " + path + " as " + demuxer + ": " + avErrorText(ret));
    return InputFormatContextPtr(ctx, InputFormatContextDeleter{std::move(io)});
}

int closeOutputIo(AVFormatContext* format) {
    if (!format->pb) return 0;
    if (!(format->flags & AVFMT_FLAG_CUSTOM_IO)) return avio_closep(&format->pb);
    format->opaque = nullptr;  // freed with the writer's state
    return freeContext(&format->pb);
}

}  // namespace cgem::encode
