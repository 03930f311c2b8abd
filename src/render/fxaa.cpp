#include "render/fxaa.hpp"

#include "core/cpu_dispatch.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace cgem::render {

namespace {

// An edge is where luma spans at least 1/32 of full scale and 1/8 of the
// brightest neighbour (FXAA's "high quality" thresholds): with 8-bit luma,
// flat when 8 x span < max(64, brightest).
constexpr float kByte = 1.0f / 255.0f;
// How far each step of the search along an edge goes, in pixels: near ends
// are found exactly, far ones coarsely (at most 45 pixels away).
constexpr int kSearchSteps[] = {1, 1, 1, 1, 1, 2, 2, 2, 2, 4, 8, 18};
// The farthest a search goes: 1 + the steps after the first.
constexpr int kSearchReach = [] {
    int reach = 1;
    for (std::size_t i = 1; i < std::size(kSearchSteps); ++i) reach += kSearchSteps[i];
    return reach;
}();

// Luma in 8 bits (Rec. 601 weights / 256), as FXAA itself keeps it. Integer
// arithmetic: the AVX2 clone gives the same bytes.
CGEM_AVX2_CLONES void lumaOf(const std::uint8_t* __restrict rgba, std::uint8_t* __restrict luma, std::size_t pixels) {
    for (std::size_t i = 0; i < pixels; ++i)
        luma[i] = static_cast<std::uint8_t>((77u * rgba[4 * i] + 150u * rgba[4 * i + 1] + 29u * rgba[4 * i + 2]) >> 8);
}

// Which pixels of a row are on an edge: 8 x (span of the pixel and its four
// neighbours) >= max(64, brightest). In bytes over contiguous rows, so the
// compiler vectorizes it; most pixels are not.
std::uint8_t onEdge(std::uint8_t m, std::uint8_t n, std::uint8_t s, std::uint8_t w, std::uint8_t e) {
    const std::uint8_t hi = std::max(std::max(std::max(m, n), std::max(s, w)), e);
    const std::uint8_t lo = std::min(std::min(std::min(m, n), std::min(s, w)), e);
    const std::uint8_t span = static_cast<std::uint8_t>(hi - lo);
    // 8 x span overflows a byte from 32 on, where it is larger than any hi anyway.
    const std::uint8_t span8 = static_cast<std::uint8_t>(std::min<std::uint8_t>(span, 31) * 8);
    return static_cast<std::uint8_t>(static_cast<std::uint8_t>(span >= 8) &
                                     (static_cast<std::uint8_t>(span >= 32) | static_cast<std::uint8_t>(span8 >= hi)));
}

void markEdges(const std::uint8_t* __restrict row, const std::uint8_t* __restrict up,
               const std::uint8_t* __restrict down, std::uint8_t* __restrict edge, int w) {
    edge[0] = onEdge(row[0], up[0], down[0], row[0], row[std::min(1, w - 1)]);
    for (int x = 1; x < w - 1; ++x) edge[x] = onEdge(row[x], up[x], down[x], row[x - 1], row[x + 1]);
    edge[w - 1] = onEdge(row[w - 1], up[w - 1], down[w - 1], row[std::max(w - 2, 0)], row[w - 1]);
}

// Rounded half away from zero, as std::lround, without its libm call (a
// percent of a render): the blend lies in [0, 255], where the fraction
// v - trunc(v) is exact.
std::uint8_t mixChannel(std::uint8_t a, std::uint8_t b, float t) {
    const float v = static_cast<float>(a) + (static_cast<float>(b) - a) * t;
    const int whole = static_cast<int>(v);
    return static_cast<std::uint8_t>(whole + (v - static_cast<float>(whole) >= 0.5f ? 1 : 0));
}

}  // namespace

void applyFxaa(ImageRGBA8& image, FxaaScratch& scratch) {
    applyFxaa(image, scratch, {0, 0, image.width(), image.height()});
}

