#include "render/overlay.hpp"

#include "core/error.hpp"
#include "render/end_on_marks.hpp"
#include "render/frame_texts.hpp"
#include "render/projection.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace cgem::render {

namespace {

// Overlay units are pixels at 720 rows, so every resolution looks alike.
double scaleOf(const ImageRGBA8& image) { return image.height() / 720.0; }

// One screen coordinate in this image's pixels; negative counts from the far edge.
double placeOnAxis(double v, int extent, double scale) { return v < 0 ? extent + v * scale : v * scale; }

}  // namespace

double boxReach(glm::dvec2 u, double w, double h) {
    return std::min(std::abs(u.x) > 1e-9 ? w / 2 / std::abs(u.x) : 1e9,
                    std::abs(u.y) > 1e-9 ? h / 2 / std::abs(u.y) : 1e9);
}

glm::dvec2 labelRuleCenter(const LabelPrim& label, const ScreenPoint& anchor, const ScreenPoint& away, double boxW,
                           double boxH, double scale) {
    glm::dvec2 center = anchor.px + label.offsetPx * scale;
    if (!away.visible || glm::length(label.anchor - label.awayFrom) <= 1e-12) return center;
    // An arrow seen nearly end-on gives no direction worth following:
    // the label goes up and to the right of its tip instead.
    const bool endOn = glm::length(anchor.px - away.px) < 1.2 * label.sizePx * scale;
    // Continue the on-screen direction of the arrow past its tip, far
    // enough that the label's box clears the tip.
    const glm::dvec2 dir = endOn ? glm::normalize(glm::dvec2(1, -1)) : glm::normalize(anchor.px - away.px);
    // End-on, the arrow's head is a disc around the tip: clear it too.
    return center + dir * (boxReach(dir, boxW, boxH) + (endOn ? 0.5 * label.sizePx : 6.0) * scale);
}

