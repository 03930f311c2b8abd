#include "core/error.hpp"
#include "text/markup.hpp"
#include "text/typesetter.hpp"

#include <gtest/gtest.h>

using namespace cgem;
using TextRun = text::Run;
using text::Shift;
using text::Style;

TEST(Markup, BoldVectorWithSubscript) {
    const auto runs = text::parseMarkup("**v**_⊥");
    ASSERT_EQ(runs.size(), 2u);
    EXPECT_EQ(runs[0], (TextRun{U"v", Style::Bold, Shift::Baseline}));
    EXPECT_EQ(runs[1], (TextRun{U"⊥", Style::Regular, Shift::Subscript}));
}

TEST(Markup, GreekIsItalicUnlessBold) {
    const auto runs = text::parseMarkup("cos θ **θ**");
    ASSERT_EQ(runs.size(), 4u);
    EXPECT_EQ(runs[0], (TextRun{U"cos ", Style::Regular, Shift::Baseline}));
    EXPECT_EQ(runs[1], (TextRun{U"θ", Style::Italic, Shift::Baseline}));
    EXPECT_EQ(runs[2], (TextRun{U" ", Style::Regular, Shift::Baseline}));
    EXPECT_EQ(runs[3], (TextRun{U"θ", Style::Bold, Shift::Baseline}));
}

TEST(Markup, GroupsEscapesAndItalic) {
    const auto runs = text::parseMarkup("*x*^{n+1} a\\*b");
    ASSERT_EQ(runs.size(), 3u);
    EXPECT_EQ(runs[0], (TextRun{U"x", Style::Italic, Shift::Baseline}));
    EXPECT_EQ(runs[1], (TextRun{U"n+1", Style::Regular, Shift::Superscript}));
    EXPECT_EQ(runs[2], (TextRun{U" a*b", Style::Regular, Shift::Baseline}));
}

TEST(Markup, StyledRunAsSubscript) {
    const auto runs = text::parseMarkup("**e**_*i* x_**v**");
    ASSERT_EQ(runs.size(), 4u);
    EXPECT_EQ(runs[0], (TextRun{U"e", Style::Bold, Shift::Baseline}));
    EXPECT_EQ(runs[1], (TextRun{U"i", Style::Italic, Shift::Subscript}));
    EXPECT_EQ(runs[2], (TextRun{U" x", Style::Regular, Shift::Baseline}));
    EXPECT_EQ(runs[3], (TextRun{U"v", Style::Bold, Shift::Subscript}));
    EXPECT_THROW(text::parseMarkup("x_*i"), InputError);
}

TEST(Markup, MalformedIsInputErrorQuotingTheText) {
    for (const char* bad : {"**v", "*x", "v_{par", "v_", "a\\"}) {
        try {
            text::parseMarkup(bad);
            ADD_FAILURE() << "accepted " << bad;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
        }
    }
    EXPECT_THROW(text::decodeUtf8("\xff"), InputError);
    EXPECT_THROW(text::decodeUtf8("\xe2\x8a"), InputError);  // truncated
}

TEST(Markup, DecodesUtf8) { EXPECT_EQ(text::decodeUtf8("a×θ∥"), U"a×θ∥"); }

class TypesetterTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { ts_ = new text::Typesetter(text::Typesetter::defaultFonts()); }
    static void TearDownTestSuite() { delete ts_; }
    static text::Typesetter* ts_;

    static int inkRows(const text::TextBitmap& b, bool below) {
        int rows = 0;
        for (int y = 0; y < b.height; ++y) {
            bool any = false;
            for (int x = 0; x < b.width; ++x) any = any || b.at(x, y) > 128;
            if (any && (below ? y > b.baselineY : y <= b.baselineY)) ++rows;
        }
        return rows;
    }
    static long ink(const text::TextBitmap& b) {
        long s = 0;
        for (auto c : b.coverage) s += c;
        return s;
    }
};
text::Typesetter* TypesetterTest::ts_ = nullptr;

TEST_F(TypesetterTest, TextHasInkAndGrowsWithSize) {
    const auto small = ts_->layout(text::parseMarkup("R(**v**)"), 20);
    const auto big = ts_->layout(text::parseMarkup("R(**v**)"), 40);
    EXPECT_GT(ink(small), 0);
    EXPECT_NEAR(static_cast<double>(big.width) / small.width, 2.0, 0.3);
    EXPECT_GT(ink(big), 3 * ink(small));
}

TEST_F(TypesetterTest, BoldHasMoreInkThanRegular) {
    EXPECT_GT(ink(ts_->layout(text::parseMarkup("**v**"), 40)), ink(ts_->layout(text::parseMarkup("v"), 40)));
}

