#include "render/screen_strokes.hpp"

#include "render/projection.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <variant>

namespace cgem::render {

namespace {

// Each primitive kind named (no catch-all), so a new kind does not compile
// until it says whether it is a stroke.
struct StrokeOf {
    std::size_t index;
    std::optional<ScreenStroke> operator()(const ArrowPrim& a) const {
        return ScreenStroke{"arrow", index, {a.from, a.to}, a.shaftRadius, a.material.opacity, &a, {}};
    }
    std::optional<ScreenStroke> operator()(const SegmentPrim& s) const {
        return ScreenStroke{"line", index, {s.from, s.to}, s.radius, s.material.opacity, nullptr, {}};
    }
    std::optional<ScreenStroke> operator()(const PointPrim& pt) const {
        return ScreenStroke{"point", index, {pt.position}, pt.radius, pt.material.opacity, nullptr, {}};
    }
    std::optional<ScreenStroke> operator()(const ArcPrim& arc) const {
        ScreenStroke s{"arc", index, {}, arc.tubeRadius, arc.material.opacity, nullptr, {}};
        const glm::dvec3 n = arc.unitNormal, r0 = arc.startRadial;
        const int steps = 48;
        for (int i = 0; i <= steps; ++i) {
            const double t = arc.sweepRad * i / steps;
            // Rodrigues' formula about the unit normal (r0 is perpendicular to it).
            const glm::dvec3 r = std::cos(t) * r0 + std::sin(t) * glm::cross(n, r0);
            s.points.push_back(arc.placement.point(arc.center + r));
        }
        return s;
    }
    // Surfaces are backdrops text may sit on (screen_strokes.hpp).
    std::optional<ScreenStroke> operator()(const ConeSurfacePrim&) const { return std::nullopt; }
    std::optional<ScreenStroke> operator()(const DiskPrim&) const { return std::nullopt; }
    std::optional<ScreenStroke> operator()(const BoxPrim&) const { return std::nullopt; }
    std::optional<ScreenStroke> operator()(const PlanePrim&) const { return std::nullopt; }
};

// Screen samples along the centre line, about every 2 pixels, within budget.
void sample(ScreenStroke& s, const DrawList& f, int w, int h, std::size_t& budget) {
    for (std::size_t i = 0; i < s.points.size() && budget > 0; ++i) {
        const ScreenPoint a = projectToScreen(f.camera, s.points[i], w, h);
        if (!a.visible) continue;
        s.samples.push_back(a.px);
        --budget;
        if (i + 1 == s.points.size()) break;
        const ScreenPoint b = projectToScreen(f.camera, s.points[i + 1], w, h);
        if (!b.visible) continue;
        const double length = glm::length(b.px - a.px);
        const int n = std::clamp(static_cast<int>(std::isfinite(length) ? length / 2 : 1), 1, 2000);
        for (int k = 1; k < n && budget > 0; ++k, --budget) s.samples.push_back(a.px + (b.px - a.px) * (double(k) / n));
    }
}

}  // namespace

std::vector<ScreenStroke> screenStrokes(const DrawList& frame, int width, int height, double minOpacity,
                                        std::size_t maxSamples) {
    std::vector<ScreenStroke> out;
    std::size_t budget = maxSamples;
    for (std::size_t i = 0; i < frame.primitives.size(); ++i) {
        std::optional<ScreenStroke> s = std::visit(StrokeOf{i}, frame.primitives[i]);
        if (!s || s->opacity < minOpacity) continue;
        sample(*s, frame, width, height, budget);
        out.push_back(std::move(*s));
    }
    return out;
}

bool labelNames(const LabelPrim& label, const ScreenStroke& s) {
    const double scale = std::max(1.0, glm::length(s.points.back() - s.points.front()));
    const double tolerance = 1e-6 * scale;
    if (glm::length(label.anchor - s.points.back()) < tolerance ||
        glm::length(label.anchor - s.points.front()) < tolerance)
        return true;
    // Anchored on a straight stroke (a side's midpoint, as a textbook names a
    // parallelogram's sides), it names that stroke too.
    if (s.points.size() != 2) return false;
    const glm::dvec3 d = s.points[1] - s.points[0];
    const double length2 = glm::dot(d, d);
    if (!(length2 > 0)) return false;
    const double u = glm::dot(label.anchor - s.points[0], d) / length2;
    return u >= 0 && u <= 1 && glm::length(label.anchor - (s.points[0] + u * d)) < tolerance;
}

}  // namespace cgem::render
