// The GIF palette: median cut and ordered dithering (encode/palette.hpp).
#include "encode/palette.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <vector>

namespace cgem::encode {
namespace {

std::vector<std::uint8_t> rgbOf(const std::vector<PackedRgb>& pixels) {
    std::vector<std::uint8_t> out;
    for (PackedRgb p : pixels) {
        out.push_back(static_cast<std::uint8_t>(p >> 16));
        out.push_back(static_cast<std::uint8_t>(p >> 8));
        out.push_back(static_cast<std::uint8_t>(p));
    }
    return out;
}

int channel(PackedRgb c, int i) { return static_cast<int>((c >> (16 - 8 * i)) & 0xFF); }

TEST(Palette, FewColoursAreKeptExactly) {
    const std::vector<PackedRgb> pixels = {0xFF0000, 0x00FF00, 0xFF0000, 0x123456, 0xFFFFFF, 0x123456};
    PaletteBuilder b;
    const auto rgb = rgbOf(pixels);
    b.add(rgb.data(), pixels.size());
    EXPECT_EQ(b.build(255), (std::vector<PackedRgb>{0x00FF00, 0x123456, 0xFF0000, 0xFFFFFF}));

    PaletteMapper m(b.build(255));
    std::vector<std::uint8_t> idx(pixels.size());
    m.map(rgb.data(), static_cast<int>(pixels.size()), 1, idx.data(), static_cast<std::ptrdiff_t>(pixels.size()));
    EXPECT_EQ(idx, (std::vector<std::uint8_t>{2, 0, 2, 1, 3, 1}));  // exact colours are never dithered
}

TEST(Palette, MedianCutCoversAGradientEvenly) {
    // A grey ramp, every level equally often, cut to 16 colours: about one
    // colour per 16 levels, so no level is more than ~8 from its nearest.
    std::vector<PackedRgb> pixels;
    for (int v = 0; v < 256; ++v) pixels.push_back(static_cast<PackedRgb>(v * 0x010101));
    PaletteBuilder b;
    const auto rgb = rgbOf(pixels);
    b.add(rgb.data(), pixels.size());
    const auto palette = b.build(16);
    ASSERT_EQ(palette.size(), 16u);
    PaletteMapper m(palette);
    int worst = 0;
    for (PackedRgb p : pixels) {
        const PackedRgb q = palette[m.nearest(p)];
        worst = std::max(worst, std::abs(channel(p, 0) - channel(q, 0)));
    }
    EXPECT_LE(worst, 9);
}

TEST(Palette, FrequentColoursWinTheirOwnEntries) {
    // A large flat background and a few anti-aliased edge shades: the
    // background must come out exact, whatever the shades get.
    std::vector<PackedRgb> pixels(10000, 0xF0F0F0);
    for (int v = 0; v < 600; ++v) pixels.push_back(static_cast<PackedRgb>((v % 200) << 16 | (v % 150) << 8 | (v % 97)));
    PaletteBuilder b;
    const auto rgb = rgbOf(pixels);
    b.add(rgb.data(), pixels.size());
    const auto palette = b.build(32);
    EXPECT_NE(std::find(palette.begin(), palette.end(), 0xF0F0F0u), palette.end());
}

TEST(Palette, InBetweenColoursAreDitheredInProportion) {
    // Greys 0, 16, ..., 240: a flat 20 (a quarter of the way from 16 to 32)
    // comes out as a fixed pattern of about a quarter 32s, the rest 16s,
    // the same in every frame.
    std::vector<PackedRgb> greys;
    for (int v = 0; v <= 240; v += 16) greys.push_back(static_cast<PackedRgb>(v * 0x010101));
    PaletteMapper m(greys);
    const int w = 16, h = 16;
    std::vector<std::uint8_t> flat(static_cast<std::size_t>(w) * h * 3, 20);
    std::vector<std::uint8_t> a(static_cast<std::size_t>(w) * h), b(a.size());
    m.map(flat.data(), w, h, a.data(), w);
    m.map(flat.data(), w, h, b.data(), w);
    EXPECT_EQ(a, b);
    EXPECT_EQ(std::count(a.begin(), a.end(), 1) + std::count(a.begin(), a.end(), 2), w * h);
    EXPECT_NEAR(static_cast<double>(std::count(a.begin(), a.end(), 2)) / (w * h), 0.25, 0.02);
}

TEST(Palette, TheMixFollowsTheColourNotJustTheNearestEntry) {
    // Orange between red and yellow is dithered from those two, not with blue
    // or green though they are in the palette too.
    PaletteMapper m({0xFF0000, 0xFFFF00, 0x0000FF, 0x00FF00});
    const PaletteMapper::Plan p = m.plan(0xFF8000);
    EXPECT_EQ(std::set<int>({p.first, p.second}), std::set<int>({0, 1}));
    EXPECT_EQ(p.level, 32);
}

TEST(Palette, TheSameFramesGiveTheSamePalette) {
    std::vector<PackedRgb> pixels;
    for (std::uint32_t i = 0; i < 5000; ++i) pixels.push_back((i * 2654435761u) & 0xFFFFFF);
    const auto rgb = rgbOf(pixels);
    std::vector<PackedRgb> reversed(pixels.rbegin(), pixels.rend());
    const auto rgbReversed = rgbOf(reversed);
    PaletteBuilder a, b;
    a.add(rgb.data(), pixels.size());
    b.add(rgbReversed.data(), reversed.size());  // order of appearance does not matter
    const auto pa = a.build(255);
    EXPECT_EQ(pa.size(), 255u);
    EXPECT_EQ(pa, b.build(255));
    EXPECT_EQ(std::set<PackedRgb>(pa.begin(), pa.end()).size(), pa.size());  // no duplicates
}

TEST(Palette, BadArguments) {
    EXPECT_THROW(PaletteMapper({}), std::invalid_argument);
    EXPECT_THROW(PaletteMapper(std::vector<PackedRgb>(257, 0)), std::invalid_argument);
    PaletteBuilder b;
    EXPECT_THROW(b.build(0), std::invalid_argument);
    EXPECT_TRUE(b.build(4).empty());  // no pixels, no colours
}

}  // namespace
}  // namespace cgem::encode
