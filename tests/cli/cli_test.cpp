// Drives the CLI in-process through cli::run (same code path as the binary),
// asserting exit codes, messages and outputs.
#include "cli/cli.hpp"
#include "cli/warnings.hpp"
#include "core/limits.hpp"
#include "encode/frame_sink.hpp"
#include "imageio/image_files.hpp"
#include "support/cli_run.hpp"
#include "support/files.hpp"
#include "support/process_run.hpp"
#include "support/temp_dir.hpp"
#include "video_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <tuple>
#include <unistd.h>
#include <utility>

namespace fs = std::filesystem;

namespace {

using Result = cgem::test::CliResult;
constexpr auto& run = cgem::test::runCli;
using cgem::test::readText;
using cgem::test::runShell;
using cgem::test::shellStatus;
using cgem::test::TempDir;
using cgem::test::writeText;

// A fresh directory per test (TempDirTest), removed afterwards.
class CliTest : public cgem::test::TempDirTest {
protected:
    // Frame k of a render into path("frames")/ at 10 fps equals `still --time k/10`.
    void expectFrameIsTheStill(const std::string& scene, int k) {
        const std::string still = path("still.png");
        char t[16];
        std::snprintf(t, sizeof t, "%g", k / 10.0);
        ASSERT_EQ(run({"still", scene, "--time", t, "-o", still}).code, 0);
        char frame[32];
        std::snprintf(frame, sizeof frame, "/frame_%05d.png", k);
        EXPECT_TRUE(cgem::imageio::readImage(still) == cgem::imageio::readImage(path("frames") + frame)) << "k=" << k;
    }
};

const char* kTinyScene = R"(cgem: 1
settings: {size: [64, 48], fps: 10, duration: 0.5}
values:
  a: {normalize: [1, 2, 2]}
  theta: {track: [[0, 0], [0.5, 90deg]]}
  Rv: {rotate: [1, 0, 0], axis: a, angle: theta}
camera: {orbit: {azimuth: 20deg, elevation: 20deg, distance: 5}}
objects:
  - arrow: {to: {scale: a, by: 1.5}, color: red, radius: 0.06}
  - arrow: {to: Rv, color: blue, radius: 0.06}
)";

std::vector<double> numbersIn(const std::string& s) {
    std::vector<double> v;
    std::regex num(R"(-?[0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?)");
    for (auto it = std::sregex_iterator(s.begin(), s.end(), num); it != std::sregex_iterator(); ++it)
        v.push_back(std::stod(it->str()));
    return v;
}

}  // namespace

TEST_F(CliTest, HelpListsCommands) {
    Result r = run({"--help"});
    EXPECT_EQ(r.code, 0);
    for (const char* cmd : {"render", "still", "matrix", "check"}) EXPECT_NE(r.out.find(cmd), std::string::npos) << cmd;
}

TEST_F(CliTest, SubcommandHelpShowsItsFlags) {
    Result r = run({"render", "--help"});
    EXPECT_EQ(r.code, 0);
    for (const char* flag : {"--size", "--fps", "--output", "--quality"})
        EXPECT_NE(r.out.find(flag), std::string::npos) << flag << "\n" << r.out;
}

// The --codec help and the unknown-codec error list the encoder's table, not a
// copy of it: every container with every codec name.
TEST_F(CliTest, CodecHelpAndErrorListTheFormatTable) {
    const std::string choices = cgem::encode::codecChoicesText();
    for (const char* name : {".mp4 h264|hevc", ".webm vp9|av1", ".avi cinepak|msmpeg4v3|divx", "DIR/ png", "rawvideo"})
        ASSERT_NE(choices.find(name), std::string::npos) << name << " in: " << choices;
    Result help = run({"render", "--help"});
    EXPECT_EQ(help.code, 0);
    // CLI11 wraps long help texts; compare with the whitespace squeezed.
    const auto squeeze = [](const std::string& s) { return std::regex_replace(s, std::regex(R"(\s+)"), " "); };
    EXPECT_NE(squeeze(help.out).find(choices), std::string::npos) << help.out;
    Result bad = run({"render", write("tiny.yaml", kTinyScene), "-o", path("x.mp4"), "--codec", "theora"});
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("--codec"), std::string::npos) << bad.err;
    EXPECT_NE(bad.err.find("unknown codec 'theora'"), std::string::npos) << bad.err;
    EXPECT_NE(bad.err.find(choices), std::string::npos) << bad.err;
    EXPECT_FALSE(fs::exists(path("x.mp4")));
    // Names are case-insensitive, as in -o CODEC:PATH.
    EXPECT_EQ(run({"render", write("tiny2.yaml", kTinyScene), "-o", path("y.y4m"), "--codec", "RawVideo"}).code, 0);
}

TEST_F(CliTest, AntiAliasingModesDifferOnlyAtEdgesAndSamplesGoWithMsaaAlone) {
    const std::string scene = write("tiny.yaml", kTinyScene);
    for (const char* aa : {"fxaa", "msaa", "none"})
        ASSERT_EQ(run({"still", scene, "--aa", aa, "-o", path(std::string(aa) + ".png")}).code, 0) << aa;
    ASSERT_EQ(run({"still", scene, "-o", path("default.png")}).code, 0);
    const auto fxaa = cgem::imageio::readImage(path("fxaa.png")), msaa = cgem::imageio::readImage(path("msaa.png"));
    const auto none = cgem::imageio::readImage(path("none.png"));
    EXPECT_TRUE(cgem::imageio::readImage(path("default.png")) == fxaa) << "FXAA is the default";
    // Each smooths the edges its own way; both keep the background and the
    // insides of the arrows as one sample draws them.
    int fxaaChanged = 0, msaaChanged = 0;
    for (int y = 0; y < none.height(); ++y)
        for (int x = 0; x < none.width(); ++x) {
            fxaaChanged += fxaa.at(x, y) != none.at(x, y);
            msaaChanged += msaa.at(x, y) != none.at(x, y);
        }
    EXPECT_GT(fxaaChanged, 10);
    EXPECT_GT(msaaChanged, 10);
    EXPECT_LT(fxaaChanged, none.width() * none.height() / 6);
    EXPECT_TRUE(fxaa.at(0, 0) == none.at(0, 0));

    const Result both = run({"still", scene, "--aa", "fxaa", "--samples", "4", "-o", path("x.png")});
    EXPECT_EQ(both.code, 2);
    EXPECT_NE(both.err.find("--samples sets the samples of --aa msaa"), std::string::npos) << both.err;
    EXPECT_EQ(run({"still", scene, "--aa", "smaa", "-o", path("x.png")}).code, 2);
    // --samples alone means MSAA, as it always did.
    ASSERT_EQ(run({"still", scene, "--samples", "4", "-o", path("s4.png")}).code, 0);
    EXPECT_TRUE(cgem::imageio::readImage(path("s4.png")) == msaa);
}

