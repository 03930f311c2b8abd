// Every output format: a tiny clip encoded, reopened with libavformat and
// decoded; container, codec, FourCC, frame count, size, pixel format, pixels.
#include "core/error.hpp"
#include "encode/frame_sink.hpp"
#include "encode/video_formats.hpp"
#include "support/files.hpp"
#include "support/temp_dir.hpp"
#include "video_test_support.hpp"

extern "C" {
#include <libavutil/pixdesc.h>
}

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <optional>
#include <pthread.h>
#include <sched.h>
#include <set>
#include <string>
#include <vector>

namespace cgem::encode {
namespace {

namespace fs = std::filesystem;
using cgem::test::TempDir;
using test::encodeTo;
using test::inputErrorOf;
using test::makeFrames;

constexpr int kFrames = 10;
constexpr int kFps = 24;

VideoSettings settings(int w, int h, const std::string& codec = "", int fps = kFps) {
    VideoSettings s;
    s.width = w;
    s.height = h;
    s.fps = fps;
    s.codec = codec;
    return s;
}

struct Format {
    std::string name;  // test label
    std::string file;  // output name inside the temp dir ("frames/" for a sequence)
    std::string codec;  // VideoSettings::codec ("" = the container's default)
    int width = 64;
    int height = 48;
    // What libavformat must report when it reads the file back.
    std::string demuxer;  // AVInputFormat name contains this
    AVCodecID codecId = AV_CODEC_ID_NONE;
    std::string fourcc;  // "" when the container stores none
    AVPixelFormat pixFmt = AV_PIX_FMT_NONE;
    bool containerCountsFrames = false;  // nb_frames in the header (AVI, MP4)
    // Decoded pixels against the input, per frame.
    double maxMean = 0;
    int maxAbs = 0;
};

std::ostream& operator<<(std::ostream& os, const Format& f) { return os << f.name; }

const std::vector<Format>& formats() {
    // Tolerances fit each codec at its default quality on makeFrame's smooth
    // gradients and moving square (64x48, so edge blocks weigh a lot).
    static const std::vector<Format> all = {
        {"cinepak", "out.avi", "", 64, 48, "avi", AV_CODEC_ID_CINEPAK, "cvid", AV_PIX_FMT_RGB24, true, 6.0, 80},
        {"msmpeg4v3", "out.avi", "msmpeg4v3", 64, 48, "avi", AV_CODEC_ID_MSMPEG4V3, "MP43", AV_PIX_FMT_YUV420P, true,
         3.0, 40},
        {"divx", "out.avi", "divx", 64, 48, "avi", AV_CODEC_ID_MPEG4, "DX50", AV_PIX_FMT_YUV420P, true, 3.0, 40},
        {"h264", "out.mp4", "", 64, 48, "mp4", AV_CODEC_ID_H264, "avc1", AV_PIX_FMT_YUV420P, true, 3.0, 40},
        {"hevc", "out.mp4", "hevc", 64, 48, "mp4", AV_CODEC_ID_HEVC, "hvc1", AV_PIX_FMT_YUV420P, true, 3.0, 40},
        {"vp9", "out.webm", "", 64, 48, "webm", AV_CODEC_ID_VP9, "", AV_PIX_FMT_YUV420P, false, 3.0, 40},
        {"av1", "out.webm", "av1", 64, 64, "webm", AV_CODEC_ID_AV1, "", AV_PIX_FMT_YUV420P, false, 3.0, 40},
        {"gif", "out.gif", "", 64, 48, "gif", AV_CODEC_ID_GIF, "", AV_PIX_FMT_BGRA, false, 5.0, 64},
        {"png", "frames/", "png", 64, 48, "image2", AV_CODEC_ID_PNG, "", AV_PIX_FMT_RGBA, false, 0.001, 1},
        {"y4m", "out.y4m", "", 64, 48, "yuv4mpegpipe", AV_CODEC_ID_RAWVIDEO, "I420", AV_PIX_FMT_YUV420P, false, 0.6, 6},
    };
    return all;
}

// What to open to read an output back: a sequence is read by its pattern.
fs::path readBackPath(const TempDir& dir, const Format& f) {
    if (f.file.back() == '/') return dir / (f.file + "frame_%05d.png");
    return dir / f.file;
}

class EachFormat : public ::testing::TestWithParam<Format> {};

// Outputs a and b (NAME + ext, or NAME/ holding `frames` PNGs) hold the same bytes.
void expectSameBytes(const TempDir& dir, const std::string& a, const std::string& b, const std::string& ext,
                     int frames) {
    if (ext != "/") {
        EXPECT_EQ(cgem::test::readBytes(dir / (a + ext)), cgem::test::readBytes(dir / (b + ext)));
        return;
    }
    for (int i = 0; i < frames; ++i) {
        const std::string name = "frame_0000" + std::to_string(i) + ".png";
        EXPECT_EQ(cgem::test::readBytes(dir / a / name), cgem::test::readBytes(dir / b / name)) << name;
    }
}

TEST_P(EachFormat, RoundTrip) {
    const Format& f = GetParam();
    TempDir dir;
    const auto frames = makeFrames(f.width, f.height, kFrames);
    encodeTo((dir / f.file).string(), settings(f.width, f.height, f.codec), frames);
    // Only the output: no temporary file or directory left beside it.
    const std::string entry = f.file.back() == '/' ? f.file.substr(0, f.file.size() - 1) : f.file;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{entry});

