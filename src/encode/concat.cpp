#include "encode/concat.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/limits.hpp"
#include "encode/fd_io.hpp"
#include "encode/ffmpeg_support.hpp"
#include "encode/frame_sink.hpp"
#include "encode/part_tag.hpp"
#include "encode/video_formats.hpp"

extern "C" {
#include <libavformat/avformat.h>
#include <libavutil/dict.h>
}

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <string_view>
#include <utility>

namespace cgem::encode {

namespace fs = std::filesystem;

namespace {

struct Part {
    std::string path;
    InputFormatContextPtr format;
    int video = -1;  // stream index
    std::optional<PartTag> tag;  // which frames of what it holds, where its maker said
};

// A part is read as the container its name says (never probed), through
// cgem's own descriptor, opening nothing else (openFileForDemuxer).
Part openPart(const std::string& path, const ContainerSpec& container) {
    Part p;
    p.path = path;
    try {
        p.format = openFileForDemuxer(path, container.muxer);
    } catch (const InputError& e) {
        throw InputError(std::string("concat: ") + e.what());
    }
    AVFormatContext* fmt = p.format.get();
    const int ret = avformat_find_stream_info(fmt, nullptr);
    if (ret < 0) throw InputError("concat: cannot read " + path + ": " + avErrorText(ret));
    p.video = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (p.video < 0) throw InputError("concat: " + path + " has no video stream");
    if (const AVDictionaryEntry* e = av_dict_get(fmt->metadata, kPartTagKey, nullptr, 0))
        p.tag = parsePartTag(e->value);
    if (!p.tag && container.timestampsFromZero)
        throw InputError("concat: " + path + " does not say which frames it holds (" + std::string(container.label) +
                         " numbers every part from 0): render it again with this cgem");
    return p;
}

// The parts' tags, in order, must be of one source and follow on without a
// gap or an overlap: checked before anything is written. The join's tag is
// theirs put together (a single render of those frames has the same). Parts
// of an older cgem with no tag (MP4, WebM) rely on their timestamps alone.
std::optional<PartTag> joinedTag(const std::vector<Part>& parts) {
    const Part& first = parts.front();
    for (const Part& p : parts)
        if (p.tag.has_value() != first.tag.has_value())
            throw InputError(
                "concat: " + (p.tag ? first.path : p.path) +
                " does not say which frames it holds and another part does: render it again with this cgem");
    if (!first.tag) return std::nullopt;
    for (std::size_t k = 1; k < parts.size(); ++k) {
        const PartTag& before = *parts[k - 1].tag;
        const PartTag& t = *parts[k].tag;
        if (t.source != first.tag->source || t.total != first.tag->total)
            throw InputError("concat: " + parts[k].path +
                             " is a part of another scene, or of the scene rendered with " + "other options, than " +
                             first.path + " (its frames are of " + t.source + ", " + std::to_string(t.total) +
                             " frames; the first part's of " + first.tag->source + ", " +
                             std::to_string(first.tag->total) + ")");
        if (t.first != before.last + 1)
            throw InputError("concat: " + parts[k].path + " starts at frame " + std::to_string(t.first) +
                             " but the part before it ended at frame " + std::to_string(before.last) +
                             (t.first > before.last + 1 ? ": a part is missing" : ": the parts overlap"));
    }
    PartTag joined = *first.tag;
    joined.last = parts.back().tag->last;
    return joined;
}

bool sameExtradata(const AVCodecParameters& a, const AVCodecParameters& b) {
    return a.extradata_size == b.extradata_size &&
           (a.extradata_size == 0 ||
            std::memcmp(a.extradata, b.extradata, static_cast<std::size_t>(a.extradata_size)) == 0);
}

// Part k must hold the streams part 0 holds, with the same parameters.
void checkLike(const Part& first, const Part& p) {
    const auto& a = *first.format;
    const auto& b = *p.format;
    auto differs = [&](const std::string& what) {
        return InputError("concat: " + p.path + " " + what + " than " + first.path +
                          " (parts must be rendered with the same settings)");
    };
    if (a.nb_streams != b.nb_streams) throw differs("has other streams");
    for (unsigned i = 0; i < a.nb_streams; ++i) {
        const AVCodecParameters& x = *a.streams[i]->codecpar;
        const AVCodecParameters& y = *b.streams[i]->codecpar;
        if (x.codec_type != y.codec_type || x.codec_id != y.codec_id) throw differs("has another codec");
        if (x.codec_type == AVMEDIA_TYPE_VIDEO &&
            (x.width != y.width || x.height != y.height || x.format != y.format || !sameExtradata(x, y)))
            throw differs("has another frame size or stream parameters");
    }
}

// The captions beside a part, when they are a WebVTT file cgem could have
// written: a regular file (a FIFO would block, /dev/zero never end) of at
// most kMaxCaptionsFileBytes that starts "WEBVTT" and holds no NUL;
// nothing (no copy) when there is none; an InputError for anything else.
constexpr std::int64_t kMaxCaptionsFileBytes = 16 << 20;

std::optional<std::string> readCaptionsBeside(const std::string& vtt) {
    std::error_code ec;
    const fs::file_status st = fs::status(vtt, ec);
    if (!fs::exists(st)) return std::nullopt;
    if (!fs::is_regular_file(st)) throw InputError("concat: " + vtt + " is not a regular file");
    if (static_cast<std::int64_t>(fs::file_size(vtt, ec)) > kMaxCaptionsFileBytes)
        throw InputError("concat: " + vtt + " is over " + std::to_string(kMaxCaptionsFileBytes >> 20) +
                         " MiB: not captions cgem wrote");
    std::ifstream in(vtt, std::ios::binary);
    std::string text;
    char buf[1 << 16];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) {
        text.append(buf, static_cast<std::size_t>(in.gcount()));
        if (static_cast<std::int64_t>(text.size()) > kMaxCaptionsFileBytes)
            throw InputError("concat: " + vtt + " grew past the size cap while it was read");
    }
    if (text.rfind("WEBVTT", 0) != 0 || text.find('\0') != std::string::npos)
        throw InputError("concat: " + vtt + " is not a WebVTT file");
    return text;
}

// MP4's demuxer hands a caption track's sample entry on whole, with the
// 'btrt' (bit rate) box the muxer appended, and the muxer appends its own:
// the join would hold two and differ from the single render. Keep the one
// the muxer writes.
void dropTrailingBitRateBox(AVCodecParameters& par) {
    constexpr int kBoxSize = 20;  // size, 'btrt', buffer size, max and average bit rate
    if (par.codec_id != AV_CODEC_ID_MOV_TEXT || par.extradata_size < kBoxSize) return;
    const std::uint8_t* box = par.extradata + par.extradata_size - kBoxSize;
    const std::uint8_t header[8] = {0, 0, 0, kBoxSize, 'b', 't', 'r', 't'};
    if (std::memcmp(box, header, sizeof header) == 0) par.extradata_size -= kBoxSize;
}

// The same file, whether or not both names exist yet.
bool sameFile(const std::string& a, const std::string& b) {
    std::error_code ec;
    if (fs::equivalent(a, b, ec)) return true;
    return fs::weakly_canonical(fs::absolute(a), ec) == fs::weakly_canonical(fs::absolute(b), ec);
}

// The target container of a join: known, not standard output, and one whose
// parts can be joined by stream copy.
const ContainerSpec& joinableContainerOf(const std::string& output) {
    const ContainerSpec* container = findContainer(output);
    if (!container || output == kStdoutPath)
        throw InputError("concat: cannot tell the format of " + output + " (join into .mp4, .webm or .avi)");
    if (!container->joinable)
        throw InputError("concat: " + std::string(container->label) +
                         " cannot be joined from parts (GIF builds one palette for the whole clip; PNG frames and Y4M "
                         "need no joining: copy or cat them); join .mp4, .webm or .avi");
    return *container;
}

// Every part opened and checked like the first, none of them the output or
// its captions.
std::vector<Part> openParts(const std::vector<std::string>& parts, const std::string& output,
                            const ContainerSpec& container) {
    std::vector<Part> opened;
    for (const std::string& path : parts) {
        if (findContainer(path) != &container)
            throw InputError("concat: " + path + " is not a " + std::string(container.label) + " file like " + output);
        if (sameFile(path, output))
            throw InputError("concat: the output " + output + " is also a part: join into a new file");
        if (container.captionsBeside && sameFile(captionsPathFor(path), captionsPathFor(output)))
            throw InputError("concat: the output's captions " + captionsPathFor(output) +
                             " are a part's: join into a new file");
        opened.push_back(openPart(path, container));
        if (opened.size() > 1) checkLike(opened.front(), opened.back());
    }
    return opened;
}

// `concat --whole`: the parts must run from the clip's first frame to its last.
void checkWhole(const std::optional<PartTag>& tag, const std::vector<std::string>& parts) {
    if (!tag) throw InputError("concat --whole: " + parts.front() + " does not say which frames it holds");
    auto missing = [&](std::int64_t from, std::int64_t to, const std::string& where) {
        return InputError("concat --whole: frames " + std::to_string(from) + "-" + std::to_string(to) + " of 0-" +
                          std::to_string(tag->total - 1) + " are missing (" + where + ")");
    };
    if (tag->first > 0) throw missing(0, tag->first - 1, "a part before " + parts.front());
    if (tag->last < tag->total - 1) throw missing(tag->last + 1, tag->total - 1, "a part after " + parts.back());
}

// The join's muxer on the temporary, with the first part's streams, header written.
OutputFormatContextPtr openJoin(const AtomicOutputPath& atomic, const std::string& output,
                                const ContainerSpec& container, const AVFormatContext& first,
                                const std::optional<PartTag>& tag) {
    // The URL goes in the context too: MP4's faststart reopens it (through
    // attachFdOutput's descriptor) to move the index.
    const std::string url = "file:" + atomic.tempPath().string();
    AVFormatContext* fmt = nullptr;
    avCheck(avformat_alloc_output_context2(&fmt, nullptr, container.muxer, url.c_str()),
            "avformat_alloc_output_context2", output);
    OutputFormatContextPtr out(fmt);
    out->flags |= AVFMT_FLAG_BITEXACT;
    if (tag) avCheck(av_dict_set(&out->metadata, kPartTagKey, formatPartTag(*tag).c_str(), 0), "av_dict_set", output);
    for (unsigned i = 0; i < first.nb_streams; ++i) {
        AVStream* s = avformat_new_stream(out.get(), nullptr);
        if (!s) throwAvError("avformat_new_stream", AVERROR(ENOMEM), output);
        avCheck(avcodec_parameters_copy(s->codecpar, first.streams[i]->codecpar), "avcodec_parameters_copy", output);
        dropTrailingBitRateBox(*s->codecpar);
        // MP4's 'btrt' says max(the stream's bit rate, the average): the
        // demuxer's bit rate is the first part's, the encoder's (CRF) none.
        // Without it the muxer's figure is the join's own, as the single render's.
        if (std::string_view(container.muxer) == "mp4") s->codecpar->bit_rate = 0;
        s->time_base = first.streams[i]->time_base;
        s->avg_frame_rate = first.streams[i]->avg_frame_rate;
        s->sample_aspect_ratio = first.streams[i]->sample_aspect_ratio;
    }
    attachFdOutput(out.get(), atomic.fd(), output);
    Dictionary muxOpts;
    avCheck(av_dict_parse_string(&muxOpts.d, container.muxerOptions, "=", ":", 0), "av_dict_parse_string", output);
    avCheck(avformat_write_header(out.get(), &muxOpts.d), "avformat_write_header", output);
    return out;
}

// What one frame lasts, from the first part's video stream.
AVRational frameRateOf(const Part& part) {
    const AVStream* v0 = part.format->streams[part.video];
    const AVRational frameRate = v0->avg_frame_rate.num > 0 ? v0->avg_frame_rate : v0->r_frame_rate;
    if (frameRate.num <= 0 || frameRate.den <= 0 || av_q2d(frameRate) > kMaxFps)
        throw InputError("concat: " + part.path + " has no frame rate cgem renders at (" +
                         std::to_string(frameRate.num) + "/" + std::to_string(frameRate.den) + ")");
    return frameRate;
}

// The frames one part held, as its video packets were read.
struct PartFrames {
    std::int64_t first = -1, last = -1, count = 0;
};

// Copies the parts' packets into the join, one part after another, checking
// as it goes that each part holds the frames it says and follows the one
// before; captions shown across a cut are written once.
class PacketCopier {
public:
    PacketCopier(AVFormatContext& out, const ContainerSpec& container, AVRational frameRate, std::string output)
        : out_(out), container_(container), frameRate_(frameRate), output_(std::move(output)) {
        packet_.reset(av_packet_alloc());
        if (!packet_) throwAvError("av_packet_alloc", AVERROR(ENOMEM), output_);
    }

