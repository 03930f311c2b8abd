#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "encode/encode_pipeline.hpp"
#include "encode/fd_io.hpp"
#include "encode/ffmpeg_video_sink.hpp"
#include "encode/frame_sink.hpp"
#include "encode/video_formats.hpp"
#include "support/files.hpp"
#include "support/temp_dir.hpp"
#include "video_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fcntl.h>
#include <iterator>
#include <string>
#include <unistd.h>
#include <vector>

namespace cgem::encode {
namespace {

namespace fs = std::filesystem;
using cgem::test::TempDir;

constexpr int kW = 64;
constexpr int kH = 48;
constexpr int kFrames = 10;
constexpr int kFps = 24;

VideoSettings settings(int w = kW, int h = kH, int fps = kFps) {
    VideoSettings s;
    s.width = w;
    s.height = h;
    s.fps = fps;
    return s;
}

using test::encodeTo;
using test::expectFramesClose;
using test::inputErrorOf;
using test::makeFrames;

bool rationalIs(AVRational r, int num, int den) {
    return static_cast<std::int64_t>(r.num) * den == static_cast<std::int64_t>(num) * r.den && r.den != 0;
}

// ---------------------------------------------------------------- round trips

TEST(VideoOutput, Mp4RoundTrip) {
    TempDir dir;
    const auto frames = makeFrames(kW, kH, kFrames);
    encodeTo((dir / "out.mp4").string(), settings(), frames);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.mp4"});

    const test::DecodedVideo v = test::decodeVideo(dir / "out.mp4");
    EXPECT_NE(v.formatName.find("mp4"), std::string::npos) << v.formatName;
    EXPECT_EQ(v.codecId, AV_CODEC_ID_H264);
    EXPECT_EQ(v.profile, FF_PROFILE_H264_HIGH);
    EXPECT_EQ(v.width, kW);
    EXPECT_EQ(v.height, kH);
    EXPECT_EQ(v.pixFmt, AV_PIX_FMT_YUV420P);
    EXPECT_TRUE(rationalIs(v.avgFrameRate, kFps, 1)) << v.avgFrameRate.num << "/" << v.avgFrameRate.den;
    EXPECT_TRUE(rationalIs(v.rFrameRate, kFps, 1)) << v.rFrameRate.num << "/" << v.rFrameRate.den;
    EXPECT_EQ(v.nbFrames, kFrames);
    // SD: BT.601 matrix, tagged, with BT.709 primaries and transfer, limited range.
    EXPECT_EQ(v.colorspace, AVCOL_SPC_SMPTE170M);
    EXPECT_EQ(v.primaries, AVCOL_PRI_BT709);
    EXPECT_EQ(v.transfer, AVCOL_TRC_BT709);
    EXPECT_EQ(v.range, AVCOL_RANGE_MPEG);
    EXPECT_EQ(v.chromaLocation, AVCHROMA_LOC_LEFT);
    ASSERT_EQ(v.frames.size(), static_cast<std::size_t>(kFrames));
    expectFramesClose(frames, v.frames, 3.0, 40);
}

TEST(VideoOutput, Mp4IsFastStart) {
    TempDir dir;
    encodeTo((dir / "out.mp4").string(), settings(), makeFrames(kW, kH, 3));
    const auto bytes = cgem::test::readBytes(dir / "out.mp4");
    const std::string s(bytes.begin(), bytes.end());
    const auto moov = s.find("moov");
    const auto mdat = s.find("mdat");
    ASSERT_NE(moov, std::string::npos);
    ASSERT_NE(mdat, std::string::npos);
    EXPECT_LT(moov, mdat) << "the moov index should precede the media data";
}

TEST(VideoOutput, Mp4HdIsTaggedBt709AndDecodesToTheSameColours) {
    TempDir dir;
    const auto frames = makeFrames(1280, 720, 3);
    encodeTo((dir / "hd.mp4").string(), settings(1280, 720, 30), frames);
    const test::DecodedVideo v = test::decodeVideo(dir / "hd.mp4");
    EXPECT_EQ(v.colorspace, AVCOL_SPC_BT709);
    EXPECT_EQ(v.primaries, AVCOL_PRI_BT709);
    EXPECT_EQ(v.transfer, AVCOL_TRC_BT709);
    EXPECT_EQ(v.range, AVCOL_RANGE_MPEG);
    EXPECT_TRUE(rationalIs(v.avgFrameRate, 30, 1));
    // The decoder side converts with the tagged matrix; a matrix mismatch
    // would shift these colours by well over the tolerance.
    expectFramesClose(frames, v.frames, 2.0, 40);
}

TEST(VideoOutput, Y4mRoundTrip) {
    TempDir dir;
    const auto frames = makeFrames(kW, kH, kFrames);
    encodeTo((dir / "out.y4m").string(), settings(), frames);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.y4m"});

    const std::string head = cgem::test::readText(dir / "out.y4m").substr(0, 80);
    EXPECT_EQ(head.rfind("YUV4MPEG2 W64 H48 F24:1 ", 0), 0u) << head;
    EXPECT_NE(head.find("C420mpeg2"), std::string::npos) << head;
    EXPECT_NE(head.find("XCOLORRANGE=LIMITED"), std::string::npos) << head;

    const test::DecodedVideo v = test::decodeVideo(dir / "out.y4m");
    EXPECT_EQ(v.formatName, "yuv4mpegpipe");
    EXPECT_EQ(v.codecId, AV_CODEC_ID_RAWVIDEO);
    EXPECT_EQ(v.width, kW);
    EXPECT_EQ(v.height, kH);
    EXPECT_EQ(v.pixFmt, AV_PIX_FMT_YUV420P);
    EXPECT_TRUE(rationalIs(v.avgFrameRate, kFps, 1));
    EXPECT_TRUE(rationalIs(v.rFrameRate, kFps, 1));
    EXPECT_EQ(v.range, AVCOL_RANGE_MPEG);
    EXPECT_EQ(v.chromaLocation, AVCHROMA_LOC_LEFT);
    // Y4M carries no matrix: the decoder assumes BT.601, which is what SD gets.
    EXPECT_EQ(v.colorspace, AVCOL_SPC_UNSPECIFIED);
    ASSERT_EQ(v.frames.size(), static_cast<std::size_t>(kFrames));
    expectFramesClose(frames, v.frames, 0.6, 6);

    // (Mean 0.6 also catches a chroma siting mismatch, which gives ~0.66 here.)
    // Exactly header + N * ("FRAME\n" + Y + U + V): nothing but the frames.
    const auto size = fs::file_size(dir / "out.y4m");
    const auto header = cgem::test::readText(dir / "out.y4m").find('\n') + 1;
    EXPECT_EQ(size, header + kFrames * (6 + kW * kH * 3 / 2));
}

// Redirects fd 1 to a file for the lifetime of the object.
class StdoutToFile {
public:
    explicit StdoutToFile(const fs::path& file) {
        std::fflush(stdout);
        saved_ = ::dup(STDOUT_FILENO);
        const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (saved_ < 0 || fd < 0 || ::dup2(fd, STDOUT_FILENO) < 0) ok_ = false;
        if (fd >= 0) ::close(fd);
    }
    ~StdoutToFile() {
        std::fflush(stdout);
        if (saved_ >= 0) {
            ::dup2(saved_, STDOUT_FILENO);
            ::close(saved_);
        }
    }
    bool ok() const { return ok_; }

private:
    int saved_ = -1;
    bool ok_ = true;
};

TEST(VideoOutput, DashWritesY4mToStandardOutput) {
    TempDir dir;
    const auto frames = makeFrames(kW, kH, kFrames);
    bool stdoutStillOpen = false;
    {
        StdoutToFile redirect(dir / "captured.y4m");
        ASSERT_TRUE(redirect.ok());
        encodeTo("-", settings(), frames);
        // FFmpeg's pipe protocol must not close our standard output.
        stdoutStillOpen = ::fcntl(STDOUT_FILENO, F_GETFD) != -1;
    }
    EXPECT_TRUE(stdoutStillOpen);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"captured.y4m"});  // no file named "-"
    const test::DecodedVideo v = test::decodeVideo(dir / "captured.y4m");
    EXPECT_EQ(v.formatName, "yuv4mpegpipe");
    EXPECT_EQ(v.width, kW);
    EXPECT_EQ(v.height, kH);
    ASSERT_EQ(v.frames.size(), static_cast<std::size_t>(kFrames));
    expectFramesClose(frames, v.frames, 0.6, 6);
}

