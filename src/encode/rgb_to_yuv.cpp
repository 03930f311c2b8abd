#include "encode/rgb_to_yuv.hpp"

#include <algorithm>
#include <cmath>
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
    return {fixed(y * kr), fixed(y * kg), fixed(y * kb), fixed(ur), fixed(ug), fixed(ub), fixed(vr), fixed(vg), fixed(vb)};
}

std::uint8_t clampByte(std::int32_t v) { return static_cast<std::uint8_t>(std::clamp(v, 0, 255)); }

inline __attribute__((always_inline)) void lumaRow(const std::uint8_t* __restrict rgba, std::uint8_t* __restrict y, int width, const Coefficients& k) {
    constexpr std::int32_t offset = (16 << kShift) + (1 << (kShift - 1));
    for (int x = 0; x < width; ++x) {
        const std::int32_t r = rgba[4 * x], g = rgba[4 * x + 1], b = rgba[4 * x + 2];
        y[x] = static_cast<std::uint8_t>((k.yr * r + k.yg * g + k.yb * b + offset) >> kShift);
    }
}

}  // namespace

// Integer arithmetic: the AVX2 clone gives the same bytes as the baseline one.
__attribute__((target_clones("avx2", "default"))) void rgbaToYuv420(const ImageRGBA8& image, YuvMatrix matrix,
                                                                   ChromaSiting siting, std::uint8_t* const planes[3],
                                                                   const int strides[3]) {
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
    const int weightShift = siting == ChromaSiting::Left ? 3 : 2;  // total weight 8 or 4
    // 128 and a half step, in the sums' fixed point.
    const std::int32_t kCentre = (std::int32_t{128} << (kShift + weightShift)) + (std::int32_t{1} << (kShift + weightShift - 1));
    std::vector<std::int32_t> cbRow(static_cast<std::size_t>(w)), crRow(static_cast<std::size_t>(w));
    auto rowNumerators = [&](const std::uint8_t* __restrict a, const std::uint8_t* __restrict b) {
        std::int32_t* __restrict cb = cbRow.data();
        std::int32_t* __restrict cr = crRow.data();
        for (int x = 0; x < w; ++x) {
            // Each numerator stays below 2 x 255 x 0.44 x 2^16 < 2^31.
            const std::int32_t r = a[4 * x] + b[4 * x], g = a[4 * x + 1] + b[4 * x + 1], bl = a[4 * x + 2] + b[4 * x + 2];
            cb[x] = k.ur * r + k.ug * g + k.ub * bl;
            cr[x] = k.vr * r + k.vg * g + k.vb * bl;
        }
    };
    for (int j = 0; j < ch; ++j) {
        // Luma of the row pair while its pixels are in cache: one pass over
        // the picture instead of two.
        for (int y = 2 * j; y < std::min(2 * j + 2, h); ++y)
            lumaRow(px + static_cast<std::size_t>(y) * row, planes[0] + std::ptrdiff_t{y} * strides[0], w, k);
        rowNumerators(px + static_cast<std::size_t>(2 * j) * row, px + static_cast<std::size_t>(std::min(2 * j + 1, h - 1)) * row);
        std::uint8_t* u = planes[1] + std::ptrdiff_t{j} * strides[1];
        std::uint8_t* v = planes[2] + std::ptrdiff_t{j} * strides[2];
        const std::int32_t* __restrict cb = cbRow.data();
        const std::int32_t* __restrict cr = crRow.data();
        auto at = [&](const std::int32_t* n, int x) {
            return n[static_cast<std::size_t>(x < 0 ? 0 : x >= w ? w - 1 : x)];
        };
        const bool left = siting == ChromaSiting::Left;
        auto emit = [&](int i, std::int32_t sumCb, std::int32_t sumCr) {
            u[i] = clampByte((sumCb + kCentre) >> (kShift + weightShift));
            v[i] = clampByte((sumCr + kCentre) >> (kShift + weightShift));
        };
        // Samples whose neighbours all lie inside the row, without clamps
        // (in 32 bits: 4 x 2 x 255 x 0.44 x 2^16 + 128 x 2^19 < 2^31), so the
        // compiler vectorizes them; the first and the last few with clamps.
        // The last sample whose right neighbour 2i + 1 is inside: (w - 2) / 2
        // rounded down (none when w < 2).
        const int first = left ? 1 : 0, last = w >= 2 ? std::min(cw - 1, (w - 2) / 2) : -1;
        for (int i = 0; i < std::min(first, cw); ++i)
            emit(i, at(cb, 2 * i - 1) + 2 * at(cb, 2 * i) + at(cb, 2 * i + 1),
                 at(cr, 2 * i - 1) + 2 * at(cr, 2 * i) + at(cr, 2 * i + 1));
        const std::int32_t kCentreRound = kCentre;
        if (left) {
            for (int i = first; i <= last; ++i) {
                u[i] = clampByte((cb[2 * i - 1] + 2 * cb[2 * i] + cb[2 * i + 1] + kCentreRound) >> (kShift + 3));
                v[i] = clampByte((cr[2 * i - 1] + 2 * cr[2 * i] + cr[2 * i + 1] + kCentreRound) >> (kShift + 3));
            }
        } else {
            for (int i = first; i <= last; ++i) {
                u[i] = clampByte((cb[2 * i] + cb[2 * i + 1] + kCentreRound) >> (kShift + 2));
                v[i] = clampByte((cr[2 * i] + cr[2 * i + 1] + kCentreRound) >> (kShift + 2));
            }
        }
        for (int i = std::max(last + 1, first); i < cw; ++i) {
            if (left)
                emit(i, at(cb, 2 * i - 1) + 2 * at(cb, 2 * i) + at(cb, 2 * i + 1),
                     at(cr, 2 * i - 1) + 2 * at(cr, 2 * i) + at(cr, 2 * i + 1));
            else
                emit(i, at(cb, 2 * i) + at(cb, 2 * i + 1), at(cr, 2 * i) + at(cr, 2 * i + 1));
        }
    }
}

}  // namespace cgem::encode
