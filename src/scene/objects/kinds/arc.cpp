// arc: a circle or part of one, drawn as a tube (the circle R(v) traces).
#include "core/limits.hpp"
#include "scene/objects/build.hpp"

namespace cgem::scene {
namespace {

KindSpec kind("arc", "a circle or arc from `center + start`, turning about `axis` by `angle`");
const auto center = kind.vector("center", glm::dvec3(0), "", "the circle's centre");
const auto axis = kind.axis("axis", true, "the normal it turns about (unit)");
const auto start = kind.requiredVector("start", "from the centre to where the arc starts");
const auto angle = kind.number("angle", 2 * kPi, "2pi", "how far it turns");
const auto radius = kind.number("radius", 0.012, "0.012", "the tube's radius");

void build(const Props& p, Builder& b) {
    const glm::dvec3 c = p[center];
    const glm::dvec3 a = p[axis];
    const glm::dvec3 s = p[start];
    const double sweep = p[angle];
    const double tube = p[radius];
    b.out.primitives.push_back(ArcPrim{c, a, s, sweep, tube, p.material(), {}});
}

const bool stepsSet = (kind.build = build, true);

}  // namespace

const KindSpec& kind_arc() { return kind; }

}  // namespace cgem::scene
