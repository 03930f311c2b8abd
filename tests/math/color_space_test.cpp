// sRGB <-> OKLab against Björn Ottosson's published values, and the property
// colour tracks rely on: a blend in OKLab keeps its lightness between the ends.
#include "math/color_space.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

using namespace cgem::math;

namespace {
void expectNear(const glm::dvec3& a, const glm::dvec3& b, double tol) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tol) << "component " << i;
}
}  // namespace

TEST(OkLab, KnownColours) {
    // https://bottosson.github.io/posts/oklab/ (the table of sRGB primaries).
    expectNear(oklabFromSrgb({1, 1, 1}), {1.0, 0.0, 0.0}, 1e-4);
    expectNear(oklabFromSrgb({0, 0, 0}), {0.0, 0.0, 0.0}, 1e-12);
    expectNear(oklabFromSrgb({1, 0, 0}), {0.627955, 0.224863, 0.125846}, 1e-5);
    expectNear(oklabFromSrgb({0, 1, 0}), {0.866440, -0.233888, 0.179498}, 1e-5);
    expectNear(oklabFromSrgb({0, 0, 1}), {0.452014, -0.032457, -0.311528}, 1e-5);
}

TEST(OkLab, RoundTripsEveryColourInGamut) {
    std::srand(7);
    for (int i = 0; i < 2000; ++i) {
        const glm::dvec3 c(std::rand() / double(RAND_MAX), std::rand() / double(RAND_MAX),
                           std::rand() / double(RAND_MAX));
        expectNear(srgbFromOklab(oklabFromSrgb(c)), c, 1e-12);
    }
}

TEST(OkLab, RedToGreenPassesThroughYellowNotBrown) {
    const glm::dvec3 red = oklabFromSrgb({1, 0, 0}), green = oklabFromSrgb({0, 1, 0});
    const glm::dvec3 mid = srgbFromOklab(0.5 * (red + green));
    // The sRGB average (0.5, 0.5, 0) is a dark olive brown; OKLab's midpoint is
    // as light as the ends' average and clearly yellow: red and green high, blue low.
    EXPECT_NEAR(oklabFromSrgb(mid).x, 0.5 * (red.x + green.x), 1e-3);
    EXPECT_GT(oklabFromSrgb(mid).x, oklabFromSrgb({0.5, 0.5, 0}).x + 0.1);
    EXPECT_GT(mid.x, 0.7);
    EXPECT_GT(mid.y, 0.6);
    EXPECT_LT(mid.z, 0.2);
}

TEST(OkLab, OutOfGamutIsClamped) {
    const glm::dvec3 c = srgbFromOklab({0.7, 0.4, 0.4});  // far outside sRGB
    for (int i = 0; i < 3; ++i) {
        EXPECT_GE(c[i], 0.0);
        EXPECT_LE(c[i], 1.0);
    }
}
