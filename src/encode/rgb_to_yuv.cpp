#include "encode/rgb_to_yuv.hpp"

#include "core/cpu_dispatch.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace cgem::encode {

namespace {

constexpr int kShift = 16;  // fixed point: coefficients in 1/65536

struct Coefficients {
    std::int32_t yr, yg, yb;  // luma, limited range (219 steps)
    std::int32_t ur, ug, ub;  // Cb (224 steps), per unit of RGB
    std::int32_t vr, vg, vb;  // Cr
};

Coefficients coefficientsFor(YuvMatrix m) {
    const double kr = m == YuvMatrix::Bt709 ? 0.2126 : 0.299;
    const double kb = m == YuvMatrix::Bt709 ? 0.0722 : 0.114;
    const double kg = 1 - kr - kb;
    const double y = 219.0 / 255.0, c = 224.0 / 255.0;
    auto fixed = [](double v) { return static_cast<std::int32_t>(std::lround(v * (1 << kShift))); };
    const double ub = c * 0.5, ur = -c * 0.5 * kr / (1 - kb), ug = -c * 0.5 * kg / (1 - kb);
    const double vr = c * 0.5, vg = -c * 0.5 * kg / (1 - kr), vb = -c * 0.5 * kb / (1 - kr);
    return {fixed(y * kr), fixed(y * kg), fixed(y * kb), fixed(ur), fixed(ug),
            fixed(ub),     fixed(vr),     fixed(vg),     fixed(vb)};
}

std::uint8_t clampByte(std::int32_t v) { return static_cast<std::uint8_t>(std::clamp(v, 0, 255)); }

inline __attribute__((always_inline)) void lumaRow(const std::uint8_t* __restrict rgba, std::uint8_t* __restrict y,
                                                   int width, const Coefficients& k) {
    constexpr std::int32_t offset = (16 << kShift) + (1 << (kShift - 1));
    for (int x = 0; x < width; ++x) {
        const std::int32_t r = rgba[4 * x], g = rgba[4 * x + 1], b = rgba[4 * x + 2];
        y[x] = static_cast<std::uint8_t>((k.yr * r + k.yg * g + k.yb * b + offset) >> kShift);
    }
}

std::uint32_t pixelWord(const std::uint8_t* p) {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

// Whether pixels [x, x + 8) of rows a and b all hold `word`: eight at a time
// (a loop the compiler vectorizes), as most runs are long.
bool flatEight(const std::uint8_t* a, const std::uint8_t* b, int x, std::uint32_t word) {
    std::uint32_t differ = 0;
    for (int i = x; i < x + 8; ++i) differ |= (pixelWord(a + 4 * i) ^ word) | (pixelWord(b + 4 * i) ^ word);
    return differ == 0;
}

bool flatAt(const std::uint8_t* a, const std::uint8_t* b, int x, std::uint32_t word) {
    return pixelWord(a + 4 * x) == word && pixelWord(b + 4 * x) == word;
}

// A row pair's flat runs of background: how many pixels from the left end
// (up to w), and from the right end down to column `stop`, rows a and b
// both hold `word`.
int flatFromLeft(const std::uint8_t* a, const std::uint8_t* b, int w, std::uint32_t word) {
    int x = 0;
    while (x + 8 <= w && flatEight(a, b, x, word)) x += 8;
    while (x < w && flatAt(a, b, x, word)) ++x;
    return x;
}

int flatFromRight(const std::uint8_t* a, const std::uint8_t* b, int w, int stop, std::uint32_t word) {
    int x = w;  // pixels [x, w) are flat
    while (x - 8 >= stop && flatEight(a, b, x - 8, word)) x -= 8;
    while (x > stop && flatAt(a, b, x - 1, word)) --x;
    return w - x;
}

}  // namespace

// Integer arithmetic: the AVX2 clone gives the same bytes as the baseline one.
// One loop nest over every pixel, kept whole so the compiler vectorises it
// (split into calls, each frame's conversion slows).
// NOLINTNEXTLINE(readability-function-cognitive-complexity)
CGEM_AVX2_CLONES void rgbaToYuv420(const ImageRGBA8& image, YuvMatrix matrix, ChromaSiting siting,
                                   std::uint8_t* const planes[3], const int strides[3]) {
    const Coefficients k = coefficientsFor(matrix);
    const int w = image.width(), h = image.height();
    if (w <= 0 || h <= 0) return;
    const std::uint8_t* px = image.data();
    const std::size_t row = image.rowBytes();

    // Chroma from weighted RGB sums (conversion is linear, so averaging RGB
    // then converting equals converting then averaging), rounded once. Each
    // pixel's chroma numerator first (a loop the compiler vectorizes), then
    // the weighted sum over the two rows.
    const int cw = (w + 1) / 2, ch = (h + 1) / 2;
    const bool left = siting == ChromaSiting::Left;
    const int weightShift = left ? 3 : 2;  // total weight 8 or 4
    // 128 and a half step, in the sums' fixed point.
    const std::int32_t kCentre =
        (std::int32_t{128} << (kShift + weightShift)) + (std::int32_t{1} << (kShift + weightShift - 1));
    std::vector<std::int32_t> cbRow(static_cast<std::size_t>(w)), crRow(static_cast<std::size_t>(w));
    // Numerators of columns [from, to).
    auto rowNumerators = [&](const std::uint8_t* __restrict a, const std::uint8_t* __restrict b, int from, int to) {
        std::int32_t* __restrict cb = cbRow.data();
        std::int32_t* __restrict cr = crRow.data();
        for (int x = from; x < to; ++x) {
            // Each numerator stays below 2 x 255 x 0.44 x 2^16 < 2^31.
            const std::int32_t r = a[4 * x] + b[4 * x], g = a[4 * x + 1] + b[4 * x + 1],
                               bl = a[4 * x + 2] + b[4 * x + 2];
            cb[x] = k.ur * r + k.ug * g + k.ub * bl;
            cr[x] = k.vr * r + k.vg * g + k.vb * bl;
        }
    };
    // A flat run's codes, by the same arithmetic as the loops (a chroma sum
    // of equal numerators), so filling gives the bytes computing would.
    struct Codes {
        std::uint8_t y, u, v;
    };
    auto codesOf = [&](const std::uint8_t* p) {
        Codes c{};
        lumaRow(p, &c.y, 1, k);
        const std::int32_t r = 2 * p[0], g = 2 * p[1], b = 2 * p[2], weight = left ? 4 : 2;
        c.u = clampByte((weight * (k.ur * r + k.ug * g + k.ub * b) + kCentre) >> (kShift + weightShift));
        c.v = clampByte((weight * (k.vr * r + k.vg * g + k.vb * b) + kCentre) >> (kShift + weightShift));
        return c;
    };
    for (int j = 0; j < ch; ++j) {
        const int y0 = 2 * j, y1 = std::min(2 * j + 1, h - 1);
        const std::uint8_t* a = px + static_cast<std::size_t>(y0) * row;
        const std::uint8_t* b = px + static_cast<std::size_t>(y1) * row;
        std::uint8_t* u = planes[1] + std::ptrdiff_t{j} * strides[1];
        std::uint8_t* v = planes[2] + std::ptrdiff_t{j} * strides[2];
        // Most of a lesson frame is flat background: the row pair's runs of
        // one colour from its left end (columns [0, p)) and its right end
        // ([q, w)) are filled, not computed. Chroma samples [0, ip) and
        // [iq, cw) read only those columns.
        const std::uint32_t leftWord = pixelWord(a);
        const int p = flatFromLeft(a, b, w, leftWord);
        const int q = p == w ? w : w - flatFromRight(a, b, w, p, pixelWord(a + 4 * (w - 1)));
        const int ip = p / 2, iq = p == w ? ip : std::min(cw, left ? (q + 2) / 2 : (q + 1) / 2);
        const Codes leftCodes = codesOf(a), rightCodes = codesOf(a + 4 * (w - 1));
        for (int y = y0; y <= y1; ++y) {
            std::uint8_t* luma = planes[0] + std::ptrdiff_t{y} * strides[0];
            std::memset(luma, leftCodes.y, static_cast<std::size_t>(p));
            std::memset(luma + q, rightCodes.y, static_cast<std::size_t>(w - q));
            // Luma of the row pair while its pixels are in cache: one pass
            // over the picture instead of two.
            lumaRow(px + static_cast<std::size_t>(y) * row + 4 * static_cast<std::size_t>(p), luma + p, q - p, k);
        }
        std::memset(u, leftCodes.u, static_cast<std::size_t>(std::min(ip, cw)));
        std::memset(v, leftCodes.v, static_cast<std::size_t>(std::min(ip, cw)));
        if (iq < cw) {
            std::memset(u + iq, rightCodes.u, static_cast<std::size_t>(cw - iq));
            std::memset(v + iq, rightCodes.v, static_cast<std::size_t>(cw - iq));
        }
        if (ip >= iq) continue;
        // Samples [ip, iq) read columns 2 ip - 1 .. 2 iq - 1.
        rowNumerators(a, b, std::max(2 * ip - 1, 0), std::min(2 * iq, w));
        const std::int32_t* __restrict cb = cbRow.data();
        const std::int32_t* __restrict cr = crRow.data();
        auto at = [&](const std::int32_t* n, int x) {
            return n[static_cast<std::size_t>(x < 0 ? 0 : x >= w ? w - 1 : x)];
        };
        auto emit = [&](int i, std::int32_t sumCb, std::int32_t sumCr) {
            u[i] = clampByte((sumCb + kCentre) >> (kShift + weightShift));
            v[i] = clampByte((sumCr + kCentre) >> (kShift + weightShift));
        };
        // Samples whose neighbours all lie inside the row, without clamps
        // (in 32 bits: 4 x 2 x 255 x 0.44 x 2^16 + 128 x 2^19 < 2^31), so the
        // compiler vectorizes them; the first and the last few with clamps.
        // The last sample whose right neighbour 2i + 1 is inside: (w - 2) / 2
        // rounded down (none when w < 2).
        const int first = std::max(ip, left ? 1 : 0), last = std::min(iq - 1, w >= 2 ? (w - 2) / 2 : -1);
        for (int i = ip; i < std::min(first, iq); ++i)
            emit(i, at(cb, 2 * i - 1) + 2 * at(cb, 2 * i) + at(cb, 2 * i + 1),
                 at(cr, 2 * i - 1) + 2 * at(cr, 2 * i) + at(cr, 2 * i + 1));
        if (left) {
            for (int i = first; i <= last; ++i) {
                u[i] = clampByte((cb[2 * i - 1] + 2 * cb[2 * i] + cb[2 * i + 1] + kCentre) >> (kShift + 3));
                v[i] = clampByte((cr[2 * i - 1] + 2 * cr[2 * i] + cr[2 * i + 1] + kCentre) >> (kShift + 3));
            }
        } else {
            for (int i = first; i <= last; ++i) {
                u[i] = clampByte((cb[2 * i] + cb[2 * i + 1] + kCentre) >> (kShift + 2));
                v[i] = clampByte((cr[2 * i] + cr[2 * i + 1] + kCentre) >> (kShift + 2));
            }
        }
        for (int i = std::max(last + 1, first); i < iq; ++i) {
            if (left)
                emit(i, at(cb, 2 * i - 1) + 2 * at(cb, 2 * i) + at(cb, 2 * i + 1),
                     at(cr, 2 * i - 1) + 2 * at(cr, 2 * i) + at(cr, 2 * i + 1));
            else
                emit(i, at(cb, 2 * i) + at(cb, 2 * i + 1), at(cr, 2 * i) + at(cr, 2 * i + 1));
        }
    }
}

}  // namespace cgem::encode
