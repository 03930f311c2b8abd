// Renders tiny frames with llvmpipe and asserts on pixels. On failure the
// actual image is written next to the test binary for a look.
#include "core/error.hpp"
#include "gl/renderer.hpp"
#include "imageio/image_files.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

using namespace cgem;

namespace {

constexpr int kW = 96, kH = 64;
const Color kRed{0.85f, 0.1f, 0.1f};
const Color kWhite{1, 1, 1};

gl::GlContext& context() {
    static auto ctx = gl::createOffscreenContext();
    return *ctx;
}

// Where a world point lands in the image (x right, y down), as the renderer projects it.
glm::dvec2 project(const CameraView& cam, const glm::dvec3& p, int w, int h) {
    glm::dvec4 clip = render::clipFromWorld(cam, static_cast<double>(w) / h) * glm::dvec4(p, 1.0);
    glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
    return {(ndc.x * 0.5 + 0.5) * w, (1.0 - (ndc.y * 0.5 + 0.5)) * h};
}

void keepForInspection(const ImageRGBA8& img, const std::string& name) {
    imageio::writeStill(std::string(::testing::TempDir()) + "/" + name + ".png", img);
}

CameraView frontCamera() {
    // Looking along +y at the origin, z up: world x is image right, world z image up.
    CameraView cam;
    cam.eye = {0, -6, 0};
    cam.target = {0, 0, 0};
    cam.upHint = {0, 0, 1};
    cam.fovYDeg = 30;
    return cam;
}

// Red in hue, whatever the shading: lit or shadowed sides of a red arrow.
bool isReddish(Rgba8 c) { return c.r > 60 && c.r > 2.5 * c.g && c.r > 2.5 * c.b; }

bool reddishNear(const ImageRGBA8& img, glm::dvec2 p) {
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int x = static_cast<int>(p.x) + dx, y = static_cast<int>(p.y) + dy;
            if (x >= 0 && y >= 0 && x < img.width() && y < img.height() && isReddish(img.at(x, y))) return true;
        }
    return false;
}

}  // namespace

TEST(Renderer, ContextIsGl45Core) {
    const std::string d = context().description();
    EXPECT_NE(d.find("4.5"), std::string::npos) << d;
    EXPECT_NE(d.find("Core"), std::string::npos) << d;
}

TEST(Renderer, EmptyFrameIsBackgroundEverywhere) {
    gl::Renderer r(context(), {kW, kH, 4});
    DrawList frame;
    frame.background = {0.2f, 0.4f, 0.6f};
    ImageRGBA8 img = r.render(frame);
    ASSERT_EQ(img.width(), kW);
    ASSERT_EQ(img.height(), kH);
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            Rgba8 c = img.at(x, y);
            ASSERT_NEAR(c.r, 51, 1);
            ASSERT_NEAR(c.g, 102, 1);
            ASSERT_NEAR(c.b, 153, 1);
            ASSERT_EQ(c.a, 255);
        }
}

TEST(Renderer, RedAxisArrowAppearsWhereItProjects) {
    gl::Renderer r(context(), {kW, kH, 4});
    DrawList frame;
    frame.background = kWhite;
    frame.camera.eye = {5, 4, 3};
    frame.camera.target = {0, 0, 0};
    const glm::dvec3 a = glm::dvec3(1, 2, 2) / 3.0;
    frame.primitives.push_back(ArrowPrim{{0, 0, 0}, 1.6 * a, 0.05, {kRed, 1.0}});
    ImageRGBA8 img = r.render(frame);
    // Background at the corners.
    for (auto [x, y] : {std::pair{0, 0}, {kW - 1, 0}, {0, kH - 1}, {kW - 1, kH - 1}})
        EXPECT_EQ(img.at(x, y), (Rgba8{255, 255, 255, 255})) << x << "," << y;
    // Red along the projected shaft.
    for (double t : {0.2, 0.4, 0.6}) {
        glm::dvec2 p = project(frame.camera, t * 1.6 * a, kW, kH);
        EXPECT_TRUE(reddishNear(img, p)) << "t=" << t << " at " << p.x << "," << p.y;
    }
    if (HasFailure()) keepForInspection(img, "red_axis_arrow");
}