    // Returns the frames the part held.
    std::int64_t copy(Part& part) {
        PartFrames frames;
        AVFormatContext& in = *part.format;
        for (;;) {
            const int ret = av_read_frame(&in, packet_.get());
            if (ret == AVERROR_EOF) break;
            if (ret < 0) throw InputError("concat: cannot read " + part.path + ": " + avErrorText(ret));
            AVStream* is = in.streams[packet_->stream_index];
            const bool keep =
                is->codecpar->codec_type == AVMEDIA_TYPE_VIDEO ? keepVideo(part, *is, frames) : keepCaption(*is);
            if (!keep) {
                av_packet_unref(packet_.get());
                continue;
            }
            av_packet_rescale_ts(packet_.get(), is->time_base, out_.streams[packet_->stream_index]->time_base);
            packet_->pos = -1;
            avCheck(av_interleaved_write_frame(&out_, packet_.get()), "av_interleaved_write_frame", output_);
        }
        checkHeld(part, frames);
        frameShift_ += frames.count;
        return frames.count;
    }

private:
    std::int64_t frameOf(std::int64_t ts, AVRational tb) const { return av_rescale_q(ts, tb, av_inv_q(frameRate_)); }

    bool keepVideo(const Part& part, const AVStream& is, PartFrames& frames) {
        AVPacket& packet = *packet_;
        if (packet.size == 0) return false;  // AVI's padding, none of ours
        // A frame index no scene can have (a timestamp missing or absurd)
        // says the file is not a part: never computed with.
        constexpr auto kMostFrames = static_cast<std::int64_t>(kMaxFps * kMaxDurationSec);
        const std::int64_t f = packet.pts == AV_NOPTS_VALUE ? -1 : frameOf(packet.pts, is.time_base);
        if (f < 0 || f >= kMostFrames)
            throw InputError("concat: " + part.path + " has a frame at " +
                             (packet.pts == AV_NOPTS_VALUE ? std::string("no time") : "frame " + std::to_string(f)) +
                             ": not a part cgem rendered");
        // A part opens with its keyframe, the lowest frame it holds: it must
        // be where the part before ended, checked before anything of it is
        // written.
        if (frames.count == 0 && !container_.timestampsFromZero && nextFrame_ >= 0 && f != nextFrame_)
            throw InputError("concat: " + part.path + " starts at frame " + std::to_string(f) +
                             " but the part before it ended at frame " + std::to_string(nextFrame_ - 1) +
                             (f > nextFrame_ ? ": a part is missing" : ": the parts overlap"));
        if (frames.first < 0 || f < frames.first) frames.first = f;
        frames.last = std::max(frames.last, f);
        ++frames.count;
        if (container_.timestampsFromZero) {
            const std::int64_t shift = av_rescale_q(frameShift_, av_inv_q(frameRate_), is.time_base);
            packet.pts += shift;
            if (packet.dts != AV_NOPTS_VALUE) packet.dts += shift;
        }
        return true;
    }

