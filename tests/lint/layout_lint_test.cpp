// The layout lint on purpose-built scenes: each kind of problem is found, with
// the objects involved, and a clean scene is silent.
#include "lint/layout_lint.hpp"
#include "core/diagnostics.hpp"
#include "scene/evaluate.hpp"
#include "scene/load_yaml.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

using namespace cgem;
using lint::Finding;
using lint::FindingKind;

namespace {

const text::Typesetter& typesetter() {
    static const text::Typesetter t(text::Typesetter::defaultFonts());
    return t;
}

// The findings of the scene's frame at t, at 640x360.
std::vector<Finding> lintAt(const std::string& yaml, double t = 0) {
    const WarningSink quiet = [](const std::string&) {};
    const scene::Scene sc = scene::loadSceneString("settings: {duration: 2}\n" + yaml, "lint.yaml", quiet);
    lint::LintSettings s;
    s.width = 640;
    s.height = 360;
    return lint::lintFrame(scene::evaluate(sc, t, quiet), s, typesetter());
}

std::vector<Finding> ofKind(const std::vector<Finding>& all, FindingKind k) {
    std::vector<Finding> out;
    std::copy_if(all.begin(), all.end(), std::back_inserter(out), [&](const Finding& f) { return f.kind == k; });
    return out;
}

std::string listed(const std::vector<Finding>& all) {
    std::string s;
    for (const Finding& f : all) s += f.where + " " + lint::kindName(f.kind) + ": " + f.what + "\n";
    return s;
}

const char* kCamera = "camera: {orbit: {azimuth: -55deg, elevation: 25deg, distance: 7}}\n";

}  // namespace

TEST(Lint, ACleanSceneIsSilent) {
    const auto found = lintAt(std::string(kCamera) +
                              "objects:\n"
                              "  - arrow: {to: [1, 0.5, 0.3], color: red, label: v}\n"
                              "  - arrow: {to: [-0.4, 1, 0.6], color: blue, label: w}\n"
                              "  - text: {text: \"R(v) = v\", position: [40, 40]}\n");
    EXPECT_TRUE(found.empty()) << listed(found);
}

TEST(Lint, TextOverTextNamesBothObjects) {
    const auto found = ofKind(lintAt("objects:\n  - text: {text: Hello, position: [100, 100]}\n"
                                     "  - text: {text: World, position: [110, 104]}\n"),
                              FindingKind::TextOverText);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].where, "lint.yaml:3:5");
    EXPECT_EQ(found[0].other, "lint.yaml:4:5");
    EXPECT_NE(found[0].what.find("overlaps the text drawn at lint.yaml:4:5"), std::string::npos) << found[0].what;
}

TEST(Lint, TextOverAShapeItDoesNotLabel) {
    // A long title across the middle of the frame, where the arrow is; the
    // arrow's own label at its tip is not a problem.
    const auto found = lintAt(std::string(kCamera) +
                              "objects:\n"
                              "  - arrow: {from: [0, -2, 0], to: [0, 2, 0], label: v}\n"
                              "  - text: {text: \"a long title right across the middle\", position: [60, 360], "
                              "anchor: left, size: 40}\n");
    const auto over = ofKind(found, FindingKind::TextOverShape);
    ASSERT_EQ(over.size(), 1u) << listed(found);
    EXPECT_EQ(over[0].where, "lint.yaml:5:5");
    EXPECT_EQ(over[0].other, "lint.yaml:4:5");
}

TEST(Lint, TextAndShapesCutOffByTheFrame) {
    const auto found = lintAt(std::string(kCamera) +
                              "objects:\n"
                              "  - text: {text: \"off the right edge\", position: [-10, 100], anchor: left}\n"
                              "  - arrow: {to: [0, 40, 0]}\n");
    ASSERT_EQ(ofKind(found, FindingKind::TextClipped).size(), 1u) << listed(found);
    EXPECT_NE(ofKind(found, FindingKind::TextClipped)[0].what.find("off the frame"), std::string::npos);
    ASSERT_EQ(ofKind(found, FindingKind::ShapeClipped).size(), 1u) << listed(found);
    EXPECT_EQ(ofKind(found, FindingKind::ShapeClipped)[0].where, "lint.yaml:5:5");
    // Inside the frame but in the margin: still cut off (title-safe).
    const auto margin = lintAt("objects:\n  - text: {text: close, position: [3, 100]}\n");
    EXPECT_EQ(ofKind(margin, FindingKind::TextClipped).size(), 1u) << listed(margin);
}

TEST(Lint, TextTooSmallForTheFrameSaysTheSizeToUse) {
    const auto found =
        ofKind(lintAt("objects:\n  - text: {text: tiny, position: [100, 100], size: 16}\n"), FindingKind::TextTooSmall);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NE(found[0].what.find("8.0 px at 360 rows"), std::string::npos) << found[0].what;
    EXPECT_NE(found[0].what.find("`size` 24 or more"), std::string::npos) << found[0].what;
    EXPECT_TRUE(
        ofKind(lintAt("objects:\n  - text: {text: fine, position: [100, 100], size: 24}\n"), FindingKind::TextTooSmall)
            .empty());
}