TEST_F(TypesetterTest, SubscriptSitsBelowTheBaseline) {
    // "x" has no descender; its subscript x must put ink below the baseline.
    EXPECT_EQ(inkRows(ts_->layout(text::parseMarkup("x"), 40), true), 0);
    EXPECT_GT(inkRows(ts_->layout(text::parseMarkup("x_x"), 40), true), 3);
}

TEST_F(TypesetterTest, SymbolsOfTheHandoutAreCovered) {
    // Each must render with ink (a missing glyph would draw an empty box or nothing).
    for (const char* s : {"∥", "⊥", "×", "θ", "φ"}) EXPECT_GT(ink(ts_->layout(text::parseMarkup(s), 30)), 1000) << s;
}

TEST_F(TypesetterTest, HaloWidensAndBlendStaysInsideImage) {
    const auto b = ts_->layout(text::parseMarkup("**a**"), 30, 3);
    ImageRGBA8 img(40, 40);
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x) img.set(x, y, {0, 0, 0, 255});
    // Partly off the image: must clip, not crash.
    text::blendText(img, b, 30, -5, {1, 0, 0}, {1, 1, 1}, 3, 1.0);
    bool red = false, white = false;
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x) {
            auto c = img.at(x, y);
            red = red || (c.r > 200 && c.g < 60);
            white = white || (c.r > 200 && c.g > 200);
            EXPECT_EQ(c.a, 255);
        }
    EXPECT_TRUE(red);
    EXPECT_TRUE(white);
}

TEST(Typesetter, MissingFontIsRuntimeErrorNamingIt) {
    text::FontPaths p{{"/nonexistent/a.otf", "/nonexistent/a.otf", "/nonexistent/a.otf", "/nonexistent/a.otf"}};
    try {
        text::Typesetter t(p);
        ADD_FAILURE();
    } catch (const RuntimeError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/a.otf"), std::string::npos);
    }
}

// ---- halo dilation and the size bound the work budget uses ------------------

namespace {

// The disc dilation written the obvious way: every pixel, every offset.
std::uint8_t bruteDilated(const text::TextBitmap& t, int r, int x, int y) {
    std::uint8_t m = 0;
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
            const int sx = x + dx, sy = y + dy;
            if (dx * dx + dy * dy <= r * r && sx >= 0 && sy >= 0 && sx < t.width && sy < t.height)
                m = std::max(m, t.at(sx, sy));
        }
    return m;
}

text::TextBitmap randomBitmap(unsigned seed, int w, int h) {
    text::TextBitmap t;
    t.width = w, t.height = h;
    t.coverage.resize(static_cast<size_t>(w) * static_cast<size_t>(h));
    for (auto& c : t.coverage) {
        seed = seed * 1103515245u + 12345u;
        // Mostly empty, like text: sparse ink of every level.
        c = (seed >> 16) % 7 == 0 ? static_cast<std::uint8_t>(seed >> 8) : 0;
    }
    return t;
}

}  // namespace

TEST(Halo, DilationEqualsTheDiscMaximumEverywhere) {
    for (int r : {1, 2, 3, 5, 9}) {
        const text::TextBitmap t = randomBitmap(static_cast<unsigned>(r), 23, 17);
        // A window inside the bitmap, and the whole of it.
        for (auto [x0, y0, x1, y1] : {std::array<int, 4>{0, 0, 23, 17}, std::array<int, 4>{4, 3, 19, 11}}) {
            const std::vector<std::uint8_t> d = text::dilateByDisc(t, r, x0, y0, x1, y1);
            ASSERT_EQ(d.size(), static_cast<size_t>((x1 - x0) * (y1 - y0)));
            for (int y = y0; y < y1; ++y)
                for (int x = x0; x < x1; ++x)
                    ASSERT_EQ(d[text::byteIndex(x - x0, y - y0, x1 - x0)], bruteDilated(t, r, x, y))
                        << "r " << r << " at " << x << "," << y;
        }
    }
}

TEST(Halo, TextHalfOutsideTheImageBlendsAsTheVisiblePartOfAWholeOne) {
    const text::TextBitmap t = randomBitmap(7u, 40, 30);
    // Drawn whole into a big image, and drawn hanging off a small one's corner:
    // the overlapping pixels must agree.
    ImageRGBA8 big(80, 60), small(20, 15);
    for (ImageRGBA8* im : {&big, &small})
        for (int y = 0; y < im->height(); ++y)
            for (int x = 0; x < im->width(); ++x) im->set(x, y, {200, 180, 160, 255});
    text::blendText(big, t, 20, 20, {0, 0, 1}, {1, 1, 1}, 3, 1.0);
    text::blendText(small, t, -10, -12, {0, 0, 1}, {1, 1, 1}, 3, 1.0);
    for (int y = 0; y < small.height(); ++y)
        for (int x = 0; x < small.width(); ++x) {
            const Rgba8 a = small.at(x, y), b = big.at(x + 30, y + 32);
            ASSERT_EQ(std::tie(a.r, a.g, a.b), std::tie(b.r, b.g, b.b)) << x << "," << y;
        }
}