    // Captions: each part has those shown during it, so one across a cut
    // comes twice; MP4 also fills a part's gaps with empty samples (one
    // before its first caption). Kept: what is new and not earlier than what
    // was written.
    bool keepCaption(const AVStream& is) {
        const AVPacket& packet = *packet_;
        const std::int64_t t = av_rescale_q(packet.pts, is.time_base, AVRational{1, 1000});
        std::pair<std::int64_t, std::string> key{
            t, std::string(reinterpret_cast<const char*>(packet.data), static_cast<std::size_t>(packet.size))};
        const auto last = lastCaptionMs_.find(packet.stream_index);
        const bool earlier = last != lastCaptionMs_.end() && t < last->second;
        // MP4's empty samples (a 2-byte text length of 0) are the muxer's own
        // gap fill: it writes them again where the join needs them, so a
        // copied one would come twice.
        const bool muxersFill = is.codecpar->codec_id == AV_CODEC_ID_MOV_TEXT && packet.size == 2 &&
                                packet.data[0] == 0 && packet.data[1] == 0;
        if (earlier || muxersFill || !captionsSeen_.insert(std::move(key)).second) return false;
        lastCaptionMs_[packet.stream_index] = t;
        return true;
    }

    // The part held what its tag says, and (where timestamps run on) frames
    // without a gap.
    void checkHeld(const Part& part, const PartFrames& frames) {
        if (frames.count == 0) throw InputError("concat: " + part.path + " has no frames");
        if (part.tag) {
            const std::string says =
                " but says it holds frames " + std::to_string(part.tag->first) + "-" + std::to_string(part.tag->last);
            if (frames.count != part.tag->last - part.tag->first + 1)
                throw InputError("concat: " + part.path + " holds " + std::to_string(frames.count) + " frames" + says);
            if (!container_.timestampsFromZero && frames.first != part.tag->first)
                throw InputError("concat: " + part.path + " starts at frame " + std::to_string(frames.first) + says);
        }
        if (container_.timestampsFromZero) return;
        if (frames.last - frames.first + 1 != frames.count)
            throw InputError("concat: " + part.path + " has " + std::to_string(frames.count) + " frames for frames " +
                             std::to_string(frames.first) + "-" + std::to_string(frames.last) +
                             ": not a part cgem rendered");
        nextFrame_ = frames.last + 1;
    }

