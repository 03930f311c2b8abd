// The 2D overlays: the ScreenMatrix layout, and matrices composited where
// their layout says, in the documented order.
#include "render/overlay.hpp"
#include "core/error.hpp"
#include "gl/renderer.hpp"
#include "imageio/image_files.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace cgem;
using render::MatrixLayout;

namespace {

const Color kRed{0.85f, 0.1f, 0.1f}, kGreen{0.1f, 0.6f, 0.1f}, kBlue{0.1f, 0.2f, 0.9f}, kBlack{0, 0, 0};

gl::GlContext& context() {
    static auto ctx = gl::createOffscreenContext();
    return *ctx;
}

const text::Typesetter& typesetter() {
    static const text::Typesetter t(text::Typesetter::defaultFonts());
    return t;
}

void keepForInspection(const ImageRGBA8& img, const std::string& name) {
    imageio::writeStill(std::string(::testing::TempDir()) + "/" + name + ".png", img);
}

ScreenMatrix sampleMatrix() {
    ScreenMatrix m;
    m.entries = {{{"1.000", "-0.500", "0.250"}, {"0.000", "0.866", "-1.000"}, {"2.000", "0.125", "0.707"}}};
    m.columnColors = {kRed, kGreen, kBlue};
    m.label = "*R* =";
    m.positionPx = {40, 40};
    m.sizePx = 28;
    m.decimals = 3;
    m.material = {kBlack, 1.0};
    return m;
}

void expectRect(const ScreenRect& r, glm::dvec2 topLeft, glm::dvec2 size, const char* what) {
    EXPECT_NEAR(r.topLeftPx.x, topLeft.x, 1e-9) << what;
    EXPECT_NEAR(r.topLeftPx.y, topLeft.y, 1e-9) << what;
    EXPECT_NEAR(r.sizePx.x, size.x, 1e-9) << what;
    EXPECT_NEAR(r.sizePx.y, size.y, 1e-9) << what;
}

bool hasHue(Rgba8 p, Color c) {
    // Saturated pixels of the same dominant channel as c.
    const int v[3] = {p.r, p.g, p.b};
    const float w[3] = {c.r, c.g, c.b};
    const int k = w[0] >= w[1] && w[0] >= w[2] ? 0 : w[1] >= w[2] ? 1 : 2;
    return v[k] > 60 && v[k] > 2 * v[(k + 1) % 3] && v[k] > 2 * v[(k + 2) % 3];
}

}  // namespace

// Size 28, 3 decimals: cells 28 * 0.56 * 6 = 94.08 wide, rows 36.4 high, gaps
// 14; bars 1.96 wide, serifs 8.4, padding 7; so the block is 328.16 x 116.2.
TEST(MatrixLayout, TopLeftBlockMatchesTheHandComputedCells) {
    const MatrixLayout l = render::layoutMatrix(sampleMatrix());
    ASSERT_EQ(l.brackets.size(), 6u);
    expectRect(l.brackets[0], {40, 40}, {1.96, 116.2}, "left bar");
    expectRect(l.brackets[1], {40, 40}, {8.4, 1.96}, "left top serif");
    expectRect(l.brackets[2], {40, 154.24}, {8.4, 1.96}, "left bottom serif");
    expectRect(l.brackets[3], {366.2, 40}, {1.96, 116.2}, "right bar");
    expectRect(l.brackets[4], {359.76, 40}, {8.4, 1.96}, "right top serif");
    expectRect(l.brackets[5], {359.76, 154.24}, {8.4, 1.96}, "right bottom serif");
    for (const ScreenRect& r : l.brackets) EXPECT_EQ(r.material.color, kBlack);

    ASSERT_EQ(l.texts.size(), 10u);  // nine entries, then the label
    const double rights[3] = {143.04, 251.12, 359.2}, middles[3] = {61.7, 98.1, 134.5};
    const Color colors[3] = {kRed, kGreen, kBlue};
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) {
            const ScreenText& t = l.texts[static_cast<size_t>(3 * c + r)];
            EXPECT_EQ(t.markup, sampleMatrix().entries[static_cast<size_t>(r)][static_cast<size_t>(c)]);
            EXPECT_NEAR(t.positionPx.x, rights[c], 1e-9) << "column " << c;
            EXPECT_NEAR(t.positionPx.y, middles[r], 1e-9) << "row " << r;
            EXPECT_EQ(t.halign, HAlign::Right);
            EXPECT_EQ(t.valign, VAlign::Middle);
            EXPECT_EQ(t.sizePx, 28);
            EXPECT_EQ(t.material.color, colors[c]);
        }
    const ScreenText& label = l.texts.back();
    EXPECT_EQ(label.markup, "*R* =");
    EXPECT_NEAR(label.positionPx.x, 28.8, 1e-9);
    EXPECT_NEAR(label.positionPx.y, 98.1, 1e-9);
    EXPECT_EQ(label.halign, HAlign::Right);
    EXPECT_EQ(label.valign, VAlign::Middle);
    EXPECT_EQ(label.material.color, kBlack);
}