TEST(VideoOutput, FailedWriteToStandardOutputIsARuntimeErrorNamingTheCall) {
    std::string msg;
    {
        // Standard output opened read-only: every write fails with EBADF.
        std::fflush(stdout);
        const int saved = ::dup(STDOUT_FILENO);
        const int fd = ::open("/dev/null", O_RDONLY);
        ASSERT_GE(saved, 0);
        ASSERT_GE(fd, 0);
        ::dup2(fd, STDOUT_FILENO);
        ::close(fd);
        try {
            encodeTo("-", settings(), makeFrames(kW, kH, kFrames));
        } catch (const RuntimeError& e) {
            msg = e.what();
        } catch (...) {
            msg = "wrong exception type";
        }
        ::dup2(saved, STDOUT_FILENO);
        ::close(saved);
    }
    EXPECT_NE(msg.find("standard output"), std::string::npos) << msg;
    EXPECT_NE(msg.find("failed: Bad file descriptor"), std::string::npos) << msg;
}

// ---------------------------------------------------------------- determinism

// 128x96 rather than kW x kH: below about that size x264 reads uninitialised
// memory, and re-encodes in one process differ now and then (see
// formats_test.cpp, ByteIdenticalWhenReencoded).
TEST(VideoOutput, Mp4IsByteIdenticalWhenReencoded) {
    TempDir dir;
    const auto frames = makeFrames(128, 96, kFrames);
    encodeTo((dir / "a.mp4").string(), settings(128, 96), frames);
    encodeTo((dir / "b.mp4").string(), settings(128, 96), frames);
    EXPECT_EQ(cgem::test::readBytes(dir / "a.mp4"), cgem::test::readBytes(dir / "b.mp4"));
}