TEST_F(CliTest, UnknownFlagIsUsageError) {
    Result r = run({"render", "x.yaml", "-o", "x.mp4", "--frobnicate"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("frobnicate"), std::string::npos) << r.err;
}

TEST_F(CliTest, NoCommandIsUsageError) { EXPECT_EQ(run({}).code, 2); }

TEST_F(CliTest, MatrixJsonMatchesClosedFormAndWarnsAboutLength) {
    Result r = run({"matrix", "--axis", "1,2,2", "--angle", "90deg", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("length 3"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
    for (const char* key : {"\"axis\"", "\"axis_length\"", "\"angle_rad\"", "\"matrix\""})
        EXPECT_NE(r.out.find(key), std::string::npos) << key;
    const std::vector<double> n = numbersIn(r.out);
    ASSERT_EQ(n.size(), 3u + 1 + 1 + 9) << r.out;
    const double ax = 1 / 3.0, ay = 2 / 3.0, az = 2 / 3.0, th = std::acos(-1.0) / 2, c = std::cos(th), s = std::sin(th);
    EXPECT_NEAR(n[0], ax, 1e-15);
    EXPECT_NEAR(n[1], ay, 1e-15);
    EXPECT_NEAR(n[2], az, 1e-15);
    EXPECT_DOUBLE_EQ(n[3], 3.0);
    EXPECT_NEAR(n[4], th, 1e-15);
    // The storyboard's closed form, row by row.
    const double expected[9] = {
        c + (1 - c) * ax * ax,      (1 - c) * ax * ay - s * az, (1 - c) * ax * az + s * ay,
        (1 - c) * ax * ay + s * az, c + (1 - c) * ay * ay,      (1 - c) * ay * az - s * ax,
        (1 - c) * ax * az - s * ay, (1 - c) * ay * az + s * ax, c + (1 - c) * az * az,
    };
    for (std::size_t i = 0; i < 9; ++i) EXPECT_NEAR(n[5 + i], expected[i], 1e-15) << "entry " << i;
}

TEST_F(CliTest, MatrixTextPrintsThreeRows) {
    Result r = run({"matrix", "--axis", "0,0,1", "--angle", "pi/2"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << "a unit axis must not warn: " << r.err;
    std::istringstream in(r.out);
    std::string line;
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) rows.push_back(numbersIn(line));
    ASSERT_EQ(rows.size(), 3u);
    // Rotation by 90 degrees about z: x -> y.
    EXPECT_NEAR(rows[0][0], 0, 1e-9);
    EXPECT_NEAR(rows[0][1], -1, 1e-9);
    EXPECT_NEAR(rows[1][0], 1, 1e-9);
    EXPECT_NEAR(rows[2][2], 1, 1e-9);
}

// Options that once slipped through: an empty --frames rendered every
// frame, --out '' made folders in the current one before a raw filesystem
// error, and --cell-width 2e9 overflowed into "frame size -294967296x1".
TEST_F(CliTest, EmptyAndOutOfRangeOptionsAreUsageErrors) {
    const std::string scene = write("tiny.yaml", kTinyScene);
    struct Case {
        std::vector<std::string> args;
        std::string expected;
    };
    const std::vector<Case> cases = {
        {{"render", scene, "--frames", "", "-o", path("a.y4m")}, "--frames: expected A-B, e.g. 0-59, got ''"},
        {{"build", scene, "--out", ""}, "--out: expected a folder, e.g. out, got ''"},
        {{"sheet", scene, "-o", path("s.png"), "--cell-width", "2000000000"},
         "--cell-width: Value 2000000000 not in range 16 to 4096"},
        {{"sheet", scene, "-o", path("s.png"), "--columns", "0"}, "--columns: Value 0 not in range 1 to 256"},
    };
    for (const Case& c : cases) {
        const Result r = run(c.args);
        EXPECT_EQ(r.code, 2) << c.expected;
        EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    }
    EXPECT_FALSE(fs::exists(path("a.y4m")));
    EXPECT_FALSE(fs::exists(path("s.png")));
    EXPECT_FALSE(fs::exists("figures")) << "build made folders in the current directory";
}

TEST_F(CliTest, MatrixRejectsBadInput) {
    Result zero = run({"matrix", "--axis", "0,0,0", "--angle", "1rad"});
    EXPECT_EQ(zero.code, 2);
    EXPECT_NE(zero.err.find("zero"), std::string::npos) << zero.err;
    Result noUnit = run({"matrix", "--axis", "1,0,0", "--angle", "90"});
    EXPECT_EQ(noUnit.code, 2);
    EXPECT_NE(noUnit.err.find("90deg"), std::string::npos) << noUnit.err;
    Result twoParts = run({"matrix", "--axis", "1,0", "--angle", "1rad"});
    EXPECT_EQ(twoParts.code, 2);
    EXPECT_NE(twoParts.err.find("three numbers"), std::string::npos) << twoParts.err;
}

TEST_F(CliTest, UnknownTopLevelKeyNamesKeyAndLine) {
    const std::string scene = write("bad.yaml", std::string(kTinyScene) + "extras: 1\n");
    Result r = run({"render", scene, "-o", path("out.mp4")});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("'extras'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(scene + ":11:1:"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("out.mp4")));
}

TEST_F(CliTest, YamlSyntaxErrorGivesFileLineColumn) {
    const std::string scene = write("syntax.yaml", "settings:\n  size: [64, 48\n  fps: 10\n");
    Result r = run({"render", scene, "-o", path("out.mp4")});
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(std::regex_search(r.err, std::regex(std::regex_replace(scene, std::regex(R"([.])"), R"(\.)") +
                                                    R"(:[0-9]+:[0-9]+: error: YAML syntax)")))
        << r.err;
}

TEST_F(CliTest, MissingSceneFileIsInputError) {
    Result r = run({"render", path("nope.yaml"), "-o", path("out.mp4")});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("nope.yaml"), std::string::npos);
}

TEST_F(CliTest, CheckValidatesWithoutRendering) {
    Result r = run({"check", write("ok.yaml", kTinyScene)});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("ok (64x48, 10 fps, 5 frames"), std::string::npos) << r.out;
}

TEST_F(CliTest, RenderWritesVideoAndLeavesNoTemporaries) {
    const std::string scene = write("tiny.yaml", kTinyScene);
    Result r = run({"render", scene, "-o", path("tiny.mp4"), "-o", path("tiny.y4m")});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(tmp_.entries(), (std::vector<std::string>{"tiny.mp4", "tiny.y4m", "tiny.yaml"}));
    EXPECT_NE(r.err.find("5 frames"), std::string::npos) << r.err;
    // Both files decode to the scene's 5 frames of 64x48, and agree with each
    // other and with the stills of the same times.
    const cgem::encode::test::DecodedVideo mp4 = cgem::encode::test::decodeVideo(path("tiny.mp4"));
    const cgem::encode::test::DecodedVideo y4m = cgem::encode::test::decodeVideo(path("tiny.y4m"));
    EXPECT_EQ(mp4.codecId, AV_CODEC_ID_H264);
    EXPECT_EQ(y4m.codecId, AV_CODEC_ID_RAWVIDEO);
    for (const auto* v : {&mp4, &y4m}) {
        EXPECT_EQ(v->width, 64);
        EXPECT_EQ(v->height, 48);
        ASSERT_EQ(v->frames.size(), 5u);
    }
    cgem::encode::test::expectFramesClose(y4m.frames, mp4.frames, 3.0, 60);
    for (int k : {0, 4}) {
        const std::string still = path("s.png");
        ASSERT_EQ(run({"still", scene, "--time", k == 0 ? "0" : "0.4", "-o", still}).code, 0);
        const cgem::encode::test::PixelError e =
            cgem::encode::test::compareRgb(cgem::imageio::readImage(still), y4m.frames[static_cast<size_t>(k)]);
        EXPECT_LT(e.meanAbs, 1.0) << "frame " << k;  // 4:2:0 rounding only
        fs::remove(still);
    }
    // Different frames: the arrow turns, so the comparison means something.
    EXPECT_GT(cgem::encode::test::compareRgb(y4m.frames[0], y4m.frames[4]).meanAbs, 0.5);
}

TEST_F(CliTest, FailedRenderKeepsExistingOutput) {
    const std::string existing = write("keep.mp4", "precious");
    // The scene is bad, so nothing may touch keep.mp4.
    const std::string scene = write("bad.yaml", "settings: {fps: 0}\n");
    Result r = run({"render", scene, "-o", existing});
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(readText(existing), "precious");
    EXPECT_EQ(tmp_.entries(), (std::vector<std::string>{"bad.yaml", "keep.mp4"}));
}

TEST_F(CliTest, UnknownOutputExtensionListsChoices) {
    Result r = run({"render", write("tiny.yaml", kTinyScene), "-o", path("clip.xyz")});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find(".mp4"), std::string::npos) << r.err;
}

TEST_F(CliTest, OutputIntoMissingDirectoryIsInputError) {
    Result r = run({"render", write("tiny.yaml", kTinyScene), "-o", path("no/such/dir/clip.mp4")});
    EXPECT_EQ(r.code, 2) << r.err;
}

TEST_F(CliTest, StillWritesPngOfTheSceneAtThatTime) {
    const std::string scene = write("tiny.yaml", kTinyScene);
    Result r = run({"still", scene, "--time", "0.25", "-o", path("frame.png"), "--size", "80x60"});
    ASSERT_EQ(r.code, 0) << r.err;
    cgem::ImageRGBA8 img = cgem::imageio::readImage(path("frame.png"));
    EXPECT_EQ(img.width(), 80);
    EXPECT_EQ(img.height(), 60);
    int red = 0, blue = 0;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
            const auto c = img.at(x, y);
            red += c.r > 100 && c.r > 2 * c.g && c.r > 2 * c.b;
            blue += c.b > 100 && c.b > 2 * c.r;
        }
    EXPECT_GT(red, 10);
    EXPECT_GT(blue, 10);
    EXPECT_EQ(img.at(0, 0), (cgem::Rgba8{255, 255, 255, 255}));  // light theme background
}

TEST_F(CliTest, StillDefaultsToTheEndOfTheScene) {
    const std::string scene = write("tiny.yaml", kTinyScene);
    ASSERT_EQ(run({"still", scene, "-o", path("end.png")}).code, 0);
    ASSERT_EQ(run({"still", scene, "--time", "0.5", "-o", path("explicit.png")}).code, 0);
    ASSERT_EQ(run({"still", scene, "--time", "0", "-o", path("start.png")}).code, 0);
    const auto end = cgem::imageio::readImage(path("end.png"));
    EXPECT_TRUE(end == cgem::imageio::readImage(path("explicit.png")));
    EXPECT_FALSE(end == cgem::imageio::readImage(path("start.png")));  // the blue arrow has turned
}

TEST_F(CliTest, StillRejectsTimeOutsideTheScene) {
    Result r = run({"still", write("tiny.yaml", kTinyScene), "--time", "3", "-o", path("f.png")});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("duration"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("f.png")));
}

// -1 is a time like any other, not "unset": out of range, with the range named.
TEST_F(CliTest, StillRejectsNegativeTimesIncludingMinusOne) {
    const std::string scene = write("tiny.yaml", kTinyScene);
    for (const char* t : {"-1", "-0.25", "-1e-9", "0.50001", "nan"}) {
        Result r = run({"still", scene, "--time", t, "-o", path("f.png")});
        EXPECT_EQ(r.code, 2) << t << ": " << r.err;
        EXPECT_NE(r.err.find(": must be within the scene's duration, 0..0.5 s"), std::string::npos)
            << t << ": " << r.err;
        EXPECT_FALSE(fs::exists(path("f.png"))) << t;
    }
    Result minusOne = run({"still", scene, "--time", "-1", "-o", path("f.png")});
    EXPECT_NE(minusOne.err.find("--time -1: must be within the scene's duration, 0..0.5 s"), std::string::npos)
        << minusOne.err;
}

TEST_F(CliTest, SizeOverrideIsValidated) {
    Result r = run({"still", write("tiny.yaml", kTinyScene), "--time", "0", "-o", path("f.png"), "--size", "12by5"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--size"), std::string::npos) << r.err;
}

TEST_F(CliTest, SizeAndFpsLimitsAreTheSharedOnes) {
    const std::string scene = write("tiny.yaml", kTinyScene);
    const std::string side = std::to_string(cgem::kMaxFrameSide);
    Result big = run({"still", scene, "-o", path("f.png"), "--size", std::to_string(cgem::kMaxFrameSide + 1) + "x8"});
    EXPECT_EQ(big.code, 2);
    EXPECT_NE(big.err.find("1.." + side), std::string::npos) << big.err;
    EXPECT_FALSE(fs::exists(path("f.png")));
    Result fast = run({"render", scene, "-o", path("x.y4m"), "--fps", std::to_string(cgem::kMaxFps + 1)});
    EXPECT_EQ(fast.code, 2);
    EXPECT_NE(fast.err.find("--fps"), std::string::npos) << fast.err;
    Result fastest =
        run({"render", scene, "-o", path("y.y4m"), "--fps", std::to_string(cgem::kMaxFps), "--size", "16x16"});
    EXPECT_EQ(fastest.code, 0) << fastest.err;
    EXPECT_NE(fastest.err.find(std::to_string(cgem::kMaxFps / 2) + " frames"), std::string::npos) << fastest.err;
}

TEST_F(CliTest, NonUnitAxisInSceneWarnsOnceWithPosition) {
    std::string text = kTinyScene;
    text.replace(text.find("{normalize: [1, 2, 2]}"), std::string("{normalize: [1, 2, 2]}").size(), "[1, 2, 2]");
    const std::string scene = write("nonunit.yaml", text);
    Result r = run({"render", scene, "-o", path("x.y4m")});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string needle = scene + ":6:";
    const auto first = r.err.find(needle);
    ASSERT_NE(first, std::string::npos) << r.err;
    EXPECT_NE(r.err.find("length 3", first), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find(needle, first + 1), std::string::npos) << "warned more than once:\n" << r.err;
}

// A scene whose values use the non-unit axis literal [1, 2, 2] `uses` times,
// one per line; positions gets each literal's "line:column".
std::string sceneWithAxisUses(int uses, std::vector<std::string>& positions) {
    std::string text =
        "cgem: 1\nsettings: {size: [64, 48], fps: 10, duration: 0.5}\nvalues:\n"
        "  theta: {track: [[0, 0], [0.5, 90deg]]}\n";
    int line = 5;
    for (int i = 0; i < uses; ++i, ++line) {
        // Alternate the operation so the columns differ too.
        const std::string row =
            i % 2 ? "  p" + std::to_string(i) + ": {parallel: [1, 1, 0], axis: [1, 2, 2]}\n"
                  : "  r" + std::to_string(i) + ": {rotate: [1, 0, 0], axis: [1, 2, 2], angle: theta}\n";
        positions.push_back(std::to_string(line) + ":" + std::to_string(row.find("[1, 2, 2]") + 1));
        text += row;
    }
    return text + "objects:\n  - arrow: {to: r0, color: red}\n";
}

std::vector<std::string> linesWith(const std::string& text, const std::string& needle) {
    std::vector<std::string> found;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        if (line.find(needle) != std::string::npos) found.push_back(line);
    return found;
}

TEST_F(CliTest, OneNonUnitAxisAtSeveralPlacesIsOneWarningWithCountPositionsAndFix) {
    std::vector<std::string> at;
    const std::string scene = write("axes.yaml", sceneWithAxisUses(4, at));
    // render evaluates every frame too: still one line.
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"check", scene}, std::vector<std::string>{"render", scene, "-o", path("x.y4m")}}) {
        Result r = run(args);
        ASSERT_EQ(r.code, 0) << r.err;
        const std::vector<std::string> warnings = linesWith(r.err, "warning:");
        ASSERT_EQ(warnings.size(), 1u) << args[0] << ":\n" << r.err;
        EXPECT_EQ(warnings[0],
                  scene + ":" + at[0] +
                      ": warning: axis has length 3, not 1; normalized to (0.333333, 0.666667, "
                      "0.666667) (and 3 more uses, at " +
                      at[1] + ", " + at[2] + ", " + at[3] +
                      "); to normalize on purpose, write the axis as {normalize: ...}, which does not warn")
            << args[0];
    }
}

