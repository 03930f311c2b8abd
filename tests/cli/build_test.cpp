// cgem build, end to end through the installed-like binary: what it renders,
// what it skips and why, the manifest, --check, and a restored cache; and its
// parts on their own: the gallery page's markup and the job runner's -j.
#include "build/gallery.hpp"
#include "build/job_runner.hpp"
#include "build/manifest.hpp"
#include "build/sha256.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "support/files.hpp"
#include "support/process_run.hpp"
#include "support/temp_dir.hpp"
#include "video_test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <tuple>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

using BuildRun = cgem::test::ShellResult;  // out: stdout and stderr together
using cgem::test::readText;
using cgem::test::runShell;
using cgem::test::shellStatus;
using cgem::test::TempDir;
using cgem::test::writeText;

std::string sceneText(const std::string& color, const std::string& output = "") {
    return "cgem: 1\nsettings: {size: [64, 48], fps: 10, duration: 0.5" +
           (output.empty() ? std::string() : ", output: " + output) +
           "}\n"
           "values:\n"
           "  theta: {track: [[0, 0], [0.5, 90deg]]}\n"
           "  Rv: {rotate: [1, 0, 0], axis: [0, 0, 1], angle: theta}\n"
           "camera: {orbit: {azimuth: 20deg, elevation: 20deg, distance: 5}}\n"
           "objects:\n"
           "  - arrow: {to: Rv, color: " +
           color + ", radius: 0.06}\n";
}

class Build : public cgem::test::TempDirTest {
protected:
    void SetUp() override {
        fs::create_directories(dir_ / "scenes");
        write("scenes/spin.yaml", sceneText("red"));
        write("scenes/turn.yaml", sceneText("blue"));
        write("scenes/figure-still.yaml", sceneText("green"));
    }
    BuildRun build(const std::string& args = "", const fs::path& in = {}) {
        const fs::path where = in.empty() ? dir_ : in;
        const std::string jobs = args.find("-j ") == std::string::npos ? " -j 2" : "";  // two unless the test says
        return runShell("cd '" + where.string() + "' && " + CGEM_BINARY + " build" + jobs + " " + args + " 2>&1");
    }
    // "render" or "unchanged" for each output the build listed.
    static std::map<std::string, std::string> verdicts(const std::string& log) {
        std::map<std::string, std::string> v;
        std::regex line(R"((render|unchanged) +(\S+))");
        for (auto it = std::sregex_iterator(log.begin(), log.end(), line); it != std::sregex_iterator(); ++it)
            v[(*it)[2]] = (*it)[1];
        return v;
    }
    std::string bytesOf(const std::string& name) const { return readText(dir_ / name); }
};

// What the build makes of the three scenes (the page, index.html, is listed apart).
const std::set<std::string> kAll = {"contact-sheet.png", "figures/figure-still.png",
                                    "posters/spin.png",  "posters/turn.png",
                                    "spin.mp4",          "spin.webm",
                                    "turn.mp4",          "turn.webm"};

TEST_F(Build, RendersEverythingOnceThenNothing) {
    const BuildRun first = build();
    ASSERT_EQ(first.code, 0) << first.out;
    std::map<std::string, std::string> v = verdicts(first.out);
    for (const std::string& name : kAll) EXPECT_EQ(v[name], "render") << name << "\n" << first.out;
    const std::string manifestBefore = bytesOf("out/manifest.json");

    const BuildRun second = build();
    ASSERT_EQ(second.code, 0) << second.out;
    v = verdicts(second.out);
    EXPECT_EQ(v.size(), kAll.size() + 1) << second.out;  // and the page
    EXPECT_EQ(v["index.html"], "unchanged") << second.out;
    for (const std::string& name : kAll) EXPECT_EQ(v[name], "unchanged") << name << "\n" << second.out;
    EXPECT_NE(second.out.find("0 rendered, 8 unchanged"), std::string::npos) << second.out;
    EXPECT_EQ(bytesOf("out/manifest.json"), manifestBefore);

    // A comment or a change of layout is not a change of the pictures.
    write("scenes/spin.yaml", "# the same scene, written out differently\n" + sceneText("red") + "\n\n");
    const BuildRun third = build();
    EXPECT_NE(third.out.find("0 rendered, 8 unchanged"), std::string::npos) << third.out;
}

TEST_F(Build, ManifestDescribesEveryFile) {
    ASSERT_EQ(build().code, 0);
    const cgem::build::Manifest m = cgem::build::readManifest(dir_ / "out/manifest.json");
    std::set<std::string> paths;
    for (const auto& e : m.outputs) {
        paths.insert(e.path);
        const fs::path file = dir_ / "out" / e.path;
        ASSERT_TRUE(fs::exists(file)) << e.path;
        EXPECT_EQ(e.bytes, static_cast<std::int64_t>(fs::file_size(file))) << e.path;
        EXPECT_EQ(e.sha256, cgem::build::sha256OfFile(file)) << e.path;
        EXPECT_EQ(e.key.size(), 64u);
        EXPECT_FALSE(e.keyParts.empty());
    }
    std::set<std::string> expected = kAll;
    expected.insert("index.html");
    EXPECT_EQ(paths, expected);
    // In path order, and the videos say what they are.
    for (std::size_t i = 1; i < m.outputs.size(); ++i) EXPECT_LT(m.outputs[i - 1].path, m.outputs[i].path);
    const cgem::build::ManifestEntry* spin = m.find("spin.mp4");
    ASSERT_NE(spin, nullptr);
    EXPECT_EQ(spin->kind, "video");
    EXPECT_EQ(spin->codec, "h264");
    EXPECT_EQ(spin->scene, "../scenes/spin.yaml");
    EXPECT_EQ(spin->width, 64);
    EXPECT_EQ(spin->fps, 10);
    EXPECT_EQ(spin->frames, 5);
    EXPECT_DOUBLE_EQ(spin->durationSec, 0.5);
    EXPECT_EQ(m.find("figures/figure-still.png")->kind, "figure");
    EXPECT_EQ(m.find("contact-sheet.png")->kind, "sheet");
    EXPECT_GT(m.find("contact-sheet.png")->width, 0);
}

