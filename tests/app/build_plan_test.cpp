// cgem build's logic in process: what a build of given scenes would make,
// with which keys and by which jobs; which jobs run, with which arguments,
// once the manifest says what is there; and the manifest written after.
#include "app/build_plan.hpp"
#include "core/error.hpp"
#include "scene/load_yaml.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

using namespace cgem;
namespace fs = std::filesystem;

namespace {

const char* kAnimation = R"(cgem: 1
settings: {size: [64, 48], fps: 10, duration: 1}
values:
  theta: {track: [[0, 0], [1, 90deg]]}
objects:
  - arrow: {to: {rotate: [1, 0, 0], axis: [0, 0, 1], angle: theta}, color: blue}
captions:
  - {at: [0, 0.5], text: "It starts along x."}
alt: "A blue arrow turns."
)";

const char* kFigure = R"(cgem: 1
settings: {size: [80, 60], fps: 10, duration: 1}
objects:
  - arrow: {to: [1, 0, 0], color: red}
)";

app::SceneInput sceneInput(const std::string& path, const std::string& text) {
    return {path, text, scene::loadSceneString(text, path, [](const std::string&) {})};
}

app::BuildFingerprints prints(const std::string& program = "p1", const std::string& plugin = "i1") {
    return {{{"cgem", program}, {"libraries", "l1"}, {"fonts", "f1"}}, plugin};
}

app::BuildPlan plan(const std::vector<app::SceneInput>& scenes, const app::FrameOptions& fo = {},
                    const app::BuildFingerprints& p = prints()) {
    return app::planBuild(scenes, "out", "/bin/cgem-media", fo, p);
}

app::BuildPlan lesson(const app::FrameOptions& fo = {}, const app::BuildFingerprints& p = prints()) {
    return plan({sceneInput("scenes/turn.yaml", kAnimation), sceneInput("scenes/figure-1-arrow.yaml", kFigure)}, fo, p);
}

const app::PlannedOutput& output(const app::BuildPlan& p, const std::string& path) {
    for (const app::PlannedOutput& o : p.outputs)
        if (o.entry.path == path) return o;
    throw std::runtime_error("no output " + path);
}

std::vector<std::string> paths(const app::BuildPlan& p) {
    std::vector<std::string> out;
    for (const app::PlannedOutput& o : p.outputs) out.push_back(o.entry.path);
    return out;
}

