#include "encode/ffmpeg_video_sink.hpp"

#include "core/error.hpp"

extern "C" {
#include <libavutil/dict.h>
#include <libavutil/opt.h>
#include <libavutil/pixdesc.h>
}

#include <cerrno>

namespace cgem::encode {

namespace {

// swscale: bicubic chroma filtering, accurate rounding, chroma computed from
// every input pixel before subsampling, and bit-exact arithmetic so the same
// frames convert to the same bytes whatever SIMD the CPU has.
constexpr int kSwsFlags = SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INP | SWS_BITEXACT;

bool isYuv(AVPixelFormat fmt) {
    const AVPixFmtDescriptor* d = av_pix_fmt_desc_get(fmt);
    return d && !(d->flags & (AV_PIX_FMT_FLAG_RGB | AV_PIX_FMT_FLAG_PAL)) && d->nb_components >= 3;
}

bool chromaSubsampledHorizontally(AVPixelFormat fmt) {
    const AVPixFmtDescriptor* d = av_pix_fmt_desc_get(fmt);
    return d && isYuv(fmt) && d->log2_chroma_w > 0;
}

// Options we pass are part of our table; one FFmpeg does not consume is a bug
// in the table, not something to ignore silently.
void rejectUnused(const AVDictionary* opts, const char* consumer, const std::string& context) {
    if (const AVDictionaryEntry* e = av_dict_get(opts, "", nullptr, AV_DICT_IGNORE_SUFFIX))
        throw RuntimeError(context + ": " + consumer + " did not accept option " + e->key + "=" + e->value);
}

}  // namespace

ColourTags colourTagsFor(int width, int height) {
    const bool hd = width >= 1280 || height > 576;
    return {hd ? AVCOL_SPC_BT709 : AVCOL_SPC_SMPTE170M, AVCOL_PRI_BT709, AVCOL_TRC_BT709, AVCOL_RANGE_MPEG};
}

FfmpegVideoSink::FfmpegVideoSink(const std::string& path, const ContainerSpec& container, const CodecSpec& codec,
                                 const VideoSettings& settings)
    : displayName_(path == kStdoutPath ? std::string("standard output") : path),
      settings_(settings),
      colour_(colourTagsFor(settings.width, settings.height)) {
    std::string url;
    if (path == kStdoutPath) {
        url = "pipe:1";
    } else {
        atomic_ = std::make_unique<AtomicOutputPath>(path);
        // "file:" so a ':' in the path is never read as a protocol name.
        url = "file:" + atomic_->tempPath().string();
    }

    AVFormatContext* fmt = nullptr;
    check(avformat_alloc_output_context2(&fmt, nullptr, container.muxer, url.c_str()), "avformat_alloc_output_context2");
    format_.reset(fmt);

    stream_ = avformat_new_stream(format_.get(), nullptr);
    if (!stream_) throwAvError("avformat_new_stream", AVERROR(ENOMEM), displayName_);
    // A hint: muxers may pick a finer time base in avformat_write_header.
    stream_->time_base = AVRational{1, settings_.fps};
    stream_->avg_frame_rate = AVRational{settings_.fps, 1};
    stream_->sample_aspect_ratio = AVRational{1, 1};

    openEncoder(codec);
    check(avcodec_parameters_from_context(stream_->codecpar, codec_.get()), "avcodec_parameters_from_context");
    if (codec.codecTag != 0) stream_->codecpar->codec_tag = codec.codecTag;

    if (!(format_->oformat->flags & AVFMT_NOFILE)) check(avio_open(&format_->pb, url.c_str(), AVIO_FLAG_WRITE), "avio_open");

    Dictionary muxOpts;
    check(av_dict_parse_string(&muxOpts.d, container.muxerOptions, "=", ":", 0), "av_dict_parse_string");
    check(avformat_write_header(format_.get(), &muxOpts.d), "avformat_write_header");
    rejectUnused(muxOpts.d, "avformat_write_header", displayName_);

    frame_.reset(av_frame_alloc());
    if (!frame_) throwAvError("av_frame_alloc", AVERROR(ENOMEM), displayName_);
    frame_->format = codec_->pix_fmt;
    frame_->width = codec_->width;
    frame_->height = codec_->height;
    frame_->sample_aspect_ratio = codec_->sample_aspect_ratio;
    frame_->colorspace = codec_->colorspace;
    frame_->color_primaries = codec_->color_primaries;
    frame_->color_trc = codec_->color_trc;
    frame_->color_range = codec_->color_range;
    frame_->chroma_location = codec_->chroma_sample_location;
    check(av_frame_get_buffer(frame_.get(), 0), "av_frame_get_buffer");

    packet_.reset(av_packet_alloc());
    if (!packet_) throwAvError("av_packet_alloc", AVERROR(ENOMEM), displayName_);

    openConverter();
    state_ = State::Open;
}

FfmpegVideoSink::~FfmpegVideoSink() = default;  // members close the file, then drop the temp file

void FfmpegVideoSink::openEncoder(const CodecSpec& codec) {
    const AVCodec* encoder = avcodec_find_encoder_by_name(codec.encoder);
    if (!encoder) throw RuntimeError(displayName_ + ": this FFmpeg build has no " + codec.encoder + " encoder");
    codec_.reset(avcodec_alloc_context3(encoder));
    if (!codec_) throwAvError("avcodec_alloc_context3", AVERROR(ENOMEM), displayName_);

    AVCodecContext& c = *codec_;
    c.width = settings_.width;
    c.height = settings_.height;
    // One tick per frame: pts is simply the frame index.
    c.time_base = AVRational{1, settings_.fps};
    c.framerate = AVRational{settings_.fps, 1};
    c.pix_fmt = codec.pixFmt;
    c.gop_size = 2 * settings_.fps;  // a keyframe every two seconds keeps seeking cheap
    c.sample_aspect_ratio = AVRational{1, 1};
    if (isYuv(codec.pixFmt)) {
        c.colorspace = colour_.matrix;
        c.color_primaries = colour_.primaries;
        c.color_trc = colour_.transfer;
        c.color_range = colour_.range;
        // MPEG-2/H.264 siting (co-sited with the left luma sample), matched in openConverter.
        if (chromaSubsampledHorizontally(codec.pixFmt)) c.chroma_sample_location = AVCHROMA_LOC_LEFT;
    }
    if (format_->oformat->flags & AVFMT_GLOBALHEADER) c.flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    if (codec.takesBitRate && settings_.bitRate) c.bit_rate = *settings_.bitRate;

    Dictionary opts;
    if (codec.configure) codec.configure(c, opts.d, settings_);
    check(avcodec_open2(codec_.get(), encoder, &opts.d), "avcodec_open2");
    rejectUnused(opts.d, "avcodec_open2", displayName_);
}

void FfmpegVideoSink::openConverter() {
    const AVPixelFormat dst = codec_->pix_fmt;
    sws_.reset(sws_alloc_context());
    if (!sws_) throwAvError("sws_alloc_context", AVERROR(ENOMEM), displayName_);
    SwsContext* s = sws_.get();
    auto set = [&](const char* name, std::int64_t value) {
        check(av_opt_set_int(s, name, value, 0), (std::string("av_opt_set_int(") + name + ")").c_str());
    };
    set("srcw", settings_.width);
    set("srch", settings_.height);
    set("src_format", AV_PIX_FMT_RGBA);
    set("dstw", settings_.width);
    set("dsth", settings_.height);
    set("dst_format", dst);
    set("sws_flags", kSwsFlags);
    if (codec_->chroma_sample_location == AVCHROMA_LOC_LEFT) {
        // Positions in 1/256 luma samples: left-aligned horizontally, between
        // the two lines vertically, as the tag written in openEncoder says.
        set("dst_h_chr_pos", 0);
        set("dst_v_chr_pos", 128);
    }
    check(sws_init_context(s, nullptr, nullptr), "sws_init_context");

    if (isYuv(dst)) {
        const int* coefficients =
            sws_getCoefficients(colour_.matrix == AVCOL_SPC_BT709 ? SWS_CS_ITU709 : SWS_CS_SMPTE170M);
        const int dstFullRange = colour_.range == AVCOL_RANGE_JPEG ? 1 : 0;
        // The source table is unused for RGB input; RGB is full range.
        if (sws_setColorspaceDetails(s, coefficients, 1, coefficients, dstFullRange, 0, 1 << 16, 1 << 16) < 0)
            throw RuntimeError(displayName_ + ": sws_setColorspaceDetails failed: conversion to " +
                               av_get_pix_fmt_name(dst) + " does not support this colour matrix");
    }
}

void FfmpegVideoSink::write(const ImageRGBA8& image) {
    if (state_ == State::Finished) throw RuntimeError(displayName_ + ": write() after finish()");
    if (state_ == State::Failed) throw RuntimeError(displayName_ + ": the video output already failed");
    if (image.width() != settings_.width || image.height() != settings_.height)
        throw InputError(displayName_ + ": frame is " + std::to_string(image.width()) + "x" +
                         std::to_string(image.height()) + " but the video is " + std::to_string(settings_.width) +
                         "x" + std::to_string(settings_.height));

    state_ = State::Failed;  // until this frame is fully handed over
    // The encoder may still hold a reference to the previous frame's buffers
    // (wrapped_avframe always does); this copies them away if so.
    check(av_frame_make_writable(frame_.get()), "av_frame_make_writable");
    const std::uint8_t* srcPlanes[1] = {image.data()};
    const int srcStrides[1] = {static_cast<int>(image.rowBytes())};
    check(sws_scale(sws_.get(), srcPlanes, srcStrides, 0, image.height(), frame_->data, frame_->linesize),
          "sws_scale");
    frame_->pts = framesWritten_;
    encode(frame_.get());
    ++framesWritten_;
    state_ = State::Open;
}

void FfmpegVideoSink::encode(const AVFrame* frame) {
    check(avcodec_send_frame(codec_.get(), frame), "avcodec_send_frame");
    for (;;) {
        const int ret = avcodec_receive_packet(codec_.get(), packet_.get());
        if (ret == AVERROR(EAGAIN) || ret == AVERROR_EOF) return;
        check(ret, "avcodec_receive_packet");
        // Every frame lasts one tick. Encoders here leave duration 0, and
        // without it MP4 gives the last frame no time at all.
        if (packet_->duration == 0) packet_->duration = 1;
        av_packet_rescale_ts(packet_.get(), codec_->time_base, stream_->time_base);
        packet_->stream_index = stream_->index;
        // Takes the packet's reference, success or not.
        check(av_interleaved_write_frame(format_.get(), packet_.get()), "av_interleaved_write_frame");
    }
}

void FfmpegVideoSink::finish() {
    if (state_ == State::Finished) return;
    if (state_ == State::Failed) throw RuntimeError(displayName_ + ": the video output already failed");
    if (framesWritten_ == 0) throw RuntimeError(displayName_ + ": no frames were written");

    state_ = State::Failed;
    encode(nullptr);  // flush the frames the encoder still holds (B-frames, lookahead)
    check(av_write_trailer(format_.get()), "av_write_trailer");
    if (!(format_->oformat->flags & AVFMT_NOFILE)) check(avio_closep(&format_->pb), "avio_closep");
    if (atomic_) atomic_->commit();
    state_ = State::Finished;
}

}  // namespace cgem::encode
