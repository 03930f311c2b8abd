#include "encode/ffmpeg_video_sink.hpp"

#include "core/error.hpp"
#include "core/keyframes.hpp"
#include "encode/fd_io.hpp"
#include "encode/palette.hpp"

extern "C" {
#include <libavutil/dict.h>
#include <libavutil/opt.h>
#include <libavutil/pixdesc.h>
}

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <pthread.h>
#include <sched.h>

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

// av_get_frame_filename reads '%' in the directory part as a directive.
std::string escapePercent(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '%') out += '%';
        out += c;
    }
    return out;
}

// GIF palettes: 255 colours for the picture; the last entry is transparent,
// which FFmpeg's GIF encoder uses for pixels that did not change since the
// previous frame (as ffmpeg's palettegen reserves one by default).
constexpr std::size_t kPaletteColours = 255;
constexpr int kTransparentIndex = 255;

// How many frames the encoder's packets are decoded ahead of their showing
// (B-frames): libx264 says so in has_b_frames; libx265 (FFmpeg 5) leaves it 0,
// and the decoder reads it from the stream's parameter sets.
int reorderDelay(const AVCodecContext& encoder) {
    if (encoder.has_b_frames > 0 || encoder.codec_id != AV_CODEC_ID_HEVC || encoder.extradata_size <= 0)
        return encoder.has_b_frames;
    const AVCodec* decoder = avcodec_find_decoder(encoder.codec_id);
    CodecContextPtr probe(decoder ? avcodec_alloc_context3(decoder) : nullptr);
    if (!probe) return 0;
    probe->extradata = static_cast<std::uint8_t*>(
        av_mallocz(static_cast<std::size_t>(encoder.extradata_size) + AV_INPUT_BUFFER_PADDING_SIZE));
    if (!probe->extradata) return 0;
    std::memcpy(probe->extradata, encoder.extradata, static_cast<std::size_t>(encoder.extradata_size));
    probe->extradata_size = encoder.extradata_size;
    return avcodec_open2(probe.get(), decoder, nullptr) < 0 ? 0 : probe->has_b_frames;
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
      codecSpec_(&codec),
      segmentFrames_(keyframeInterval(settings.fps)),
      timestampsFromZero_(container.timestampsFromZero),
      colour_(colourTagsFor(settings.width, settings.height)) {
    std::string url;
    if (path == kStdoutPath) {
        url = "pipe:1";
    } else if (container.isDirectory()) {
        atomicDir_ = std::make_unique<AtomicOutputDir>(path, container.framePattern);
        url = "file:" + escapePercent(atomicDir_->tempPath().string()) + "/" + container.framePattern;
    } else {
        atomic_ = std::make_unique<AtomicOutputPath>(path, settings.syncOutput);
        // Only the muxer's name for its file (FFmpeg opens nothing by it: see
        // attachFdOutput); "file:" so a ':' is never read as a protocol name.
        url = "file:" + atomic_->tempPath().string();
    }

    AVFormatContext* fmt = nullptr;
    check(avformat_alloc_output_context2(&fmt, nullptr, container.muxer, url.c_str()),
          "avformat_alloc_output_context2");
    format_.reset(fmt);
    // No random UIDs (Matroska/WebM) and no library version strings: the same
    // frames give the same bytes.
    format_->flags |= AVFMT_FLAG_BITEXACT;
    if (container.joinable && settings_.part)
        check(av_dict_set(&format_->metadata, kPartTagKey, formatPartTag(*settings_.part).c_str(), 0), "av_dict_set");

    stream_ = avformat_new_stream(format_.get(), nullptr);
    if (!stream_) throwAvError("avformat_new_stream", AVERROR(ENOMEM), displayName_);
    // A hint: muxers may pick a finer time base in avformat_write_header.
    stream_->time_base = AVRational{1, settings_.fps};
    stream_->avg_frame_rate = AVRational{settings_.fps, 1};
    stream_->sample_aspect_ratio = AVRational{1, 1};

    if (codec.ownEncoder) {
        own_ = codec.ownEncoder(settings_);
        AVCodecParameters& par = *stream_->codecpar;
        par.codec_type = AVMEDIA_TYPE_VIDEO;
        par.codec_id = codec.ownCodecId;
        par.format = codec.pixFmt;
        par.width = settings_.width;
        par.height = settings_.height;
        par.sample_aspect_ratio = AVRational{1, 1};
        // What the decoder makes of it (BITMAPINFOHEADER's biBitCount in AVI):
        // 24 is true colour, where 8 would mean paletted.
        par.bits_per_coded_sample = 24;
    } else {
        openEncoder(codec);
        check(avcodec_parameters_from_context(stream_->codecpar, codec_.get()), "avcodec_parameters_from_context");
        if (const int delay = reorderDelay(*codec_); delay > 0) nextDts_ = frameIndex() - fileTimeOffset() - delay;
    }
    if (codec.codecTag != 0) stream_->codecpar->codec_tag = codec.codecTag;

    if (!settings_.captions.empty() && container.subtitleEncoder) openCaptionTrack(container.subtitleEncoder);

    // FFmpeg retries a write that a signal interrupted; its interrupt callback
    // is how a stop request ends a write blocked on a full pipe.
    format_->interrupt_callback.callback = &FfmpegVideoSink::interrupted;
    format_->interrupt_callback.opaque = this;
    if (atomic_)
        attachFdOutput(format_.get(), atomic_->fd(), displayName_);
    else if (atomicDir_)
        attachFdDirectory(format_.get(), atomicDir_->fd());
    else if (!(format_->oformat->flags & AVFMT_NOFILE))  // standard output
        check(avio_open2(&format_->pb, url.c_str(), AVIO_FLAG_WRITE, &format_->interrupt_callback, nullptr),
              "avio_open2");

    Dictionary muxOpts;
    check(av_dict_parse_string(&muxOpts.d, container.muxerOptions, "=", ":", 0), "av_dict_parse_string");
    // A part's PNGs are numbered by their frame index, as the whole render's.
    if (container.isDirectory())
        check(av_dict_set_int(&muxOpts.d, "start_number", settings_.firstFrame, 0), "av_dict_set_int");
    check(avformat_write_header(format_.get(), &muxOpts.d), "avformat_write_header");
    rejectUnused(muxOpts.d, "avformat_write_header", displayName_);

    packet_.reset(av_packet_alloc());
    if (!packet_) throwAvError("av_packet_alloc", AVERROR(ENOMEM), displayName_);
    if (captionCodec_) writeCaptions();
    if (own_) {
        state_ = State::Open;
        return;
    }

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

    if (codec.buffersFrames())
        keepLimitBytes_ = codec.bufferLimitBytes;
    else
        openConverter(codec_->chroma_sample_location);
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
    c.gop_size = static_cast<int>(keyframeInterval(settings_.fps));  // seeking stays cheap; the grid restarts it anyway
    c.sample_aspect_ratio = AVRational{1, 1};
    if (isYuv(codec.pixFmt)) {
        c.colorspace = colour_.matrix;
        c.color_primaries = colour_.primaries;
        c.color_trc = colour_.transfer;
        c.color_range = colour_.range;
        // The codec's siting (MPEG-2/H.264: co-sited with the left luma
        // sample), matched in openConverter.
        if (chromaSubsampledHorizontally(codec.pixFmt)) c.chroma_sample_location = codec.chromaLocation;
    }
    if (format_->oformat->flags & AVFMT_GLOBALHEADER) c.flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    // A bit rate where one was asked for; otherwise 0, which is what selects
    // the codecs' constant-quality modes (libavcodec's default is 200 kbit/s).
    if (codec.takesBitRate) c.bit_rate = settings_.bitRate.value_or(0);

    Dictionary opts;
    if (codec.configure) codec.configure(c, opts.d, settings_);
    // SVT-AV1 1.4, run as root, switches the thread that opens it to SCHED_FIFO
    // priority 99 and leaves it so; the caller (the renderer) keeps its own.
    int policy = 0;
    sched_param priority{};
    const bool savedScheduling = ::pthread_getschedparam(::pthread_self(), &policy, &priority) == 0;
    const int opened = avcodec_open2(codec_.get(), encoder, &opts.d);
    if (savedScheduling) ::pthread_setschedparam(::pthread_self(), policy, &priority);
    check(opened, "avcodec_open2");
    rejectUnused(opts.d, "avcodec_open2", displayName_);
}

namespace {

// The ASS header FFmpeg's text subtitle encoders start from (they read styles
// and events as ASS): one default style, bottom centre.
constexpr const char* kAssHeader =
    "[Script Info]\r\n"
    "ScriptType: v4.00+\r\n"
    "PlayResX: 384\r\n"
    "PlayResY: 288\r\n"
    "\r\n"
    "[V4+ Styles]\r\n"
    "Format: Name, Fontname, Fontsize, PrimaryColour, SecondaryColour, OutlineColour, BackColour, Bold, Italic, "
    "Underline, StrikeOut, ScaleX, ScaleY, Spacing, Angle, BorderStyle, Outline, Shadow, Alignment, MarginL, "
    "MarginR, MarginV, Encoding\r\n"
    "Style: Default,Arial,16,&Hffffff,&Hffffff,&H0,&H0,0,0,0,0,100,100,0,0,1,1,0,2,10,10,10,0\r\n"
    "\r\n"
    "[Events]\r\n"
    "Format: Layer, Start, End, Style, Name, MarginL, MarginR, MarginV, Effect, Text\r\n";

// A caption as an ASS event line without its times (what AVSubtitleRect::ass
// holds): line breaks as \N, and braces, which ASS reads as style overrides,
// as parentheses. FFmpeg's WebVTT encoder passes &, < and > through, which
// WebVTT reads as markup: escaped for it.
std::string assEvent(const std::string& text, bool forWebvtt) {
    std::string out = "0,0,Default,,0,0,0,,";
    for (const char c : text) {
        if (c == '\n')
            out += "\\N";
        else if (c == '{')
            out += '(';
        else if (c == '}')
            out += ')';
        else if (forWebvtt && c == '&')
            out += "&amp;";
        else if (forWebvtt && c == '<')
            out += "&lt;";
        else if (forWebvtt && c == '>')
            out += "&gt;";
        else if (c != '\r')
            out += c;
    }
    return out;
}

}  // namespace

void FfmpegVideoSink::openCaptionTrack(const char* encoderName) {
    const AVCodec* encoder = avcodec_find_encoder_by_name(encoderName);
    if (!encoder)
        throw RuntimeError(displayName_ + ": this FFmpeg build has no " + encoderName + " encoder for captions");
    captionCodec_.reset(avcodec_alloc_context3(encoder));
    if (!captionCodec_) throwAvError("avcodec_alloc_context3", AVERROR(ENOMEM), displayName_);
    AVCodecContext& c = *captionCodec_;
    c.time_base = AVRational{1, 1000};  // milliseconds, as WebVTT counts
    c.width = settings_.width;
    c.height = settings_.height;
    c.subtitle_header = reinterpret_cast<std::uint8_t*>(av_strdup(kAssHeader));  // freed with the context
    if (!c.subtitle_header) throwAvError("av_strdup", AVERROR(ENOMEM), displayName_);
    c.subtitle_header_size = static_cast<int>(std::strlen(kAssHeader));
    if (format_->oformat->flags & AVFMT_GLOBALHEADER) c.flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    c.flags |= AV_CODEC_FLAG_BITEXACT;
    check(avcodec_open2(captionCodec_.get(), encoder, nullptr), "avcodec_open2 (captions)");
    captionStream_ = avformat_new_stream(format_.get(), nullptr);
    if (!captionStream_) throwAvError("avformat_new_stream", AVERROR(ENOMEM), displayName_);
    captionStream_->time_base = c.time_base;
    check(avcodec_parameters_from_context(captionStream_->codecpar, captionCodec_.get()),
          "avcodec_parameters_from_context (captions)");
}

// Every caption goes to the muxer before the first frame: it interleaves them
// with the video by time.
void FfmpegVideoSink::writeCaptions() {
    std::vector<std::uint8_t> buffer(1 << 16);
    for (const TimedText& caption : settings_.captions) {
        std::string event = assEvent(caption.text, captionCodec_->codec_id == AV_CODEC_ID_WEBVTT);
        AVSubtitleRect rect{};
        rect.type = SUBTITLE_ASS;
        rect.ass = event.data();
        AVSubtitleRect* rects[] = {&rect};
        AVSubtitle sub{};
        sub.num_rects = 1;
        sub.rects = rects;
        const std::int64_t startMs = std::llround(caption.startSec * 1000.0);
        const std::int64_t endMs = std::llround(caption.endSec * 1000.0);
        sub.end_display_time = static_cast<std::uint32_t>(endMs - startMs);
        const int size =
            check(avcodec_encode_subtitle(captionCodec_.get(), buffer.data(), static_cast<int>(buffer.size()), &sub),
                  "avcodec_encode_subtitle");
        check(av_new_packet(packet_.get(), size), "av_new_packet");
        std::memcpy(packet_->data, buffer.data(), static_cast<std::size_t>(size));
        packet_->pts = packet_->dts = startMs;
        packet_->duration = endMs - startMs;
        packet_->flags |= AV_PKT_FLAG_KEY;
        av_packet_rescale_ts(packet_.get(), AVRational{1, 1000}, captionStream_->time_base);
        packet_->stream_index = captionStream_->index;
        check(av_interleaved_write_frame(format_.get(), packet_.get()), "av_interleaved_write_frame (captions)");
    }
}

void FfmpegVideoSink::openConverter(AVChromaLocation chromaLocation) {
    const AVPixelFormat dst = codec_->pix_fmt;
    const bool leftOrCentre = chromaLocation == AVCHROMA_LOC_LEFT || chromaLocation == AVCHROMA_LOC_CENTER;
    if (dst == AV_PIX_FMT_YUV420P && colour_.range == AVCOL_RANGE_MPEG && leftOrCentre &&
        (colour_.matrix == AVCOL_SPC_BT709 || colour_.matrix == AVCOL_SPC_SMPTE170M)) {
        yuv420_ = std::pair{colour_.matrix == AVCOL_SPC_BT709 ? YuvMatrix::Bt709 : YuvMatrix::Bt601,
                            chromaLocation == AVCHROMA_LOC_LEFT ? ChromaSiting::Left : ChromaSiting::Center};
        return;
    }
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
    int xpos = 0, ypos = 0;
    if (chromaLocation != AVCHROMA_LOC_UNSPECIFIED && avcodec_enum_to_chroma_pos(&xpos, &ypos, chromaLocation) == 0) {
        // Positions in 1/256 luma samples (left: 0 across, 128 down, i.e.
        // between the two lines), as the tag written in openEncoder says.
        set("dst_h_chr_pos", xpos);
        set("dst_v_chr_pos", ypos);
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
    if (state_ == State::Finished || state_ == State::Completed)
        throw RuntimeError(displayName_ + ": write() after finish()");
    if (state_ == State::Failed) throw RuntimeError(displayName_ + ": the video output already failed");
    if (image.width() != settings_.width || image.height() != settings_.height)
        throw InputError(displayName_ + ": frame is " + std::to_string(image.width()) + "x" +
                         std::to_string(image.height()) + " but the video is " + std::to_string(settings_.width) + "x" +
                         std::to_string(settings_.height));

    state_ = State::Failed;  // until this frame is fully handed over
    if (keepLimitBytes_ > 0) {
        const std::size_t pixels = static_cast<std::size_t>(image.width()) * static_cast<std::size_t>(image.height());
        if (static_cast<std::int64_t>((kept_.size() + 1) * pixels * 3) > keepLimitBytes_)
            throw InputError(displayName_ +
                             ": GIF output keeps every frame until the end to build the clip's "
                             "palette, at most " +
                             std::to_string(keepLimitBytes_ >> 20) + " MiB (" + std::to_string(kept_.size()) +
                             " frames of this size); use a smaller --size or --fps, "
                             "a shorter clip, or .mp4/.webm");
        std::vector<std::uint8_t> rgb(pixels * 3);
        const std::uint8_t* src = image.data();
        for (std::size_t i = 0; i < pixels; ++i) std::memcpy(&rgb[3 * i], src + 4 * i, 3);
        kept_.push_back(std::move(rgb));
        ++framesWritten_;
        state_ = State::Open;
        return;
    }
    if (onSegmentStart()) restartEncoder();
    if (own_) {
        writeOwnPacket(image);
        ++framesWritten_;
        state_ = State::Open;
        return;
    }
    encodeFrame(&image);
}

void FfmpegVideoSink::writeRepeat(const ImageRGBA8& image) {
    // Only the FFmpeg encoders' path keeps a converted picture (frame_);
    // GIF keeps RGB and own encoders take the image itself.
    if (keepLimitBytes_ > 0 || own_ || !frameHoldsLastWrite_ || state_ != State::Open) {
        write(image);
        return;
    }
    state_ = State::Failed;  // until this frame is fully handed over
    if (onSegmentStart()) restartEncoder();
    encodeFrame(nullptr);
}

void FfmpegVideoSink::encodeFrame(const ImageRGBA8* image) {
    // The encoder may still hold a reference to the previous frame's buffers
    // (wrapped_avframe always does); this copies them away if so, contents
    // included, so a repeat (image null) finds the last picture still there.
    {
        StageClock clock(settings_.times, Stage::Convert);
        frameHoldsLastWrite_ = false;
        check(av_frame_make_writable(frame_.get()), "av_frame_make_writable");
        if (image && yuv420_) {
            rgbaToYuv420(*image, yuv420_->first, yuv420_->second, frame_->data, frame_->linesize);
        } else if (image) {
            const std::uint8_t* srcPlanes[1] = {image->data()};
            const int srcStrides[1] = {static_cast<int>(image->rowBytes())};
            check(sws_scale(sws_.get(), srcPlanes, srcStrides, 0, image->height(), frame_->data, frame_->linesize),
                  "sws_scale");
        }
    }
    frameHoldsLastWrite_ = true;
    frame_->pts = frameIndex();
    // Fixed-quantizer encoders (AV_CODEC_FLAG_QSCALE) take each frame's quantizer from here.
    frame_->quality = codec_->global_quality;
    StageClock clock(settings_.times, Stage::Encode);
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
        if (packet_->pts != AV_NOPTS_VALUE) packet_->pts -= fileTimeOffset();
        if (packet_->dts != AV_NOPTS_VALUE) packet_->dts -= fileTimeOffset();
        if (nextDts_ != AV_NOPTS_VALUE) packet_->dts = nextDts_++;  // see nextDts_
        av_packet_rescale_ts(packet_.get(), codec_->time_base, stream_->time_base);
        packet_->stream_index = stream_->index;
        // Takes the packet's reference, success or not.
        check(av_interleaved_write_frame(format_.get(), packet_.get()), "av_interleaved_write_frame");
    }
}

void FfmpegVideoSink::restartEncoder() {
    StageClock clock(settings_.times, Stage::Encode);
    if (own_) {
        own_ = codecSpec_->ownEncoder(settings_);
        return;
    }
    encode(nullptr);  // the last segment's frames out
    openEncoder(*codecSpec_);
    // The stream's header was written from the first encoder's parameter
    // sets; a fresh encoder with the same settings must make the same.
    const AVCodecParameters& par = *stream_->codecpar;
    if (codec_->extradata_size != par.extradata_size ||
        (par.extradata_size > 0 &&
         std::memcmp(codec_->extradata, par.extradata, static_cast<std::size_t>(par.extradata_size)) != 0))
        throw RuntimeError(displayName_ + ": " + codecSpec_->encoder +
                           " made different stream parameters when restarted at frame " + std::to_string(frameIndex()));
}

void FfmpegVideoSink::writeOwnPacket(const ImageRGBA8& image) {
    StageClock clock(settings_.times, Stage::Encode);
    const PacketEncoder::Packet p = own_->encode(image);
    check(av_new_packet(packet_.get(), static_cast<int>(p.size)), "av_new_packet");
    std::memcpy(packet_->data, p.data, p.size);
    packet_->pts = packet_->dts = frameIndex() - fileTimeOffset();
    packet_->duration = 1;
    if (p.keyframe) packet_->flags |= AV_PKT_FLAG_KEY;
    av_packet_rescale_ts(packet_.get(), AVRational{1, settings_.fps}, stream_->time_base);
    packet_->stream_index = stream_->index;
    check(av_interleaved_write_frame(format_.get(), packet_.get()), "av_interleaved_write_frame");
}

void FfmpegVideoSink::complete() {
    if (state_ == State::Completed || state_ == State::Finished) return;
    if (state_ == State::Failed) throw RuntimeError(displayName_ + ": the video output already failed");
    if (framesWritten_ == 0) throw RuntimeError(displayName_ + ": no frames were written");

    state_ = State::Failed;
    stopIfAsked();
    {
        StageClock clock(settings_.times, Stage::Encode);
        if (keepLimitBytes_ > 0) encodeKeptFrames();
        if (!own_) encode(nullptr);  // flush the frames the encoder still holds (B-frames, lookahead)
        check(av_write_trailer(format_.get()), "av_write_trailer");
    }
    if (!(format_->oformat->flags & AVFMT_NOFILE))
        check(settings_.closeOutput ? settings_.closeOutput(format_.get()) : closeOutputIo(format_.get()),
              "closing the output");
    stopIfAsked();  // the last moment: after this the file is the user's
    state_ = State::Completed;
}

void FfmpegVideoSink::commit() {
    if (state_ == State::Finished) return;
    if (state_ != State::Completed) throw RuntimeError(displayName_ + ": commit() before complete()");
    state_ = State::Failed;
    if (atomic_) atomic_->commit("video");
    if (atomicDir_) atomicDir_->commit();
    state_ = State::Finished;
}

int FfmpegVideoSink::interrupted(void* self) {
    const auto* sink = static_cast<const FfmpegVideoSink*>(self);
    return sink->settings_.stop.asked() != 0 ? 1 : 0;
}

void FfmpegVideoSink::stopIfAsked() const { settings_.stop.throwIfAsked(); }

void FfmpegVideoSink::encodeKeptFrames() {
    const std::size_t pixels = static_cast<std::size_t>(settings_.width) * static_cast<std::size_t>(settings_.height);
    std::vector<PackedRgb> colours;
    {
        PaletteBuilder builder;  // 64 MiB of counts, gone before mapping starts
        for (const auto& rgb : kept_) builder.add(rgb.data(), pixels);
        colours = builder.build(kPaletteColours);
    }
    std::uint32_t palette[256];
    for (int i = 0; i < 256; ++i) {
        const PackedRgb c = colours[static_cast<std::size_t>(i) < colours.size() ? static_cast<std::size_t>(i) : 0];
        palette[i] = 0xFF000000u | c;  // AV_PIX_FMT_PAL8 entries are native-endian ARGB
    }
    palette[kTransparentIndex] = 0;
    PaletteMapper mapper(std::move(colours));
    for (std::size_t i = 0; i < kept_.size(); ++i) {
        stopIfAsked();
        check(av_frame_make_writable(frame_.get()), "av_frame_make_writable");
        mapper.map(kept_[i].data(), settings_.width, settings_.height, frame_->data[0], frame_->linesize[0]);
        std::memcpy(frame_->data[1], palette, sizeof palette);
        frame_->pts = static_cast<std::int64_t>(i);
        encode(frame_.get());
        std::vector<std::uint8_t>().swap(kept_[i]);  // memory goes down as frames go out
    }
    kept_.clear();
}

}  // namespace cgem::encode