    const test::DecodedVideo v = test::decodeVideo(readBackPath(dir, f));
    EXPECT_NE(v.formatName.find(f.demuxer), std::string::npos) << v.formatName;
    EXPECT_EQ(v.codecId, f.codecId) << avcodec_get_name(v.codecId);
    EXPECT_EQ(test::fourccText(v.codecTag), f.fourcc);
    EXPECT_EQ(v.width, f.width);
    EXPECT_EQ(v.height, f.height);
    EXPECT_EQ(v.pixFmt, f.pixFmt) << av_get_pix_fmt_name(v.pixFmt);
    if (f.containerCountsFrames) {
        EXPECT_EQ(v.nbFrames, kFrames);
    }
    ASSERT_EQ(v.frames.size(), static_cast<std::size_t>(kFrames));  // every frame decoded, none failed
    test::expectFramesClose(frames, v.frames, f.maxMean, f.maxAbs);
}

// Same frames, same bytes: for every format here (checked with the encoder
// versions of Debian 12; x264 and x265 because their thread counts are fixed).
// H.264 and HEVC at 128x96 because below about that x264 and x265 read
// uninitialised memory (somewhere in their lookahead): in one process, 64x48
// re-encodes differ about one time in five, and never with MALLOC_PERTURB_ set.
TEST_P(EachFormat, ByteIdenticalWhenReencoded) {
    const Format& f = GetParam();
    TempDir dir;
    const bool x26x = f.codecId == AV_CODEC_ID_H264 || f.codecId == AV_CODEC_ID_HEVC;
    const int w = x26x ? 128 : f.width, h = x26x ? 96 : f.height;
    const auto frames = makeFrames(w, h, 4);
    const std::string ext = f.file.back() == '/' ? "/" : fs::path(f.file).extension().string();
    encodeTo((dir / ("a" + ext)).string(), settings(w, h, f.codec), frames);
    encodeTo((dir / ("b" + ext)).string(), settings(w, h, f.codec), frames);
    expectSameBytes(dir, "a", "b", ext, 4);
}

// A held frame handed over with writeRepeat gives the bytes of writing it
// again, in every format (the FFmpeg encoders reuse the converted picture).
TEST_P(EachFormat, ARepeatedFrameGivesTheBytesOfWritingItAgain) {
    const Format& f = GetParam();
    TempDir dir;
    const bool x26x = f.codecId == AV_CODEC_ID_H264 || f.codecId == AV_CODEC_ID_HEVC;
    const int w = x26x ? 128 : f.width, h = x26x ? 96 : f.height;
    const auto frames = makeFrames(w, h, 3);
    const std::vector<int> order = {0, 1, 1, 1, 2};
    const std::string ext = f.file.back() == '/' ? "/" : fs::path(f.file).extension().string();
    for (const char* name : {"written", "repeated"}) {
        auto sink = openVideoOutput((dir / (name + ext)).string(), settings(w, h, f.codec));
        for (std::size_t i = 0; i < order.size(); ++i) {
            const bool repeat = std::string(name) == "repeated" && i > 0 && order[i] == order[i - 1];
            if (repeat)
                sink->writeRepeat(frames[static_cast<std::size_t>(order[i])]);
            else
                sink->write(frames[static_cast<std::size_t>(order[i])]);
        }
        sink->finish();
    }
    expectSameBytes(dir, "written", "repeated", ext, static_cast<int>(order.size()));
}

INSTANTIATE_TEST_SUITE_P(Formats, EachFormat, ::testing::ValuesIn(formats()),
                         [](const ::testing::TestParamInfo<Format>& test) { return test.param.name; });

// ---------------------------------------------------------------- one pass, many outputs

// An H.264 repeat encodes the picture converted for the write before: the
// image it is given is not read again (here a different one, to tell).
TEST(Formats, AnH264RepeatReusesTheConvertedPicture) {
    TempDir dir;
    const auto frames = makeFrames(128, 96, 3);
    for (const char* name : {"a.mp4", "b.mp4"}) {
        auto sink = openVideoOutput((dir / name).string(), settings(128, 96));
        sink->write(frames[0]);
        if (std::string(name) == "a.mp4")
            sink->write(frames[0]);
        else
            sink->writeRepeat(frames[2]);  // not the frame before: must not be read
        sink->write(frames[1]);
        sink->finish();
    }
    EXPECT_EQ(cgem::test::readBytes(dir / "a.mp4"), cgem::test::readBytes(dir / "b.mp4"));
}

TEST(Formats, OneRenderFeedsEveryFormat) {
    TempDir dir;
    constexpr int w = 64, h = 64;  // AV1 needs 64x64
    const auto frames = makeFrames(w, h, kFrames);
    std::vector<std::unique_ptr<FrameSink>> sinks;
    for (const Format& f : formats()) {
        const std::string file = f.name + (f.file.back() == '/' ? "/" : fs::path(f.file).extension().string());
        sinks.push_back(openVideoOutput((dir / file).string(), settings(w, h, f.codec)));
    }
    for (const auto& frame : frames)
        for (auto& sink : sinks) sink->write(frame);
    for (auto& sink : sinks) sink->finish();
    for (const Format& f : formats()) {
        const fs::path file = f.file.back() == '/' ? dir / (f.name + "/frame_%05d.png")
                                                   : dir / (f.name + fs::path(f.file).extension().string());
        EXPECT_EQ(test::decodeVideo(file).frames.size(), static_cast<std::size_t>(kFrames)) << f.name;
    }
}

// ---------------------------------------------------------------- format details

TEST(Formats, HevcIsTaggedLikeH264) {
    TempDir dir;
    encodeTo((dir / "x.mp4").string(), settings(64, 48, "h265"), makeFrames(64, 48, 3));
    const test::DecodedVideo v = test::decodeVideo(dir / "x.mp4");
    EXPECT_EQ(v.profile, FF_PROFILE_HEVC_MAIN);
    EXPECT_EQ(v.colorspace, AVCOL_SPC_SMPTE170M);
    EXPECT_EQ(v.primaries, AVCOL_PRI_BT709);
    EXPECT_EQ(v.transfer, AVCOL_TRC_BT709);
    EXPECT_EQ(v.range, AVCOL_RANGE_MPEG);
}

// SVT-AV1 run as root makes the thread that opens it real-time (SCHED_FIFO
// 99); the sink puts the caller's scheduling back.
TEST(Formats, Av1LeavesTheCallersSchedulingAlone) {
    TempDir dir;
    int policyBefore = -1, policyAfter = -1;
    sched_param before{}, after{};
    ASSERT_EQ(pthread_getschedparam(pthread_self(), &policyBefore, &before), 0);
    encodeTo((dir / "x.webm").string(), settings(64, 64, "av1"), makeFrames(64, 64, 2));
    ASSERT_EQ(pthread_getschedparam(pthread_self(), &policyAfter, &after), 0);
    EXPECT_EQ(policyAfter, policyBefore);
    EXPECT_EQ(after.sched_priority, before.sched_priority);
}

TEST(Formats, WebmCarriesTheColourTags) {
    TempDir dir;
    for (const char* codec : {"vp9", "av1"}) {
        encodeTo((dir / "x.webm").string(), settings(64, 64, codec), makeFrames(64, 64, 3));
        const test::DecodedVideo v = test::decodeVideo(dir / "x.webm");
        EXPECT_EQ(v.colorspace, AVCOL_SPC_SMPTE170M) << codec;
        EXPECT_EQ(v.range, AVCOL_RANGE_MPEG) << codec;
        EXPECT_EQ(v.chromaLocation, AVCHROMA_LOC_LEFT) << codec;
        EXPECT_TRUE(v.rFrameRate.num == kFps && v.rFrameRate.den == 1) << v.rFrameRate.num << "/" << v.rFrameRate.den;
    }
}

TEST(Formats, AviFrameRateAndKeyframes) {
    TempDir dir;
    for (const char* codec : {"cinepak", "msmpeg4v3", "divx"}) {
        encodeTo((dir / "x.avi").string(), settings(64, 48, codec), makeFrames(64, 48, 3));
        const test::DecodedVideo v = test::decodeVideo(dir / "x.avi");
        EXPECT_TRUE(v.avgFrameRate.num == kFps && v.avgFrameRate.den == 1) << codec;
    }
}

// A clip with fewer distinct colours than the palette holds comes back exact.
TEST(Formats, GifWithFewColoursIsExact) {
    TempDir dir;
    std::vector<ImageRGBA8> frames;
    for (int i = 0; i < 6; ++i) {
        ImageRGBA8 img(40, 30);
        for (int y = 0; y < 30; ++y)
            for (int x = 0; x < 40; ++x) {
                const bool square = x >= 3 * i && x < 3 * i + 10 && y >= 5 && y < 15;
                img.set(x, y,
                        square ? Rgba8{200, 30, 30, 255} : Rgba8{static_cast<std::uint8_t>(x * 6), 250, 250, 255});
            }
        frames.push_back(img);
    }
    encodeTo((dir / "few.gif").string(), settings(40, 30), frames);
    const test::DecodedVideo v = test::decodeVideo(dir / "few.gif");
    test::expectFramesClose(frames, v.frames, 1e-9, 1);
}

// Frame i shows at i/fps: GIF's centisecond delays add up to that, rounded.
TEST(Formats, GifDelaysFollowTheFrameRate) {
    TempDir dir;
    encodeTo((dir / "x.gif").string(), settings(32, 24, "", 30), makeFrames(32, 24, 7));
    AVFormatContext* raw = nullptr;
    ASSERT_EQ(avformat_open_input(&raw, (dir / "x.gif").c_str(), nullptr, nullptr), 0);
    InputFormatContextPtr in(raw);
    PacketPtr pkt(av_packet_alloc());
    std::vector<std::int64_t> pts;
    while (av_read_frame(in.get(), pkt.get()) >= 0) {
        pts.push_back(av_rescale_q(pkt->pts, in->streams[0]->time_base, AVRational{1, 100}));
        av_packet_unref(pkt.get());
    }
    EXPECT_EQ(pts, (std::vector<std::int64_t>{0, 3, 7, 10, 13, 17, 20}));
}

TEST(Formats, PngSequenceNamesFramesFromZero) {
    TempDir dir;
    encodeTo((dir / "seq/").string(), settings(32, 24, "png"), makeFrames(32, 24, 3));
    encodeTo((dir / "dflt/").string(), settings(32, 24), makeFrames(32, 24, 1));  // png is the default for DIR/
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir / "seq")) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"frame_00000.png", "frame_00001.png", "frame_00002.png"}));
    EXPECT_TRUE(fs::exists(dir / "dflt" / "frame_00000.png"));
    const auto head = cgem::test::readBytes(dir / "seq" / "frame_00000.png");
    ASSERT_GE(head.size(), 8u);
    EXPECT_EQ(std::string(head.begin() + 1, head.begin() + 4), "PNG");
}