TEST(MatrixLayout, AnchorPlacesTheBracketedBlock) {
    ScreenMatrix m = sampleMatrix();
    m.label.clear();
    m.positionPx = {600, 500};
    m.halign = HAlign::Right;
    m.valign = VAlign::Bottom;
    const MatrixLayout right = render::layoutMatrix(m);
    EXPECT_EQ(right.texts.size(), 9u);  // no label
    // The right bar ends at the anchor; the bottom serif too.
    EXPECT_NEAR(right.brackets[3].topLeftPx.x + right.brackets[3].sizePx.x, 600, 1e-9);
    EXPECT_NEAR(right.brackets[5].topLeftPx.y + right.brackets[5].sizePx.y, 500, 1e-9);
    m.halign = HAlign::Center;
    m.valign = VAlign::Middle;
    const MatrixLayout centre = render::layoutMatrix(m);
    EXPECT_NEAR(centre.brackets[0].topLeftPx.x, 600 - 328.16 / 2, 1e-9);
    EXPECT_NEAR(centre.brackets[0].topLeftPx.y, 500 - 116.2 / 2, 1e-9);
}

TEST(MatrixLayout, MoreDecimalsWidenTheCells) {
    ScreenMatrix m = sampleMatrix();
    m.decimals = 5;
    const MatrixLayout l = render::layoutMatrix(m);
    EXPECT_NEAR(l.texts[0].positionPx.x, 40 + 1.96 + 7 + 28 * 0.56 * 8, 1e-9);
}

TEST(Overlay, MatrixInkLandsInItsLayoutCells) {
    const int w = 640, h = 360;  // overlay units scale by 1/2
    gl::Renderer r(context(), {w, h, 4}, &typesetter());
    DrawList frame;
    ScreenMatrix m = sampleMatrix();
    m.label.clear();
    m.sizePx = 56;
    m.material.color = kBlue;
    frame.matrices.push_back(m);
    const ImageRGBA8 img = r.render(frame);
    const MatrixLayout l = render::layoutMatrix(m);
    const double s = h / 720.0;
    // Every bracket part is filled with the matrix colour at its centre.
    for (const ScreenRect& b : l.brackets) {
        const glm::dvec2 mid = (b.topLeftPx + 0.5 * b.sizePx) * s;
        EXPECT_TRUE(hasHue(img.at(int(mid.x), int(mid.y)), kBlue)) << mid.x << "," << mid.y;
    }
    // Each entry's ink lies in its cell, left of its right edge, in its column's colour.
    const double cellW = 56 * 0.56 * 6, rowH = 56 * 1.3;
    for (size_t i = 0; i < 9; ++i) {
        const ScreenText& t = l.texts[i];
        const int c = static_cast<int>(i / 3);
        int inCell = 0;
        for (int y = int((t.positionPx.y - rowH / 2) * s); y < int((t.positionPx.y + rowH / 2) * s); ++y)
            for (int x = int((t.positionPx.x - cellW) * s); x < int((t.positionPx.x + 2) * s); ++x)
                if (hasHue(img.at(x, y), m.columnColors[static_cast<size_t>(c)])) ++inCell;
        EXPECT_GT(inCell, 30) << "entry " << i << " '" << t.markup << "'";
    }
    if (HasFailure()) keepForInspection(img, "matrix_layout");
}

TEST(Overlay, MatrixDrawsLikeItsRectsAndTextsInOrder) {
    const int w = 320, h = 180;
    gl::Renderer r(context(), {w, h, 4}, &typesetter());
    const ScreenMatrix m = sampleMatrix();
    const MatrixLayout l = render::layoutMatrix(m);
    // A green bar under the left bracket and a black number over the first entry:
    // the brackets go over rects, the entries over texts.
    const ScreenRect under{{36, 30}, {12, 140}, {kGreen, 1.0}};
    const ScreenText over{"8888", l.texts[0].positionPx, HAlign::Right, VAlign::Middle, 28, {kBlack, 1.0}};
    auto frameWith = [&](std::vector<ScreenRect> rects, std::vector<ScreenText> texts, bool matrix) {
        DrawList f;
        f.rects = std::move(rects);
        f.texts = std::move(texts);
        if (matrix) f.matrices.push_back(m);
        return f;
    };
    auto cat = [](auto a, const auto& b) {
        a.insert(a.end(), b.begin(), b.end());
        return a;
    };
    const ImageRGBA8 viaMatrix = r.render(frameWith({under}, {over}, true));
    const ImageRGBA8 direct =
        r.render(frameWith(cat(std::vector{under}, l.brackets), cat(std::vector{over}, l.texts), false));
    EXPECT_TRUE(viaMatrix == direct) << "a matrix must draw exactly as its layout's rects and texts";
    // The order matters here, so the comparison above can tell.
    const ImageRGBA8 rectsAfter =
        r.render(frameWith(cat(l.brackets, std::vector{under}), cat(std::vector{over}, l.texts), false));
    const ImageRGBA8 textsAfter =
        r.render(frameWith(cat(std::vector{under}, l.brackets), cat(l.texts, std::vector{over}), false));
    EXPECT_FALSE(viaMatrix == rectsAfter);
    EXPECT_FALSE(viaMatrix == textsAfter);
    if (HasFailure()) {
        keepForInspection(viaMatrix, "matrix_via_matrix");
        keepForInspection(direct, "matrix_direct");
    }
}

TEST(Overlay, MatrixWithoutTypesetterIsAnError) {
    gl::Renderer r(context(), {64, 36, 1});
    DrawList frame;
    frame.matrices.push_back(sampleMatrix());
    EXPECT_THROW(r.render(frame), RuntimeError);
}
