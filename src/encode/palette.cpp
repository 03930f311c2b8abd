#include "encode/palette.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace cgem::encode {

namespace {

constexpr std::size_t kColours = std::size_t{1} << 24;

int channel(PackedRgb c, int i) {
    return static_cast<int>((c >> (16 - 8 * i)) & 0xFF);
}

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
    double error = 0;                    // total squared distance to the mean
    int axis = 0;                        // channel with the largest error

    PackedRgb mean() const {
        std::array<int, 3> m{};
        for (int i = 0; i < 3; ++i) m[i] = static_cast<int>((sum[i] + weight / 2) / weight);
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
        for (int i = 0; i < 3; ++i) {
            const std::uint64_t v = static_cast<std::uint64_t>(channel(e.colour, i));
            box.sum[i] += e.count * v;
            squares[i] += e.count * v * v;
        }
    }
    double best = -1;
    for (int i = 0; i < 3; ++i) {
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
    {0, 32, 8, 40, 2, 34, 10, 42},   {48, 16, 56, 24, 50, 18, 58, 26}, {12, 44, 4, 36, 14, 46, 6, 38},
    {60, 28, 52, 20, 62, 30, 54, 22}, {3, 35, 11, 43, 1, 33, 9, 41},   {51, 19, 59, 27, 49, 17, 57, 25},
    {15, 47, 7, 39, 13, 45, 5, 37},  {63, 31, 55, 23, 61, 29, 53, 21},
};

}  // namespace

PaletteBuilder::PaletteBuilder() : counts_(kColours, 0) {}

void PaletteBuilder::add(const std::uint8_t* rgb24, std::size_t pixels) {
    for (std::size_t i = 0; i < pixels; ++i, rgb24 += 3) {
        std::uint32_t& n = counts_[pack(rgb24[0], rgb24[1], rgb24[2])];
        if (n != UINT32_MAX) ++n;  // saturates; the weights only need to be roughly right there
    }
}

std::vector<PackedRgb> PaletteBuilder::build(std::size_t maxColours) const {
    if (maxColours == 0) throw std::invalid_argument("PaletteBuilder::build: maxColours must be positive");
    std::vector<Entry> entries;
    for (std::size_t c = 0; c < kColours; ++c)
        if (counts_[c]) entries.push_back({static_cast<PackedRgb>(c), counts_[c]});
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
        const int axis = box.axis;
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

PaletteMapper::PaletteMapper(std::vector<PackedRgb> palette)
    : palette_(std::move(palette)), cache_(kColours, 0), known_(kColours / 8, 0) {
    if (palette_.empty() || palette_.size() > 256)
        throw std::invalid_argument("PaletteMapper: a palette has 1..256 colours");
}

std::uint8_t PaletteMapper::nearest(PackedRgb colour) {
    std::uint8_t& bits = known_[colour >> 3];
    const std::uint8_t bit = static_cast<std::uint8_t>(1u << (colour & 7));
    if (bits & bit) return cache_[colour];
    const int r = channel(colour, 0), g = channel(colour, 1), b = channel(colour, 2);
    int best = 0;
    int bestDistance = INT32_MAX;
    for (std::size_t i = 0; i < palette_.size(); ++i) {
        const int dr = channel(palette_[i], 0) - r, dg = channel(palette_[i], 1) - g, db = channel(palette_[i], 2) - b;
        const int d = dr * dr + dg * dg + db * db;
        if (d < bestDistance) {
            bestDistance = d;
            best = static_cast<int>(i);
        }
    }
    cache_[colour] = static_cast<std::uint8_t>(best);
    bits = static_cast<std::uint8_t>(bits | bit);
    return static_cast<std::uint8_t>(best);
}

void PaletteMapper::map(const std::uint8_t* rgb24, int width, int height, std::uint8_t* out, std::ptrdiff_t outStride) {
    for (int y = 0; y < height; ++y) {
        std::uint8_t* row = out + y * outStride;
        for (int x = 0; x < width; ++x, rgb24 += 3) {
            const PackedRgb c = pack(rgb24[0], rgb24[1], rgb24[2]);
            const std::uint8_t i0 = nearest(c);
            const PackedRgb p0 = palette_[i0];
            std::array<int, 3> e{};
            for (int k = 0; k < 3; ++k) e[k] = channel(c, k) - channel(p0, k);
            std::uint8_t pickIndex = i0;
            if (e[0] != 0 || e[1] != 0 || e[2] != 0) {
                // The colour on the far side of c from p0...
                std::array<int, 3> far{};
                for (int k = 0; k < 3; ++k) far[k] = std::clamp(channel(c, k) + e[k], 0, 255);
                const std::uint8_t i1 = nearest(pack(far[0], far[1], far[2]));
                if (i1 != i0) {
                    // ...is used where the threshold falls below t, c's
                    // position from p0 (0) to p1 (1); t <= 1/2 since p0 is nearest.
                    const PackedRgb p1 = palette_[i1];
                    int dd = 0, dot = 0;
                    for (int k = 0; k < 3; ++k) {
                        const int d = channel(p1, k) - channel(p0, k);
                        dd += d * d;
                        dot += e[k] * d;
                    }
                    // (threshold + 0.5) / 64 < dot / dd, in integers.
                    const int threshold = kBayer[y & 7][x & 7];
                    if (dot > 0 && static_cast<std::int64_t>(2 * threshold + 1) * dd < std::int64_t{128} * dot)
                        pickIndex = i1;
                }
            }
            row[x] = pickIndex;
        }
    }
}

}  // namespace cgem::encode
