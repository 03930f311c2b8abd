// Our Cinepak encoder against FFmpeg's Cinepak decoder (what players use) and
// FFmpeg's Cinepak encoder (what it replaces): the decoder shows exactly the
// picture the encoder believes it shows, at a quality no worse than FFmpeg's.
#include "encode/cinepak/cinepak_colour.hpp"
#include "encode/cinepak/cinepak_encoder.hpp"
#include "encode/cinepak/codebook.hpp"
#include "encode/ffmpeg_support.hpp"
#include "video_test_support.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavutil/pixdesc.h>
}

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace cgem::encode::cinepak {
namespace {

using Rgb = std::vector<std::uint8_t>;  // RGB24 rows

// FFmpeg's decoder, fed our packets one by one (no container in between).
class FfmpegCinepakDecoder {
public:
    FfmpegCinepakDecoder(int width, int height) {
        const AVCodec* dec = avcodec_find_decoder(AV_CODEC_ID_CINEPAK);
        if (!dec) throw std::runtime_error("no Cinepak decoder");
        ctx_.reset(avcodec_alloc_context3(dec));
        ctx_->width = width;
        ctx_->height = height;
        ctx_->bits_per_coded_sample = 24;
        avCheck(avcodec_open2(ctx_.get(), dec, nullptr), "avcodec_open2", "cinepak decoder");
        frame_.reset(av_frame_alloc());
        packet_.reset(av_packet_alloc());
    }
    Rgb decode(const PacketEncoder::Packet& p) {
        avCheck(av_new_packet(packet_.get(), static_cast<int>(p.size)), "av_new_packet", "test");
        std::memcpy(packet_->data, p.data, p.size);
        if (p.keyframe) packet_->flags |= AV_PKT_FLAG_KEY;
        avCheck(avcodec_send_packet(ctx_.get(), packet_.get()), "avcodec_send_packet", "cinepak decoder");
        av_packet_unref(packet_.get());
        avCheck(avcodec_receive_frame(ctx_.get(), frame_.get()), "avcodec_receive_frame", "cinepak decoder");
        EXPECT_EQ(frame_->format, AV_PIX_FMT_RGB24) << av_get_pix_fmt_name(static_cast<AVPixelFormat>(frame_->format));
        Rgb rgb(static_cast<std::size_t>(ctx_->width) * static_cast<std::size_t>(ctx_->height) * 3);
        for (int y = 0; y < ctx_->height; ++y)
            std::memcpy(&rgb[static_cast<std::size_t>(y) * static_cast<std::size_t>(ctx_->width) * 3],
                        frame_->data[0] + static_cast<std::ptrdiff_t>(y) * frame_->linesize[0],
                        static_cast<std::size_t>(ctx_->width) * 3);
        av_frame_unref(frame_.get());
        return rgb;
    }

private:
    CodecContextPtr ctx_;
    FramePtr frame_;
    PacketPtr packet_;
};

Rgb rgbOf(const ImageRGBA8& img) {
    Rgb out;
    for (std::size_t i = 0; i < img.sizeBytes(); i += 4) out.insert(out.end(), img.data() + i, img.data() + i + 3);
    return out;
}

double psnr(const std::vector<Rgb>& a, const std::vector<Rgb>& b) {
    double se = 0, n = 0;
    for (std::size_t f = 0; f < a.size(); ++f)
        for (std::size_t i = 0; i < a[f].size(); ++i) {
            const double d = double(a[f][i]) - double(b[f][i]);
            se += d * d;
            n += 1;
        }
    return 10 * std::log10(255.0 * 255.0 / (se / n));
}

// Like a lesson frame: a dark flat background, an anti-aliased bar turning
// about the centre, a ring, a small bright label-like patch; saturated colours.
ImageRGBA8 drawnFrame(int w, int h, int index) {
    ImageRGBA8 img(w, h);
    const double angle = 0.15 * index, cx = w / 2.0, cy = h / 2.0;
    const double dx = std::cos(angle), dy = std::sin(angle);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double r = 24, g = 28, b = 38;
            auto blend = [&](double cover, double cr, double cg, double cb) {
                cover = std::clamp(cover, 0.0, 1.0);
                r += (cr - r) * cover;
                g += (cg - g) * cover;
                b += (cb - b) * cover;
            };
            const double px = x + 0.5 - cx, py = y + 0.5 - cy;
            const double along = px * dx + py * dy, across = std::abs(-px * dy + py * dx);
            if (along > 0 && along < 0.45 * w) blend(2.5 - across, 255, 140, 0);
            blend(1.5 - std::abs(std::hypot(px, py) - 0.3 * h), 0, 200, 255);
            if (x > 4 && x < 4 + w / 5 && y > 4 && y < 10) blend(((x / 2 + y) % 3) == 0 ? 1.0 : 0.2, 255, 255, 255);
            img.set(x, y,
                    {static_cast<std::uint8_t>(std::lround(r)), static_cast<std::uint8_t>(std::lround(g)),
                     static_cast<std::uint8_t>(std::lround(b)), 255});
        }
    return img;
}

ImageRGBA8 noiseFrame(int w, int h, unsigned seed) {
    std::mt19937 rng(seed);
    ImageRGBA8 img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            img.set(x, y,
                    {static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()),
                     static_cast<std::uint8_t>(rng()), 255});
    return img;
}

