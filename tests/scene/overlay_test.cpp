// Screen-space text with live numbers, and the matrix overlay.
#include "math/rotation.hpp"
#include "scene/palette.hpp"
#include "scene/text_template.hpp"
#include "scene_test_support.hpp"

#include <cmath>

namespace cgem::scene {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Reads back a number formatted with a true minus sign.
double readBack(std::string s) {
    if (s.rfind("\u2212", 0) == 0) s = "-" + s.substr(3);
    return std::stod(s);
}

TEST(TextTemplate, ParsesFieldsAndFormats) {
    const auto f = parseTemplate("θ = ${theta:deg}, |v| = ${len:.2}, v = ${v}");
    ASSERT_EQ(f.size(), 3u);
    EXPECT_EQ(f[0].name, "theta");
    EXPECT_TRUE(f[0].degrees);
    EXPECT_EQ(f[1].decimals, 2);
    EXPECT_EQ(f[2].decimals, -1);
    EXPECT_EQ(formatNumber(2 * kPi / 3, f[0], 3), "120.0\u00B0");
    EXPECT_EQ(formatNumber(-1.23456, f[1], 3), "\u22121.23");
    EXPECT_EQ(formatNumber(-0.0001, f[1], 3), "0.00");  // no negative zero
    EXPECT_EQ(formatNumber(0.5, f[2], 3), "0.500");
}

TEST(TextTemplate, MalformedFieldsAreErrors) {
    for (const char* bad : {"${theta", "${}", "${a b}", "${x:.}", "${x:2}", "${x:.2rad}"})
        EXPECT_THROW(parseTemplate(bad), InputError) << bad;
}

TEST(Overlay, TextShowsTheValueAtEachTime) {
    WarningLog log;
    const Scene s = test::load(
        "values:\n  theta: {track: [[0, 0], [1, 90deg, linear]]}\n"
        "objects:\n  - text: {text: \"θ = ${theta:deg}\", position: [-10, 20], anchor: top-right}\n",
        log);
    const DrawList d = evaluate(s, 0.5, log.sink());
    ASSERT_EQ(d.texts.size(), 1u);
    EXPECT_EQ(d.texts[0].markup, "θ = 45.0\u00B0");
    EXPECT_EQ(d.texts[0].positionPx, glm::dvec2(-10, 20));
    EXPECT_EQ(d.texts[0].halign, HAlign::Right);
    EXPECT_EQ(d.texts[0].valign, VAlign::Top);
}

TEST(Overlay, UndefinedNameInTextIsAnErrorWithPosition) {
    EXPECT_TRUE(test::hasError(test::loadError("objects:\n  - text: {text: \"${nope}\"}\n"), "2:18",
                               {"'nope' is not defined"}));
    const std::string unclosed = test::loadError("objects:\n  - text: {text: \"${x\"}\n");
    EXPECT_TRUE(test::hasError(unclosed, "2:18", {"unclosed"}));
    EXPECT_EQ(unclosed.find('\n'), std::string::npos) << "reported once: " << unclosed;
}

TEST(Overlay, MatrixShowsTheRotationMatrixColumnByColumn) {
    WarningLog log;
    const Scene s = test::load(R"(
values:
  a: {normalize: [1, 2, 2]}
  theta: {track: [[0, 0], [2, 2pi/3]]}
  Rx: {rotate: [1, 0, 0], axis: a, angle: theta}
  Ry: {rotate: [0, 1, 0], axis: a, angle: theta}
  Rz: {rotate: [0, 0, 1], axis: a, angle: theta}
objects:
  - matrix: {columns: [Rx, Ry, Rz], colors: [purple, green, orange], decimals: 4, label: "**M**_R ="}
)",
                               log);
    for (double t : {0.0, 0.7, 1.3, 2.0}) {
        const DrawList d = evaluate(s, t, log.sink());
        ASSERT_EQ(d.matrices.size(), 1u);
        const ScreenMatrix& shown = d.matrices[0];
        const double theta = evaluateValues(s, t, log.sink()).at("theta").scalar;
        const math::Mat3 m = math::rotationMatrix(glm::normalize(glm::dvec3(1, 2, 2)), theta);
        for (size_t c = 0; c < 3; ++c)
            for (size_t r = 0; r < 3; ++r)
                EXPECT_NEAR(readBack(shown.entries[r][c]), m[static_cast<int>(c)][static_cast<int>(r)], 0.5e-4 + 1e-12)
                    << "t=" << t << " col " << c << " row " << r;
        EXPECT_EQ(shown.decimals, 4);
        // One colour per column, as given.
        EXPECT_EQ(shown.columnColors[0], palette().at("purple"));
        EXPECT_EQ(shown.columnColors[2], palette().at("orange"));
        EXPECT_NE(shown.columnColors[0], shown.columnColors[1]);
        EXPECT_NE(shown.columnColors[1], shown.columnColors[2]);
        EXPECT_EQ(shown.label, "**M**_R =");
    }
}

TEST(Overlay, MatrixNeedsThreeColumns) {
    EXPECT_TRUE(
        test::hasError(test::loadError("objects:\n  - matrix: {columns: [[1,0,0]]}\n"), "2:23", {"three vectors"}));
    EXPECT_TRUE(
        test::hasError(test::loadError("objects:\n  - matrix: {}\n"), "2:5", {"either value (a matrix) or columns"}));
}

}  // namespace
}  // namespace cgem::scene
