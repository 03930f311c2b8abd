// cgem plan, render --frames and cgem concat in-process: the plan's ranges,
// what a part is, and every way a join can go wrong.
#include "cli/chunk_plan.hpp"
#include "encode/frame_sink.hpp"
#include "support/cli_run.hpp"
#include "support/files.hpp"
#include "support/temp_dir.hpp"
#include "video_test_support.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <utility>
#include <vector>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using cgem::app::FrameRange;

using Result = cgem::test::CliResult;
constexpr auto& run = cgem::test::runCli;
using cgem::test::readText;
using cgem::test::writeText;

TEST(ChunkPlan, CoversEveryFrameOnTheKeyframeGrid) {
    for (const long long frames : {1LL, 59LL, 60LL, 61LL, 240LL, 555LL, 5000LL})
        for (const int fps : {10, 24, 30, 60})
            for (const int chunks : {1, 2, 3, 7, 100}) {
                const auto plan = cgem::cli::planChunks(frames, fps, chunks);
                SCOPED_TRACE(std::to_string(frames) + " frames at " + std::to_string(fps) + " fps in " +
                             std::to_string(chunks));
                const long long grid = 2LL * fps, segments = (frames + grid - 1) / grid;
                ASSERT_EQ(static_cast<long long>(plan.size()), std::min<long long>(chunks, segments));
                long long next = 0, smallest = frames, largest = 0;
                for (const FrameRange& r : plan) {
                    EXPECT_EQ(r.first, next);  // in order, no gap, no overlap
                    EXPECT_EQ(r.first % grid, 0);  // each starts on a keyframe
                    EXPECT_LE(r.first, r.last);
                    next = r.last + 1;
                    if (r.last + 1 < frames) {  // all but the last: whole segments
                        smallest = std::min(smallest, (r.last + 1 - r.first) / grid);
                        largest = std::max(largest, (r.last + 1 - r.first) / grid);
                    }
                }
                EXPECT_EQ(next, frames);
                if (plan.size() > 2) {
                    EXPECT_LE(largest - smallest, 1);  // as even as whole segments allow
                }
            }
    EXPECT_TRUE(cgem::cli::planChunks(0, 30, 3).empty());
}