// The per-pixel pass stays one function: its loops run for every pixel of
// every frame, and the edge search's branches share the neighbourhood loaded once.
// NOLINTNEXTLINE(readability-function-cognitive-complexity)
void applyFxaa(ImageRGBA8& image, FxaaScratch& scratch, const PixelRect& region) {
    const PixelRect r{std::max(region.x0, 0), std::max(region.y0, 0), std::min(region.x1, image.width()),
                      std::min(region.y1, image.height())};
    const int w = r.width(), h = r.height();
    if (w < 2 || h < 2) return;
    const std::size_t pixels = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    // (x, y) below count from the region's corner.
    const std::size_t stride = image.rowBytes();
    std::uint8_t* px = image.data() + static_cast<std::size_t>(r.y0) * stride + 4 * static_cast<std::size_t>(r.x0);
    std::vector<std::uint8_t>& luma = scratch.luma;
    luma.resize(pixels);
    for (int y = 0; y < h; ++y)
        lumaOf(px + static_cast<std::size_t>(y) * stride,
               &luma[static_cast<std::size_t>(y) * static_cast<std::size_t>(w)], static_cast<std::size_t>(w));
    auto at = [&](int x, int y) {
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
    };
    auto pixelAt = [&](int x, int y) { return static_cast<std::size_t>(y) * stride + 4 * static_cast<std::size_t>(x); };

    scratch.changes.clear();
    scratch.edge.assign(static_cast<std::size_t>(w), 0);
    std::uint8_t* const edge = scratch.edge.data();  // indexed by the loop's int x, as the rows are
    for (int y = 0; y < h; ++y) {
        const std::uint8_t* up = &luma[at(0, std::max(y - 1, 0))];
        const std::uint8_t* row = &luma[at(0, y)];
        const std::uint8_t* down = &luma[at(0, std::min(y + 1, h - 1))];
        markEdges(row, up, down, edge, w);
        for (int x = 0; x < w; ++x) {
            if (!edge[x]) {
                // Skip flat runs eight pixels at a time.
                std::uint64_t eight = 0;
                while (x + 8 <= w && (std::memcpy(&eight, &edge[x], 8), eight == 0)) x += 8;
                if (x >= w || !edge[x]) continue;
            }
            const int xl = std::max(x - 1, 0), xr = std::min(x + 1, w - 1);
            const std::uint8_t m = row[x], n = up[x], s = down[x], we = row[xl], e = row[xr];
            const std::uint8_t hi = std::max(std::max(std::max(m, n), std::max(s, we)), e);
            const std::uint8_t lo = std::min(std::min(std::min(m, n), std::min(s, we)), e);

            const float lM = kByte * m, lN = kByte * n, lS = kByte * s, lW = kByte * we, lE = kByte * e;
            const float range = kByte * static_cast<float>(hi - lo);
            const float lNW = kByte * up[xl], lNE = kByte * up[xr], lSW = kByte * down[xl], lSE = kByte * down[xr];
            // Thin lines and tips blend by how much the pixel differs from
            // its neighbourhood.
            const float average = (2.0f * (lN + lS + lE + lW) + lNW + lNE + lSW + lSE) / 12.0f;
            float subpixel = std::clamp(std::abs(average - lM) / range, 0.0f, 1.0f);
            subpixel = subpixel * subpixel * (3.0f - 2.0f * subpixel);
            subpixel = subpixel * subpixel * 0.75f;

            // A horizontal edge: luma changes going up or down.
            // (second differences up-down, weighted to the middle column, against left-right).
            const float edgeH =
                std::abs(lNW + lSW - 2 * lW) + 2 * std::abs(lN + lS - 2 * lM) + std::abs(lNE + lSE - 2 * lE);
            const float edgeV =
                std::abs(lNW + lNE - 2 * lN) + 2 * std::abs(lW + lE - 2 * lM) + std::abs(lSW + lSE - 2 * lS);
            const bool horizontal = edgeH >= edgeV;
            const float lBefore = horizontal ? lN : lW, lAfter = horizontal ? lS : lE;
            const float gBefore = std::abs(lBefore - lM), gAfter = std::abs(lAfter - lM);
            const bool across = gAfter > gBefore;  // the steeper side: after (down/right) or before (up/left)
            const int step = across ? 1 : -1;
            const float lLocal = 0.5f * ((across ? lAfter : lBefore) + lM);
            const float gradient = 0.25f * std::max(gBefore, gAfter);

            // Luma halfway between this row (column) and the one across,
            // `k` pixels along the edge (clamped to the region, which only a
            // pixel within the searches' reach of its edge needs).
            const std::ptrdiff_t along = horizontal ? 1 : w;
            const int position = horizontal ? x : y, extent = horizontal ? w : h;
            const std::uint8_t* here = &luma[at(x, y)];
            const std::uint8_t* there =
                &luma[horizontal ? at(x, std::clamp(y + step, 0, h - 1)) : at(std::clamp(x + step, 0, w - 1), y)];
            const bool withinReach = position >= kSearchReach && position + kSearchReach < extent;
            auto between = [&](int k) {
                const std::ptrdiff_t offset =
                    along * (withinReach ? k : std::clamp(position + k, 0, extent - 1) - position);
                return 0.5f * (kByte * here[offset] + kByte * there[offset]);
            };
            int d1 = 1, d2 = 1;
            float end1 = between(-d1) - lLocal, end2 = between(d2) - lLocal;
            bool done1 = std::abs(end1) >= gradient, done2 = std::abs(end2) >= gradient;
            for (std::size_t i = 1; i < std::size(kSearchSteps) && !(done1 && done2); ++i) {
                if (!done1) {
                    d1 += kSearchSteps[i];
                    end1 = between(-d1) - lLocal;
                    done1 = std::abs(end1) >= gradient;
                }
                if (!done2) {
                    d2 += kSearchSteps[i];
                    end2 = between(d2) - lLocal;
                    done2 = std::abs(end2) >= gradient;
                }
            }
            const bool nearer1 = d1 < d2;
            float offset = 0.5f - static_cast<float>(std::min(d1, d2)) / static_cast<float>(d1 + d2);
            // Blend only on the side of the step the pixel lies on.
            const bool centreDarker = lM < lLocal;
            const bool rightSide = ((nearer1 ? end1 : end2) < 0.0f) != centreDarker;
            offset = std::max(rightSide ? offset : 0.0f, subpixel);
            if (offset <= 0.0f) continue;

            const int nx = horizontal ? x : std::clamp(x + step, 0, w - 1);
            const int ny = horizontal ? std::clamp(y + step, 0, h - 1) : y;
            const std::uint8_t* a = px + pixelAt(x, y);
            const std::uint8_t* b = px + pixelAt(nx, ny);
            scratch.changes.push_back(
                {pixelAt(x, y), Rgba8{mixChannel(a[0], b[0], offset), mixChannel(a[1], b[1], offset),
                                      mixChannel(a[2], b[2], offset), a[3]}});
        }
    }
    // Written after the pass, which must read the picture as drawn.
    for (const auto& [offset, colour] : scratch.changes) {
        std::uint8_t* p = px + offset;
        p[0] = colour.r;
        p[1] = colour.g;
        p[2] = colour.b;
    }
}

}  // namespace cgem::render
