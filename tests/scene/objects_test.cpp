// Ghosts, angle markers and the scene's own colour names.
#include "math/color_space.hpp"
#include "math/rotation.hpp"
#include "scene_test_support.hpp"

#include <cmath>

namespace cgem::scene {
namespace {

constexpr double kPi = 3.14159265358979323846;

const char* kGhostScene = R"(
settings: {duration: 2}
values:
  a: {normalize: [1, 2, 2]}
  theta: {track: [[0, 0], [2, pi, linear]]}
  Rx: {rotate: [1, 0, 0], axis: a, angle: theta}
objects:
  - ghost: {of: x, time: 0.5, opacity: 0.5}
  - arrow: {id: x, to: Rx, color: blue}
)";

TEST(Ghost, IsTheObjectAsItWasAtItsTimeFaded) {
    WarningLog log;
    const Scene s = test::load(kGhostScene, log);
    const DrawList d = evaluate(s, 1.7, log.sink());
    ASSERT_EQ(d.primitives.size(), 2u);
    const auto& ghost = std::get<ArrowPrim>(d.primitives[0]);
    const auto& live = std::get<ArrowPrim>(d.primitives[1]);
    const glm::dvec3 a = glm::normalize(glm::dvec3(1, 2, 2));
    EXPECT_TRUE(test::near(ghost.to, math::rotateAbout({1, 0, 0}, a, kPi * 0.25), 1e-12));
    EXPECT_TRUE(test::near(live.to, math::rotateAbout({1, 0, 0}, a, kPi * 0.85), 1e-12));
    EXPECT_DOUBLE_EQ(ghost.material.opacity, 0.5 * live.material.opacity);
    EXPECT_EQ(ghost.material.color, live.material.color);
}

TEST(Ghost, BadReferencesAreErrors) {
    EXPECT_TRUE(
        test::hasError(test::loadError("objects:\n  - ghost: {of: nobody}\n"), "2:5", {"no object has that id"}));
    EXPECT_TRUE(test::hasError(test::loadError("objects:\n  - ghost: {opacity: 0.2}\n"), "2:5", {"needs 'of'"}));
    EXPECT_TRUE(
        test::hasError(test::loadError("objects:\n  - arrow: {id: p, to: [1,0,0]}\n  - arrow: {id: p, to: [0,1,0]}\n"),
                       "3:5", {"id 'p' is used twice"}));
    EXPECT_TRUE(test::hasError(test::loadError("settings: {duration: 1}\nobjects:\n  - ghost: {of: p, time: 3}\n"
                                               "  - point: {id: p, at: [0,0,0]}\n"),
                               "3:26", {"ghost time 3 s is after the end of the scene (1 s)"}));
}

TEST(AngleMarker, TurnAboutAnAxisEndsWithAHeadAtTheAngle) {
    WarningLog log;
    const Scene s = test::load(
        "values:\n  a: {normalize: [1, 2, 2]}\n"
        "objects:\n  - angle: {axis: a, start: [1, 0, 0], angle: 90deg, radius: 0.5, label: \"*θ*\"}\n",
        log);
    const DrawList d = evaluate(s, 0.0, log.sink());
    ASSERT_EQ(d.primitives.size(), 2u);
    const auto& head = std::get<ArrowPrim>(d.primitives[0]);
    const auto& arc = std::get<ArcPrim>(d.primitives[1]);
    const glm::dvec3 a = glm::normalize(glm::dvec3(1, 2, 2));
    const glm::dvec3 radial = 0.5 * glm::normalize(math::perpendicularPart({1, 0, 0}, a));
    EXPECT_TRUE(test::near(arc.startRadial, radial, 1e-12));
    EXPECT_TRUE(test::near(arc.unitNormal, a, 1e-12));
    // The head's tip is exactly at the angle; the arc stops short of it.
    EXPECT_TRUE(test::near(head.to, math::rotateAbout(radial, a, kPi / 2), 1e-12));
    EXPECT_LT(arc.sweepRad, kPi / 2);
    EXPECT_GT(arc.sweepRad, kPi / 3);
    ASSERT_EQ(d.labels.size(), 1u);
    EXPECT_EQ(d.labels[0].markup, "*θ*");
    // The label sits outside the middle of the arc, in 3D, centred there.
    EXPECT_TRUE(test::near(d.labels[0].anchor, 1.45 * math::rotateAbout(radial, a, kPi / 4), 1e-12));
    EXPECT_EQ(d.labels[0].awayFrom, d.labels[0].anchor);
}

TEST(AngleMarker, BetweenTwoVectorsSpansTheirAngle) {
    WarningLog log;
    const Scene s = test::load(
        "values:\n  a: {normalize: [1, 2, 2]}\n  v: [1.5, 0, 0]\n"
        "objects:\n  - angle: {from: a, to: v, radius: 0.4}\n",
        log);
    const DrawList d = evaluate(s, 0.0, log.sink());
    ASSERT_EQ(d.primitives.size(), 1u);  // no head by default
    const auto& arc = std::get<ArcPrim>(d.primitives[0]);
    EXPECT_NEAR(arc.sweepRad, std::acos(1.0 / 3.0), 1e-12);  // phi between a and x
    EXPECT_NEAR(glm::length(arc.startRadial), 0.4, 1e-12);
    // The arc ends along v.
    const glm::dvec3 end = math::rotateAbout(arc.startRadial, arc.unitNormal, arc.sweepRad);
    EXPECT_TRUE(test::near(glm::normalize(end), glm::dvec3(1, 0, 0), 1e-12));
}

TEST(AngleMarker, LabelShowsLiveValues) {
    WarningLog log;
    const Scene s = test::load(
        "values:\n  th: 1.26\nobjects:\n  - angle: {axis: [0,0,1], start: [1,0,0], angle: th, "
        "label: \"${th:.1}\"}\n",
        log);
    EXPECT_EQ(evaluate(s, 0.0, log.sink()).labels.at(0).markup, "1.3");
}

TEST(AngleMarker, MixedFormsAreErrors) {
    for (const char* body :
         {"{from: [0,0,1], to: [1,0,0], axis: [0,0,1]}", "{from: [0,0,1], to: [1,0,0], start: [1,0,0]}",
          "{axis: [0,0,1], start: [1,0,0], angle: 1, to: [1,0,0]}"})
        EXPECT_TRUE(
            test::hasError(test::loadError(std::string("objects:\n  - angle: ") + body + "\n"), "2:5", {"either"}))
            << body;
}

TEST(Evaluate, ErrorsMidAnimationSayWhen) {
    const Scene s = [] {
        WarningLog log;
        return test::load(
            "settings: {duration: 2}\nvalues:\n  k: {track: [[0, 1], [2, -1, linear]]}\n"
            "  b: {scale: [0, 0, 1], by: k}\n  r: {rotate: [1, 0, 0], axis: b, angle: 1}\n",
            log);
    }();
    WarningLog log;
    try {
        evaluate(s, 1.0, log.sink());
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("(at t = 1 s)"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("test.yaml:5:"), std::string::npos) << e.what();
    }
}

TEST(Loader, TypeErrorNamesWhereTheValueIsDefined) {
    const std::string what = test::loadError("values:\n  v: 1.5\n  r: {rotate: v, axis: [0,0,1], angle: 1}\n");
    EXPECT_TRUE(test::hasError(what, "3:15", {"must be a vector", "'v' is a number (defined at test.yaml:2:3)"}))
        << what;
}

TEST(Loader, EasingTypoSuggestsTheName) {
    EXPECT_TRUE(test::hasError(test::loadError("values:\n  t: {track: [[0, 0], [1, 1, ease-inout]]}\n"), "2:30",
                               {"unknown easing 'ease-inout'", "did you mean 'ease-in-out'?"}));
    EXPECT_TRUE(test::hasError(test::loadError("settings: {fsp: 30}\n"), "1:12", {"did you mean 'fps'?"}));
}

TEST(Loader, DarkThemeInkIsLight) {
    WarningLog log;
    const Scene s = test::load("settings: {theme: dark}\nobjects:\n  - point: {at: [0,0,0]}\n", log);
    const Color c = std::get<PointPrim>(evaluate(s, 0.0, log.sink()).primitives.at(0)).material.color;
    EXPECT_GT(c.r + c.g + c.b, 2.4f);
    EXPECT_TRUE(test::hasError(test::loadError("colors:\n  red: blue\n"), "2:3", {"palette colour"}));
}

TEST(Box, FacesAndTwelveEdgesFromItsEdgeVectors) {
    WarningLog log;
    const Scene s =
        test::load("objects:\n  - box: {origin: [1, 0, 0], edges: [[1,0,0], [0,2,0], [0,0,3]], opacity: 0.2}\n", log);
    const DrawList d = evaluate(s, 0.0, log.sink());
    ASSERT_EQ(d.primitives.size(), 13u);
    const auto& box = std::get<BoxPrim>(d.primitives[0]);
    EXPECT_EQ(box.origin, glm::dvec3(1, 0, 0));
    EXPECT_EQ(box.edges[1], glm::dvec3(0, 2, 0));
    double total = 0;
    for (size_t i = 1; i < 13; ++i) {
        const auto& e = std::get<SegmentPrim>(d.primitives[i]);
        total += glm::distance(e.from, e.to);
    }
    EXPECT_NEAR(total, 4 * (1 + 2 + 3), 1e-12);
}

TEST(FormulaUnnormalized, IsTheClosedFormAndWarns) {
    WarningLog log;
    const Scene s = test::load("values:\n  f: {formula_unnormalized: [1, 0, 0], axis: [1, 2, 2], angle: 90deg}\n", log);
    const glm::dvec3 f = evaluateValues(s, 0.0, log.sink()).at("f").vector;
    const glm::dvec3 expected = math::closedFormMatrixUnchecked({1, 2, 2}, kPi / 2) * glm::dvec3(1, 0, 0);
    EXPECT_TRUE(test::near(f, expected, 1e-15));
    EXPECT_GT(glm::length(f), 1.5);  // not a rotation: x got longer
    EXPECT_TRUE(test::hasWarning(log, "2:46", {"length 3", "not a rotation"}));
}

TEST(Axes, ShowDrawsOnlyTheNamedAxes) {
    WarningLog log;
    const DrawList d = evaluate(test::load("objects:\n  - axes: {which: xy}\n", log), 0.0, log.sink());
    ASSERT_EQ(d.primitives.size(), 2u);
    EXPECT_EQ(std::get<ArrowPrim>(d.primitives[1]).to.y, 1.5);
    EXPECT_EQ(d.labels.size(), 2u);
    EXPECT_TRUE(test::hasError(test::loadError("objects:\n  - axes: {which: xw}\n"), "2:19", {"which takes"}));
}

TEST(Settings, OutputIsAPathOrAList) {
    WarningLog log;
    EXPECT_EQ(test::load("settings: {output: out/a.mp4}\n", log).settings.outputs,
              (std::vector<std::string>{"out/a.mp4"}));
    EXPECT_EQ(test::load("settings: {output: [a.mp4, \"divx:b.avi\"]}\n", log).settings.outputs,
              (std::vector<std::string>{"a.mp4", "divx:b.avi"}));
    EXPECT_TRUE(test::hasError(test::loadError("settings: {output: {a: 1}}\n"), "1:20", {"output is a path"}));
}

TEST(AngleMarker, NeedsOneOfItsTwoForms) {
    EXPECT_TRUE(
        test::hasError(test::loadError("objects:\n  - angle: {radius: 1}\n"), "2:5", {"either axis, start and angle"}));
    EXPECT_TRUE(test::hasError(
        test::loadError("objects:\n  - angle: {axis: [0,0,1], start: [1,0,0], from: [1,0,0], to: [0,1,0]}\n"), "2:5",
        {"either"}));
}

TEST(SceneColors, NamedOnceUsedByName) {
    WarningLog log;
    const Scene s = test::load(
        "colors:\n  vpar: \"#2a9d8f\"\n  vperp: orange\n"
        "objects:\n  - point: {at: [0,0,0], color: vpar}\n  - point: {at: [1,0,0], color: vperp}\n",
        log);
    const DrawList d = evaluate(s, 0.0, log.sink());
    EXPECT_NEAR(std::get<PointPrim>(d.primitives[0]).material.color.r, 0x2a / 255.0, 1e-6);
    EXPECT_EQ(std::get<PointPrim>(d.primitives[1]).material.color,
              std::get<PointPrim>(
                  evaluate(test::load("objects:\n  - point: {at: [0,0,0], color: orange}\n", log), 0.0, log.sink())
                      .primitives[0])
                  .material.color);
    EXPECT_TRUE(test::hasError(test::loadError("colors:\n  c: nope\n"), "2:6", {"expected a colour"}));
    const std::string unknown =
        test::loadError("colors:\n  vpar: green\nobjects:\n  - point: {at: [0,0,0], color: vparr}\n");
    EXPECT_TRUE(test::hasError(unknown, "4:33", {"vpar"})) << unknown;  // the message lists the scene's names
}

TEST(ColorTrack, BlendsBetweenKeyedColours) {
    WarningLog log;
    const Scene s = test::load(
        "objects:\n  - point: {at: [0,0,0], color: {track: [[0, [0, 0, 1]], [2, [1, 0, 0], linear]]}}\n", log);
    auto colorAt = [&](double t) {
        return std::get<PointPrim>(evaluate(s, t, log.sink()).primitives[0]).material.color;
    };
    // A quarter of the way in OKLab, from blue to red (not the sRGB quarter, 0.25 / 0.75).
    const glm::dvec3 lab = 0.75 * math::oklabFromSrgb({0, 0, 1}) + 0.25 * math::oklabFromSrgb({1, 0, 0});
    const glm::dvec3 want = math::srgbFromOklab(lab);
    const Color mid = colorAt(0.5);
    EXPECT_FLOAT_EQ(mid.r, float(want.x));
    EXPECT_FLOAT_EQ(mid.g, float(want.y));
    EXPECT_FLOAT_EQ(mid.b, float(want.z));
    EXPECT_GT(mid.r, 0.25f);  // lighter than the sRGB blend, as the eye expects
    // On a key and after the last one: the colour as written, exactly.
    EXPECT_EQ(colorAt(0.0), (Color{0, 0, 1}));
    EXPECT_EQ(colorAt(2.0), (Color{1, 0, 0}));
    EXPECT_EQ(colorAt(3.0), (Color{1, 0, 0}));
    EXPECT_TRUE(
        test::hasError(test::loadError("objects:\n  - point: {at: [0,0,0], color: {track: [[1, red], [0, blue]]}}\n"),
                       "2:52", {"increasing time order"}));
}

TEST(UnknownKey, SuggestsTheNearestName) {
    EXPECT_TRUE(test::hasError(test::loadError("objects:\n  - arrow: {to: [1,0,0], colour: red}\n"), "2:26",
                               {"unknown key 'colour'", "did you mean 'color'?"}));
}

}  // namespace
}  // namespace cgem::scene
