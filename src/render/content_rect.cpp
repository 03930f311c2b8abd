#include "render/content_rect.hpp"

#include "render/projection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace cgem::render {

PixelRect contentRect(const std::vector<Vertex>& vertices, const glm::mat4& clipFromWorld, int width, int height,
                      int margin) {
    if (vertices.empty()) return {};
    const PixelRect whole{0, 0, width, height};
    // In double, so the bound cannot be narrower than what GL computes in
    // float by more than the margin covers.
    const glm::dmat4 m(clipFromWorld);
    double lowX = std::numeric_limits<double>::infinity(), lowY = lowX, highX = -lowX, highY = -lowX;
    for (const Vertex& v : vertices) {
        const glm::dvec4 c = m * glm::dvec4(glm::dvec3(v.position), 1.0);
        // Near, at or behind the eye plane a vertex's projection says little
        // or nothing about where its clipped triangles land (at the eye, float
        // rounding decides its direction).
        if (!(c.w >= 0.5 * kNearPlane)) return whole;
        const double x = c.x / c.w, y = c.y / c.w;
        lowX = std::min(lowX, x);
        highX = std::max(highX, x);
        lowY = std::min(lowY, y);
        highY = std::max(highY, y);
    }
    if (!std::isfinite(lowX + highX + lowY + highY)) return whole;
    // Normalized device coordinates to pixels, clamped before converting so a
    // vertex far off screen cannot overflow an int.
    auto pixel = [](double ndc, int size, double shift) {
        const double p = (ndc + 1.0) * 0.5 * size + shift;
        return static_cast<int>(std::clamp(p, 0.0, static_cast<double>(size)));
    };
    PixelRect r{pixel(lowX, width, -margin), pixel(lowY, height, -margin), pixel(highX, width, margin + 1.0),
                pixel(highY, height, margin + 1.0)};
    if (r.empty()) return {};
    return r;
}

void fillOutside(ImageRGBA8& image, const PixelRect& keep, Rgba8 colour) {
    const int w = image.width(), h = image.height();
    const std::uint8_t pixel[4] = {colour.r, colour.g, colour.b, colour.a};
    // One pixel, then copies of what is filled so far, doubling: memcpy's
    // speed without type punning.
    auto fill = [&](int y, int from, int to) {
        if (to <= from) return;
        std::uint8_t* start =
            image.data() + static_cast<std::size_t>(y) * image.rowBytes() + 4 * static_cast<std::size_t>(from);
        const std::size_t total = 4 * static_cast<std::size_t>(to - from);
        std::memcpy(start, pixel, 4);
        for (std::size_t done = 4; done < total;) {
            const std::size_t n = std::min(done, total - done);
            std::memcpy(start + done, start, n);
            done += n;
        }
    };
    for (int y = 0; y < h; ++y) {
        if (keep.empty() || y < keep.y0 || y >= keep.y1) {
            fill(y, 0, w);
        } else {
            fill(y, 0, std::clamp(keep.x0, 0, w));
            fill(y, std::clamp(keep.x1, 0, w), w);
        }
    }
}

}  // namespace cgem::render
