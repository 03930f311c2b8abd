// orbitFrameAbout: orbiting with any unit axis as "up".
#include "camera_test_support.hpp"

#include "math/rotation.hpp"

#include <vector>

namespace cgem::math {
namespace {

using test::kPi;

struct Orbit {
    glm::dvec3 pole, reference;
    double azimuthRad, elevationRad;
};

// Random poles and references (not near the pole), azimuths in (-pi, pi),
// elevations strictly between the poles.
std::vector<Orbit> randomOrbits(unsigned seed = 17u) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> az(-kPi, kPi), el(-1.5, 1.5), len(0.01, 100.0);
    std::vector<Orbit> out;
    while (out.size() < 500) {
        const glm::dvec3 pole = test::randomUnit(rng), ref = len(rng) * test::randomUnit(rng);
        if (glm::length(glm::cross(pole, glm::normalize(ref))) < 1e-2) continue;
        out.push_back({pole, ref, az(rng), el(rng)});
    }
    return out;
}

// The independent reading of the definition: the unit direction of azimuth 0.
glm::dvec3 azimuthZeroOf(const Orbit& o) { return glm::normalize(perpendicularPart(o.reference, o.pole)); }

TEST(OrbitFrameAbout, ZPoleAndXReferenceIsExactlyOrbitFrame) {
    std::vector<double> azimuths = {0, kPi / 2, kPi, -kPi / 2, 2 * kPi, -0.3, 1e-300, 123.456};
    std::vector<double> elevations = {0, kPi / 2, -kPi / 2, 0.35, -1.2, kPi, 1e-17};
    std::mt19937 rng(3u);
    std::uniform_real_distribution<double> any(-10.0, 10.0);
    for (int i = 0; i < 200; ++i) azimuths.push_back(any(rng)), elevations.push_back(any(rng));
    int compared = 0;
    for (double az : azimuths)
        for (double el : elevations) {
            const ViewFrame expected = orbitFrame(az, el);
            for (const glm::dvec3& reference : {glm::dvec3(1, 0, 0), glm::dvec3(2, 0, 0)}) {
                const ViewFrame f = orbitFrameAbout({0, 0, 1}, reference, az, el);
                // ==, component by component: equal to the last bit (up to the sign of a zero).
                ASSERT_EQ(f.right, expected.right) << "az " << az << ", el " << el;
                ASSERT_EQ(f.up, expected.up) << "az " << az << ", el " << el;
                ASSERT_EQ(f.back, expected.back) << "az " << az << ", el " << el;
                ++compared;
            }
        }
    EXPECT_EQ(compared, 2 * 208 * 207);
}

TEST(OrbitFrameAbout, ElevationIsTheAngleAboveThePlanePerpendicularToThePole) {
    for (const Orbit& o : randomOrbits()) {
        const glm::dvec3 back = orbitFrameAbout(o.pole, o.reference, o.azimuthRad, o.elevationRad).back;
        ASSERT_NEAR(kPi / 2 - angleBetween(back, o.pole), o.elevationRad, 1e-14);
    }
}

TEST(OrbitFrameAbout, AzimuthIsMeasuredFromTheReferenceRightHandedly) {
    for (const Orbit& o : randomOrbits()) {
        const glm::dvec3 back = orbitFrameAbout(o.pole, o.reference, o.azimuthRad, o.elevationRad).back;
        const glm::dvec3 zero = azimuthZeroOf(o), quarter = glm::cross(o.pole, zero);
        const double azimuth = std::atan2(glm::dot(back, quarter), glm::dot(back, zero));
        ASSERT_NEAR(azimuth, o.azimuthRad, 1e-13) << "elevation " << o.elevationRad;
        // Equivalently: the eye direction is azimuth 0 lifted by the elevation, turned about the pole.
        const glm::dvec3 lifted = std::cos(o.elevationRad) * zero + std::sin(o.elevationRad) * o.pole;
        ASSERT_TRUE(test::vecNear(back, rotateAbout(lifted, o.pole, o.azimuthRad), 1e-14));
    }
}

TEST(OrbitFrameAbout, IsALevelOrthonormalRightHandedFrame) {
    for (const Orbit& o : randomOrbits()) {
        const ViewFrame f = orbitFrameAbout(o.pole, o.reference, o.azimuthRad, o.elevationRad);
        ASSERT_TRUE(test::isOrthonormalRightHanded(f, 1e-14));
        ASSERT_NEAR(glm::dot(f.right, o.pole), 0.0, 1e-15);  // no roll
        ASSERT_GT(glm::dot(f.up, o.pole), 0.0);  // upright: cos(elevation) > 0
        ASSERT_NEAR(glm::dot(f.up, o.pole), std::cos(o.elevationRad), 1e-14);
    }
}

TEST(OrbitFrameAbout, QuarterTurnOfAzimuthIsPoleCrossReference) {
    const glm::dvec3 pole = glm::normalize(glm::dvec3(1, 2, 2)), reference(1.6, 0, 0);
    const glm::dvec3 zero = glm::normalize(perpendicularPart(reference, pole));
    EXPECT_TRUE(test::vecNear(orbitFrameAbout(pole, reference, 0, 0).back, zero, 1e-15));
    EXPECT_TRUE(test::vecNear(orbitFrameAbout(pole, reference, kPi / 2, 0).back, glm::cross(pole, zero), 1e-15));
    EXPECT_TRUE(test::vecNear(orbitFrameAbout(pole, reference, kPi, 0).back, -zero, 1e-15));
    EXPECT_TRUE(test::vecNear(orbitFrameAbout(pole, reference, 0, kPi / 2).back, pole, 1e-15));
    EXPECT_TRUE(test::vecNear(orbitFrameAbout(pole, reference, 0, -kPi / 2).back, -pole, 1e-15));
}

TEST(OrbitFrameAbout, OnlyTheReferencesPerpendicularDirectionMatters) {
    for (const Orbit& o : randomOrbits()) {
        const ViewFrame f = orbitFrameAbout(o.pole, o.reference, o.azimuthRad, o.elevationRad);
        for (const glm::dvec3& ref :
             {3.0 * o.reference + 5.0 * o.pole, 1e-150 * o.reference, 1e150 * o.reference, 1e-300 * o.reference,
              1e300 * o.reference, glm::normalize(perpendicularPart(o.reference, o.pole))})
            ASSERT_TRUE(test::frameNear(orbitFrameAbout(o.pole, ref, o.azimuthRad, o.elevationRad), f, 1e-13));
    }
}

TEST(OrbitFrameAbout, OverThePolesRightKeepsTheAzimuthsHeading) {
    for (const Orbit& o : randomOrbits()) {
        for (double el : {kPi / 2, -kPi / 2}) {
            const ViewFrame f = orbitFrameAbout(o.pole, o.reference, o.azimuthRad, el);
            ASSERT_TRUE(test::isOrthonormalRightHanded(f, 1e-14));
            ASSERT_TRUE(test::vecNear(f.back, el > 0 ? o.pole : -o.pole, 1e-15));
            // The same right vector as just below the pole.
            const ViewFrame below = orbitFrameAbout(o.pole, o.reference, o.azimuthRad, el * (1 - 1e-9));
            ASSERT_TRUE(test::vecNear(f.right, below.right, 1e-15));
        }
    }
}

TEST(OrbitFrameAbout, ReferenceAlongThePoleFallsBackToXThenY) {
    struct Case {
        glm::dvec3 pole, reference, expectedZero;
    };
    const glm::dvec3 tilted = glm::normalize(glm::dvec3(0, 1, 1));
    const glm::dvec3 nearX = glm::normalize(glm::dvec3(1, 0.3, 0.2));  // |x| > 0.9
    const std::vector<Case> cases = {
        {{0, 0, 1}, {0, 0, 1}, {1, 0, 0}},
        {{0, 0, 1}, {0, 0, -7}, {1, 0, 0}},
        {{0, 0, -1}, {0, 0, 0}, {1, 0, 0}},
        {{0, 0, 1}, {1e-12, 0, 5}, {1, 0, 0}},  // 2e-13 rad off the pole: degenerate
        {{0, 0, 1}, {0, -1e-12, 1}, {1, 0, 0}},
        {{1, 0, 0}, {1, 0, 0}, {0, 1, 0}},
        {{-1, 0, 0}, {2, 0, 0}, {0, 1, 0}},
        {{0, 1, 0}, {0, 1, 0}, {1, 0, 0}},
        {tilted, -tilted, {1, 0, 0}},
        {nearX, nearX, glm::normalize(perpendicularPart({0, 1, 0}, nearX))},
    };
    for (const Case& c : cases) {
        const ViewFrame f = orbitFrameAbout(c.pole, c.reference, 0, 0);
        EXPECT_TRUE(test::vecNear(f.back, c.expectedZero, 1e-15))
            << "pole " << test::str(c.pole) << ", reference " << test::str(c.reference);
        EXPECT_TRUE(test::isOrthonormalRightHanded(f, 1e-14));
        // The fallback is an ordinary orbit from then on: azimuth turns about the pole.
        EXPECT_TRUE(test::vecNear(orbitFrameAbout(c.pole, c.reference, 1.0, 0.5).back,
                                  rotateAbout(std::cos(0.5) * c.expectedZero + std::sin(0.5) * c.pole, c.pole, 1.0),
                                  1e-15));
    }
    // A reference 1e-6 rad off the pole is not degenerate: its own direction is azimuth 0.
    const ViewFrame f = orbitFrameAbout({0, 0, 1}, {0, 1e-6, 1}, 0, 0);
    EXPECT_TRUE(test::vecNear(f.back, {0, 1, 0}, 1e-15));
}

}  // namespace
}  // namespace cgem::math