TEST_F(Build, EditingOneSceneRendersThatSceneAndTheSheet) {
    ASSERT_EQ(build().code, 0);
    const std::string turnBefore = bytesOf("out/turn.mp4");
    write("scenes/spin.yaml", sceneText("orange"));
    const BuildRun r = build();
    ASSERT_EQ(r.code, 0) << r.out;
    std::map<std::string, std::string> v = verdicts(r.out);
    EXPECT_EQ(v["spin.mp4"], "render");
    EXPECT_NE(r.out.find("spin.mp4 (scene changed)"), std::string::npos) << r.out;
    EXPECT_EQ(v["contact-sheet.png"], "render");  // it shows spin's middle frame
    EXPECT_EQ(v["turn.mp4"], "unchanged");
    EXPECT_EQ(v["figures/figure-still.png"], "unchanged");
    EXPECT_EQ(bytesOf("out/turn.mp4"), turnBefore);
}

// The figures are drawn by one `still` of the scenes that need it, and so are
// the posters: a figure or poster whose scene did not change is not drawn
// (not even rewritten), and each is the still of its scene alone.
TEST_F(Build, FiguresAndPostersAreDrawnTogetherButOnlyWhereTheyChanged) {
    write("scenes/figure-other.yaml", sceneText("purple"));
    ASSERT_EQ(build().code, 0);
    const auto otherTime = fs::last_write_time(dir_ / "out/figures/figure-other.png");
    const auto turnPosterTime = fs::last_write_time(dir_ / "out/posters/turn.png");
    write("scenes/figure-still.yaml", sceneText("orange"));
    write("scenes/spin.yaml", sceneText("orange"));
    const BuildRun r = build();
    ASSERT_EQ(r.code, 0) << r.out;
    std::map<std::string, std::string> v = verdicts(r.out);
    EXPECT_EQ(v["figures/figure-still.png"], "render") << r.out;
    EXPECT_EQ(v["figures/figure-other.png"], "unchanged") << r.out;
    EXPECT_EQ(v["posters/spin.png"], "render") << r.out;
    EXPECT_EQ(v["posters/turn.png"], "unchanged") << r.out;
    EXPECT_EQ(fs::last_write_time(dir_ / "out/figures/figure-other.png"), otherTime);
    EXPECT_EQ(fs::last_write_time(dir_ / "out/posters/turn.png"), turnPosterTime);
    // The figure as `still --aa msaa` draws it, and the poster as `still --time` of the middle frame.
    const std::string cgem = CGEM_BINARY, d = dir_.string();
    ASSERT_EQ(
        shellStatus(cgem + " still '" + d + "/scenes/figure-still.yaml' --aa msaa -o '" + d + "/f.png' 2>/dev/null"),
        0);
    EXPECT_EQ(bytesOf("f.png"), bytesOf("out/figures/figure-still.png"));
    const cgem::build::Manifest m = cgem::build::readManifest(dir_ / "out/manifest.json");
    ASSERT_NE(m.find("spin.mp4"), nullptr);
    char middle[40];
    std::snprintf(middle, sizeof middle, "%.17g",
                  static_cast<double>(m.find("spin.mp4")->frames / 2) / m.find("spin.mp4")->fps);
    ASSERT_EQ(shellStatus(cgem + " still '" + d + "/scenes/spin.yaml' --time " + middle + " -o '" + d +
                          "/p.png' 2>/dev/null"),
              0);
    EXPECT_EQ(bytesOf("p.png"), bytesOf("out/posters/spin.png"));
    EXPECT_EQ(build("--check").code, 0);
}

TEST_F(Build, ChangingOneOutputsCodecRendersOnlyThatOutput) {
    write("scenes/spin.yaml", sceneText("red", "[out/spin.mp4, out/spin.avi]"));
    ASSERT_EQ(build().code, 0);
    const std::string mp4Before = bytesOf("out/spin.mp4");
    const auto mp4Time = fs::last_write_time(dir_ / "out/spin.mp4");
    write("scenes/spin.yaml", sceneText("red", "[out/spin.mp4, \"divx:out/spin.avi\"]"));
    const BuildRun r = build();
    ASSERT_EQ(r.code, 0) << r.out;
    std::map<std::string, std::string> v = verdicts(r.out);
    EXPECT_EQ(v["spin.avi"], "render") << r.out;
    EXPECT_EQ(v["spin.mp4"], "unchanged") << r.out;
    EXPECT_EQ(v["turn.mp4"], "unchanged") << r.out;
    EXPECT_EQ(fs::last_write_time(dir_ / "out/spin.mp4"), mp4Time);  // not even rewritten
    EXPECT_EQ(bytesOf("out/spin.mp4"), mp4Before);
    EXPECT_EQ(cgem::build::readManifest(dir_ / "out/manifest.json").find("spin.avi")->codec, "divx");
}

TEST_F(Build, CheckFindsChangedAndMissingFiles) {
    ASSERT_EQ(build().code, 0);
    BuildRun ok = build("--check");
    EXPECT_EQ(ok.code, 0) << ok.out;
    EXPECT_NE(ok.out.find("9 files match"), std::string::npos) << ok.out;  // and the page
    // A missing file alone fails the check, and is counted.
    const fs::path poster = dir_ / "out/posters/spin.png", aside = dir_ / "spin.png.aside";
    fs::rename(poster, aside);
    const BuildRun missing = build("--check");
    EXPECT_EQ(missing.code, 1) << missing.out;
    EXPECT_NE(missing.out.find("missing: posters/spin.png"), std::string::npos) << missing.out;
    EXPECT_NE(missing.out.find("build --check: 1 of 9 files do not match"), std::string::npos) << missing.out;
    EXPECT_EQ(missing.out.find("files match"), std::string::npos) << missing.out;
    fs::rename(aside, poster);
    EXPECT_EQ(build("--check").code, 0);
    {
        std::fstream f(dir_ / "out/turn.mp4", std::ios::in | std::ios::out | std::ios::binary);
        f.seekg(100);
        char c = 0;
        f.read(&c, 1);
        f.seekp(100);
        c = static_cast<char>(c ^ 1);  // one bit
        f.write(&c, 1);
    }
    fs::remove(dir_ / "out/figures/figure-still.png");
    const BuildRun bad = build("--check");
    EXPECT_EQ(bad.code, 1) << bad.out;
    EXPECT_NE(bad.out.find("differs: turn.mp4"), std::string::npos) << bad.out;
    EXPECT_NE(bad.out.find("missing: figures/figure-still.png"), std::string::npos) << bad.out;
    EXPECT_EQ(bad.out.find("spin.mp4"), std::string::npos) << bad.out;
    // And a build puts back exactly those two, saying why.
    const BuildRun again = build();
    EXPECT_NE(again.out.find("turn.mp4 (file differs from the manifest)"), std::string::npos) << again.out;
    EXPECT_NE(again.out.find("figure-still.png (file missing)"), std::string::npos) << again.out;
    EXPECT_EQ(verdicts(again.out)["spin.mp4"], "unchanged");
    EXPECT_EQ(build("--check").code, 0);
}

