#include "video_test_support.hpp"

#include "core/error.hpp"

extern "C" {
#include <libavutil/opt.h>
}

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <stdexcept>

namespace cgem::encode::test {

namespace fs = std::filesystem;

ImageRGBA8 makeFrame(int width, int height, int index) {
    ImageRGBA8 img(width, height);
    const int side = std::max(4, width / 4);
    const int sx = (index * 3) % std::max(1, width - side);
    const int sy = (index * 2) % std::max(1, height - side);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const double fx = width > 1 ? double(x) / (width - 1) : 0.0;
            const double fy = height > 1 ? double(y) / (height - 1) : 0.0;
            int r = int(40 + 120 * fx) + 2 * index;
            int g = int(40 + 120 * fy) + index;
            int b = int(160 - 80 * fx) + 3 * index;
            // The same offset on R, G and B changes luma only, so the square's
            // edges do not fight chroma subsampling.
            if (x >= sx && x < sx + side && y >= sy && y < sy + side) {
                r += 50;
                g += 50;
                b += 50;
            }
            auto clamp = [](int v) { return static_cast<std::uint8_t>(std::clamp(v, 0, 255)); };
            img.set(x, y, {clamp(r), clamp(g), clamp(b), 255});
        }
    }
    return img;
}

std::vector<ImageRGBA8> makeFrames(int width, int height, int count) {
    std::vector<ImageRGBA8> frames;
    for (int i = 0; i < count; ++i) frames.push_back(makeFrame(width, height, i));
    return frames;
}

void encodeTo(const std::string& path, const VideoSettings& settings, const std::vector<ImageRGBA8>& frames) {
    auto sink = openVideoOutput(path, settings);
    for (const auto& f : frames) sink->write(f);
    EXPECT_EQ(sink->framesWritten(), static_cast<std::int64_t>(frames.size()));
    sink->finish();
}

void expectFramesClose(const std::vector<ImageRGBA8>& expected, const std::vector<ImageRGBA8>& actual, double maxMean,
                       int maxAbs) {
    ASSERT_EQ(actual.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        const PixelError e = compareRgb(expected[i], actual[i]);
        EXPECT_LT(e.meanAbs, maxMean) << "frame " << i;
        EXPECT_LT(e.maxAbs, maxAbs) << "frame " << i;
    }
}

namespace {

void must(int ret, const char* call) { avCheck(ret, call, "test decoder"); }

ImageRGBA8 toRgba(const AVFrame& f) {
    const auto fmt = static_cast<AVPixelFormat>(f.format);
    SwsContextPtr sws(sws_alloc_context());
    if (!sws) throw std::runtime_error("sws_alloc_context");
    SwsContext* s = sws.get();
    auto set = [&](const char* name, std::int64_t v) { must(av_opt_set_int(s, name, v, 0), name); };
    set("srcw", f.width);
    set("srch", f.height);
    set("src_format", fmt);
    set("dstw", f.width);
    set("dsth", f.height);
    set("dst_format", AV_PIX_FMT_RGBA);
    set("sws_flags", SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT | SWS_BITEXACT);
    int xpos = 0, ypos = 0;
    if (f.chroma_location != AVCHROMA_LOC_UNSPECIFIED &&
        avcodec_enum_to_chroma_pos(&xpos, &ypos, f.chroma_location) == 0) {
        set("src_h_chr_pos", xpos);
        set("src_v_chr_pos", ypos);
    }
    must(sws_init_context(s, nullptr, nullptr), "sws_init_context");
    // AVColorSpace values index sws_getCoefficients' table; unknown ones give
    // swscale's default (BT.601), as FFmpeg itself assumes for untagged video.
    const int* coeffs = sws_getCoefficients(f.colorspace);
    const int srcFull = f.color_range == AVCOL_RANGE_JPEG ? 1 : 0;
    if (sws_setColorspaceDetails(s, coeffs, srcFull, coeffs, 1, 0, 1 << 16, 1 << 16) < 0)
        throw std::runtime_error("sws_setColorspaceDetails");
    ImageRGBA8 out(f.width, f.height);
    std::uint8_t* dst[1] = {out.data()};
    const int dstStride[1] = {static_cast<int>(out.rowBytes())};
    must(sws_scale(s, f.data, f.linesize, 0, f.height, dst, dstStride), "sws_scale");
    return out;
}

}  // namespace

