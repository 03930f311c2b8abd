#pragma once
// Vector quantization for Cinepak: k-means over 6-component points in integer
// arithmetic, so the same frames give the same codebooks on every CPU (and in
// the AVX2 clone and the baseline one alike).
//
// A point describes a 2x2 block of pixels as Cinepak codes it: four
// luminances and one chroma pair (see cinepak_colour.hpp for the space). The
// distance is weighted so that it is the block's RGB squared error, times 168,
// as the decoder's colour conversion makes it (before clipping and rounding).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace cgem::encode::cinepak {

inline constexpr int kDims = 6;
// S0..S3 (r+g+b of each pixel), then the two chroma sums.
using Point = std::array<std::int16_t, kDims>;
inline constexpr std::array<std::int32_t, kDims> kWeights = {56, 56, 56, 56, 3, 1};

inline std::int32_t distance(const Point& a, const Point& b) {
    std::int32_t d = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const std::int32_t e = a[i] - b[i];
        d += kWeights[i] * e * e;
    }
    return d;
}

// Codebook vectors, one array per component, so the nearest-entry search runs
// across entries in SIMD lanes.
class CodebookSearch {
public:
    explicit CodebookSearch(const std::vector<Point>& entries);
    int size() const { return size_; }
    // The index of the nearest entry (the first of equals); size() must be > 0.
    int nearest(const Point& p) const;

private:
    int size_ = 0;
    alignas(32) std::array<std::array<std::int32_t, 256>, kDims> c_{};
};

struct TrainingPoint {
    Point v{};
    std::uint32_t weight = 1;  // how many blocks this point stands for
};

// At most `size` (<= 256) centroids for the points: the distinct points
// themselves when there are no more than that, else k-means (Lloyd) from an
// evenly spread start, `iterations` rounds at most, on at most 8192 of the
// distinct points (an even sample of them). Deterministic. Reorders
// `points` (merges equal ones).
std::vector<Point> trainCodebook(std::vector<TrainingPoint>& points, int size, int iterations);

}  // namespace cgem::encode::cinepak
