#include "encode/cinepak/codebook.hpp"

#include "core/cpu_dispatch.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <numeric>

namespace cgem::encode::cinepak {

CodebookSearch::CodebookSearch(const std::vector<Point>& entries) : size_(static_cast<int>(entries.size())) {
    for (std::size_t j = 0; j < entries.size(); ++j)
        for (std::size_t i = 0; i < c_.size(); ++i) c_[i][j] = entries[j][i];
}

namespace {

// Distances to every entry, written so the compiler runs them 8 lanes wide.
CGEM_AVX2_CLONES void distancesTo(const std::array<std::array<std::int32_t, 256>, kDims>& c, const Point& p,
                                  std::size_t count, std::int32_t* out) {
    const std::int32_t p0 = p[0], p1 = p[1], p2 = p[2], p3 = p[3], p4 = p[4], p5 = p[5];
    for (std::size_t j = 0; j < count; ++j) {
        const std::int32_t e0 = p0 - c[0][j], e1 = p1 - c[1][j], e2 = p2 - c[2][j], e3 = p3 - c[3][j];
        const std::int32_t e4 = p4 - c[4][j], e5 = p5 - c[5][j];
        out[j] = kWeights[0] * (e0 * e0 + e1 * e1 + e2 * e2 + e3 * e3) + kWeights[4] * e4 * e4 + kWeights[5] * e5 * e5;
    }
}

}  // namespace

int CodebookSearch::nearest(const Point& p) const {
    alignas(32) std::int32_t d[256];
    distancesTo(c_, p, static_cast<std::size_t>(size_), d);
    int best = 0;
    for (int j = 1; j < size_; ++j)
        if (d[j] < d[best]) best = j;
    return best;
}

namespace {

constexpr std::size_t kMaxTrainingPoints = 8192;

bool lexLess(const Point& a, const Point& b) { return a < b; }

// Equal points become one with their weights summed.
void mergeEqual(std::vector<TrainingPoint>& points) {
    std::sort(points.begin(), points.end(),
              [](const TrainingPoint& a, const TrainingPoint& b) { return lexLess(a.v, b.v); });
    std::size_t out = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (out > 0 && points[out - 1].v == points[i].v)
            points[out - 1].weight += points[i].weight;
        else
            points[out++] = points[i];
    }
    points.resize(out);
}

std::int32_t brightness(const Point& p) { return p[0] + p[1] + p[2] + p[3]; }

}  // namespace

std::vector<Point> trainCodebook(std::vector<TrainingPoint>& points, int size, int iterations) {
    mergeEqual(points);
    // Lloyd rounds cost points x entries: beyond kMaxTrainingPoints distinct
    // points (busy strips, noise), train on an even sample of them.
    if (points.size() > kMaxTrainingPoints) {
        std::vector<TrainingPoint> sample(kMaxTrainingPoints);
        for (std::size_t i = 0; i < kMaxTrainingPoints; ++i) sample[i] = points[i * points.size() / kMaxTrainingPoints];
        points.swap(sample);
    }
    const std::size_t n = points.size();
    const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(size), n);
    std::vector<Point> centroids;
    if (n <= k) {
        for (const TrainingPoint& p : points) centroids.push_back(p.v);
        return centroids;
    }
    // Start: distinct points evenly spread along brightness (then by their
    // order), so the start covers the range of what the block holds rather
    // than piling up where most blocks are (a flat background).
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        return brightness(points[a].v) < brightness(points[b].v);
    });
    centroids.resize(k);
    for (std::size_t j = 0; j < k; ++j) centroids[j] = points[order[(j * n + n / 2) / k]].v;

    std::vector<int> assigned(n, -1);
    std::vector<std::int64_t> errors(n);
    for (int round = 0; round < iterations; ++round) {
        const CodebookSearch search(centroids);
        std::size_t changed = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const int j = search.nearest(points[i].v);
            if (j != assigned[i]) ++changed;
            assigned[i] = j;
            errors[i] = static_cast<std::int64_t>(distance(points[i].v, centroids[static_cast<std::size_t>(j)])) *
                        points[i].weight;
        }
        if (changed == 0) break;
        // New centroids: weighted means, rounded to nearest.
        std::vector<std::array<std::int64_t, kDims>> sum(k, std::array<std::int64_t, kDims>{});
        std::vector<std::int64_t> weight(k, 0);
        for (std::size_t i = 0; i < n; ++i) {
            const auto j = static_cast<std::size_t>(assigned[i]);
            for (std::size_t d = 0; d < sum[j].size(); ++d)
                sum[j][d] += static_cast<std::int64_t>(points[i].v[d]) * points[i].weight;
            weight[j] += points[i].weight;
        }
        // An empty cell takes the point the codebook serves worst (largest
        // weighted error), one per empty cell, in a fixed order.
        std::vector<std::uint32_t> worst;
        for (std::size_t j = 0; j < k; ++j) {
            if (weight[j] > 0) {
                for (std::size_t d = 0; d < sum[j].size(); ++d) {
                    const std::int64_t w = weight[j], s = sum[j][d];
                    centroids[j][d] = static_cast<std::int16_t>(s >= 0 ? (s + w / 2) / w : -((-s + w / 2) / w));
                }
                continue;
            }
            if (worst.empty()) {
                worst.resize(n);
                std::iota(worst.begin(), worst.end(), 0u);
                std::stable_sort(worst.begin(), worst.end(),
                                 [&](std::uint32_t a, std::uint32_t b) { return errors[a] > errors[b]; });
                std::reverse(worst.begin(), worst.end());  // pop from the back
            }
            const std::uint32_t i = worst.back();
            worst.pop_back();
            centroids[j] = points[i].v;
            errors[i] = 0;
        }
    }
    return centroids;
}

}  // namespace cgem::encode::cinepak
