#pragma once
// Fast approximate anti-aliasing on the CPU: smooths the jagged edges of a
// picture drawn with one sample per pixel, after readback and before the
// overlays (whose text is smoothed already). It finds pixels where luma
// changes sharply, follows the edge along its direction to both ends, and
// blends each pixel with its neighbour across the edge by where it lies along
// the step, as Lottes' FXAA 3.11 does (written here from its description).
// Flat areas, most of a lesson's frame, cost a luma lookup and a comparison.
// Deterministic: the same picture gives the same bytes.
#include "core/image.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace cgem::render {

// Memory reused from frame to frame (luma plane, the changed pixels).
struct FxaaScratch {
    std::vector<std::uint8_t> luma;
    std::vector<std::uint8_t> edge;  // one row: which pixels are on an edge
    std::vector<std::pair<std::size_t, Rgba8>> changes;  // byte offset from the region's corner, new colour
};

void applyFxaa(ImageRGBA8& image, FxaaScratch& scratch);

// Only within `region` (clipped to the picture), reading nothing outside it:
// the same bytes as the whole picture's pass when everything outside is one
// flat colour that also lines the region's border (a ring at least a pixel
// wide), since the searches along edges then read beyond the border what
// they read on it.
void applyFxaa(ImageRGBA8& image, FxaaScratch& scratch, const PixelRect& region);

}  // namespace cgem::render