TEST(VideoOutput, Y4mIsByteIdenticalWhenReencoded) {
    TempDir dir;
    const auto frames = makeFrames(kW, kH, 4);
    encodeTo((dir / "a.y4m").string(), settings(), frames);
    encodeTo((dir / "b.y4m").string(), settings(), frames);
    EXPECT_EQ(cgem::test::readBytes(dir / "a.y4m"), cgem::test::readBytes(dir / "b.y4m"));
}

// ---------------------------------------------------------------- settings

TEST(VideoOutput, CrfAndBitRateChangeTheMp4) {
    TempDir dir;
    const auto frames = makeFrames(kW, kH, kFrames);
    VideoSettings fine = settings();
    fine.crf = 5;
    VideoSettings coarse = settings();
    coarse.crf = 45;
    encodeTo((dir / "fine.mp4").string(), fine, frames);
    encodeTo((dir / "coarse.mp4").string(), coarse, frames);
    EXPECT_GT(fs::file_size(dir / "fine.mp4"), fs::file_size(dir / "coarse.mp4"));

    VideoSettings abr = settings();
    abr.bitRate = 200'000;
    encodeTo((dir / "abr.mp4").string(), abr, frames);
    EXPECT_EQ(test::decodeVideo(dir / "abr.mp4").frames.size(), static_cast<std::size_t>(kFrames));
}

TEST(VideoOutput, CodecNamesPerContainer) {
    TempDir dir;
    const auto frames = makeFrames(kW, kH, 2);
    // Every spelling of a container's codec gives that codec, and the frames.
    const std::pair<const char*, std::vector<const char*>> cases[] = {
        {"c.mp4", {"", "h264", "libx264", "H264"}},
        {"c.y4m", {"", "rawvideo"}},
    };
    for (const auto& [file, names] : cases)
        for (const char* name : names) {
            SCOPED_TRACE(std::string(file) + " with codec '" + name + "'");
            VideoSettings s = settings();
            s.codec = name;
            encodeTo((dir / file).string(), s, frames);
            const test::DecodedVideo v = test::decodeVideo(dir / file);
            EXPECT_EQ(v.codecId, std::string(file) == "c.mp4" ? AV_CODEC_ID_H264 : AV_CODEC_ID_RAWVIDEO)
                << avcodec_get_name(v.codecId);
            ASSERT_EQ(v.frames.size(), frames.size());
            expectFramesClose(frames, v.frames, 3.0, 40);
        }

    VideoSettings vp9 = settings();
    vp9.codec = "vp9";
    std::string msg = inputErrorOf([&] { openVideoOutput((dir / "x.mp4").string(), vp9); });
    EXPECT_NE(msg.find("vp9"), std::string::npos) << msg;
    EXPECT_NE(msg.find("h264"), std::string::npos) << msg;

    VideoSettings h264 = settings();
    h264.codec = "h264";
    msg = inputErrorOf([&] { openVideoOutput((dir / "x.y4m").string(), h264); });
    EXPECT_NE(msg.find("rawvideo"), std::string::npos) << msg;
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"c.mp4", "c.y4m"}));
}