    AVFormatContext& out_;
    const ContainerSpec& container_;
    AVRational frameRate_;
    std::string output_;
    PacketPtr packet_;
    std::set<std::pair<std::int64_t, std::string>> captionsSeen_;  // (ms, bytes) written
    std::map<int, std::int64_t> lastCaptionMs_;  // per caption stream
    std::int64_t nextFrame_ = -1;  // the frame the next part must start at
    std::int64_t frameShift_ = 0;  // AVI: parts count from 0, the join from the first part
};

}  // namespace

ConcatResult concatParts(const std::vector<std::string>& parts, const std::string& output, bool whole) {
    quietFfmpegLogging();
    if (parts.empty()) throw InputError("concat: no parts given");
    const ContainerSpec& container = joinableContainerOf(output);
    std::vector<Part> opened = openParts(parts, output, container);

    // Read (and checked) before anything is written.
    const std::optional<std::string> captions =
        container.captionsBeside ? readCaptionsBeside(captionsPathFor(parts.front())) : std::nullopt;
    const std::optional<PartTag> tag = joinedTag(opened);
    if (whole) checkWhole(tag, parts);

    AtomicOutputPath atomic(output);
    OutputFormatContextPtr out = openJoin(atomic, output, container, *opened.front().format, tag);
    PacketCopier copier(*out, container, frameRateOf(opened.front()), output);
    ConcatResult result;
    for (Part& part : opened) result.frames += copier.copy(part);
    avCheck(av_write_trailer(out.get()), "av_write_trailer", output);
    avCheck(closeOutputIo(out.get()), "closing the output", output);
    atomic.commit("video");

    // The scene's captions beside the first part go beside the join.
    if (captions) {
        const std::string& text = *captions;
        writeFileAtomically(captionsPathFor(output), reinterpret_cast<const unsigned char*>(text.data()), text.size(),
                            "captions");
        result.captionsCopied = true;
    }
    return result;
}

}  // namespace cgem::encode
