// Tests of evaluate(): a scene at time t becomes a DrawList, as a pure function
// of (scene, t).
#include "scene_test_support.hpp"

#include "math/rotation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <variant>

namespace cgem::scene {
namespace {

using test::flatten;
using test::near;

constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-12;

double deg(double d) { return d * kPi / 180; }

Scene coneSweep(WarningLog& log) {
    return loadSceneFile(std::string(CGEM_SOURCE_DIR) + "/scenes/cone-sweep.yaml", log.sink());
}

template <class T>
const T& prim(const DrawList& d, size_t i) {
    EXPECT_LT(i, d.primitives.size());
    EXPECT_TRUE(std::holds_alternative<T>(d.primitives.at(i)))
        << "primitive " << i << " has kind " << d.primitives.at(i).index();
    return std::get<T>(d.primitives.at(i));
}

TEST(Evaluate, SameTimeTwiceGivesIdenticalFrames) {
    WarningLog log;
    const Scene s = coneSweep(log);
    for (double t : {0.0, 1.0, 2.345, 4.0, 7.99}) {
        const DrawList a = evaluate(s, t, log.sink());
        const DrawList b = evaluate(s, t, log.sink());
        EXPECT_EQ(a.primitives.size(), b.primitives.size());
        EXPECT_EQ(flatten(a), flatten(b)) << "t = " << t;
    }
}

TEST(Evaluate, FrameDoesNotDependOnFramesEvaluatedBefore) {
    WarningLog log;
    const Scene s = coneSweep(log);
    const double t = 150.0 / s.settings.fps;
    const std::vector<double> alone = flatten(evaluate(s, t, log.sink()));
    // Render the whole video up to frame 150, then frame 150, then the rest, then frame 150 again.
    for (long long i = 0; i < 150; ++i) evaluate(s, static_cast<double>(i) / s.settings.fps, log.sink());
    EXPECT_EQ(flatten(evaluate(s, t, log.sink())), alone);
    for (long long i = frameCount(s.settings) - 1; i > 150; --i)
        evaluate(s, static_cast<double>(i) / s.settings.fps, log.sink());
    EXPECT_EQ(flatten(evaluate(s, t, log.sink())), alone);
    // And a second, separately loaded copy of the scene agrees.
    const Scene copy = coneSweep(log);
    EXPECT_EQ(flatten(evaluate(copy, t, log.sink())), alone);
    EXPECT_TRUE(log.messages.empty());
}

// Every primitive of kind T, in draw order.
template <class T>
std::vector<const T*> all(const DrawList& d) {
    std::vector<const T*> out;
    for (const Primitive& p : d.primitives)
        if (const T* q = std::get_if<T>(&p)) out.push_back(q);
    return out;
}

TEST(Evaluate, ConeSweepFramesShowTheConstruction) {
    WarningLog log;
    const Scene s = coneSweep(log);
    const glm::dvec3 a = glm::dvec3(1, 2, 2) / 3.0;
    const glm::dvec3 v(1.6, 0, 0);
    const glm::dvec3 center = glm::dot(a, v) * a;
    const glm::dvec3 radial = v - center;
    for (double t : {0.0, 0.9, 1.0, 2.5, 4.0, 6.0, 7.0, 8.0}) {
        SCOPED_TRACE("t = " + std::to_string(t));
        const DrawList d = evaluate(s, t, log.sink());
        const auto arrows = all<ArrowPrim>(d);
        const auto segments = all<SegmentPrim>(d);
        const auto cones = all<ConeSurfacePrim>(d);
        const auto arcs = all<ArcPrim>(d);
        const auto points = all<PointPrim>(d);
        // axes (3 arrows), the axis arrow, the ghost of v, R(v); the axis line and the radius line.
        ASSERT_EQ(arrows.size(), 6u);
        ASSERT_EQ(segments.size(), 2u);
        ASSERT_EQ(cones.size(), 1u);
        ASSERT_EQ(arcs.size(), 1u);
        ASSERT_EQ(points.size(), 1u);
        const double u = std::clamp((t - 1) / 6, 0.0, 1.0);
        const double theta = 2 * kPi * u * u * (3 - 2 * u);
        const glm::dvec3 rv = math::rotationMatrix(a, theta) * v;

        // v itself, drawn last, turning about a.
        const ArrowPrim& rArrow = *arrows.back();
        EXPECT_TRUE(near(rArrow.from, glm::dvec3(0), 0));
        EXPECT_TRUE(near(rArrow.to, rv, kTol));
        // Its tip stays on the circle about a through the tip of v.
        EXPECT_NEAR(glm::length(rArrow.to - center), glm::length(radial), kTol);
        EXPECT_NEAR(glm::dot(rArrow.to - center, a), 0.0, kTol);

        const ConeSurfacePrim& cone = *cones[0];
        EXPECT_TRUE(near(cone.unitAxis, a, kTol));
        EXPECT_TRUE(near(cone.startEdge, v, 0));
        EXPECT_NEAR(cone.sweepRad, theta, 1e-14);
        const ArcPrim& arc = *arcs[0];
        EXPECT_TRUE(near(arc.center, center, kTol));
        EXPECT_TRUE(near(arc.unitNormal, a, kTol));
        EXPECT_TRUE(near(arc.startRadial, radial, kTol));
        EXPECT_NEAR(arc.sweepRad, theta, 1e-14);
        EXPECT_TRUE(near(points[0]->position, center, kTol));
        const SegmentPrim& spoke = *segments.back();
        EXPECT_TRUE(near(spoke.from, center, kTol));
        EXPECT_TRUE(near(spoke.to, rv, kTol));
        EXPECT_GT(spoke.dashLength, 0.0);

        // fade_in eases 0 -> 1 over 0.6..1.2 s; the cone is at 0.22 of it.
        const double f = std::clamp((t - 0.6) / 0.6, 0.0, 1.0);
        const double fade = f * f * (3 - 2 * f);
        EXPECT_NEAR(arc.material.opacity, fade, 1e-14);
        EXPECT_NEAR(cone.material.opacity, 0.22 * fade, 1e-14);

        // The axis a (red) reaches 2.3 a, its dashed line starts at -0.9 a; both keep one colour.
        const ArrowPrim* axisArrow = nullptr;
        const ArrowPrim* ghost = nullptr;
        for (const ArrowPrim* p : arrows) {
            if (glm::distance(p->to, 2.3 * a) < kTol) axisArrow = p;
            if (p != arrows.back() && p->to == v) ghost = p;
        }
        ASSERT_NE(axisArrow, nullptr);
        ASSERT_NE(ghost, nullptr);
        EXPECT_TRUE(near(segments[0]->from, -0.9 * a, kTol));
        EXPECT_TRUE(near(segments[0]->to, 2.3 * a, kTol));
        EXPECT_EQ(axisArrow->material.color, segments[0]->material.color);
        EXPECT_GT(axisArrow->material.color.r, axisArrow->material.color.b);
        // v (blue) and its faint ghost keep one colour too.
        EXPECT_EQ(rArrow.material.color, ghost->material.color);
        EXPECT_GT(rArrow.material.color.b, rArrow.material.color.r);
        EXPECT_LT(ghost->material.opacity, 1.0);
        EXPECT_EQ(rArrow.material.opacity, 1.0);

        // The view reads: the line of sight is well off a, so the cone looks
        // round, not flat; and in the holds (v where it started) the eye is well
        // out of the plane of a and v, so v does not look collinear with a.
        const glm::dvec3 sight = glm::normalize(d.camera.target - d.camera.eye);
        const double offAxisDeg = std::acos(std::abs(glm::dot(sight, a))) * 180 / kPi;
        EXPECT_GT(offAxisDeg, 30.0);
        if (t == 0.0 || t == 8.0) {
            const double outOfPlaneDeg =
                std::asin(std::abs(glm::dot(sight, glm::normalize(glm::cross(a, v))))) * 180 / kPi;
            EXPECT_GT(outOfPlaneDeg, 15.0);
        }
        EXPECT_NEAR(d.camera.fovYDeg, 30.0, 1e-12);
    }
    EXPECT_TRUE(log.messages.empty());
}

TEST(Evaluate, CameraOrbitIsASphericalPositionAboutTheTarget) {
    WarningLog log;
    const Scene s = test::load(
        "camera:\n"
        "  orbit: {azimuth: 30deg, elevation: 20deg, distance: 5, target: [1, 2, 3]}\n"
        "  fov: 40deg\n",
        log);
    const DrawList d = evaluate(s, 0.0, log.sink());
    const double az = deg(30), el = deg(20);
    EXPECT_TRUE(near(
        d.camera.eye,
        glm::dvec3(1, 2, 3) + 5.0 * glm::dvec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)),
        kTol));
    EXPECT_NEAR(glm::distance(d.camera.eye, d.camera.target), 5.0, kTol);
    EXPECT_TRUE(near(d.camera.target, glm::dvec3(1, 2, 3), 0));
    // Up is exact: perpendicular to the view, in the vertical plane of the eye, tilted towards +z.
    const glm::dvec3 back = glm::normalize(d.camera.eye - d.camera.target);
    EXPECT_NEAR(glm::dot(d.camera.upHint, back), 0.0, kTol);
    EXPECT_NEAR(glm::length(d.camera.upHint), 1.0, kTol);
    EXPECT_NEAR(glm::dot(glm::cross(back, glm::dvec3(0, 0, 1)), d.camera.upHint), 0.0, kTol);
    EXPECT_GT(d.camera.upHint.z, 0.0);
    EXPECT_NEAR(d.camera.fovYDeg, 40.0, kTol);
    EXPECT_TRUE(d.primitives.empty());
}

