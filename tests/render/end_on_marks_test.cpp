// The ⊙/⊗ sign over an arrow seen end-on: which arrows get it, which way it
// says they point, and what it draws.
#include "render/end_on_marks.hpp"

#include <gtest/gtest.h>

using namespace cgem;
using render::EndOnMark;

namespace {

// The camera on +z looking down at the origin.
DrawList lookingDown() {
    DrawList f;
    f.camera.eye = {0, 0, 8};
    f.camera.target = {0, 0, 0};
    f.camera.upHint = {0, 1, 0};
    return f;
}

ArrowPrim arrow(glm::dvec3 from, glm::dvec3 to, bool marked = true) {
    ArrowPrim a{from, to, 0.03, {{0.8f, 0.1f, 0.1f}, 1.0}};
    a.markEndOn = marked;
    return a;
}

TEST(EndOnMarks, OnlyMarkedArrowsNearTheLineOfSightAndTheSignSaysWhichWay) {
    DrawList f = lookingDown();
    f.primitives.push_back(arrow({0, 0, 0}, {0, 0, 1}));  // at the viewer: ⊙
    f.primitives.push_back(arrow({1, 0, 1}, {1, 0, 0}));  // away: ⊗
    f.primitives.push_back(arrow({0, 1, 0}, {0, 1, 1}, false));  // end-on but plain
    f.primitives.push_back(arrow({-1, 0, 0}, {-0.2, 0, 0.6}));  // 53° off the line of sight
    const std::vector<EndOnMark> marks = render::endOnMarks(f, 400, 300);
    ASSERT_EQ(marks.size(), 2u);
    EXPECT_EQ(marks[0].primitive, 0u);
    EXPECT_TRUE(marks[0].towardViewer);
    EXPECT_EQ(marks[1].primitive, 1u);
    EXPECT_FALSE(marks[1].towardViewer);
    EXPECT_DOUBLE_EQ(marks[0].opacity, 1.0);
    EXPECT_GE(marks[0].radiusPx, 10.0 * 300 / 720);
}

TEST(EndOnMarks, FadesInBetweenSeventeenAndThirteenDegrees) {
    auto opacityAt = [](double deg) {
        DrawList f = lookingDown();
        const double r = deg / 57.29577951308232;
        // Tilted about the y axis through the tip's line of sight (the tip is at the origin).
        f.primitives.push_back(arrow({-std::sin(r), 0, -std::cos(r)}, {0, 0, 0}));
        const auto marks = render::endOnMarks(f, 400, 300);
        return marks.empty() ? 0.0 : marks[0].opacity;
    };
    EXPECT_DOUBLE_EQ(opacityAt(5), 1.0);
    EXPECT_DOUBLE_EQ(opacityAt(12.9), 1.0);
    EXPECT_NEAR(opacityAt(15), 0.5, 0.02);
    EXPECT_DOUBLE_EQ(opacityAt(17.5), 0.0);
    EXPECT_DOUBLE_EQ(opacityAt(40), 0.0);
}

TEST(EndOnMarks, ADotForTowardsACrossForAway) {
    const Color white{1, 1, 1}, red{1, 0, 0};
    for (bool toward : {true, false}) {
        ImageRGBA8 image(64, 64);
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) image.set(x, y, Rgba8{0, 0, 255, 255});  // blue: what was there
        render::drawEndOnMark(image, EndOnMark{{32, 32}, 20, toward, red, 1.0, 0}, white);
        auto isRed = [&](int x, int y) { return image.at(x, y).r > 200 && image.at(x, y).g < 60; };
        auto isWhite = [&](int x, int y) { return image.at(x, y).r > 200 && image.at(x, y).g > 200; };
        SCOPED_TRACE(toward ? "⊙" : "⊗");
        EXPECT_TRUE(isRed(32, 32)) << "the centre is inked either way";
        EXPECT_TRUE(isRed(32 + 19, 32)) << "the ring";
        EXPECT_EQ(image.at(32 + 30, 32).b, 255) << "outside the ring nothing changes";
        // Half way out along the diagonal: on the cross's arm, between the dot and the ring.
        EXPECT_EQ(isRed(32 + 6, 32 + 6), !toward);
        EXPECT_EQ(isWhite(32 + 6, 32 + 6), toward);
        // Half way out along a side: no arm there either way; the ball behind is hidden.
        EXPECT_TRUE(isWhite(32 + 10, 32));
    }
}

}  // namespace