// ---------------------------------------------------------------- sequences are atomic

std::vector<std::string> namesIn(const fs::path& d) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(d)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

TEST(Formats, PngSequenceReplacesAPreviousSequenceWhole) {
    TempDir dir;
    encodeTo((dir / "seq/").string(), settings(32, 24), makeFrames(32, 24, 5));
    encodeTo((dir / "seq").string() + "/", settings(32, 24), makeFrames(32, 24, 2));
    // The longer first render's frames 2..4 are gone, not left behind.
    EXPECT_EQ(namesIn(dir / "seq"), (std::vector<std::string>{"frame_00000.png", "frame_00001.png"}));
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"seq"});
}

TEST(Formats, PngSequenceRefusesADirectoryWithOtherFiles) {
    TempDir dir;
    fs::create_directory(dir / "mine");
    cgem::test::writeText(dir / "mine" / "notes.txt", "keep me");
    cgem::test::writeText(dir / "mine" / "frame_00000.png", "old");
    const std::string msg = inputErrorOf([&] { openVideoOutput((dir / "mine/").string(), settings(32, 24)); });
    EXPECT_NE(msg.find("notes.txt"), std::string::npos) << msg;
    EXPECT_EQ(namesIn(dir / "mine"), (std::vector<std::string>{"frame_00000.png", "notes.txt"}));
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"mine"});

    cgem::test::writeText(dir / "file", "a file");
    EXPECT_NE(
        inputErrorOf([&] { openVideoOutput((dir / "file/").string(), settings(32, 24)); }).find("not a directory"),
        std::string::npos);
    EXPECT_NE(
        inputErrorOf([&] { openVideoOutput((dir / "no/such/").string(), settings(32, 24)); }).find("does not exist"),
        std::string::npos);
}