TEST(Evaluate, CameraOrbitSpecialDirections) {
    WarningLog log;
    struct Case {
        const char* az;
        const char* el;
        glm::dvec3 eye;
    };
    for (const Case& c :
         {Case{"0", "0", {4, 0, 0}}, Case{"90deg", "0", {0, 4, 0}}, Case{"pi", "0", {-4, 0, 0}},
          Case{"-90deg", "0", {0, -4, 0}}, Case{"0", "90deg", {0, 0, 4}}, Case{"45deg", "-90deg", {0, 0, -4}}}) {
        const Scene s = test::load(
            std::string("camera: {orbit: {azimuth: ") + c.az + ", elevation: " + c.el + ", distance: 4}}\n", log);
        EXPECT_TRUE(near(evaluate(s, 0.0, log.sink()).camera.eye, c.eye, 1e-14)) << c.az << " " << c.el;
    }
}

TEST(Evaluate, DefaultCamera) {
    WarningLog log;
    const DrawList d = evaluate(test::load("cgem: 1\n", log), 0.0, log.sink());
    const double az = deg(-55), el = deg(25);
    EXPECT_TRUE(near(d.camera.eye,
                     7.0 * glm::dvec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)), kTol));
    EXPECT_TRUE(near(d.camera.target, glm::dvec3(0), 0));
    EXPECT_NEAR(d.camera.fovYDeg, 30.0, kTol);
    EXPECT_EQ(d.background, (Color{1, 1, 1}));
}