struct Encoded {
    std::vector<Rgb> decoded, reconstructed;
    std::vector<bool> keyframes;
    std::vector<std::size_t> sizes;
};

Encoded encodeAndDecode(const std::vector<ImageRGBA8>& frames, const EncoderOptions& options = {}) {
    const int w = frames.front().width(), h = frames.front().height();
    CinepakEncoder encoder(w, h, options);
    FfmpegCinepakDecoder decoder(w, h);
    Encoded e;
    for (const ImageRGBA8& f : frames) {
        const PacketEncoder::Packet p = encoder.encode(f);
        e.keyframes.push_back(p.keyframe);
        e.sizes.push_back(p.size);
        e.decoded.push_back(decoder.decode(p));
        e.reconstructed.push_back(encoder.reconstruction());
    }
    return e;
}

void expectDecoderAgrees(const Encoded& e) {
    for (std::size_t i = 0; i < e.decoded.size(); ++i) {
        ASSERT_EQ(e.decoded[i].size(), e.reconstructed[i].size());
        const auto diff = std::mismatch(e.decoded[i].begin(), e.decoded[i].end(), e.reconstructed[i].begin());
        EXPECT_TRUE(diff.first == e.decoded[i].end())
            << "frame " << i << ": FFmpeg decodes byte " << (diff.first - e.decoded[i].begin()) << " as "
            << int(*diff.first) << ", the encoder expected " << int(*diff.second);
    }
}

TEST(Cinepak, ErrorMetricIsTheDecodersRgbError) {
    // For any two entries the decoder shows without clipping, the weighted
    // distance of their points is 168 x the squared RGB error of their pixels.
    std::mt19937 rng(7);
    for (int trial = 0; trial < 2000; ++trial) {
        Entry a, b;
        for (Entry* e : {&a, &b}) {
            e->u = static_cast<std::int8_t>(static_cast<int>(rng() % 61) - 30);
            e->v = static_cast<std::int8_t>(static_cast<int>(rng() % 61) - 30);
            for (auto& y : e->y) y = static_cast<std::uint8_t>(70 + rng() % 116);
        }
        const DecodedEntry da = decode(a), db = decode(b);
        std::int64_t sse = 0;
        for (int k = 0; k < 4; ++k)
            for (int c = 0; c < 3; ++c) {
                const int d = int{da[static_cast<std::size_t>(k)][static_cast<std::size_t>(c)]} -
                              int{db[static_cast<std::size_t>(k)][static_cast<std::size_t>(c)]};
                sse += d * d;
            }
        ASSERT_EQ(distance(pointOf(da), pointOf(db)), 168 * sse) << "trial " << trial;
    }
}

TEST(Cinepak, QuantizedEntryIsNearItsPoint) {
    // quantize() finds the entry whose decoded pixels match a point's pixels
    // to within rounding: each channel off by at most 2.
    std::mt19937 rng(3);
    for (int trial = 0; trial < 2000; ++trial) {
        std::array<std::array<std::uint8_t, 3>, 4> px{};
        const int base[3] = {int(40 + rng() % 170), int(40 + rng() % 170), int(40 + rng() % 170)};
        for (auto& p : px)
            for (int c = 0; c < 3; ++c)
                p[static_cast<std::size_t>(c)] = static_cast<std::uint8_t>(base[c] + int(rng() % 9) - 4);
        // Same chroma on all four (what one entry can show), luma varying.
        const int dy[4] = {0, 6, -5, 3};
        for (int k = 0; k < 4; ++k)
            for (int c = 0; c < 3; ++c)
                px[static_cast<std::size_t>(k)][static_cast<std::size_t>(c)] =
                    static_cast<std::uint8_t>(base[c] + dy[k]);
        const DecodedEntry d = decode(quantize(pointOf({px[0].data(), px[1].data(), px[2].data(), px[3].data()})));
        for (int k = 0; k < 4; ++k)
            for (int c = 0; c < 3; ++c)
                ASSERT_LE(std::abs(int{d[static_cast<std::size_t>(k)][static_cast<std::size_t>(c)]} -
                                   int{px[static_cast<std::size_t>(k)][static_cast<std::size_t>(c)]}),
                          2)
                    << "trial " << trial << " pixel " << k << " channel " << c;
    }
}

