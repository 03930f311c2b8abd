// RGBA -> YUV 4:2:0 against a double-precision computation of the same
// formulas, and where each chroma sample takes its colour from.
#include "encode/rgb_to_yuv.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <random>
#include <string>
#include <vector>

namespace cgem::encode {
namespace {

// The planes with a few bytes of padding after each row, as an AVFrame's
// may have, holding a sentinel the conversion must not touch.
struct Planes {
    static constexpr int kPad = 3;
    static constexpr std::uint8_t kSentinel = 0xA5;
    int w, h, cw, ch;
    std::vector<std::uint8_t> y, u, v;
    Planes(int width, int height)
        : w(width),
          h(height),
          cw((width + 1) / 2),
          ch((height + 1) / 2),
          y(planeBytes(w, h), kSentinel),
          u(planeBytes(cw, ch), kSentinel),
          v(planeBytes(cw, ch), kSentinel) {}
    static std::size_t planeBytes(int width, int rows) {
        return static_cast<std::size_t>(width + kPad) * static_cast<std::size_t>(rows);
    }
    // Where sample (x, row) is in a plane `width` samples wide (before its padding).
    static std::size_t at(int x, int row, int width) {
        return static_cast<std::size_t>(row) * static_cast<std::size_t>(width + kPad) + static_cast<std::size_t>(x);
    }
    void convert(const ImageRGBA8& img, YuvMatrix m, ChromaSiting s) {
        std::uint8_t* planes[3] = {y.data(), u.data(), v.data()};
        const int strides[3] = {w + kPad, cw + kPad, cw + kPad};
        rgbaToYuv420(img, m, s, planes, strides);
    }
    int luma(int x, int row) const { return y[at(x, row, w)]; }
    int cb(int i, int j) const { return u[at(i, j, cw)]; }
    int cr(int i, int j) const { return v[at(i, j, cw)]; }
    bool paddingUntouched() const {
        auto untouched = [](const std::vector<std::uint8_t>& plane, int width, int rows) {
            for (int r = 0; r < rows; ++r)
                for (int i = width; i < width + kPad; ++i)
                    if (plane[at(i, r, width)] != kSentinel) return false;
            return true;
        };
        return untouched(y, w, h) && untouched(u, cw, ch) && untouched(v, cw, ch);
    }
};

// Rounded to the nearest code, up to the coefficients' 1/65536 precision
// (at most 3 x 255 / 2^17 = 0.006 of a step).
constexpr double kHalfStep = 0.5 + 0.006;

// Y'CbCr from R'G'B' in [0, 255], limited range, as the standards write it.
void reference(double r, double g, double b, YuvMatrix m, double& y, double& cb, double& cr) {
    const double kr = m == YuvMatrix::Bt709 ? 0.2126 : 0.299, kb = m == YuvMatrix::Bt709 ? 0.0722 : 0.114;
    const double e = (kr * r + (1 - kr - kb) * g + kb * b) / 255;
    y = 16 + 219 * e;
    cb = 128 + 224 * (b / 255 - e) / (2 * (1 - kb));
    cr = 128 + 224 * (r / 255 - e) / (2 * (1 - kr));
}

// Every code of the conversion against the standards' formulas, and nothing
// written past a row.
void expectTheFormulas(const ImageRGBA8& img, YuvMatrix m, ChromaSiting s) {
    const int w = img.width(), h = img.height();
    Planes p(w, h);
    p.convert(img, m, s);
    const std::string where =
        std::to_string(w) + "x" + std::to_string(h) + (s == ChromaSiting::Left ? " left" : " centre");
    int exactY = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const Rgba8 c = img.at(x, y);
            double ry, rcb, rcr;
            reference(c.r, c.g, c.b, m, ry, rcb, rcr);
            ASSERT_LE(std::abs(p.luma(x, y) - ry), kHalfStep) << x << "," << y << " in " << where;
            exactY += p.luma(x, y) == static_cast<int>(std::lround(ry));
        }
    EXPECT_GE(exactY, w * h * 99 / 100) << where;
    for (int j = 0; j < p.ch; ++j)
        for (int i = 0; i < p.cw; ++i) {
            // The weighted average of the RGB around the sample.
            double r = 0, g = 0, b = 0, total = 0;
            for (int dy = 0; dy < 2; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const double weight = s == ChromaSiting::Left ? (dx == 0 ? 2 : 1) : (dx == -1 ? 0 : 1);
                    const Rgba8 c = img.at(std::clamp(2 * i + dx, 0, w - 1), std::min(2 * j + dy, h - 1));
                    r += weight * c.r, g += weight * c.g, b += weight * c.b, total += weight;
                }
            double ry, rcb, rcr;
            reference(r / total, g / total, b / total, m, ry, rcb, rcr);
            ASSERT_LE(std::abs(p.cb(i, j) - rcb), kHalfStep) << i << "," << j << " in " << where;
            ASSERT_LE(std::abs(p.cr(i, j) - rcr), kHalfStep) << i << "," << j << " in " << where;
        }
    EXPECT_TRUE(p.paddingUntouched()) << where;
}

TEST(RgbToYuv, MatchesTheStandardsFormulasRoundedToTheNearestCode) {
    std::mt19937 rng(7);
    for (YuvMatrix m : {YuvMatrix::Bt709, YuvMatrix::Bt601})
        for (ChromaSiting s : {ChromaSiting::Left, ChromaSiting::Center})
            for (auto [w, h] : {std::pair{37, 23}, {64, 48}, {1, 1}, {2, 3}}) {
                ImageRGBA8 img(w, h);
                for (int y = 0; y < h; ++y)
                    for (int x = 0; x < w; ++x)
                        img.set(x, y, {std::uint8_t(rng()), std::uint8_t(rng()), std::uint8_t(rng()), 255});
                expectTheFormulas(img, m, s);
            }
}

// Runs of one colour at a row pair's ends are filled rather than computed:
// the same codes, whatever the widths, the runs' ends and the pixels that
// break them.
TEST(RgbToYuv, FlatBackgroundGivesTheCodesOfComputingIt) {
    std::mt19937 rng(11);
    auto colour = [&] { return Rgba8{std::uint8_t(rng()), std::uint8_t(rng()), std::uint8_t(rng()), 255}; };
    auto below = [&](int bound) { return static_cast<int>(rng() % static_cast<std::mt19937::result_type>(bound)); };
    for (YuvMatrix m : {YuvMatrix::Bt709, YuvMatrix::Bt601})
        for (ChromaSiting s : {ChromaSiting::Left, ChromaSiting::Center})
            for (int w : {1, 2, 3, 7, 8, 9, 16, 17, 18, 33, 64, 67})
                for (int h : {1, 2, 3, 6})
                    for (int trial = 0; trial < 4; ++trial) {
                        ImageRGBA8 img(w, h);
                        const Rgba8 background = colour(), other = trial == 3 ? colour() : background;
                        // Two backgrounds (left and right halves) in the last trial.
                        for (int y = 0; y < h; ++y)
                            for (int x = 0; x < w; ++x) img.set(x, y, 2 * x < w ? background : other);
                        for (int n = 0; n < trial; ++n) img.set(below(w), below(h), colour());
                        expectTheFormulas(img, m, s);
                        if (HasFatalFailure()) return;
                    }
}

TEST(RgbToYuv, WhiteBlackAndGreyAreTheirLimitedRangeCodes) {
    for (const std::uint8_t level : std::initializer_list<std::uint8_t>{0, 128, 255}) {
        ImageRGBA8 img(4, 2);
        for (int x = 0; x < 4; ++x)
            for (int y = 0; y < 2; ++y) img.set(x, y, {level, level, level, 255});
        Planes p(4, 2);
        p.convert(img, YuvMatrix::Bt709, ChromaSiting::Left);
        EXPECT_EQ(p.y[0], static_cast<int>(std::lround(16 + 219 * level / 255.0)));
        EXPECT_EQ(p.u[0], 128);
        EXPECT_EQ(p.v[0], 128);
    }
}

TEST(RgbToYuv, LeftSitedChromaSitsOnEvenColumnsCentredOnesBetween) {
    // One blue pixel in an odd column on white: left-sited samples on both
    // sides of it see it (weight 1 of 8 each); centre-sited, only the sample
    // whose 2 x 2 block holds it (1 of 4).
    ImageRGBA8 img(8, 2);
    for (int x = 0; x < 8; ++x)
        for (int y = 0; y < 2; ++y) img.set(x, y, {255, 255, 255, 255});
    img.set(3, 0, {0, 0, 255, 255});
    Planes left(8, 2), centre(8, 2);
    left.convert(img, YuvMatrix::Bt709, ChromaSiting::Left);
    centre.convert(img, YuvMatrix::Bt709, ChromaSiting::Center);
    EXPECT_EQ(left.u[0], 128);
    EXPECT_GT(left.u[1], 128);
    EXPECT_GT(left.u[2], 128);
    EXPECT_EQ(left.u[1], left.u[2]);
    EXPECT_EQ(left.u[3], 128);
    EXPECT_EQ(centre.u[0], 128);
    EXPECT_GT(centre.u[1], left.u[1]);  // a quarter of the weight, not an eighth
    EXPECT_EQ(centre.u[2], 128);
}

}  // namespace
}  // namespace cgem::encode
