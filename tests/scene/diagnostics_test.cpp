// No silent mistakes: type errors name both types at the operand, once (no
// cascade); undefined names suggest the nearest; tabs in indentation, keys past
// the end of the scene and ${...} in axes and matrix labels are reported with
// their positions.
#include "scene_test_support.hpp"

#include <string>

namespace cgem::scene {
namespace {

using test::hasError;
using test::hasWarning;
using test::loadError;
using test::splitLines;

// "line:column" of the first character of the `nth` occurrence of `needle` in `text`.
std::string pos(const std::string& text, const std::string& needle, int nth = 1) {
    size_t at = std::string::npos;
    for (size_t from = 0; nth-- > 0; from = at + 1) {
        at = text.find(needle, from);
        if (at == std::string::npos) throw std::logic_error("'" + needle + "' is not in the scene text");
    }
    const size_t lineStart = text.rfind('\n', at);
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    const size_t column = lineStart == std::string::npos ? at + 1 : at - lineStart;
    return std::to_string(line) + ":" + std::to_string(column);
}

TEST(PosHelper, FindsLineAndColumn) {
    EXPECT_EQ(pos("ab\ncd x", "x"), "2:4");
    EXPECT_EQ(pos("x\nx", "x", 2), "2:1");
}

// ---- type errors --------------------------------------------------------------

TEST(TypeErrors, MatrixWhereAVectorBelongsNamesBothTypesAtTheOperand) {
    const std::string scene =
        "values:\n"
        "  M: {rotation: {axis: z, angle: 1}}\n"
        "  r: {rotate: M, axis: z, angle: 1}\n"
        "  n: {normalize: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}\n"
        "  c: {cross: [x, identity]}\n";
    const std::string err = loadError(scene);
    EXPECT_TRUE(test::allLinesAre(err, "error"));
    EXPECT_TRUE(hasError(err, pos(scene, "M, axis"),
                         {"the vector to rotate must be a vector", "'M' is a matrix", "defined at test.yaml:2:3"}));
    EXPECT_TRUE(hasError(err, pos(scene, "[[1, 0, 0]"), {"must be a vector", "got a matrix"}));
    EXPECT_TRUE(hasError(err, pos(scene, "identity]"), {"must be a vector", "'identity' is a matrix"}));
    EXPECT_EQ(splitLines(err).size(), 3u) << err;
}

TEST(TypeErrors, VectorWhereAMatrixBelongsNamesBothTypesAtTheOperand) {
    const std::string scene =
        "values:\n"
        "  v: [1, 2, 3]\n"
        "  a: {apply: v, to: v}\n"
        "  t: {transpose: [1, 0, 0]}\n"
        "  p: {multiply: [identity, x]}\n"
        "  s: {add: [identity, v]}\n"
        "  d: {determinant: {cross: [x, y]}}\n";
    const std::string err = loadError(scene);
    EXPECT_TRUE(test::allLinesAre(err, "error"));
    EXPECT_TRUE(
        hasError(err, pos(scene, "v, to"), {"must be a matrix", "'v' is a vector", "defined at test.yaml:2:3"}));
    EXPECT_TRUE(hasError(err, pos(scene, "[1, 0, 0]"), {"must be a matrix", "got a vector"}));
    EXPECT_TRUE(hasError(err, pos(scene, "x]}"), {"every factor must be a matrix", "'x' is a vector"}));
    EXPECT_TRUE(hasError(err, pos(scene, "v]}", 1), {"every term must be a matrix", "'v' is a vector"}));
    EXPECT_TRUE(hasError(err, pos(scene, "{cross"), {"must be a matrix", "got a vector"}));
    EXPECT_EQ(splitLines(err).size(), 5u) << err;
}

TEST(TypeErrors, ObjectAndCameraPropertiesNameTheTypeOfANamedValue) {
    const std::string scene =
        "values:\n"
        "  M: {scaling: 2}\n"
        "  v: [1, 0, 0]\n"
        "camera: {eye: M, target: [0, 0, 0]}\n"
        "objects:\n"
        "  - arrow: {to: M}\n"
        "  - box: {matrix: v}\n"
        "  - matrix: {value: v}\n"
        "  - plane: {normal: M}\n";
    const std::string err = loadError(scene);
    EXPECT_TRUE(test::allLinesAre(err, "error"));
    EXPECT_TRUE(hasError(err, pos(scene, "M, target"), {"camera eye must be a vector", "'M' is a matrix"}));
    EXPECT_TRUE(hasError(err, pos(scene, "M}\n  - box"), {"'to' must be a vector", "'M' is a matrix"}));
    EXPECT_TRUE(hasError(err, pos(scene, "v}\n  - matrix"), {"'matrix' must be a matrix", "'v' is a vector"}));
    EXPECT_TRUE(hasError(err, pos(scene, "v}\n  - plane"), {"'value' must be a matrix", "'v' is a vector"}));
    EXPECT_TRUE(hasError(err, pos(scene, "M}\n", 2), {"'normal' must be a vector", "'M' is a matrix"}));
    EXPECT_EQ(splitLines(err).size(), 5u) << err;
}

// BUG (reported, not fixed here: src/ is not ours to edit): a property given a
// literal or an operation of the wrong type says what it wants but not what it
// got ("'to' must be a vector [x, y, z]"), unlike an operand ("..., got a
// matrix") or a named value ("..., but 'M' is a matrix"). GraphCheck::expect
// in src/scene/value_graph.cpp adds the type only for a Ref.
TEST(TypeErrors, ObjectAndCameraPropertiesNameTheTypeOfAnExpression) {
    const std::string scene =
        "camera: {eye: {scaling: 2}}\n"
        "objects:\n"
        "  - arrow: {to: {rotation: {axis: z, angle: 1}}}\n"
        "  - matrix: {value: [1, 2, 3]}\n"
        "  - point: {at: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], radius: {normalize: x}}\n";
    const std::string err = loadError(scene);
    EXPECT_TRUE(hasError(err, pos(scene, "{scaling"), {"camera eye must be a vector", "got a matrix"}));
    EXPECT_TRUE(hasError(err, pos(scene, "{rotation"), {"'to' must be a vector", "got a matrix"}));
    EXPECT_TRUE(hasError(err, pos(scene, "[1, 2, 3]"), {"'value' must be a matrix", "got a vector"}));
    EXPECT_TRUE(hasError(err, pos(scene, "[[1, 0, 0]"), {"'at' must be a vector", "got a matrix"}));
    EXPECT_TRUE(hasError(err, pos(scene, "{normalize"), {"'radius' must be a number", "got a vector"}));
    EXPECT_EQ(splitLines(err).size(), 5u) << err;
}

TEST(TypeErrors, OneTypeErrorDoesNotCascadeIntoValuesBuiltOnIt) {
    const std::string scene =
        "values:\n"
        "  v: [1, 0, 0]\n"
        "  bad: {cross: [1, v]}\n"
        "  uses: {rotate: v, axis: bad, angle: 1}\n"
        "  more: {add: [uses, bad]}\n"
        "  len: {length: more}\n"
        "  M: {rotation: {axis: bad, angle: len}}\n"
        "camera: {orbit: {target: more}}\n"
        "objects:\n"
        "  - arrow: {to: bad, label: \"${len}\"}\n"
        "  - box: {matrix: M}\n"
        "  - text: {text: \"${bad} ${M}\"}\n";
    const std::string err = loadError(scene);
    EXPECT_EQ(err, "test.yaml:" + pos(scene, "1, v") + ": error: cross operand must be a vector, got a number");
}

TEST(TypeErrors, UndefinedNameSuggestsTheNearestDefinedOrBuiltInName) {
    const std::string scene =
        "values:\n"
        "  theta: 1\n"
        "  r: {rotate: x, axis: z, angle: thetta}\n"
        "  M: {multiply: [identiy, identity]}\n"
        "objects:\n"
        "  - text: {text: \"${thetaa}\"}\n";
    const std::string err = loadError(scene);
    EXPECT_TRUE(hasError(err, pos(scene, "thetta"), {"'thetta' is not defined (did you mean 'theta'?)"}));
    EXPECT_TRUE(hasError(err, pos(scene, "identiy"), {"'identiy' is not defined (did you mean 'identity'?)"}));
    EXPECT_TRUE(hasError(err, pos(scene, "\"${thetaa}"), {"'thetaa' is not defined (did you mean 'theta'?)"}));
    EXPECT_EQ(splitLines(err).size(), 3u) << err;
    // Nothing near: no suggestion.
    const std::string far = loadError("values:\n  theta: 1\n  s: {sin: omega}\n");
    EXPECT_TRUE(hasError(far, "3:12", {"'omega' is not defined"}));
    EXPECT_EQ(far.find("did you mean"), std::string::npos) << far;
}

// ---- tabs ---------------------------------------------------------------------

TEST(Tabs, TabInIndentationIsAnErrorAtItsLineAndColumn) {
    const std::string err = loadError("settings:\n\tfps: 30\n");
    EXPECT_EQ(err, "test.yaml:2:1: error: tabs are not allowed in YAML indentation; indent with spaces");
    // After spaces, and on several lines: each is reported where its tab is.
    const std::string two = loadError("values:\n  a: 1\n  \tb: 2\nobjects:\n \t- point: {at: [0, 0, 0]}\n");
    EXPECT_TRUE(hasError(two, "3:3", {"tabs are not allowed in YAML indentation"}));
    EXPECT_TRUE(hasError(two, "5:2", {"tabs are not allowed in YAML indentation"}));
    EXPECT_EQ(splitLines(two).size(), 2u) << two;
}

TEST(Tabs, TabsAfterTheIndentationAreFine) {
    WarningLog log;
    const Scene s = test::load("values:\n  a:\t1\n  b: 2\t# a comment\n", log);
    const Environment env = evaluateValues(s, 0.0, log.sink());
    EXPECT_EQ(env.at("a").scalar, 1.0);
    EXPECT_EQ(env.at("b").scalar, 2.0);
}

// ---- keys after the end -------------------------------------------------------------

TEST(PastTheEnd, EveryKindOfKeyAfterTheEndWarnsWithItsPosition) {
    const std::string scene =
        "settings: {duration: 2}\n"
        "values:\n"
        "  theta: {track: [[0, 0], [2, 1], [3.5, 2]]}\n"
        "  p: {track: [[0, [0, 0, 0]], [2.5, [1, 0, 0]]]}\n"
        "camera:\n"
        "  keys:\n"
        "    - {time: 0, orbit: {azimuth: 0}}\n"
        "    - {time: 4, orbit: {azimuth: {track: [[0, 0], [6, 1]]}}}\n"
        "objects:\n"
        "  - point: {at: p, color: {track: [[0, red], [5, blue]]}}\n"
        "  - point: {at: [0, 0, 0], show: [1, 3]}\n"
        "  - point: {at: [1, 1, 1], show: [2.25, end]}\n"
        "  - point: {at: [1, 0, 1], show: [0, 2]}\n";
    WarningLog log;
    test::load(scene, log);
    EXPECT_TRUE(hasWarning(log, pos(scene, "[3.5, 2]"), {"keyframe at 3.5 s is after the end of the scene (2 s)"}));
    EXPECT_TRUE(hasWarning(log, pos(scene, "[2.5, [1"), {"keyframe at 2.5 s", "after the end"}));
    EXPECT_TRUE(hasWarning(log, pos(scene, "4, orbit"), {"camera key at 4 s", "after the end"}));
    EXPECT_TRUE(hasWarning(log, pos(scene, "[6, 1]"), {"keyframe at 6 s", "after the end"}));
    EXPECT_TRUE(hasWarning(log, pos(scene, "[5, blue]"), {"colour keyframe at 5 s", "after the end"}));
    EXPECT_TRUE(hasWarning(log, pos(scene, "3]}"), {"show's end at 3 s", "after the end"}));
    EXPECT_TRUE(hasWarning(log, pos(scene, "2.25"), {"show's start at 2.25 s", "after the end"}));
    // Keys at or before the end say nothing.
    EXPECT_EQ(log.messages.size(), 7u);
    for (const std::string& m : log.messages) EXPECT_EQ(m.find(" at 2 s "), std::string::npos) << m;
}

// ---- ${...} in axes and matrix labels ------------------------------------------------

TEST(LiveLabels, UndefinedNameInAxesOrMatrixLabelsIsAnErrorAtTheText) {
    const std::string scene =
        "values:\n"
        "  theta: 1\n"
        "objects:\n"
        "  - axes: {labels: [\"*x*\", \"*y* ${nope}\", \"*z*\"]}\n"
        "  - matrix: {value: identity, label: \"${missing} =\"}\n";
    const std::string err = loadError(scene);
    EXPECT_TRUE(test::allLinesAre(err, "error"));
    EXPECT_TRUE(hasError(err, pos(scene, "\"*y*"), {"'nope' is not defined"}));
    EXPECT_TRUE(hasError(err, pos(scene, "\"${missing}"), {"'missing' is not defined"}));
    EXPECT_EQ(splitLines(err).size(), 2u) << err;
}

TEST(LiveLabels, AxesAndMatrixLabelsShowTheLiveValue) {
    WarningLog log;
    const Scene s = test::load(
        "settings: {duration: 2}\n"
        "values:\n"
        "  theta: {track: [[0, 0], [2, 90deg, linear]]}\n"
        "  v: [0.5, -0.25, 2]\n"
        "objects:\n"
        "  - axes: {labels: [\"*x* ${theta:deg}\", \"*y*\", \"${v:.1}\"]}\n"
        "  - matrix: {value: identity, decimals: 2, label: \"*θ* = ${theta} ${theta:.0deg}\"}\n",
        log);
    for (double t : {0.0, 1.0, 2.0}) {
        const DrawList d = evaluate(s, t, log.sink());
        ASSERT_EQ(d.labels.size(), 3u);
        ASSERT_EQ(d.matrices.size(), 1u);
        char deg[32], rad[32], deg0[32];
        std::snprintf(deg, sizeof deg, "%.1f\u00B0", 45.0 * t);
        std::snprintf(rad, sizeof rad, "%.2f", 0.25 * std::acos(-1.0) * t);
        std::snprintf(deg0, sizeof deg0, "%.0f\u00B0", 45.0 * t);
        EXPECT_EQ(d.labels[0].markup, std::string("*x* ") + deg) << "t = " << t;
        EXPECT_EQ(d.labels[1].markup, "*y*");
        EXPECT_EQ(d.labels[2].markup, "(0.5, \u22120.2, 2.0)");  // a vector, one decimal, true minus
        // The matrix's decimals apply to its label's plain fields.
        EXPECT_EQ(d.matrices[0].label, std::string("*θ* = ") + rad + " " + deg0) << "t = " << t;
    }
    EXPECT_TRUE(log.messages.empty());
}

}  // namespace
}  // namespace cgem::scene