TEST(Evaluate, AnimatedCameraFollowsItsTracks) {
    WarningLog log;
    const Scene s = test::load(
        "settings: {duration: 2}\n"
        "values:\n"
        "  spin: {track: [[0, 0], [2, 180deg, linear]]}\n"
        "  aim: {scale: [1, 0, 0], by: spin}\n"
        "camera:\n"
        "  orbit: {azimuth: spin, elevation: 0, distance: {track: [[0, 2], [2, 4, linear]]}, target: aim}\n",
        log);
    const DrawList d = evaluate(s, 1.0, log.sink());
    EXPECT_TRUE(near(d.camera.target, glm::dvec3(kPi / 2, 0, 0), kTol));
    EXPECT_TRUE(near(d.camera.eye, glm::dvec3(kPi / 2, 3, 0), kTol));
}

TEST(Evaluate, ArrowGrowDrawsOnFromTheTail) {
    WarningLog log;
    const Scene s = test::load(
        "settings: {duration: 2}\n"
        "values:\n"
        "  g: {track: [[0, 0], [2, 1, linear]]}\n"
        "objects:\n"
        "  - arrow: {from: [1, 1, 1], to: [3, 1, 1], grow: 0.5}\n"
        "  - arrow: {to: [0, 0, 2], grow: g}\n"
        "  - arrow: {from: [1, 0, 0], to: [1, 0, 4], grow: 1.5}\n"
        "  - arrow: {from: [1, 0, 0], to: [1, 0, 4], grow: -1}\n"
        "  - arrow: {from: [1, 0, 0], to: [1, 0, 4]}\n",
        log);
    const DrawList d = evaluate(s, 0.5, log.sink());
    ASSERT_EQ(d.primitives.size(), 5u);
    const ArrowPrim& half = prim<ArrowPrim>(d, 0);
    EXPECT_TRUE(near(half.from, glm::dvec3(1, 1, 1), 0));
    EXPECT_TRUE(near(half.to, glm::dvec3(2, 1, 1), 0));
    EXPECT_DOUBLE_EQ(glm::distance(half.from, half.to), 1.0);  // half of 2
    EXPECT_TRUE(near(prim<ArrowPrim>(d, 1).to, glm::dvec3(0, 0, 0.5), 1e-15));  // g(0.5) = 0.25
    EXPECT_TRUE(near(prim<ArrowPrim>(d, 2).to, glm::dvec3(1, 0, 4), 0));  // clamped to 1
    EXPECT_TRUE(near(prim<ArrowPrim>(d, 3).to, glm::dvec3(1, 0, 0), 0));  // clamped to 0
    EXPECT_TRUE(near(prim<ArrowPrim>(d, 4).to, glm::dvec3(1, 0, 4), 0));  // default: whole
    EXPECT_TRUE(near(prim<ArrowPrim>(evaluate(s, 2.0, log.sink()), 1).to, glm::dvec3(0, 0, 2), 0));
    EXPECT_TRUE(near(prim<ArrowPrim>(evaluate(s, 0.0, log.sink()), 1).to, glm::dvec3(0, 0, 0), 0));
}

