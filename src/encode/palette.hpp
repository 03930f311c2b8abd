#pragma once
// One palette for a whole clip, and frames mapped onto it: what GIF output
// needs, done in the spirit of ffmpeg's palettegen + paletteuse but in-process
// and deterministic (integer arithmetic, fixed tie-breaks).
//
//  - PaletteBuilder: median cut over the exact colours of every frame, weighted
//    by how often they occur. The box with the largest squared error is split
//    next, along its channel of largest error, at the weighted median. A clip
//    with no more distinct colours than asked for gets them exactly.
//  - PaletteMapper: ordered dithering for an arbitrary palette (Yliluoma's
//    two-colour mixing): each colour is matched by its nearest palette colour
//    p0 mixed with the partner p1 whose segment p0-p1 passes closest to it,
//    in the proportion t of its position along that segment; an 8x8 Bayer
//    matrix picks p1 at a fraction t of the pixels. A colour the palette has
//    exactly is never dithered, and the pattern depends only on position and
//    colour, so still areas stay still from frame to frame (no crawling
//    noise, unlike error diffusion) and GIF's frame differencing works.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <vector>

namespace cgem::encode {

// 0xRRGGBB.
using PackedRgb = std::uint32_t;

namespace detail {
struct FreeDeleter {
    void operator()(void* p) const { std::free(p); }
};
// A zeroed table of one T per 24-bit colour from calloc, which maps zero pages
// lazily: only the pages of colours that occur cost memory (at most 64 MiB
// for the counts) or time.
template <class T>
using ColourTable = std::unique_ptr<T[], FreeDeleter>;
// A palette entry unpacked, for PaletteMapper's searches.
struct PaletteEntry {
    int c[3];
    int index;
};
}  // namespace detail

// Counts the colours of packed RGB24 pixels (3 bytes each), then chooses at
// most maxColours of them.
class PaletteBuilder {
public:
    PaletteBuilder();
    void add(const std::uint8_t* rgb24, std::size_t pixels);
    std::vector<PackedRgb> build(std::size_t maxColours) const;

private:
    detail::ColourTable<std::uint32_t> counts_;  // occurrences per colour
    std::vector<PackedRgb> seen_;  // the colours with a count, in order of appearance
};

class PaletteMapper {
public:
    // 1..256 colours.
    explicit PaletteMapper(std::vector<PackedRgb> palette);
    // Maps packed RGB24 rows (width * 3 bytes each, no padding) to palette indices.
    void map(const std::uint8_t* rgb24, int width, int height, std::uint8_t* out, std::ptrdiff_t outStride);
    // The index of the nearest palette colour (squared RGB distance, lowest index on ties).
    std::uint8_t nearest(PackedRgb colour) { return plan(colour).first; }

    // How a colour is shown: `first` at (64 - level)/64 of the pixels, `second`
    // at level/64 (chosen where the Bayer threshold is below level).
    struct Plan {
        std::uint8_t first = 0;
        std::uint8_t second = 0;
        std::uint8_t level = 0;  // 0..64
    };
    Plan plan(PackedRgb colour);

private:
    Plan computePlan(PackedRgb colour) const;

    std::vector<PackedRgb> palette_;
    // The entries by green (then index): a search starts at a colour's green
    // and stops once the green difference alone rules out the rest.
    std::vector<detail::PaletteEntry> byGreen_;
    // Plans computed so far, direct-mapped by a hash of the colour: 2 MiB
    // that stay in cache, where a table for every colour would fault in up to
    // 64 MiB of pages. Each entry is colour << 32 | packed plan, 0 = empty.
    std::vector<std::uint64_t> cache_;
};

}  // namespace cgem::encode