TEST(VideoOutput, UnknownExtensionListsTheChoices) {
    TempDir dir;
    for (const std::string name : {"out.mkv", "out.mov", "out", "out.mp4.part", "out.png"}) {
        const std::string msg = inputErrorOf([&] { openVideoOutput((dir / name).string(), settings()); });
        EXPECT_NE(msg.find(".mp4"), std::string::npos) << msg;
        EXPECT_NE(msg.find(".y4m"), std::string::npos) << msg;
        EXPECT_NE(msg.find("standard output"), std::string::npos) << msg;
        for (const char* also :
             {".webm (vp9, av1)", ".avi (cinepak, msmpeg4v3, divx)", ".gif (gif)", "DIR/ (png)", ".mp4 (h264, hevc)"})
            EXPECT_NE(msg.find(also), std::string::npos) << also << " in: " << msg;
    }
    EXPECT_TRUE(dir.entries().empty());
}

TEST(VideoOutput, IsVideoPath) {
    EXPECT_TRUE(isVideoPath("a.mp4"));
    EXPECT_TRUE(isVideoPath("dir/a.MP4"));
    EXPECT_TRUE(isVideoPath("a.y4m"));
    EXPECT_TRUE(isVideoPath("-"));
    EXPECT_TRUE(isVideoPath("a.avi"));
    EXPECT_TRUE(isVideoPath("a.webm"));
    EXPECT_TRUE(isVideoPath("a.GIF"));
    EXPECT_TRUE(isVideoPath("frames/"));
    EXPECT_FALSE(isVideoPath("a.png"));  // a still: a PNG sequence is a directory, "frames/"
    EXPECT_FALSE(isVideoPath("frames"));
    EXPECT_FALSE(isVideoPath("a.mkv"));
    EXPECT_FALSE(isVideoPath("mp4"));
    EXPECT_FALSE(isVideoPath(""));
}

TEST(VideoOutput, OddSizeIsRejected) {
    TempDir dir;
    for (const char* name : {"odd.mp4", "odd.y4m"}) {
        for (const auto& size : {std::pair{33, 24}, std::pair{32, 25}}) {
            const int w = size.first, h = size.second;  // not a structured binding: clang < 16 cannot capture those
            const std::string msg = inputErrorOf([&] { openVideoOutput((dir / name).string(), settings(w, h)); });
            EXPECT_NE(msg.find("even"), std::string::npos) << msg;
            EXPECT_NE(msg.find(std::to_string(w) + "x" + std::to_string(h)), std::string::npos) << msg;
        }
    }
    EXPECT_TRUE(dir.entries().empty());
}

TEST(VideoOutput, BadSettingsAreInputErrors) {
    TempDir dir;
    const std::string mp4 = (dir / "x.mp4").string();
    const std::string y4m = (dir / "x.y4m").string();
    EXPECT_FALSE(inputErrorOf([&] { openVideoOutput(mp4, settings(0, 48)); }).empty());
    EXPECT_FALSE(inputErrorOf([&] { openVideoOutput(mp4, settings(64, -2)); }).empty());
    EXPECT_FALSE(inputErrorOf([&] { openVideoOutput(mp4, settings(64, 48, 0)); }).empty());

    VideoSettings s = settings();
    s.crf = 52;
    EXPECT_NE(inputErrorOf([&] { openVideoOutput(mp4, s); }).find("0..51"), std::string::npos);
    s.crf = 20;
    EXPECT_NE(inputErrorOf([&] { openVideoOutput(y4m, s); }).find("crf"), std::string::npos);
    s.bitRate = 1'000'000;
    EXPECT_NE(inputErrorOf([&] { openVideoOutput(mp4, s); }).find("not both"), std::string::npos);
    s.crf.reset();
    EXPECT_NE(inputErrorOf([&] { openVideoOutput(y4m, s); }).find("bit rate"), std::string::npos);
    s.bitRate = 10;
    EXPECT_NE(inputErrorOf([&] { openVideoOutput(mp4, s); }).find("bit rate"), std::string::npos);
    EXPECT_TRUE(dir.entries().empty());
}

TEST(VideoOutput, MissingDirectoryIsAnInputError) {
    TempDir dir;
    const std::string msg =
        inputErrorOf([&] { openVideoOutput((dir / "no" / "such" / "out.mp4").string(), settings()); });
    EXPECT_NE(msg.find("does not exist"), std::string::npos) << msg;
}

