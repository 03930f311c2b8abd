#pragma once
// An 8-bit RGBA image in memory: the one currency between the renderer, the
// encoders and the still writers. Rows run top to bottom (row 0 is the top of
// the picture), 4 bytes per pixel, no padding between rows.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace cgem {

struct Rgba8 {
    std::uint8_t r = 0, g = 0, b = 0, a = 0;
    friend bool operator==(const Rgba8&, const Rgba8&) = default;
};

// Pixels x0 <= x < x1, y0 <= y < y1 of a picture (y = 0 the top row).
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    int width() const { return x1 - x0; }
    int height() const { return y1 - y0; }
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    friend bool operator==(const PixelRect&, const PixelRect&) = default;
};

class ImageRGBA8 {
public:
    ImageRGBA8() = default;
    ImageRGBA8(int width, int height)
        : width_(width),
          height_(height),
          pixels_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0) {}

    int width() const { return width_; }
    int height() const { return height_; }
    std::size_t rowBytes() const { return static_cast<std::size_t>(width_) * 4; }

    std::uint8_t* data() { return pixels_.data(); }
    const std::uint8_t* data() const { return pixels_.data(); }
    std::size_t sizeBytes() const { return pixels_.size(); }

    // (x, y) with y = 0 at the top row.
    Rgba8 at(int x, int y) const {
        const std::uint8_t* p = &pixels_[offset(x, y)];
        return {p[0], p[1], p[2], p[3]};
    }
    void set(int x, int y, Rgba8 c) {
        std::uint8_t* p = &pixels_[offset(x, y)];
        p[0] = c.r;
        p[1] = c.g;
        p[2] = c.b;
        p[3] = c.a;
    }

    friend bool operator==(const ImageRGBA8&, const ImageRGBA8&) = default;

private:
    std::size_t offset(int x, int y) const {
        return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)) * 4;
    }
    int width_ = 0;
    int height_ = 0;
    std::vector<std::uint8_t> pixels_;
};

}  // namespace cgem
