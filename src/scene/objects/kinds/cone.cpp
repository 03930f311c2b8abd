// cone: the surface a segment sweeps as it turns about an axis (the cone of v about a).
#include "core/limits.hpp"
#include "scene/objects/build.hpp"

namespace cgem::scene {
namespace {

KindSpec kind("cone", "the translucent surface `edge` sweeps turning about `axis` by `angle`");
const auto apex = kind.vector("apex", glm::dvec3(0), "", "the tip, on the axis");
const auto axis = kind.axis("axis", true, "the axis it turns about (unit)");
const auto edge = kind.requiredVector("edge", "the segment from the apex that sweeps");
const auto angle = kind.number("angle", 2 * kPi, "2pi", "how far it sweeps");

void build(const Props& p, Builder& b) {
    const glm::dvec3 tip = p[apex];
    const glm::dvec3 a = p[axis];
    const glm::dvec3 e = p[edge];
    const double sweep = p[angle];
    b.out.primitives.push_back(ConeSurfacePrim{tip, a, e, sweep, p.material(), {}});
}

const bool stepsSet = (kind.defaultOpacity = 0.3, kind.build = build, true);

}  // namespace

const KindSpec& kind_cone() { return kind; }

}  // namespace cgem::scene
