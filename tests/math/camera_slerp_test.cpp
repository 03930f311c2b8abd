// slerpShortest: true spherical interpolation, the shorter way round, and the
// documented, noise-proof way round for half turns.
#include "camera_test_support.hpp"

#include "math/rotation.hpp"

#include <vector>

namespace cgem::math {
namespace {

using test::kPi;

// A random orientation: a frame turned about a random axis by a random angle.
glm::dquat randomOrientation(std::mt19937& rng) {
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    return glm::angleAxis(angle(rng), test::randomUnit(rng)) * orientationOf(orbitFrame(0.3, 0.2));
}

// The frame turned right-handedly by angleRad about a world axis.
ViewFrame turned(const ViewFrame& f, const glm::dvec3& unitAxis, double angleRad) {
    return {rotateAbout(f.right, unitAxis, angleRad), rotateAbout(f.up, unitAxis, angleRad),
            rotateAbout(f.back, unitAxis, angleRad)};
}

// ---------------------------------------------------------------------------
// Spherical, not normalized-linear, interpolation

TEST(SlerpShortest, QuarterTurnOrbitMovesTheEyeUniformly) {
    // Azimuth 0 to 90 deg at elevation 0: the eye direction turns about z, so the
    // angle between the back vectors is the fraction of the turn.
    const glm::dquat from = orientationOf(orbitFrame(0, 0)), to = orientationOf(orbitFrame(kPi / 2, 0));
    for (double u : {0.25, 0.5, 0.75, 0.1}) {
        const ViewFrame f = frameOf(slerpShortest(from, to, u));
        EXPECT_NEAR(angleBetween(glm::dvec3(1, 0, 0), f.back), u * kPi / 2, 1e-14) << "u " << u;
        EXPECT_TRUE(test::vecNear(f.back, {std::cos(u * kPi / 2), std::sin(u * kPi / 2), 0}, 1e-14)) << "u " << u;
    }
}

TEST(SlerpShortest, AngleTravelledIsUTimesTheAngleBetween) {
    // For any two orientations 90 deg apart, the orientation at u is u x 90 deg from
    // the start and (1 - u) x 90 deg from the end. A normalized lerp is off by
    // about 0.9 deg at u = 0.25.
    std::mt19937 rng(1234u);
    for (int i = 0; i < 200; ++i) {
        const glm::dquat from = randomOrientation(rng);
        const glm::dquat to = glm::angleAxis(kPi / 2, test::randomUnit(rng)) * from;
        ASSERT_NEAR(test::rotationAngle(from, to), kPi / 2, 1e-14);
        for (double u : {0.25, 0.5, 0.75}) {
            const glm::dquat q = slerpShortest(from, to, u);
            ASSERT_NEAR(test::rotationAngle(from, q), u * kPi / 2, 1e-13) << "u " << u;
            ASSERT_NEAR(test::rotationAngle(q, to), (1 - u) * kPi / 2, 1e-13) << "u " << u;
        }
    }
}

TEST(SlerpShortest, TurnsAboutOneFixedAxisAtConstantSpeed) {
    std::mt19937 rng(99u);
    std::uniform_real_distribution<double> angle(0.1, 3.0);
    for (int i = 0; i < 100; ++i) {
        const glm::dquat from = randomOrientation(rng);
        const glm::dvec3 axis = test::randomUnit(rng);
        const double total = angle(rng);
        const glm::dquat to = glm::angleAxis(total, axis) * from;
        for (double u : {0.2, 0.5, 0.9}) {
            const glm::dquat expected = glm::angleAxis(u * total, axis) * from;
            ASSERT_NEAR(test::rotationAngle(slerpShortest(from, to, u), expected), 0.0, 1e-13)
                << "total " << total << ", u " << u;
        }
    }
}

TEST(SlerpShortest, EndpointsAreTheKeys) {
    std::mt19937 rng(5u);
    for (int i = 0; i < 100; ++i) {
        const glm::dquat from = randomOrientation(rng), to = randomOrientation(rng);
        ASSERT_NEAR(test::rotationAngle(slerpShortest(from, to, 0.0), from), 0.0, 1e-14);
        ASSERT_NEAR(test::rotationAngle(slerpShortest(from, to, 1.0), to), 0.0, 1e-14);
        ASSERT_NEAR(glm::length(slerpShortest(from, to, 0.37)), 1.0, 1e-15);
    }
}

TEST(SlerpShortest, TakesTheShorterWayWhicheverSignTheKeysHave) {
    // Turning 100 deg about z one way is 260 deg the other; either sign of `to` turns 100 deg.
    const glm::dquat from = orientationOf(orbitFrame(0, 0));
    const glm::dquat to = glm::angleAxis(100 * kPi / 180, glm::dvec3(0, 0, 1)) * from;
    for (const glm::dquat& key : {to, -to}) {
        const ViewFrame mid = frameOf(slerpShortest(from, key, 0.5));
        EXPECT_TRUE(test::vecNear(mid.back, {std::cos(50 * kPi / 180), std::sin(50 * kPi / 180), 0}, 1e-14));
        EXPECT_TRUE(test::vecNear(frameOf(slerpShortest(-from, key, 0.5)).back, mid.back, 1e-14));
    }
}

// ---------------------------------------------------------------------------
// Half turns: the documented way round, whatever the rounding noise

TEST(SlerpShortest, HalfTurnOrbitPassesPositiveY) {
    // Azimuth 0 -> 180 deg at elevation 0: the relative turn is about z, so it goes
    // counterclockwise seen from above, through azimuth 90 deg (eye on +y).
    const glm::dquat from = orientationOf(orbitFrame(0, 0)), to = orientationOf(orbitFrame(kPi, 0));
    const ViewFrame mid = frameOf(slerpShortest(from, to, 0.5));
    EXPECT_TRUE(test::vecNear(mid.back, {0, 1, 0}, 1e-12)) << test::str(mid);
    EXPECT_TRUE(test::vecNear(mid.up, {0, 0, 1}, 1e-12)) << test::str(mid);
    // And 180 -> 0 keeps turning counterclockwise: through azimuth 270 deg (eye on -y).
    EXPECT_TRUE(test::vecNear(frameOf(slerpShortest(to, from, 0.5)).back, {0, -1, 0}, 1e-12));
    // The sign of either key does not matter.
    EXPECT_TRUE(test::vecNear(frameOf(slerpShortest(from, -to, 0.5)).back, {0, 1, 0}, 1e-12));
    EXPECT_TRUE(test::vecNear(frameOf(slerpShortest(-from, to, 0.5)).back, {0, 1, 0}, 1e-12));
}

TEST(SlerpShortest, HalfTurnOrbitIgnoresPerturbations) {
    // +-1e-13 on the angles makes dot(from, to) +-1e-13: without the tie rule its
    // sign would pick the way round.
    const std::vector<double> deltas = {0.0, 1e-13, -1e-13, 3e-14, -7e-14};
    int pairs = 0;
    for (double dAz0 : deltas)
        for (double dAz1 : deltas)
            for (double dEl : {0.0, 1e-13, -1e-13}) {
                const glm::dquat from = orientationOf(orbitFrame(dAz0, dEl));
                const glm::dquat to = orientationOf(orbitFrame(kPi + dAz1, -dEl));
                for (double u : {0.25, 0.5, 0.75}) {
                    const ViewFrame f = frameOf(slerpShortest(from, to, u));
                    ASSERT_TRUE(test::vecNear(f.back, {std::cos(u * kPi), std::sin(u * kPi), 0}, 1e-12))
                        << "perturbations " << dAz0 << ", " << dAz1 << ", " << dEl << "; u " << u;
                }
                ++pairs;
            }
    EXPECT_EQ(pairs, 75);
}

TEST(SlerpShortest, HalfTurnIgnoresNoiseInTheQuaternions) {
    const glm::dquat from = orientationOf(orbitFrame(0, 0)), to = orientationOf(orbitFrame(kPi, 0));
    std::mt19937 rng(42u);
    std::uniform_real_distribution<double> noise(-1e-13, 1e-13);
    auto jitter = [&](const glm::dquat& q) {
        return glm::dquat(q.w + noise(rng), q.x + noise(rng), q.y + noise(rng), q.z + noise(rng));
    };
    for (int i = 0; i < 200; ++i) {
        const glm::dquat a = jitter(from), b = (i % 2 ? -1.0 : 1.0) * jitter(to);
        ASSERT_TRUE(test::vecNear(frameOf(slerpShortest(a, b, 0.5)).back, {0, 1, 0}, 1e-12)) << "sample " << i;
    }
}

TEST(SlerpShortest, HalfTurnAboutAHorizontalAxisUsesPositiveY) {
    // A half turn about y (noise in the axis' z component is ignored): at u = 0.5
    // the frame has turned +90 deg about +y, taking the eye direction x to -z.
    const ViewFrame start = orbitFrame(0, 0);
    for (double zNoise : {0.0, 1e-13, -1e-13}) {
        const glm::dvec3 axis = glm::normalize(glm::dvec3(0, 1, zNoise));
        for (double sign : {1.0, -1.0}) {  // a half turn either way is the same orientation
            const glm::dquat to = orientationOf(turned(start, sign * axis, kPi));
            const ViewFrame mid = frameOf(slerpShortest(orientationOf(start), to, 0.5));
            EXPECT_TRUE(test::frameNear(mid, turned(start, {0, 1, 0}, kPi / 2), 1e-12)) << "z noise " << zNoise;
            EXPECT_TRUE(test::vecNear(mid.back, {0, 0, -1}, 1e-12));
        }
    }
}

TEST(SlerpShortest, HalfTurnAboutXUsesPositiveX) {
    // A half turn about x (the eye direction): at u = 0.5 the camera has rolled +90
    // deg about +x, taking up from z to -y.
    const ViewFrame start = orbitFrame(0, 0);
    for (const glm::dvec3& noise : {glm::dvec3(0), glm::dvec3(0, 1e-13, -1e-13), glm::dvec3(0, -1e-13, 1e-13)}) {
        const glm::dvec3 axis = glm::normalize(glm::dvec3(1, 0, 0) + noise);
        for (double sign : {1.0, -1.0}) {
            const glm::dquat to = orientationOf(turned(start, sign * axis, kPi));
            const ViewFrame mid = frameOf(slerpShortest(orientationOf(start), to, 0.5));
            EXPECT_TRUE(test::frameNear(mid, turned(start, {1, 0, 0}, kPi / 2), 1e-12)) << test::str(noise);
            EXPECT_TRUE(test::vecNear(mid.up, {0, -1, 0}, 1e-12));
        }
    }
}

TEST(SlerpShortest, HalfTurnsAboutAnyAxisFollowTheRule) {
    std::mt19937 rng(7u);
    for (int i = 0; i < 300; ++i) {
        const ViewFrame start = frameOf(randomOrientation(rng));
        const glm::dvec3 axis = test::randomUnit(rng);
        const glm::dvec3 chosen = axis.z > 0 ? axis : -axis;  // |z| > 1e-9 for random axes
        const glm::dquat to = orientationOf(turned(start, axis, kPi));
        const ViewFrame mid = frameOf(slerpShortest(orientationOf(start), to, 0.5));
        ASSERT_TRUE(test::frameNear(mid, turned(start, chosen, kPi / 2), 1e-12)) << "axis " << test::str(axis);
    }
}

TEST(SlerpShortest, NearlyHalfTurnsOutsideTheTieStillTakeTheShorterWay) {
    // 180 deg - 1e-6 about z the short way is counterclockwise, 180 deg + 1e-6 clockwise:
    // the tie rule applies only within kHalfTurnTieTolerance.
    const glm::dquat from = orientationOf(orbitFrame(0, 0));
    for (double excess : {-1e-6, 1e-6}) {
        const glm::dquat to = glm::angleAxis(kPi + excess, glm::dvec3(0, 0, 1)) * from;
        const ViewFrame mid = frameOf(slerpShortest(from, to, 0.5));
        const double expectedY = excess < 0 ? 1.0 : -1.0;
        EXPECT_NEAR(mid.back.y, expectedY, 1e-12) << "excess " << excess;
    }
}

}  // namespace
}  // namespace cgem::math
