// point: a small sphere marking a point.
#include "scene/objects/build.hpp"

namespace cgem::scene {
namespace {

KindSpec kind("point", "a small sphere");
const auto at = kind.requiredVector("at", "where");
const auto radius = kind.number("radius", 0.035, "0.035", "the sphere's radius");

void build(const Props& p, Builder& b) {
    const glm::dvec3 where = p[at];
    b.out.primitives.push_back(PointPrim{where, p[radius], p.material()});
}

const bool stepsSet = (kind.build = build, true);

}  // namespace

const KindSpec& kind_point() { return kind; }

}  // namespace cgem::scene