TEST_F(Build, ARestoredCacheElsewhereIsUsed) {
    ASSERT_EQ(build().code, 0);
    // A fresh checkout somewhere else with out/ restored from a cache: new
    // paths and new file times, the same contents.
    const fs::path elsewhere = dir_ / "ci-checkout";
    fs::create_directories(elsewhere);
    fs::copy(dir_ / "scenes", elsewhere / "scenes", fs::copy_options::recursive);
    fs::copy(dir_ / "out", elsewhere / "out", fs::copy_options::recursive);
    for (const auto& e : fs::recursive_directory_iterator(elsewhere))
        fs::last_write_time(e.path(), fs::file_time_type::clock::now());
    const BuildRun r = build("", elsewhere);
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("0 rendered, 8 unchanged"), std::string::npos) << r.out;
}

TEST_F(Build, CaptionsGoBesideTheVideoAndIntoTheManifest) {
    std::string scene = sceneText("red", "[out/c.mp4, out/c.gif]");
    scene += "captions:\n  - {at: [0, 0.2], text: \"first\"}\n  - {at: [0.3, 0.5], text: \"at ${theta:deg}\"}\n";
    scene += "alt: \"A red arrow turning a quarter turn\"\n";
    write("scenes/spin.yaml", scene);
    const BuildRun r = build();
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(
        bytesOf("out/c.vtt"),
        "WEBVTT\n\n1\n00:00:00.000 --> 00:00:00.200\nfirst\n\n2\n00:00:00.300 --> 00:00:00.500\nat 58.3°\n");  // theta
                                                                                                               // eases:
                                                                                                               // 90° x
                                                                                                               // smoothstep(0.6)
    const cgem::build::Manifest m = cgem::build::readManifest(dir_ / "out/manifest.json");
    const cgem::build::ManifestEntry* vtt = m.find("c.vtt");
    ASSERT_NE(vtt, nullptr);
    EXPECT_EQ(vtt->kind, "captions");
    EXPECT_EQ(vtt->codec, "webvtt");
    EXPECT_EQ(vtt->frames, 2);
    EXPECT_EQ(m.find("c.mp4")->alt, "A red arrow turning a quarter turn");
    EXPECT_FALSE(fs::exists(dir_ / "out/c.gif.vtt"));
    // A lost captions file is made again, and only it is reported.
    fs::remove(dir_ / "out/c.vtt");
    const BuildRun again = build();
    EXPECT_NE(again.out.find("c.vtt (file missing)"), std::string::npos) << again.out;
    EXPECT_EQ(verdicts(again.out)["c.mp4"], "unchanged") << again.out;
    EXPECT_EQ(build("--check").code, 0);
}

TEST_F(Build, ForceRendersEverything) {
    ASSERT_EQ(build().code, 0);
    const BuildRun r = build("--force");
    EXPECT_NE(r.out.find("8 rendered, 0 unchanged"), std::string::npos) << r.out;
}

TEST_F(Build, ABrokenSceneStopsTheBuildBeforeAnyRender) {
    write("scenes/turn.yaml", "cgem: 1\nsettings: {size: [64, 48], fps: 10, duration: 0.5}\nobjects:\n  - arow: {}\n");
    const BuildRun r = build();
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("turn.yaml:4:"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir_ / "out/spin.mp4"));
    EXPECT_FALSE(fs::exists(dir_ / "out/manifest.json"));
}

TEST_F(Build, AFailedRenderKeepsTheRestAndSaysSo) {
    ASSERT_EQ(build().code, 0);
    // Loads fine, fails to render: a size the codec refuses.
    write("scenes/turn.yaml", sceneText("blue", "[out/turn.avi]")
                                  .replace(sceneText("blue", "[out/turn.avi]").find("[64, 48]"), 8, "[66, 48]"));
    write("scenes/spin.yaml", sceneText("orange"));
    const BuildRun r = build();
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_NE(r.out.find("multiples of 4"), std::string::npos) << r.out;
    const cgem::build::Manifest m = cgem::build::readManifest(dir_ / "out/manifest.json");
    ASSERT_NE(m.find("spin.mp4"), nullptr);
    EXPECT_EQ(m.find("spin.mp4")->sha256, cgem::build::sha256OfFile(dir_ / "out/spin.mp4"));  // the new one
    EXPECT_EQ(m.find("turn.avi"), nullptr);
    EXPECT_EQ(build("--check").code, 0);  // what the manifest lists is what is there
}

}  // namespace

