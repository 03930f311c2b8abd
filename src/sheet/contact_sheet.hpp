#pragma once
// A contact sheet: many pictures in one grid, each scaled to one width with
// its caption below, so a reviewer sees a whole lesson at a glance. Pure
// pixels and text; reading and writing files is the caller's.
#include "core/draw_list.hpp"
#include "core/image.hpp"
#include "text/typesetter.hpp"

#include <string>
#include <vector>

namespace cgem::sheet {

struct SheetItem {
    ImageRGBA8 image;
    std::string caption;  // plain text (no markup)
};

struct SheetLayout {
    int columns = 4;
    int cellWidth = 480;  // every picture is scaled to this width, keeping its aspect
    int gap = 24;  // between cells and around the sheet, pixels
    int captionPx = 22;  // caption em size
    Color background{1, 1, 1};
    Color ink{0.15f, 0.15f, 0.15f};
};

// `image` as composeSheet places it in a cell `cellWidth` wide (resampled to
// that width, keeping its aspect): a caller that scales each picture as it
// is read holds cells, not full-size pictures, and the sheet is the same.
ImageRGBA8 fitToCell(const ImageRGBA8& image, int cellWidth);

// Each picture is scaled to the cell width with sheet::resample.
// Throws InputError for an empty list or a layout outside 1..16 columns and
// 16..4096 pixels a cell, and when the sheet would be larger than a frame may be.
ImageRGBA8 composeSheet(const std::vector<SheetItem>& items, const SheetLayout& layout,
                        const text::Typesetter& typesetter);

}  // namespace cgem::sheet
