// Tests of the strict scene loader (src/scene/load_yaml.hpp): files that load,
// and every kind of bad input, each checked for its message and its exact
// file:line:column.
#include "scene_test_support.hpp"

#include "math/rotation.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <set>
#include <string>

namespace cgem::scene {
namespace {

using test::allLinesAre;
using test::flag;
using test::hasError;
using test::hasWarning;
using test::load;
using test::loadError;
using test::prop;
using test::splitLines;

constexpr double kPi = std::numbers::pi;

const NamedValue* findValue(const Scene& s, const std::string& name) {
    for (const auto& v : s.values)
        if (v.name == name) return &v;
    return nullptr;
}

size_t indexOf(const Scene& s, const std::string& name) {
    for (size_t i = 0; i < s.values.size(); ++i)
        if (s.values[i].name == name) return i;
    return s.values.size();
}

void collectRefs(const Expr& e, std::set<std::string>& out) {
    if (e.kind == Expr::Kind::Ref) out.insert(e.ref);
    for (const auto& a : e.args) collectRefs(a, out);
}

// Each value comes after every value it uses.
::testing::AssertionResult inDependencyOrder(const Scene& s) {
    for (size_t i = 0; i < s.values.size(); ++i) {
        std::set<std::string> refs;
        collectRefs(s.values[i].expr, refs);
        for (const auto& r : refs)
            if (indexOf(s, r) >= i)
                return ::testing::AssertionFailure() << "'" << s.values[i].name << "' comes before '" << r << "'";
    }
    return ::testing::AssertionSuccess();
}

// ---- files that load ------------------------------------------------------

TEST(LoadGood, ConeSweepSceneFileLoads) {
    WarningLog log;
    const Scene s = loadSceneFile(std::string(CGEM_SOURCE_DIR) + "/scenes/cone-sweep.yaml", log.sink());
    EXPECT_EQ(s.settings.width, 1280);
    EXPECT_EQ(s.settings.height, 720);
    EXPECT_EQ(s.settings.fps, 30);
    EXPECT_DOUBLE_EQ(s.settings.durationSec, 8.0);
    EXPECT_EQ(frameCount(s.settings), 240);
    EXPECT_EQ(s.settings.theme, "light");
    EXPECT_EQ(s.settings.background, (Color{1, 1, 1}));
    EXPECT_NE(s.file.find("cone-sweep.yaml"), std::string::npos);
    // Its axis is normalize([1, 2, 2]): unit, so nothing to warn about.
    EXPECT_TRUE(log.messages.empty()) << log.messages.front();

    EXPECT_GE(s.values.size(), 9u);
    EXPECT_GE(s.objects.size(), 9u);
    // The objects of the shot: the axes, a's line and arrow, the cone, the circle, its centre, v.
    std::set<std::string> kinds;
    for (const auto& o : s.objects) kinds.insert(o.kind->name);
    for (const char* k : {"axes", "line", "arrow", "cone", "arc", "point"}) EXPECT_EQ(kinds.count(k), 1u) << k;
    EXPECT_TRUE(inDependencyOrder(s));
    for (const char* name : {"a", "v", "Rv", "center", "radial", "axis_tip", "axis_tail"}) {
        const NamedValue* v = findValue(s, name);
        ASSERT_NE(v, nullptr) << name;
        EXPECT_EQ(v->type, ValueType::Vector) << name;
    }
    for (const char* name : {"theta", "fade_in"}) {
        const NamedValue* v = findValue(s, name);
        ASSERT_NE(v, nullptr) << name;
        EXPECT_EQ(v->type, ValueType::Scalar) << name;
    }
    const NamedValue* theta = findValue(s, "theta");
    ASSERT_EQ(theta->expr.kind, Expr::Kind::Track);
    ASSERT_EQ(theta->expr.keys.size(), 3u);
    EXPECT_DOUBLE_EQ(theta->expr.keys[2].timeSec, 7.0);
    EXPECT_DOUBLE_EQ(theta->expr.keys[2].value, 2 * kPi);
    EXPECT_EQ(theta->expr.keys[2].easing, Easing::EaseInOut);
    EXPECT_EQ(theta->loc.line, 14);
    EXPECT_EQ(theta->loc.column, 3);
    EXPECT_EQ(s.objects.front().kind->name, "axes");
    EXPECT_EQ(s.objects.back().kind->name, "arrow");
    EXPECT_TRUE(flag(s.objects[1], "dashed"));
}

TEST(LoadGood, MissingFileIsAnInputErrorNamingThePath) {
    WarningLog log;
    const std::string path = std::string(CGEM_SOURCE_DIR) + "/scenes/no-such-scene.yaml";
    try {
        loadSceneFile(path, log.sink());
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind(path + ": error: cannot open scene file", 0), 0u) << what;
    }
}

TEST(LoadGood, MinimalSceneTakesAllDefaults) {
    WarningLog log;
    const Scene s = load("objects:\n  - arrow: {to: [1, 0, 0]}\n", log);
    EXPECT_TRUE(log.messages.empty());
    EXPECT_EQ(s.file, "test.yaml");
    EXPECT_EQ(s.settings.width, 1280);
    EXPECT_EQ(s.settings.height, 720);
    EXPECT_EQ(s.settings.fps, 30);
    EXPECT_DOUBLE_EQ(s.settings.durationSec, 1.0);
    EXPECT_EQ(frameCount(s.settings), 30);
    EXPECT_EQ(s.settings.theme, "light");
    EXPECT_EQ(s.settings.background, (Color{1, 1, 1}));
    EXPECT_TRUE(s.values.empty());
    ASSERT_EQ(s.objects.size(), 1u);
    const ObjectDef& arrow = s.objects[0];
    EXPECT_EQ(arrow.kind->name, "arrow");
    EXPECT_EQ(arrow.loc.line, 2);
    EXPECT_EQ(arrow.loc.column, 5);
    EXPECT_TRUE(arrow.id.empty());
    ASSERT_TRUE(prop(arrow, "to").given);
    EXPECT_EQ(prop(arrow, "to").expr.kind, Expr::Kind::Vector);
    EXPECT_EQ(prop(arrow, "to").expr.vector, glm::dvec3(1, 0, 0));
    EXPECT_FALSE(prop(arrow, "from").given);
}

TEST(LoadGood, EmptyMappingAndVersionOnlyLoad) {
    WarningLog log;
    EXPECT_TRUE(load("{}\n", log).objects.empty());
    EXPECT_TRUE(load("cgem: 1\n", log).values.empty());
    EXPECT_TRUE(log.messages.empty());
}

TEST(LoadGood, DefaultCameraIsAnObliqueViewOfTheOrigin) {
    WarningLog log;
    const Scene s = load("cgem: 1\n", log);
    const Environment env;
    auto scalarOf = [&](const Expr& e) { return evaluateExpr(e, env, 0.0, log.sink()).scalar; };
    EXPECT_NEAR(scalarOf(s.camera.keys.at(0).view.azimuthRad), -55 * kPi / 180, 1e-15);
    EXPECT_NEAR(scalarOf(s.camera.keys.at(0).view.elevationRad), 25 * kPi / 180, 1e-15);
    EXPECT_DOUBLE_EQ(scalarOf(s.camera.keys.at(0).view.distance), 7.0);
    EXPECT_NEAR(scalarOf(s.camera.fovYRad), 30 * kPi / 180, 1e-15);
    const Value target = evaluateExpr(s.camera.keys.at(0).view.target, env, 0.0, log.sink());
    EXPECT_EQ(target.type, ValueType::Vector);
    EXPECT_EQ(target.vector, glm::dvec3(0));
}

TEST(LoadGood, SettingsAreRead) {
    WarningLog log;
    const Scene s = load(
        "settings:\n"
        "  size: [640, 480]\n"
        "  fps: 24\n"
        "  duration: 2.5\n"
        "  theme: dark\n",
        log);
    EXPECT_EQ(s.settings.width, 640);
    EXPECT_EQ(s.settings.height, 480);
    EXPECT_EQ(s.settings.fps, 24);
    EXPECT_DOUBLE_EQ(s.settings.durationSec, 2.5);
    EXPECT_EQ(frameCount(s.settings), 60);
    EXPECT_EQ(s.settings.theme, "dark");
    // A dark theme darkens the background.
    EXPECT_LT(s.settings.background.r, 0.5f);
    EXPECT_LT(s.settings.background.g, 0.5f);
    EXPECT_LT(s.settings.background.b, 0.5f);
}

TEST(LoadGood, ExplicitBackgroundWinsOverThemeInEitherOrder) {
    WarningLog log;
    const Color orange{1.0f, 128 / 255.0f, 0.0f};
    EXPECT_EQ(load("settings: {theme: dark, background: \"#ff8000\"}\n", log).settings.background, orange);
    EXPECT_EQ(load("settings: {background: \"#FF8000\", theme: dark}\n", log).settings.background, orange);
    EXPECT_EQ(load("settings: {background: [0, 0.5, 1]}\n", log).settings.background, (Color{0, 0.5f, 1}));
    EXPECT_EQ(load("settings: {background: white}\n", log).settings.background, (Color{1, 1, 1}));
}

TEST(LoadGood, ColoursByNameHexAndComponents) {
    WarningLog log;
    const Scene s = load(
        "objects:\n"
        "  - point: {at: [0, 0, 0], color: red}\n"
        "  - point: {at: [0, 0, 0], color: \"#336699\"}\n"
        "  - point: {at: [0, 0, 0], color: [0.25, 0.5, 0.75]}\n"
        "  - point: {at: [0, 0, 0]}\n"
        "  - point: {at: [0, 0, 0], color: black}\n"
        "  - axes:\n"
        "  - axes: {color: gray}\n",
        log);
    ASSERT_EQ(s.objects.size(), 7u);
    EXPECT_GT(s.objects[0].color.r, 0.5f);  // red is red
    EXPECT_LT(s.objects[0].color.g, 0.3f);
    EXPECT_LT(s.objects[0].color.b, 0.3f);
    EXPECT_EQ(s.objects[1].color, (Color{0x33 / 255.0f, 0x66 / 255.0f, 0x99 / 255.0f}));
    EXPECT_EQ(s.objects[2].color, (Color{0.25f, 0.5f, 0.75f}));
    // Defaults: black for drawables, gray for the coordinate axes.
    EXPECT_EQ(s.objects[3].color, s.objects[4].color);
    EXPECT_EQ(s.objects[5].color, s.objects[6].color);
    EXPECT_EQ(s.objects[5].kind->name, "axes");
}

TEST(LoadGood, ObjectKindsPropertiesIdAndDashed) {
    WarningLog log;
    const Scene s = load(
        "objects:\n"
        "  - arrow: {id: v_arrow, from: [0, 0, 1], to: [1, 0, 0], radius: 0.03, opacity: 0.5, grow: 0.25}\n"
        "  - line: {from: [0, 0, 0], to: [1, 1, 1], dashed: true, dash: 0.1}\n"
        "  - line: {from: [0, 0, 0], to: [1, 1, 1], dashed: false}\n"
        "  - cone: {apex: [0, 0, 0], axis: [0, 0, 1], edge: [1, 0, 1], angle: 90deg}\n"
        "  - arc: {center: [0, 0, 0], axis: [0, 0, 1], start: [1, 0, 0], angle: pi, radius: 0.02}\n"
        "  - disk: {center: [0, 0, 0], normal: [0, 0, 1], radius: 2}\n"
        "  - point: {at: [1, 2, 3]}\n"
        "  - axes: {length: 2}\n",
        log);
    EXPECT_TRUE(log.messages.empty());
    ASSERT_EQ(s.objects.size(), 8u);
    const char* kinds[] = {"arrow", "line", "line", "cone", "arc", "disk", "point", "axes"};
    for (size_t i = 0; i < 8; ++i) {
        EXPECT_EQ(s.objects[i].kind->name, kinds[i]) << i;
        EXPECT_EQ(s.objects[i].loc.line, static_cast<int>(i) + 2) << i;
        EXPECT_EQ(s.objects[i].loc.column, 5) << i;
    }
    EXPECT_EQ(s.objects[0].id, "v_arrow");
    size_t given = 0;
    for (const PropertyDef& d : s.objects[0].props) given += d.given;
    EXPECT_EQ(given, 4u);  // from, to, radius, grow; id and opacity are every kind's own fields
    EXPECT_DOUBLE_EQ(s.objects[0].opacity.number, 0.5);
    EXPECT_DOUBLE_EQ(prop(s.objects[0], "grow").expr.number, 0.25);
    EXPECT_TRUE(flag(s.objects[1], "dashed"));
    EXPECT_FALSE(flag(s.objects[2], "dashed"));
    EXPECT_DOUBLE_EQ(prop(s.objects[3], "angle").expr.number, kPi / 2);
    EXPECT_DOUBLE_EQ(prop(s.objects[4], "angle").expr.number, kPi);
}

TEST(LoadGood, ValuesOutOfOrderAreSortedIntoDependencyOrder) {
    WarningLog log;
    const Scene s = load(
        "values:\n"
        "  v: {scale: w, by: k}\n"
        "  w: {add: [u, [0, 1, 0]]}\n"
        "  k: {length: u}\n"
        "  u: [1, 0, 0]\n"
        "  lone: 3\n",
        log);
    ASSERT_EQ(s.values.size(), 5u);
    EXPECT_TRUE(inDependencyOrder(s));
    EXPECT_LT(indexOf(s, "u"), indexOf(s, "w"));
    EXPECT_LT(indexOf(s, "u"), indexOf(s, "k"));
    EXPECT_LT(indexOf(s, "w"), indexOf(s, "v"));
    EXPECT_LT(indexOf(s, "k"), indexOf(s, "v"));
    // Each keeps its own name, expression and position.
    const NamedValue* u = findValue(s, "u");
    ASSERT_NE(u, nullptr);
    EXPECT_EQ(u->loc.line, 5);
    EXPECT_EQ(u->loc.column, 3);
    EXPECT_EQ(u->expr.kind, Expr::Kind::Vector);
    EXPECT_EQ(findValue(s, "v")->loc.line, 2);
    EXPECT_EQ(findValue(s, "v")->type, ValueType::Vector);
    EXPECT_EQ(findValue(s, "k")->type, ValueType::Scalar);
    EXPECT_EQ(findValue(s, "lone")->type, ValueType::Scalar);
    // And they evaluate: v = |u| (u + y) = (1, 1, 0).
    const Environment env = evaluateValues(s, 0.0, log.sink());
    EXPECT_EQ(env.at("v").vector, glm::dvec3(1, 1, 0));
}

TEST(LoadGood, SortedOrderIsADependencyOrderForALongChainWrittenBackwards) {
    std::string text = "values:\n";
    for (int i = 29; i >= 1; --i) text += "  x" + std::to_string(i) + ": {add: [x" + std::to_string(i - 1) + ", 1]}\n";
    text += "  x0: 0\n";
    WarningLog log;
    const Scene s = load(text, log);
    ASSERT_EQ(s.values.size(), 30u);
    EXPECT_TRUE(inDependencyOrder(s));
    EXPECT_DOUBLE_EQ(evaluateValues(s, 0.0, log.sink()).at("x29").scalar, 29.0);
}

TEST(LoadGood, ValueTypesAreInferred) {
    WarningLog log;
    const Scene s = load(
        "values:\n"
        "  a: [0, 0, 1]\n"
        "  v: [1, 0, 0]\n"
        "  n: 2\n"
        "  d: {dot: [a, v]}\n"
        "  c: {cross: [a, v]}\n"
        "  l: {length: v}\n"
        "  g: {angle_between: [a, v]}\n"
        "  sv: {scale: v, by: n}\n"
        "  ss: {scale: n, by: n}\n"
        "  as: {add: [n, d, l]}\n"
        "  av: {add: [a, v, c]}\n"
        "  ds: {subtract: [n, l]}\n"
        "  dv: {subtract: [a, v]}\n"
        "  t: {track: [[0, 0], [1, 1]]}\n"
        "  r: {rotate: v, axis: a, angle: t}\n",
        log);
    const std::set<std::string> vectors = {"a", "v", "c", "sv", "av", "dv", "r"};
    for (const auto& v : s.values)
        EXPECT_EQ(v.type, vectors.count(v.name) ? ValueType::Vector : ValueType::Scalar) << v.name;
}

TEST(LoadGood, TrackEasingsAreRead) {
    WarningLog log;
    const Scene s = load(
        "values:\n"
        "  t:\n"
        "    track:\n"
        "      - [0, 0]\n"
        "      - [1, 1, linear]\n"
        "      - [2, 2, ease-in]\n"
        "      - [3, 3, ease-out]\n"
        "      - [4, 4, ease-in-out]\n"
        "      - [5, 5, smooth]\n"
        "      - [6, 6, hold]\n"
        "      - [7, 90deg]\n",
        log);
    const auto& keys = s.values.at(0).expr.keys;
    ASSERT_EQ(keys.size(), 8u);
    const Easing want[] = {Easing::EaseInOut, Easing::Linear,    Easing::EaseIn, Easing::EaseOut,
                           Easing::EaseInOut, Easing::EaseInOut, Easing::Hold,   Easing::EaseInOut};
    for (size_t i = 0; i < keys.size(); ++i) {
        EXPECT_EQ(keys[i].easing, want[i]) << i;
        EXPECT_DOUBLE_EQ(keys[i].timeSec, static_cast<double>(i));
        EXPECT_EQ(keys[i].loc.line, static_cast<int>(i) + 4);
        EXPECT_EQ(keys[i].loc.column, 9);
    }
    EXPECT_DOUBLE_EQ(keys[7].value, kPi / 2);
}

TEST(LoadGood, NumbersInTheSceneLanguage) {
    WarningLog log;
    const Scene s = load(
        "values:\n"
        "  a: 90deg\n"
        "  b: 2pi/3\n"
        "  c: -pi/4\n"
        "  d: 3/4\n"
        "  e: 1.2rad\n"
        "  f: \"1.5\"\n"
        "  g: [pi, 180deg, -1e-3]\n",
        log);
    const Environment env = evaluateValues(s, 0.0, log.sink());
    EXPECT_DOUBLE_EQ(env.at("a").scalar, kPi / 2);
    EXPECT_DOUBLE_EQ(env.at("b").scalar, 2 * kPi / 3);
    EXPECT_DOUBLE_EQ(env.at("c").scalar, -kPi / 4);
    EXPECT_DOUBLE_EQ(env.at("d").scalar, 0.75);
    EXPECT_DOUBLE_EQ(env.at("e").scalar, 1.2);
    EXPECT_DOUBLE_EQ(env.at("f").scalar, 1.5);
    EXPECT_DOUBLE_EQ(env.at("g").vector.x, kPi);
    EXPECT_DOUBLE_EQ(env.at("g").vector.y, kPi);
    EXPECT_DOUBLE_EQ(env.at("g").vector.z, -1e-3);
}

TEST(LoadGood, NonUnitAxisLiteralWarnsWithPositionAndLength) {
    WarningLog log;
    const Scene s = load(
        "values:\n"
        "  v: [1, 0, 0]\n"
        "  Rv: {rotate: v, axis: [1, 2, 2], angle: 1}\n",
        log);
    ASSERT_FALSE(log.messages.empty());
    EXPECT_TRUE(allLinesAre(log.messages.front(), "warning"));
    for (const auto& m : log.messages) EXPECT_TRUE(allLinesAre(m, "warning"));
    EXPECT_TRUE(hasWarning(log, "3:25", {"axis has length 3, not 1", "normalized to (0.333333, 0.666667, 0.666667)"}));
    // Every warning names that one axis.
    for (const auto& m : log.messages) EXPECT_EQ(m.rfind("test.yaml:3:25: warning: ", 0), 0u) << m;
    // The rotation uses the normalized axis.
    const glm::dvec3 rv = evaluateValues(s, 0.0, log.sink()).at("Rv").vector;
    EXPECT_TRUE(test::near(rv, math::rotateAbout({1, 0, 0}, glm::dvec3(1, 2, 2) / 3.0, 1.0), 1e-15));
}

TEST(LoadGood, NonUnitAxisThroughANamedValueWarnsAtTheUse) {
    WarningLog log;
    load(
        "values:\n"
        "  a:\n"
        "    - 0\n"
        "    - 0\n"
        "    - 3\n"
        "  v: [1, 0, 0]\n"
        "  p:\n"
        "    parallel: v\n"
        "    axis: a\n",
        log);
    EXPECT_TRUE(hasWarning(log, "9:11", {"length 3, not 1", "(0, 0, 1)"}));
}

TEST(LoadGood, NonUnitObjectAxisWarns) {
    WarningLog log;
    load("objects:\n  - cone: {axis: [0, 0, 2], edge: [1, 0, 0]}\n  - disk: {normal: [0, 0.5, 0]}\n", log);
    EXPECT_TRUE(hasWarning(log, "2:18", {"length 2, not 1", "(0, 0, 1)"}));
    EXPECT_TRUE(hasWarning(log, "3:20", {"length 0.5, not 1", "(0, 1, 0)"}));
}

TEST(LoadGood, UnitAxesDoNotWarn) {
    WarningLog log;
    load(
        "values:\n"
        "  a: {normalize: [1, 2, 2]}\n"
        "  v: [1, 0, 0]\n"
        "  r: {rotate: v, axis: a, angle: 1}\n"
        "  p: {perpendicular: v, axis: [0, 0.6, 0.8]}\n"
        "objects:\n"
        "  - cone: {axis: a, edge: v}\n",
        log);
    EXPECT_TRUE(log.messages.empty()) << log.messages.front();
}

// ---- bad input: structure -------------------------------------------------

TEST(LoadBad, UnknownTopLevelKey) {
    const std::string what = loadError("settings: {fps: 30}\nobject:\n  - axes:\n");
    EXPECT_EQ(what,
              "test.yaml:2:1: error: unknown key 'object' in top level (did you mean 'objects'?) (expected one of: "
              "cgem, settings, colors, values, camera, objects, captions, alt)");
}

TEST(LoadBad, UnknownKeyInSettings) {
    const std::string what = loadError("settings:\n  size: [10, 10]\n  framerate: 3\n");
    EXPECT_TRUE(
        hasError(what, "3:3", {"unknown key 'framerate' in settings", "size, fps, duration, theme, background"}));
    EXPECT_EQ(splitLines(what).size(), 1u);
}

TEST(LoadBad, UnknownKeyInAnObject) {
    const std::string what = loadError("objects:\n  - line: {from: [0,0,0], to: [1,0,0], colour: red}\n");
    EXPECT_TRUE(hasError(what, "2:40", {"unknown key 'colour' in line", "color", "dashed"}));
}

TEST(LoadBad, UnknownKeyInAnOperation) {
    const std::string what = loadError("values:\n  x: {rotate: [1,0,0], axis: [0,0,1], angle: 1, speed: 2}\n");
    EXPECT_EQ(
        what,
        "test.yaml:2:49: error: unknown key 'speed' in 'rotate' operation (expected one of: rotate, axis, angle)");
}

TEST(LoadBad, UnknownKeyInCameraOrbitAndTrack) {
    const std::string what = loadError(
        "values:\n"
        "  t: {track: [[0, 0], [1, 1]], easing: linear}\n"
        "camera:\n"
        "  orbit: {azimuth: 10deg, elev: 3}\n"
        "  zoom: 2\n");
    EXPECT_TRUE(allLinesAre(what, "error"));
    EXPECT_TRUE(hasError(what, "2:32", {"unknown key 'easing' in track"}));
    EXPECT_TRUE(hasError(what, "4:27", {"unknown key 'elev' in camera orbit"}));
    EXPECT_TRUE(
        hasError(what, "5:3", {"unknown key 'zoom' in camera", "orbit, look_along, eye, target, up, keys, fov"}));
    EXPECT_EQ(splitLines(what).size(), 3u);
}

TEST(LoadBad, UnknownObjectKind) {
    const std::string what = loadError("objects:\n  - axes:\n  - cube: {size: 1}\n");
    EXPECT_TRUE(
        hasError(what, "3:5", {"unknown object kind 'cube' (expected one of: angle, arc, arrow, axes, box, cone"}));
    EXPECT_EQ(splitLines(what).size(), 1u);
}

TEST(LoadBad, ObjectMustBeAOneKeyMapping) {
    const std::string what = loadError("objects:\n  - arrow: {to: [1, 0, 0]}\n    color: red\n  - 3\n");
    EXPECT_TRUE(hasError(what, "2:5", {"one-key mapping"}));
    EXPECT_TRUE(hasError(what, "4:5", {"one-key mapping"}));
}

TEST(LoadBad, UnknownOperationAndTwoOperations) {
    const std::string what = loadError("values:\n  a: {foo: 1}\n  b: {add: [1, 2], dot: [[1,0,0], [0,1,0]]}\n");
    EXPECT_TRUE(hasError(what, "2:6", {"unknown operation", "track, normalize, parallel"}));
    EXPECT_TRUE(hasError(what, "3:6", {"one operation key", "'add'", "'dot'"}));
}

TEST(LoadBad, YamlSyntaxErrorHasPosition) {
    const std::string what = loadError("values:\n  a: [1, 2, 3]]\n");
    EXPECT_TRUE(allLinesAre(what, "error"));
    EXPECT_TRUE(hasError(what, "2:15", {"YAML syntax"}));
}

TEST(LoadBad, YamlSyntaxErrorInFlowMappingHasPosition) {
    const std::string what = loadError("values: {a: 1, b: 2}}\n");
    EXPECT_TRUE(hasError(what, "1:21", {"YAML syntax"}));
}

TEST(LoadBad, YamlUndefinedAnchor) {
    const std::string what = loadError("values:\n  v: [1, 0, 0]\n  w: *nope\n");
    EXPECT_TRUE(hasError(what, "3:6", {"YAML syntax", "anchor"}));
}

TEST(LoadBad, RootMustBeAMapping) {
    EXPECT_TRUE(hasError(loadError("[1, 2]\n"), "1:1", {"must be a mapping"}));
    // An empty file has no position at all; the message still names the file.
    EXPECT_EQ(loadError("").rfind("test.yaml: error: a scene file must be a mapping", 0), 0u);
}

TEST(LoadBad, UnsupportedVersion) {
    EXPECT_TRUE(hasError(loadError("cgem: 2\n"), "1:7", {"unsupported scene format version", "cgem: 1"}));
    EXPECT_TRUE(hasError(loadError("cgem: one\n"), "1:7", {"unsupported scene format version"}));
}

TEST(LoadBad, DuplicateKeys) {
    EXPECT_TRUE(hasError(loadError("settings:\n  fps: 30\n  fps: 25\n"), "3:3", {"duplicate key 'fps' in settings"}));
    EXPECT_TRUE(hasError(loadError("settings: {}\nsettings: {}\n"), "2:1", {"duplicate key 'settings' in top level"}));
    EXPECT_TRUE(hasError(loadError("values:\n  a: [1, 2, 3]\n  a: [1, 2, 3]\n"), "3:3", {"'a' is defined twice"}));
    EXPECT_TRUE(hasError(loadError("objects:\n  - arrow: {to: [1,0,0], to: [0,1,0]}\n"), "2:26",
                         {"duplicate key 'to' in arrow"}));
    EXPECT_TRUE(
        hasError(loadError("values:\n  v: [1, 0, 0]\n  r: {rotate: v, axis: [0,0,1], axis: [1,0,0], angle: 1}\n"),
                 "3:33", {"duplicate key 'axis' in 'rotate' operation"}));
}

TEST(LoadBad, InvalidValueNames) {
    const std::string what = loadError("values:\n  pi: 3\n  2x: 1\n  my-value: 1\n  ok_name2: 1\n");
    EXPECT_TRUE(hasError(what, "2:3", {"'pi' is not a valid value name", "pi is reserved"}));
    EXPECT_TRUE(hasError(what, "3:3", {"'2x' is not a valid value name"}));
    EXPECT_TRUE(hasError(what, "4:3", {"'my-value' is not a valid value name"}));
    EXPECT_EQ(splitLines(what).size(), 3u);
}

TEST(LoadBad, SceneTooLarge) {
    const std::string big(kMaxSceneFileBytes + 1, '#');
    const std::string what = loadError(big);
    EXPECT_EQ(what.rfind("test.yaml: error: scene file is ", 0), 0u) << what;
    EXPECT_NE(what.find("limit"), std::string::npos);
}

// ---- bad input: settings --------------------------------------------------

TEST(LoadBad, NegativeAndZeroDuration) {
    EXPECT_EQ(loadError("settings: {duration: -1}\n"),
              "test.yaml:1:22: error: duration must be a number of seconds in (0, 3600]");
    EXPECT_TRUE(hasError(loadError("settings:\n  duration: 0\n"), "2:13", {"duration must be a number of seconds"}));
    EXPECT_TRUE(hasError(loadError("settings:\n  duration: 3601\n"), "2:13", {"(0, 3600]"}));
    EXPECT_TRUE(hasError(loadError("settings:\n  duration: long\n"), "2:13", {"duration"}));
}

TEST(LoadBad, ZeroAndBadFps) {
    EXPECT_EQ(loadError("settings:\n  fps: 0\n"), "test.yaml:2:8: error: fps must be a whole number in 1..240");
    EXPECT_TRUE(hasError(loadError("settings:\n  fps: -30\n"), "2:8", {"fps must be a whole number"}));
    EXPECT_TRUE(hasError(loadError("settings:\n  fps: 29.97\n"), "2:8", {"fps must be a whole number"}));
    EXPECT_TRUE(hasError(loadError("settings:\n  fps: 241\n"), "2:8", {"1..240"}));
}

TEST(LoadBad, ZeroAndBadSize) {
    EXPECT_EQ(loadError("settings: {size: [0, 720]}\n"),
              "test.yaml:1:18: error: size must be between 1 and 16384 pixels per side, got 0x720");
    EXPECT_TRUE(hasError(loadError("settings:\n  size: [1280, 0]\n"), "2:9", {"got 1280x0"}));
    EXPECT_TRUE(hasError(loadError("settings:\n  size: [1280, -720]\n"), "2:9", {"between 1 and 16384"}));
    EXPECT_TRUE(hasError(loadError("settings:\n  size: [20000, 10]\n"), "2:9", {"between 1 and 16384"}));
    EXPECT_TRUE(hasError(loadError("settings:\n  size: 1280\n"), "2:9", {"size must be [width, height]"}));
    EXPECT_TRUE(hasError(loadError("settings:\n  size: [1280, 720, 3]\n"), "2:9", {"size must be [width, height]"}));
    EXPECT_TRUE(hasError(loadError("settings:\n  size: [12.5, 720]\n"), "2:9", {"size must be [width, height]"}));
}

TEST(LoadBad, BadThemeAndSettingsShape) {
    EXPECT_TRUE(hasError(loadError("settings:\n  theme: sepia\n"), "2:10", {"theme must be light or dark"}));
    EXPECT_TRUE(hasError(loadError("settings: [1, 2]\n"), "1:11", {"settings must be a mapping"}));
}

TEST(LoadBad, BadColours) {
    const std::string what = loadError(
        "settings: {background: \"#12345\"}\n"
        "objects:\n"
        "  - point: {at: [0,0,0], color: chartreuse}\n"
        "  - point: {at: [0,0,0], color: [1, 0, 2]}\n"
        "  - point: {at: [0,0,0], color: [1, 0]}\n"
        "  - point: {at: [0,0,0], color: \"#gg0000\"}\n");
    EXPECT_TRUE(allLinesAre(what, "error"));
    EXPECT_TRUE(hasError(what, "1:24", {"expected a colour", "\"#rrggbb\""}));
    EXPECT_TRUE(hasError(what, "3:33", {"expected a colour", "red", "blue", "[r, g, b] in 0..1"}));
    EXPECT_TRUE(hasError(what, "4:33", {"expected a colour"}));
    EXPECT_TRUE(hasError(what, "5:33", {"expected a colour"}));
    EXPECT_TRUE(hasError(what, "6:33", {"expected a colour"}));
    EXPECT_EQ(splitLines(what).size(), 5u);
}

// ---- bad input: values and expressions -----------------------------------

TEST(LoadBad, RotateAngleGivenAVector) {
    const std::string what = loadError(
        "values:\n"
        "  v: [1, 0, 0]\n"
        "  Rv:\n"
        "    rotate: v\n"
        "    axis: [1, 2, 2]\n"
        "    angle: [1, 0, 0]\n");
    EXPECT_EQ(what, "test.yaml:6:12: error: the angle must be a number, got a vector");
}

TEST(LoadBad, NumberWhereAVectorIsExpected) {
    const std::string what = loadError(
        "values:\n"
        "  s: 2\n"
        "  v: {normalize: s}\n"
        "  w: {cross: [[1,0,0], 3]}\n"
        "  r: {rotate: 1, axis: [0,0,1], angle: 1}\n"
        "  q: {parallel: [1,0,0], axis: s}\n");
    EXPECT_TRUE(hasError(what, "3:18", {"normalize's operand must be a vector"}));
    EXPECT_TRUE(hasError(what, "4:24", {"cross operand must be a vector"}));
    EXPECT_TRUE(hasError(what, "5:15", {"the vector to rotate must be a vector"}));
    EXPECT_TRUE(hasError(what, "6:32", {"the axis must be a vector"}));
}

TEST(LoadBad, VectorWhereANumberIsExpected) {
    const std::string what = loadError(
        "values:\n"
        "  v: [1, 0, 0]\n"
        "  a: {scale: v, by: v}\n"
        "  b: {add: [1, v]}\n"
        "  c: {subtract: [v, 2]}\n");
    EXPECT_TRUE(hasError(what, "3:21", {"the factor 'by' must be a number"}));
    EXPECT_TRUE(hasError(what, "4:16", {"every term must be a number"}));
    EXPECT_TRUE(hasError(what, "5:21", {"every term must be a vector"}));
}

TEST(LoadBad, WrongTypesInObjectsAndCamera) {
    const std::string what = loadError(
        "values:\n"
        "  v: [1, 0, 0]\n"
        "camera:\n"
        "  orbit: {azimuth: v, distance: [1, 2, 3], target: 2}\n"
        "  fov: v\n"
        "objects:\n"
        "  - arrow: {to: 3}\n"
        "  - cone: {axis: [0,0,1], edge: [1,0,0], angle: [1,0,0]}\n"
        "  - point: {at: v, radius: v}\n");
    EXPECT_TRUE(allLinesAre(what, "error"));
    EXPECT_TRUE(hasError(what, "4:20", {"camera azimuth must be a number"}));
    EXPECT_TRUE(hasError(what, "4:33", {"camera distance must be a number"}));
    EXPECT_TRUE(hasError(what, "4:52", {"camera target must be a vector"}));
    EXPECT_TRUE(hasError(what, "5:8", {"camera fov must be a number"}));
    EXPECT_TRUE(hasError(what, "7:17", {"'to' must be a vector [x, y, z]"}));
    EXPECT_TRUE(hasError(what, "8:49", {"'angle' must be a number"}));
    EXPECT_TRUE(hasError(what, "9:28", {"'radius' must be a number"}));
    EXPECT_EQ(splitLines(what).size(), 7u);
}

TEST(LoadBad, MalformedVectorsAndScalars) {
    const std::string what = loadError("values:\n  v: [1, 2]\n  w: [1, x, 2]\n  s: 2 pies\n");
    EXPECT_TRUE(hasError(what, "2:6", {"a vector needs exactly 3 numbers", "got 2"}));
    EXPECT_TRUE(hasError(what, "3:10", {"vector component must be a number"}));
    EXPECT_TRUE(hasError(what, "4:6", {"expected a number", "got '2 pies'"}));
}

TEST(LoadBad, UndefinedNames) {
    const std::string what = loadError(
        "values:\n"
        "  x: {add: [why, 1]}\n"
        "  z: {scale: q, by: 2}\n"
        "camera:\n"
        "  orbit: {azimuth: spin}\n"
        "objects:\n"
        "  - arrow: {to: tip}\n");
    EXPECT_TRUE(allLinesAre(what, "error"));
    EXPECT_TRUE(hasError(what, "2:13", {"'why' is not defined", "define it under values:"}));
    EXPECT_TRUE(hasError(what, "3:14", {"'q' is not defined"}));
    EXPECT_TRUE(hasError(what, "5:20", {"'spin' is not defined"}));
    EXPECT_TRUE(hasError(what, "7:17", {"'tip' is not defined"}));
    EXPECT_EQ(splitLines(what).size(), 4u);
}

TEST(LoadBad, CycleAmongValuesListsTheCycle) {
    const std::string what = loadError(
        "values:\n"
        "  start: {add: [a, 1]}\n"
        "  a: {add: [b, 1]}\n"
        "  b: {add: [c, 1]}\n"
        "  c: {scale: a, by: 2}\n");
    EXPECT_EQ(what, "test.yaml:3:3: error: values depend on each other in a cycle: a -> b -> c -> a");
}

TEST(LoadBad, SelfReferenceIsACycle) {
    EXPECT_EQ(loadError("values:\n  a: {add: [a, 1]}\n"),
              "test.yaml:2:3: error: values depend on each other in a cycle: a -> a");
}

TEST(LoadBad, KeyframesOutOfOrder) {
    const std::string what = loadError("values:\n  t: {track: [[0, 0], [2, 1], [1, 2]]}\n");
    EXPECT_TRUE(hasError(what, "2:31", {"keyframes must be in increasing time order", "(1 s comes after 2 s)"}));
    EXPECT_EQ(splitLines(what).size(), 1u);
}

TEST(LoadBad, KeyframesAtTheSameTime) {
    const std::string what = loadError(
        "values:\n"
        "  t:\n"
        "    track:\n"
        "      - [0, 0]\n"
        "      - [1, 1]\n"
        "      - [1, 2]\n");
    EXPECT_TRUE(hasError(what, "6:9", {"increasing time order"}));
}

TEST(LoadBad, MalformedKeyframes) {
    const std::string what = loadError(
        "values:\n"
        "  t: {track: [[0, 0], [1]]}\n"
        "  s: {track: [[-1, 0]]}\n"
        "  u: {track: [[0, [1, 2, 3]], [1, 2]]}\n"
        "  w: {track: [[0, 0], [1, 1, bouncy]]}\n"
        "  e: {track: []}\n");
    EXPECT_TRUE(hasError(what, "2:23", {"a keyframe is [time, value] or [time, value, easing]"}));
    EXPECT_TRUE(hasError(what, "3:16", {"keyframe time must be a number of seconds >= 0"}));
    EXPECT_TRUE(hasError(what, "4:35", {"same kind of value", "holds vectors"}));
    EXPECT_TRUE(hasError(what, "5:30", {"unknown easing", "linear, ease-in, ease-out"}));
    EXPECT_TRUE(hasError(what, "6:14", {"track takes a list of keyframes"}));
}

TEST(LoadGood, VectorTrackMovesAPointComponentByComponent) {
    WarningLog log;
    const Scene s = load(
        "values:\n  p: {track: [[0, [0, 0, 0]], [2, [2, 4, -2], linear]]}\n"
        "objects:\n  - point: {at: p}\n",
        log);
    EXPECT_EQ(s.values[0].type, ValueType::Vector);
    EXPECT_EQ(evaluateValues(s, 0.5, log.sink()).at("p").vector, glm::dvec3(0.5, 1, -0.5));
    EXPECT_EQ(evaluateValues(s, 5.0, log.sink()).at("p").vector, glm::dvec3(2, 4, -2));
}

TEST(LoadBad, MissingRequiredProperties) {
    const std::string what = loadError(
        "objects:\n"
        "  - arrow: {from: [0,0,0]}\n"
        "  - line: {to: [1,0,0]}\n"
        "  - cone: {axis: [0,0,1]}\n"
        "  - arc: {start: [1,0,0]}\n"
        "  - disk: {radius: 1}\n"
        "  - point: {radius: 1}\n");
    EXPECT_TRUE(allLinesAre(what, "error"));
    EXPECT_TRUE(hasError(what, "2:5", {"arrow needs 'to'"}));
    EXPECT_TRUE(hasError(what, "3:5", {"line needs 'from'"}));
    EXPECT_TRUE(hasError(what, "4:5", {"cone needs 'edge'"}));
    EXPECT_TRUE(hasError(what, "5:5", {"arc needs 'axis'"}));
    EXPECT_TRUE(hasError(what, "6:5", {"disk needs 'normal'"}));
    EXPECT_TRUE(hasError(what, "7:5", {"point needs 'at'"}));
    EXPECT_EQ(splitLines(what).size(), 6u);
}

TEST(LoadBad, OperationMissingItsArguments) {
    const std::string what = loadError(
        "values:\n"
        "  v: [1, 0, 0]\n"
        "  r: {rotate: v, axis: [0,0,1]}\n"
        "  p: {parallel: v}\n"
        "  s: {scale: v}\n"
        "  c: {cross: [v]}\n"
        "  d: {add: v}\n");
    EXPECT_TRUE(hasError(what, "3:6", {"'rotate' needs 'angle'"}));
    EXPECT_TRUE(hasError(what, "4:6", {"'parallel' needs 'axis'"}));
    EXPECT_TRUE(hasError(what, "5:6", {"'scale' needs 'by'"}));
    EXPECT_TRUE(hasError(what, "6:14", {"'cross' takes a list of 2 operands"}));
    EXPECT_TRUE(hasError(what, "7:12", {"'add' takes a list of 2 to 16 operands"}));
}

TEST(LoadGood, AddTakesUpToSixteenOperands) {
    WarningLog log;
    const Scene s = load("values:\n  s: {add: [1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1]}\n", log);
    EXPECT_DOUBLE_EQ(evaluateValues(s, 0, log.sink()).at("s").scalar, 16.0);
}

TEST(LoadBad, DashedMustBeABoolean) {
    EXPECT_TRUE(hasError(loadError("objects:\n  - line: {from: [0,0,0], to: [1,0,0], dashed: yes}\n"), "2:48",
                         {"dashed must be true or false"}));
}

TEST(LoadBad, ZeroAxisLiteralIsAnErrorWithPosition) {
    const std::string what = loadError(
        "values:\n"
        "  v: [1, 0, 0]\n"
        "  Rv: {rotate: v, axis: [0, 0, 0], angle: 1}\n");
    EXPECT_TRUE(allLinesAre(what, "error"));
    EXPECT_TRUE(hasError(what, "3:25", {"zero vector"}));
}

TEST(LoadBad, ZeroAxisInObjectsAndFromNormalize) {
    EXPECT_TRUE(hasError(loadError("objects:\n  - disk: {normal: [0, 0, 0]}\n"), "2:20", {"zero vector"}));
    EXPECT_TRUE(
        hasError(loadError("objects:\n  - cone: {axis: [0, 0, 0], edge: [1, 0, 0]}\n"), "2:18", {"zero vector"}));
    EXPECT_TRUE(
        hasError(loadError("values:\n  n: {normalize: [0, 0, 0]}\n"), "2:6", {"cannot normalize a zero vector"}));
    // A computed zero axis is reported where it is used as an axis.
    EXPECT_TRUE(hasError(loadError("values:\n  v: [1, 0, 0]\n  c: {cross: [v, v]}\n  p: {perpendicular: v, axis: c}\n"),
                         "4:31", {"zero vector"}));
}

TEST(LoadBad, ZeroAxisOnlyAtTheEndIsCaughtAtLoad) {
    // The axis shrinks to zero at the last frame.
    const std::string what = loadError(
        "settings: {duration: 2}\n"
        "values:\n"
        "  k: {track: [[0, 1], [2, 0]]}\n"
        "  axis: {scale: [0, 0, 1], by: k}\n"
        "objects:\n"
        "  - disk: {normal: axis}\n");
    EXPECT_TRUE(hasError(what, "6:20", {"zero vector"}));
}

TEST(LoadBad, SeveralErrorsAreReportedTogether) {
    const std::string what = loadError(
        "settings:\n"
        "  size: [0, 720]\n"
        "  fps: 0\n"
        "  duration: -1\n"
        "  bogus: 1\n"
        "camera: {zoom: 3}\n"
        "values:\n"
        "  t: {track: [[1, 0], [0, 1]]}\n"
        "objects:\n"
        "  - cube: 1\n"
        "  - arrow: {from: [0,0,0]}\n"
        "  - point: {at: [0,0,0], color: mauve}\n"
        "colours: 3\n");
    EXPECT_TRUE(allLinesAre(what, "error"));
    EXPECT_TRUE(hasError(what, "13:1", {"unknown key 'colours' in top level"}));
    EXPECT_TRUE(hasError(what, "2:9", {"size must be between"}));
    EXPECT_TRUE(hasError(what, "3:8", {"fps"}));
    EXPECT_TRUE(hasError(what, "4:13", {"duration"}));
    EXPECT_TRUE(hasError(what, "5:3", {"unknown key 'bogus' in settings"}));
    EXPECT_TRUE(hasError(what, "6:10", {"unknown key 'zoom' in camera"}));
    EXPECT_TRUE(hasError(what, "8:23", {"increasing time order"}));
    EXPECT_TRUE(hasError(what, "10:5", {"unknown object kind 'cube'"}));
    EXPECT_TRUE(hasError(what, "11:5", {"arrow needs 'to'"}));
    EXPECT_TRUE(hasError(what, "12:33", {"expected a colour"}));
    EXPECT_EQ(splitLines(what).size(), 10u) << what;
}

TEST(LoadBad, SeveralTypeErrorsAreReportedTogether) {
    const std::string what = loadError(
        "values:\n"
        "  v: [1, 0, 0]\n"
        "  a: {rotate: v, axis: [0,0,1], angle: v}\n"
        "  b: {length: 3}\n"
        "  c: {dot: [v, 1]}\n");
    EXPECT_TRUE(hasError(what, "3:40", {"the angle must be a number"}));
    EXPECT_TRUE(hasError(what, "4:15", {"length's operand must be a vector"}));
    EXPECT_TRUE(hasError(what, "5:16", {"dot operand must be a vector"}));
    EXPECT_EQ(splitLines(what).size(), 3u);
}

// ---- parseNumber ----------------------------------------------------------

double parsed(const std::string& text) {
    double out = -12345;
    EXPECT_TRUE(parseNumber(text, out)) << "'" << text << "' should parse";
    return out;
}

TEST(ParseNumber, PlainDecimals) {
    EXPECT_EQ(parsed("1.5"), 1.5);
    EXPECT_EQ(parsed("-2"), -2.0);
    EXPECT_EQ(parsed("0"), 0.0);
    EXPECT_EQ(parsed("1e-3"), 1e-3);
    EXPECT_EQ(parsed(".5"), 0.5);
    EXPECT_EQ(parsed("  2.25  "), 2.25);
    EXPECT_EQ(parsed("0.1"), 0.1);
}

TEST(ParseNumber, AnglesWithUnits) {
    EXPECT_NEAR(parsed("90deg"), kPi / 2, 1e-15);
    EXPECT_NEAR(parsed("-45deg"), -kPi / 4, 1e-15);
    EXPECT_NEAR(parsed("180 deg"), kPi, 1e-15);
    EXPECT_NEAR(parsed("0.5deg"), 0.5 * kPi / 180, 1e-15);
    EXPECT_EQ(parsed("1.2rad"), 1.2);
    EXPECT_EQ(parsed("-3rad"), -3.0);
}

TEST(ParseNumber, MultiplesAndFractionsOfPi) {
    EXPECT_NEAR(parsed("pi"), kPi, 1e-15);
    EXPECT_NEAR(parsed("+pi"), kPi, 1e-15);
    EXPECT_NEAR(parsed("-pi"), -kPi, 1e-15);
    EXPECT_NEAR(parsed("2pi"), 2 * kPi, 1e-15);
    EXPECT_NEAR(parsed("2pi/3"), 2 * kPi / 3, 1e-15);
    EXPECT_NEAR(parsed("-pi/4"), -kPi / 4, 1e-15);
    EXPECT_NEAR(parsed("pi/2"), kPi / 2, 1e-15);
    EXPECT_NEAR(parsed("0.5pi"), kPi / 2, 1e-15);
    EXPECT_NEAR(parsed("pi/2rad"), kPi / 2, 1e-15);
    EXPECT_EQ(parsed("3/4"), 0.75);
    EXPECT_EQ(parsed("-3/4"), -0.75);
    EXPECT_EQ(parsed("1/8"), 0.125);
}

TEST(ParseNumber, GarbageIsRejected) {
    for (const char* bad : {"",     "   ", "abc", "garbage", "1.5.2", "1,5",  "pi pi", "pipi", "2*pi",   "1/0",
                            "pi/0", "1/",  "/2",  "1/2/3",   "deg",   "rad",  "-",     "+",    "x90deg", "90degs",
                            "1e",   "nan", "inf", "-inf",    "1e999", "2pi3", "1/2pi", "one"}) {
        double out = 42;
        EXPECT_FALSE(parseNumber(bad, out)) << "'" << bad << "' parsed as " << out;
    }
}

// ---- loader bugs (see the report) ----------------------------------------
//
// These fail against src/scene/load_yaml.cpp as it stands; each names the
// position or message a user should see.

TEST(LoadBadPosition, TooManyOperandsMessageGivesTheLimit) {
    // add takes 2..16 operands; with 17 the message must not say "at least 2".
    const std::string what = loadError("values:\n  s: {add: [1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1]}\n");
    EXPECT_TRUE(hasError(what, "2:12", {"'add' takes a list of"}));
    EXPECT_NE(what.find("16"), std::string::npos) << what;
}

// Diagnostics on empty values: yaml-cpp gives an empty (null) block value the
// position of the *next* token; the loader must still name the empty key's line.

TEST(LoadBadPosition, EmptyValueIsReportedOnItsOwnLine) {
    const std::string what = loadError("values:\n  a:\n\n\n  b: 1\n");
    // The problem is 'a:' on line 2; 'b: 1' on line 5 is fine.
    EXPECT_EQ(what.rfind("test.yaml:2:", 0), 0u) << what;
    // Likewise an empty setting: 'fps:' is line 2, 'size' on line 3 is fine.
    const std::string fps = loadError("settings:\n  fps:\n  size: [10, 10]\n");
    EXPECT_EQ(fps.rfind("test.yaml:2:", 0), 0u) << fps;
}

TEST(LoadBadPosition, EmptyObjectBodyIsReportedOnItsOwnLine) {
    const std::string what = loadError("objects:\n  - arrow:\n  - axes:\n");
    // The arrow without properties is on line 2, not line 3 (the axes).
    EXPECT_EQ(what.rfind("test.yaml:2:", 0), 0u) << what;
}

TEST(LoadBadPosition, HexAndInfinityAreNotNumbers) {
    double v = 0;
    for (const char* s : {"0x10", "inf", "nan", "1e999", " 0x1e"}) EXPECT_FALSE(parseNumber(s, v)) << s;
    const std::string what = loadError("settings:\n  fps: 0x1e\n");
    EXPECT_TRUE(hasError(what, "2:8", {"fps must be"})) << what;
}

}  // namespace
}  // namespace cgem::scene