namespace {

// render --progress json: every stderr line that starts with '{' is one JSON
// object; the last says done, with frame == frames.
// One scene that fails to render stops none of the others' outputs: with
// one job at a time the failing render runs first (the longest), and the
// other scene's video, every poster and the figure are still made. The
// sheet, which draws every scene, waits for a build with no failure.
TEST_F(Build, AFailedRenderStopsNoOtherScenesOutputs) {
    std::string turn = sceneText("blue", "[out/turn.avi]");
    turn.replace(turn.find("[64, 48]"), 8, "[66, 48]");
    turn.replace(turn.find("duration: 0.5"), 13, "duration: 0.9");  // more frames: it runs first
    write("scenes/turn.yaml", turn);
    const BuildRun r = build("-j 1");
    EXPECT_EQ(r.code, 1) << r.out;
    for (const char* made : {"out/spin.mp4", "out/spin.webm", "out/posters/spin.png", "out/posters/turn.png",
                             "out/figures/figure-still.png"})
        EXPECT_TRUE(fs::exists(dir_ / made)) << made << "\n" << r.out;
    EXPECT_FALSE(fs::exists(dir_ / "out/turn.avi"));
    EXPECT_FALSE(fs::exists(dir_ / "out/contact-sheet.png"));
    EXPECT_NE(r.out.find("not made  turn.avi (its render failed)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("not made  contact-sheet.png (not started"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("2 not made"), std::string::npos) << r.out;
    EXPECT_EQ(build("--check").code, 0) << "what the manifest lists is what is there";
}

// A render killed with SIGKILL (no handler runs) leaves its temporary;
// --check reports it and the next build removes it. A temporary another
// process is still writing (here: this test, holding one) is neither.
TEST_F(Build, TemporariesAKilledRenderLeftAreReportedThenRemoved) {
    ASSERT_EQ(build().code, 0);
    std::string longer = sceneText("red");
    longer.replace(longer.find("duration: 0.5"), 13, "duration: 600");
    write("scenes/long.yaml", longer);
    const std::string kill =
        "cd '" + dir_.string() + "' && { " + CGEM_BINARY +
        " render scenes/long.yaml -o out/spin.mp4 2>/dev/null & pid=$!; "
        "for i in $(seq 200); do ls -a out | grep -q '^[.]spin[.]tmp-' && break; sleep 0.05; done; "
        "kill -9 $pid; wait $pid 2>/dev/null; touch -d '1 minute ago' out/.spin.tmp-*; }";
    ASSERT_EQ(shellStatus(kill), 0);
    fs::remove(dir_ / "scenes/long.yaml");
    std::vector<fs::path> left;
    for (const auto& e : fs::directory_iterator(dir_ / "out"))
        if (e.path().filename().string().rfind(".spin.tmp-", 0) == 0) left.push_back(e.path());
    ASSERT_EQ(left.size(), 1u) << "the killed render left its temporary";
    const std::string name = left[0].filename().string();

    cgem::AtomicOutputPath live(dir_ / "out/turn.mp4");  // a render in progress
    const std::string liveName = live.tempPath().filename().string();
    struct timespec old[2] = {{0, 0}, {0, 0}};
    ASSERT_EQ(::futimens(live.fd(), old), 0);  // as old as can be: only its lock says it is in use

    // One in a subfolder of the output too (a poster's), as a killed still leaves it.
    const fs::path poster = dir_ / "out/posters" / cgem::temporaryName("spin", cgem::unpredictableTag(), ".png");
    writeText(poster, "half a picture");
    ASSERT_EQ(::utimensat(AT_FDCWD, poster.c_str(), old, 0), 0);

    const BuildRun check = build("--check");
    EXPECT_EQ(check.code, 1) << check.out;
    EXPECT_NE(check.out.find("stale temporary: " + name), std::string::npos) << check.out;
    EXPECT_NE(check.out.find("stale temporary: posters/" + poster.filename().string()), std::string::npos) << check.out;
    EXPECT_EQ(check.out.find(liveName), std::string::npos) << check.out;

    const BuildRun r = build();
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("removed   " + name), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(left[0]));
    EXPECT_FALSE(fs::exists(poster));
    EXPECT_TRUE(fs::exists(live.tempPath())) << "a temporary still being written is left alone";
    EXPECT_EQ(build("--check").code, 0);
}

// The manifest and the page are UTF-8: a scene whose file name is not is
// refused before anything renders, naming it (the manifest once lost such
// names, so --check then said the files it had just made were missing).
TEST_F(Build, ASceneNameThatIsNotUtf8IsRefusedBeforeAnyRender) {
    fs::copy_file(dir_ / "scenes/spin.yaml", dir_ / "scenes/bad\xffname.yaml");
    const BuildRun r = build();
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("bad\xffname.mp4 is not a UTF-8 name"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir_ / "out/spin.mp4"));
    EXPECT_FALSE(fs::exists(dir_ / "out/manifest.json"));
}

// --fps and --size reach every job and every key: `still` (the posters)
// was handed --fps it refuses, so every build with --fps failed; and a
// key without the frame options would serve the old video after a change.
TEST_F(Build, FrameOptionsReachEveryJobAndChangeTheKeys) {
    const BuildRun first = build("--fps 12");
    ASSERT_EQ(first.code, 0) << first.out;
    const auto decoded = cgem::encode::test::decodeVideo(dir_ / "out/spin.mp4");
    EXPECT_EQ(decoded.avgFrameRate.num, 12 * decoded.avgFrameRate.den);
    EXPECT_EQ(decoded.frames.size(), 6u);  // 0.5 s at 12 fps
    EXPECT_TRUE(fs::exists(dir_ / "out/posters/spin.png"));

    const BuildRun same = build("--fps 12");
    EXPECT_NE(same.out.find("0 rendered, 8 unchanged"), std::string::npos) << same.out;

    const BuildRun fps = build("--fps 20");
    ASSERT_EQ(fps.code, 0) << fps.out;
    std::map<std::string, std::string> v = verdicts(fps.out);
    for (const char* video : {"spin.mp4", "spin.webm", "turn.mp4", "posters/spin.png"})
        EXPECT_EQ(v[video], "render") << video;
    EXPECT_EQ(v["figures/figure-still.png"], "unchanged") << fps.out;  // a figure has no frame rate
    EXPECT_EQ(cgem::encode::test::decodeVideo(dir_ / "out/spin.mp4").frames.size(), 10u);
    EXPECT_EQ(cgem::build::readManifest(dir_ / "out/manifest.json").find("spin.mp4")->fps, 20);

    const BuildRun size = build("--fps 20 --size 96x64");
    ASSERT_EQ(size.code, 0) << size.out;
    EXPECT_EQ(verdicts(size.out)["spin.mp4"], "render") << size.out;
    EXPECT_EQ(cgem::encode::test::decodeVideo(dir_ / "out/spin.mp4").width, 96);
    EXPECT_EQ(build("--check").code, 0);
}

// One build at a time into a folder: a build waits while another holds the
// folder's lock (here the test holds it), and says so.
TEST_F(Build, ABuildWaitsForAnotherIntoTheSameFolder) {
    fs::create_directories(dir_ / "out");
    const std::string script =
        "cd '" + dir_.string() +
        "' || exit; exec 9>out/.cgem-build.lock; flock 9 || exit; "
        "{ " +
        std::string(CGEM_BINARY) +
        " build scenes/spin.yaml -j 2 >log.txt 2>&1 9>&-; "
        "echo $? >rc.txt; } & sleep 2; "
        "if [ -e rc.txt ]; then echo early; fi; grep -c 'waiting for another cgem build' log.txt; "
        "flock -u 9; exec 9>&-; wait; cat rc.txt";
    const std::string got = runShell("bash -c \"" + script + "\"").out;
    EXPECT_EQ(got, "1\n0\n") << bytesOf("log.txt");
    EXPECT_EQ(build("--check").code, 0);
}

// Two builds of one scene at two sizes at once: whichever ends last, the
// manifest describes the files that are there.
TEST_F(Build, TwoBuildsAtOnceLeaveAManifestThatMatchesTheFiles) {
    fs::remove(dir_ / "scenes/turn.yaml");
    fs::remove(dir_ / "scenes/figure-still.yaml");
    const std::string cgem = CGEM_BINARY;
    const std::string script = "cd '" + dir_.string() + "' && { " + cgem + " build --size 160x120 >a.txt 2>&1 & " +
                               cgem + " build --size 320x240 >b.txt 2>&1 & wait; }";
    ASSERT_EQ(shellStatus("bash -c \"" + script + "\""), 0);
    const BuildRun check = build("--check");
    EXPECT_EQ(check.code, 0) << check.out << bytesOf("a.txt") << bytesOf("b.txt");
    const cgem::build::Manifest m = cgem::build::readManifest(dir_ / "out/manifest.json");
    const auto* e = m.find("spin.mp4");
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(cgem::encode::test::decodeVideo(dir_ / "out/spin.mp4").width, e->width);
    EXPECT_EQ(
        build("--size " + std::to_string(e->width) + "x" + std::to_string(e->height)).out.find("render    spin.mp4"),
        std::string::npos);
}

// The manifest is input: a path that leaves the folder, names another host
// or a FIFO is refused, never hashed, opened or linked.
TEST_F(Build, AManifestNamingFilesOutsideTheFolderIsRefused) {
    ASSERT_EQ(build("scenes/spin.yaml").code, 0);
    const std::string good = bytesOf("out/manifest.json");
    for (const char* hostile :
         {"../scenes/spin.yaml", "/etc/passwd", "//evil.example/x.mp4", "a/./b.mp4", "x\u0001.mp4"}) {
        SCOPED_TRACE(hostile);
        std::string text = good;
        const std::string from = "\"path\": \"spin.mp4\"";
        ASSERT_NE(text.find(from), std::string::npos);
        nlohmann::json name = std::string(hostile);
        text.replace(text.find(from), from.size(), "\"path\": " + name.dump());
        write("out/manifest.json", text);
        const BuildRun check = build("--check");
        EXPECT_EQ(check.code, 2) << check.out;
        EXPECT_NE(check.out.find("is not a file inside"), std::string::npos) << check.out;
        EXPECT_EQ(check.out.find("root:"), std::string::npos) << check.out;
        const BuildRun again = build("scenes/spin.yaml");
        EXPECT_EQ(again.code, 2) << again.out;
    }
    // A FIFO, and a link, where a listed file should be: reported, not read (a FIFO would hang).
    write("out/manifest.json", good);
    fs::remove(dir_ / "out/spin.mp4");
    ASSERT_EQ(::mkfifo((dir_ / "out/spin.mp4").c_str(), 0644), 0);
    const std::string timed =
        "cd '" + dir_.string() + "' && timeout 20 " + std::string(CGEM_BINARY) + " build --check 2>&1";
    const BuildRun withFifo = runShell(timed);
    EXPECT_EQ(withFifo.code, 1) << withFifo.out;
    EXPECT_NE(withFifo.out.find("not a regular file: spin.mp4"), std::string::npos) << withFifo.out;
    fs::remove(dir_ / "out/spin.mp4");
    fs::create_symlink(dir_ / "scenes/spin.yaml", dir_ / "out/spin.mp4");
    const BuildRun linked = build("--check");
    EXPECT_NE(linked.out.find("not a regular file: spin.mp4"), std::string::npos) << linked.out;
    // A build replaces what is not a regular file with the video (the link itself, not its target).
    const BuildRun rebuilt = build("scenes/spin.yaml");
    EXPECT_NE(rebuilt.out.find("spin.mp4 (not a regular file)"), std::string::npos) << rebuilt.out;
    EXPECT_EQ(bytesOf("scenes/spin.yaml"), sceneText("red"));
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir_ / "out/spin.mp4")));
    EXPECT_EQ(build("--check").code, 0);
}