TEST(Renderer, ObjectPlacedTopLeftAppearsTopLeft) {
    gl::Renderer r(context(), {kW, kH, 4});
    DrawList frame;
    frame.background = kWhite;
    frame.camera = frontCamera();
    // World -x is image left, +z is image up: a point there must land top-left.
    frame.primitives.push_back(PointPrim{{-1.6, 0, 1.0}, 0.2, {kRed, 1.0}});
    ImageRGBA8 img = r.render(frame);
    glm::dvec2 p = project(frame.camera, {-1.6, 0, 1.0}, kW, kH);
    ASSERT_LT(p.x, kW / 2.0);
    ASSERT_LT(p.y, kH / 2.0);
    EXPECT_TRUE(isReddish(img.at(int(p.x), int(p.y))));
    // Nothing red in the other three quadrants: the image is not flipped.
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            if (x >= kW / 2 || y >= kH / 2) {
                ASSERT_FALSE(isReddish(img.at(x, y))) << x << "," << y;
            }
        }
    if (HasFailure()) keepForInspection(img, "top_left");
}

TEST(Renderer, MsaaGivesIntermediateValuesOnEdges) {
    DrawList frame;
    frame.background = kWhite;
    frame.camera = frontCamera();
    // A flat dark disk facing the camera: its inside shades evenly, so with
    // MSAA only its rim holds values between the inside and the background.
    frame.primitives.push_back(DiskPrim{{0, 0, 0}, {0, -1, 0}, 0.8, {{0, 0, 0}, 1.0}, {}});
    auto countIntermediate = [&](int samples) {
        gl::Renderer r(context(), {kW, kH, samples});
        ImageRGBA8 img = r.render(frame);
        const int inside = img.at(kW / 2, kH / 2).g;
        int n = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                const int v = img.at(x, y).g;
                if (v > inside + 25 && v < 230) ++n;
            }
        return n;
    };
    {
        gl::Renderer r(context(), {kW, kH, 4});
        EXPECT_EQ(r.samples(), 4);
    }
    const int withMsaa = countIntermediate(4);
    const int without = countIntermediate(1);
    EXPECT_GT(withMsaa, 20);
    EXPECT_GT(withMsaa, 4 * std::max(without, 1)) << "without MSAA: " << without;
}

TEST(Renderer, FxaaSmoothsEdgesOfOneSampleAndNothingElse) {
    DrawList frame;
    frame.background = kWhite;
    frame.camera = frontCamera();
    frame.primitives.push_back(DiskPrim{{0, 0, 0}, {0, -1, 0}, 0.8, {{0, 0, 0}, 1.0}, {}});
    render::RenderSettings fxaa{kW, kH, 1, render::AntiAliasing::Fxaa};
    gl::Renderer smoothed(context(), fxaa);
    gl::Renderer plain(context(), {kW, kH, 1});
    const ImageRGBA8 a = smoothed.render(frame), b = plain.render(frame);
    EXPECT_EQ(smoothed.samples(), 1);
    int intermediateA = 0, intermediateB = 0, changed = 0;
    const int inside = b.at(kW / 2, kH / 2).g;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            intermediateA += a.at(x, y).g > inside + 25 && a.at(x, y).g < 230;
            intermediateB += b.at(x, y).g > inside + 25 && b.at(x, y).g < 230;
            changed += a.at(x, y) != b.at(x, y);
        }
    EXPECT_GT(intermediateA, 20);
    EXPECT_GT(intermediateA, 3 * std::max(intermediateB, 1)) << "one sample: " << intermediateB;
    EXPECT_LT(changed, kW * kH / 8) << "FXAA changes only the rim";
    EXPECT_EQ(a.at(kW / 2, kH / 2), b.at(kW / 2, kH / 2));
    EXPECT_EQ(a.at(1, 1), b.at(1, 1));
}

TEST(Renderer, DepthHidesFartherOpaqueObject) {
    gl::Renderer r(context(), {kW, kH, 4});
    DrawList frame;
    frame.background = kWhite;
    frame.camera = frontCamera();
    // Near blue sphere drawn first, far red sphere drawn second behind it.
    frame.primitives.push_back(PointPrim{{0, -1, 0}, 0.4, {{0.1f, 0.2f, 0.9f}, 1.0}});
    frame.primitives.push_back(PointPrim{{0, 1, 0}, 0.6, {kRed, 1.0}});
    ImageRGBA8 img = r.render(frame);
    Rgba8 c = img.at(kW / 2, kH / 2);
    EXPECT_GT(c.b, c.r) << int(c.r) << "," << int(c.g) << "," << int(c.b);
}

