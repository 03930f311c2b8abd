#include "text/typesetter.hpp"

#include "core/error.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_ADVANCES_H

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>

namespace cgem::text {

namespace {

constexpr double kScriptScale = 0.7;  // sub/superscripts, relative to the em
constexpr double kSubscriptDrop = 0.22;  // em below the baseline
constexpr double kSuperscriptRise = 0.42;  // em above the baseline

std::string ftError(FT_Error e) {
    const char* s = FT_Error_String(e);
    return s ? s : "FreeType error " + std::to_string(e);
}

// FreeType's 26.6 fixed point (kerning, advances) in pixels.
double pixelsOf26_6(FT_Pos v) { return static_cast<double>(v) / 64.0; }

// One glyph, rasterized, with its pen position.
struct PlacedGlyph {
    int x = 0, y = 0;  // top-left of the bitmap relative to the pen start / baseline
    int w = 0, h = 0;
    std::vector<std::uint8_t> pixels;
};

}  // namespace

struct Typesetter::Impl {
    FT_Library library = nullptr;
    std::array<FT_Face, 4> faces{};
    // Texts set before: a frame's labels and texts are laid out several
    // times (placement, the layout checks, drawing) and most recur from frame
    // to frame. Bounded by bytes; cleared when full.
    std::mutex memoMutex;
    std::map<std::u32string, TextBitmap> memo;
    std::size_t memoBytes = 0;
    static constexpr std::size_t kMemoBytes = std::size_t{32} << 20;