// Every link on the page is to a file beside it ("./..."), whatever the manifest says.
TEST_F(Build, ThePagesLinksAreAllBesideIt) {
    ASSERT_EQ(build().code, 0);
    const std::string html = bytesOf("out/index.html");
    std::regex attr(R"re((src|href|poster)="([^"]*)")re");
    int links = 0;
    for (auto it = std::sregex_iterator(html.begin(), html.end(), attr); it != std::sregex_iterator(); ++it) {
        const std::string target = (*it)[2];
        if (target.rfind("#", 0) == 0 || target.rfind("data:", 0) == 0) continue;
        EXPECT_EQ(target.rfind("./", 0), 0u) << target;
        ++links;
    }
    EXPECT_GT(links, 10);
}

// A scene whose output moved: the old entry goes from the manifest (the
// page no longer plays it, --check no longer asks for it).
TEST_F(Build, AnOutputAScenesNoLongerMakesLeavesTheManifest) {
    write("scenes/spin.yaml", sceneText("red", "[out/spin.mp4]"));
    ASSERT_EQ(build().code, 0);
    write("scenes/spin.yaml", sceneText("red", "[out/spun.mp4]"));
    const BuildRun moved = build();
    ASSERT_EQ(moved.code, 0) << moved.out;
    EXPECT_NE(moved.out.find("dropped   spin.mp4 (../scenes/spin.yaml no longer makes it)"), std::string::npos)
        << moved.out;
    const cgem::build::Manifest m = cgem::build::readManifest(dir_ / "out/manifest.json");
    EXPECT_EQ(m.find("spin.mp4"), nullptr);
    EXPECT_NE(m.find("spun.mp4"), nullptr);
    EXPECT_NE(m.find("turn.mp4"), nullptr);  // other scenes' entries stay
    EXPECT_EQ(bytesOf("out/index.html").find("spin.mp4"), std::string::npos);
    fs::remove(dir_ / "out/spin.mp4");
    EXPECT_EQ(build("--check").code, 0);
    // A build of one scene keeps the others' entries, as before.
    ASSERT_EQ(build("scenes/turn.yaml").code, 0);
    EXPECT_NE(cgem::build::readManifest(dir_ / "out/manifest.json").find("spun.mp4"), nullptr);
}

// A symlinked out/posters (or figures) would have the stills written
// through it into another folder: refused, nothing there touched.
TEST_F(Build, ALinkedSubfolderOfTheOutputIsRefused) {
    fs::create_directories(dir_ / "elsewhere");
    write("elsewhere/spin.png", "someone's file");
    fs::create_directories(dir_ / "out");
    fs::create_directory_symlink(dir_ / "elsewhere", dir_ / "out/posters");
    const BuildRun r = build();
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("out/posters is a symbolic link"), std::string::npos) << r.out;
    EXPECT_EQ(bytesOf("elsewhere/spin.png"), "someone's file");
}

// A scene may write only inside --out: what it writes is listed in the manifest.
TEST_F(Build, AnOutputOutsideTheFolderIsRefused) {
    write("scenes/spin.yaml", sceneText("red", "[elsewhere/spin.mp4]"));
    const BuildRun r = build();
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("cgem build writes inside out only; output elsewhere/spin.mp4 is not in it"),
              std::string::npos)
        << r.out;
}

