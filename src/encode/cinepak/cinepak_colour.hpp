#pragma once
// Cinepak's colour space, as its decoders define it: a codebook entry holds
// four luminances y0..y3 and one signed chroma pair (u, v), and pixel k of
// the entry decodes to
//     r = y_k + 2v,   g = y_k - u/2 - v,   b = y_k + 2u    (u/2 truncated, each clipped to 0..255).
//
// Encoding works in coordinates where that decoder's squared RGB error
// separates. With t_k = (r+g+b)/3 of a decoded pixel, a 2x2 block's error is
//     3 sum_k dt_k^2 + 14 du^2 + (56/3) dv^2
// (the chroma directions (-1,-2,3)/2 and (5,-4,-1)/3 are orthogonal to grey
// and to each other). The integer point S_k = r+g+b, Un = sum_k (-r-2g+3b),
// Vn = sum_k (5r-4g-b) makes u = Un/28, v = Vn/56, and 168 times the error
//     56 sum_k dS_k^2 + 3 dUn^2 + dVn^2
// which is codebook.hpp's distance.
#include "encode/cinepak/codebook.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace cgem::encode::cinepak {

struct Entry {
    std::array<std::uint8_t, 4> y{};
    std::int8_t u = 0, v = 0;
};

// The four RGB pixels an entry decodes to.
using DecodedEntry = std::array<std::array<std::uint8_t, 3>, 4>;

inline std::uint8_t clipByte(int v) { return static_cast<std::uint8_t>(std::clamp(v, 0, 255)); }

inline DecodedEntry decode(const Entry& e) {
    DecodedEntry d{};
    // NOLINTNEXTLINE(bugprone-signed-char-misuse): Cinepak's chroma is signed
    const int u = e.u, v = e.v;
    for (int k = 0; k < 4; ++k) {
        const int y = e.y[static_cast<std::size_t>(k)];
        d[static_cast<std::size_t>(k)] = {clipByte(y + 2 * v), clipByte(y - u / 2 - v), clipByte(y + 2 * u)};
    }
    return d;
}

// The point of four RGB pixels (in entry order: top-left, top-right,
// bottom-left, bottom-right).
inline Point pointOf(const std::array<const std::uint8_t*, 4>& rgb) {
    Point p{};
    int un = 0, vn = 0;
    for (int k = 0; k < 4; ++k) {
        const int r = rgb[static_cast<std::size_t>(k)][0], g = rgb[static_cast<std::size_t>(k)][1],
                  b = rgb[static_cast<std::size_t>(k)][2];
        p[static_cast<std::size_t>(k)] = static_cast<std::int16_t>(r + g + b);
        un += -r - 2 * g + 3 * b;
        vn += 5 * r - 4 * g - b;
    }
    p[4] = static_cast<std::int16_t>(un);
    p[5] = static_cast<std::int16_t>(vn);
    return p;
}

inline Point pointOf(const DecodedEntry& d) { return pointOf({d[0].data(), d[1].data(), d[2].data(), d[3].data()}); }

// The entry nearest a point (a centroid), as the decoder will see it.
inline Entry quantize(const Point& p) {
    Entry e;
    const int u = std::clamp(static_cast<int>(std::lround(p[4] / 28.0)), -128, 127);
    const int v = std::clamp(static_cast<int>(std::lround(p[5] / 56.0)), -128, 127);
    e.u = static_cast<std::int8_t>(u);
    e.v = static_cast<std::int8_t>(v);
    // Decoded grey level t = y + (2v + (-u/2 - v) + 2u)/3; pick y so t = S/3.
    const int chromaShift = 2 * v + (-(u / 2) - v) + 2 * u;  // = 3 (t - y)
    for (int k = 0; k < 4; ++k) {
        const int s = p[static_cast<std::size_t>(k)];
        // y = round((s - chromaShift) / 3), in integers (floor of (2x+3)/6).
        const int num = s - chromaShift;
        const int y = num >= 0 ? (2 * num + 3) / 6 : -((-2 * num + 3) / 6);
        e.y[static_cast<std::size_t>(k)] = clipByte(y);
    }
    return e;
}

}  // namespace cgem::encode::cinepak