std::string fourccText(std::uint32_t tag) {
    std::string s;
    for (int i = 0; i < 4 && tag; ++i) s += static_cast<char>((tag >> (8 * i)) & 0xFF);
    return s;
}

DecodedVideo decodeVideo(const fs::path& file) {
    DecodedVideo v;
    AVFormatContext* raw = nullptr;
    must(avformat_open_input(&raw, file.string().c_str(), nullptr, nullptr), "avformat_open_input");
    InputFormatContextPtr in(raw);
    must(avformat_find_stream_info(in.get(), nullptr), "avformat_find_stream_info");
    const AVCodec* decoder = nullptr;
    const int si = av_find_best_stream(in.get(), AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
    must(si, "av_find_best_stream");
    AVStream* st = in->streams[si];
    v.formatName = in->iformat->name;
    v.codecId = st->codecpar->codec_id;
    v.codecTag = st->codecpar->codec_tag;
    v.width = st->codecpar->width;
    v.height = st->codecpar->height;
    v.pixFmt = static_cast<AVPixelFormat>(st->codecpar->format);
    v.profile = st->codecpar->profile;
    v.avgFrameRate = st->avg_frame_rate;
    v.rFrameRate = st->r_frame_rate;
    v.nbFrames = st->nb_frames;
    v.colorspace = st->codecpar->color_space;
    v.primaries = st->codecpar->color_primaries;
    v.transfer = st->codecpar->color_trc;
    v.range = st->codecpar->color_range;
    v.chromaLocation = st->codecpar->chroma_location;

    CodecContextPtr dec(avcodec_alloc_context3(decoder));
    if (!dec) throw std::runtime_error("avcodec_alloc_context3");
    must(avcodec_parameters_to_context(dec.get(), st->codecpar), "avcodec_parameters_to_context");
    dec->thread_count = 1;
    must(avcodec_open2(dec.get(), decoder, nullptr), "avcodec_open2");

    PacketPtr pkt(av_packet_alloc());
    FramePtr frame(av_frame_alloc());
    auto drain = [&] {
        for (;;) {
            const int ret = avcodec_receive_frame(dec.get(), frame.get());
            if (ret == AVERROR(EAGAIN) || ret == AVERROR_EOF) return;
            must(ret, "avcodec_receive_frame");
            v.frames.push_back(toRgba(*frame));
            av_frame_unref(frame.get());
        }
    };
    for (;;) {
        const int ret = av_read_frame(in.get(), pkt.get());
        if (ret == AVERROR_EOF) break;
        must(ret, "av_read_frame");
        if (pkt->stream_index == si) {
            const int sent = avcodec_send_packet(dec.get(), pkt.get());
            av_packet_unref(pkt.get());
            must(sent, "avcodec_send_packet");
            drain();
        } else {
            av_packet_unref(pkt.get());
        }
    }
    must(avcodec_send_packet(dec.get(), nullptr), "avcodec_send_packet(flush)");
    drain();
    return v;
}

PixelError compareRgb(const ImageRGBA8& a, const ImageRGBA8& b) {
    if (a.width() != b.width() || a.height() != b.height()) throw std::runtime_error("compareRgb: size mismatch");
    PixelError e;
    double sum = 0;
    const std::uint8_t* pa = a.data();
    const std::uint8_t* pb = b.data();
    const std::size_t n = a.sizeBytes();
    for (std::size_t i = 0; i < n; ++i) {
        if (i % 4 == 3) continue;  // alpha: not carried by YUV
        const int d = std::abs(int(pa[i]) - int(pb[i]));
        sum += d;
        e.maxAbs = std::max(e.maxAbs, d);
    }
    e.meanAbs = sum / (double(n) * 3 / 4);
    return e;
}

}  // namespace cgem::encode::test