TEST(ProgressJson, LinesParseAndTheLastSaysDone) {
    const TempDir dir("cgem-progress-json-");
    writeText(dir / "s.yaml", sceneText("red"));
    const BuildRun r = runShell("cd '" + dir.path().string() + "' && " + CGEM_BINARY +
                                " render s.yaml -o a.mp4 -o b.webm --progress json 2>&1 >/dev/null");
    const std::string& text = r.out;
    EXPECT_EQ(r.code, 0) << text;
    std::istringstream lines(text);
    std::string line;
    std::vector<nlohmann::json> objects;
    while (std::getline(lines, line))
        if (!line.empty() && line[0] == '{') objects.push_back(nlohmann::json::parse(line));
    ASSERT_FALSE(objects.empty()) << text;
    long long last = -1;
    for (const auto& o : objects) {
        EXPECT_EQ(o.at("frames").get<long long>(), 5);
        EXPECT_GE(o.at("frame").get<long long>(), last);
        last = o.at("frame").get<long long>();
        EXPECT_GE(o.at("fps").get<double>(), 0.0);
        EXPECT_GE(o.at("eta_s").get<double>(), 0.0);
        EXPECT_EQ(o.at("output").get<std::string>(), "a.mp4");
        EXPECT_EQ(o.at("outputs").size(), 2u);
    }
    EXPECT_TRUE(objects.back().value("done", false)) << text;
    EXPECT_EQ(objects.back().at("frame").get<long long>(), 5);
    EXPECT_EQ(text.find("frames in"), std::string::npos) << "the summary line is for people: " << text;
}

}  // namespace