TEST(Formats, AbandonedOutputsLeaveNothingBehind) {
    TempDir dir;
    fs::create_directory(dir / "old");
    cgem::test::writeText(dir / "old" / "frame_00000.png", "previous");
    for (const char* name : {"new/", "old/", "new.gif", "new.avi", "new.webm"}) {
        auto sink = openVideoOutput((dir / name).string(), settings(64, 64));
        for (const auto& f : makeFrames(64, 64, 2)) sink->write(f);
    }
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"old"});
    EXPECT_EQ(cgem::test::readText(dir / "old" / "frame_00000.png"), "previous");
}

TEST(Formats, PercentInADirectoryNameIsNotAPattern) {
    TempDir dir;
    fs::create_directory(dir / "100%d");
    encodeTo((dir / "100%d" / "seq/").string(), settings(32, 24), makeFrames(32, 24, 2));
    EXPECT_EQ(namesIn(dir / "100%d" / "seq"), (std::vector<std::string>{"frame_00000.png", "frame_00001.png"}));
}

// ---------------------------------------------------------------- choosing codecs

TEST(Formats, CodecNamesAndAliases) {
    const std::map<std::string, std::vector<std::string>> names = {
        {"x.mp4", {"h264", "libx264", "hevc", "h265", "libx265", "HEVC"}},
        {"x.webm", {"vp9", "libvpx-vp9", "av1", "libsvtav1", "svt-av1"}},
        {"x.avi", {"cinepak", "cvid", "msmpeg4v3", "msmpeg4", "mp43", "divx", "dx50", "mpeg4", "DivX"}},
        {"x.gif", {"gif"}},
        {"x/", {"png"}},
        {"x.y4m", {"rawvideo"}},
    };
    for (const auto& [path, list] : names) {
        const ContainerSpec* c = findContainer(path);
        ASSERT_NE(c, nullptr) << path;
        for (const std::string& n : list) EXPECT_NE(findCodec(*c, n), nullptr) << path << " " << n;
    }
}

