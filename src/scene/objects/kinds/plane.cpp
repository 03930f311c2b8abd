// plane: a square (or rectangular) patch of a plane through a point, with an
// optional grid, e.g. the plane perpendicular to the axis in which v⊥ turns.
#include "scene/objects/build.hpp"

#include <algorithm>
#include <cmath>

namespace cgem::scene {
namespace {

KindSpec kind("plane", "a flat rectangular patch of the plane through `center` with normal `normal`, and a grid");
const auto center = kind.vector("center", glm::dvec3(0), "", "a point of the plane, the patch's centre");
const auto normal = kind.axis("normal", true, "perpendicular to the plane (unit)");
const auto right = kind.vector("right", glm::dvec3(1, 0, 0), "",
                               "its part in the plane is the patch's width direction (y if parallel to the normal)");
const auto width = kind.number("width", 2, "2", "size along `right`");
const auto height = kind.number("height", 2, "2", "size across");
const auto grid = kind.count("grid", 0, 0, 64, "grid cells along each side (0: no grid)");
const auto gridRadius = kind.number("grid_radius", 0.004, "0.004", "thickness of the grid lines");

void build(const Props& p, Builder& b) {
    const glm::dvec3 c = p[center];
    const glm::dvec3 n = p[normal];
    glm::dvec3 u = p[right] - glm::dot(p[right], n) * n;
    if (glm::length(u) < 1e-9) u = glm::dvec3(0, 1, 0) - n.y * n;  // right along the normal: use y (then x)
    if (glm::length(u) < 1e-9) u = glm::dvec3(1, 0, 0) - n.x * n;
    u = glm::normalize(u);
    const glm::dvec3 v = glm::cross(n, u);
    const double w = p[width], h = p[height];
    const Material m = p.material();
    b.out.primitives.push_back(PlanePrim{c, 0.5 * w * u, 0.5 * h * v, m});
    const int cells = p[grid];
    if (cells == 0) return;
    const Material line{m.color, std::min(1.0, 2.5 * m.opacity)};
    const double r = p[gridRadius];
    for (int i = 0; i <= cells; ++i) {
        const double f = static_cast<double>(i) / cells - 0.5;
        b.out.primitives.push_back(SegmentPrim{c + f * w * u - 0.5 * h * v, c + f * w * u + 0.5 * h * v, r, 0.0, line});
        b.out.primitives.push_back(SegmentPrim{c + f * h * v - 0.5 * w * u, c + f * h * v + 0.5 * w * u, r, 0.0, line});
    }
}

const bool stepsSet = (kind.defaultOpacity = 0.25, kind.build = build, true);

}  // namespace

const KindSpec& kind_plane() { return kind; }

}  // namespace cgem::scene
