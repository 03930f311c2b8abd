// FXAA on the CPU: what it must leave alone, and that it brings a jagged
// edge closer to the edge's true coverage.
#include "render/fxaa.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <utility>

using namespace cgem;

namespace {

constexpr int kW = 80, kH = 48;

// A dark shape on white, drawn the way one sample per pixel draws it: a pixel
// is dark when its centre is inside.
ImageRGBA8 aliased(const std::function<bool(double, double)>& inside, int width = kW, int height = kH) {
    ImageRGBA8 img(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::uint8_t v = inside(x + 0.5, y + 0.5) ? 20 : 255;
            img.set(x, y, {v, v, v, 255});
        }
    return img;
}

// The same with each pixel's true coverage (16 x 16 samples), as a perfectly
// smoothed picture would have it.
ImageRGBA8 covered(const std::function<bool(double, double)>& inside) {
    ImageRGBA8 img(kW, kH);
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            int in = 0;
            for (int j = 0; j < 16; ++j)
                for (int i = 0; i < 16; ++i) in += inside(x + (i + 0.5) / 16, y + (j + 0.5) / 16) ? 1 : 0;
            const std::uint8_t v = static_cast<std::uint8_t>(std::lround(255 - (255 - 20) * in / 256.0));
            img.set(x, y, {v, v, v, 255});
        }
    return img;
}

double meanError(const ImageRGBA8& a, const ImageRGBA8& b) {
    double sum = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) sum += std::abs(int(a.at(x, y).r) - int(b.at(x, y).r));
    return sum / (kW * kH);
}

TEST(Fxaa, FlatAndGentleAreasAreLeftAsTheyAre) {
    ImageRGBA8 img(kW, kH);
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) img.set(x, y, {static_cast<std::uint8_t>(100 + x / 8), 120, 200, 255});
    const ImageRGBA8 before = img;
    render::FxaaScratch scratch;
    render::applyFxaa(img, scratch);
    EXPECT_EQ(img, before);
}

TEST(Fxaa, JaggedEdgesComeCloserToTheirTrueCoverage) {
    // A shallow slope, a steep one and a circle: the stair steps one sample
    // per pixel leaves, each way round.
    // Long straight steps are where FXAA does best; a small circle's short
    // ones it smooths less (measured: 57%, 59% and 26% less error).
    const std::pair<std::function<bool(double, double)>, double> shapes[] = {
        {[](double x, double y) { return y > 10 + 0.13 * x; }, 0.6},
        {[](double x, double y) { return x > 20 + 0.31 * y; }, 0.6},
        {[](double x, double y) { return std::hypot(x - 40, y - 24) < 17.3; }, 0.85},
    };
    for (const auto& [inside, atMost] : shapes) {
        ImageRGBA8 img = aliased(inside);
        const ImageRGBA8 truth = covered(inside);
        const double before = meanError(img, truth);
        render::FxaaScratch scratch;
        render::applyFxaa(img, scratch);
        const double after = meanError(img, truth);
        EXPECT_GT(before, 0.5);
        EXPECT_LT(after, atMost * before) << "before " << before << ", after " << after;
        // Only pixels next to the edge change: anything two pixels away from
        // a colour change is untouched.
        const ImageRGBA8 original = aliased(inside);
        for (int y = 2; y < kH - 2; ++y)
            for (int x = 2; x < kW - 2; ++x) {
                bool nearEdge = false;
                for (int dy = -2; dy <= 2; ++dy)
                    for (int dx = -2; dx <= 2; ++dx) nearEdge |= original.at(x + dx, y + dy) != original.at(x, y);
                if (!nearEdge) {
                    EXPECT_EQ(img.at(x, y), original.at(x, y)) << x << "," << y;
                }
            }
    }
}