TEST(VideoOutput, PathWithColonIsAFileNotAProtocol) {
    TempDir dir;
    fs::create_directory(dir / "a:b");
    const auto frames = makeFrames(kW, kH, 2);
    encodeTo((dir / "a:b" / "x.y4m").string(), settings(), frames);
    // The file is where the path says, holds the frames, and nothing else was made.
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"a:b"});
    ASSERT_EQ(fs::directory_iterator(dir / "a:b")->path().filename(), "x.y4m");
    const test::DecodedVideo v = test::decodeVideo(dir / "a:b" / "x.y4m");
    ASSERT_EQ(v.frames.size(), 2u);
    expectFramesClose(frames, v.frames, 0.6, 6);
    // A protocol name as the whole prefix ("file:", "pipe:") is a name too.
    fs::create_directory(dir / "pipe:1");
    encodeTo((dir / "pipe:1" / "y.y4m").string(), settings(), frames);
    EXPECT_EQ(test::decodeVideo(dir / "pipe:1" / "y.y4m").frames.size(), 2u);
}

// ---------------------------------------------------------------- lifetime

TEST(VideoOutput, AbandonedSinkLeavesNothingBehind) {
    TempDir dir;
    for (const char* name : {"new.mp4", "new.y4m"}) {
        auto sink = openVideoOutput((dir / name).string(), settings());
        for (const auto& f : makeFrames(kW, kH, 3)) sink->write(f);
        sink.reset();  // no finish()
    }
    EXPECT_TRUE(dir.entries().empty());
}

TEST(VideoOutput, AbandonedSinkLeavesAnExistingFileUntouched) {
    TempDir dir;
    cgem::test::writeText(dir / "keep.mp4", "the user's old video");
    {
        auto sink = openVideoOutput((dir / "keep.mp4").string(), settings());
        for (const auto& f : makeFrames(kW, kH, 3)) sink->write(f);
    }
    EXPECT_EQ(cgem::test::readText(dir / "keep.mp4"), "the user's old video");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"keep.mp4"});
}

TEST(VideoOutput, FinishReplacesAnExistingFileAndLeavesNoTempFiles) {
    TempDir dir;
    cgem::test::writeText(dir / "out.mp4", "old");
    auto sink = openVideoOutput((dir / "out.mp4").string(), settings());
    for (const auto& f : makeFrames(kW, kH, 3)) sink->write(f);
    // While encoding, only a hidden temp file exists besides the old one.
    EXPECT_EQ(cgem::test::readText(dir / "out.mp4"), "old");
    EXPECT_EQ(dir.entries().size(), 2u);
    sink->finish();
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.mp4"});
    EXPECT_EQ(test::decodeVideo(dir / "out.mp4").frames.size(), 3u);
    EXPECT_NO_THROW(sink->finish());  // a second finish() is a no-op
}

// The file is closed, and closing checked, before it is moved into place: a
// close that fails (a full disk on the last flush, a lost NFS server) leaves
// the user's old file where it was and no temporary.
TEST(VideoOutput, AFailingCloseLeavesTheFinalPathUntouched) {
    for (const char* name : {"keep.mp4", "keep.y4m", "keep.avi", "keep.webm", "keep.gif"}) {
        SCOPED_TRACE(name);
        TempDir dir;
        cgem::test::writeText(dir / name, "the user's old video");
        VideoSettings s = settings();
        s.closeOutput = [](AVFormatContext* format) {
            closeOutputIo(format);  // the bytes are written; the close reports an error
            return AVERROR(EIO);
        };
        auto sink = openVideoOutput((dir / name).string(), s);
        for (const auto& f : makeFrames(kW, kH, 3)) sink->write(f);
        try {
            sink->finish();
            ADD_FAILURE() << "finish() should fail when closing fails";
        } catch (const RuntimeError& e) {
            EXPECT_NE(std::string(e.what()).find("closing the output"), std::string::npos) << e.what();
        }
        sink.reset();
        EXPECT_EQ(cgem::test::readText(dir / name), "the user's old video");
        EXPECT_EQ(dir.entries(), std::vector<std::string>{name});
    }
}

TEST(VideoOutput, WrongFrameSizeAndWriteAfterFinish) {
    TempDir dir;
    auto sink = openVideoOutput((dir / "x.y4m").string(), settings());
    EXPECT_EQ(sink->framesWritten(), 0);
    const std::string msg = inputErrorOf([&] { sink->write(ImageRGBA8(kW + 2, kH)); });
    EXPECT_NE(msg.find("66x48"), std::string::npos) << msg;
    sink->write(test::makeFrame(kW, kH, 0));
    EXPECT_EQ(sink->framesWritten(), 1);
    sink->finish();
    EXPECT_THROW(sink->write(test::makeFrame(kW, kH, 1)), RuntimeError);
    EXPECT_EQ(sink->framesWritten(), 1);
}

