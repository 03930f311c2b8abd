#pragma once
// The FFmpeg-backed FrameSink behind openVideoOutput, in the shape of FFmpeg's
// doc/examples/mux.c: one video stream, RGBA converted with libswscale, frames
// encoded in order and muxed as they come out. Two variations: image
// sequences go into a directory through AtomicOutputDir, and paletted output
// (GIF) keeps its frames until finish(), which builds the clip's palette
// (encode/palette.hpp) and only then encodes them.
#include "core/atomic_file.hpp"
#include "encode/atomic_dir.hpp"
#include "encode/ffmpeg_support.hpp"
#include "encode/frame_sink.hpp"
#include "encode/rgb_to_yuv.hpp"
#include "encode/video_formats.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cgem::encode {

// The colour description the sink writes, chosen from the frame size.
struct ColourTags {
    AVColorSpace matrix = AVCOL_SPC_UNSPECIFIED;
    AVColorPrimaries primaries = AVCOL_PRI_UNSPECIFIED;
    AVColorTransferCharacteristic transfer = AVCOL_TRC_UNSPECIFIED;
    AVColorRange range = AVCOL_RANGE_UNSPECIFIED;
};
// BT.709 matrix for HD (width >= 1280 or height > 576), BT.601 (SMPTE 170M)
// below: the same rule players apply to untagged video, so files whose tags
// are lost (y4m cannot carry a matrix at all) still decode right. Primaries
// and transfer are BT.709 (what sRGB renders use), range limited.
ColourTags colourTagsFor(int width, int height);

class FfmpegVideoSink final : public FrameSink {
public:
    // Writes to `path` through a temporary file, or to standard output when
    // path is "-". Settings must already be validated (see openVideoOutput).
    FfmpegVideoSink(const std::string& path, const ContainerSpec& container, const CodecSpec& codec,
                    const VideoSettings& settings);
    ~FfmpegVideoSink() override;

    FfmpegVideoSink(const FfmpegVideoSink&) = delete;
    FfmpegVideoSink& operator=(const FfmpegVideoSink&) = delete;

    void write(const ImageRGBA8& frame) override;
    // A held frame: the converted picture of the last write is encoded again
    // (no colour conversion) where there is one.
    void writeRepeat(const ImageRGBA8& frame) override;
    void complete() override;
    void commit() override;
    std::int64_t framesWritten() const override { return framesWritten_; }

private:
    enum class State { Open, Completed, Finished, Failed };  // Completed: closed, not yet renamed

    void openEncoder(const CodecSpec& codec);
    // On the keyframe grid: the encoder flushed and opened afresh, so what
    // follows depends on nothing before it.
    void restartEncoder();
    std::int64_t frameIndex() const { return settings_.firstFrame + framesWritten_; }
    // What the file's timestamps subtract from frame indices: in AVI a part's
    // first frame (encoders still see the frame's index, so their bitstream is
    // the single render's), elsewhere nothing.
    std::int64_t fileTimeOffset() const { return timestampsFromZero_ ? settings_.firstFrame : 0; }
    bool onSegmentStart() const { return framesWritten_ > 0 && frameIndex() % segmentFrames_ == 0; }
    void openConverter(AVChromaLocation chromaLocation);
    // GIF: palette for all kept frames, then each mapped and encoded.
    void encodeKeptFrames();
    void stopIfAsked() const;  // throws Cancelled when settings_.stop asks
    static int interrupted(void* self);  // FFmpeg's interrupt callback: 1 to give up a blocked write
    // Captions: a subtitle stream, and its packets (all before the first frame).
    void openCaptionTrack(const char* encoderName);
    void writeCaptions();
    // Our own encoder's packet for the frame, muxed.
    void writeOwnPacket(const ImageRGBA8& image);
    // Converts `image` into frame_ (none: frame_ keeps the last picture) and
    // encodes it as the next frame.
    void encodeFrame(const ImageRGBA8* image);
    // Sends a frame (null: flush) and muxes every packet the encoder has ready.
    void encode(const AVFrame* frame);
    // A call that gave up because a stop was asked (the interrupt callback) is
    // a Cancelled, not a failure; anything else negative is a RuntimeError.
    int check(int ret, const char* call) const {
        if (ret == AVERROR_EXIT) settings_.stop.throwIfAsked();
        return avCheck(ret, call, displayName_);
    }

    std::string displayName_;  // the user's path, for messages
    VideoSettings settings_;
    const CodecSpec* codecSpec_ = nullptr;  // a row of the static format table
    std::int64_t segmentFrames_ = 1;  // the keyframe grid: 2 s of frames
    bool timestampsFromZero_ = false;  // ContainerSpec::timestampsFromZero
    ColourTags colour_;
    State state_ = State::Failed;  // Open once the constructor succeeds
    std::int64_t framesWritten_ = 0;
    // Encoders that reorder frames (H.264, HEVC: B-frames) date each packet's
    // decoding by a delay each restarted encoder finds from its own frames, so
    // a segment of fewer frames than the delay gets less of it: its decode
    // times would run into the next segment's (a part starting a frame before
    // the grid could not be muxed) or leave a gap after the one before (MP4
    // then gives a frame three frames' time, the stream an average rate of
    // 210/23 for 10). So the file's decode times are counted here, one a
    // packet from its first frame less the codec's delay (reorderDelay),
    // which is what the encoders give in segments of full length: those
    // bytes do not change. AV_NOPTS_VALUE: left to the encoder.
    std::int64_t nextDts_ = AV_NOPTS_VALUE;

    // Declared before the FFmpeg state so it is destroyed after the file is closed.
    std::unique_ptr<AtomicOutputPath> atomic_;  // null when writing to stdout or a directory
    std::unique_ptr<AtomicOutputDir> atomicDir_;  // image sequences only
    OutputFormatContextPtr format_;
    AVStream* stream_ = nullptr;  // owned by format_
    CodecContextPtr codec_;  // FFmpeg's encoder, or
    std::unique_ptr<PacketEncoder> own_;  // ours (CodecSpec::ownEncoder)
    CodecContextPtr captionCodec_;  // null: no caption track
    AVStream* captionStream_ = nullptr;  // owned by format_
    FramePtr frame_;
    bool frameHoldsLastWrite_ = false;  // frame_ has the last write()'s converted picture
    PacketPtr packet_;
    SwsContextPtr sws_;  // null for paletted output and where yuv420_ converts
    // 8-bit limited-range 4:2:0 (every YUV codec here) is converted by
    // rgb_to_yuv, not swscale; unset for other formats.
    std::optional<std::pair<YuvMatrix, ChromaSiting>> yuv420_;

    // Paletted output: the frames as RGB24 until finish(), within this many bytes.
    std::int64_t keepLimitBytes_ = 0;
    std::vector<std::vector<std::uint8_t>> kept_;
};

}  // namespace cgem::encode
