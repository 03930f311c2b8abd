#include "render/end_on_marks.hpp"

#include "render/mesh_builder.hpp"
#include "render/projection.hpp"

#include <algorithm>
#include <cmath>

namespace cgem::render {

namespace {

constexpr double kDegPerRad = 57.29577951308232;

double clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

// Distance from p to the segment a-b.
double toSegment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
    const glm::dvec2 ab = b - a;
    const double u = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
    return glm::length(p - (a + u * ab));
}

}  // namespace

std::vector<EndOnMark> endOnMarks(const DrawList& frame, int width, int height) {
    std::vector<EndOnMark> out;
    const double scale = height / 720.0;
    for (std::size_t i = 0; i < frame.primitives.size(); ++i) {
        const auto* a = std::get_if<ArrowPrim>(&frame.primitives[i]);
        if (!a || !a->markEndOn || a->material.opacity <= 0) continue;
        const glm::dvec3 d = a->to - a->from;
        const double length = glm::length(d);
        if (!(length > 1e-9)) continue;
        const glm::dvec3 sight = a->to - frame.camera.eye;
        if (!(glm::length(sight) > 1e-9)) continue;
        const double cosine = glm::dot(d / length, glm::normalize(sight));
        const double deg = std::acos(std::min(1.0, std::abs(cosine))) * kDegPerRad;
        const double fade = clamp01((kEndOnFadeStartDeg - deg) / (kEndOnFadeStartDeg - kEndOnFullDeg));
        if (fade <= 0) continue;
        const ScreenPoint tip = projectToScreen(frame.camera, a->to, width, height);
        if (!tip.visible) continue;
        // As wide as the arrow's head looks from here, and never smaller than
        // a letter's stroke can show.
        glm::dvec3 side = glm::cross(glm::normalize(sight), glm::dvec3(0, 0, 1));
        if (glm::length(side) < 1e-6) side = glm::cross(glm::normalize(sight), glm::dvec3(1, 0, 0));
        const double head = MeshBuilder::kHeadRadiusPerShaft * a->shaftRadius;
        const ScreenPoint edge = projectToScreen(frame.camera, a->to + head * glm::normalize(side), width, height);
        const double headPx = edge.visible ? glm::length(edge.px - tip.px) : 0;
        const double radius = std::max(1.5 * headPx, 10.0 * scale);
        out.push_back({tip.px, radius, cosine < 0, a->material.color, a->material.opacity * fade, i});
    }
    return out;
}

void drawEndOnMark(ImageRGBA8& image, const EndOnMark& m, Color background) {
    const double r = m.radiusPx;
    const double stroke = std::max(1.5, 0.15 * r);
    const double ringMid = r - stroke / 2;
    const double dotR = 0.3 * r;
    const double arm = 0.62 * r / std::sqrt(2.0);
    const glm::dvec2 c = m.center;
    const int x0 = std::max(0, static_cast<int>(std::floor(c.x - r - 1)));
    const int x1 = std::min(image.width() - 1, static_cast<int>(std::ceil(c.x + r + 1)));
    const int y0 = std::max(0, static_cast<int>(std::floor(c.y - r - 1)));
    const int y1 = std::min(image.height() - 1, static_cast<int>(std::ceil(c.y + r + 1)));
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const glm::dvec2 p{x + 0.5, y + 0.5};
            const double d = glm::length(p - c);
            const double fill = clamp01(r - d + 0.5);
            if (fill <= 0) continue;
            double ink = clamp01(stroke / 2 - std::abs(d - ringMid) + 0.5);
            if (m.towardViewer) {
                ink = std::max(ink, clamp01(dotR - d + 0.5));
            } else {
                const double cross = std::min(toSegment(p, c + glm::dvec2(-arm, -arm), c + glm::dvec2(arm, arm)),
                                              toSegment(p, c + glm::dvec2(-arm, arm), c + glm::dvec2(arm, -arm)));
                ink = std::max(ink, clamp01(stroke / 2 - cross + 0.5));
            }
            Rgba8 px = blendOver(image.at(x, y), background, fill * m.opacity);
            image.set(x, y, blendOver(px, m.color, ink * m.opacity));
        }
}

}  // namespace cgem::render