TEST(Halo, ALabelsOwnHaloBlendsAsOneDilatedWhenDrawn) {
    const text::Typesetter typesetter(text::Typesetter::defaultFonts());
    const text::TextBitmap set = typesetter.layout(text::parseMarkup("**v**_⊥ = *θ*"), 22.0, 3);
    ASSERT_EQ(set.haloRadius, 3);
    text::TextBitmap bare = set;  // the same text with no halo of its own
    bare.halo.clear();
    bare.haloRadius = 0;
    // Whole, hanging off the image's corner, and with another halo width.
    for (auto [x, y, haloPx] :
         {std::array<int, 3>{6, 5, 3}, std::array<int, 3>{-9, -4, 3}, std::array<int, 3>{6, 5, 2}}) {
        ImageRGBA8 a(90, 50), b(90, 50);
        for (ImageRGBA8* im : {&a, &b})
            for (int yy = 0; yy < 50; ++yy)
                for (int xx = 0; xx < 90; ++xx) im->set(xx, yy, {40, 60, 80, 255});
        text::blendText(a, set, x, y, {1, 0.2f, 0.1f}, {1, 1, 1}, haloPx, 0.9);
        text::blendText(b, bare, x, y, {1, 0.2f, 0.1f}, {1, 1, 1}, haloPx, 0.9);
        EXPECT_TRUE(a == b) << x << "," << y << " halo " << haloPx;
    }
}

TEST(TextBound, IsNeverSmallerThanTheBitmapLayoutSets) {
    const text::Typesetter typesetter(text::Typesetter::defaultFonts());
    for (const char* markup : {"v", "**v**_⊥", "R(**v**) = **v**_∥ + cos *θ* **v**_⊥", "*x*^{n+1} a\\*b", "WWWWWW", "",
                               "θ = 120.000°", "((((", "ggjjyy"})
        for (double size : {8.0, 30.0, 97.5}) {
            const auto runs = text::parseMarkup(markup);
            const text::TextBitmap b = typesetter.layout(runs, size, 3);
            const text::Typesetter::Extent e = typesetter.bound(runs, size, 3);
            EXPECT_GE(e.width, b.width) << markup << " at " << size;
            EXPECT_GE(e.height, b.height) << markup << " at " << size;
            // A bound, not a guess: within a few em of the real thing.
            EXPECT_LE(e.width, b.width + 8 * size + 40) << markup << " at " << size;
        }
}

// The typesetter remembers what it set: asking again gives the same bitmap,
// and anything that changes the result (style, shift, size, margin, text)
// is part of what it remembers by.
TEST_F(TypesetterTest, RememberedTextsAreTheSameAndEveryInputCounts) {
    auto same = [](const text::TextBitmap& a, const text::TextBitmap& b) {
        return a.width == b.width && a.height == b.height && a.originX == b.originX && a.baselineY == b.baselineY &&
               a.coverage == b.coverage;
    };
    const auto first = ts_->layout(text::parseMarkup("R(**v**)"), 31, 2);
    EXPECT_TRUE(same(first, ts_->layout(text::parseMarkup("R(**v**)"), 31, 2)));
    // Set by a fresh typesetter (nothing remembered), it is the same too.
    const text::Typesetter fresh(text::Typesetter::defaultFonts());
    EXPECT_TRUE(same(first, fresh.layout(text::parseMarkup("R(**v**)"), 31, 2)));
    const std::pair<const char*, double> others[] = {
        {"R(v)", 31}, {"R(**v**)", 31.5}, {"R_(**v**)", 31}, {"R(**w**)", 31}};
    for (const auto& [markup, size] : others)
        EXPECT_FALSE(same(first, ts_->layout(text::parseMarkup(markup), size, 2))) << markup << " at " << size;
    EXPECT_FALSE(same(first, ts_->layout(text::parseMarkup("R(**v**)"), 31, 3))) << "margin";
    // Many distinct texts (live numbers) are fine: the memory is bounded.
    for (int i = 0; i < 3000; ++i) ts_->layout(text::parseMarkup("θ = " + std::to_string(i) + "°"), 120, 4);
    EXPECT_TRUE(same(first, ts_->layout(text::parseMarkup("R(**v**)"), 31, 2)));
}
