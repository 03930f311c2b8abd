// Captions: the WebVTT text, and the subtitle tracks MP4 (mov_text) and WebM
// (WebVTT) carry, read back with libavformat and FFmpeg's subtitle decoders.
#include "encode/frame_sink.hpp"
#include "encode/webvtt.hpp"
#include "support/temp_dir.hpp"
#include "video_test_support.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <gtest/gtest.h>

namespace cgem::encode {
namespace {

using cgem::test::TempDir;

TEST(WebVtt, CuesTimesAndEscapes) {
    const Captions c = {{0, 1.5, "a < b & c > d"}, {3661.5, 3662.0004, "two\n\nlines\n"}};
    EXPECT_EQ(webvttText(c),
              "WEBVTT\n"
              "\n1\n00:00:00.000 --> 00:00:01.500\na &lt; b &amp; c &gt; d\n"
              "\n2\n01:01:01.500 --> 01:01:02.000\ntwo\nlines\n");
    EXPECT_EQ(webvttTimestamp(59.9996), "00:01:00.000");
    EXPECT_EQ(webvttText({}), "WEBVTT\n");
}

struct Track {
    AVCodecID codec = AV_CODEC_ID_NONE;
    std::vector<std::pair<std::int64_t, std::int64_t>> timesMs;  // start, end
    std::vector<std::string> texts;  // as the decoder gives them (ASS events)
};

// The first subtitle stream of a file, decoded; codec NONE when there is none.
Track readTrack(const std::string& path) {
    Track t;
    AVFormatContext* fmt = nullptr;
    if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) throw std::runtime_error("open " + path);
    avformat_find_stream_info(fmt, nullptr);
    const int index = av_find_best_stream(fmt, AVMEDIA_TYPE_SUBTITLE, -1, -1, nullptr, 0);
    if (index < 0) {
        avformat_close_input(&fmt);
        return t;
    }
    AVStream* st = fmt->streams[index];
    t.codec = st->codecpar->codec_id;
    const AVCodec* dec = avcodec_find_decoder(t.codec);
    AVCodecContext* ctx = avcodec_alloc_context3(dec);
    avcodec_parameters_to_context(ctx, st->codecpar);
    ctx->pkt_timebase = st->time_base;
    EXPECT_GE(avcodec_open2(ctx, dec, nullptr), 0);
    AVPacket* pkt = av_packet_alloc();
    while (av_read_frame(fmt, pkt) >= 0) {
        if (pkt->stream_index == index) {
            AVSubtitle sub{};
            int got = 0;
            EXPECT_GE(avcodec_decode_subtitle2(ctx, &sub, &got, pkt), 0);
            if (got) {
                const AVRational ms{1, 1000};
                const std::int64_t start = av_rescale_q(pkt->pts, st->time_base, ms);
                t.timesMs.push_back({start, start + av_rescale_q(pkt->duration, st->time_base, ms)});
                std::string text;
                for (unsigned i = 0; i < sub.num_rects; ++i)
                    if (sub.rects[i]->ass) text += sub.rects[i]->ass;
                t.texts.push_back(text);
                avsubtitle_free(&sub);
            }
        }
        av_packet_unref(pkt);
    }
    av_packet_free(&pkt);
    avcodec_free_context(&ctx);
    avformat_close_input(&fmt);
    return t;
}

TEST(CaptionTracks, Mp4AndWebmCarryThemAviDoesNot) {
    TempDir dir;
    VideoSettings s;
    s.width = 64;
    s.height = 48;
    s.fps = 10;
    s.captions = {{0, 0.5, "first: a < b"}, {0.6, 1.0, "θ = 90.0°"}};
    const auto frames = test::makeFrames(64, 48, 10);
    for (const char* name : {"a.mp4", "a.webm", "a.avi"}) test::encodeTo((dir / name).string(), s, frames);

    const Track mp4 = readTrack((dir / "a.mp4").string());
    EXPECT_EQ(mp4.codec, AV_CODEC_ID_MOV_TEXT);
    const Track webm = readTrack((dir / "a.webm").string());
    EXPECT_EQ(webm.codec, AV_CODEC_ID_WEBVTT);
    for (const Track* t : {&mp4, &webm}) {
        ASSERT_EQ(t->texts.size(), 2u);
        EXPECT_EQ(t->timesMs[0], (std::pair<std::int64_t, std::int64_t>{0, 500}));
        EXPECT_EQ(t->timesMs[1], (std::pair<std::int64_t, std::int64_t>{600, 1000}));
        EXPECT_NE(t->texts[0].find("first: a"), std::string::npos) << t->texts[0];
        EXPECT_NE(t->texts[1].find("θ = 90.0°"), std::string::npos) << t->texts[1];
    }
    // mov_text shows the text as it is; the WebVTT track has < escaped (its decoder gives it back).
    EXPECT_NE(mp4.texts[0].find("a < b"), std::string::npos) << mp4.texts[0];
    EXPECT_EQ(readTrack((dir / "a.avi").string()).codec, AV_CODEC_ID_NONE);
    // The video is untouched by the track: every frame there.
    EXPECT_EQ(test::decodeVideo(dir / "a.mp4").frames.size(), 10u);
    EXPECT_EQ(test::decodeVideo(dir / "a.webm").frames.size(), 10u);
}

TEST(CaptionTracks, WhichOutputsGetAFileBeside) {
    EXPECT_TRUE(captionsBesideVideo("x.mp4"));
    EXPECT_TRUE(captionsBesideVideo("x.webm"));
    EXPECT_TRUE(captionsBesideVideo("x.avi"));
    EXPECT_FALSE(captionsBesideVideo("x.gif"));
    EXPECT_FALSE(captionsBesideVideo("frames/"));
    EXPECT_FALSE(captionsBesideVideo("x.y4m"));
    EXPECT_FALSE(captionsBesideVideo("-"));
}

}  // namespace
}  // namespace cgem::encode