TEST_F(CliTest, ManyUsesOfOneAxisListAFewPositionsThenDots) {
    std::vector<std::string> at;
    const std::string scene = write("axes.yaml", sceneWithAxisUses(9, at));
    Result r = run({"check", scene});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::vector<std::string> warnings = linesWith(r.err, "warning:");
    ASSERT_EQ(warnings.size(), 1u) << r.err;
    EXPECT_EQ(warnings[0].rfind(scene + ":" + at[0] + ": warning: axis has length 3", 0), 0u) << warnings[0];
    std::string listed;
    for (std::size_t i = 1; i <= cgem::cli::WarningPrinter::kListedPositions; ++i) listed += at[i] + ", ";
    EXPECT_NE(warnings[0].find("(and 8 more uses, at " + listed + "...)"), std::string::npos) << warnings[0];
    EXPECT_EQ(warnings[0].find(at[cgem::cli::WarningPrinter::kListedPositions + 1]), std::string::npos) << warnings[0];
}

// Warnings loading gave come out before the error that stopped it.
TEST_F(CliTest, WarningsBeforeALoadErrorArePrintedFirst) {
    // The axis is (1, 2, 2) at t = 0 (a warning) and zero at the end (an error).
    const std::string use = "  r: {rotate: [1, 0, 0], axis: ax, angle: 1rad}\n";
    const std::string scene = write("late.yaml",
                                    "settings: {duration: 1}\nvalues:\n"
                                    "  ax: {track: [[0, [1, 2, 2]], [1, [0, 0, 0]]]}\n" +
                                        use);
    Result r = run({"check", scene});
    EXPECT_EQ(r.code, 2) << r.err;
    const auto warning =
        r.err.find(scene + ":4:" + std::to_string(use.find("ax,") + 1) + ": warning: axis has length 3");
    const auto error = r.err.find("zero vector");
    ASSERT_NE(warning, std::string::npos) << r.err;
    ASSERT_NE(error, std::string::npos) << r.err;
    EXPECT_LT(warning, error) << r.err;
}

TEST(WarningPrinter, BuffersUntilFlushAndGroupsByText) {
    std::ostringstream err;
    {
        cgem::cli::WarningPrinter p(err);
        const cgem::WarningSink sink = p.sink();
        sink("a.yaml:3:4: warning: something odd");
        sink("a.yaml:9:1: warning: another thing");
        sink("a.yaml:5:6: warning: something odd");
        sink("a.yaml:3:4: warning: something odd");  // the same place again (the next frame): not a use
        sink("b.yaml:7:8: warning: something odd");  // another file: named in full
        sink("no position here");
        sink("no position here");
        EXPECT_EQ(err.str(), "") << "printed before flush";
        p.flush();
        EXPECT_EQ(err.str(),
                  "a.yaml:3:4: warning: something odd (and 2 more uses, at 5:6, b.yaml:7:8)\n"
                  "a.yaml:9:1: warning: another thing\n"
                  "no position here\n");
        err.str("");
        sink("a.yaml:5:6: warning: something odd");  // reported already
        p.flush();
        EXPECT_EQ(err.str(), "");
        sink("a.yaml:12:2: warning: something odd");  // a new use after the flush
    }
    EXPECT_EQ(err.str(), "a.yaml:12:2: warning: something odd\n") << "the destructor flushes what is left";
}

