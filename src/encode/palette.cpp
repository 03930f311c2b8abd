#include "encode/palette.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <new>
#include <stdexcept>

namespace cgem::encode {

namespace {

constexpr std::size_t kColours = std::size_t{1} << 24;
constexpr int kPlanCacheBits = 18;
constexpr std::size_t kPlanCacheSize = std::size_t{1} << kPlanCacheBits;

int channel(PackedRgb c, std::size_t i) { return static_cast<int>((c >> (16 - 8 * i)) & 0xFF); }

PackedRgb pack(int r, int g, int b) {
    return static_cast<PackedRgb>(r) << 16 | static_cast<PackedRgb>(g) << 8 | static_cast<PackedRgb>(b);
}

struct Entry {
    PackedRgb colour;
    std::uint32_t count;
};

// A run of entries [begin, end) and its weighted statistics.
struct Box {
    std::size_t begin = 0;
    std::size_t end = 0;
    std::uint64_t weight = 0;
    std::array<std::uint64_t, 3> sum{};  // sum of count * channel
    double error = 0;  // total squared distance to the mean
    std::size_t axis = 0;  // channel with the largest error

    PackedRgb mean() const {
        std::array<int, 3> m{};
        for (std::size_t i = 0; i < 3; ++i) m[i] = static_cast<int>((sum[i] + weight / 2) / weight);
        return pack(m[0], m[1], m[2]);
    }
};

Box makeBox(const std::vector<Entry>& entries, std::size_t begin, std::size_t end) {
    Box box;
    box.begin = begin;
    box.end = end;
    std::array<std::uint64_t, 3> squares{};
    for (std::size_t k = begin; k < end; ++k) {
        const Entry& e = entries[k];
        box.weight += e.count;
        for (std::size_t i = 0; i < 3; ++i) {
            const std::uint64_t v = static_cast<std::uint64_t>(channel(e.colour, i));
            box.sum[i] += e.count * v;
            squares[i] += e.count * v * v;
        }
    }
    double best = -1;
    for (std::size_t i = 0; i < 3; ++i) {
        const double s = static_cast<double>(box.sum[i]);
        const double err = static_cast<double>(squares[i]) - s * s / static_cast<double>(box.weight);
        box.error += err;
        if (err > best) {
            best = err;
            box.axis = i;
        }
    }
    return box;
}

// The classic 8x8 ordered-dither matrix, values 0..63.
constexpr std::uint8_t kBayer[8][8] = {
    {0, 32, 8, 40, 2, 34, 10, 42},    {48, 16, 56, 24, 50, 18, 58, 26}, {12, 44, 4, 36, 14, 46, 6, 38},
    {60, 28, 52, 20, 62, 30, 54, 22}, {3, 35, 11, 43, 1, 33, 9, 41},    {51, 19, 59, 27, 49, 17, 57, 25},
    {15, 47, 7, 39, 13, 45, 5, 37},   {63, 31, 55, 23, 61, 29, 53, 21},
};

template <class T>
detail::ColourTable<T> zeroedColourTable() {
    detail::ColourTable<T> table(static_cast<T*>(std::calloc(kColours, sizeof(T))));
    if (!table) throw std::bad_alloc();
    return table;
}

}  // namespace

PaletteBuilder::PaletteBuilder() : counts_(zeroedColourTable<std::uint32_t>()) {}

void PaletteBuilder::add(const std::uint8_t* rgb24, std::size_t pixels) {
    for (std::size_t i = 0; i < pixels; ++i, rgb24 += 3) {
        const PackedRgb c = pack(rgb24[0], rgb24[1], rgb24[2]);
        std::uint32_t& n = counts_[c];
        if (n == 0) seen_.push_back(c);
        if (n != UINT32_MAX) ++n;  // saturates; the weights only need to be roughly right there
    }
}

std::vector<PackedRgb> PaletteBuilder::build(std::size_t maxColours) const {
    if (maxColours == 0) throw std::invalid_argument("PaletteBuilder::build: maxColours must be positive");
    std::vector<PackedRgb> colours = seen_;
    std::sort(colours.begin(), colours.end());  // independent of the order of appearance
    std::vector<Entry> entries;
    entries.reserve(colours.size());
    for (const PackedRgb c : colours) entries.push_back({c, counts_[c]});
    std::vector<PackedRgb> palette;
    if (entries.size() <= maxColours) {
        for (const Entry& e : entries) palette.push_back(e.colour);
        return palette;
    }

    std::vector<Box> boxes{makeBox(entries, 0, entries.size())};
    while (boxes.size() < maxColours) {
        // The box with the largest error (the first on ties) is split next.
        std::size_t pick = boxes.size();
        for (std::size_t b = 0; b < boxes.size(); ++b)
            if (boxes[b].end - boxes[b].begin > 1 && boxes[b].error > 0 &&
                (pick == boxes.size() || boxes[b].error > boxes[pick].error))
                pick = b;
        if (pick == boxes.size()) break;
        const Box box = boxes[pick];
        const std::size_t axis = box.axis;
        // A strict total order (axis, then the whole colour): the same split every run.
        std::sort(entries.begin() + static_cast<std::ptrdiff_t>(box.begin),
                  entries.begin() + static_cast<std::ptrdiff_t>(box.end), [axis](const Entry& a, const Entry& b) {
                      const int ca = channel(a.colour, axis), cb = channel(b.colour, axis);
                      return ca != cb ? ca < cb : a.colour < b.colour;
                  });
        std::uint64_t running = 0;
        std::size_t mid = box.begin;
        while (mid < box.end - 1) {
            running += entries[mid].count;
            ++mid;
            if (2 * running >= box.weight) break;
        }
        boxes[pick] = makeBox(entries, box.begin, mid);
        boxes.push_back(makeBox(entries, mid, box.end));
    }
    for (const Box& b : boxes) palette.push_back(b.mean());
    return palette;
}

PaletteMapper::PaletteMapper(std::vector<PackedRgb> palette) : palette_(std::move(palette)), cache_(kPlanCacheSize, 0) {
    if (palette_.empty() || palette_.size() > 256)
        throw std::invalid_argument("PaletteMapper: a palette has 1..256 colours");
    for (std::size_t i = 0; i < palette_.size(); ++i)
        byGreen_.push_back(
            {{channel(palette_[i], 0), channel(palette_[i], 1), channel(palette_[i], 2)}, static_cast<int>(i)});
    std::sort(byGreen_.begin(), byGreen_.end(), [](const detail::PaletteEntry& a, const detail::PaletteEntry& b) {
        return a.c[1] != b.c[1] ? a.c[1] < b.c[1] : a.index < b.index;
    });
}

PaletteMapper::Plan PaletteMapper::plan(PackedRgb colour) {
    // The plan packs as 1 << 24 | level << 16 | second << 8 | first (never 0).
    std::uint64_t& slot = cache_[(colour * 2654435761u) >> (32 - kPlanCacheBits)];
    if (slot == 0 || static_cast<PackedRgb>(slot >> 32) != colour) {
        const Plan p = computePlan(colour);
        slot = std::uint64_t{colour} << 32 | std::uint64_t{1} << 24 | std::uint64_t{p.level} << 16 |
               std::uint64_t{p.second} << 8 | p.first;
    }
    return {static_cast<std::uint8_t>(slot), static_cast<std::uint8_t>(slot >> 8),
            static_cast<std::uint8_t>(slot >> 16)};
}

namespace {

// Visits byGreen_ outwards from green value g, nearest green first, while
// keepGoing(green distance) holds on a side; visit(entry) for each.
template <class KeepGoing, class Visit>
void searchByGreen(const std::vector<detail::PaletteEntry>& byGreen, int g, KeepGoing keepGoing, Visit visit) {
    auto hi = std::lower_bound(byGreen.begin(), byGreen.end(), g,
                               [](const detail::PaletteEntry& e, int value) { return e.c[1] < value; });
    auto lo = hi;
    bool up = hi != byGreen.end(), down = lo != byGreen.begin();
    while (up || down) {
        if (up) {
            if (keepGoing(hi->c[1] - g)) {
                visit(*hi);
                up = ++hi != byGreen.end();
            } else {
                up = false;
            }
        }
        if (down) {
            if (keepGoing(g - (lo - 1)->c[1])) {
                --lo;
                visit(*lo);
                down = lo != byGreen.begin();
            } else {
                down = false;
            }
        }
    }
}

}  // namespace

PaletteMapper::Plan PaletteMapper::computePlan(PackedRgb colour) const {
    const int c[3] = {channel(colour, 0), channel(colour, 1), channel(colour, 2)};

    // Nearest entry, lowest index on ties (so the search order does not matter).
    const detail::PaletteEntry* first = nullptr;
    int bestDistance = INT32_MAX;
    searchByGreen(
        byGreen_, c[1], [&](int dg) { return dg * dg <= bestDistance; },
        [&](const detail::PaletteEntry& p) {
            int d = 0;
            for (int k = 0; k < 3; ++k) d += (p.c[k] - c[k]) * (p.c[k] - c[k]);
            if (d < bestDistance || (d == bestDistance && p.index < first->index)) {
                bestDistance = d;
                first = &p;
            }
        });
    Plan plan{static_cast<std::uint8_t>(first->index), static_cast<std::uint8_t>(first->index), 0};
    if (bestDistance == 0) return plan;

    // The partner whose mix with `first` comes closest: for each candidate,
    // the best t along the segment (in 64ths, as the dither can show it) and
    // the squared distance left, in units of 1/64^2; plus a penalty for
    // mixing colours far apart, where the pattern shows: Yliluoma's
    // f |p1 - p0|^2 (|t - 1/2| + 1/2), with f = 0.03 rather than his 0.1 so
    // that gradients between neighbouring palette colours are dithered
    // across most of each step. All times 100, to stay in integers. The
    // penalty alone is at least 6144 |p1 - p0|^2, which bounds the search.
    int e[3];
    for (int k = 0; k < 3; ++k) e[k] = c[k] - first->c[k];
    std::int64_t bestCost = std::int64_t{bestDistance} * 64 * 64 * 100;  // t = 0: first alone
    int bestIndex = -1;
    searchByGreen(
        byGreen_, first->c[1], [&](int dg) { return std::int64_t{6144} * dg * dg <= bestCost; },
        [&](const detail::PaletteEntry& p) {
            if (&p == first) return;
            int dd = 0, dot = 0, d[3];
            for (int k = 0; k < 3; ++k) {
                d[k] = p.c[k] - first->c[k];
                dd += d[k] * d[k];
                dot += e[k] * d[k];
            }
            if (dot <= 0) return;
            const int level = std::min(64, (128 * dot / dd + 1) / 2);  // round(64 t), t in (0, 1]
            if (level == 0) return;
            std::int64_t residual = 0;
            for (int k = 0; k < 3; ++k) {
                const std::int64_t r = std::int64_t{64} * e[k] - std::int64_t{level} * d[k];
                residual += r * r;
            }
            const std::int64_t cost = 100 * residual + std::int64_t{3} * dd * 64 * (std::abs(level - 32) + 32);
            if (cost < bestCost || (cost == bestCost && bestIndex >= 0 && p.index < bestIndex)) {
                bestCost = cost;
                bestIndex = p.index;
                plan.second = static_cast<std::uint8_t>(p.index);
                plan.level = static_cast<std::uint8_t>(level);
            }
        });
    return plan;
}

void PaletteMapper::map(const std::uint8_t* rgb24, int width, int height, std::uint8_t* out, std::ptrdiff_t outStride) {
    PackedRgb last = 0xFFFFFFFF;  // no colour: the first pixel looks up
    Plan p;
    for (int y = 0; y < height; ++y) {
        std::uint8_t* row = out + y * outStride;
        for (int x = 0; x < width; ++x, rgb24 += 3) {
            const PackedRgb c = pack(rgb24[0], rgb24[1], rgb24[2]);
            if (c != last) {  // runs of one colour (flat areas) look up once
                p = plan(c);
                last = c;
            }
            row[x] = kBayer[y & 7][x & 7] < p.level ? p.second : p.first;
        }
    }
}

}  // namespace cgem::encode