namespace {

// A text's bitmap (the frame's texts') and where its top-left corner goes;
// nothing when it is not drawn.
struct PlacedText {
    const text::TextBitmap* bitmap = nullptr;
    int x = 0, y = 0, halo = 0;
};

std::optional<PlacedText> placeLabel(const LabelPrim& label, const FrameText& set, const DrawList& frame, int width,
                                     int height, const text::Typesetter& typesetter) {
    if (label.material.opacity <= 0 || label.markup.empty()) return std::nullopt;
    const ScreenPoint anchor = projectToScreen(frame.camera, label.anchor, width, height);
    if (!anchor.visible) return std::nullopt;
    const double scale = height / 720.0;
    PlacedText out;
    out.halo = set.haloPx();
    out.bitmap = &set.bitmap(typesetter);
    const text::TextBitmap& b = *out.bitmap;
    glm::dvec2 center;
    if (label.placedPx) {
        center = anchor.px + *label.placedPx * scale;
    } else {
        const ScreenPoint away = projectToScreen(frame.camera, label.awayFrom, width, height);
        center = labelRuleCenter(label, anchor, away, b.width, b.height, scale);
    }
    out.x = static_cast<int>(std::lround(center.x - b.width / 2.0));
    out.y = static_cast<int>(std::lround(center.y - b.height / 2.0));
    return out;
}

void drawRect(ImageRGBA8& image, const ScreenRect& r) {
    if (r.material.opacity <= 0) return;
    const double scale = scaleOf(image);
    const int x0 = static_cast<int>(std::lround(placeOnAxis(r.topLeftPx.x, image.width(), scale)));
    const int y0 = static_cast<int>(std::lround(placeOnAxis(r.topLeftPx.y, image.height(), scale)));
    // At least one pixel, so thin rules never vanish at small sizes.
    const int x1 = x0 + std::max(1, static_cast<int>(std::lround(r.sizePx.x * scale)));
    const int y1 = y0 + std::max(1, static_cast<int>(std::lround(r.sizePx.y * scale)));
    const double a = std::min(1.0, r.material.opacity);
    for (int y = std::max(0, y0); y < std::min(image.height(), y1); ++y)
        for (int x = std::max(0, x0); x < std::min(image.width(), x1); ++x)
            image.set(x, y, blendOver(image.at(x, y), r.material.color, a));
}

std::optional<PlacedText> placeText(const ScreenText& t, const FrameText& set, int width, int height,
                                    const text::Typesetter& typesetter) {
    if (t.material.opacity <= 0 || t.markup.empty()) return std::nullopt;
    const double scale = height / 720.0;
    PlacedText out;
    out.halo = set.haloPx();
    out.bitmap = &set.bitmap(typesetter);
    const text::TextBitmap& b = *out.bitmap;
    double x = placeOnAxis(t.positionPx.x, width, scale);
    double y = placeOnAxis(t.positionPx.y, height, scale);
    // Align by the ink box without the halo margin; vertical middle is the x-height's middle.
    const double inkW = b.width - 2.0 * out.halo;
    x -= out.halo + (t.halign == HAlign::Center ? inkW / 2 : t.halign == HAlign::Right ? inkW : 0.0);
    const double topToBaseline = t.valign == VAlign::Top      ? 0.8 * t.sizePx * scale
                                 : t.valign == VAlign::Middle ? 0.3 * t.sizePx * scale
                                                              : -0.2 * t.sizePx * scale;
    y += topToBaseline - b.baselineY;
    out.x = static_cast<int>(std::lround(x));
    out.y = static_cast<int>(std::lround(y));
    return out;
}

void blendPlaced(ImageRGBA8& image, const std::optional<PlacedText>& placed, const Material& m, Color background) {
    if (placed)
        text::blendText(image, *placed->bitmap, placed->x, placed->y, m.color, background, placed->halo, m.opacity);
}

bool hasText(const DrawList& frame) { return !frame.labels.empty() || !frame.texts.empty() || !frame.matrices.empty(); }

// A matrix block's measures, in overlay units, all from its text size.
struct MatrixMetrics {
    double cellW, rowH, gap, bracketW, serif, pad, width, height;
};

MatrixMetrics metricsOf(const ScreenMatrix& matrix) {
    const double size = matrix.sizePx;
    MatrixMetrics k{};
    // Cells are wide enough for a sign, a digit, the point and `decimals` digits.
    k.cellW = size * 0.56 * (matrix.decimals + 3);
    k.rowH = size * 1.3;
    k.gap = size * 0.5;
    k.bracketW = std::max(1.5, size * 0.07);
    k.serif = size * 0.3;
    k.pad = size * 0.25;
    k.width = 2 * (k.bracketW + k.pad) + 3 * k.cellW + 2 * k.gap;
    k.height = 3 * k.rowH + k.pad;
    return k;
}

// The anchor applies to the bracketed block (not to the label).
glm::dvec2 topLeftOf(const ScreenMatrix& matrix, const MatrixMetrics& k) {
    glm::dvec2 topLeft = matrix.positionPx;
    if (matrix.halign == HAlign::Center) topLeft.x -= k.width / 2;
    if (matrix.halign == HAlign::Right) topLeft.x -= k.width;
    if (matrix.valign == VAlign::Middle) topLeft.y -= k.height / 2;
    if (matrix.valign == VAlign::Bottom) topLeft.y -= k.height;
    return topLeft;
}

// Brackets: a bar with two serifs on each side.
void addBrackets(MatrixLayout& out, glm::dvec2 topLeft, const MatrixMetrics& k, const Material& m) {
    const double x0 = topLeft.x, y0 = topLeft.y;
    for (double side : {0.0, 1.0}) {
        const double bx = side == 0 ? x0 : x0 + k.width - k.bracketW;
        const double sx = side == 0 ? x0 : x0 + k.width - k.serif;
        out.brackets.push_back(ScreenRect{{bx, y0}, {k.bracketW, k.height}, m});
        out.brackets.push_back(ScreenRect{{sx, y0}, {k.serif, k.bracketW}, m});
        out.brackets.push_back(ScreenRect{{sx, y0 + k.height - k.bracketW}, {k.serif, k.bracketW}, m});
    }
}

// Entries right-aligned in their cells, so decimal points line up.
void addEntries(MatrixLayout& out, const ScreenMatrix& matrix, glm::dvec2 topLeft, const MatrixMetrics& k) {
    for (size_t c = 0; c < 3; ++c) {
        const Material cm{matrix.columnColors[c], matrix.material.opacity};
        const double right =
            topLeft.x + k.bracketW + k.pad + static_cast<double>(c + 1) * k.cellW + static_cast<double>(c) * k.gap;
        for (size_t r = 0; r < 3; ++r)
            out.texts.push_back(ScreenText{matrix.entries[r][c],
                                           {right, topLeft.y + k.pad / 2 + (static_cast<double>(r) + 0.5) * k.rowH},
                                           HAlign::Right,
                                           VAlign::Middle,
                                           matrix.sizePx,
                                           cm});
    }
}

}  // namespace

int labelHaloPx(int height) { return std::max(1, static_cast<int>(std::lround(3 * height / 720.0))); }
int textHaloPx(int height) { return std::max(1, static_cast<int>(std::lround(2 * height / 720.0))); }

MatrixLayout layoutMatrix(const ScreenMatrix& matrix) {
    const MatrixMetrics k = metricsOf(matrix);
    const glm::dvec2 topLeft = topLeftOf(matrix, k);
    MatrixLayout out;
    addBrackets(out, topLeft, k, matrix.material);
    addEntries(out, matrix, topLeft, k);
    if (!matrix.label.empty())
        out.texts.push_back(ScreenText{matrix.label,
                                       {topLeft.x - matrix.sizePx * 0.4, topLeft.y + k.height / 2},
                                       HAlign::Right,
                                       VAlign::Middle,
                                       matrix.sizePx,
                                       matrix.material});
    return out;
}