TEST_F(CliTest, CodecPrefixPicksEachOutputsCodecFromOneRender) {
    const std::string scene = write("tiny.yaml", kTinyScene);
    Result r =
        run({"render", scene, "-o", "cinepak:" + path("a.avi"), "-o", "divx:" + path("b.avi"), "--size", "64x48"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("wrote " + path("a.avi")), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("cinepak:"), std::string::npos) << "the prefix is not part of the name:\n" << r.err;
    // The AVI stream header carries the FourCC: cvid for Cinepak, DX50 for DivX.
    auto fourccIn = [&](const std::string& file) { return readText(file).substr(0, 4096); };
    EXPECT_NE(fourccIn(path("a.avi")).find("cvid"), std::string::npos);
    EXPECT_NE(fourccIn(path("b.avi")).find("DX50"), std::string::npos);
}

TEST_F(CliTest, StandardOutputOnlyOnceEvenWithACodecPrefix) {
    Result r = run({"render", write("tiny.yaml", kTinyScene), "-o", "-", "-o", "rawvideo:-"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("only once"), std::string::npos) << r.err;
}

TEST_F(CliTest, BitrateAndCrfTogetherIsAnError) {
    const std::string scene = write("tiny.yaml", kTinyScene);
    EXPECT_EQ(run({"render", scene, "-o", path("x.webm"), "--bitrate", "300k"}).code, 0);
    Result both = run({"render", scene, "-o", path("y.webm"), "--bitrate", "300k", "--crf", "20"});
    EXPECT_EQ(both.code, 2);
    Result bad = run({"render", scene, "-o", path("z.webm"), "--bitrate", "fast"});
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("fast"), std::string::npos) << bad.err;
}

TEST_F(CliTest, SceneOutputIsTheDefaultAndDashOOverridesIt) {
    std::string text = kTinyScene;
    text.replace(text.find("duration: 0.5}"), std::string("duration: 0.5}").size(),
                 "duration: 0.5, output: [" + path("default.y4m") + ", " + path("default.mp4") + "]}");
    const std::string scene = write("withoutput.yaml", text);
    Result r = run({"render", scene});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::exists(path("default.y4m")));
    EXPECT_TRUE(fs::exists(path("default.mp4")));
    ASSERT_EQ(run({"render", scene, "-o", path("override.y4m")}).code, 0);
    EXPECT_TRUE(fs::exists(path("override.y4m")));
    Result none = run({"render", write("tiny.yaml", kTinyScene)});
    EXPECT_EQ(none.code, 2);
    EXPECT_NE(none.err.find("no output"), std::string::npos) << none.err;
}

namespace {

// check lays out every text as the renderer would and says which object runs
// off the frame, once, with when; text that fits says nothing.
TEST_F(CliTest, CheckWarnsOfTextCutOffByTheFrameOnceWithItsPosition) {
    const std::string scene = write("clip.yaml",
                                    "settings: {size: [640, 360], duration: 2, fps: 10}\n"
                                    "objects:\n"
                                    "  - text: {text: \"Fits\", position: [40, 40]}\n"
                                    "  - text: {text: \"Runs off the right edge\", position: [1100, 600]}\n"
                                    "  - label: {text: \"**v**\", at: [0, 0, 0]}\n");
    Result r = run({"check", scene});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::vector<std::string> warnings = linesWith(r.err, "warning:");
    ASSERT_EQ(warnings.size(), 1u) << r.err;
    EXPECT_EQ(
        warnings[0].rfind(scene + ":4:5: warning: the text is cut off by the frame's edge at t = 0 s (640x360)", 0), 0u)
        << warnings[0];

    const std::string clean = write("fits.yaml",
                                    "settings: {size: [640, 360], duration: 1, fps: 10}\n"
                                    "objects:\n"
                                    "  - text: {text: \"Fits\", position: [-40, -40], anchor: bottom-right}\n"
                                    "  - matrix: {value: identity, position: [-20, 20], anchor: top-right}\n");
    r = run({"check", clean});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(linesWith(r.err, "warning:").empty()) << r.err;
}

}  // namespace

