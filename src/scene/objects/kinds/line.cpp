// line: a guide line between two points, solid or dashed.
#include "scene/objects/build.hpp"

namespace cgem::scene {
namespace {

KindSpec kind("line", "a guide line");
const auto from = kind.requiredVector("from", "one end");
const auto to = kind.requiredVector("to", "the other end");
const auto radius = kind.number("radius", 0.008, "0.008", "thickness (a thin cylinder's radius)");
const auto dashed = kind.boolean("dashed", false, "true for a dashed line");
const auto dash = kind.number("dash", 0.07, "0.07", "length of a dash and of a gap, when dashed");

void build(const Props& p, Builder& b) {
    const glm::dvec3 a = p[from];
    const glm::dvec3 c = p[to];
    const double d = p[dashed] ? p[dash] : 0.0;
    b.out.primitives.push_back(SegmentPrim{a, c, p[radius], d, p.material()});
}

const bool stepsSet = (kind.build = build, true);

}  // namespace

const KindSpec& kind_line() { return kind; }

}  // namespace cgem::scene
