#pragma once
// FFmpeg reads and writes files through descriptors cgem opened itself,
// never by name. FFmpeg's file protocol opens with O_TRUNC and follows symlinks, so a
// name it opens is a name an attacker who can write the directory may have
// pointed elsewhere; a descriptor from AtomicOutputPath (O_EXCL | O_NOFOLLOW)
// is the file this process made.
extern "C" {
#include <libavformat/avformat.h>
}

#include "encode/ffmpeg_support.hpp"

#include <string>

namespace cgem::encode {

// Gives `format` (an output context whose muxer writes a file) an AVIOContext
// that writes and seeks `fd`, which stays the caller's. The muxer may re-read
// what it wrote (MP4's faststart pass opens its own URL for reading) through
// the same descriptor; any other file it asks to open is refused with EPERM,
// so no muxer option can make it open a path. Marks the context
// AVFMT_FLAG_CUSTOM_IO: close it with closeOutputIo, not avio_closep.
// Throws RuntimeError naming `displayName` when FFmpeg cannot allocate.
void attachFdOutput(AVFormatContext* format, int fd, const std::string& displayName);

// For a muxer that writes a file per frame (image2, AVFMT_NOFILE): each file
// it opens is created new (O_EXCL | O_NOFOLLOW) in the directory `dirFd`
// (not owned) by its name's last component, whatever directory the URL
// names; reading is refused.
void attachFdDirectory(AVFormatContext* format, int dirFd);

// Opens `path` for a demuxer chosen by the caller (never probed: a file
// named .mp4 that is an HLS playlist is read as MP4, and fails): the file
// must be a regular file (a FIFO or device is refused before it could
// block), read through a descriptor, and the demuxer may open nothing else
// (io_open refuses every name: no playlist entry, reference or sidecar).
// Throws InputError naming the path.
InputFormatContextPtr openFileForDemuxer(const std::string& path, const char* demuxer);

// Flushes and frees format->pb, whichever way it was opened (attachFdOutput
// or avio_open2): 0, or the first error the writes or the close met.
int closeOutputIo(AVFormatContext* format);

}  // namespace cgem::encode