namespace {

// Output that never reaches its file is a failure (coreutils' close_stdout):
// the binary itself, since the check is in main.
TEST(CliBinary, LostStandardOutputExitsOneNotZero) {
    if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full here";
    const std::string cgem = CGEM_BINARY;
    EXPECT_EQ(shellStatus(cgem + " matrix --axis 1,0,0 --angle 90deg --json > /dev/null 2>&1"), 0);
    EXPECT_EQ(shellStatus(cgem + " matrix --axis 1,0,0 --angle 90deg --json > /dev/full 2>/dev/null"), 1);
    EXPECT_EQ(shellStatus(cgem + " --version > /dev/full 2>/dev/null"), 1);
    EXPECT_EQ(shellStatus(cgem + " matrix --axis 1,0,0 --angle 90deg >&- 2>/dev/null"), 1);
}

// The light binary starts fast because it loads none of the heavy libraries:
// its dynamic dependencies name no GL, codec or image library, while
// cgem-media's do; and what cgem hands over still works, through cgem-media.
TEST(CliBinary, TheLightBinaryLoadsNoGlCodecOrImageLibrary) {
    const std::string cgem = CGEM_BINARY;
    auto libraries = [](const std::string& binary) { return runShell("ldd '" + binary + "' 2>&1").out; };
    const std::string light = libraries(cgem);
    const std::string media = libraries((fs::path(cgem).parent_path() / "cgem-media").string());
    const std::string plugin = libraries((fs::path(cgem).parent_path() / "cgem-imageio.so").string());
    ASSERT_NE(light.find("libc.so"), std::string::npos) << light;
    for (const char* heavy : {"libOSMesa", "libavcodec", "libavformat", "libswscale", "libOpenImageIO", "libLLVM"}) {
        EXPECT_EQ(light.find(heavy), std::string::npos) << "cgem loads " << heavy;
        if (std::string(heavy) != "libLLVM" && std::string(heavy) != "libOpenImageIO") {
            EXPECT_NE(media.find(heavy), std::string::npos) << "cgem-media should load " << heavy;
        }
    }
    // OpenImageIO (and its ~120 libraries) only through the plugin, loaded
    // when an image file is first read or written.
    EXPECT_EQ(media.find("libOpenImageIO"), std::string::npos) << "cgem-media loads OpenImageIO at start";
    EXPECT_NE(plugin.find("libOpenImageIO"), std::string::npos) << plugin;
}

// Without its image plugin cgem-media still renders video, and a still says
// what is missing and where it looked, leaving no file.
TEST(CliBinary, WithoutTheImagePluginVideoWorksAndStillsSayWhatIsMissing) {
    const TempDir tmp("cgem-noplugin-");
    const fs::path& dir = tmp.path();
    fs::copy_file(fs::path(CGEM_BINARY).parent_path() / "cgem-media", dir / "cgem-media");
    writeText(dir / "tiny.yaml", kTinyScene);
    auto sh = [&](const std::string& args) {
        return shellStatus("cd '" + dir.string() + "' && ./cgem-media " + args + " 2>err.txt");
    };
    EXPECT_EQ(sh("render tiny.yaml -o clip.mp4"), 0);
    EXPECT_TRUE(fs::exists(dir / "clip.mp4"));
    EXPECT_EQ(sh("still tiny.yaml -o x.png"), 1);
    const std::string text = readText(dir / "err.txt");
    EXPECT_NE(text.find("cgem-imageio.so, which could not be loaded"), std::string::npos) << text;
    EXPECT_NE(text.find((dir / "cgem-imageio.so").string()), std::string::npos) << "names where it looked: " << text;
    EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST(CliBinary, WithoutCgemMediaBesideItRenderSaysWhatIsMissing) {
    const TempDir tmp("cgem-alone-");
    const fs::path& dir = tmp.path();
    fs::copy_file(CGEM_BINARY, dir / "cgem");
    const std::string out = (dir / "out.txt").string();
    EXPECT_EQ(shellStatus("'" + (dir / "cgem").string() + "' render x.yaml -o x.mp4 2>'" + out + "'"), 1);
    const std::string text = readText(out);
    EXPECT_NE(text.find("cgem-media"), std::string::npos) << text;
    EXPECT_NE(text.find((dir / "cgem-media").string()), std::string::npos) << "names where it looked: " << text;
    // The light commands still work alone.
    EXPECT_EQ(shellStatus("'" + (dir / "cgem").string() + "' matrix --axis 0,0,1 --angle 90deg >/dev/null"), 0);
}

// Every media command given to the light binary reaches cgem-media and does
// its work there: each makes its file, and the light ones stay light.
TEST(CliBinary, TheLightBinaryHandsEveryMediaCommandToCgemMedia) {
    for (const char* media : {"render", "still", "sheet", "build", "concat", "--help", "-h"})
        EXPECT_TRUE(cgem::cli::needsMediaCommands({media, "x.yaml"})) << media;
    for (const char* light : {"check", "lint", "eval", "plan", "matrix", "--version"})
        EXPECT_FALSE(cgem::cli::needsMediaCommands({light, "x.yaml"})) << light;
    EXPECT_FALSE(cgem::cli::needsMediaCommands({}));

    const TempDir tmp("cgem-handover-");
    const fs::path& dir = tmp.path();
    writeText(dir / "tiny.yaml", kTinyScene);  // 64x48, 10 fps, 0.5 s
    auto light = [&](const std::string& args) {
        const int code = shellStatus("cd '" + dir.string() + "' && '" + CGEM_BINARY + "' " + args + " >out.txt 2>&1");
        return std::make_pair(code, readText(dir / "out.txt"));
    };
    auto [code, text] = light("still tiny.yaml -o a.png");
    EXPECT_EQ(code, 0) << text;
    ASSERT_TRUE(fs::exists(dir / "a.png")) << text;
    EXPECT_EQ(cgem::imageio::readImage((dir / "a.png").string()).width(), 64);
    std::tie(code, text) = light("sheet a.png tiny.yaml@end -o sheet.png --columns 2 --cell-width 64");
    EXPECT_EQ(code, 0) << text;
    EXPECT_NE(text.find("2 pictures"), std::string::npos) << text;
    ASSERT_TRUE(fs::exists(dir / "sheet.png")) << text;
    EXPECT_EQ(cgem::imageio::readImage((dir / "sheet.png").string()).width(), 24 + 2 * (64 + 24));
    std::tie(code, text) = light("render tiny.yaml -o clip.mp4");
    EXPECT_EQ(code, 0) << text;
    EXPECT_EQ(cgem::encode::test::decodeVideo(dir / "clip.mp4").frames.size(), 5u);
    std::tie(code, text) = light("concat clip.mp4 -o joined.mp4");
    EXPECT_EQ(code, 0) << text;
    EXPECT_EQ(cgem::encode::test::decodeVideo(dir / "joined.mp4").frames.size(), 5u);
}

}  // namespace

namespace {

// A final name that fits in NAME_MAX works even though its temporary, with its
// ".tmp-PID-N" tag, would not: the temporary's name is shortened instead.
TEST_F(CliTest, LongestFileNamesStillRenderAtomically) {
    const std::string scene = write("tiny.yaml", kTinyScene);
    const std::string file = std::string(251, 'n') + ".mp4";  // 255 bytes
    const std::string dir = std::string(255, 'd');  // a PNG sequence directory
    Result r = run({"render", scene, "-o", path(file), "-o", path(dir) + "/"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_GT(fs::file_size(path(file)), 0u);
    EXPECT_TRUE(fs::exists(path(dir) + "/frame_00000.png"));
    for (const auto& entry : fs::directory_iterator(path("")))
        EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << "left " << entry.path();
}

}  // namespace

namespace {

// Reading is bounded: an endless file stops at the limit with a clear
// message, a directory is named as one, and a pipe still works.
TEST_F(CliTest, SceneInputIsReadWithABound) {
    Result zero = run({"check", "/dev/zero"});
    EXPECT_EQ(zero.code, 2);
    EXPECT_NE(zero.err.find("/dev/zero: error: scene file is larger than the limit of 4194304 bytes"),
              std::string::npos)
        << zero.err;
    Result dir = run({"check", path("")});
    EXPECT_EQ(dir.code, 2);
    EXPECT_NE(dir.err.find("is a directory, not a scene file"), std::string::npos) << dir.err;
    EXPECT_EQ(dir.err.find("9223372036854775807"), std::string::npos) << dir.err;
    const std::string scene = write("tiny.yaml", kTinyScene);
    EXPECT_EQ(run({"check", scene}).code, 0);
}

}  // namespace

namespace {

// A scene's bytes reach the terminal through messages: control sequences (ESC,
// OSC, BEL, C1) must arrive escaped, never as commands to the terminal.
TEST_F(CliTest, ControlBytesFromASceneAreEscapedInMessages) {
    const std::string scene = write("esc.yaml", "objects:\n  - arrow: {to: x, \"\x1b]0;pwned\x07\xc2\x9b\": 1}\n");
    Result r = run({"check", scene});
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\x07'), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("\xc2\x9b"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("unknown key '\\x1b]0;pwned\\x07\\x9b'"), std::string::npos) << r.err;
    EXPECT_EQ(cgem::cli::terminalSafe("θ = 90°\tok\n"), "θ = 90°\tok\n");  // text and layout stay
}

}  // namespace

namespace {

// Frame k of a render is the scene at t = k / fps, exactly as `still --time`
// draws it: an off-by-one in time (frame i at (i+1)/fps) fails here.
TEST_F(CliTest, FrameKOfARenderIsTheStillAtKOverFps) {
    const std::string scene = write("tiny.yaml", kTinyScene);
    ASSERT_EQ(run({"render", scene, "-o", path("frames") + "/"}).code, 0);
    for (int k : {0, 2, 4}) expectFrameIsTheStill(scene, k);
    // And neighbouring frames differ (the arrow turns), so the comparison means something.
    EXPECT_FALSE(cgem::imageio::readImage(path("frames") + "/frame_00002.png") ==
                 cgem::imageio::readImage(path("frames") + "/frame_00003.png"));
}

// A hold is drawn once: its frames equal the previous one, so the render
// repeats the pixels instead of drawing them again, and every frame is still
// the still at its time.
TEST_F(CliTest, AHoldIsDrawnOnceAndEveryFrameIsStillTheStillAtItsTime) {
    const std::string scene = write("hold.yaml", R"(cgem: 1
settings: {size: [64, 48], fps: 10, duration: 1}
values:
  turn: {track: [[0, 0], [0.4, 0], [0.7, 90deg], [1, 90deg]]}
objects:
  - arrow: {to: {rotate: [1, 0, 0], axis: z, angle: turn}, label: "**v**"}
)");
    Result r = run({"render", scene, "-o", path("frames") + "/"});
    ASSERT_EQ(r.code, 0) << r.err;
    // 10 frames, t = 0..0.9: 0..0.4 and 0.7..0.9 are holds, each drawn once, plus 0.5 and 0.6.
    EXPECT_NE(r.err.find("10 frames, 4 drawn"), std::string::npos) << r.err;
    for (int k = 0; k < 10; ++k) expectFrameIsTheStill(scene, k);
}

// Several scenes in one `still` go into a directory, DIR/NAME.png each, and
// each is the picture `still` of that scene alone gives, at its own time
// (SCENE@T), else --time, else its end.
TEST_F(CliTest, SeveralScenesGoIntoADirectoryEachTheStillOfThatSceneAlone) {
    const std::string a = write("a.yaml", kTinyScene);  // an arrow turning over 0.5 s
    const std::string b = write("b.yaml", R"(cgem: 1
settings: {size: [48, 48], fps: 10, duration: 1}
values:
  turn: {track: [[0, 0], [1, 90deg]]}
objects:
  - arrow: {to: {rotate: [0, 1, 0], axis: z, angle: turn}, color: red}
)");
    Result r = run({"still", a, b + "@0.2", "-o", path("both") + "/"});
    ASSERT_EQ(r.code, 0) << r.err;
    ASSERT_EQ(run({"still", a, "-o", path("a.png")}).code, 0);
    ASSERT_EQ(run({"still", b, "--time", "0.2", "-o", path("b.png")}).code, 0);
    EXPECT_TRUE(cgem::imageio::readImage(path("both/a.png")) == cgem::imageio::readImage(path("a.png")));
    EXPECT_TRUE(cgem::imageio::readImage(path("both/b.png")) == cgem::imageio::readImage(path("b.png")));
    // --time for the scenes without one of their own; the pictures differ from the ends'.
    ASSERT_EQ(run({"still", a, b + "@0.2", "--time", "0.3", "-o", path("mid") + "/"}).code, 0);
    ASSERT_EQ(run({"still", a, "--time", "0.3", "-o", path("a3.png")}).code, 0);
    EXPECT_TRUE(cgem::imageio::readImage(path("mid/a.png")) == cgem::imageio::readImage(path("a3.png")));
    EXPECT_FALSE(cgem::imageio::readImage(path("mid/a.png")) == cgem::imageio::readImage(path("a.png")));
    EXPECT_TRUE(cgem::imageio::readImage(path("mid/b.png")) == cgem::imageio::readImage(path("b.png")));
    // An existing file is taken whole, '@' and all.
    const std::string at = write("v@2.yaml", kTinyScene);
    r = run({"still", at, "-o", path("v.png")});
    EXPECT_EQ(r.code, 0) << r.err;
    // But text after the last '@' that is a time is the time, whatever
    // files exist: a file named "b.yaml@0.2" beside b.yaml is not b at 0.2
    // (cgem build passes posters so), and is named with a time of its own.
    write("b.yaml@0.2", kTinyScene);
    ASSERT_EQ(run({"still", b + "@0.2", "-o", path("b02.png")}).code, 0);
    EXPECT_TRUE(cgem::imageio::readImage(path("b02.png")) == cgem::imageio::readImage(path("b.png")));
    ASSERT_EQ(run({"still", b + "@0.2@end", "-o", path("sibling.png")}).code, 0);
    ASSERT_EQ(run({"still", a, "--time", "0.5", "-o", path("a-end.png")}).code, 0);
    EXPECT_TRUE(cgem::imageio::readImage(path("sibling.png")) == cgem::imageio::readImage(path("a-end.png")));
}

TEST_F(CliTest, SeveralStillsAreCheckedBeforeAnyIsDrawn) {
    const std::string a = write("a.yaml", kTinyScene);
    const std::string bad = write(
        "bad.yaml", "cgem: 1\nsettings: {size: [64, 48], fps: 10, duration: 1}\nobjects:\n  - arrow: {to: [1, 0]}\n");
    Result r = run({"still", a, bad, "-o", path("out") + "/"});
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err.rfind(bad + ":4:", 0), 0u) << "a located error needs no 'cgem: error:' before it: " << r.err;
    // A file where the folder is asked for: a usage error, not a failure.
    const std::string plain = write("plain", "a file");
    r = run({"still", a, "-o", plain + "/"});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("still: " + plain + "/ names a folder, but " + plain + " is a file"), std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(path("out/a.png"))) << "a scene was drawn before the last was read";
    // Several scenes need a directory; two of one name cannot share it; a time must be one.
    r = run({"still", a, a + "@0.1", "-o", path("x.png")});
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err.rfind("cgem: error: still: 2 scenes need -o DIR/", 0), 0u) << r.err;
    fs::create_directories(path("other"));
    const std::string twin = (fs::path(path("other")) / "a.yaml").string();
    writeText(twin, kTinyScene);
    r = run({"still", a, twin, "-o", path("out") + "/"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("two scenes would both write"), std::string::npos) << r.err;
    r = run({"still", a + "@soon", "-o", path("x.png")});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("a.yaml@soon: expected SCENE@SECONDS or SCENE@end"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("x.png")));
}

