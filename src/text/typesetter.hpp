#pragma once
// Sets label markup into an 8-bit coverage bitmap with FreeType, and blends
// such bitmaps into images. Fonts are loaded once, from paths the caller gives
// (or the default math fonts found on the system).
#include "core/draw_list.hpp"
#include "core/image.hpp"
#include "text/markup.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace cgem::text {

// Where (x, y) is in one-byte pixels laid in rows `width` long; none of the
// three is negative (they are ints for the arithmetic of placing glyphs).
inline std::size_t byteIndex(int x, int y, int width) {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
}

// Coverage (0..255) of typeset text; the pen started at (originX, baselineY).
struct TextBitmap {
    int width = 0;
    int height = 0;
    int originX = 0;  // pixel column of the pen's start
    int baselineY = 0;  // pixel row of the baseline
    std::vector<std::uint8_t> coverage;
    // The coverage dilated by a disc of haloRadius (dilateByDisc over the
    // whole bitmap), when layout() was asked for a margin: a label's halo,
    // set once with its text rather than every frame it is drawn in.
    int haloRadius = 0;
    std::vector<std::uint8_t> halo;
    std::uint8_t at(int x, int y) const { return coverage[byteIndex(x, y, width)]; }
};

struct FontPaths {
    std::array<std::string, 4> byStyle;  // indexed by Style: regular, bold, italic, bold italic
};

class Typesetter {
public:
    // Throws RuntimeError when a font cannot be loaded.
    explicit Typesetter(const FontPaths& fonts);
    ~Typesetter();
    Typesetter(const Typesetter&) = delete;
    Typesetter& operator=(const Typesetter&) = delete;

    // The STIX fonts (Debian's fonts-stix), which cover the handout's symbols
    // (bold vectors, italic Greek, ∥ ⊥ ×). Throws RuntimeError naming the
    // package when they are missing.
    static FontPaths defaultFonts();

    // Sets the runs at sizePx pixels per em. The bitmap has a margin of
    // `marginPx` on every side, filled by its halo of that radius (see
    // TextBitmap::halo). Remembers what it set (up to 32 MiB), so the same
    // text at the same size is set once.
    TextBitmap layout(const std::vector<Run>& runs, double sizePx, int marginPx = 0) const;

    // An upper bound on the size of layout()'s bitmap, from the glyphs'
    // advances and the fonts' bounding boxes, rasterizing nothing: what a work
    // budget needs before a huge text is set.
    struct Extent {
        double width = 0, height = 0;
    };
    Extent bound(const std::vector<Run>& runs, double sizePx, int marginPx = 0) const;

private:
    TextBitmap layoutUncached(const std::vector<Run>& runs, double sizePx, int marginPx) const;
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The coverage dilated by a disc of `radius` pixels (max over the disc), for
// the bitmap's pixels x0 <= x < x1, y0 <= y < y1 only, rows of x1 - x0. Its
// cost grows with the window's area times 2 * radius + 1.
std::vector<std::uint8_t> dilateByDisc(const TextBitmap& text, int radius, int x0, int y0, int x1, int y1);

// Blends text into an image with its top-left at (x, y): first a halo of
// `halo` colour `haloPx` wide (keeps labels legible over geometry; the
// bitmap's own when it has one of that radius), then the text. `opacity`
// scales both.
void blendText(ImageRGBA8& image, const TextBitmap& text, int x, int y, Color color, Color halo, int haloPx,
               double opacity);

}  // namespace cgem::text