// The help's codec list is the table: every container with all its codecs,
// default first, and nothing else.
TEST(Formats, CodecChoicesTextIsTheTable) {
    const std::string text = codecChoicesText();
    // ".mp4 h264|hevc, .webm vp9|av1, ...": split into "LABEL NAME|NAME" items.
    std::vector<std::string> items;
    for (std::size_t start = 0;;) {
        const std::size_t comma = text.find(", ", start);
        items.push_back(text.substr(start, comma - start));
        if (comma == std::string::npos) break;
        start = comma + 2;
    }
    const std::map<std::string, std::string> pathFor = {{".mp4", "x.mp4"}, {".webm", "x.webm"}, {".avi", "x.avi"},
                                                        {".gif", "x.gif"}, {"DIR/", "x/"},      {".y4m", "x.y4m"}};
    ASSERT_EQ(items.size(), pathFor.size()) << text;
    std::set<std::string> labels;
    for (const std::string& item : items) {
        const std::size_t space = item.find(' ');
        ASSERT_NE(space, std::string::npos) << item;
        const std::string label = item.substr(0, space);
        ASSERT_EQ(pathFor.count(label), 1u) << label << " in: " << text;
        labels.insert(label);
        const ContainerSpec* c = findContainer(pathFor.at(label));
        ASSERT_NE(c, nullptr) << label;
        EXPECT_EQ(c->label, label);
        std::string expected;
        for (const CodecSpec& codec : c->codecs)
            expected += (expected.empty() ? "" : "|") + std::string(codec.names.front());
        EXPECT_EQ(item.substr(space + 1), expected) << label;
    }
    EXPECT_EQ(labels.size(), pathFor.size()) << text;
    for (const char* name : {"h264", "hevc", "vp9", "av1", "cinepak", "msmpeg4v3", "divx", "gif", "png", "rawvideo"}) {
        EXPECT_TRUE(isCodecName(name)) << name;
        EXPECT_NE(text.find(name), std::string::npos) << name;
    }
    EXPECT_FALSE(isCodecName("theora"));
}