TEST(Cinepak, FfmpegDecodesWhatTheEncoderReconstructs) {
    // Keyframes and the frames between, several strips, V1 and V4 blocks,
    // skipped blocks, clipped saturated colours and noise.
    std::vector<ImageRGBA8> frames;
    for (int i = 0; i < 8; ++i) frames.push_back(drawnFrame(96, 72, i));
    frames.push_back(noiseFrame(96, 72, 1));
    frames.push_back(frames[3]);
    frames.push_back(test::makeFrame(96, 72, 2));
    EncoderOptions options;
    options.keyframeInterval = 5;
    options.stripRows = 24;  // three strips
    const Encoded e = encodeAndDecode(frames, options);
    expectDecoderAgrees(e);
    EXPECT_EQ(e.keyframes,
              (std::vector<bool>{true, false, false, false, false, true, false, false, false, false, true}));
    // The reconstruction is a real picture of the input, not just consistent.
    std::vector<Rgb> sources;
    for (const ImageRGBA8& f : frames) sources.push_back(rgbOf(f));
    EXPECT_GT(psnr({sources[2]}, {e.decoded[2]}), 27.0);
}

TEST(Cinepak, OddSizesAndOneStripPerFourRows) {
    for (const auto [w, h, rows] :
         {std::array{4, 4, 4}, std::array{8, 12, 4}, std::array{200, 8, 160}, std::array{12, 200, 8}}) {
        SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
        std::vector<ImageRGBA8> frames = {drawnFrame(w, h, 0), drawnFrame(w, h, 1), noiseFrame(w, h, 5)};
        EncoderOptions options;
        options.stripRows = rows;
        const Encoded e = encodeAndDecode(frames, options);
        expectDecoderAgrees(e);
    }
    // Decoders keep 32 strips at most: a tall frame gets taller strips.
    EncoderOptions options;
    options.stripRows = 4;
    EXPECT_EQ(CinepakEncoder(16, 400, options).strips(), 25);
    EXPECT_EQ(CinepakEncoder(16, 1000, options).strips(), 32);
}

// The strips of one frame: {id, size} from the frame header on, checking
// that the sizes add up.
std::vector<std::pair<int, std::size_t>> stripsOf(const PacketEncoder::Packet& p) {
    auto be = [&](std::size_t at, int n) {
        std::size_t v = 0;
        for (int i = 0; i < n; ++i) v = v << 8 | p.data[at + static_cast<std::size_t>(i)];
        return v;
    };
    EXPECT_EQ(be(1, 3), p.size);
    std::vector<std::pair<int, std::size_t>> strips;
    std::size_t at = 10;
    for (std::size_t i = 0; i < be(8, 2); ++i) {
        strips.push_back({p.data[at], be(at + 1, 3)});
        // Chunks inside the strip, each with its own 24-bit size.
        for (std::size_t c = at + 12; c < at + strips.back().second; c += be(c + 1, 3)) {
            EXPECT_LT(be(c + 1, 3), 0x10000u) << "chunk " << std::hex << int{p.data[c]};
            EXPECT_GE(be(c + 1, 3), 4u);
        }
        at += strips.back().second;
    }
    EXPECT_EQ(at, p.size);
    return strips;
}

TEST(Cinepak, StripsFitVintageDecoders) {
    // Old decoders read strip and chunk sizes as 16 bits: even noise, every
    // block V4, stays below 64 KiB a strip 1920 wide (strips of 120 rows).
    const ImageRGBA8 noise = noiseFrame(1920, 360, 9);
    CinepakEncoder encoder(1920, 360);
    const auto key = stripsOf(encoder.encode(noise));
    EXPECT_EQ(key.size(), 3u);
    std::size_t biggest = 0;
    for (const auto& [id, size] : key) {
        EXPECT_EQ(id, 0x10);
        EXPECT_LT(size, 0x10000u);
        biggest = std::max(biggest, size);
    }
    EXPECT_GT(biggest, 40000u);  // noise really did fill them
    for (const auto& [id, size] : stripsOf(encoder.encode(noiseFrame(1920, 360, 10)))) {
        EXPECT_EQ(id, 0x11);
        EXPECT_LT(size, 0x10000u);
    }
}

