// levelFrame: removing roll so the horizon stays level.
#include "camera_test_support.hpp"

#include "math/rotation.hpp"

#include <vector>

namespace cgem::math {
namespace {

using test::kPi;

struct Case {
    glm::dvec3 back, up, fallbackRight;
};

// Random unit back and up at least ~0.06 deg apart from parallel, random unit fallbacks.
std::vector<Case> randomCases(unsigned seed = 23u) {
    std::mt19937 rng(seed);
    std::vector<Case> out;
    while (out.size() < 500) {
        const Case c{test::randomUnit(rng), test::randomUnit(rng), test::randomUnit(rng)};
        if (glm::length(glm::cross(c.back, c.up)) < 1e-3) continue;
        out.push_back(c);
    }
    return out;
}

// A frame rolled right-handedly about its own back vector.
ViewFrame rolled(const ViewFrame& f, double angleRad) {
    return {rotateAbout(f.right, f.back, angleRad), rotateAbout(f.up, f.back, angleRad), f.back};
}

TEST(LevelFrame, KeepsBackAndMakesRightHorizontal) {
    for (const Case& c : randomCases()) {
        const ViewFrame f = levelFrame(c.back, c.up, c.fallbackRight);
        ASSERT_EQ(f.back, c.back);
        ASSERT_NEAR(glm::dot(f.right, c.up), 0.0, 1e-15);
        ASSERT_TRUE(test::isOrthonormalRightHanded(f, 1e-14));
        ASSERT_GT(glm::dot(f.up, c.up), 0.0);  // upright
        // up is unitUp's part perpendicular to the view, normalized; the fallback plays no part.
        ASSERT_TRUE(test::vecNear(f.up, glm::normalize(perpendicularPart(c.up, c.back)), 1e-13));
        ASSERT_TRUE(test::frameNear(levelFrame(c.back, c.up, -c.fallbackRight), f, 0));
    }
}

TEST(LevelFrame, AgreesWithLookAtFrameWithTheSameUp) {
    for (const Case& c : randomCases()) {
        const std::optional<LookAt> look = lookAtFrame(c.back, glm::dvec3(0), c.up);
        ASSERT_TRUE(look.has_value());
        ASSERT_TRUE(test::frameNear(levelFrame(c.back, c.up, c.fallbackRight), look->frame, 1e-14));
    }
}

TEST(LevelFrame, LeavesOrbitFramesUnchanged) {
    // An orbit has no roll about its pole: levelling it changes nothing.
    std::mt19937 rng(4u);
    std::uniform_real_distribution<double> az(-kPi, kPi), el(-1.5, 1.5);
    for (int i = 0; i < 300; ++i) {
        const glm::dvec3 pole = test::randomUnit(rng);
        const ViewFrame f = orbitFrameAbout(pole, test::randomUnit(rng), az(rng), el(rng));
        ASSERT_TRUE(test::frameNear(levelFrame(f, pole), f, 1e-14));
        ASSERT_TRUE(test::frameNear(levelFrame(f.back, pole, test::randomUnit(rng)), f, 1e-14));
    }
}

TEST(LevelFrame, RemovesAnyRoll) {
    std::mt19937 rng(6u);
    std::uniform_real_distribution<double> az(-kPi, kPi), el(-1.5, 1.5), roll(-kPi, kPi);
    for (int i = 0; i < 300; ++i) {
        const glm::dvec3 pole = test::randomUnit(rng);
        const ViewFrame level = orbitFrameAbout(pole, test::randomUnit(rng), az(rng), el(rng));
        for (double angle : {roll(rng), 0.3, -2.0, kPi - 1e-3, -kPi + 1e-3}) {
            const ViewFrame f = levelFrame(rolled(level, angle), pole);
            ASSERT_TRUE(test::frameNear(f, level, 1e-13)) << "roll " << angle;
        }
    }
}

TEST(LevelFrame, BackAlongUpKeepsTheFallbackRight) {
    std::mt19937 rng(12u);
    for (int i = 0; i < 200; ++i) {
        const glm::dvec3 up = test::randomUnit(rng);
        const glm::dvec3 side = glm::normalize(glm::cross(up, test::randomUnit(rng)));
        const glm::dvec3 hint = test::randomUnit(rng);
        for (const glm::dvec3& back : {up, -up, glm::normalize(up + 1e-8 * side), glm::normalize(-up + 5e-7 * side)}) {
            const ViewFrame f = levelFrame(back, up, hint);
            ASSERT_EQ(f.back, back);
            ASSERT_TRUE(test::isOrthonormalRightHanded(f, 1e-14));
            ASSERT_TRUE(test::vecNear(f.right, glm::normalize(perpendicularPart(hint, back)), 1e-14));
            ASSERT_TRUE(test::frameNear(f, lookAlongFrame(back, hint), 0));
        }
        // A fallback right already perpendicular to back is kept as it is.
        ASSERT_TRUE(test::vecNear(levelFrame(up, up, side).right, side, 1e-15));
    }
}

TEST(LevelFrame, JustOutsideTheToleranceIsLevel) {
    const glm::dvec3 up(0, 0, 1);
    for (double angle : {2e-6, 1e-5, 1e-3}) {
        const glm::dvec3 back(std::sin(angle), 0, std::cos(angle));  // tilted towards +x
        const ViewFrame f = levelFrame(back, up, {1, 0, 0});
        EXPECT_TRUE(test::vecNear(f.right, {0, 1, 0}, 1e-9)) << angle;  // not the fallback x
        EXPECT_NEAR(glm::dot(f.right, up), 0.0, 1e-15) << angle;
    }
}

TEST(LevelFrame, FallbackRightAlongBackStillGivesADeterministicFrame) {
    for (const glm::dvec3& axis : {glm::dvec3(0, 0, 1), glm::dvec3(0, 0, -1), glm::dvec3(1, 0, 0)}) {
        const ViewFrame f = levelFrame(axis, axis, axis);
        EXPECT_TRUE(test::isOrthonormalRightHanded(f, 1e-15)) << test::str(f);
        EXPECT_TRUE(test::frameNear(f, lookAlongFrame(axis, axis), 0));
        EXPECT_TRUE(test::frameNear(levelFrame(axis, axis, -axis), f, 0));
    }
}

TEST(LevelFrame, OverloadUsesTheFramesOwnRightAsFallback) {
    const ViewFrame straightDown = lookAlongFrame({0, 0, 1}, {1, 1, 0});
    EXPECT_TRUE(test::frameNear(levelFrame(straightDown, {0, 0, 1}), straightDown, 1e-15));
    const ViewFrame f = rolled(orbitFrame(0.4, 0.3), 0.5);
    EXPECT_TRUE(test::frameNear(levelFrame(f, {0, 0, 1}), orbitFrame(0.4, 0.3), 1e-14));
}

TEST(LevelFrame, SlerpedMovesKeepTheHorizonLevel) {
    // A move between two orbits about a tilted pole: the slerp rolls the camera on
    // the way, levelFrame takes the roll out and keeps the slerp's view direction.
    const glm::dvec3 pole = glm::normalize(glm::dvec3(1, 2, 2)), reference(1, 0, 0);
    const ViewFrame a = orbitFrameAbout(pole, reference, -0.5, 0.3), b = orbitFrameAbout(pole, reference, 2.0, 1.1);
    const glm::dquat qa = orientationOf(a), qb = orientationOf(b);
    double largestRoll = 0;
    for (int i = 0; i <= 20; ++i) {
        const double u = i / 20.0;
        const ViewFrame slerped = frameOf(slerpShortest(qa, qb, u));
        const ViewFrame f = levelFrame(slerped, pole);
        ASSERT_EQ(f.back, slerped.back);
        ASSERT_NEAR(glm::dot(f.right, pole), 0.0, 1e-15) << "u " << u;
        ASSERT_GT(glm::dot(f.up, pole), 0.0);
        largestRoll = std::max(largestRoll, angleBetween(f.right, slerped.right));
    }
    EXPECT_GT(largestRoll, 0.05);  // the slerp alone would tilt the horizon
    EXPECT_TRUE(test::frameNear(levelFrame(frameOf(qa), pole), a, 1e-14));
    EXPECT_TRUE(test::frameNear(levelFrame(frameOf(qb), pole), b, 1e-14));
}

}  // namespace
}  // namespace cgem::math