    ~Impl() {
        for (FT_Face f : faces)
            if (f) FT_Done_Face(f);
        if (library) FT_Done_FreeType(library);
    }
};

Typesetter::Typesetter(const FontPaths& fonts) : impl_(std::make_unique<Impl>()) {
    if (FT_Error e = FT_Init_FreeType(&impl_->library)) throw RuntimeError("FT_Init_FreeType failed: " + ftError(e));
    for (size_t i = 0; i < 4; ++i) {
        if (FT_Error e = FT_New_Face(impl_->library, fonts.byStyle[i].c_str(), 0, &impl_->faces[i]))
            throw RuntimeError("FT_New_Face failed for " + fonts.byStyle[i] + ": " + ftError(e));
    }
}

Typesetter::~Typesetter() = default;

FontPaths Typesetter::defaultFonts() {
    const std::string dir = "/usr/share/fonts/opentype/stix/";
    FontPaths p{{dir + "STIXGeneral-Regular.otf", dir + "STIXGeneral-Bold.otf", dir + "STIXGeneral-Italic.otf",
                 dir + "STIXGeneral-BoldItalic.otf"}};
    for (const auto& f : p.byStyle)
        if (!std::filesystem::exists(f))
            throw RuntimeError("label font " + f +
                               " is missing (install Debian's fonts-stix: scripts/install-deps.sh)");
    return p;
}

namespace {

// The memo's key: every run's style, shift and text, then size and margin.
std::u32string memoKey(const std::vector<Run>& runs, double sizePx, int marginPx) {
    std::u32string key;
    for (const Run& run : runs) {
        key += static_cast<char32_t>(0x110000 + static_cast<int>(run.style) * 4 + static_cast<int>(run.shift));
        key += run.text;
    }
    std::uint64_t bits = 0;
    static_assert(sizeof bits == sizeof sizePx);
    std::memcpy(&bits, &sizePx, sizeof bits);
    key += static_cast<char32_t>(0x120000);
    for (int i = 0; i < 4; ++i) key += static_cast<char32_t>((bits >> (16 * i)) & 0xFFFF);
    key += static_cast<char32_t>(static_cast<std::uint32_t>(marginPx));
    return key;
}

}  // namespace

TextBitmap Typesetter::layout(const std::vector<Run>& runs, double sizePx, int marginPx) const {
    const std::u32string key = memoKey(runs, sizePx, marginPx);
    {
        std::lock_guard lock(impl_->memoMutex);
        if (auto it = impl_->memo.find(key); it != impl_->memo.end()) return it->second;
    }
    TextBitmap set = layoutUncached(runs, sizePx, marginPx);
    if (marginPx > 0) {
        set.halo = dilateByDisc(set, marginPx, 0, 0, set.width, set.height);
        set.haloRadius = marginPx;
    }
    // What an entry costs, counted the same way when making room and adding;
    // one larger than the whole memory is not kept.
    const std::size_t entryBytes = set.coverage.size() + set.halo.size() + key.size() * sizeof(char32_t);
    if (entryBytes > Impl::kMemoBytes) return set;
    std::lock_guard lock(impl_->memoMutex);
    if (impl_->memoBytes + entryBytes > Impl::kMemoBytes) {
        impl_->memo.clear();
        impl_->memoBytes = 0;
    }
    if (impl_->memo.emplace(key, set).second) impl_->memoBytes += entryBytes;
    return set;
}

TextBitmap Typesetter::layoutUncached(const std::vector<Run>& runs, double sizePx, int marginPx) const {
    std::vector<PlacedGlyph> glyphs;
    double pen = 0;
    FT_UInt previous = 0;
    FT_Face previousFace = nullptr;
    for (const Run& run : runs) {
        const double scale = run.shift == Shift::Baseline ? 1.0 : kScriptScale;
        const double shiftEm = run.shift == Shift::Subscript     ? -kSubscriptDrop
                               : run.shift == Shift::Superscript ? kSuperscriptRise
                                                                 : 0.0;
        const int px = std::max(1, static_cast<int>(std::lround(sizePx * scale)));
        const int rise = static_cast<int>(std::lround(shiftEm * sizePx));
        for (char32_t c : run.text) {
            // Fall back to the regular face for symbols a style lacks.
            FT_Face face = impl_->faces[static_cast<size_t>(run.style)];
            FT_UInt index = FT_Get_Char_Index(face, c);
            if (index == 0) {
                face = impl_->faces[0];
                index = FT_Get_Char_Index(face, c);
            }
            if (FT_Error e = FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(px)))
                throw RuntimeError("FT_Set_Pixel_Sizes failed: " + ftError(e));
            if (previous && previousFace == face && FT_HAS_KERNING(face)) {
                FT_Vector k;
                if (!FT_Get_Kerning(face, previous, index, FT_KERNING_DEFAULT, &k)) pen += pixelsOf26_6(k.x);
            }
            if (FT_Error e = FT_Load_Glyph(face, index, FT_LOAD_RENDER | FT_LOAD_TARGET_NORMAL))
                throw RuntimeError("FT_Load_Glyph failed for U+" + std::to_string(static_cast<unsigned>(c)) + ": " +
                                   ftError(e));
            const FT_GlyphSlot g = face->glyph;
            PlacedGlyph pg;
            pg.x = static_cast<int>(std::lround(pen)) + g->bitmap_left;
            pg.y = -(g->bitmap_top + rise);  // rows below the baseline are positive
            pg.w = static_cast<int>(g->bitmap.width);
            pg.h = static_cast<int>(g->bitmap.rows);
            pg.pixels.resize(static_cast<std::size_t>(pg.w) * static_cast<std::size_t>(pg.h));
            for (int r = 0; r < pg.h; ++r)
                std::copy_n(g->bitmap.buffer + r * g->bitmap.pitch, pg.w, pg.pixels.data() + byteIndex(0, r, pg.w));
            glyphs.push_back(std::move(pg));
            pen += pixelsOf26_6(g->advance.x);
            previous = index;
            previousFace = face;
        }
    }
    // Bounds of all glyphs, and at least the em box, so empty labels still work.
    int minX = 0, maxX = static_cast<int>(std::ceil(pen)), minY = -static_cast<int>(std::lround(0.7 * sizePx)),
        maxY = 0;
    for (const auto& g : glyphs) {
        minX = std::min(minX, g.x);
        maxX = std::max(maxX, g.x + g.w);
        minY = std::min(minY, g.y);
        maxY = std::max(maxY, g.y + g.h);
    }
    TextBitmap out;
    out.width = maxX - minX + 2 * marginPx;
    out.height = maxY - minY + 2 * marginPx;
    out.originX = marginPx - minX;
    out.baselineY = marginPx - minY;
    out.coverage.assign(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height), 0);
    for (const auto& g : glyphs)
        for (int r = 0; r < g.h; ++r)
            for (int c = 0; c < g.w; ++c) {
                auto& dst = out.coverage[byteIndex(out.originX + g.x + c, out.baselineY + g.y + r, out.width)];
                dst = std::max(dst, g.pixels[byteIndex(c, r, g.w)]);
            }
    return out;
}

Typesetter::Extent Typesetter::bound(const std::vector<Run>& runs, double sizePx, int marginPx) const {
    double width = 0, above = 0.7 * sizePx, below = 0, overhang = 0;
    for (const Run& run : runs) {
        const double scale = run.shift == Shift::Baseline ? 1.0 : kScriptScale;
        const double shiftEm = run.shift == Shift::Subscript     ? -kSubscriptDrop
                               : run.shift == Shift::Superscript ? kSuperscriptRise
                                                                 : 0.0;
        const double px = std::max(1.0, std::round(sizePx * scale));
        for (char32_t c : run.text) {
            FT_Face face = impl_->faces[static_cast<size_t>(run.style)];
            FT_UInt index = FT_Get_Char_Index(face, c);
            if (index == 0) face = impl_->faces[0], index = FT_Get_Char_Index(face, c);
            const double perUnit = px / face->units_per_EM;
            FT_Fixed advance = 0;
            if (FT_Get_Advance(face, index, FT_LOAD_NO_SCALE, &advance)) advance = face->max_advance_width;
            // Rounding and hinting move a glyph by a pixel or so.
            width += static_cast<double>(advance) * perUnit + 2;
            const FT_BBox& box = face->bbox;  // every glyph of the face lies inside it
            // (In font units, far inside a double's exact integers.)
            overhang = std::max(overhang, static_cast<double>(box.xMax - box.xMin) * perUnit);
            above = std::max(above, static_cast<double>(box.yMax) * perUnit + shiftEm * sizePx + 2);
            below = std::max(below, static_cast<double>(-box.yMin) * perUnit - shiftEm * sizePx + 2);
        }
    }
    return {width + overhang + 2.0 * marginPx + 2, above + below + 2.0 * marginPx + 2};
}