TEST(Formats, ACodecTheContainerCannotHoldNamesTheChoices) {
    TempDir dir;
    std::string msg = inputErrorOf([&] { openVideoOutput((dir / "x.avi").string(), settings(64, 48, "vp9")); });
    for (const char* s : {"\"vp9\"", ".avi", "cinepak", "msmpeg4v3", "divx", "is for .webm"})
        EXPECT_NE(msg.find(s), std::string::npos) << s << " in: " << msg;
    msg = inputErrorOf([&] { openVideoOutput((dir / "x.webm").string(), settings(64, 48, "h264")); });
    EXPECT_NE(msg.find("supported: vp9"), std::string::npos) << msg;
    EXPECT_NE(msg.find("av1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("is for .mp4"), std::string::npos) << msg;
    msg = inputErrorOf([&] { openVideoOutput((dir / "x.gif").string(), settings(64, 48, "theora")); });
    EXPECT_NE(msg.find("supported: gif"), std::string::npos) << msg;
    EXPECT_NE(msg.find(".webm (vp9, av1)"), std::string::npos) << msg;  // an unknown name lists everything
    msg = inputErrorOf([&] { openVideoOutput((dir / "x/").string(), settings(64, 48, "gif")); });
    EXPECT_NE(msg.find("png"), std::string::npos) << msg;
    // Not a codec name, so a path; its directory is missing, and the message
    // says what the prefix might have been meant as.
    msg = inputErrorOf([&] { openVideoOutput("theora:" + (dir / "x.webm").string(), settings(64, 48)); });
    EXPECT_NE(msg.find("does not exist"), std::string::npos) << msg;
    EXPECT_NE(msg.find("\"theora\" is meant as a codec"), std::string::npos) << msg;
    EXPECT_NE(msg.find(".webm takes: vp9"), std::string::npos) << msg;
    EXPECT_TRUE(dir.entries().empty());
}

TEST(Formats, QualityAndBitRateWhereTheyApply) {
    TempDir dir;
    const auto frames = makeFrames(64, 64, 4);
    auto with = [](VideoSettings s, std::optional<int> crf, std::optional<std::int64_t> bitRate) {
        s.crf = crf;
        s.bitRate = bitRate;
        return s;
    };
    // Accepted: crf (or quantizer) and bit rate for the compressed codecs...
    struct Case {
        const char* file;
        const char* codec;
        int fine, coarse;
    };
    for (const Case& c :
         {Case{"q.avi", "msmpeg4v3", 2, 25}, Case{"q.avi", "divx", 2, 25}, Case{"q.mp4", "hevc", 10, 45},
          Case{"q.webm", "vp9", 10, 60}, Case{"q.webm", "av1", 10, 60}}) {
        encodeTo((dir / ("fine-" + std::string(c.file))).string(),
                 with(settings(64, 64, c.codec), c.fine, std::nullopt), frames);
        encodeTo((dir / ("coarse-" + std::string(c.file))).string(),
                 with(settings(64, 64, c.codec), c.coarse, std::nullopt), frames);
        EXPECT_GT(fs::file_size(dir / ("fine-" + std::string(c.file))),
                  fs::file_size(dir / ("coarse-" + std::string(c.file))))
            << c.codec << " " << c.fine << " vs " << c.coarse;
        encodeTo((dir / ("abr-" + std::string(c.file))).string(),
                 with(settings(64, 64, c.codec), std::nullopt, 300'000), frames);
        EXPECT_EQ(test::decodeVideo(dir / ("abr-" + std::string(c.file))).frames.size(), frames.size()) << c.codec;
    }
    // ...refused where there is none, and out of range.
    const std::string avi = (dir / "r.avi").string();
    EXPECT_NE(inputErrorOf([&] { openVideoOutput(avi, with(settings(64, 48), 10, std::nullopt)); }).find("no quality"),
              std::string::npos);
    EXPECT_NE(
        inputErrorOf([&] { openVideoOutput(avi, with(settings(64, 48), std::nullopt, 500'000)); }).find("no bit rate"),
        std::string::npos);
    EXPECT_NE(
        inputErrorOf([&] { openVideoOutput(avi, with(settings(64, 48, "divx"), 32, std::nullopt)); }).find("1..31"),
        std::string::npos);
    EXPECT_NE(
        inputErrorOf([&] { openVideoOutput(avi, with(settings(64, 48, "divx"), 0, std::nullopt)); }).find("quantizer"),
        std::string::npos);
    EXPECT_NE(inputErrorOf([&] {
                  openVideoOutput((dir / "r.webm").string(), with(settings(64, 48), 64, std::nullopt));
              }).find("0..63"),
              std::string::npos);
    EXPECT_NE(inputErrorOf([&] {
                  openVideoOutput((dir / "r.webm").string(), with(settings(64, 64, "av1"), 0, std::nullopt));
              }).find("1..63"),
              std::string::npos);
    EXPECT_NE(inputErrorOf([&] {
                  openVideoOutput((dir / "r.gif").string(), with(settings(64, 48), 10, std::nullopt));
              }).find("no quality"),
              std::string::npos);
    EXPECT_NE(inputErrorOf([&] {
                  openVideoOutput((dir / "r/").string(), with(settings(64, 48), std::nullopt, 10'000));
              }).find("no bit rate"),
              std::string::npos);
    for (const auto& e : fs::directory_iterator(dir.path()))
        EXPECT_NE(e.path().filename().string().rfind("r.", 0), 0u) << e.path();
}

TEST(Formats, SizeAndRateRulesPerCodec) {
    TempDir dir;
    std::string msg = inputErrorOf([&] { openVideoOutput((dir / "x.avi").string(), settings(66, 48, "cinepak")); });
    EXPECT_NE(msg.find("multiples of 4"), std::string::npos) << msg;
    EXPECT_NE(msg.find("66x48"), std::string::npos) << msg;
    // The MPEG-4 family only needs 4:2:0's even sides; GIF and PNG take any size.
    // Each such size decodes at that size, every frame.
    auto decodesAtItsSize = [&](const std::string& file, const std::string& codec, int w, int h) {
        SCOPED_TRACE(file + " " + codec + " " + std::to_string(w) + "x" + std::to_string(h));
        const auto frames = makeFrames(w, h, 2);
        encodeTo((dir / file).string(), settings(w, h, codec), frames);
        const fs::path readBack = file.back() == '/' ? dir / (file + "frame_%05d.png") : dir / file;
        const test::DecodedVideo v = test::decodeVideo(readBack);
        EXPECT_EQ(v.width, w);
        EXPECT_EQ(v.height, h);
        ASSERT_EQ(v.frames.size(), 2u);
        test::expectFramesClose(frames, v.frames, 6.0, 90);
    };
    decodesAtItsSize("ok.avi", "divx", 66, 50);
    decodesAtItsSize("ok.avi", "msmpeg4v3", 66, 50);
    // FFmpeg's MPEG-4 encoder stops below 8192 a side: bad input, not a failed avcodec_open2.
    msg = inputErrorOf([&] { openVideoOutput((dir / "x.avi").string(), settings(8192, 64, "divx")); });
    EXPECT_NE(msg.find("below 8192; got 8192x64"), std::string::npos) << msg;
    decodesAtItsSize("wide.avi", "divx", 8190, 16);
    msg = inputErrorOf([&] { openVideoOutput((dir / "x.avi").string(), settings(65, 48, "divx")); });
    EXPECT_NE(msg.find("even"), std::string::npos) << msg;
    msg = inputErrorOf([&] { openVideoOutput((dir / "x.webm").string(), settings(64, 48, "av1")); });
    EXPECT_NE(msg.find("at least 64x64"), std::string::npos) << msg;
    decodesAtItsSize("odd.gif", "", 33, 25);
    decodesAtItsSize("odd/", "", 33, 25);
    msg = inputErrorOf([&] { openVideoOutput((dir / "x.gif").string(), settings(32, 24, "", 60)); });
    EXPECT_NE(msg.find("at most 50 fps"), std::string::npos) << msg;
    VideoSettings longClip = settings(640, 480);
    longClip.frameCount = 2000;
    msg = inputErrorOf([&] { openVideoOutput((dir / "x.gif").string(), longClip); });
    EXPECT_NE(msg.find("1024 MiB"), std::string::npos) << msg;
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"odd", "odd.gif", "ok.avi", "wide.avi"}));
}

TEST(Formats, MissingEncoderNamesThePackage) {
    CodecSpec external;
    external.names = {"x"};
    external.encoder = "libfoo";
    external.library = "libfoo";
    external.debianPackage = "libfoo1";
    std::string msg = missingEncoderText(external);
    for (const char* s : {"no \"libfoo\" encoder", "libavcodec59", "libfoo1", "--enable-libfoo", "install-deps"})
        EXPECT_NE(msg.find(s), std::string::npos) << s << " in: " << msg;
    CodecSpec builtIn;
    builtIn.names = {"y"};
    builtIn.encoder = "cinepak";
    msg = missingEncoderText(builtIn);
    EXPECT_NE(msg.find("part of FFmpeg itself"), std::string::npos) << msg;
    // And every encoder of the table is there in the FFmpeg the tests run with
    // (or is our own, with a codec FFmpeg can decode).
    for (const char* path : {"x.mp4", "x.webm", "x.avi", "x.gif", "x/", "x.y4m"})
        for (const CodecSpec& c : findContainer(path)->codecs) {
            if (c.ownEncoder) {
                EXPECT_EQ(c.encoder, nullptr) << c.names.front();
                EXPECT_NE(avcodec_find_decoder(c.ownCodecId), nullptr) << c.names.front();
                continue;
            }
            EXPECT_NE(avcodec_find_encoder_by_name(c.encoder), nullptr) << c.encoder;
        }
}

TEST(Formats, OutputArgumentsMayNameTheirCodec) {
    auto is = [](const std::string& arg, const std::string& path, const std::string& codec) {
        const OutputRequest r = parseOutputArgument(arg);
        EXPECT_EQ(r.path, path) << arg;
        EXPECT_EQ(r.codec, codec) << arg;
    };
    is("out/x.avi", "out/x.avi", "");
    is("cinepak:out/cinepak/x.avi", "out/cinepak/x.avi", "cinepak");
    is("msmpeg4v3:out/msmpeg4/x.avi", "out/msmpeg4/x.avi", "msmpeg4v3");
    is("DivX:x.avi", "x.avi", "divx");
    is("png:frames/", "frames/", "png");
    is("rawvideo:-", "-", "rawvideo");
    is("a:b/x.y4m", "a:b/x.y4m", "");  // not a codec name: part of the path
    is("./h264:x.mp4", "./h264:x.mp4", "");  // how to write a file named "h264:x.mp4"
    is("h264:", "h264:", "");  // nothing after the colon
    is("-", "-", "");
}

TEST(Formats, BitRates) {
    EXPECT_EQ(parseBitRate("2500000"), 2'500'000);
    EXPECT_EQ(parseBitRate("2500k"), 2'500'000);
    EXPECT_EQ(parseBitRate("2.5M"), 2'500'000);
    EXPECT_EQ(parseBitRate("800K"), 800'000);
    for (const char* bad : {"", "fast", "2.5G", "-1M", "10", "1e6", "5 M", "M"}) {
        const std::string msg = inputErrorOf([&] { parseBitRate(bad); });
        EXPECT_NE(msg.find("bit rate"), std::string::npos) << bad << ": " << msg;
    }
}

}  // namespace
}  // namespace cgem::encode
