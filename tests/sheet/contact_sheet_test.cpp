// The contact sheet's grid: where each picture lands, at what size, with its
// caption under it; and the filtered resize it uses.
#include "sheet/contact_sheet.hpp"
#include "core/error.hpp"
#include "sheet/resample.hpp"

#include <gtest/gtest.h>

using namespace cgem;

namespace {

const text::Typesetter& typesetter() {
    static const text::Typesetter t(text::Typesetter::defaultFonts());
    return t;
}

ImageRGBA8 solid(int w, int h, Rgba8 c) {
    ImageRGBA8 im(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) im.set(x, y, c);
    return im;
}

bool same(Rgba8 a, Rgba8 b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

}  // namespace

TEST(ContactSheet, PicturesLandInTheirCellsScaledToTheCellWidth) {
    const Rgba8 red{220, 30, 30, 255}, green{30, 160, 60, 255}, blue{30, 60, 200, 255};
    sheet::SheetLayout k;
    k.columns = 2;
    k.cellWidth = 100;
    k.gap = 10;
    k.captionPx = 12;
    // 200x100 and 400x400 pictures: scaled to 100x50 and 100x100; the third starts row two.
    const std::vector<sheet::SheetItem> items = {
        {solid(200, 100, red), "one"}, {solid(400, 400, green), "two"}, {solid(100, 100, blue), "three"}};
    const ImageRGBA8 s = sheet::composeSheet(items, k, typesetter());
    const int captionH = 19;  // 1.6 em
    EXPECT_EQ(s.width(), 10 + 2 * (100 + 10));
    EXPECT_EQ(s.height(), 10 + (100 + captionH) + 10 + (100 + captionH) + 10);
    EXPECT_TRUE(same(s.at(10 + 50, 10 + 25), red));  // first cell, inside the 100x50 picture
    EXPECT_TRUE(same(s.at(10 + 50, 10 + 55), {255, 255, 255, 255}));  // below it, before the caption
    EXPECT_TRUE(same(s.at(120 + 50, 10 + 50), green));  // second cell
    const int row2 = 10 + 100 + captionH + 10;
    EXPECT_TRUE(same(s.at(10 + 50, row2 + 50), blue));  // row two, first cell
    EXPECT_TRUE(same(s.at(120 + 50, row2 + 50), {255, 255, 255, 255}));  // no fourth picture
    // Each caption leaves ink in the band under its picture.
    auto inked = [&](int x0, int y0) {
        int n = 0;
        for (int y = y0; y < y0 + captionH; ++y)
            for (int x = x0; x < x0 + 100; ++x) n += s.at(x, y).r < 128;
        return n;
    };
    EXPECT_GT(inked(10, 10 + 100), 10);
    EXPECT_GT(inked(120, 10 + 100), 10);
    EXPECT_GT(inked(10, row2 + 100), 10);
}

// cgem sheet scales each picture to its cell as it reads it (fitToCell), so
// it holds cells, not full-size pictures: the sheet must be the same as
// from the pictures at full size.
TEST(ContactSheet, PicturesScaledAsTheyAreReadGiveTheSameSheet) {
    ImageRGBA8 gradient(640, 360);
    for (int y = 0; y < 360; ++y)
        for (int x = 0; x < 640; ++x)
            gradient.set(x, y,
                         {static_cast<std::uint8_t>(x * 255 / 639), static_cast<std::uint8_t>(y * 255 / 359),
                          static_cast<std::uint8_t>((x ^ y) & 255), 255});
    sheet::SheetLayout layout;
    layout.columns = 2;
    layout.cellWidth = 150;
    const std::vector<sheet::SheetItem> full = {{gradient, "a"}, {solid(90, 300, {10, 200, 30, 255}), "b"}};
    std::vector<sheet::SheetItem> fitted;
    for (const auto& item : full) fitted.push_back({sheet::fitToCell(item.image, layout.cellWidth), item.caption});
    EXPECT_EQ(fitted[0].image.width(), 150);
    EXPECT_EQ(fitted[0].image.height(), 84);  // 360 * 150 / 640 = 84.4
    EXPECT_TRUE(sheet::composeSheet(fitted, layout, typesetter()) == sheet::composeSheet(full, layout, typesetter()));
}

TEST(ContactSheet, BadLayoutsAreInputErrors) {
    const std::vector<sheet::SheetItem> one = {{solid(10, 10, {0, 0, 0, 255}), "x"}};
    sheet::SheetLayout k;
    EXPECT_THROW(sheet::composeSheet({}, k, typesetter()), InputError);
    k.columns = 0;
    EXPECT_THROW(sheet::composeSheet(one, k, typesetter()), InputError);
    k.columns = 4;
    k.cellWidth = 8;
    EXPECT_THROW(sheet::composeSheet(one, k, typesetter()), InputError);
    k.cellWidth = 4096;
    const std::vector<sheet::SheetItem> tall = {{solid(10, 100, {0, 0, 0, 255}), "x"}};  // 4096 x 40960
    EXPECT_THROW(sheet::composeSheet(tall, k, typesetter()), InputError);
}

TEST(Resample, KeepsSolidColoursAndAveragesFineDetail) {
    const ImageRGBA8 r = sheet::resample(solid(64, 32, {10, 200, 90, 255}), 16, 8);
    ASSERT_EQ(r.width(), 16);
    ASSERT_EQ(r.height(), 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 16; ++x) ASSERT_TRUE(same(r.at(x, y), {10, 200, 90, 255})) << x << "," << y;
    // A one-pixel checkerboard shrunk 4x is an even grey, not aliased stripes.
    ImageRGBA8 checker(64, 64);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const std::uint8_t v = (x + y) % 2 ? 255 : 0;
            checker.set(x, y, {v, v, v, 255});
        }
    const ImageRGBA8 g = sheet::resample(checker, 16, 16);
    for (int y = 2; y < 14; ++y)
        for (int x = 2; x < 14; ++x) EXPECT_NEAR(g.at(x, y).r, 128, 8) << x << "," << y;
}