// --fps and --size reach the file: its header and its number of frames.
TEST_F(CliTest, FpsAndSizeOverridesReachTheFilesHeaderAndFrameCount) {
    const std::string scene = write("tiny.yaml", kTinyScene);  // 64x48, 10 fps, 0.5 s
    ASSERT_EQ(run({"render", scene, "--fps", "24", "--size", "80x60", "-o", path("x.y4m")}).code, 0);
    std::ifstream in(path("x.y4m"), std::ios::binary);
    std::string header;
    std::getline(in, header);
    EXPECT_NE(header.find(" W80 "), std::string::npos) << header;
    EXPECT_NE(header.find(" H60 "), std::string::npos) << header;
    EXPECT_NE(header.find(" F24:1"), std::string::npos) << header;
    const std::string body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    size_t frames = 0;
    for (size_t at = body.find("FRAME"); at != std::string::npos; at = body.find("FRAME", at + 5)) ++frames;
    EXPECT_EQ(frames, 12u);  // 0.5 s at 24 fps
    EXPECT_EQ(body.size(), frames * (6 + 80 * 60 * 3 / 2));
}

}  // namespace

namespace {

// A full disk (here a file-size limit, which fails write() with EFBIG like
// ENOSPC) must neither replace a good still with a truncated one nor exit 0,
// for PNG and for JPEG (whose library would otherwise exit() by itself).
TEST(CliBinary, AStillThatCannotBeWrittenLeavesTheOldFileAndExitsOne) {
    const TempDir tmp("cgem-full-");
    const fs::path& dir = tmp.path();
    const std::string scene = (dir / "s.yaml").string();
    writeText(scene, kTinyScene);
    const std::string cgem = CGEM_BINARY;
    for (const char* ext : {".png", ".jpg"}) {
        const std::string out = (dir / (std::string("keep") + ext)).string();
        ASSERT_EQ(shellStatus(cgem + " still " + scene + " -o " + out + " 2>/dev/null"), 0);
        const auto before = fs::file_size(out);
        const std::string limited = "bash -c 'ulimit -f 1; " + cgem + " still " + scene + " --size 640x480 -o " + out +
                                    " 2>" + (dir / "err.txt").string() + "'";
        const int code = shellStatus(limited);
        ASSERT_NE(code, -1) << ext;
        EXPECT_EQ(code, 1) << ext;
        EXPECT_EQ(fs::file_size(out), before) << ext << ": the good file was replaced";
        const std::string message = readText(dir / "err.txt");
        EXPECT_NE(message.find("cannot write still " + out), std::string::npos) << message;
        for (const auto& e : fs::directory_iterator(dir))
            EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << "left " << e.path();
    }
}

}  // namespace

namespace {

// SIGTERM is honoured even while a write is blocked on a full pipe (the
// reader here never reads): exit 143 at once, not when the reader goes away.
// And SIGINT mid-render to files leaves neither the file nor a temporary.
TEST(CliBinary, SignalsStopARenderAtOnceEvenWhenAWriteIsBlocked) {
    const TempDir tmp("cgem-sig-");
    const fs::path& dir = tmp.path();
    const std::string scene = (dir / "long.yaml").string();
    writeText(scene,
              "settings: {size: [64, 48], fps: 30, duration: 100}\n"
              "values:\n  theta: {track: [[0, 0], [100, 20pi]]}\n"
              "  Rv: {rotate: [1, 0, 0], axis: z, angle: theta}\n"
              "objects:\n  - arrow: {to: Rv, color: blue}\n");
    const std::string cgem = CGEM_BINARY;
    auto runScript = [&](const std::string& script) {
        const std::string file = (dir / "run.sh").string();
        writeText(file, script);
        return runShell("bash " + file).out;
    };
    // "RC SECONDS": cgem's exit status and how long it took to stop after the signal.
    const std::string blocked = runScript("exec 3> >(sleep 8 >/dev/null); reader=$!\n" + cgem + " render " + scene +
                                          " -o - >&3 2>/dev/null & pid=$!\nexec 3>&-\n"
                                          "sleep 1; t0=$(date +%s%N); kill -TERM $pid; wait $pid; rc=$?\n"
                                          "echo \"$rc $(( ($(date +%s%N) - t0) / 1000000 ))\"; kill $reader\n");
    int rc = -1, ms = -1;
    ASSERT_EQ(std::sscanf(blocked.c_str(), "%d %d", &rc, &ms), 2) << blocked;
    EXPECT_EQ(rc, 143);
    EXPECT_LT(ms, 3000) << "waited for the reader instead of stopping";

    const std::string out = (dir / "clip.mp4").string(), seq = (dir / "seq").string();
    // A background job of a script starts with SIGINT ignored until cgem installs
    // its handler, so the signal is sent once the outputs' temporaries exist.
    const std::string interrupted = runScript(cgem + " render " + scene + " -o " + out + " -o " + seq +
                                              "/ 2>/dev/null & pid=$!\n"
                                              "for i in $(seq 200); do ls -a " +
                                              dir.string() +
                                              " | grep -q '^\\.clip\\.tmp-' && break; sleep 0.05; done\n"
                                              "kill -INT $pid; wait $pid; echo $?\n");
    EXPECT_EQ(std::atoi(interrupted.c_str()), 130) << interrupted;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(seq));
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << "left " << e.path();
}

}  // namespace

// ---- whatever check accepts, render and still can do ------------------------

namespace {
// Every kept fuzz and probe input (tests/fuzz/corpus/) and every lesson scene.
std::vector<fs::path> acceptanceInputs() {
    std::vector<fs::path> files;
    for (const char* dir : {"/tests/fuzz/corpus", "/scenes"})
        for (const auto& e : fs::directory_iterator(std::string(CGEM_SOURCE_DIR) + dir))
            if (e.path().extension() == ".yaml") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}
}  // namespace

TEST_F(CliTest, CheckAcceptsOnlyWhatRenderAndStillCanDoAndRenderRefusesTheRest) {
    const std::vector<fs::path> inputs = acceptanceInputs();
    ASSERT_GE(inputs.size(), 20u);
    int accepted = 0, refused = 0;
    for (const fs::path& scene : inputs) {
        SCOPED_TRACE(scene.string());
        // Lesson scenes at a small size; the corpus at its own (that is what it probes).
        const bool lesson = scene.parent_path().filename() == "scenes";
        std::vector<std::string> frame = {"--fps", "2"};
        if (lesson) frame.insert(frame.end(), {"--size", "96x54"});
        auto with = [&](std::vector<std::string> args) {
            // still has no --fps: a still is one time, not a frame rate.
            const bool isStill = args[0] == "still";
            args.insert(args.end(), frame.begin() + (isStill ? 2 : 0), frame.end());
            return run(args);
        };
        const Result check = with({"check", scene.string()});
        ASSERT_TRUE(check.code == 0 || check.code == 2)
            << "check exits 0 or 2, got " << check.code << ": " << check.err;
        if (check.code == 2) {
            ++refused;
            // Refused with a position in the file, never a bare failure.
            EXPECT_EQ(check.err.rfind(scene.string() + ":", 0), 0u) << check.err;
            // And render refuses it too, as bad input, at once and without
            // running out of memory first (a label a million pixels tall
            // once reached label placement before the work budget).
            const Result render = with({"render", scene.string(), "-o", path("out.y4m")});
            EXPECT_EQ(render.code, 2) << render.err;
            EXPECT_FALSE(fs::exists(path("out.y4m")));
            continue;
        }
        ++accepted;
        const Result render = with({"render", scene.string(), "-o", path("out.y4m")});
        EXPECT_EQ(render.code, 0) << render.err;
        EXPECT_TRUE(fs::exists(path("out.y4m")));
        const Result still = with({"still", scene.string(), "--time", "0", "-o", path("out.png")});
        EXPECT_EQ(still.code, 0) << still.err;
        fs::remove(path("out.y4m"));
        fs::remove(path("out.png"));
    }
    // Both outcomes are exercised: the probes are refused, the lesson accepted.
    EXPECT_GE(accepted, 16);
    EXPECT_GE(refused, 8);
}

