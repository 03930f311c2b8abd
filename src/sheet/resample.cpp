#include "sheet/resample.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace cgem::sheet {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Blackman-Harris over [-1, 1] (the classic window, centred).
double blackmanHarris(double x) {
    if (x <= -1 || x >= 1) return 0;
    const double u = (x + 1) * 0.5;
    return 0.35875 - 0.48829 * std::cos(2 * kPi * u) + 0.14128 * std::cos(4 * kPi * u) -
           0.01168 * std::cos(6 * kPi * u);
}

// Lanczos, three lobes: sinc(x) sinc(x / 3) over [-3, 3].
double lanczos3(double x) {
    x = std::abs(x);
    if (x >= 3) return 0;
    if (x < 1e-4) return 1;
    const double px = kPi * x;
    return 3 * std::sin(px) * std::sin(px / 3) / (px * px);
}

// The filter along one axis, as OpenImageIO's resize picks it: shrinking,
// Lanczos-3 three output pixels either side; enlarging, Blackman-Harris
// three input pixels wide.
struct Filter {
    bool enlarging;
    double scale;  // input pixels per output pixel
    double reach() const { return enlarging ? 1.5 : 3 * scale; }  // in input pixels
    double weight(double d) const { return enlarging ? blackmanHarris(d / 1.5) : lanczos3(d / scale); }
};

// For each output pixel along one axis, the first input pixel it reads and
// the normalised weights of those it reads from there on.
struct Taps {
    std::vector<int> first;
    std::vector<int> count;
    std::vector<std::size_t> offset;
    std::vector<float> weights;  // count[i] of them for output i, from offset[i]
};

Taps tapsFor(int from, int to, bool enlarging) {
    const Filter filter{enlarging, static_cast<double>(from) / to};
    const double reach = filter.reach();
    Taps t;
    t.first.resize(static_cast<std::size_t>(to));
    t.count.resize(static_cast<std::size_t>(to));
    t.offset.resize(static_cast<std::size_t>(to));
    std::vector<double> w;
    for (int i = 0; i < to; ++i) {
        const double centre = (i + 0.5) * filter.scale - 0.5;  // in input pixel indices
        // Only pixels inside the picture, weighed by what they cover.
        const int lo = std::max(0, static_cast<int>(std::ceil(centre - reach)));
        const int hi = std::min(from - 1, static_cast<int>(std::floor(centre + reach)));
        w.clear();
        double sum = 0;
        for (int j = lo; j <= hi; ++j) {
            w.push_back(filter.weight(j - centre));
            sum += w.back();
        }
        int start = lo;
        if (!(sum > 1e-9)) {  // nothing under the filter (not for these reaches): the nearest pixel
            start = std::clamp(static_cast<int>(std::lround(centre)), 0, from - 1);
            w.assign(1, 1.0);
            sum = 1;
        }
        t.first[static_cast<std::size_t>(i)] = start;
        t.count[static_cast<std::size_t>(i)] = static_cast<int>(w.size());
        t.offset[static_cast<std::size_t>(i)] = t.weights.size();
        for (double v : w) t.weights.push_back(static_cast<float>(v / sum));
    }
    return t;
}

}  // namespace

ImageRGBA8 resample(const ImageRGBA8& image, int width, int height) {
    if (width < 1 || height < 1 || image.width() < 1 || image.height() < 1)
        throw InputError("cannot resample a " + std::to_string(image.width()) + "x" + std::to_string(image.height()) +
                         " picture to " + std::to_string(width) + "x" + std::to_string(height));
    if (width == image.width() && height == image.height()) return image;  // the filter would blur it
    const int srcW = image.width(), srcH = image.height();
    const bool enlarging = width > srcW || height > srcH;
    const Taps across = tapsFor(srcW, width, enlarging), down = tapsFor(srcH, height, enlarging);
    // Rows first, into floats: every input row, output columns.
    const std::size_t rowFloats = 4 * static_cast<std::size_t>(width);
    std::vector<float> rows(rowFloats * static_cast<std::size_t>(srcH));
    for (int y = 0; y < srcH; ++y) {
        const std::uint8_t* in = image.data() + static_cast<std::size_t>(y) * image.rowBytes();
        float* out = &rows[rowFloats * static_cast<std::size_t>(y)];
        for (int x = 0; x < width; ++x) {
            const auto i = static_cast<std::size_t>(x);
            const float* w = &across.weights[across.offset[i]];
            const std::uint8_t* p = in + 4 * static_cast<std::size_t>(across.first[i]);
            float r = 0, g = 0, b = 0, a = 0;
            for (int k = 0; k < across.count[i]; ++k, p += 4) {
                r += w[k] * p[0];
                g += w[k] * p[1];
                b += w[k] * p[2];
                a += w[k] * p[3];
            }
            out[4 * i] = r, out[4 * i + 1] = g, out[4 * i + 2] = b, out[4 * i + 3] = a;
        }
    }
    // Then columns, rounding to bytes.
    ImageRGBA8 result(width, height);
    std::vector<float> acc(rowFloats);
    for (int y = 0; y < height; ++y) {
        const auto i = static_cast<std::size_t>(y);
        std::fill(acc.begin(), acc.end(), 0.0f);
        const float* w = &down.weights[down.offset[i]];
        for (int k = 0; k < down.count[i]; ++k) {
            const float* row = &rows[rowFloats * static_cast<std::size_t>(down.first[i] + k)];
            for (std::size_t c = 0; c < rowFloats; ++c) acc[c] += w[k] * row[c];
        }
        std::uint8_t* out = result.data() + i * result.rowBytes();
        for (std::size_t c = 0; c < rowFloats; ++c)
            // Clamped to 0..255 first, so + 0.5 rounds half up; lround would slow this inner loop.
            // NOLINTNEXTLINE(bugprone-incorrect-roundings)
            out[c] = static_cast<std::uint8_t>(std::clamp(acc[c], 0.0f, 255.0f) + 0.5f);
    }
    return result;
}

}  // namespace cgem::sheet
