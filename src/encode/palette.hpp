#pragma once
// One palette for a whole clip, and frames mapped onto it: what GIF output
// needs, done in the spirit of ffmpeg's palettegen + paletteuse but in-process
// and deterministic (integer arithmetic, fixed tie-breaks).
//
//  - buildPalette: median cut over the exact colours of every frame, weighted
//    by how often they occur. The box with the largest squared error is split
//    next, along its channel of largest error, at the weighted median. A clip
//    with no more distinct colours than asked for gets them exactly.
//  - PaletteMapper: each pixel goes to its nearest palette colour, or is
//    ordered-dithered (8x8 Bayer) between that colour and the one on the far
//    side of it, in proportion to where the pixel lies between the two. A
//    pixel that has an exact palette colour is never dithered, and the pattern
//    depends only on position and colour, so still areas stay still from
//    frame to frame (no crawling noise) and GIF's frame differencing works.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace cgem::encode {

// 0xRRGGBB.
using PackedRgb = std::uint32_t;

// Counts the colours of packed RGB24 pixels (3 bytes each), then chooses at
// most maxColours of them.
class PaletteBuilder {
public:
    PaletteBuilder();
    void add(const std::uint8_t* rgb24, std::size_t pixels);
    std::vector<PackedRgb> build(std::size_t maxColours) const;

private:
    std::vector<std::uint32_t> counts_;  // one per 24-bit colour
};

class PaletteMapper {
public:
    explicit PaletteMapper(std::vector<PackedRgb> palette);
    // Maps packed RGB24 rows (width * 3 bytes each, no padding) to palette indices.
    void map(const std::uint8_t* rgb24, int width, int height, std::uint8_t* out, std::ptrdiff_t outStride);
    // The index of the nearest palette colour (squared RGB distance, lowest index on ties).
    std::uint8_t nearest(PackedRgb colour);

private:
    std::vector<PackedRgb> palette_;
    std::vector<std::uint8_t> cache_;  // nearest index per 24-bit colour...
    std::vector<std::uint8_t> known_;  // ...valid where this bit is set
};

}  // namespace cgem::encode