namespace {

// ---- the gallery page --------------------------------------------------------

struct Tag {
    std::string name;
    std::map<std::string, std::string> attrs;  // values with their entities decoded
};

// The entity at s[i] ('&'), decoded, and its length; 0 when it is not one the page writes.
std::size_t entityAt(const std::string& s, std::size_t i, char& decoded) {
    static const std::pair<const char*, char> kEntities[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&#39;", '\''}};
    for (const auto& [text, c] : kEntities)
        if (s.compare(i, std::char_traits<char>::length(text), text) == 0) {
            decoded = c;
            return std::char_traits<char>::length(text);
        }
    return 0;
}

// The page's tags, read strictly: text holds no raw '<', '>' or bare '&';
// a tag is <name attr attr="value" ...> or </name>, each value double-quoted
// with no '<' or bare '&' in it (inline script and style are skipped). The
// first thing out of place fails the test, so a value that was not escaped
// (a '"' ending it early, a '<' in it) cannot go unseen.
std::vector<Tag> strictTags(const std::string& h) {
    std::vector<Tag> tags;
    auto isName = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-'; };
    std::size_t i = 0;
    auto fail = [&](const std::string& what) {
        ADD_FAILURE() << what << " at offset " << i << ": ..." << h.substr(i >= 60 ? i - 60 : 0, 120) << "...";
        return tags;
    };
    if (h.rfind("<!doctype html>", 0) != 0) return fail("no doctype");
    i = std::string("<!doctype html>").size();
    while (i < h.size()) {
        const char c = h[i];
        char decoded = 0;
        if (c == '&') {
            const std::size_t n = entityAt(h, i, decoded);
            if (n == 0) return fail("a bare '&' in text");
            i += n;
        } else if (c == '>') {
            return fail("a raw '>' in text");
        } else if (c != '<') {
            ++i;
        } else if (h.compare(i, 2, "</") == 0) {
            std::size_t j = i + 2;
            while (j < h.size() && isName(h[j])) ++j;
            if (j == i + 2 || j >= h.size() || h[j] != '>') return fail("a malformed end tag");
            i = j + 1;
        } else {
            Tag t;
            std::size_t j = i + 1;
            while (j < h.size() && isName(h[j])) t.name += h[j++];
            if (t.name.empty()) return fail("a raw '<' in text");
            for (;;) {
                while (j < h.size() && h[j] == ' ') ++j;
                if (j >= h.size()) return fail("an unfinished tag");
                if (h[j] == '>') break;
                std::string name;
                while (j < h.size() && isName(h[j])) name += h[j++];
                if (name.empty()) return fail("a stray character in <" + t.name + ">");
                std::string value;
                if (j < h.size() && h[j] == '=') {
                    if (++j >= h.size() || h[j] != '"') return fail("an unquoted value in <" + t.name + ">");
                    for (++j; j < h.size() && h[j] != '"'; ++j) {
                        if (h[j] == '<') return fail("a raw '<' in " + name + "=\"...\"");
                        if (h[j] == '&') {
                            const std::size_t n = entityAt(h, j, decoded);
                            if (n == 0) return fail("a bare '&' in " + name + "=\"...\"");
                            value += decoded;
                            j += n - 1;
                        } else {
                            value += h[j];
                        }
                    }
                    if (j >= h.size()) return fail("an unfinished value");
                    ++j;
                    if (j < h.size() && h[j] != ' ' && h[j] != '>') return fail("no space after " + name + "=\"...\"");
                }
                if (!t.attrs.emplace(name, value).second) return fail("two " + name + " in <" + t.name + ">");
            }
            i = j + 1;
            if (t.name == "script" || t.name == "style") {
                const std::size_t end = h.find("</" + t.name + ">", i);
                if (end == std::string::npos) return fail("no </" + t.name + ">");
                i = end;
            }
            tags.push_back(std::move(t));
        }
    }
    return tags;
}

// Whether some <name> has exactly these attribute values (decoded).
bool hasTag(const std::vector<Tag>& tags, const std::string& name, const std::map<std::string, std::string>& attrs) {
    return std::any_of(tags.begin(), tags.end(), [&](const Tag& t) {
        if (t.name != name) return false;
        for (const auto& [k, v] : attrs) {
            const auto it = t.attrs.find(k);
            if (it == t.attrs.end() || it->second != v) return false;
        }
        return true;
    });
}

TEST(Gallery, EveryAttributeAndTextIsEscaped) {
    // Every string the page writes carries the five characters that matter.
    const std::string x = "\"'<&>";
    const std::string pct = "%22%27%3C%26%3E";  // the same in a URL
    cgem::build::Gallery g;
    g.title = "Lesson " + x;
    cgem::build::GalleryVideo v;
    v.id = "spin" + x;
    v.title = "Spin " + x;
    v.alt = "A red arrow " + x;
    v.sources = {{"WebM", "spin" + x + ".webm"}, {"MP4", "spin" + x + ".mp4"}};
    v.poster = "posters/spin" + x + ".png";
    v.captions = "spin" + x + ".vtt";
    v.captionCount = 2;
    v.durationSec = 1.5;
    v.width = 64, v.height = 48;
    v.downloads = {{"MP4 " + x, "spin" + x + ".mp4"}};
    g.videos.push_back(v);
    g.figures.push_back({"figure" + x, "Figure " + x, "A green arrow " + x, "figures/figure" + x + ".png", 64, 48});
    g.figures.push_back({"untold" + x, "Untold " + x, "", "figures/untold" + x + ".png", 64, 48});  // alt: the title
    g.sheets.push_back({"sheet" + x, "Contact sheet " + x, "Every scene " + x, "contact-sheet" + x + ".png", 64, 48});
    g.sets.push_back({"AVI set " + x, "sets/avi" + x + ".zip"});
    const std::string html = cgem::build::galleryHtml(g);

    EXPECT_EQ(html.find(x), std::string::npos) << "written raw somewhere";
    const std::vector<Tag> tags = strictTags(html);
    ASSERT_FALSE(tags.empty());
    // Each value reads back as what was given (paths percent-encoded first,
    // and linked as files beside the page: "./PATH").
    EXPECT_TRUE(hasTag(tags, "figure", {{"id", "spin" + x + "-figure"}}));
    EXPECT_TRUE(hasTag(tags, "video",
                       {{"id", "spin" + x},
                        {"poster", "./posters/spin" + pct + ".png"},
                        {"aria-describedby", "spin" + x + "-alt"},
                        {"data-duration", "1.5"}}));
    EXPECT_TRUE(hasTag(tags, "source", {{"src", "./spin" + pct + ".webm"}, {"type", "video/webm"}}));
    EXPECT_TRUE(hasTag(tags, "source", {{"src", "./spin" + pct + ".mp4"}, {"type", "video/mp4"}}));
    EXPECT_TRUE(hasTag(tags, "track", {{"src", "./spin" + pct + ".vtt"}, {"data-cues", "2"}}));
    EXPECT_TRUE(hasTag(tags, "span", {{"id", "spin" + x + "-duration"}}));
    EXPECT_TRUE(hasTag(tags, "p", {{"id", "spin" + x + "-alt"}}));
    EXPECT_TRUE(hasTag(tags, "a", {{"href", "./spin" + pct + ".mp4"}, {"download", ""}}));
    EXPECT_TRUE(hasTag(tags, "a", {{"href", "./sets/avi" + pct + ".zip"}, {"download", ""}}));
    EXPECT_TRUE(hasTag(tags, "figure", {{"id", "figure" + x + "-figure"}}));
    EXPECT_TRUE(hasTag(tags, "a", {{"href", "./figures/figure" + pct + ".png"}}));
    EXPECT_TRUE(hasTag(tags, "img", {{"src", "./figures/figure" + pct + ".png"}, {"alt", "A green arrow " + x}}));
    EXPECT_TRUE(hasTag(tags, "img", {{"src", "./figures/untold" + pct + ".png"}, {"alt", "Untold " + x}}));
    EXPECT_TRUE(hasTag(tags, "img", {{"src", "./contact-sheet" + pct + ".png"}, {"alt", "Every scene " + x}}));
    // And the text: every title, alt and label, escaped.
    const std::string e = "&quot;&#39;&lt;&amp;&gt;";
    for (const std::string& text :
         {"<title>Lesson " + e + "</title>", "<h1>Lesson " + e + "</h1>", "<h3>Spin " + e + " ",
          ">A red arrow " + e + "</p>", ">MP4 " + e + "</a>", ">AVI set " + e + "</a>", "<h3>Figure " + e + "</h3>",
          "<p>A green arrow " + e + "</p>", "<h3>Untold " + e + "</h3>", "<p>Every scene " + e + "</p>"})
        EXPECT_NE(html.find(text), std::string::npos) << text;
}

// ---- the job runner -------------------------------------------------------------

// The most jobs that ran at once when `count` jobs ran with -j `parallel`:
// each marks itself running, waits, counts the marks, then unmarks itself
// before it exits (so a job started only after another ended never sees it).
int mostAtOnce(int parallel, int count) {
    const TempDir tmp("cgem-jobs-" + std::to_string(parallel) + "-");
    const fs::path& dir = tmp.path();
    fs::create_directories(dir / "running");
    const std::string script =
        "touch \"$1/running/$0\"; sleep 0.5; ls \"$1/running\" | wc -l > \"$1/seen.$0\"; rm \"$1/running/$0\"";
    std::vector<cgem::build::Job> jobs;
    for (int i = 0; i < count; ++i) jobs.push_back({{"/bin/sh", "-c", script, std::to_string(i), dir.string()}});
    int stop = -1, done = 0;
    const auto results = cgem::build::runJobs(
        jobs, parallel, cgem::build::AfterFailure::Stop,
        [&](std::size_t, const cgem::build::JobResult& r) {
            EXPECT_TRUE(r.ok()) << r.exitCode << " " << r.signal;
            ++done;
        },
        stop);
    EXPECT_EQ(stop, 0);
    EXPECT_EQ(done, count);
    int most = 0;
    for (int i = 0; i < count; ++i) {
        EXPECT_TRUE(results[static_cast<std::size_t>(i)].ok()) << "job " << i;
        std::ifstream seen(dir / ("seen." + std::to_string(i)));
        int n = 0;
        EXPECT_TRUE(seen >> n) << "job " << i << " did not run";
        most = std::max(most, n);
    }
    return most;
}

TEST(JobRunner, RunsAtMostNJobsAtOnce) {
    EXPECT_EQ(mostAtOnce(1, 3), 1);
    EXPECT_EQ(mostAtOnce(2, 5), 2);
    EXPECT_EQ(mostAtOnce(3, 4), 3);
}

}  // namespace

namespace {

// A failed job stops the rest only when asked to: build's jobs each make
// their own files, and one scene's failure used to leave every later job
// (other scenes' posters among them) unstarted.
std::vector<bool> startedAfterAFailure(cgem::build::AfterFailure afterFailure) {
    std::vector<cgem::build::Job> jobs = {{{"/bin/false"}}, {{"/bin/true"}}, {{"/bin/true"}}};
    int stop = -1;
    const auto results = cgem::build::runJobs(
        jobs, 1, afterFailure, [](std::size_t, const cgem::build::JobResult&) {}, stop);
    EXPECT_EQ(stop, 0);
    EXPECT_FALSE(results[0].ok());
    std::vector<bool> started;
    for (const auto& r : results) started.push_back(r.started);
    return started;
}

TEST(JobRunner, AFailureStopsTheRestOnlyWhenAskedTo) {
    EXPECT_EQ(startedAfterAFailure(cgem::build::AfterFailure::Stop), (std::vector<bool>{true, false, false}));
    EXPECT_EQ(startedAfterAFailure(cgem::build::AfterFailure::KeepGoing), (std::vector<bool>{true, true, true}));
}

}  // namespace

namespace {

// The manifest is input: whatever its numbers say, reading it gives a
// manifest or an InputError naming the entry and field, never a number
// converted out of its range (undefined behaviour) or another exception;
// what it reads it writes back the same.
TEST(Manifest, NumbersAndShapesThatAreNotAManifestsAreInputErrors) {
    const std::string entry = R"({"path": "a.mp4", "scene": "s.yaml", "kind": "video", "codec": "h264", "width": 64,
        "height": 48, "fps": 10, "frames": 5, "duration": 0.5, "bytes": 100, "sha256": "ab", "key": "cd"})";
    auto parse = [](const std::string& text) { return cgem::build::parseManifest(text, "m.json", "out"); };
    const cgem::build::Manifest m = parse(R"({"format": 1, "outputs": [)" + entry + "]}");
    ASSERT_EQ(m.outputs.size(), 1u);
    EXPECT_EQ(m.outputs[0].width, 64);
    EXPECT_EQ(cgem::build::manifestText(parse(cgem::build::manifestText(m))), cgem::build::manifestText(m));
    for (const auto& [from, to, why] : std::vector<std::tuple<std::string, std::string, std::string>>{
             {"\"width\": 64", "\"width\": 1e30", "outputs[0]: \"width\" is not a whole number"},
             {"\"width\": 64", "\"width\": 2.5", "outputs[0]: \"width\" is not a whole number"},
             {"\"width\": 64", "\"width\": 4294967296", "outputs[0]: \"width\" is out of range"},
             {"\"width\": 64", "\"width\": -4294967296", "outputs[0]: \"width\" is out of range"},
             {"\"bytes\": 100", "\"bytes\": 18446744073709551615", "outputs[0]: \"bytes\" is out of range"},
             {"\"fps\": 10", "\"fps\": \"10\"", "outputs[0]: \"fps\" is not a whole number"},
             {"\"duration\": 0.5", "\"duration\": []", "outputs[0]: \"duration\" has the wrong type"},
             {"\"frames\": 5, ", "", "outputs[0]: missing \"frames\""}}) {
        std::string bad = entry;
        bad.replace(bad.find(from), from.size(), to);
        try {
            parse(R"({"format": 1, "outputs": [)" + bad + "]}");
            ADD_FAILURE() << "accepted " << to;
        } catch (const cgem::InputError& e) {
            EXPECT_NE(std::string(e.what()).find("m.json: " + why), std::string::npos) << e.what();
        }
    }
    for (const std::string& bad :
         {std::string(R"({"format": "1", "outputs": []})"), std::string(R"({"format": 1.0, "outputs": []})"),
          std::string(R"({"outputs": []})"), std::string(R"({"format": 1, "outputs": [3]})"), std::string(R"([1])"),
          std::string("{\"format\": 1, \"outputs\": [], \"x\": \"\xff\"}"),
          std::string(R"({"format": 1, "outputs": [], "x": 961e638})"),  // found by fuzz_manifest
          R"({"format": 1, "outputs": [)" + entry + "," + entry + "]}"}) {
        EXPECT_THROW(parse(bad), cgem::InputError) << bad;
    }
}

}  // namespace