void drawOverlays(ImageRGBA8& image, const DrawList& frame, const text::Typesetter* typesetter, const StopToken& stop) {
    if (hasText(frame) && !typesetter)
        throw RuntimeError(
            "the frame has text (labels, screen text or matrices) but the renderer was given no "
            "typesetter");
    for (const EndOnMark& mark : endOnMarks(frame, image.width(), image.height()))
        drawEndOnMark(image, mark, frame.background);
    const FrameTexts texts(frame, image.height());
    const int w = image.width(), h = image.height();
    for (std::size_t i = 0; i < frame.labels.size(); ++i) {
        stop.throwIfAsked();
        const LabelPrim& label = frame.labels[i];
        blendPlaced(image, placeLabel(label, texts.label(i), frame, w, h, *typesetter), label.material,
                    frame.background);
    }
    for (const ScreenRect& r : frame.rects) drawRect(image, r);
    for (std::size_t m = 0; m < texts.matrixCount(); ++m)
        for (const ScreenRect& r : texts.matrix(m).brackets) drawRect(image, r);
    for (std::size_t i = 0; i < frame.texts.size(); ++i) {
        stop.throwIfAsked();
        const ScreenText& t = frame.texts[i];
        blendPlaced(image, placeText(t, texts.text(i), w, h, *typesetter), t.material, frame.background);
    }
    for (std::size_t m = 0; m < texts.matrixCount(); ++m) {
        stop.throwIfAsked();
        const std::vector<ScreenText>& entries = texts.matrix(m).texts;
        for (std::size_t k = 0; k < entries.size(); ++k)
            blendPlaced(image, placeText(entries[k], texts.matrixText(m, k), w, h, *typesetter), entries[k].material,
                        frame.background);
    }
}

namespace {
// The ink box of a placed text: the bitmap without its halo margin.
OverlayBox inkBox(OverlayBox::Of of, std::size_t index, const PlacedText& p) {
    return {of,
            index,
            double(p.x + p.halo),
            double(p.y + p.halo),
            double(p.x + p.bitmap->width - p.halo),
            double(p.y + p.bitmap->height - p.halo)};
}
}  // namespace

std::vector<OverlayBox> overlayBoxes(const DrawList& frame, const FrameTexts& texts, int width, int height,
                                     const text::Typesetter& typesetter, OverlayLabels labels) {
    std::vector<OverlayBox> out;
    for (std::size_t i = 0; i < frame.labels.size(); ++i)
        if (labels == OverlayLabels::All || !frame.labels[i].autoPlace)
            if (auto p = placeLabel(frame.labels[i], texts.label(i), frame, width, height, typesetter))
                out.push_back(inkBox(OverlayBox::Of::Label, i, *p));
    for (std::size_t i = 0; i < frame.texts.size(); ++i)
        if (auto p = placeText(frame.texts[i], texts.text(i), width, height, typesetter))
            out.push_back(inkBox(OverlayBox::Of::Text, i, *p));
    const double scale = height / 720.0;
    for (std::size_t i = 0; i < frame.matrices.size(); ++i) {
        if (frame.matrices[i].material.opacity <= 0) continue;
        const MatrixLayout& layout = texts.matrix(i);
        OverlayBox box{OverlayBox::Of::Matrix, i, 1e300, 1e300, -1e300, -1e300};
        auto grow = [&](double x0, double y0, double x1, double y1) {
            box.x0 = std::min(box.x0, x0), box.y0 = std::min(box.y0, y0);
            box.x1 = std::max(box.x1, x1), box.y1 = std::max(box.y1, y1);
        };
        for (const ScreenRect& r : layout.brackets) {
            const double x = placeOnAxis(r.topLeftPx.x, width, scale), y = placeOnAxis(r.topLeftPx.y, height, scale);
            grow(x, y, x + r.sizePx.x * scale, y + r.sizePx.y * scale);
        }
        for (std::size_t k = 0; k < layout.texts.size(); ++k)
            if (auto p = placeText(layout.texts[k], texts.matrixText(i, k), width, height, typesetter)) {
                const OverlayBox b = inkBox(OverlayBox::Of::Matrix, i, *p);
                grow(b.x0, b.y0, b.x1, b.y1);
            }
        out.push_back(box);
    }
    return out;
}

std::vector<OverlayBox> overlayBoxes(const DrawList& frame, int width, int height, const text::Typesetter& typesetter,
                                     OverlayLabels labels) {
    return overlayBoxes(frame, FrameTexts(frame, height), width, height, typesetter, labels);
}

std::string drawnBy(const DrawList& frame, const OverlayBox& box) {
    const DrawnItem item = box.of == OverlayBox::Of::Label  ? DrawnItem::Label
                           : box.of == OverlayBox::Of::Text ? DrawnItem::Text
                                                            : DrawnItem::Matrix;
    return frame.whereDrawn(item, box.index);
}

}  // namespace cgem::render