TEST_F(CliTest, CheckHoldsTheSceneToTheBudgetAtTheSizeGiven) {
    // Fine at 720 rows; at 16384 rows the same text is over the text limit.
    const std::string scene = write("big.yaml",
                                    "settings: {duration: 1, size: [1280, 720]}\nobjects:\n"
                                    "  - text: {position: [10, 10], text: \"" +
                                        std::string(400, 'W') + "\", size: 60}\n");
    EXPECT_EQ(run({"check", scene}).code, 0);
    const Result tall = run({"check", scene, "--size", "1024x16384", "--samples", "1"});
    EXPECT_EQ(tall.code, 2);
    EXPECT_NE(tall.err.find("big.yaml:3:5: error: the text at `size` 60"), std::string::npos) << tall.err;
    EXPECT_NE(tall.err.find("(at t = 0 s)"), std::string::npos) << tall.err;
    const Result still =
        run({"still", scene, "--time", "0", "--size", "1024x16384", "--samples", "1", "-o", path("big.png")});
    EXPECT_EQ(still.code, 2);
    EXPECT_EQ(still.err, tall.err);  // the same budget, the same message
    EXPECT_FALSE(fs::exists(path("big.png")));
    // Buffers: refused by check as by render and still, before any output is opened.
    for (std::vector<std::string> args : {std::vector<std::string>{"check", scene},
                                          {"render", scene, "-o", path("huge.mp4")},
                                          {"still", scene, "-o", path("huge.png")}}) {
        args.insert(args.end(), {"--size", "16384x16384"});
        const Result huge = run(args);
        EXPECT_EQ(huge.code, 2) << args[0];
        EXPECT_NE(huge.err.find("MiB of frame buffers; the limit is 2048 MiB"), std::string::npos) << huge.err;
    }
    EXPECT_EQ(tmp_.entries(), std::vector<std::string>{"big.yaml"});
}

// ---- faults: full disks, a read-only folder, two renders, a signal mid-frame --

namespace {

struct Shell {
    TempDir tmp{"cgem-faults-"};
    const fs::path dir = tmp.path();
    Shell() { writeText(dir / "s.yaml", kTinyScene); }
    // Runs a bash script in dir with $cgem set; returns what it prints.
    std::string run(const std::string& script) const {
        writeText(dir / "run.sh", "cd '" + dir.string() + "'\ncgem='" + CGEM_BINARY + "'\n" + script);
        return runShell("bash '" + (dir / "run.sh").string() + "'").out;
    }
    std::vector<std::string> hidden() const {  // temporaries left behind
        std::vector<std::string> names;
        for (const auto& e : fs::recursive_directory_iterator(dir))
            if (e.path().filename().string().rfind(".", 0) == 0) names.push_back(e.path().filename().string());
        return names;
    }
};

}  // namespace

// Every kind of output, its disk full (a file-size limit fails write() with
// EFBIG as a full disk fails it with ENOSPC): exit 1 with cgem's message, the
// user's old file kept, no temporary.
TEST(CliBinary, AFullDiskFailsEveryOutputKindAndKeepsTheOldFile) {
    Shell sh;
    for (const std::string out :
         {"keep.mp4", "keep.webm", "keep.avi", "keep.gif", "keep.y4m", "keep.png", "keep.jpg"}) {
        SCOPED_TRACE(out);
        writeText(sh.dir / out, "the user's old file");
        const bool still = out == "keep.png" || out == "keep.jpg";
        // At 640x480 every one of these is well over the 4 KiB the disk holds.
        const std::string cmd = (still ? "still s.yaml -o " : "render s.yaml -o ") + out + " --size 640x480";
        const std::string got = sh.run("(ulimit -f 4; $cgem " + cmd + " 2>err.txt); echo $?; cat err.txt");
        EXPECT_EQ(got.substr(0, 2), "1\n") << got;
        EXPECT_NE(got.find("File too large"), std::string::npos) << got;  // strerror(EFBIG), from cgem's message
        const std::string now = readText(sh.dir / out);
        EXPECT_TRUE(now == "the user's old file") << "the old file was replaced (" << now.size() << " bytes now)";
        EXPECT_EQ(sh.hidden(), std::vector<std::string>{});
    }
    // A PNG sequence: no directory appears.
    const std::string got = sh.run("(ulimit -f 4; $cgem render s.yaml --size 640x480 -o seq/ 2>/dev/null); echo $?");
    EXPECT_EQ(got, "1\n");
    EXPECT_FALSE(fs::exists(sh.dir / "seq"));
    EXPECT_EQ(sh.hidden(), std::vector<std::string>{});
}

// A folder that cannot be written: a clear error before any rendering.
TEST(CliBinary, AReadOnlyFolderIsAnErrorBeforeRendering) {
    Shell sh;
    fs::create_directories(sh.dir / "ro");
    writeText(sh.dir / "ro" / "keep.mp4", "old");
    // Root ignores permission bits; an immutable directory stops root too.
    const bool root = ::geteuid() == 0;
    if (root && shellStatus("chattr +i '" + (sh.dir / "ro").string() + "' 2>/dev/null") != 0)
        GTEST_SKIP() << "running as root on a file system without chattr +i";
    if (!root) fs::permissions(sh.dir / "ro", fs::perms::owner_read | fs::perms::owner_exec);
    const std::string got = sh.run(
        "$cgem render s.yaml -o ro/keep.mp4 2>&1; echo \"rc=$?\"; "
        "$cgem still s.yaml -o ro/x.png 2>&1; echo \"rc=$?\"");
    if (root)
        shellStatus("chattr -i '" + (sh.dir / "ro").string() + "'");
    else
        fs::permissions(sh.dir / "ro", fs::perms::owner_all);
    EXPECT_NE(got.find("rc=1"), std::string::npos) << got;
    EXPECT_EQ(got.find("rc=0"), std::string::npos) << got;
    EXPECT_NE(got.find("ro/keep.mp4"), std::string::npos) << got;
    EXPECT_EQ(got.find("frames in"), std::string::npos) << "rendered before finding the folder read-only:\n" << got;
    EXPECT_EQ(readText(sh.dir / "ro" / "keep.mp4"), "old");
}

// Two renders to one file at once: each writes its own temporary and renames
// it into place, so the file is one whole video, never a mix.
TEST(CliBinary, TwoRendersToOneFileLeaveOneWholeVideo) {
    Shell sh;
    const std::string got = sh.run(
        "$cgem render s.yaml -o same.y4m 2>/dev/null & $cgem render s.yaml -o same.y4m "
        "2>/dev/null; a=$?; wait $!; echo \"$a $?\"");
    EXPECT_EQ(got, "0 0\n");
    EXPECT_EQ(sh.hidden(), std::vector<std::string>{});
    EXPECT_EQ(cgem::encode::test::decodeVideo(sh.dir / "same.y4m").frames.size(), 5u);
    std::ifstream in(sh.dir / "same.y4m", std::ios::binary);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(fs::file_size(sh.dir / "same.y4m"), header.size() + 1 + 5 * (6 + 64 * 48 * 3 / 2));  // no mix, no tail
}

// A signal during one long frame is honoured within it, not when it ends;
// and SIGINT while a GIF keeps its frames leaves nothing either.
TEST(CliBinary, ASignalMidFrameOrMidGifStopsAtOnceLeavingNothing) {
    Shell sh;
    // 4000 spheres at 3840x2160 with 8 samples: one frame takes seconds.
    std::ofstream heavy(sh.dir / "heavy.yaml");
    heavy << "settings: {size: [3840, 2160], duration: 1}\nobjects:\n";
    for (int i = 0; i < 4000; ++i)
        heavy << "  - point: {at: [" << (i % 63) / 30.0 - 1 << ", " << (i / 63) / 30.0 - 1 << ", 0], radius: 0.2}\n";
    heavy.close();
    const std::string got = sh.run(
        "$cgem still heavy.yaml --samples 8 -o x.png 2>/dev/null & pid=$!\n"
        "sleep 2; t0=$(date +%s%N); kill -TERM $pid; wait $pid; rc=$?\n"
        "echo \"$rc $(( ($(date +%s%N) - t0) / 1000000 ))\"");
    int rc = -1, ms = -1;
    ASSERT_EQ(std::sscanf(got.c_str(), "%d %d", &rc, &ms), 2) << got;
    EXPECT_EQ(rc, 143);
#if defined(__SANITIZE_ADDRESS__)
    // Under ASan one of Mesa's draw calls on this frame holds for seconds (not
    // looked into); the unsanitized lane holds cgem to the bound.
    (void)ms;
#else
    EXPECT_LT(ms, 3000) << "the frame ran to its end before the signal was seen";
#endif
    EXPECT_FALSE(fs::exists(sh.dir / "x.png"));

    // About 3 s of rendering here (2000 frames, 900 MiB kept for the palette).
    writeText(sh.dir / "long.yaml",
              "settings: {size: [480, 360], fps: 20, duration: 100}\n"
              "values:\n  theta: {track: [[0, 0], [100, 20pi]]}\n"
              "objects:\n  - arrow: {to: {rotate: [1, 0, 0], axis: z, angle: theta}}\n");
    const std::string gif = sh.run(
        "$cgem render long.yaml -o clip.gif 2>/dev/null & pid=$!\n"
        "for i in $(seq 200); do ls -a | grep -q '^\\.clip\\.tmp-' && break; sleep 0.05; done\n"
        "sleep 0.2; kill -INT $pid; wait $pid; echo $?");
    EXPECT_EQ(gif, "130\n");
    EXPECT_FALSE(fs::exists(sh.dir / "clip.gif"));
    EXPECT_EQ(sh.hidden(), std::vector<std::string>{});
}