TEST(Fxaa, TheSamePictureGivesTheSameBytesAndAlphaStays) {
    const auto inside = [](double x, double y) { return std::hypot(x - 40, y - 24) < 17.3; };
    ImageRGBA8 a = aliased(inside), b = aliased(inside);
    render::FxaaScratch s1, s2;
    render::applyFxaa(a, s1);
    render::applyFxaa(a, s1);  // scratch reused: no state carries over
    render::applyFxaa(b, s2);
    render::applyFxaa(b, s2);
    EXPECT_EQ(a, b);
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) ASSERT_EQ(a.at(x, y).a, 255);
}

TEST(Fxaa, ARegionRingedByTheFlatOutsideGivesTheWholePassBytes) {
    // A circle and a shallow edge ending a few pixels inside the region's
    // border, whose searches along the edge run out of the region; in a
    // picture of the region's size and in one so large that the pixels far
    // from its border search without clamping.
    for (const int shift : {0, 60}) {
        const auto inside = [shift](double x, double y) {
            x -= shift, y -= shift;
            return std::hypot(x - 36, y - 22) < 9.3 || (x > 14 && x < 160 && y > 34 + 0.03 * x && y < 42);
        };
        const int w = 172 + 2 * shift, h = kH + 2 * shift;
        ImageRGBA8 whole = aliased(inside, w, h), part = aliased(inside, w, h);
        render::FxaaScratch s1, s2;
        render::applyFxaa(whole, s1);
        // The shapes span x 14..160, y 12..42 (before the shift).
        render::applyFxaa(part, s2, {12 + shift, 10 + shift, 162 + shift, 44 + shift});
        EXPECT_EQ(part, whole) << "shift " << shift;
        EXPECT_NE(whole, aliased(inside, w, h));  // there was something to smooth
    }
}

TEST(Fxaa, ARegionReadsAndWritesNothingOutsideIt) {
    // A circle inside a small region; bands across regions wide and tall
    // enough that their middle pixels search without clamping, whose edges'
    // searches run to their full reach, out through the region's sides
    // (where a search that missed its clamp would read outside the region's
    // luma: ASan).
    struct Case {
        std::function<bool(double, double)> inside;
        int width, height;
        PixelRect region;
    };
    const Case cases[] = {
        {[](double x, double y) { return std::hypot(x - 36, y - 22) < 9.3; }, kW, kH, {24, 10, 50, 36}},
        {[](double, double y) { return y > 20 && y < 27.5; }, 220, kH, {40, 8, 180, 40}},
        {[](double x, double) { return x > 30 && x < 37.5; }, kW, 130, {8, 20, 70, 110}},  // the same, up and down
    };
    for (const Case& c : cases) {
        // Outside the region: stripes, which the pass must neither smooth nor see.
        auto striped = [&](ImageRGBA8 img) {
            for (int y = 0; y < c.height; ++y)
                for (int x = 0; x < c.width; ++x)
                    if (x < c.region.x0 || x >= c.region.x1 || y < c.region.y0 || y >= c.region.y1)
                        img.set(x, y, {static_cast<std::uint8_t>(x % 2 ? 0 : 255), 0, 0, 255});
            return img;
        };
        ImageRGBA8 flat = aliased(c.inside, c.width, c.height), noisy = striped(flat);
        render::FxaaScratch s1, s2;
        render::applyFxaa(flat, s1, c.region);
        render::applyFxaa(noisy, s2, c.region);
        EXPECT_EQ(noisy, striped(flat)) << c.width;
        EXPECT_NE(flat, aliased(c.inside, c.width, c.height));
    }
}

TEST(Fxaa, TinyPicturesAreFine) {
    for (auto [w, h] : {std::pair{1, 1}, {1, 5}, {5, 1}, {2, 2}, {3, 2}}) {
        ImageRGBA8 img(w, h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) img.set(x, y, {static_cast<std::uint8_t>((x + y) % 2 ? 255 : 0), 0, 0, 255});
        render::FxaaScratch scratch;
        render::applyFxaa(img, scratch);  // no read outside the picture (ASan)
        render::applyFxaa(img, scratch, {-4, -4, w + 4, h + 4});  // a region past the picture is clipped to it
    }
}

}  // namespace
