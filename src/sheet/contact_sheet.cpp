#include "sheet/contact_sheet.hpp"

#include "sheet/resample.hpp"

#include "core/error.hpp"
#include "core/limits.hpp"
#include "text/markup.hpp"

#include <algorithm>

namespace cgem::sheet {

namespace {

int scaledHeight(const ImageRGBA8& image, int width) {
    return std::max(1, static_cast<int>(std::lround(double(image.height()) * width / image.width())));
}

void paste(ImageRGBA8& dst, const ImageRGBA8& src, int x0, int y0) {
    for (int y = 0; y < src.height(); ++y)
        for (int x = 0; x < src.width(); ++x) dst.set(x0 + x, y0 + y, src.at(x, y));
}

}  // namespace

ImageRGBA8 fitToCell(const ImageRGBA8& image, int cellWidth) {
    return resample(image, cellWidth, scaledHeight(image, cellWidth));
}

ImageRGBA8 composeSheet(const std::vector<SheetItem>& items, const SheetLayout& k, const text::Typesetter& typesetter) {
    if (items.empty()) throw InputError("a contact sheet needs at least one picture");
    if (k.columns < 1 || k.columns > 16)
        throw InputError("a contact sheet has 1..16 columns, got " + std::to_string(k.columns));
    if (k.cellWidth < 16 || k.cellWidth > 4096)
        throw InputError("a contact sheet's cells are 16..4096 pixels wide, got " + std::to_string(k.cellWidth));
    const int columns = std::min<int>(k.columns, static_cast<int>(items.size()));
    const int captionH = static_cast<int>(std::lround(k.captionPx * 1.6));
    // Rows as tall as their tallest picture, plus the caption line.
    std::vector<int> rowHeights;
    for (std::size_t i = 0; i < items.size(); i += static_cast<std::size_t>(columns)) {
        int h = 0;
        for (std::size_t j = i; j < std::min(items.size(), i + static_cast<std::size_t>(columns)); ++j)
            h = std::max(h, scaledHeight(items[j].image, k.cellWidth));
        rowHeights.push_back(h + captionH);
    }
    const long long width = k.gap + static_cast<long long>(columns) * (k.cellWidth + k.gap);
    long long height = k.gap;
    for (int h : rowHeights) height += h + k.gap;
    if (width > kMaxFrameSide || height > kMaxFrameSide)
        throw InputError("the contact sheet would be " + std::to_string(width) + "x" + std::to_string(height) +
                         ", over " + std::to_string(kMaxFrameSide) + " a side; use fewer columns or narrower cells");
    ImageRGBA8 out(static_cast<int>(width), static_cast<int>(height));
    const Rgba8 bg{static_cast<std::uint8_t>(std::lround(k.background.r * 255)),
                   static_cast<std::uint8_t>(std::lround(k.background.g * 255)),
                   static_cast<std::uint8_t>(std::lround(k.background.b * 255)), 255};
    for (int y = 0; y < out.height(); ++y)
        for (int x = 0; x < out.width(); ++x) out.set(x, y, bg);
    int top = k.gap;
    for (std::size_t i = 0; i < items.size(); ++i) {
        const int column = static_cast<int>(i % static_cast<std::size_t>(columns));
        const int row = static_cast<int>(i / static_cast<std::size_t>(columns));
        if (column == 0 && row > 0) top += rowHeights[static_cast<std::size_t>(row - 1)] + k.gap;
        const int left = k.gap + column * (k.cellWidth + k.gap);
        const SheetItem& item = items[i];
        const int h = scaledHeight(item.image, k.cellWidth);
        paste(out, resample(item.image, k.cellWidth, h), left, top);
        // The caption, centred under the picture on the row's common line, set as plain text.
        const int pictureRowH = rowHeights[static_cast<std::size_t>(row)] - captionH;
        const std::vector<text::Run> runs{
            {text::decodeUtf8(item.caption), text::Style::Regular, text::Shift::Baseline}};
        const text::TextBitmap caption = typesetter.layout(runs, k.captionPx, 2);
        const int cx = left + (k.cellWidth - caption.width) / 2;
        const int cy = top + pictureRowH + (captionH - caption.height) / 2;
        text::blendText(out, caption, cx, cy, k.ink, k.background, 0, 1.0);
    }
    return out;
}

}  // namespace cgem::sheet