TEST(Evaluate, OpacityIsClampedToZeroOne) {
    WarningLog log;
    const Scene s = test::load(
        "settings: {duration: 2}\n"
        "objects:\n"
        "  - point: {at: [0, 0, 0], opacity: {scale: 1, by: 2}}\n"
        "  - point: {at: [0, 0, 0], opacity: {scale: 1, by: -0.5}}\n"
        "  - point: {at: [0, 0, 0], opacity: 0.4}\n"
        "  - point: {at: [0, 0, 0], opacity: {track: [[0, -1], [2, 3, linear]]}}\n"
        "  - axes: {opacity: {add: [3, 4]}}\n",
        log);
    // A literal out of range is a mistake, caught at load; computed values are clamped.
    EXPECT_TRUE(test::hasError(test::loadError("objects:\n  - point: {at: [0, 0, 0], opacity: 2}\n"), "2:37",
                               {"opacity must be in 0..1"}));
    for (double t : {0.0, 0.25, 0.5, 1.0, 1.5, 2.0}) {
        const DrawList d = evaluate(s, t, log.sink());
        ASSERT_EQ(d.primitives.size(), 7u);
        EXPECT_EQ(prim<PointPrim>(d, 0).material.opacity, 1.0);
        EXPECT_EQ(prim<PointPrim>(d, 1).material.opacity, 0.0);
        EXPECT_DOUBLE_EQ(prim<PointPrim>(d, 2).material.opacity, 0.4);
        EXPECT_DOUBLE_EQ(prim<PointPrim>(d, 3).material.opacity, std::clamp(-1 + 2 * t, 0.0, 1.0)) << t;
        for (size_t i = 4; i < 7; ++i) EXPECT_EQ(prim<ArrowPrim>(d, i).material.opacity, 1.0);
        for (const Primitive& p : d.primitives)
            std::visit(
                [&](const auto& q) {
                    EXPECT_GE(q.material.opacity, 0.0);
                    EXPECT_LE(q.material.opacity, 1.0);
                },
                p);
    }
}

