// The camera's forms (eye/target/up, orbit about any axis, look_along) and keyed
// moves between them: exact placement, level moves without roll, tracks inside
// keys, and the slerp's constant speed.
#include "math/camera.hpp"
#include "scene_test_support.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <utility>

namespace cgem::scene {
namespace {

using test::near;
using test::num;
using test::vec;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

struct Frame {
    glm::dvec3 right, up, back;
};

// The camera's frame as the renderer sees it: back from the target to the eye.
Frame frameOf(const CameraView& c) {
    const glm::dvec3 back = glm::normalize(c.eye - c.target);
    return {glm::cross(c.upHint, back), c.upHint, back};
}

CameraView cameraAt(const Scene& s, double t, WarningLog& log) { return evaluate(s, t, log.sink()).camera; }

// The angle of the rotation taking one camera frame to the other (0 when equal).
double turnBetween(const CameraView& a, const CameraView& b) {
    const Frame fa = frameOf(a), fb = frameOf(b);
    const glm::dquat qa = math::orientationOf({fa.right, fa.up, fa.back});
    const glm::dquat qb = math::orientationOf({fb.right, fb.up, fb.back});
    return 2 * std::acos(std::min(1.0, std::abs(glm::dot(qa, qb))));
}

// ---- eye, target, up ------------------------------------------------------------------

TEST(CameraEye, EyeTargetUpPlaceTheCameraExactly) {
    std::mt19937_64 rng(424242);
    auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    for (int i = 0; i < 30; ++i) {
        const glm::dvec3 eye(uniform(-9, 9), uniform(-9, 9), uniform(-9, 9));
        const glm::dvec3 target(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
        glm::dvec3 up = glm::normalize(glm::dvec3(uniform(-1, 1), uniform(-1, 1), uniform(0.2, 1)));
        const glm::dvec3 back = glm::normalize(eye - target);
        if (glm::length(glm::cross(up, back)) < 0.1) continue;  // nearly along the view: no lean to test
        WarningLog log;
        const Scene s = test::load(
            "camera: {eye: " + vec(eye) + ", target: " + vec(target) + ", up: {normalize: " + vec(up) + "}}\n", log);
        up = glm::normalize(up);
        const CameraView c = cameraAt(s, 0.0, log);
        SCOPED_TRACE("eye " + test::str(eye) + " target " + test::str(target) + " up " + test::str(up));
        EXPECT_TRUE(near(c.eye, eye, 1e-12 * std::max(1.0, glm::length(eye))));
        EXPECT_TRUE(near(c.target, target, 0));
        // Looking at the target: the view direction is target - eye.
        EXPECT_TRUE(near(frameOf(c).back, back, 1e-14));
        // Up is unit, perpendicular to the view, in the plane of the view and the up given, leaning towards it.
        EXPECT_NEAR(glm::length(c.upHint), 1.0, 1e-14);
        EXPECT_NEAR(glm::dot(c.upHint, back), 0.0, 1e-14);
        EXPECT_NEAR(glm::dot(glm::cross(back, up), c.upHint), 0.0, 1e-14);
        EXPECT_GT(glm::dot(c.upHint, up), 0.0);
        // So the right vector is level with respect to up.
        EXPECT_NEAR(glm::dot(frameOf(c).right, up), 0.0, 1e-14);
        EXPECT_TRUE(log.messages.empty()) << log.messages.front();
    }
}

TEST(CameraEye, UpDefaultsToZ) {
    WarningLog log;
    const CameraView c = cameraAt(test::load("camera: {eye: [3, -4, 2]}\n", log), 0.0, log);
    EXPECT_TRUE(near(c.eye, {3, -4, 2}, 1e-15));
    EXPECT_EQ(c.target, glm::dvec3(0));
    EXPECT_NEAR(glm::dot(frameOf(c).right, glm::dvec3(0, 0, 1)), 0.0, 1e-15);
    EXPECT_GT(c.upHint.z, 0.0);
}

TEST(CameraEye, EyeAtTheTargetIsAnErrorAtTheEye) {
    const std::string err = test::loadError("camera: {eye: [1, 2, 3], target: [1, 2, 3]}\n");
    EXPECT_TRUE(test::hasError(err, "1:15", {"eye is at its target"})) << err;
    // Also when a moving eye reaches the target only later: the message says when.
    const std::string later = test::loadError(
        "settings: {duration: 2}\n"
        "camera:\n"
        "  eye: {track: [[0, [5, 0, 0]], [2, [0, 0, 0], linear]]}\n");
    EXPECT_TRUE(test::hasError(later, "3:8", {"eye is at its target", "at t = 2 s"})) << later;
    // up and target without eye are not a view.
    EXPECT_TRUE(test::hasError(test::loadError("camera: {up: [0, 0, 1]}\n"), "1:14", {"eye"}));
}

// ---- orbit about an axis -------------------------------------------------------------------

TEST(CameraOrbit, AboutAnAxisElevationIsTheAngleAboveItsPlaneAndAzimuthTurnsAboutIt) {
    const glm::dvec3 a = glm::normalize(glm::dvec3(1, 2, 2));
    const glm::dvec3 e1 = glm::normalize(glm::dvec3(1, 0, 0) - a.x * a), e2 = glm::cross(a, e1);
    for (double elDeg : {-60.0, -10.0, 0.0, 25.0, 80.0})
        for (double azDeg : {-150.0, 0.0, 40.0, 135.0}) {
            WarningLog log;
            const Scene s =
                test::load("values:\n  a: {normalize: [1, 2, 2]}\ncamera:\n  orbit: {about: a, azimuth: " + num(azDeg) +
                               "deg, elevation: " + num(elDeg) + "deg, distance: 5, target: [0.5, 0, 1]}\n",
                           log);
            const CameraView c = cameraAt(s, 0.0, log);
            const Frame f = frameOf(c);
            SCOPED_TRACE("azimuth " + num(azDeg) + " elevation " + num(elDeg));
            EXPECT_NEAR(glm::distance(c.eye, c.target), 5.0, 1e-13);
            EXPECT_NEAR(std::asin(glm::dot(f.back, a)), elDeg * kDeg, 1e-13);
            const glm::dvec3 flat = f.back - glm::dot(f.back, a) * a;
            EXPECT_NEAR(std::remainder(std::atan2(glm::dot(flat, e2), glm::dot(flat, e1)) - azDeg * kDeg, 2 * kPi), 0.0,
                        1e-13);
            // Upright about a: no roll.
            EXPECT_NEAR(glm::dot(f.right, a), 0.0, 1e-14);
            EXPECT_GT(glm::dot(f.up, a), 0.0);
        }
}

TEST(CameraOrbit, AboutZIsThePlainOrbit) {
    WarningLog log;
    const CameraView about = cameraAt(
        test::load("camera: {orbit: {about: z, azimuth: 30deg, elevation: 20deg, distance: 6}}\n", log), 0.0, log);
    const CameraView plain =
        cameraAt(test::load("camera: {orbit: {azimuth: 30deg, elevation: 20deg, distance: 6}}\n", log), 0.0, log);
    EXPECT_TRUE(near(about.eye, plain.eye, 1e-15));
    EXPECT_TRUE(near(about.upHint, plain.upHint, 1e-15));
}

// ---- keys -------------------------------------------------------------------------------

const char* kMixedKeys = R"(
settings: {duration: 3}
values:
  a: {normalize: [1, 2, 2]}
  v: [1.6, 0, 0]
camera:
  keys:
    - {time: 0, orbit: {azimuth: -30deg, elevation: 20deg, distance: 7, target: [0, 0, 0.5]}}
    - {time: 1, look_along: {axis: a, right: v, distance: 5}, easing: linear}
    - {time: 2, eye: [4, 4, 1], target: [0.5, 0.5, 0], up: z, easing: linear}
)";

TEST(CameraKeys, MixedFormsAreEachExactAtTheirKeysAndInterpolateBetween) {
    WarningLog log;
    const Scene s = test::load(kMixedKeys, log);
    auto single = [&](const std::string& view) {
        return cameraAt(
            test::load("values:\n  a: {normalize: [1, 2, 2]}\n  v: [1.6, 0, 0]\ncamera: " + view + "\n", log), 0.0,
            log);
    };
    const CameraView k0 = single("{orbit: {azimuth: -30deg, elevation: 20deg, distance: 7, target: [0, 0, 0.5]}}");
    const CameraView k1 = single("{look_along: {axis: a, right: v, distance: 5}}");
    const CameraView k2 = single("{eye: [4, 4, 1], target: [0.5, 0.5, 0], up: z}");
    const CameraView keys[3] = {k0, k1, k2};
    for (int k = 0; k < 3; ++k) {
        const CameraView c = cameraAt(s, k, log);
        EXPECT_TRUE(near(c.eye, keys[k].eye, 1e-12)) << "key " << k;
        EXPECT_TRUE(near(c.upHint, keys[k].upHint, 1e-12)) << "key " << k;
        EXPECT_TRUE(near(c.target, keys[k].target, 1e-15)) << "key " << k;
    }
    // Linear easing: distance and target move linearly between keys.
    for (int k = 0; k < 2; ++k)
        for (double u : {0.2, 0.5, 0.9}) {
            const CameraView c = cameraAt(s, k + u, log), &from = keys[k], &to = keys[k + 1];
            const double dFrom = glm::distance(from.eye, from.target), dTo = glm::distance(to.eye, to.target);
            EXPECT_NEAR(glm::distance(c.eye, c.target), dFrom + u * (dTo - dFrom), 1e-12) << "key " << k << " u " << u;
            EXPECT_TRUE(near(c.target, from.target + u * (to.target - from.target), 1e-14))
                << "key " << k << " u " << u;
            // Constant angular speed: the turn so far is u of the whole turn.
            EXPECT_NEAR(turnBetween(from, c), u * turnBetween(from, to), 1e-9) << "key " << k << " u " << u;
        }
    // No jumps anywhere, across the keys too.
    double largest = 0;
    for (int i = 0; i < 300; ++i)
        largest = std::max(largest, turnBetween(cameraAt(s, i / 100.0, log), cameraAt(s, (i + 1) / 100.0, log)));
    EXPECT_LT(largest, 0.05);
    EXPECT_TRUE(log.messages.empty());
}

TEST(CameraKeys, LinearMoveNinetyDegreesInAzimuthIsAQuarterOfItAtAQuarter) {
    for (double elDeg : {0.0, 30.0}) {
        WarningLog log;
        const Scene s = test::load(
            "settings: {duration: 4}\n"
            "camera:\n"
            "  keys:\n"
            "    - {time: 1, orbit: {azimuth: 10deg, elevation: " +
                num(elDeg) +
                "deg, distance: 6}}\n"
                "    - {time: 3, orbit: {azimuth: 100deg, elevation: " +
                num(elDeg) + "deg, distance: 6}, easing: linear}\n",
            log);
        const CameraView start = cameraAt(s, 1.0, log), c = cameraAt(s, 1.5, log);  // u = 0.25
        const glm::dvec3 b0 = frameOf(start).back, b = frameOf(c).back;
        // About the target's vertical: 22.5 degrees on, at the same elevation.
        const double turned = std::atan2(b.y, b.x) - std::atan2(b0.y, b0.x);
        EXPECT_NEAR(turned, 22.5 * kDeg, 1e-13) << "elevation " << elDeg;
        EXPECT_NEAR(std::asin(b.z), elDeg * kDeg, 1e-13);
        if (elDeg == 0) {
            EXPECT_NEAR(std::acos(glm::dot(b0, b)), 22.5 * kDeg, 1e-12);
        }
        EXPECT_NEAR(glm::distance(c.eye, c.target), 6.0, 1e-13);
    }
}

TEST(CameraKeys, OrbitTrackInsideAKeyMovesTheKeysView) {
    WarningLog log;
    const Scene s = test::load(
        "settings: {duration: 4}\n"
        "camera:\n"
        "  keys:\n"
        "    - {time: 0, orbit: {azimuth: {track: [[0, 0], [1, 90deg, linear]]}, elevation: 0, distance: 5}}\n"
        "    - {time: 2, orbit: {azimuth: 90deg, elevation: 0, distance: 5}, easing: linear}\n"
        "    - {time: 3, orbit: {azimuth: {track: [[3, 90deg], [4, 180deg, linear]]}, elevation: 0, distance: 5},"
        " easing: linear}\n",
        log);
    auto azimuthDeg = [&](double t) {
        const glm::dvec3 b = frameOf(cameraAt(s, t, log)).back;
        return std::atan2(b.y, b.x) / kDeg;
    };
    // Between keys 0 and 2 the first key's view itself moves: at t = 0.5 it is at 45
    // degrees, and the move is a quarter of the way to 90.
    EXPECT_NEAR(azimuthDeg(0.5), 45 + 0.25 * 45, 1e-11);
    EXPECT_NEAR(azimuthDeg(1.0), 90, 1e-11);
    EXPECT_NEAR(azimuthDeg(1.5), 90, 1e-11);
    // After the last key, its track goes on.
    EXPECT_NEAR(azimuthDeg(3.5), 135, 1e-11);
    EXPECT_NEAR(azimuthDeg(4.0), 180, 1e-11);
    EXPECT_TRUE(log.messages.empty());
}

// The largest |right . pole| over the move between two keys, sampled.
double largestRoll(const Scene& s, double t0, double t1, const glm::dvec3& pole, WarningLog& log) {
    double roll = 0;
    for (int i = 1; i < 100; ++i) {
        const CameraView c = cameraAt(s, t0 + (t1 - t0) * i / 100.0, log);
        roll = std::max(roll, std::abs(glm::dot(frameOf(c).right, pole)));
        EXPECT_GT(glm::dot(c.upHint, pole), 0.0) << "upside down at t = " << t0 + (t1 - t0) * i / 100.0;
    }
    return roll;
}

std::string twoKeys(const std::string& first, const std::string& second, bool level) {
    return "settings: {duration: 2}\n"
           "values:\n  a: {normalize: [1, 2, 2]}\n"
           "camera:\n  keys:\n"
           "    - {time: 0, " +
           first +
           "}\n"
           "    - {time: 2, " +
           second + (level ? ", level: true" : "") + "}\n";
}

TEST(CameraKeys, LevelKeepsTheRightVectorPerpendicularToZWhereASlerpWouldRoll) {
    const std::string from = "orbit: {azimuth: 0, elevation: 10deg, distance: 6}";
    const std::string to = "orbit: {azimuth: 120deg, elevation: 70deg, distance: 6}";
    const glm::dvec3 z(0, 0, 1);
    WarningLog log;
    const Scene plain = test::load(twoKeys(from, to, false), log), level = test::load(twoKeys(from, to, true), log);
    // Both ends are level; the plain slerp between them is not.
    EXPECT_GT(largestRoll(plain, 0, 2, z, log), 0.05);
    EXPECT_LT(largestRoll(level, 0, 2, z, log), 1e-12);
    // The level move still looks where the slerp looks, and ends at the key.
    for (double t : {0.3, 1.0, 1.7}) {
        const CameraView p = cameraAt(plain, t, log), l = cameraAt(level, t, log);
        EXPECT_TRUE(near(l.eye, p.eye, 1e-12)) << "t = " << t;
    }
    EXPECT_LT(turnBetween(cameraAt(level, 1.999, log), cameraAt(level, 2.0, log)), 1e-2);
    EXPECT_LT(turnBetween(cameraAt(level, 0.0, log), cameraAt(level, 0.001, log)), 1e-2);
}

TEST(CameraKeys, LevelUsesTheOrbitsAboutAndTheEyeFormsUpAsThePole) {
    const glm::dvec3 a = glm::normalize(glm::dvec3(1, 2, 2));
    WarningLog log;
    {
        const std::string from = "orbit: {about: a, azimuth: 0, elevation: 10deg, distance: 6}";
        const std::string to = "orbit: {about: a, azimuth: 120deg, elevation: 70deg, distance: 6}";
        EXPECT_GT(largestRoll(test::load(twoKeys(from, to, false), log), 0, 2, a, log), 0.05);
        EXPECT_LT(largestRoll(test::load(twoKeys(from, to, true), log), 0, 2, a, log), 1e-12);
    }
    {
        const std::string from = "eye: [6, 0, 1], up: a";
        const std::string to = "eye: [-1, 3, 5], up: a";
        EXPECT_GT(largestRoll(test::load(twoKeys(from, to, false), log), 0, 2, a, log), 0.05);
        EXPECT_LT(largestRoll(test::load(twoKeys(from, to, true), log), 0, 2, a, log), 1e-12);
    }
    EXPECT_TRUE(test::hasError(test::loadError("camera:\n  keys:\n    - {time: 0, orbit: {}, level: yes}\n"), "3:35",
                               {"level must be true or false"}));
}

// BUG (reported, not fixed here): a level move levels the whole way from its
// first instant to its last, so when either key's own view is not level about
// the arriving key's pole the camera snaps at that key: by 161.6 degrees at the
// arrival on a look_along key with level: true (and at the start of a level
// move away from one), and by 49 degrees at the start of a level move from an
// orbit about z to an orbit about a. evaluateCamera (src/scene/evaluate.cpp)
// replaces the slerped frame by levelFrame(turned, vb.pole) for every u.
TEST(CameraKeys, LevelMoveHasNoJumpAtEitherKey) {
    const std::string along = "look_along: {axis: a, right: [1.6, 0, 0]}";
    const std::string orbit = "orbit: {azimuth: -30deg, elevation: 20deg}";
    const std::string orbitAboutA = "orbit: {about: a, azimuth: 40deg, elevation: 20deg}";
    for (const auto& [from, to] : {std::pair{orbit, along}, std::pair{along, orbit}, std::pair{orbit, orbitAboutA}}) {
        WarningLog log;
        // Keys at 0.5 and 2 in a scene of 2.5 s: held views on both sides.
        std::string text = twoKeys(from, to, true);
        text.replace(text.find("duration: 2"), 11, "duration: 2.5");
        text.replace(text.find("time: 0,"), 8, "time: 0.5,");
        const Scene s = test::load(text, log);
        SCOPED_TRACE(from + " -> " + to);
        EXPECT_LT(turnBetween(cameraAt(s, 0.499, log), cameraAt(s, 0.501, log)), 0.01);
        EXPECT_LT(turnBetween(cameraAt(s, 1.999, log), cameraAt(s, 2.0, log)), 0.01);
        EXPECT_LT(turnBetween(cameraAt(s, 2.0, log), cameraAt(s, 2.001, log)), 0.01);
    }
}

}  // namespace
}  // namespace cgem::scene