TEST(ChunkPlan, TheCommandPrintsRangesAndJson) {
    const cgem::test::TempDir dir("cgem-plan-");
    const std::string scene = (dir / "s.yaml").string();
    writeText(scene,
              "cgem: 1\nsettings: {size: [64, 48], fps: 10, duration: 7}\nobjects:\n  - arrow: {to: [1, 0, 0]}\n");
    Result r = run({"plan", scene, "--chunks", "3"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out, "0-19\n20-39\n40-69\n");  // 4 segments of 20 frames (the last 10): 1, 1, 2
    r = run({"plan", scene, "--chunks", "2", "--json", "--fps", "20"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("\"frames\": 140, \"fps\": 20, \"keyframe_interval\": 40"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("{\"index\": 1, \"first\": 80, \"last\": 139, \"frames\": \"80-139\"}"), std::string::npos)
        << r.out;
}

class Parts : public cgem::test::TempDirTest {
protected:
    void SetUp() override {
        write("s.yaml",
              "cgem: 1\nsettings: {size: [64, 48], fps: 10, duration: 6}\n"
              "values:\n  t: {track: [[0, 0], [6, 300deg]]}\n  v: {rotate: [1, 0, 0], axis: [0, 0, 1], angle: t}\n"
              "objects:\n  - arrow: {to: v, color: red}\n");
    }
    std::string part(const std::string& frames, const std::string& name) {
        const Result r = run({"render", path("s.yaml"), "--frames", frames, "-o", path(name)});
        EXPECT_EQ(r.code, 0) << r.err;
        return path(name);
    }
};

TEST_F(Parts, APartPlaysOnItsOwnWithItsTimestamps) {
    part("20-39", "p.mp4");
    const auto v = cgem::encode::test::decodeVideo(path("p.mp4"));
    EXPECT_EQ(v.frames.size(), 20u);
    // The part shows frames 20..39 of the whole.
    ASSERT_EQ(run({"render", path("s.yaml"), "-o", path("whole/")}).code, 0);
    const Result still = run({"still", path("s.yaml"), "--time", "2", "-o", path("t2.png")});
    ASSERT_EQ(still.code, 0) << still.err;
    const auto whole = cgem::encode::test::decodeVideo(path("whole/frame_%05d.png"));
    ASSERT_EQ(whole.frames.size(), 60u);
    const auto close = cgem::encode::test::compareRgb(whole.frames[20], v.frames[0]);
    EXPECT_LT(close.meanAbs, 3.0);
}

// The frames (counted from 0 of the whole render) of the file's video
// packets flagged as keyframes, in file order.
std::vector<std::int64_t> keyframesOf(const std::string& file) {
    AVFormatContext* fmt = nullptr;
    if (avformat_open_input(&fmt, file.c_str(), nullptr, nullptr) < 0) {
        ADD_FAILURE() << "cannot open " << file;
        return {};
    }
    std::vector<std::int64_t> keys;
    if (avformat_find_stream_info(fmt, nullptr) >= 0) {
        const int video = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
        AVPacket* packet = av_packet_alloc();
        if (video >= 0 && packet) {
            const AVStream* s = fmt->streams[video];
            while (av_read_frame(fmt, packet) >= 0) {
                if (packet->stream_index == video && (packet->flags & AV_PKT_FLAG_KEY))
                    keys.push_back(av_rescale_q(packet->pts, s->time_base, av_inv_q(s->avg_frame_rate)));
                av_packet_unref(packet);
            }
        }
        av_packet_free(&packet);
    }
    avformat_close_input(&fmt);
    return keys;
}

TEST_F(Parts, APartOffTheGridRestartsOnTheWholeRendersGrid) {
    // 10 fps: the grid is every 20 frames. A part from frame 5 opens with a
    // keyframe and restarts where the whole render does, at 20 and 40 (not
    // at 25 and 45), so from 20 on it has the whole render's keyframes
    // (H.264's scene cuts add some of its own, the same in both).
    for (const std::string ext : {".mp4", ".webm"}) {
        const std::vector<std::int64_t> whole = keyframesOf(part("0-59", "whole" + ext));
        for (const auto& [first, last] : {std::pair{5, 59}, std::pair{13, 47}}) {
            const std::string range = std::to_string(first) + "-" + std::to_string(last);
            SCOPED_TRACE(range + ext);
            const std::vector<std::int64_t> keys = keyframesOf(part(range, "part-" + range + ext));
            ASSERT_FALSE(keys.empty());
            EXPECT_EQ(keys.front(), first);
            for (const std::int64_t grid : {0, 20, 40})
                EXPECT_EQ(std::count(keys.begin(), keys.end(), grid), grid == 0 || grid > last ? 0 : 1) << grid;
            auto fromTheGrid = [&](const std::vector<std::int64_t>& all) {
                std::vector<std::int64_t> kept;
                std::copy_if(all.begin(), all.end(), std::back_inserter(kept),
                             [&](std::int64_t f) { return f >= 20 && f <= last; });
                return kept;
            };
            EXPECT_EQ(fromTheGrid(keys), fromTheGrid(whole));
        }
    }
}

// H.264 and HEVC delay decoding by two frames (B-frames), and each encoder,
// restarted on the grid, finds that delay from its own frames: a segment of
// one or two frames has less. A part starting one or two frames before the
// grid, or ending one or two after it, still renders, plays at the scene's
// rate with every frame, and joins.
TEST_F(Parts, SegmentsOfOneOrTwoFramesRenderAndJoin) {
    part("0-59", "whole/");
    const auto whole = cgem::encode::test::decodeVideo(path("whole/frame_%05d.png"));
    ASSERT_EQ(whole.frames.size(), 60u);
    for (const std::string codec : {"h264", "hevc"}) {
        for (const auto& [first, last] : {std::pair{18, 39}, std::pair{19, 39}, std::pair{0, 20}, std::pair{0, 21},
                                          std::pair{19, 20}, std::pair{18, 41}}) {
            const std::string range = std::to_string(first) + "-" + std::to_string(last);
            SCOPED_TRACE(codec + " " + range);
            const std::string file = path(codec + "-" + range + ".mp4");
            const Result r = run({"render", path("s.yaml"), "--frames", range, "-o", codec + ":" + file});
            EXPECT_EQ(r.code, 0) << r.err;
            if (r.code != 0) continue;
            const auto v = cgem::encode::test::decodeVideo(file);
            EXPECT_EQ(static_cast<int>(v.frames.size()), last - first + 1);
            EXPECT_EQ(v.avgFrameRate.num, 10);
            EXPECT_EQ(v.avgFrameRate.den, 1);
            const auto start = static_cast<std::size_t>(first);  // where the part's frames are in the whole
            for (std::size_t i = 0; i < v.frames.size() && start + i < 60; ++i)
                EXPECT_LT(cgem::encode::test::compareRgb(whole.frames[start + i], v.frames[i]).meanAbs, 3.0) << i;
        }
        const Result alone = run({"concat", path(codec + "-0-20.mp4"), "-o", path(codec + "-alone.mp4")});
        EXPECT_EQ(alone.code, 0) << alone.err;
        EXPECT_EQ(cgem::encode::test::decodeVideo(path(codec + "-alone.mp4")).frames.size(), 21u);
        const std::string a = path(codec + "-a.mp4"), c = path(codec + "-c.mp4");
        ASSERT_EQ(run({"render", path("s.yaml"), "--frames", "0-17", "-o", codec + ":" + a}).code, 0);
        ASSERT_EQ(run({"render", path("s.yaml"), "--frames", "42-59", "-o", codec + ":" + c}).code, 0);
        const Result joined = run({"concat", a, path(codec + "-18-41.mp4"), c, "-o", path(codec + "-joined.mp4")});
        ASSERT_EQ(joined.code, 0) << joined.err;
        const auto v = cgem::encode::test::decodeVideo(path(codec + "-joined.mp4"));
        ASSERT_EQ(v.frames.size(), 60u);
        for (std::size_t i = 0; i < v.frames.size(); ++i)
            EXPECT_LT(cgem::encode::test::compareRgb(whole.frames[i], v.frames[i]).meanAbs, 3.0) << codec << " " << i;
    }
}

TEST_F(Parts, BadRangesAreRefused) {
    for (const char* bad : {"0-60", "10-5", "-1-3", "a-b", "5", "3-", "1-2-3"}) {
        const Result r = run({"render", path("s.yaml"), "--frames", bad, "-o", path("x.mp4")});
        EXPECT_EQ(r.code, 2) << bad;
        EXPECT_NE(r.err.find("--frames: expected A-B"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("0 <= A <= B <= 59"), std::string::npos) << r.err;
    }
    const Result gif = run({"render", path("s.yaml"), "--frames", "20-39", "-o", path("x.gif")});
    EXPECT_EQ(gif.code, 2);
    EXPECT_NE(gif.err.find("cannot be rendered in parts"), std::string::npos) << gif.err;
    EXPECT_FALSE(fs::exists(path("x.mp4")));
}

TEST_F(Parts, JoinsWhatFollowsOnAndRefusesTheRest) {
    const std::string a = part("0-19", "a.mp4"), b = part("20-39", "b.mp4"), c = part("40-59", "c.mp4");
    Result r = run({"concat", a, b, c, "-o", path("abc.mp4")});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(cgem::encode::test::decodeVideo(path("abc.mp4")).frames.size(), 60u);

    auto refused = [&](std::vector<std::string> args, const std::string& why) {
        args.insert(args.begin(), "concat");
        args.insert(args.end(), {"-o", path("bad.mp4")});
        const Result x = run(args);
        EXPECT_EQ(x.code, 2) << why;
        EXPECT_NE(x.err.find(why), std::string::npos) << x.err;
        EXPECT_FALSE(fs::exists(path("bad.mp4")));  // nothing half-written
    };
    refused({a, c}, "starts at frame 40 but the part before it ended at frame 19: a part is missing");
    refused({a, b, b}, "the parts overlap");
    // One frame off either way is refused as well, naming the part.
    const std::string late = part("21-39", "late.mp4"), to15 = part("0-15", "to15.mp4"),
                      from15 = part("15-39", "from15.mp4");
    refused({a, late},
            "concat: " + late + " starts at frame 21 but the part before it ended at frame 19: a part is missing");
    refused({to15, from15},
            "concat: " + from15 + " starts at frame 15 but the part before it ended at frame 15: the parts overlap");
    part("0-19", "a.webm");
    refused({a, path("a.webm")}, "is not a .mp4 file");
    ASSERT_EQ(run({"render", path("s.yaml"), "--frames", "20-39", "--size", "96x64", "-o", path("big.mp4")}).code, 0);
    refused({a, path("big.mp4")}, "has another frame size or stream parameters");
    refused({path("missing.mp4")}, "cannot open");
    const Result gif = run({"concat", a, "-o", path("x.gif")});
    EXPECT_NE(gif.err.find("cannot be joined"), std::string::npos) << gif.err;
}

// AVI numbers every part's frames from 0, so its timestamps cannot say
// where a part belongs: the part tag does (part_tag.hpp). A gap, an overlap
// and a part out of order are refused as for MP4, a part of another scene
// in any container, and an AVI that does not say which frames it holds.
// Joined in order, the parts are the single render, byte for byte.
TEST_F(Parts, PartsSayWhichFramesOfWhatTheyHold) {
    auto refused = [&](std::vector<std::string> args, const std::string& out, const std::string& why) {
        args.insert(args.begin(), "concat");
        args.insert(args.end(), {"-o", out});
        const Result x = run(args);
        EXPECT_EQ(x.code, 2) << why;
        EXPECT_NE(x.err.find(why), std::string::npos) << x.err;
        EXPECT_FALSE(fs::exists(out));
    };
    const std::string a = part("0-19", "a.avi"), b = part("20-39", "b.avi"), c = part("40-59", "c.avi");
    const std::string whole = part("0-59", "whole.avi");
    ASSERT_EQ(run({"concat", a, b, c, "-o", path("abc.avi")}).code, 0);
    EXPECT_EQ(readText(path("abc.avi")), readText(whole));
    refused({a, c}, path("bad.avi"),
            "concat: " + c + " starts at frame 40 but the part before it ended at frame 19: a part is missing");
    refused({a, b, b}, path("bad.avi"),
            "concat: " + b + " starts at frame 20 but the part before it ended at frame 39: the parts overlap");
    refused({b, a}, path("bad.avi"),
            "concat: " + a + " starts at frame 0 but the part before it ended at frame 39: the parts overlap");

    // An AVI that does not say (another program's, or an older cgem's).
    {
        cgem::encode::VideoSettings untagged;
        untagged.width = 64;
        untagged.height = 48;
        untagged.fps = 10;
        auto sink = cgem::encode::openVideoOutput(path("untagged.avi"), untagged);
        for (const auto& f : cgem::encode::test::makeFrames(64, 48, 20)) sink->write(f);
        sink->finish();
    }
    refused({path("untagged.avi"), b}, path("bad.avi"), path("untagged.avi") + " does not say which frames it holds");

    // The same frames of another scene (one colour changed), and of this
    // scene with another option that changes its pictures.
    write("t.yaml",
          "cgem: 1\nsettings: {size: [64, 48], fps: 10, duration: 6}\n"
          "values:\n  t: {track: [[0, 0], [6, 300deg]]}\n  v: {rotate: [1, 0, 0], axis: [0, 0, 1], angle: t}\n"
          "objects:\n  - arrow: {to: v, color: blue}\n");
    for (const char* ext : {".avi", ".mp4", ".webm"}) {
        SCOPED_TRACE(ext);
        const std::string first = part("0-19", std::string("first") + ext);
        const std::string other = path(std::string("other") + ext);
        ASSERT_EQ(run({"render", path("t.yaml"), "--frames", "20-39", "-o", other}).code, 0);
        refused({first, other}, path(std::string("bad") + ext), "concat: " + other + " is a part of another scene");
        const std::string fxaa = path(std::string("noaa") + ext);
        ASSERT_EQ(run({"render", path("s.yaml"), "--frames", "20-39", "--aa", "none", "-o", fxaa}).code, 0);
        refused({first, fxaa}, path(std::string("bad") + ext), "rendered with other options");
    }
}

// With a caption track too, the join is the single render byte for byte
// (MP4's demuxer hands the caption track's sample entry on with the 'btrt'
// box the muxer writes again: two of them, 20 bytes more, until concat
// dropped the copied one).
TEST_F(Parts, PartsWithCaptionsJoinIntoTheSingleRenderByteForByte) {
    write("c.yaml",
          "cgem: 1\nsettings: {size: [64, 48], fps: 10, duration: 6}\n"
          "values:\n  t: {track: [[0, 0], [6, 300deg]]}\n  v: {rotate: [1, 0, 0], axis: [0, 0, 1], angle: t}\n"
          "captions:\n  - {at: [0, 2.5], text: \"v turns\"}\n  - {at: [2.5, 6], text: \"and on\"}\n"
          "objects:\n  - arrow: {to: v, color: red}\n");
    for (const char* ext : {".mp4", ".webm", ".avi"}) {
        SCOPED_TRACE(ext);
        std::vector<std::string> args = {"concat", "--whole"};
        for (const char* range : {"0-19", "20-39", "40-59"}) {
            const std::string p = path(std::string("c") + range + ext);
            ASSERT_EQ(run({"render", path("c.yaml"), "--frames", range, "-o", p}).code, 0);
            args.push_back(p);
        }
        const std::string whole = path(std::string("whole") + ext), joined = path(std::string("joined") + ext);
        ASSERT_EQ(run({"render", path("c.yaml"), "-o", whole}).code, 0);
        args.insert(args.end(), {"-o", joined});
        ASSERT_EQ(run(args).code, 0);
        EXPECT_EQ(readText(joined), readText(whole));
    }
}

// --whole: a scheduler's join must be the whole clip; without it a join of
// the parts that exist would be a shorter video when the last is missing.
TEST_F(Parts, WholeRefusesAJoinThatIsNotTheWholeClip) {
    const std::string a = part("0-19", "a.mp4"), b = part("20-39", "b.mp4"), c = part("40-59", "c.mp4");
    const std::string to58 = part("40-58", "to58.mp4"), from1 = part("1-19", "from1.mp4");
    // A part missing at the end or the start, and one frame short at either
    // end (the boundaries): refused with --whole, joined as they are without.
    for (const auto& [parts, why] : std::vector<std::pair<std::vector<std::string>, std::string>>{
             {{a, b}, "concat --whole: frames 40-59 of 0-59 are missing (a part after " + b + ")"},
             {{b, c}, "concat --whole: frames 0-19 of 0-59 are missing (a part before " + b + ")"},
             {{a, b, to58}, "frames 59-59 of 0-59 are missing"},
             {{from1, b, c}, "frames 0-0 of 0-59 are missing"}}) {
        std::vector<std::string> args = {"concat", "--whole"};
        args.insert(args.end(), parts.begin(), parts.end());
        args.insert(args.end(), {"-o", path("j.mp4")});
        const Result r = run(args);
        EXPECT_EQ(r.code, 2) << why;
        EXPECT_NE(r.err.find(why), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(path("j.mp4")));
        args.erase(args.begin() + 1);  // without --whole: a join of what is there
        EXPECT_EQ(run(args).code, 0);
        fs::remove(path("j.mp4"));
    }
    EXPECT_EQ(run({"concat", "--whole", a, b, c, "-o", path("j.mp4")}).code, 0);
}

// Parts are input from anywhere: each is read as the container its name
// says, through cgem's descriptor, opening nothing else; its captions only
// when they are a WebVTT file of sane size; the output is never a part.
TEST_F(Parts, APartIsReadAsItsExtensionSaysAndOpensNothingElse) {
    const std::string a = part("0-19", "a.mp4"), b = part("20-39", "b.mp4");
    auto refused = [&](std::vector<std::string> args, const std::string& out, const std::string& why) {
        args.insert(args.begin(), "concat");
        args.insert(args.end(), {"-o", out});
        const Result x = run(args);
        EXPECT_EQ(x.code, 2) << why << ": " << x.err;
        EXPECT_NE(x.err.find(why), std::string::npos) << x.err;
    };
    // An HLS playlist named .mp4 that lists a local file: FFmpeg's probe
    // would read it as HLS and join the file it names.
    write("secret.txt", "not for the output\n");
    write("playlist.mp4", "#EXTM3U\n#EXT-X-TARGETDURATION:2\n#EXTINF:2,\nfile:" + path("b.mp4") + "\n#EXT-X-ENDLIST\n");
    refused({a, path("playlist.mp4")}, path("joined.mp4"), "cannot read " + path("playlist.mp4") + " as mp4");
    EXPECT_FALSE(fs::exists(path("joined.mp4")));
    // A FIFO part: refused at once, never waited on.
    ASSERT_EQ(::mkfifo(path("fifo.mp4").c_str(), 0644), 0);
    refused({a, path("fifo.mp4")}, path("joined.mp4"), "not a regular file");
    // The output is one of the parts (by another name too).
    const std::string before = readText(b);
    refused({a, b}, b, "is also a part");
    refused({a, b}, dir_.string() + "/./b.mp4", "is also a part");
    EXPECT_EQ(readText(b), before);
    // Captions beside the first part that are not a WebVTT file, or a link to
    // /dev/zero: refused before anything is written.
    fs::remove(path("a.vtt"));
    fs::create_symlink("/dev/zero", path("a.vtt"));
    refused({a, b}, path("ab.mp4"), "a.vtt is not a regular file");
    fs::remove(path("a.vtt"));
    write("a.vtt", std::string("WEBVTT\n\n") + '\0');
    refused({a, b}, path("ab.mp4"), "a.vtt is not a WebVTT file");
    write("a.vtt", "1\n00:00.000 --> 00:01.000\nno header\n");
    refused({a, b}, path("ab.mp4"), "a.vtt is not a WebVTT file");
    EXPECT_FALSE(fs::exists(path("ab.mp4")));
    fs::remove(path("a.vtt"));
    const Result ok = run({"concat", a, b, "-o", path("ab.mp4")});
    EXPECT_EQ(ok.code, 0) << ok.err;
    EXPECT_EQ(cgem::encode::test::decodeVideo(path("ab.mp4")).frames.size(), 40u);
}

}  // namespace