TEST(VideoOutput, FinishWithoutFramesFailsAndLeavesNoFile) {
    TempDir dir;
    {
        auto sink = openVideoOutput((dir / "empty.mp4").string(), settings());
        EXPECT_THROW(sink->finish(), RuntimeError);
    }
    EXPECT_TRUE(dir.entries().empty());
}

// ---------------------------------------------------------------- helpers

TEST(FfmpegSupport, NegativeReturnsBecomeRuntimeErrorsNamingTheCall) {
    EXPECT_EQ(avCheck(3, "whatever", "ctx"), 3);
    try {
        avCheck(AVERROR(EINVAL), "avcodec_open2", "out.mp4");
        FAIL() << "no throw";
    } catch (const RuntimeError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("out.mp4"), std::string::npos) << msg;
        EXPECT_NE(msg.find("avcodec_open2"), std::string::npos) << msg;
        EXPECT_NE(msg.find("Invalid argument"), std::string::npos) << msg;
    }
    EXPECT_NE(avErrorText(AVERROR_EOF).find("End of file"), std::string::npos);
}

TEST(ColourTags, MatrixFollowsTheSizeRulePlayersUseForUntaggedVideo) {
    EXPECT_EQ(colourTagsFor(640, 480).matrix, AVCOL_SPC_SMPTE170M);
    EXPECT_EQ(colourTagsFor(720, 576).matrix, AVCOL_SPC_SMPTE170M);
    EXPECT_EQ(colourTagsFor(1280, 720).matrix, AVCOL_SPC_BT709);
    EXPECT_EQ(colourTagsFor(1920, 1080).matrix, AVCOL_SPC_BT709);
    EXPECT_EQ(colourTagsFor(1080, 1920).matrix, AVCOL_SPC_BT709);  // portrait HD
    EXPECT_EQ(colourTagsFor(64, 48).range, AVCOL_RANGE_MPEG);
}

}  // namespace
}  // namespace cgem::encode

