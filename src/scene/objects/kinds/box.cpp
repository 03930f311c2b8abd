// box: a parallelepiped, the image of the unit cube under a matrix.
#include "scene/objects/build.hpp"

#include <algorithm>

namespace cgem::scene {
namespace {

KindSpec kind("box",
              "the parallelepiped from `origin` spanned by the edges (the image of a unit cube under the matrix "
              "with those columns): translucent faces and its twelve edges");
const auto origin = kind.vector("origin", glm::dvec3(0), "", "the corner");
const auto edges = kind.vectors3("edges", {glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1)},
                                 "[[1,0,0],[0,1,0],[0,0,1]]", "three edge vectors from the corner");
const auto matrix = kind.matrix("matrix", "instead of `edges`: the matrix whose columns are the edges");
const auto edgeRadius = kind.number("edge_radius", 0.008, "0.008", "thickness of the edges");

void build(const Props& p, Builder& b) {
    // Faces, translucent by default, and the twelve edges, opaque.
    BoxPrim box;
    box.origin = p[origin];
    if (p.has(matrix)) {
        const glm::dmat3 m = p[matrix];
        for (int i = 0; i < 3; ++i) box.edges[i] = m[i];
    } else {
        const auto e = p[edges];
        for (int i = 0; i < 3; ++i) box.edges[i] = e[static_cast<size_t>(i)];
    }
    box.material = p.material();
    b.out.primitives.push_back(box);
    const double r = p[edgeRadius];
    const Material edge{box.material.color, std::min(1.0, 2.5 * box.material.opacity)};
    for (int i = 0; i < 3; ++i) {
        const glm::dvec3 &u = box.edges[(i + 1) % 3], &w = box.edges[(i + 2) % 3];
        for (const glm::dvec3& corner : {glm::dvec3(0), u, w, u + w})
            b.out.primitives.push_back(
                SegmentPrim{box.origin + corner, box.origin + corner + box.edges[i], r, 0.0, edge});
    }
}

void check(const KindCheck& c) {
    if (c.given(edges) && c.given(matrix)) c.error(c[matrix].loc, "box takes edges or matrix, not both");
}

const bool stepsSet = (kind.defaultOpacity = 0.35, kind.check = check, kind.build = build, true);

}  // namespace

const KindSpec& kind_box() { return kind; }

}  // namespace cgem::scene