namespace {

// out[x - from] = max(out[x - from], max of row[x - w .. x + w]) for x in
// [from, to), with the row's ends clipped: a sliding maximum (a monotonic
// queue of indices in `queue`), linear in the row, whatever w is.
void maxOverWindow(const std::uint8_t* row, int width, int w, int from, int to, std::uint8_t* out,
                   std::vector<int>& queue) {
    queue.resize(static_cast<size_t>(width));
    int head = 0, tail = 0;
    int next = std::max(0, from - w);
    for (int x = from; x < to; ++x) {
        for (const int last = std::min(width - 1, x + w); next <= last; ++next) {
            while (tail > head && row[queue[static_cast<size_t>(tail) - 1]] <= row[next]) --tail;
            queue[static_cast<size_t>(tail++)] = next;
        }
        while (head < tail && queue[static_cast<size_t>(head)] < x - w) ++head;
        if (head < tail) out[x - from] = std::max(out[x - from], row[queue[static_cast<size_t>(head)]]);
    }
}

}  // namespace

std::vector<std::uint8_t> dilateByDisc(const TextBitmap& text, int radius, int x0, int y0, int x1, int y1) {
    const int w = std::max(0, x1 - x0);
    std::vector<std::uint8_t> out(static_cast<std::size_t>(w) * static_cast<std::size_t>(std::max(0, y1 - y0)), 0);
    if (w == 0) return out;
    // The disc is a stack of rows: at height dy it reaches |dx| <= halfWidth[dy].
    std::vector<int> halfWidth(static_cast<size_t>(radius) + 1);
    for (int dy = 0; dy <= radius; ++dy) {
        int hw = radius;
        while (hw * hw + dy * dy > radius * radius) --hw;
        halfWidth[static_cast<size_t>(dy)] = hw;
    }
    std::vector<int> queue;
    for (int y = y0; y < y1; ++y) {
        std::uint8_t* dst = out.data() + byteIndex(0, y - y0, w);
        for (int dy = -radius; dy <= radius; ++dy) {
            const int sy = y + dy;
            if (sy < 0 || sy >= text.height) continue;
            maxOverWindow(text.coverage.data() + byteIndex(0, sy, text.width), text.width,
                          halfWidth[static_cast<size_t>(std::abs(dy))], x0, x1, dst, queue);
        }
    }
    return out;
}

void blendText(ImageRGBA8& image, const TextBitmap& text, int x0, int y0, Color color, Color halo, int haloPx,
               double opacity) {
    if (text.width == 0 || opacity <= 0) return;
    // Only the part of the bitmap that lands in the image is worked on.
    const int bx0 = std::max(0, -x0), bx1 = std::min(text.width, image.width() - x0);
    const int by0 = std::max(0, -y0), by1 = std::min(text.height, image.height() - y0);
    if (bx0 >= bx1 || by0 >= by1) return;
    // The halo of the visible part: the bitmap's own, or dilated here.
    const bool ownHalo = haloPx > 0 && text.haloRadius == haloPx && text.halo.size() == text.coverage.size();
    const std::vector<std::uint8_t> haloCov =
        haloPx > 0 && !ownHalo ? dilateByDisc(text, haloPx, bx0, by0, bx1, by1) : std::vector<std::uint8_t>();
    auto haloAt = [&](int x, int y) {
        return ownHalo ? text.halo[byteIndex(x, y, text.width)] : haloCov[byteIndex(x - bx0, y - by0, bx1 - bx0)];
    };
    for (int y = by0; y < by1; ++y) {
        for (int x = bx0; x < bx1; ++x) {
            const int ix = x0 + x, iy = y0 + y;
            Rgba8 p = image.at(ix, iy);
            const double ha = haloPx > 0 ? haloAt(x, y) / 255.0 * opacity * 0.85 : 0.0;
            if (ha > 0) p = blendOver(p, halo, ha);
            const double ta = text.at(x, y) / 255.0 * opacity;
            if (ta > 0) p = blendOver(p, color, ta);
            image.set(ix, iy, p);
        }
    }
}

}  // namespace cgem::text
