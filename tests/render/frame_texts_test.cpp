// A frame's texts laid out once: parsed at the frame's pixel size and halo,
// typeset on first use and kept, and the same boxes whoever reads them.
#include "render/frame_texts.hpp"

#include "core/error.hpp"
#include "render/label_placement.hpp"
#include "render/overlay.hpp"
#include "render/projection.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace cgem;

namespace {

const text::Typesetter& typesetter() {
    static const text::Typesetter t(text::Typesetter::defaultFonts());
    return t;
}

// The camera on +z looking down at the origin; a label, a screen text and a matrix.
DrawList sampleFrame() {
    DrawList f;
    f.camera.eye = {0, 0, 8};
    f.camera.target = {0, 0, 0};
    f.camera.upHint = {0, 1, 0};
    LabelPrim label;
    label.markup = "**v**_⊥";
    label.anchor = {0.5, 0.5, 0};
    label.sizePx = 36;
    f.labels.push_back(label);
    ScreenText text;
    text.markup = "*θ* = 40°";
    text.positionPx = {60, 60};
    text.sizePx = 24;
    f.texts.push_back(text);
    ScreenMatrix m;
    m.entries = {{{"1", "0", "0"}, {"0", "1", "0"}, {"0", "0", "1"}}};
    m.label = "*I* =";
    m.positionPx = {900, 400};
    m.sizePx = 20;
    f.matrices.push_back(m);
    return f;
}

}  // namespace

TEST(FrameTexts, EachTextIsParsedAtTheFramesPixelSizeWithItsHalo) {
    const DrawList f = sampleFrame();
    const render::FrameTexts texts(f, 360);  // half of 720 rows
    EXPECT_EQ(&texts.label(0).markup(), &f.labels[0].markup);
    EXPECT_EQ(texts.label(0).runs(), text::parseMarkup("**v**_⊥"));
    EXPECT_DOUBLE_EQ(texts.label(0).sizePx(), 18);
    EXPECT_EQ(texts.label(0).haloPx(), render::labelHaloPx(360));
    EXPECT_DOUBLE_EQ(texts.text(0).sizePx(), 12);
    EXPECT_EQ(texts.text(0).haloPx(), render::textHaloPx(360));
    // A matrix: its nine entries and its label, as its layout sets them.
    ASSERT_EQ(texts.matrixCount(), 1u);
    const render::MatrixLayout layout = render::layoutMatrix(f.matrices[0]);
    ASSERT_EQ(texts.matrix(0).texts.size(), layout.texts.size());
    for (std::size_t k = 0; k < layout.texts.size(); ++k) {
        EXPECT_EQ(texts.matrixText(0, k).markup(), layout.texts[k].markup);
        EXPECT_DOUBLE_EQ(texts.matrixText(0, k).sizePx(), 10);
    }
}

TEST(FrameTexts, ATextIsTypesetOnceAndAsTheTypesetterSetsIt) {
    const DrawList f = sampleFrame();
    const render::FrameTexts texts(f, 360);
    const text::TextBitmap& first = texts.label(0).bitmap(typesetter());
    EXPECT_EQ(&texts.label(0).bitmap(typesetter()), &first);
    const text::TextBitmap direct = typesetter().layout(text::parseMarkup("**v**_⊥"), 18, render::labelHaloPx(360));
    EXPECT_EQ(first.width, direct.width);
    EXPECT_EQ(first.height, direct.height);
    EXPECT_EQ(first.coverage, direct.coverage);
    EXPECT_EQ(first.halo, direct.halo);
}

TEST(FrameTexts, BadMarkupIsAnInputErrorQuotingIt) {
    DrawList f = sampleFrame();
    f.texts[0].markup = "**unclosed";
    try {
        render::FrameTexts texts(f, 360);
        FAIL() << "bad markup was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("**unclosed"), std::string::npos) << e.what();
    }
}