// A GIF builds its palette and encodes after the last frame, on the drawing
// thread, once the encoding thread (which takes stop signals while frames
// flow) has ended: a signal then must still stop it. A still scene, so the
// frames are held (not drawn) and most of the time is that finishing; the
// signal is sent at 75% of a whole run's time. On a busy machine (ctest runs
// tests side by side) a run can be quicker than the one measured, so a run
// that finished before the signal (exit 0, nothing to test) is tried again
// with the signal sooner, up to three times.
TEST(CliBinary, ASignalWhileAGifFinishesStopsItLeavingNothing) {
    Shell sh;
    writeText(sh.dir / "still.yaml",
              "settings: {size: [480, 360], fps: 30, duration: 20}\n"
              "objects:\n  - arrow: {to: [1, 0.5, 0], color: blue}\n");
    const std::string got = sh.run(
        "s=$(date +%s%N); $cgem render still.yaml -o whole.gif 2>/dev/null; e=$(date +%s%N); rm -f whole.gif\n"
        "late=$(( (e - s) * 3 / 4 / 1000000 ))\n"
        "for attempt in 1 2 3; do\n"
        "  $cgem render still.yaml -o clip.gif 2>/dev/null & pid=$!\n"
        "  sleep $(printf '%d.%03d' $((late / 1000)) $((late % 1000))); kill -INT $pid; wait $pid; rc=$?\n"
        "  [ $rc = 0 ] || break\n"
        "  rm -f clip.gif; late=$((late * 2 / 3))\n"
        "done; echo $rc");
    EXPECT_EQ(got, "130\n");
    EXPECT_FALSE(fs::exists(sh.dir / "clip.gif"));
    EXPECT_EQ(sh.hidden(), std::vector<std::string>{});
}

// Several outputs: a stop while the last of them (the GIF) finishes leaves
// every one as it was, the MP4 finished before it too, so "no output was
// left behind" is true. Retried sooner as above when a run beat the signal.
TEST(CliBinary, ASignalWhileTheLastOutputFinishesKeepsEveryOldFile) {
    Shell sh;
    writeText(sh.dir / "still.yaml",
              "settings: {size: [480, 360], fps: 30, duration: 20}\n"
              "objects:\n  - arrow: {to: [1, 0.5, 0], color: blue}\n");
    const std::string got = sh.run(
        "s=$(date +%s%N); $cgem render still.yaml -o whole.mp4 -o whole.gif 2>/dev/null; e=$(date +%s%N)\n"
        "rm -f whole.gif whole.mp4\n"
        "late=$(( (e - s) * 3 / 4 / 1000000 ))\n"
        "for attempt in 1 2 3; do\n"
        "  echo old > keep.mp4\n"
        "  $cgem render still.yaml -o keep.mp4 -o clip.gif 2>err.txt & pid=$!\n"
        "  sleep $(printf '%d.%03d' $((late / 1000)) $((late % 1000))); kill -INT $pid; wait $pid; rc=$?\n"
        "  [ $rc = 0 ] || break\n"
        "  rm -f clip.gif; late=$((late * 2 / 3))\n"
        "done; echo $rc; cat keep.mp4; grep -c 'no output was left behind' err.txt");
    EXPECT_EQ(got, "130\nold\n1\n");
    EXPECT_FALSE(fs::exists(sh.dir / "clip.gif"));
    EXPECT_EQ(sh.hidden(), std::vector<std::string>{});
}

// The attack of the reliability issue, as it was run: links planted under
// the temporary names a render would have used (".NAME.tmp-PID-N.EXT", the
// PID known through exec) overwrote the victim. Temporaries are now named at
// random and made with O_EXCL | O_NOFOLLOW: the victim keeps its bytes and
// every output is a file of its own.
TEST(CliBinary, LinksPlantedUnderTemporaryNamesAreNeverWrittenThrough) {
    Shell sh;
    const std::string got = sh.run(
        "echo precious > victim\n"
        "bash -c 'for n in 0 1 2 3; do for x in mp4 webm avi gif y4m; do ln -s victim .out.tmp-$$-$n.$x; done; done\n"
        "  exec \"$0\" render s.yaml -o out.mp4 -o out.webm -o out.avi -o out.gif -o out.y4m' \"$cgem\" 2>/dev/null\n"
        "echo $?; cat victim; for x in mp4 webm avi gif y4m; do [ -f out.$x ] && [ ! -L out.$x ] && echo $x; done");
    EXPECT_EQ(got, "0\nprecious\nmp4\nwebm\navi\ngif\ny4m\n");
}

// A build killed outright (SIGKILL: no handler of its own runs) takes its
// renders with it: they are told to stop (PR_SET_PDEATHSIG) and remove
// their temporaries, instead of running on as orphans.
TEST(CliBinary, AKilledBuildLeavesNoRenderRunningAndNoTemporary) {
    Shell sh;
    writeText(sh.dir / "long.yaml",
              "settings: {size: [320, 240], fps: 30, duration: 120}\n"
              "values:\n  t: {track: [[0, 0], [120, 3600deg]]}\n"
              "  v: {rotate: [1, 0, 0], axis: [0, 0, 1], angle: t}\n"
              "objects:\n  - arrow: {to: v, color: blue}\n");
    const std::string got = sh.run(
        "$cgem build long.yaml --out out -j 1 >/dev/null 2>&1 & b=$!\n"
        "for i in $(seq 100); do c=$(pgrep -P $b -f 'render' | head -1); [ -n \"$c\" ] && ls -a out | grep -q tmp && "
        "break; sleep 0.1; done\n"
        "[ -n \"$c\" ] || { echo 'no render started'; exit; }\n"
        "kill -9 $b; wait $b 2>/dev/null\n"
        "for i in $(seq 100); do kill -0 $c 2>/dev/null || break; sleep 0.1; done\n"
        "kill -0 $c 2>/dev/null && { echo orphan; kill -9 $c; } || echo gone\n"
        "ls -a out | grep -c 'tmp-' || true");
    EXPECT_EQ(got, "gone\n0\n");
}

// ---- lint -------------------------------------------------------------------

TEST_F(CliTest, LintExitsOneListingEachProblemWithItsTimesAndSizes) {
    const std::string bad = write("bad.yaml",
                                  "settings: {duration: 1, fps: 10}\n"
                                  "objects:\n"
                                  "  - text: {text: Hello, position: [100, 100]}\n"
                                  "  - text: {text: World, position: [110, 104], show: [0.5, end]}\n");
    const Result r = run({"lint", bad, "--size", "1280x720", "--size", "640x480"});
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_NE(r.out.find(bad + ":3:5: lint: text over text: the text overlaps the text drawn at " + bad + ":4:5"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("(t = 0.5–0.9 s, in the end hold) [1280x720]"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("[640x480]"), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("2 layout problems"), std::string::npos) << r.err;

    const std::string clean = write("clean.yaml",
                                    "settings: {duration: 1}\nobjects:\n"
                                    "  - text: {text: Hello, position: [100, 100]}\n");
    const Result ok = run({"lint", clean});
    EXPECT_EQ(ok.code, 0) << ok.out;
    EXPECT_EQ(ok.out, "");
    EXPECT_NE(ok.err.find("lint clean"), std::string::npos);
    EXPECT_EQ(run({"lint", clean, "--every", "0"}).code, 2);
}

// ---- sheet ------------------------------------------------------------------

TEST_F(CliTest, SheetPutsImagesAndScenesInOneCaptionedGrid) {
    const std::string scene = write("tiny.yaml", kTinyScene);  // 64x48, 0.5 s
    ASSERT_EQ(run({"still", scene, "--time", "0", "-o", path("a.png")}).code, 0);
    const Result r = run({"sheet", path("a.png"), scene, scene + "@end", "-o", path("sheet.png"), "--columns", "2",
                          "--cell-width", "64"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("3 pictures"), std::string::npos) << r.err;
    const cgem::ImageRGBA8 sheet = cgem::imageio::readImage(path("sheet.png"));
    EXPECT_EQ(sheet.width(), 24 + 2 * (64 + 24));
    // The first cell is the still, scaled 1:1 (64 wide already): the same pixels.
    const cgem::ImageRGBA8 still = cgem::imageio::readImage(path("a.png"));
    int differing = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) differing += !(sheet.at(24 + x, 24 + y) == still.at(x, y));
    EXPECT_LT(differing, 64 * 48 / 20) << "the first cell should be the still itself";
    EXPECT_EQ(tmp_.entries(), (std::vector<std::string>{"a.png", "sheet.png", "tiny.yaml"}));

    const Result missing = run({"sheet", path("nope.png"), "-o", path("s2.png")});
    EXPECT_NE(missing.code, 0);
    EXPECT_FALSE(fs::exists(path("s2.png")));
    EXPECT_EQ(run({"sheet", scene + "@9", "-o", path("s3.png")}).code, 2);  // past the end
}
