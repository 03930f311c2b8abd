// lookAtFrame: the eye/target/up camera form.
#include "camera_test_support.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <limits>
#include <vector>

namespace cgem::math {
namespace {

struct Placement {
    glm::dvec3 eye, target, upHint;
};

std::vector<Placement> randomPlacements(unsigned seed = 31u) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> coord(-20.0, 20.0);
    std::vector<Placement> out;
    while (out.size() < 500) {
        Placement p{{coord(rng), coord(rng), coord(rng)},
                    {coord(rng), coord(rng), coord(rng)},
                    {coord(rng), coord(rng), coord(rng)}};
        const glm::dvec3 view = glm::normalize(p.target - p.eye);
        if (glm::length(glm::cross(view, glm::normalize(p.upHint))) < 1e-3) continue;  // not the guard's case
        out.push_back(p);
    }
    return out;
}

TEST(LookAtFrame, BackPointsFromTargetToEyeAndDistanceIsTheirSeparation) {
    for (const Placement& p : randomPlacements()) {
        const std::optional<LookAt> look = lookAtFrame(p.eye, p.target, p.upHint);
        ASSERT_TRUE(look.has_value());
        ASSERT_TRUE(test::vecNear(look->frame.back, glm::normalize(p.eye - p.target), 1e-15));
        ASSERT_NEAR(look->distance, glm::distance(p.eye, p.target), 1e-15 * glm::distance(p.eye, p.target));
        // The eye is where the frame and distance put it.
        ASSERT_TRUE(test::vecNear(p.target + look->distance * look->frame.back, p.eye, 1e-13));
    }
}

TEST(LookAtFrame, IsOrthonormalRightHanded) {
    for (const Placement& p : randomPlacements())
        ASSERT_TRUE(test::isOrthonormalRightHanded(lookAtFrame(p.eye, p.target, p.upHint)->frame, 1e-15));
}

TEST(LookAtFrame, RightIsPerpendicularToUpHintAndUpLeansTowardsIt) {
    for (const Placement& p : randomPlacements()) {
        const ViewFrame f = lookAtFrame(p.eye, p.target, p.upHint)->frame;
        const glm::dvec3 hint = glm::normalize(p.upHint);
        ASSERT_NEAR(glm::dot(f.right, hint), 0.0, 1e-15);
        ASSERT_GT(glm::dot(f.up, hint), 1e-3);  // upright, not upside down
        // up is the hint's part perpendicular to the view, normalized.
        const glm::dvec3 perp = hint - glm::dot(hint, f.back) * f.back;
        ASSERT_TRUE(test::vecNear(f.up, glm::normalize(perp), 1e-12));
    }
}

TEST(LookAtFrame, MatchesGlmLookAtAndLookAtGuarded) {
    // glm::lookAt's rows are right, up and back; its translation puts the eye at the origin.
    for (const Placement& p : randomPlacements()) {
        const ViewFrame f = lookAtFrame(p.eye, p.target, p.upHint)->frame;
        for (const glm::dmat4& m : {glm::lookAt(p.eye, p.target, p.upHint), lookAtGuarded(p.eye, p.target, p.upHint)}) {
            const glm::dmat3 rows = glm::transpose(glm::dmat3(m));
            ASSERT_TRUE(test::vecNear(rows[0], f.right, 1e-14));
            ASSERT_TRUE(test::vecNear(rows[1], f.up, 1e-14));
            ASSERT_TRUE(test::vecNear(rows[2], f.back, 1e-14));
        }
    }
}

TEST(LookAtFrame, UpHintAlongTheViewFallsBackLikeLookAtGuarded) {
    std::mt19937 rng(8u);
    for (int i = 0; i < 200; ++i) {
        const glm::dvec3 eye = 5.0 * test::randomUnit(rng), target = test::randomUnit(rng);
        const glm::dvec3 view = glm::normalize(target - eye);
        for (const glm::dvec3& hint :
             {view, -3.0 * view, glm::normalize(view + 1e-9 * test::randomUnit(rng)), glm::dvec3(0)}) {
            const std::optional<LookAt> look = lookAtFrame(eye, target, hint);
            ASSERT_TRUE(look.has_value());
            const ViewFrame& f = look->frame;
            ASSERT_TRUE(test::isOrthonormalRightHanded(f, 1e-14)) << test::str(f);
            const glm::dmat3 rows = glm::transpose(glm::dmat3(lookAtGuarded(eye, target, hint)));
            ASSERT_TRUE(test::vecNear(f.up, guardedUp(target - eye, hint), 1e-14));
            ASSERT_TRUE(test::frameNear(f, {rows[0], rows[1], rows[2]}, 1e-14));
            // Deterministic: the same for any degenerate hint along the view.
            ASSERT_TRUE(test::frameNear(f, lookAtFrame(eye, target, view)->frame, 1e-14));
        }
    }
}

TEST(LookAtFrame, StraightDownWithZUpUsesTheFallback) {
    // Looking straight down -z with up z: the world y axis is least aligned, so up = y.
    const std::optional<LookAt> look = lookAtFrame({0, 0, 4}, {0, 0, 0}, {0, 0, 1});
    ASSERT_TRUE(look.has_value());
    EXPECT_EQ(look->distance, 4.0);
    EXPECT_TRUE(test::frameNear(look->frame, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, 1e-15)) << test::str(look->frame);
}

TEST(LookAtFrame, EyeAtTargetIsReported) {
    const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(lookAtFrame({1, 2, 3}, {1, 2, 3}, {0, 0, 1}).has_value());
    EXPECT_FALSE(lookAtFrame({0, 0, 0}, {-0.0, 0, -0.0}, {0, 0, 1}).has_value());
    EXPECT_FALSE(lookAtFrame({inf, 0, 0}, {0, 0, 0}, {0, 0, 1}).has_value());
    EXPECT_FALSE(lookAtFrame({0, 0, 0}, {0, nan, 0}, {0, 0, 1}).has_value());
    EXPECT_FALSE(lookAtFrame({1e308, 0, 0}, {-1e308, 0, 0}, {0, 0, 1}).has_value());  // overflows
    // The smallest separation that exists is still a direction.
    const double tiny = std::numeric_limits<double>::denorm_min();
    EXPECT_TRUE(lookAtFrame({tiny, 0, 0}, {0, 0, 0}, {0, 0, 1}).has_value());
}

TEST(LookAtFrame, TinyAndHugeSeparationsKeepFullPrecision) {
    for (double scale : {1e-200, 1e-160, 1.0, 1e160, 1e300}) {
        const std::optional<LookAt> exact = lookAtFrame(scale * glm::dvec3(0, 3, 4), glm::dvec3(0), {0, 0, 1});
        ASSERT_TRUE(exact.has_value()) << scale;
        EXPECT_NEAR(exact->distance / (5.0 * scale), 1.0, 1e-15) << scale;
        EXPECT_TRUE(test::vecNear(exact->frame.back, {0, 0.6, 0.8}, 1e-15)) << scale;
        EXPECT_TRUE(test::isOrthonormalRightHanded(exact->frame, 1e-15)) << scale;
    }
}

}  // namespace
}  // namespace cgem::math