TEST(FrameTexts, BoxesFromTheFramesTextsAreTheBoxesOfTheFrame) {
    const DrawList f = sampleFrame();
    const render::FrameTexts texts(f, 360);
    const auto fromTexts = render::overlayBoxes(f, texts, 640, 360, typesetter());
    const auto fresh = render::overlayBoxes(f, 640, 360, typesetter());
    ASSERT_EQ(fromTexts.size(), 3u);
    ASSERT_EQ(fresh.size(), fromTexts.size());
    for (std::size_t i = 0; i < fresh.size(); ++i) {
        EXPECT_EQ(fromTexts[i].of, fresh[i].of);
        EXPECT_DOUBLE_EQ(fromTexts[i].x0, fresh[i].x0);
        EXPECT_DOUBLE_EQ(fromTexts[i].y1, fresh[i].y1);
    }
    // The label's box is its bitmap without the halo margin.
    const text::TextBitmap& b = texts.label(0).bitmap(typesetter());
    const int halo = texts.label(0).haloPx();
    EXPECT_DOUBLE_EQ(fromTexts[0].x1 - fromTexts[0].x0, b.width - 2.0 * halo);
    EXPECT_DOUBLE_EQ(fromTexts[0].y1 - fromTexts[0].y0, b.height - 2.0 * halo);
}

TEST(FrameTexts, APlacedLabelClearsTheTextItIsPlacedAgainstByItsInkBox) {
    // A screen text over where the label's usual spot is: placement moves the
    // label, and the box it avoids is the one the overlay draws.
    DrawList f = sampleFrame();
    f.labels[0].autoPlace = true;
    f.matrices.clear();
    const render::FrameTexts before(f, 360);
    const auto usual = render::overlayBoxes(f, before, 640, 360, typesetter());
    ASSERT_EQ(usual[0].of, render::OverlayBox::Of::Label);
    ScreenText cover;
    cover.markup = "MMMMMM";
    cover.sizePx = 48;
    cover.halign = HAlign::Center;
    cover.valign = VAlign::Middle;
    cover.positionPx = {(usual[0].x0 + usual[0].x1) / 2 * 2, (usual[0].y0 + usual[0].y1) / 2 * 2};  // 720-row units
    f.texts = {cover};
    render::LabelPlacer placer(640, 360, typesetter());
    placer.place(f, false);
    ASSERT_TRUE(f.labels[0].placedPx.has_value());
    const auto boxes = render::overlayBoxes(f, 640, 360, typesetter());
    ASSERT_EQ(boxes.size(), 2u);
    const render::OverlayBox &l = boxes[0], &t = boxes[1];
    const bool apart = l.x1 <= t.x0 || t.x1 <= l.x0 || l.y1 <= t.y0 || t.y1 <= l.y0;
    EXPECT_TRUE(apart) << "label " << l.x0 << "," << l.y0 << "-" << l.x1 << "," << l.y1 << " text " << t.x0 << ","
                       << t.y0 << "-" << t.x1 << "," << t.y1;
}

TEST(FrameTexts, AClearLabelIsPlacedWhereTheRulePutsItsInkBox) {
    // An arrow-tip label with nothing near it keeps its usual spot: beyond
    // the tip by the reach of its ink box (the bitmap less its halo margin).
    DrawList f = sampleFrame();
    f.texts.clear();
    f.matrices.clear();
    f.labels[0].autoPlace = true;
    f.labels[0].awayFrom = {0, 0, 0};  // the tip of an arrow from the origin
    render::LabelPlacer placer(640, 360, typesetter());
    placer.place(f, false);
    ASSERT_TRUE(f.labels[0].placedPx.has_value());
    const render::FrameTexts texts(f, 360);
    const text::TextBitmap& b = texts.label(0).bitmap(typesetter());
    const int halo = texts.label(0).haloPx();
    const render::ScreenPoint anchor = render::projectToScreen(f.camera, f.labels[0].anchor, 640, 360);
    const render::ScreenPoint away = render::projectToScreen(f.camera, f.labels[0].awayFrom, 640, 360);
    const glm::dvec2 usual =
        render::labelRuleCenter(f.labels[0], anchor, away, b.width - 2.0 * halo, b.height - 2.0 * halo, 0.5);
    EXPECT_NEAR(f.labels[0].placedPx->x, (usual.x - anchor.px.x) / 0.5, 1e-9);
    EXPECT_NEAR(f.labels[0].placedPx->y, (usual.y - anchor.px.y) / 0.5, 1e-9);
}