TEST(Evaluate, DefaultsOfEveryObjectKind) {
    WarningLog log;
    const Scene s = test::load(
        "objects:\n"
        "  - arrow: {to: [1, 0, 0]}\n"
        "  - line: {from: [0, 0, 0], to: [0, 1, 0]}\n"
        "  - line: {from: [0, 0, 0], to: [0, 1, 0], dashed: true}\n"
        "  - line: {from: [0, 0, 0], to: [0, 1, 0], dashed: true, dash: 0.2}\n"
        "  - cone: {axis: [0, 0, 1], edge: [1, 0, 1]}\n"
        "  - arc: {axis: [0, 0, 1], start: [1, 0, 0]}\n"
        "  - disk: {normal: [0, 1, 0]}\n"
        "  - point: {at: [1, 2, 3]}\n"
        "  - axes:\n",
        log);
    const DrawList d = evaluate(s, 0.0, log.sink());
    ASSERT_EQ(d.primitives.size(), 11u);
    const ArrowPrim& arrow = prim<ArrowPrim>(d, 0);
    EXPECT_TRUE(near(arrow.from, glm::dvec3(0), 0));
    EXPECT_GT(arrow.shaftRadius, 0.0);
    EXPECT_EQ(arrow.material.opacity, 1.0);
    EXPECT_EQ(prim<SegmentPrim>(d, 1).dashLength, 0.0);
    EXPECT_GT(prim<SegmentPrim>(d, 2).dashLength, 0.0);
    EXPECT_DOUBLE_EQ(prim<SegmentPrim>(d, 3).dashLength, 0.2);
    const ConeSurfacePrim& cone = prim<ConeSurfacePrim>(d, 4);
    EXPECT_TRUE(near(cone.apex, glm::dvec3(0), 0));
    EXPECT_DOUBLE_EQ(cone.sweepRad, 2 * kPi);  // a full cone
    EXPECT_GT(cone.material.opacity, 0.0);
    EXPECT_LT(cone.material.opacity, 1.0);  // translucent
    const ArcPrim& arc = prim<ArcPrim>(d, 5);
    EXPECT_TRUE(near(arc.center, glm::dvec3(0), 0));
    EXPECT_DOUBLE_EQ(arc.sweepRad, 2 * kPi);  // a full circle
    EXPECT_GT(arc.tubeRadius, 0.0);
    const DiskPrim& disk = prim<DiskPrim>(d, 6);
    EXPECT_TRUE(near(disk.unitNormal, glm::dvec3(0, 1, 0), 0));
    EXPECT_DOUBLE_EQ(disk.radius, 1.0);
    EXPECT_LT(disk.material.opacity, 1.0);
    EXPECT_TRUE(near(prim<PointPrim>(d, 7).position, glm::dvec3(1, 2, 3), 0));
    EXPECT_GT(prim<PointPrim>(d, 7).radius, 0.0);
    // Axes: three arrows along x, y, z from the origin, all the same length.
    for (int i = 0; i < 3; ++i) {
        const ArrowPrim& ax = prim<ArrowPrim>(d, 8 + static_cast<size_t>(i));
        glm::dvec3 e(0);
        e[i] = 1;
        EXPECT_TRUE(near(ax.from, glm::dvec3(0), 0));
        EXPECT_NEAR(glm::dot(glm::normalize(ax.to), e), 1.0, 1e-15);
        EXPECT_DOUBLE_EQ(glm::length(ax.to), glm::length(prim<ArrowPrim>(d, 8).to));
    }
    EXPECT_NE(prim<ArrowPrim>(d, 8).material.color, arrow.material.color);  // gray, not black
}