TEST(Cinepak, UnchangedPicturesCostAlmostNothing) {
    const ImageRGBA8 still = drawnFrame(160, 120, 4);
    EncoderOptions options;
    options.keyframeInterval = 100;
    const Encoded e = encodeAndDecode({still, still, still, still}, options);
    expectDecoderAgrees(e);
    // A keyframe's codebooks and indices, then only headers and skip bits:
    // 10 + 12 per strip + 4 + 1200 blocks of one bit, in 32-bit words.
    EXPECT_GT(e.sizes[0], 2000u);
    for (std::size_t i = 1; i < e.sizes.size(); ++i)
        EXPECT_EQ(e.sizes[i], 10u + 12 + 4 + (1200 + 31) / 32 * 4) << "frame " << i;
    EXPECT_EQ(e.decoded[3], e.decoded[0]);
}

TEST(Cinepak, BadSizesAreRefused) {
    for (const auto [w, h] : {std::array{6, 8}, std::array{8, 6}, std::array{0, 8}, std::array{4096, 8}}) {
        const std::string msg = test::inputErrorOf([&] { CinepakEncoder(w, h); });
        EXPECT_NE(msg.find("multiples of 4"), std::string::npos) << msg;
    }
    CinepakEncoder encoder(8, 8);
    EXPECT_NE(test::inputErrorOf([&] { encoder.encode(ImageRGBA8(8, 12)); }).find("8x12"), std::string::npos);
}

// FFmpeg's encoder (the one we replaced) on the same frames, decoded.
std::vector<Rgb> ffmpegEncodeDecode(const std::vector<ImageRGBA8>& frames, std::size_t& bytes) {
    const int w = frames.front().width(), h = frames.front().height();
    const AVCodec* enc = avcodec_find_encoder_by_name("cinepak");
    if (!enc) throw std::runtime_error("no FFmpeg Cinepak encoder");
    CodecContextPtr ctx(avcodec_alloc_context3(enc));
    ctx->width = w;
    ctx->height = h;
    ctx->pix_fmt = AV_PIX_FMT_RGB24;
    ctx->time_base = {1, 30};
    ctx->gop_size = 60;
    avCheck(avcodec_open2(ctx.get(), enc, nullptr), "avcodec_open2", "ffmpeg cinepak");
    FramePtr frame(av_frame_alloc());
    frame->format = AV_PIX_FMT_RGB24;
    frame->width = w;
    frame->height = h;
    avCheck(av_frame_get_buffer(frame.get(), 0), "av_frame_get_buffer", "test");
    PacketPtr packet(av_packet_alloc());
    FfmpegCinepakDecoder decoder(w, h);
    std::vector<Rgb> out;
    bytes = 0;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        avCheck(av_frame_make_writable(frame.get()), "av_frame_make_writable", "test");
        const Rgb rgb = rgbOf(frames[i]);
        for (int y = 0; y < h; ++y)
            std::memcpy(frame->data[0] + static_cast<std::ptrdiff_t>(y) * frame->linesize[0],
                        &rgb[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) * 3],
                        static_cast<std::size_t>(w) * 3);
        frame->pts = static_cast<std::int64_t>(i);
        avCheck(avcodec_send_frame(ctx.get(), frame.get()), "avcodec_send_frame", "ffmpeg cinepak");
        avCheck(avcodec_receive_packet(ctx.get(), packet.get()), "avcodec_receive_packet", "ffmpeg cinepak");
        bytes += static_cast<std::size_t>(packet->size);
        out.push_back(decoder.decode(
            {packet->data, static_cast<std::size_t>(packet->size), (packet->flags & AV_PKT_FLAG_KEY) != 0}));
        av_packet_unref(packet.get());
    }
    return out;
}

TEST(Cinepak, AsGoodAsFfmpegsEncoder) {
    // The bar: within 0.5 dB of FFmpeg's encoder on lesson-like frames.
    std::vector<ImageRGBA8> frames;
    for (int i = 0; i < 12; ++i) frames.push_back(drawnFrame(160, 120, i));
    std::vector<Rgb> sources;
    for (const ImageRGBA8& f : frames) sources.push_back(rgbOf(f));
    std::size_t ffmpegBytes = 0;
    const double theirs = psnr(sources, ffmpegEncodeDecode(frames, ffmpegBytes));
    const Encoded e = encodeAndDecode(frames);
    const double ours = psnr(sources, e.decoded);
    std::size_t ourBytes = 0;
    for (std::size_t s : e.sizes) ourBytes += s;
    std::cout << "Cinepak 160x120, 12 frames: ours " << ours << " dB, " << ourBytes << " bytes; FFmpeg's " << theirs
              << " dB, " << ffmpegBytes << " bytes\n";
    EXPECT_GE(ours, theirs - 0.5);
    EXPECT_LE(ourBytes, 2 * ffmpegBytes);
}

}  // namespace
}  // namespace cgem::encode::cinepak