namespace cgem::encode {
namespace {

// A stop asked for while finishing (a GIF's palette and encoding, or just
// before the rename) commits nothing: no final file, no temporary; and an
// output that is not asked to stop is written as usual.
TEST(VideoOutput, StopRequestedWhileFinishingCommitsNothing) {
    TempDir dir;
    const auto frames = makeFrames(kW, kH, kFrames);
    for (const char* name : {"clip.gif", "clip.mp4", "seq/"}) {
        int asked = 0;
        bool finishing = false;
        VideoSettings s = settings();
        // Only once finishing, and not at its first question: a stop mid-finish.
        s.stop = StopToken([&] { return finishing && ++asked >= 2 ? 1 : 0; });
        const std::string path = (dir.path() / name).string();
        {
            auto sink = openVideoOutput(path, s);
            for (const auto& f : frames) sink->write(f);
            finishing = true;
            EXPECT_THROW(sink->finish(), Cancelled) << name;
        }
        EXPECT_GE(asked, 2) << name;
        EXPECT_FALSE(fs::exists(dir.path() / std::string(name).substr(0, std::string(name).find('/')))) << name;
        for (const auto& e : fs::directory_iterator(dir.path()))
            EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << "left " << e.path();
        s.stop = StopToken([] { return 0; });
        encodeTo(path, s, frames);
        EXPECT_TRUE(fs::exists(dir.path() / std::string(name).substr(0, std::string(name).find('/')))) << name;
    }
}

// ---------------------------------------------------------------- planted links

// The hidden temporary beside `final` (the one entry besides what was there).
fs::path temporaryBeside(const TempDir& dir, const std::string& finalName) {
    const std::string stem = fs::path(finalName).stem().string();
    for (const auto& e : fs::directory_iterator(dir.path()))
        if (e.path().filename().string().rfind("." + stem + ".tmp-", 0) == 0) return e.path();
    ADD_FAILURE() << "no temporary for " << finalName;
    return {};
}

// How many of this process's descriptors are open on `path`.
int descriptorsOpenOn(const fs::path& path) {
    int n = 0;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator("/proc/self/fd", ec))
        if (fs::read_symlink(e.path(), ec) == path) ++n;
    return n;
}

// FFmpeg's file protocol opened temporaries by name with O_TRUNC, following
// links: a link put in place of the temporary redirected the whole video
// into any file the user could write. Every container now writes through
// the descriptor cgem made: a link swapped in for the temporary while it
// is written is never written through, the victim keeps its bytes, and the
// link is not moved into the final name.
TEST(VideoOutput, ALinkSwappedInForTheTemporaryReceivesNothing) {
    for (const char* name : {"out.mp4", "out.webm", "out.avi", "out.gif", "out.y4m"}) {
        SCOPED_TRACE(name);
        TempDir dir;
        cgem::test::writeText(dir / "victim", "precious");
        auto sink = openVideoOutput((dir / name).string(), settings());
        const fs::path temp = temporaryBeside(dir, name);
        // Open once, by cgem: FFmpeg opened nothing by the name (had it, a
        // link planted there between the two opens would have taken it).
        EXPECT_EQ(descriptorsOpenOn(temp), 1);
        ASSERT_EQ(::unlink(temp.c_str()), 0);
        fs::create_symlink(dir / "victim", temp);
        for (const auto& f : makeFrames(kW, kH, 3)) sink->write(f);
        try {
            sink->finish();
            ADD_FAILURE() << "a swapped-in link was moved into place";
        } catch (const RuntimeError& e) {
            EXPECT_NE(std::string(e.what()).find("was replaced by another file"), std::string::npos) << e.what();
        }
        EXPECT_EQ(cgem::test::readText(dir / "victim"), "precious");
        EXPECT_FALSE(fs::exists(fs::symlink_status(dir / name)));
    }
}

// A PNG sequence's frames are created in the temporary directory through its
// descriptor: a link swapped in for that directory receives no frame.
TEST(VideoOutput, ALinkSwappedInForASequencesDirectoryReceivesNoFrame) {
    TempDir dir;
    fs::create_directory(dir / "elsewhere");
    auto sink = openVideoOutput((dir / "seq/").string(), settings());
    fs::path temp;
    for (const auto& e : fs::directory_iterator(dir.path()))
        if (e.path().filename().string().rfind(".seq.tmp-", 0) == 0) temp = e.path();
    ASSERT_FALSE(temp.empty());
    const fs::path moved = dir / "moved-aside";
    fs::rename(temp, moved);
    fs::create_directory_symlink(dir / "elsewhere", temp);
    for (const auto& f : makeFrames(kW, kH, 3)) sink->write(f);
    sink->finish();
    EXPECT_TRUE(fs::is_empty(dir / "elsewhere"));
    EXPECT_EQ(std::distance(fs::directory_iterator(moved), fs::directory_iterator()), 3);
}

// While a render writes, its temporaries (a file, or a sequence's folder)
// are held, so a build's cleanup of what killed renders left never takes them.
TEST(VideoOutput, TemporariesInUseAreNeverTakenForAbandoned) {
    TempDir dir;
    for (const char* out : {"a.mp4", "seq/"}) {
        auto sink = openVideoOutput((dir / out).string(), settings());
        int temporaries = 0;
        for (const auto& e : fs::directory_iterator(dir.path()))
            if (cgem::isTemporaryName(e.path().filename().string())) {
                ++temporaries;
                EXPECT_FALSE(cgem::isAbandonedTemporary(e.path(), 0)) << e.path();
            }
        EXPECT_EQ(temporaries, 1) << out;
        sink.reset();  // abandoned: removes its temporary
    }
}

// Nothing a muxer asks for but its own file: an AVIOContext over a
// descriptor refuses to open any other name, for writing or reading.
TEST(VideoOutput, TheMuxerCanOpenNothingButItsOwnFile) {
    TempDir dir;
    AVFormatContext* raw = nullptr;
    const std::string url = "file:" + (dir / "a.mp4").string();
    ASSERT_GE(avformat_alloc_output_context2(&raw, nullptr, "mp4", url.c_str()), 0);
    OutputFormatContextPtr format(raw);
    const int fd = ::open((dir / "a.mp4").c_str(), O_RDWR | O_CREAT | O_EXCL, 0644);
    ASSERT_GE(fd, 0);
    attachFdOutput(format.get(), fd, "a.mp4");
    AVIOContext* pb = nullptr;
    const std::string other = "file:" + (dir / "b.mp4").string();
    EXPECT_EQ(format->io_open(format.get(), &pb, other.c_str(), AVIO_FLAG_WRITE, nullptr), AVERROR(EPERM));
    EXPECT_EQ(format->io_open(format.get(), &pb, other.c_str(), AVIO_FLAG_READ, nullptr), AVERROR(EPERM));
    EXPECT_EQ(format->io_open(format.get(), &pb, url.c_str(), AVIO_FLAG_WRITE, nullptr), AVERROR(EPERM));
    EXPECT_FALSE(fs::exists(dir / "b.mp4"));
    // Its own file, for reading, is what MP4's faststart pass needs.
    avio_write(format->pb, reinterpret_cast<const unsigned char*>("abc"), 3);
    avio_flush(format->pb);
    ASSERT_EQ(format->io_open(format.get(), &pb, url.c_str(), AVIO_FLAG_READ, nullptr), 0);
    unsigned char back[4] = {};
    EXPECT_EQ(avio_read(pb, back, 4), 3);
    EXPECT_EQ(std::string(reinterpret_cast<char*>(back), 3), "abc");
    EXPECT_EQ(format->io_close2(format.get(), pb), 0);
    EXPECT_EQ(closeOutputIo(format.get()), 0);
    ::close(fd);
}

// The video is synced to disk before it is moved into place, complete; a
// sync that fails leaves the user's old file.
TEST(VideoOutput, TheFileIsSyncedBeforeItIsMovedIntoPlace) {
    for (const char* name : {"keep.mp4", "keep.webm", "keep.gif"}) {
        SCOPED_TRACE(name);
        TempDir dir;
        cgem::test::writeText(dir / name, "the user's old video");
        VideoSettings s = settings();
        int syncs = 0;
        s.syncOutput = [&](int) {
            ++syncs;
            errno = EIO;
            return -1;
        };
        auto sink = openVideoOutput((dir / name).string(), s);
        for (const auto& f : makeFrames(kW, kH, 3)) sink->write(f);
        EXPECT_THROW(sink->finish(), RuntimeError);
        sink.reset();
        EXPECT_EQ(syncs, 1);
        EXPECT_EQ(cgem::test::readText(dir / name), "the user's old video");
        EXPECT_EQ(dir.entries(), std::vector<std::string>{name});
    }
}

// Several outputs of one render: every one completes before any is moved
// into place, so one that fails at its close leaves the others' old files.
TEST(VideoOutput, OneOutputFailingToCompleteLeavesEveryOtherOldFile) {
    TempDir dir;
    cgem::test::writeText(dir / "a.mp4", "old a");
    cgem::test::writeText(dir / "b.webm", "old b");
    VideoSettings failing = settings();
    failing.closeOutput = [](AVFormatContext* format) {
        closeOutputIo(format);
        return AVERROR(ENOSPC);
    };
    std::vector<std::unique_ptr<FrameSink>> sinks;
    sinks.push_back(openVideoOutput((dir / "a.mp4").string(), settings()));
    sinks.push_back(openVideoOutput((dir / "b.webm").string(), failing));
    EncodePipeline pipeline(std::move(sinks), kW, kH, 3);
    for (const auto& f : makeFrames(kW, kH, 3)) {
        pipeline.nextBuffer() = f;
        pipeline.submit();
    }
    EXPECT_THROW(pipeline.finish(), RuntimeError);
    EXPECT_EQ(cgem::test::readText(dir / "a.mp4"), "old a");
    EXPECT_EQ(cgem::test::readText(dir / "b.webm"), "old b");
}

// ---------------------------------------------------------------- encoder memory

// An output whose encoder would take more than kMaxEncoderBytes is refused
// before anything is opened, with the estimate: VP9 took 10.1 GB for two
// 9440x9440 frames. (Opening one just under the limit would take gigabytes
// here: the estimate is the codec's table row, and scenes/README says it.)
TEST(VideoOutput, AnEncoderTooLargeForItsFrameSizeIsRefusedUpFront) {
    TempDir dir;
    const std::string msg = inputErrorOf([&] { openVideoOutput((dir / "big.webm").string(), settings(9440, 9440)); });
    EXPECT_NE(msg.find("vp9 at 9440x9440 needs about 11.1 GB of encoder memory (124 bytes a pixel), over the 3.2 GB an "
                       "output may take"),
              std::string::npos)
        << msg;
    EXPECT_NE(inputErrorOf([&] {
                  VideoSettings av1 = settings(8192, 8192);
                  av1.codec = "av1";
                  openVideoOutput((dir / "big.webm").string(), av1);
              }).find("av1 at 8192x8192"),
              std::string::npos);
    EXPECT_TRUE(dir.entries().empty());

    const std::string text = cgem::test::readText(std::string(CGEM_SOURCE_DIR) + "/scenes/README.md");
    EXPECT_NE(
        text.find("| one output's encoder memory (bytes a pixel by codec: VP9 124, AV1 120, HEVC 28, H.264 24) | " +
                  std::to_string(kMaxEncoderBytes) + " bytes"),
        std::string::npos);
}

}  // namespace
}  // namespace cgem::encode
