// The part of the frame a mesh can cover, and filling the rest.
#include "render/content_rect.hpp"
#include "render/projection.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace cgem;

namespace {

constexpr int kW = 160, kH = 90;

// Looking at the origin, z up. From the front (y = -6): x is right, z up,
// everything at y = 0 six units in front.
CameraView camera(glm::dvec3 eye = {4, -6, 3}) {
    CameraView cam;
    cam.eye = eye;
    cam.target = {0, 0, 0};
    cam.upHint = {0, 0, 1};
    cam.fovYDeg = 35;
    return cam;
}
CameraView frontCamera() { return camera({0, -6, 0}); }

glm::mat4 clipOf(const CameraView& cam) { return glm::mat4(render::clipFromWorld(cam, double(kW) / kH)); }

std::vector<render::Vertex> triangle(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    return {{a, {0, 0, 1}}, {b, {0, 0, 1}}, {c, {0, 0, 1}}};
}

// Where a world point lands, in pixels from the framebuffer's first row.
glm::dvec2 pixelOf(const glm::mat4& clip, glm::vec3 p) {
    const glm::dvec4 c = glm::dmat4(clip) * glm::dvec4(glm::dvec3(p), 1.0);
    return {(c.x / c.w + 1) * 0.5 * kW, (c.y / c.w + 1) * 0.5 * kH};
}

}  // namespace

TEST(ContentRect, HoldsEveryVertexWithTheMarginAndLittleMore) {
    const glm::mat4 clip = clipOf(camera());
    const auto tri = triangle({-0.5f, 0, 0}, {0.7f, 0.2f, 0.1f}, {0, 0, 0.8f});
    const int margin = 2;
    const PixelRect r = render::contentRect(tri, clip, kW, kH, margin);
    double lowX = 1e9, lowY = 1e9, highX = -1e9, highY = -1e9;
    for (const auto& v : tri) {
        const glm::dvec2 p = pixelOf(clip, v.position);
        lowX = std::min(lowX, p.x), highX = std::max(highX, p.x), lowY = std::min(lowY, p.y),
        highY = std::max(highY, p.y);
    }
    ASSERT_GT(lowX, margin + 1.0);  // the triangle is well inside the frame
    ASSERT_LT(highY, kH - margin - 1.0);
    // Every pixel the triangle can touch, plus `margin` on each side...
    EXPECT_LE(r.x0, std::floor(lowX) - margin);
    EXPECT_LE(r.y0, std::floor(lowY) - margin);
    EXPECT_GE(r.x1, std::ceil(highX) + margin);
    EXPECT_GE(r.y1, std::ceil(highY) + margin);
    // ...and at most a pixel more.
    EXPECT_GE(r.x0, std::floor(lowX) - margin - 1);
    EXPECT_GE(r.y0, std::floor(lowY) - margin - 1);
    EXPECT_LE(r.x1, std::ceil(highX) + margin + 1);
    EXPECT_LE(r.y1, std::ceil(highY) + margin + 1);
    EXPECT_LT(r.width() * r.height(), kW * kH / 2);
}

TEST(ContentRect, ClipsToTheFrame) {
    const glm::mat4 clip = clipOf(frontCamera());
    // A long thin triangle reaching far out of the picture on both sides.
    const PixelRect r = render::contentRect(triangle({-50, 0, 0}, {50, 0, 0}, {0, 0, 0.05f}), clip, kW, kH, 2);
    EXPECT_EQ(r.x0, 0);
    EXPECT_EQ(r.x1, kW);
    EXPECT_GT(r.y0, 0);
    EXPECT_LT(r.y1, kH);
}

TEST(ContentRect, AVertexAtOrBehindTheEyeMeansTheWholeFrame) {
    const CameraView cam = camera();
    const glm::mat4 clip = clipOf(cam);
    const glm::vec3 eye(cam.eye), behind = glm::vec3(cam.eye) * 1.5f;
    for (glm::vec3 p : {eye, behind}) {
        const PixelRect r = render::contentRect(triangle({0, 0, 0}, {0.1f, 0, 0}, p), clip, kW, kH, 2);
        EXPECT_EQ(r, (PixelRect{0, 0, kW, kH}));
    }
}

TEST(ContentRect, NothingOrNothingOnScreenIsEmpty) {
    const glm::mat4 clip = clipOf(frontCamera());
    EXPECT_TRUE(render::contentRect({}, clip, kW, kH, 2).empty());
    // Well to the side of the view, in front of the eye.
    const glm::vec3 side(40, 0, 0);
    EXPECT_TRUE(
        render::contentRect(triangle(side, side + glm::vec3(0.1f, 0, 0), side + glm::vec3(0, 0, 0.1f)), clip, kW, kH, 2)
            .empty());
}

TEST(ContentRect, AVertexJustInFrontOfTheEyeProjectsFarButSafely) {
    const CameraView cam = camera();
    const glm::mat4 clip = clipOf(cam);
    // Nearly at the eye: huge projected coordinates, clamped (UBSan checks
    // that no float-to-int conversion overflows).
    const glm::vec3 eye(cam.eye);
    const glm::vec3 toTarget = glm::normalize(-eye);
    const glm::vec3 sideways = glm::normalize(glm::cross(toTarget, glm::vec3(0, 0, 1)));
    const PixelRect r = render::contentRect(
        triangle({0, 0, 0}, eye + 1e-4f * toTarget + 3.0f * sideways, eye + 1e-4f * toTarget), clip, kW, kH, 2);
    EXPECT_GE(r.x0, 0);
    EXPECT_LE(r.x1, kW);
    EXPECT_GE(r.y0, 0);
    EXPECT_LE(r.y1, kH);
}

TEST(FillOutside, SetsEveryPixelOutsideAndNoneInside) {
    ImageRGBA8 img(13, 9);
    const Rgba8 inside{1, 2, 3, 4}, outside{200, 100, 50, 255};
    for (int y = 0; y < 9; ++y)
        for (int x = 0; x < 13; ++x) img.set(x, y, inside);
    const PixelRect keep{3, 2, 10, 7};
    render::fillOutside(img, keep, outside);
    for (int y = 0; y < 9; ++y)
        for (int x = 0; x < 13; ++x) {
            const bool in = x >= keep.x0 && x < keep.x1 && y >= keep.y0 && y < keep.y1;
            EXPECT_EQ(img.at(x, y), in ? inside : outside) << x << "," << y;
        }
}

TEST(FillOutside, AnEmptyOrOverhangingRectangleIsClipped) {
    ImageRGBA8 img(7, 5);
    render::fillOutside(img, {}, {9, 9, 9, 255});
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 7; ++x) EXPECT_EQ(img.at(x, y), (Rgba8{9, 9, 9, 255}));
    render::fillOutside(img, {-3, -2, 4, 20}, {1, 1, 1, 255});  // reaches past three sides: no write outside (ASan)
    EXPECT_EQ(img.at(3, 4), (Rgba8{9, 9, 9, 255}));
    EXPECT_EQ(img.at(4, 0), (Rgba8{1, 1, 1, 255}));
}