TEST(Lint, AnArrowAlongTheLineOfSightReadsAsABall) {
    const std::string above = "camera: {orbit: {azimuth: 0deg, elevation: 80deg, distance: 7}}\n";
    // The third is end-on too, but marked with ⊙ (the default), so it does not read as a ball.
    const auto found = ofKind(lintAt(above + "objects:\n  - arrow: {to: [0, 0, 1], mark_end_on: false}\n"
                                             "  - arrow: {to: [1, 0, 0]}\n  - arrow: {to: [0, 0, 1]}\n"),
                              FindingKind::EndOnArrow);
    ASSERT_EQ(found.size(), 1u) << listed(found);
    EXPECT_EQ(found[0].where, "lint.yaml:4:5");
    // Seen from 80° up, an arrow along z is about 10° off the line of sight (from its middle, a little more).
    double deg = 0;
    ASSERT_EQ(std::sscanf(found[0].what.c_str(), "the arrow is %lf°", &deg), 1) << found[0].what;
    EXPECT_GT(deg, 9.0);
    EXPECT_LT(deg, 12.0);
}

TEST(Lint, CoincidentShapesButNotAThinLineInsideAnArrow) {
    const auto found =
        ofKind(lintAt(std::string(kCamera) + "objects:\n"
                                             "  - arrow: {to: [1, 1, 0], color: red}\n"
                                             "  - arrow: {to: [1, 1, 0], color: blue}\n"
                                             "  - line: {from: [0, 0, 0], to: [1, 1, 0], radius: 0.004}\n"),
               FindingKind::Coincident);
    ASSERT_EQ(found.size(), 1u) << listed(found);
    EXPECT_EQ(found[0].where, "lint.yaml:4:5");
    EXPECT_EQ(found[0].other, "lint.yaml:5:5");
}

// n texts on one spot are n(n-1)/2 overlaps: a frame lists at most
// lint::kMaxFindingsPerFrame and says how many more there are.
TEST(Lint, AFramesFindingsAreCappedAndTheRestCounted) {
    std::string yaml = "objects:\n";
    for (int i = 0; i < 40; ++i) yaml += "  - text: {text: Hello, position: [100, 100]}\n";
    const auto found = lintAt(yaml);
    ASSERT_EQ(found.size(), lint::kMaxFindingsPerFrame + 1) << listed(found);
    EXPECT_EQ(found.back().kind, FindingKind::More);
    EXPECT_NE(found.back().what.find(std::to_string(40 * 39 / 2 - lint::kMaxFindingsPerFrame) +
                                     " more problems in this frame"),
              std::string::npos)
        << found.back().what;
    for (std::size_t i = 0; i + 1 < found.size(); ++i) EXPECT_EQ(found[i].kind, FindingKind::TextOverText);
    // Under the cap nothing is counted.
    std::string few = "objects:\n";
    for (int i = 0; i < 5; ++i) few += "  - text: {text: Hello, position: [100, 100]}\n";
    EXPECT_TRUE(ofKind(lintAt(few), FindingKind::More).empty());
}

// The same problem in one frame twice is one problem; problems of many
// objects over many frames each stay one line (found by key, not by scan).
TEST(LintReport, ManyProblemsOverManyFramesStayOneLineEach) {
    lint::Report r;
    std::vector<Finding> frame;
    for (int i = 0; i < 2000; ++i)
        frame.push_back(
            {FindingKind::TextOverText, "s.yaml:" + std::to_string(i + 1) + ":5", "s.yaml:1:1", "overlaps"});
    frame.push_back(frame.front());
    for (int k = 0; k < 50; ++k) r.add(frame, k * 0.1, k == 0, k == 49);
    const std::vector<std::string> lines = r.lines();
    ASSERT_EQ(lines.size(), 2000u);
    EXPECT_NE(lines[0].find("(t = 0–4.9 s, in the start hold, in the end hold)"), std::string::npos) << lines[0];
}

TEST(LintReport, OneLinePerProblemWithItsTimesAndHolds) {
    lint::Report r;
    const Finding a{FindingKind::TextOverText, "s.yaml:3:5", "s.yaml:4:5", "the text overlaps"};
    const Finding b{FindingKind::EndOnArrow, "s.yaml:6:5", "", "the arrow is end-on"};
    r.add({a}, 0.0, true, false);
    r.add({a, b}, 0.5, false, false);
    r.add({b}, 1.0, false, false);
    r.add({a, b}, 1.5, false, true);  // a comes back: a second problem
    const std::vector<std::string> lines = r.lines();
    ASSERT_EQ(lines.size(), 3u);
    EXPECT_EQ(lines[0], "s.yaml:3:5: lint: text over text: the text overlaps (t = 0–0.5 s, in the start hold)");
    EXPECT_EQ(lines[1], "s.yaml:3:5: lint: text over text: the text overlaps (t = 1.5 s, in the end hold)");
    EXPECT_EQ(lines[2], "s.yaml:6:5: lint: arrow end-on: the arrow is end-on (t = 0.5–1.5 s, in the end hold)");
}