TEST(Renderer, TranslucentSurfaceBlendsOverOpaque) {
    gl::Renderer r(context(), {kW, kH, 4});
    DrawList frame;
    frame.background = kWhite;
    frame.camera = frontCamera();
    // An opaque red sphere behind a half-transparent blue disk, listed first.
    frame.primitives.push_back(DiskPrim{{0, -1, 0}, {0, -1, 0}, 1.0, {{0.1f, 0.2f, 0.9f}, 0.5}, {}});
    frame.primitives.push_back(PointPrim{{0, 1, 0}, 0.6, {kRed, 1.0}});
    ImageRGBA8 img = r.render(frame);
    Rgba8 center = img.at(kW / 2, kH / 2);
    // Both contribute: red from behind, blue from the disk.
    EXPECT_GT(center.r, 60) << int(center.r) << "," << int(center.g) << "," << int(center.b);
    EXPECT_GT(center.b, 60) << int(center.r) << "," << int(center.g) << "," << int(center.b);
    // Off the sphere, the disk tints white towards blue but stays lighter than opaque.
    Rgba8 side = img.at(kW / 2 + 18, kH / 2);
    EXPECT_GT(side.b, side.r);
    EXPECT_GT(side.r, 80);
    EXPECT_EQ(center.a, 255);
    if (HasFailure()) keepForInspection(img, "translucent");
}

TEST(Renderer, SameFrameRendersIdentically) {
    gl::Renderer r(context(), {kW, kH, 4});
    DrawList frame;
    frame.camera.eye = {5, 4, 3};
    frame.primitives.push_back(ConeSurfacePrim{{0, 0, 0}, glm::dvec3(1, 2, 2) / 3.0, {1, 0, 0}, 4.0, {kRed, 0.4}, {}});
    frame.primitives.push_back(
        ArcPrim{{0.1, 0.2, 0.2}, glm::dvec3(1, 2, 2) / 3.0, {0.9, -0.2, -0.2}, 4.0, 0.02, {kRed, 1}, {}});
    EXPECT_TRUE(r.render(frame) == r.render(frame));
}

// Drawing only the part the shapes cover gives the picture of drawing every
// pixel: the background exact, the shapes' edges the same but for the odd
// pixel whose coverage a rounding in the moved viewport tips (about one in
// two thousand edge pixels).
TEST(Renderer, DrawingOnlyTheCoveredPartGivesTheWholePicture) {
    constexpr int w = 192, h = 108;
    const Color sky{0.13f, 0.57f, 0.91f};
    struct Case {
        const char* name;
        DrawList frame;
    };
    std::vector<Case> cases;
    {
        DrawList f;  // a small arrow in the middle
        f.background = sky;
        f.camera.eye = {5, 4, 3};
        f.primitives.push_back(ArrowPrim{{0, 0, 0}, glm::dvec3(0.5, 1, 1), 0.05, {kRed, 1.0}});
        cases.push_back({"arrow", f});
    }
    {
        DrawList f;  // opaque and translucent shapes running off the right edge
        f.background = kWhite;
        f.camera = frontCamera();
        f.primitives.push_back(ConeSurfacePrim{{0.8, 0, -0.2}, {0, 0, 1}, {1, 0, 0}, 3.0, {kRed, 0.4}, {}});
        f.primitives.push_back(PointPrim{{1.7, 0, 0.3}, 0.5, {{0.1f, 0.2f, 0.9f}, 1.0}});
        cases.push_back({"off the edge", f});
    }
    {
        DrawList f;  // a segment from beside the camera to far in front: the whole frame
        f.background = sky;
        f.camera = frontCamera();
        f.primitives.push_back(SegmentPrim{{0.3, -7, 0.1}, {0.2, 3, -0.4}, 0.03, 0.0, {kRed, 1.0}});
        f.primitives.push_back(PointPrim{{-0.5, 0, 0}, 0.3, {{0.1f, 0.6f, 0.2f}, 1.0}});
        cases.push_back({"behind the eye", f});
    }
    {
        DrawList f;  // nothing at all
        f.background = sky;
        cases.push_back({"empty", f});
    }
    for (const auto& [aa, samples] : {std::pair{render::AntiAliasing::Fxaa, 1},
                                      {render::AntiAliasing::Multisample, 4},
                                      {render::AntiAliasing::Multisample, 1}}) {
        render::RenderSettings whole{w, h, samples, aa};
        whole.cropToContent = false;
        render::RenderSettings cropped = whole;
        cropped.cropToContent = true;
        gl::Renderer full(context(), whole), part(context(), cropped);
        for (const Case& c : cases) {
            const ImageRGBA8 a = full.render(c.frame), b = part.render(c.frame);
            const Rgba8 background = a.at(0, 0);
            int shape = 0, differ = 0, differOnBackground = 0;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    const bool isShape = a.at(x, y) != background;
                    shape += isShape;
                    differ += a.at(x, y) != b.at(x, y);
                    // A pixel of background far from any shape pixel must match exactly.
                    bool nearShape = false;
                    for (int dy = -2; dy <= 2 && !nearShape; ++dy)
                        for (int dx = -2; dx <= 2 && !nearShape; ++dx) {
                            const int xx = std::clamp(x + dx, 0, w - 1), yy = std::clamp(y + dy, 0, h - 1);
                            nearShape = a.at(xx, yy) != background;
                        }
                    differOnBackground += !nearShape && a.at(x, y) != b.at(x, y);
                }
            const std::string what = std::string(c.name) + ", samples " + std::to_string(samples);
            EXPECT_EQ(differOnBackground, 0) << what;
            EXPECT_LE(differ, 2 + shape / 200) << what << ": " << shape << " shape pixels";
            if (std::string(c.name) != "empty") {
                EXPECT_GT(shape, 100) << what;
            }
            if (HasFailure()) {
                keepForInspection(a, "whole_" + what);
                keepForInspection(b, "cropped_" + what);
                return;
            }
        }
    }
}

