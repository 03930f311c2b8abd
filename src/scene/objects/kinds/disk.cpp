// disk: a flat round patch, e.g. the plane perpendicular to the axis.
#include "scene/objects/build.hpp"

namespace cgem::scene {
namespace {

KindSpec kind("disk", "a flat disk");
const auto center = kind.vector("center", glm::dvec3(0), "", "the centre");
const auto normal = kind.axis("normal", true, "perpendicular to the disk (unit)");
const auto radius = kind.number("radius", 1.0, "1", "its radius");

void build(const Props& p, Builder& b) {
    const glm::dvec3 c = p[center];
    const glm::dvec3 n = p[normal];
    const double r = p[radius];
    b.out.primitives.push_back(DiskPrim{c, n, r, p.material(), {}});
}

const bool stepsSet = (kind.defaultOpacity = 0.2, kind.build = build, true);

}  // namespace

const KindSpec& kind_disk() { return kind; }

}  // namespace cgem::scene
