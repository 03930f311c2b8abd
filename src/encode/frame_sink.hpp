#pragma once
// Video outputs. An encoder consumes finished RGBA images, one per frame, in
// order; it knows nothing of scenes or rendering.
#include "core/cancel.hpp"
#include "core/image.hpp"
#include "core/stage_times.hpp"
#include "core/timed_text.hpp"
#include "encode/part_tag.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

struct AVFormatContext;  // FFmpeg's output context, for VideoSettings::closeOutput

namespace cgem::encode {

struct VideoSettings {
    int width = 0;
    int height = 0;
    int fps = 30;
    std::string codec;  // empty: the container's default codec
    std::optional<int> crf;  // quality override where the codec has one
    std::optional<std::int64_t> bitRate;  // bits per second, where the codec takes one
    // How many frames the caller will write, when it knows: outputs that keep
    // frames until finish() (GIF) refuse a clip that would not fit up front
    // instead of after rendering it.
    std::optional<std::int64_t> frameCount;
    // Asked while finishing (a GIF's palette and encoding take a while) and
    // just before the file is moved into place: when it asks, finish()
    // throws Cancelled and the file is not committed (the temporary goes).
    StopToken stop;
    // Closes the written file's I/O context; empty means encode::closeOutputIo.
    // Replaceable so a test can make closing fail and see that nothing is
    // moved into place.
    std::function<int(AVFormatContext*)> closeOutput;
    // Flushes the file to disk before it is moved into place; empty means
    // fsync. Replaceable so a test can see it is called, and failing, stops
    // the commit.
    std::function<int(int fd)> syncOutput;
    // When set, colour conversion and encoding add their time here.
    StageTimes* times = nullptr;
    // The frame index of the first write() (a part rendered with --frames A-B:
    // A). Timestamps count from it. Every output restarts its encoder on the
    // keyframe grid (frame indices that are multiples of 2 s), in every render,
    // so the packets of a part that starts on the grid are those a single
    // render makes there, and parts join into the single render (concat).
    std::int64_t firstFrame = 0;
    // Which frames of what this output holds, written into the file where
    // its container is joinable (see part_tag.hpp); none: no tag.
    std::optional<PartTag> part;
    // A subtitle track in containers that have one (MP4: mov_text, WebM:
    // WebVTT); others ignore them (see captionsBesideVideo).
    Captions captions;
};

// Something that takes frames: open in the factory, write() each frame, then
// finish(). Destroying a sink without finish() abandons the output: nothing is
// left under the final name.
class FrameSink {
public:
    virtual ~FrameSink() = default;
    virtual void write(const ImageRGBA8& frame) = 0;
    // The frame written last, once more (a held frame: `frame` is the same
    // picture). An output that keeps what it made of the last frame reuses it;
    // the default writes `frame` again.
    virtual void writeRepeat(const ImageRGBA8& frame) { write(frame); }
    // Flushes the encoder, writes the trailer and closes the output, which is
    // then complete but still under its temporary name. After complete(),
    // only commit() is left, which does no encoding and asks for no stop: a
    // render with several outputs completes them all before committing any,
    // so a failure or a stop in one leaves every final name as it was.
    virtual void complete() = 0;
    // Moves the completed output into place (a rename). Throws when the
    // output was not completed.
    virtual void commit() = 0;
    // Both, for an output on its own.
    void finish() {
        complete();
        commit();
    }
    // Frames accepted so far.
    virtual std::int64_t framesWritten() const = 0;
};

// Opens an output chosen by the path and settings.codec:
//   .mp4  h264 (default), hevc          .webm  vp9 (default), av1
//   .avi  cinepak (default), msmpeg4v3, divx
//   .gif  gif (one palette for the clip)
//   DIR/  png: a PNG sequence DIR/frame_00000.png, ... (a path ending in '/')
//   .y4m  rawvideo;  "-": y4m on standard output
// Throws cgem::InputError for an unknown extension or codec, a codec the
// container cannot hold, or settings the codec cannot take (the message lists
// the supported choices), and cgem::RuntimeError when this FFmpeg lacks the
// encoder (the message names the package) or FFmpeg fails.
std::unique_ptr<FrameSink> openVideoOutput(const std::string& path, const VideoSettings& settings);

// Whether a video written to `path` gets its captions as a .vtt file beside
// it: .mp4, .webm and .avi do; GIF, PNG sequences and Y4M do not.
bool captionsBesideVideo(const std::string& path);
// That file's name: the video's with .vtt for its extension (a.mp4 -> a.vtt).
std::string captionsPathFor(const std::string& videoPath);

// True when openVideoOutput knows this path's extension (or it is "-" or a
// directory path ending in '/').
bool isVideoPath(const std::string& path);

// One -o argument: "PATH" or "CODEC:PATH", where CODEC is one of the codec
// names openVideoOutput knows (case-insensitive), so one render can feed, say,
// "cinepak:a.avi" and "divx:b.avi". A prefix that is not a codec name is part
// of the path ("a:b/x.y4m" is a file in directory "a:b"); write "./h264:x.mp4"
// for a file whose name starts with a codec name and a colon.
struct OutputRequest {
    std::string path;
    std::string codec;  // empty: none given
};
OutputRequest parseOutputArgument(const std::string& argument);

// What an output at `path` would be encoded with, `codec` asked for ("":
// the container's default), by the format table: whether the path's format
// is known, and the codec's main name ("h264" for "libx264"), "" when that
// container does not take it.
struct CodecChoice {
    bool formatKnown = false;
    std::string codec;
};
CodecChoice codecFor(const std::string& path, const std::string& codec);

// True when name is any codec name of any container (case-insensitive).
bool isCodecName(const std::string& name);

// Every container's codecs by their main names, from the format table, for
// help texts and messages: ".mp4 h264|hevc, .webm vp9|av1, ..., .y4m rawvideo"
// (each container's default first).
std::string codecChoicesText();

// "2500000", "2500k", "2.5M" (k = 1000, M = 1000000) -> bits per second.
// Throws cgem::InputError naming the accepted forms.
std::int64_t parseBitRate(const std::string& text);

}  // namespace cgem::encode
