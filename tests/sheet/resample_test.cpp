// The sheet's resample against OpenImageIO's resize with its default filters
// (what the sheet used before), on a picture with
// what a lesson frame has: flat ground, hard edges at every angle, thin
// lines, gradients; and its own properties.
#include "sheet/resample.hpp"

#include "core/error.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

using namespace cgem;

namespace {

ImageRGBA8 openImageIoResize(const ImageRGBA8& image, int width, int height) {
    ImageRGBA8 source = image;  // an ImageBuf wraps only writable memory
    const OIIO::ImageBuf src(OIIO::ImageSpec(image.width(), image.height(), 4, OIIO::TypeDesc::UINT8), source.data());
    OIIO::ImageBuf dst(OIIO::ImageSpec(width, height, 4, OIIO::TypeDesc::UINT8));
    EXPECT_TRUE(OIIO::ImageBufAlgo::resize(dst, src)) << dst.geterror();
    ImageRGBA8 out(width, height);
    EXPECT_TRUE(dst.get_pixels(OIIO::ROI(0, width, 0, height, 0, 1, 0, 4), OIIO::TypeDesc::UINT8, out.data()));
    return out;
}

// A disc, a thin diagonal line, a vertical bar and a gradient on white.
ImageRGBA8 lessonLike(int w, int h) {
    ImageRGBA8 im(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            Rgba8 c{255, 255, 255, 255};
            const double dx = x - 0.3 * w, dy = y - 0.4 * h;
            if (dx * dx + dy * dy < 0.04 * w * w) c = {40, 90, 200, 255};
            if (std::abs((x - 0.1 * w) * 0.6 - (y - 0.2 * h)) < 1.5) c = {200, 30, 30, 255};
            if (x > 0.7 * w && x < 0.72 * w) c = {30, 30, 30, 255};
            if (y > 0.8 * h)
                c = {static_cast<std::uint8_t>(255 * x / w), 128, static_cast<std::uint8_t>(255 - 255 * x / w), 255};
            im.set(x, y, c);
        }
    return im;
}

struct Difference {
    int largest = 0;
    double mean = 0;
};

// Over pixels at least `border` from the edges (the two treat the picture's
// edge differently: OpenImageIO repeats the edge pixel, resample weighs only
// pixels inside).
Difference differenceOf(const ImageRGBA8& a, const ImageRGBA8& b, int border) {
    Difference d;
    long long n = 0, sum = 0;
    for (int y = border; y < a.height() - border; ++y)
        for (int x = border; x < a.width() - border; ++x) {
            const Rgba8 p = a.at(x, y), q = b.at(x, y);
            for (int e : {std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b), std::abs(p.a - q.a)}) {
                d.largest = std::max(d.largest, e);
                sum += e;
                ++n;
            }
        }
    d.mean = static_cast<double>(sum) / static_cast<double>(n);
    return d;
}

}  // namespace

TEST(Resample, GivesOpenImageIosPicture) {
    const ImageRGBA8 big = lessonLike(800, 600);
    // A figure into a sheet cell (5x), a frame drawn at twice the cell (2x),
    // and a ratio that is not a whole number.
    // And a picture smaller than its cell, enlarged.
    for (auto [w, h] : {std::pair{160, 120}, std::pair{400, 300}, std::pair{301, 226}, std::pair{1000, 750}}) {
        const Difference d = differenceOf(sheet::resample(big, w, h), openImageIoResize(big, w, h), 3);
        EXPECT_LE(d.largest, 2) << w << "x" << h;
        EXPECT_LT(d.mean, 0.1) << w << "x" << h;
    }
}

TEST(Resample, KeepsEdgesWhereTheyWere) {
    // A vertical step at x = 600 of 1200 lands between columns 119 and 120 of
    // 240: the two sides mirror each other.
    ImageRGBA8 step(1200, 40);
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 1200; ++x) step.set(x, y, x < 600 ? Rgba8{0, 0, 0, 255} : Rgba8{255, 255, 255, 255});
    const ImageRGBA8 r = sheet::resample(step, 240, 8);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(r.at(119 - k, 4).r + r.at(120 + k, 4).r, 255, 1) << k;
    EXPECT_EQ(r.at(100, 4).r, 0);
    EXPECT_EQ(r.at(140, 4).r, 255);
}

TEST(Resample, SameSizeIsTheSamePicture) {
    const ImageRGBA8 im = lessonLike(64, 48);
    const ImageRGBA8 r = sheet::resample(im, 64, 48);
    EXPECT_EQ(differenceOf(r, im, 0).largest, 0);
}

TEST(Resample, EnlargesSmoothly) {
    // Two pixels, black and white, to 8: a ramp that only rises.
    ImageRGBA8 two(2, 1);
    two.set(0, 0, {0, 0, 0, 255});
    two.set(1, 0, {255, 255, 255, 255});
    const ImageRGBA8 r = sheet::resample(two, 8, 1);
    EXPECT_LT(r.at(0, 0).r, 40);
    EXPECT_GT(r.at(7, 0).r, 215);
    for (int x = 1; x < 8; ++x) EXPECT_GE(r.at(x, 0).r, r.at(x - 1, 0).r) << x;
}

TEST(Resample, RefusesEmptySizes) {
    const ImageRGBA8 im = lessonLike(8, 8);
    EXPECT_THROW(sheet::resample(im, 0, 4), InputError);
    EXPECT_THROW(sheet::resample(im, 4, -1), InputError);
}