TEST(Evaluate, ObjectPropertiesAreEvaluated) {
    WarningLog log;
    const Scene s = test::load(
        "values:\n"
        "  a: {normalize: [0, 3, 4]}\n"
        "  v: [2, 0, 0]\n"
        "objects:\n"
        "  - axes: {length: 2.5, radius: 0.02}\n"
        "  - disk: {center: {scale: a, by: 2}, normal: a, radius: 0.75, opacity: 0.5, color: teal}\n"
        "  - arc: {center: [1, 0, 0], axis: a, start: v, angle: 90deg, radius: 0.03}\n"
        "  - line: {from: v, to: {add: [v, a]}, radius: 0.01}\n",
        log);
    const DrawList d = evaluate(s, 0.0, log.sink());
    ASSERT_EQ(d.primitives.size(), 6u);
    for (size_t i = 0; i < 3; ++i) {
        EXPECT_DOUBLE_EQ(glm::length(prim<ArrowPrim>(d, i).to), 2.5);
        EXPECT_DOUBLE_EQ(prim<ArrowPrim>(d, i).shaftRadius, 0.02);
    }
    const DiskPrim& disk = prim<DiskPrim>(d, 3);
    EXPECT_TRUE(near(disk.center, glm::dvec3(0, 1.2, 1.6), kTol));
    EXPECT_TRUE(near(disk.unitNormal, glm::dvec3(0, 0.6, 0.8), kTol));
    EXPECT_DOUBLE_EQ(disk.radius, 0.75);
    EXPECT_DOUBLE_EQ(disk.material.opacity, 0.5);
    EXPECT_EQ(disk.material.color, s.objects[1].color);
    const ArcPrim& arc = prim<ArcPrim>(d, 4);
    EXPECT_DOUBLE_EQ(arc.sweepRad, kPi / 2);
    EXPECT_DOUBLE_EQ(arc.tubeRadius, 0.03);
    EXPECT_TRUE(near(arc.startRadial, glm::dvec3(2, 0, 0), 0));
    EXPECT_TRUE(near(prim<SegmentPrim>(d, 5).to, glm::dvec3(2, 0.6, 0.8), kTol));
    EXPECT_TRUE(log.messages.empty());
}

TEST(Evaluate, BackgroundAndThemeReachTheDrawList) {
    WarningLog log;
    EXPECT_EQ(evaluate(test::load("settings: {background: [0.1, 0.2, 0.3]}\n", log), 0, log.sink()).background,
              (Color{0.1f, 0.2f, 0.3f}));
    const Scene dark = test::load("settings: {theme: dark}\n", log);
    EXPECT_EQ(evaluate(dark, 0, log.sink()).background, dark.settings.background);
}

TEST(Evaluate, NonUnitObjectAxisWarnsOnEveryEvaluation) {
    WarningLog log;
    const Scene s = test::load("objects:\n  - cone: {axis: [0, 0, 2], edge: [1, 0, 0]}\n", log);
    const size_t atLoad = log.messages.size();
    EXPECT_GE(atLoad, 1u);
    const DrawList d = evaluate(s, 0.5, log.sink());
    ASSERT_EQ(log.messages.size(), atLoad + 1);
    EXPECT_EQ(log.messages.back(), "test.yaml:2:18: warning: axis has length 2, not 1; normalized to (0, 0, 1)");
    EXPECT_TRUE(near(prim<ConeSurfacePrim>(d, 0).unitAxis, glm::dvec3(0, 0, 1), 0));
}

TEST(Evaluate, AxisThatVanishesMidSceneThrowsWithItsPosition) {
    // The axis passes through zero at t = 1, between the frames the loader checks.
    WarningLog log;
    const Scene s = test::load(
        "settings: {duration: 2}\n"
        "values:\n"
        "  k: {track: [[0, 1], [2, -1, linear]]}\n"
        "  n: {scale: [0, 0, 1], by: k}\n"
        "  v: [1, 0, 0]\n"
        "  r: {rotate: v, axis: n, angle: 1}\n",
        log);
    EXPECT_NO_THROW(evaluate(s, 0.5, log.sink()));
    try {
        evaluate(s, 1.0, log.sink());
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind("test.yaml:6:24: error: ", 0), 0u) << what;
        EXPECT_NE(what.find("zero vector"), std::string::npos) << what;
    }
}

}  // namespace
}  // namespace cgem::scene