// The steps a video's loop takes, the next frame drawn before the last one
// is finished, give each frame's picture.
TEST(Renderer, DrawingTheNextFrameBeforeFinishingThisOneChangesNeither) {
    render::RenderSettings settings{kW, kH, 1, render::AntiAliasing::Fxaa};
    gl::Renderer r(context(), settings);
    DrawList a, b;
    a.background = kWhite;
    a.camera = frontCamera();
    a.primitives.push_back(PointPrim{{-0.9, 0, 0.3}, 0.3, {kRed, 1.0}});  // small, upper left
    b.background = Color{0.2f, 0.3f, 0.4f};
    b.camera = frontCamera();
    b.primitives.push_back(
        DiskPrim{{0.4, 0, -0.2}, {0, -1, 0}, 0.7, {{0.9f, 0.8f, 0.1f}, 1.0}, {}});  // large, lower right
    const ImageRGBA8 wantA = r.render(a), wantB = r.render(b);
    ImageRGBA8 gotA, gotB;
    r.draw(a);
    const auto partA = r.readBack(gotA);
    r.draw(b);
    r.finish(a, gotA, partA);
    const auto partB = r.readBack(gotB);
    r.finish(b, gotB, partB);
    EXPECT_TRUE(gotA == wantA);
    EXPECT_TRUE(gotB == wantB);
    EXPECT_FALSE(partA.rect == partB.rect);  // each finished by its own part
}

TEST(Renderer, RejectsBadSize) {
    EXPECT_THROW(gl::Renderer(context(), {0, 10, 4}), cgem::InputError);
    EXPECT_THROW(gl::Renderer(context(), {10, -1, 4}), cgem::InputError);
}

TEST(Renderer, LabelIsDrawnBeyondTheArrowTipOverGeometry) {
    text::Typesetter typesetter(text::Typesetter::defaultFonts());
    const int w = 240, h = 160;
    gl::Renderer r(context(), {w, h, 4}, &typesetter);
    DrawList frame;
    frame.background = kWhite;
    frame.camera = frontCamera();
    // An arrow pointing right, its red label beyond the tip, over a large blue disk behind.
    frame.primitives.push_back(DiskPrim{{0, 1, 0}, {0, -1, 0}, 3.0, {{0.1f, 0.2f, 0.9f}, 1.0}, {}});
    frame.primitives.push_back(ArrowPrim{{-1, 0, 0}, {0.6, 0, 0}, 0.03, {{0.1f, 0.6f, 0.1f}, 1.0}});
    // 150 px at 720 rows is about 33 px in this 160-row frame.
    frame.labels.push_back(LabelPrim{"**a**", {0.6, 0, 0}, {-1, 0, 0}, {0, 0}, 150, {kRed, 1.0}});
    ImageRGBA8 img = r.render(frame);
    const glm::dvec2 tip = project(frame.camera, {0.6, 0, 0}, w, h);
    int redRight = 0, redLeft = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (isReddish(img.at(x, y))) (x > tip.x ? redRight : redLeft)++;
    EXPECT_GT(redRight, 30) << "label missing beyond the tip";
    EXPECT_EQ(redLeft, 0) << "label overlaps the arrow";
    if (HasFailure()) keepForInspection(img, "label");
}