std::string plannedError(const std::vector<app::SceneInput>& scenes) {
    try {
        plan(scenes);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

bool contains(const std::vector<std::string>& argv, const std::vector<std::string>& run) {
    return std::search(argv.begin(), argv.end(), run.begin(), run.end()) != argv.end();
}

TEST(BuildPlan, AnAnimationGetsItsVideosCaptionsAndPosterAFigureItsStill) {
    const app::BuildPlan p = lesson();
    EXPECT_EQ(paths(p), (std::vector<std::string>{"turn.mp4", "turn.vtt", "turn.webm", "posters/turn.png",
                                                  "figures/figure-1-arrow.png", "contact-sheet.png"}));
    const app::PlannedOutput& mp4 = output(p, "turn.mp4");
    EXPECT_EQ(mp4.entry.kind, "video");
    EXPECT_EQ(mp4.entry.codec, "h264");
    EXPECT_EQ(mp4.entry.scene, "../scenes/turn.yaml");  // relative to the manifest's folder
    EXPECT_EQ(mp4.entry.frames, 10);
    EXPECT_DOUBLE_EQ(mp4.entry.durationSec, 1.0);
    EXPECT_EQ(mp4.entry.alt, "A blue arrow turns.");
    EXPECT_EQ(output(p, "turn.webm").entry.codec, "vp9");
    // One render makes both videos and the captions beside them.
    EXPECT_EQ(output(p, "turn.webm").job, mp4.job);
    EXPECT_EQ(output(p, "turn.vtt").job, mp4.job);
    EXPECT_EQ(output(p, "turn.vtt").entry.frames, 1);  // one caption
    EXPECT_EQ(output(p, "turn.vtt").arguments, mp4.arguments);  // remade by rendering the video again
    EXPECT_EQ(p.jobs[mp4.job].argv, (std::vector<std::string>{"/bin/cgem-media", "render", "scenes/turn.yaml"}));
    EXPECT_EQ(mp4.arguments, (std::vector<std::string>{"-o", "h264:out/turn.mp4"}));
    // The poster is the middle frame, by the posters' still job.
    const app::PlannedOutput& poster = output(p, "posters/turn.png");
    EXPECT_EQ(poster.arguments, (std::vector<std::string>{"scenes/turn.yaml@0.5"}));
    EXPECT_TRUE(contains(p.jobs[poster.job].argv, {"still", "-o", "out/posters/"}));
    // The figure: a still with MSAA, its own job.
    const app::PlannedOutput& figure = output(p, "figures/figure-1-arrow.png");
    EXPECT_EQ(figure.entry.kind, "figure");
    EXPECT_TRUE(contains(p.jobs[figure.job].argv, {"still", "--aa", "msaa", "-o", "out/figures/"}));
    EXPECT_NE(figure.job, poster.job);
    // The sheet: every animation and figure, its own job.
    ASSERT_TRUE(p.sheetJob.has_value());
    EXPECT_EQ(output(p, "contact-sheet.png").job, *p.sheetJob);
    EXPECT_TRUE(contains(p.jobs[*p.sheetJob].argv, {"sheet", "scenes/turn.yaml", "out/figures/figure-1-arrow.png"}));
    EXPECT_EQ(p.jobs.size(), p.jobFrames.size());
}

// -q, --size and --fps are for the animations: their videos and posters
// change size, the figure keeps its print size.
TEST(BuildPlan, FrameOptionsSizeTheAnimationsNotTheFigures) {
    app::FrameOptions fo;
    fo.size = "128x96";
    fo.fps = 20;
    const app::BuildPlan p = lesson(fo);
    const app::PlannedOutput& mp4 = output(p, "turn.mp4");
    EXPECT_EQ(std::tuple(mp4.entry.width, mp4.entry.height, mp4.entry.fps), std::tuple(128, 96, 20));
    EXPECT_EQ(mp4.entry.frames, 20);
    EXPECT_TRUE(contains(p.jobs[mp4.job].argv, {"--size", "128x96", "--fps", "20"}));
    const app::PlannedOutput& poster = output(p, "posters/turn.png");
    EXPECT_TRUE(contains(p.jobs[poster.job].argv, {"--size", "128x96"}));
    EXPECT_FALSE(contains(p.jobs[poster.job].argv, {"--fps"}));  // a still's time is given
    const app::PlannedOutput& figure = output(p, "figures/figure-1-arrow.png");
    EXPECT_EQ(std::pair(figure.entry.width, figure.entry.height), std::pair(80, 60));
    EXPECT_FALSE(contains(p.jobs[figure.job].argv, {"--size"}));
}

// A key changes with what decides its file's bytes, and only then: the
// scene's pictures, the command, the program and libraries, the plugin
// (stills and the sheet); never a comment.
TEST(BuildPlan, KeysChangeWithWhatDecidesTheBytes) {
    const app::BuildPlan base = lesson();
    auto keysChanged = [&](const app::BuildPlan& other) {
        std::set<std::string> changed;
        for (const app::PlannedOutput& o : other.outputs)
            if (output(base, o.entry.path).entry.key != o.entry.key) changed.insert(o.entry.path);
        return changed;
    };
    const std::set<std::string> all = {"turn.mp4",         "turn.vtt",          "turn.webm",
                                       "posters/turn.png", "contact-sheet.png", "figures/figure-1-arrow.png"};
    EXPECT_EQ(keysChanged(lesson()), std::set<std::string>{});
    std::string commented = std::string("# a comment\n") + kAnimation;
    EXPECT_EQ(keysChanged(
                  plan({sceneInput("scenes/turn.yaml", commented), sceneInput("scenes/figure-1-arrow.yaml", kFigure)})),
              std::set<std::string>{});
    std::string turned = kAnimation;
    turned.replace(turned.find("90deg"), 5, "45deg");
    EXPECT_EQ(
        keysChanged(plan({sceneInput("scenes/turn.yaml", turned), sceneInput("scenes/figure-1-arrow.yaml", kFigure)})),
        (std::set<std::string>{"turn.mp4", "turn.vtt", "turn.webm", "posters/turn.png", "contact-sheet.png"}));
    app::FrameOptions fo;
    fo.quality = "l";
    // (The captions' bytes are the scene's: the same at any size.)
    EXPECT_EQ(keysChanged(lesson(fo)), (std::set<std::string>{"turn.mp4", "turn.webm", "posters/turn.png"}));
    EXPECT_EQ(keysChanged(lesson({}, prints("p2"))), all);
    EXPECT_EQ(keysChanged(lesson({}, prints("p1", "i2"))),
              (std::set<std::string>{"figures/figure-1-arrow.png", "contact-sheet.png"}));
    // What changed is named by the key's parts.
    EXPECT_NE(output(lesson(fo), "turn.mp4").entry.keyParts.at("command"),
              output(base, "turn.mp4").entry.keyParts.at("command"));
    EXPECT_EQ(output(lesson(fo), "turn.mp4").entry.keyParts.at("scene"),
              output(base, "turn.mp4").entry.keyParts.at("scene"));
    EXPECT_EQ(output(base, "turn.mp4").entry.key, app::contentKey(output(base, "turn.mp4").entry.keyParts));
}

TEST(BuildPlan, OutputsItCannotWriteAreRefusedNamingTheScene) {
    auto withOutput = [](const std::string& output) {
        std::string text = kFigure;
        text.replace(text.find("duration: 1}"), 12, "duration: 1, output: " + output + "}");
        return sceneInput("scenes/clip.yaml", text);
    };
    EXPECT_NE(plannedError({withOutput("../elsewhere.mp4")})
                  .find("scenes/clip.yaml: cgem build writes inside out only; output ../elsewhere.mp4 is not in it"),
              std::string::npos);
    EXPECT_NE(plannedError({withOutput("out/frames/")}).find("cgem build writes files; output out/frames/"),
              std::string::npos);
    EXPECT_NE(plannedError({withOutput("\"-\"")}).find("output - is for cgem render"), std::string::npos);
    EXPECT_NE(plannedError({withOutput("out/clip.xyz")}).find("cannot tell the format of output out/clip.xyz"),
              std::string::npos);
    EXPECT_NE(plannedError({withOutput("\"vp9:out/clip.mp4\"")}).find("codec \"vp9\" cannot go into out/clip.mp4"),
              std::string::npos);
    EXPECT_NE(plannedError({sceneInput("scenes/caf\xE9.yaml", kAnimation)}).find("is not a UTF-8 name"),
              std::string::npos);
    EXPECT_NE(plannedError({withOutput("out/same.mp4"), sceneInput("scenes/same.yaml", kAnimation)})
                  .find("build: two outputs write same.mp4"),
              std::string::npos);
}

// The manifest says what is there: a job runs when one of its outputs is
// needed, with only those outputs' arguments (a video and its captions ask
// for the same -o once); the longest runs first; the sheet after them.
TEST(BuildPlan, OnlyTheJobsOfNeededOutputsRunWithTheirArguments) {
    const app::BuildPlan p = lesson();
    const auto index = [&](const std::string& path) {
        for (std::size_t i = 0; i < p.outputs.size(); ++i)
            if (p.outputs[i].entry.path == path) return i;
        throw std::runtime_error(path);
    };
    app::Reasons reasons(p.outputs.size());
    app::JobSchedule none = app::scheduleJobs(p, reasons);
    EXPECT_TRUE(none.order.empty());
    EXPECT_FALSE(none.sheetNeeded);

    reasons[index("turn.vtt")] = "new";
    reasons[index("turn.webm")] = "file missing";
    const app::JobSchedule some = app::scheduleJobs(p, reasons);
    const std::size_t render = output(p, "turn.mp4").job;
    EXPECT_EQ(some.order, std::vector<std::size_t>{render});
    EXPECT_EQ(some.jobs[render].argv, (std::vector<std::string>{"/bin/cgem-media", "render", "scenes/turn.yaml", "-o",
                                                                "h264:out/turn.mp4", "-o", "vp9:out/turn.webm"}));
    EXPECT_FALSE(some.sheetNeeded);

    std::fill(reasons.begin(), reasons.end(), "--force");
    const app::JobSchedule all = app::scheduleJobs(p, reasons);
    EXPECT_EQ(all.order.size(), p.jobs.size() - 1);  // all but the sheet
    EXPECT_EQ(all.order.front(), render);  // 10 frames before the stills' one
    EXPECT_TRUE(all.sheetNeeded);
    EXPECT_EQ(std::count(all.order.begin(), all.order.end(), *p.sheetJob), 0);
    EXPECT_EQ(all.jobs[*p.sheetJob].argv, p.jobs[*p.sheetJob].argv);  // the sheet takes no output arguments
}

build::ManifestEntry entry(const std::string& path, const std::string& scene, const std::string& key = "old") {
    build::ManifestEntry e;
    e.path = path;
    e.scene = scene;
    e.kind = "video";
    e.key = key;
    return e;
}

// After the jobs: made entries in, kept ones as they were, a failed job's
// old entries kept (they describe the files left in place) and reported;
// another build's entries stay while their scene exists; an entry the
// scene no longer makes is dropped.
TEST(BuildPlan, TheManifestAfterwardsKeepsWhatStillDescribesAFile) {
    const app::BuildPlan p = lesson();
    build::Manifest before;
    for (const app::PlannedOutput& o : p.outputs) before.outputs.push_back(o.entry);
    before.outputs.push_back(entry("moved.mp4", "../scenes/turn.yaml"));
    before.outputs.push_back(entry("other.mp4", "../scenes/other.yaml"));
    before.outputs.push_back(entry("gone.mp4", "../scenes/gone.yaml"));
    before.outputs.push_back(entry("index.html", ""));
    before.outputs.back().kind = "page";
    app::Reasons reasons(p.outputs.size());
    const std::size_t render = output(p, "turn.mp4").job, figure = output(p, "figures/figure-1-arrow.png").job;
    for (std::size_t i = 0; i < p.outputs.size(); ++i)
        if (p.outputs[i].job == render || p.outputs[i].job == figure) reasons[i] = "scene changed";
    std::vector<bool> ok(p.jobs.size(), false), ran(p.jobs.size(), false);
    ok[figure] = ran[figure] = true;
    ran[render] = true;  // ran and failed
    const app::ManifestUpdate u = app::updateManifest(
        p, reasons, ok, ran, before, [](const std::string& scene) { return scene != "../scenes/gone.yaml"; });
    EXPECT_EQ(std::tuple(u.made, u.kept, u.lost), std::tuple(1, 2, 3));
    EXPECT_EQ(u.report, (std::vector<std::string>{"not made  turn.mp4 (its render failed)",
                                                  "not made  turn.vtt (its render failed)",
                                                  "not made  turn.webm (its render failed)",
                                                  "dropped   moved.mp4 (../scenes/turn.yaml no longer makes it)"}));
    std::vector<std::string> listed;
    for (const build::ManifestEntry& e : u.next.outputs) listed.push_back(e.path);
    std::sort(listed.begin(), listed.end());
    EXPECT_EQ(listed, (std::vector<std::string>{"contact-sheet.png", "figures/figure-1-arrow.png", "other.mp4",
                                                "posters/turn.png", "turn.mp4", "turn.vtt", "turn.webm"}));
    // The failed render's entries are the old ones; never started is said so.
    std::fill(ran.begin(), ran.end(), false);
    const app::ManifestUpdate stopped =
        app::updateManifest(p, reasons, ok, ran, before, [](const std::string&) { return true; });
    EXPECT_EQ(stopped.report.front(), "not made  turn.mp4 (not started: the build failed or was stopped first)");
}

}  // namespace

TEST(BuildPlan, FilesAreNamedRelativeToTheOutputFolderWithSlashes) {
    EXPECT_EQ(app::relativeTo("out/a/../figures/f.png", "out"), "figures/f.png");
    EXPECT_EQ(app::relativeTo(fs::absolute("out") / "v.mp4", "out/."), "v.mp4");
    EXPECT_EQ(app::relativeTo("scenes/s.yaml", "out"), "../scenes/s.yaml");
}
