// Camera views: orbit, look-along (the handout's "top-down" view) and slerped
// moves between them.
#include "math/camera.hpp"
#include "scene_test_support.hpp"

#include <cmath>

namespace cgem::scene {
namespace {

constexpr double kTol = 1e-12;

const char* kTopDownMove = R"(
settings: {duration: 4}
values:
  a: {normalize: [1, 2, 2]}
  v: [1.6, 0, 0]
camera:
  keys:
    - {time: 0, orbit: {azimuth: -30deg, elevation: 20deg, distance: 7}}
    - {time: 1, orbit: {azimuth: -30deg, elevation: 20deg, distance: 7}}
    - {time: 3, look_along: {axis: a, right: v, distance: 6}, easing: ease-in-out}
)";

TEST(Camera, LookAlongSeesTheAxisEndOnWithVToTheRight) {
    WarningLog log;
    const Scene s = test::load(kTopDownMove, log);
    const glm::dvec3 a = glm::normalize(glm::dvec3(1, 2, 2)), v(1.6, 0, 0);
    for (double t : {3.0, 3.5, 4.0}) {
        const CameraView cam = evaluate(s, t, log.sink()).camera;
        // a points straight at the viewer, through the target: it projects to the centre.
        EXPECT_TRUE(test::near(glm::normalize(cam.eye - cam.target), a, kTol));
        EXPECT_NEAR(glm::distance(cam.eye, cam.target), 6.0, kTol);
        // v's image points right: v has no "up" component and a positive "right" one.
        const glm::dvec3 right = glm::cross(cam.upHint, a);
        EXPECT_NEAR(glm::dot(v, cam.upHint), 0.0, kTol);
        EXPECT_GT(glm::dot(v, right), 0.0);
    }
    EXPECT_TRUE(log.messages.empty());
}

TEST(Camera, MoveBetweenViewsIsSmoothWithoutFlips) {
    WarningLog log;
    const Scene s = test::load(kTopDownMove, log);
    auto orientation = [&](double t) {
        const CameraView c = evaluate(s, t, log.sink()).camera;
        const glm::dvec3 back = glm::normalize(c.eye - c.target);
        return math::orientationOf({glm::cross(c.upHint, back), c.upHint, back});
    };
    const glm::dquat start = orientation(1.0), end = orientation(3.0);
    const double total = 2 * std::acos(std::min(1.0, std::abs(glm::dot(start, end))));
    double travelled = 0, largestStep = 0;
    glm::dquat prev = start;
    const int n = 400;
    for (int i = 1; i <= n; ++i) {
        const glm::dquat q = orientation(1.0 + 2.0 * i / n);
        const double step = 2 * std::acos(std::min(1.0, std::abs(glm::dot(prev, q))));
        travelled += step;
        largestStep = std::max(largestStep, step);
        prev = q;
    }
    // A slerp moves along the great circle: the path is as long as the
    // endpoints are apart (no detour, no flip), and no step jumps.
    EXPECT_NEAR(travelled, total, 1e-6);
    EXPECT_LT(largestStep, 3.0 * total / n);
    EXPECT_GT(total, 0.5);
}

TEST(Camera, HoldsBeforeFirstAndAfterLastKey) {
    WarningLog log;
    const Scene s = test::load(kTopDownMove, log);
    const CameraView a = evaluate(s, 0.0, log.sink()).camera, b = evaluate(s, 0.99, log.sink()).camera;
    EXPECT_TRUE(test::near(a.eye, b.eye, kTol));
    const CameraView c = evaluate(s, 3.0, log.sink()).camera, d = evaluate(s, 4.0, log.sink()).camera;
    EXPECT_TRUE(test::near(c.eye, d.eye, kTol));
}

TEST(Camera, StraightDownOrbitHasADefinedFrame) {
    const math::ViewFrame f = math::orbitFrame(0.3, std::acos(-1.0) / 2);
    for (const glm::dvec3& e : {f.right, f.up, f.back}) {
        EXPECT_TRUE(std::isfinite(e.x) && std::isfinite(e.y) && std::isfinite(e.z));
        EXPECT_NEAR(glm::length(e), 1.0, kTol);
    }
    EXPECT_NEAR(f.back.z, 1.0, kTol);
    EXPECT_NEAR(glm::dot(glm::cross(f.right, f.up), f.back), 1.0, kTol);  // right-handed
}

TEST(Camera, LookAlongWithRightParallelToAxisFallsBackDeterministically) {
    const glm::dvec3 a(0, 0, 1);
    const math::ViewFrame f1 = math::lookAlongFrame(a, a), f2 = math::lookAlongFrame(a, 2.0 * a);
    EXPECT_TRUE(test::near(f1.right, f2.right, 0));
    EXPECT_NEAR(glm::dot(f1.right, a), 0.0, kTol);
    EXPECT_NEAR(glm::length(f1.right), 1.0, kTol);
}

TEST(Camera, NonUnitLookAlongAxisWarnsWithPosition) {
    WarningLog log;
    test::load("camera:\n  look_along: {axis: [0, 0, 2], right: [1, 0, 0]}\n", log);
    ASSERT_FALSE(log.messages.empty());
    EXPECT_TRUE(test::hasWarning(log, "2:22", {"length 2"})) << log.messages.front();
}

TEST(Camera, BadKeysAreErrors) {
    EXPECT_TRUE(
        test::hasError(test::loadError("camera:\n  keys:\n    - {time: 1, orbit: {}}\n    - {time: 0.5, orbit: {}}\n"),
                       "4:7", {"increasing time order"}));
    EXPECT_TRUE(test::hasError(test::loadError("camera:\n  keys:\n    - {time: 1}\n"), "3:7", {"needs a view"}));
    EXPECT_TRUE(test::hasError(test::loadError("camera:\n  look_along: {right: [1, 0, 0]}\n"), "2:15", {"axis"}));
    EXPECT_TRUE(test::hasError(test::loadError("camera:\n  orbit: {distance: 0}\n"), "2:21",
                               {"distance must be greater than 0"}));
}

}  // namespace
}  // namespace cgem::scene