TEST(Renderer, LabelsWithoutTypesetterAreAnError) {
    gl::Renderer r(context(), {kW, kH, 4});
    DrawList frame;
    frame.labels.push_back(LabelPrim{"x", {0, 0, 0}, {0, 0, 0}, {0, 0}, 20, {kRed, 1.0}});
    EXPECT_THROW(r.render(frame), cgem::RuntimeError);
}

TEST(Renderer, ProjectToScreenIsBehindCameraAware) {
    const CameraView cam = frontCamera();
    EXPECT_TRUE(render::projectToScreen(cam, {0, 0, 0}, 100, 100).visible);
    EXPECT_NEAR(render::projectToScreen(cam, {0, 0, 0}, 100, 100).px.x, 50, 1e-9);
    EXPECT_FALSE(render::projectToScreen(cam, {0, -10, 0}, 100, 100).visible);
}

TEST(Renderer, ScreenTextAndRectsLandWhereTheyArePlaced) {
    text::Typesetter typesetter(text::Typesetter::defaultFonts());
    const int w = 160, h = 90;  // 1/8 of 1280x720: overlay units scale by 1/8
    gl::Renderer r(context(), {w, h, 4}, &typesetter);
    DrawList frame;
    frame.background = kWhite;
    // Red text at the top-left; a blue bar anchored from the bottom-right edge.
    frame.texts.push_back(ScreenText{"**M**", {40, 40}, HAlign::Left, VAlign::Top, 200, {kRed, 1.0}});
    frame.rects.push_back(ScreenRect{{-200, -200}, {160, 80}, {{0.1f, 0.2f, 0.9f}, 1.0}});
    ImageRGBA8 img = r.render(frame);
    int redTopLeft = 0, redElsewhere = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (isReddish(img.at(x, y))) (x < w / 2 && y < h / 2 ? redTopLeft : redElsewhere)++;
    EXPECT_GT(redTopLeft, 40);
    EXPECT_EQ(redElsewhere, 0);
    // The bar spans x in [w - 25, w - 5), y in [h - 25, h - 15).
    const Rgba8 inBar = img.at(w - 15, h - 20), outside = img.at(w - 15, h - 10);
    EXPECT_GT(inBar.b, 200);
    EXPECT_LT(inBar.r, 60);
    EXPECT_EQ(outside, (Rgba8{255, 255, 255, 255}));
    if (HasFailure()) keepForInspection(img, "overlays");
}

TEST(Renderer, PlaneAppearsWhereItProjectsAndAlikeFromEitherSide) {
    gl::Renderer r(context(), {kW, kH, 4});
    DrawList frame;
    frame.background = kWhite;
    frame.camera = frontCamera();
    // In the y = 0 plane, facing the camera (u x v = -y); then the same patch facing away.
    const glm::dvec3 c(0.3, 0, 0.2), u(0.6, 0, 0), v(0, 0, 0.4);
    frame.primitives.push_back(PlanePrim{c, u, v, {kRed, 1.0}});
    const ImageRGBA8 front = r.render(frame);
    for (double s : {-0.8, 0.0, 0.8})
        for (double t : {-0.8, 0.8}) {
            const glm::dvec2 inside = project(frame.camera, c + s * u + t * v, kW, kH);
            EXPECT_TRUE(isReddish(front.at(int(inside.x), int(inside.y)))) << "inside at " << s << "," << t;
            const glm::dvec2 outside = project(frame.camera, c + 1.3 * s * u + 1.3 * t * v + 0.3 * t * v, kW, kH);
            EXPECT_EQ(front.at(int(outside.x), int(outside.y)), (Rgba8{255, 255, 255, 255}))
                << "outside at " << s << "," << t;
        }
    // Two-sided: seen from its back it is lit like its front.
    std::get<PlanePrim>(frame.primitives[0]).halfV = -v;
    const ImageRGBA8 back = r.render(frame);
    const glm::dvec2 mid = project(frame.camera, c, kW, kH);
    const Rgba8 f = front.at(int(mid.x), int(mid.y)), b = back.at(int(mid.x), int(mid.y));
    EXPECT_NEAR(f.r, b.r, 2);
    EXPECT_NEAR(f.g, b.g, 2);
    EXPECT_NEAR(f.b, b.b, 2);
    if (HasFailure()) {
        keepForInspection(front, "plane_front");
        keepForInspection(back, "plane_back");
    }
}
