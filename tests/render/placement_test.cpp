// The Placement applied to every primitive kind and to labels, checked against
// the same affine maps built with GLM's own transforms.
#include "core/placement.hpp"
#include "render/mesh_builder.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

using namespace cgem;

namespace {

// An affine map as a GLM 4x4 matrix, and the same map as a Placement.
struct Map {
    std::string name;
    glm::dmat4 m;
    Placement placement() const { return {glm::dmat3(m), glm::dvec3(m[3])}; }
    glm::dvec3 point(const glm::dvec3& p) const { return glm::dvec3(m * glm::dvec4(p, 1.0)); }
    glm::dvec3 direction(const glm::dvec3& d) const { return glm::dvec3(m * glm::dvec4(d, 0.0)); }
};

std::vector<Map> maps() {
    const glm::dmat4 rotation =
        glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(0.4, -0.7, 1.1)), 1.3, glm::dvec3(1, 2, 2) / 3.0);
    // Reflection in the plane x + y = 1: shift to the plane, mirror, shift back.
    const glm::dvec3 n = glm::normalize(glm::dvec3(1, 1, 0));
    glm::dmat4 mirror(1.0);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) mirror[c][r] -= 2 * n[r] * n[c];
    const glm::dvec3 onPlane(0.5, 0.5, 0);
    const glm::dmat4 reflection =
        glm::translate(glm::dmat4(1.0), onPlane) * mirror * glm::translate(glm::dmat4(1.0), -onPlane);
    return {{"rotation", rotation}, {"reflection", reflection}};
}

void expectVec(const glm::dvec3& actual, const glm::dvec3& expected, const char* what) {
    EXPECT_NEAR(glm::length(actual - expected), 0.0, 1e-12) << what;
}

const Material kLook{{0.2f, 0.4f, 0.6f}, 0.7};

void expectSameLook(const Material& m) {
    EXPECT_EQ(m.color, kLook.color);
    EXPECT_EQ(m.opacity, kLook.opacity);
}

}  // namespace

TEST(Placement, ArrowEndpointsMapRadiusStays) {
    for (const Map& map : maps()) {
        SCOPED_TRACE(map.name);
        const ArrowPrim a{{0.1, 0.2, 0.3}, {1.0, -0.5, 0.7}, 0.03, kLook};
        const ArrowPrim out = placed(map.placement(), a);
        expectVec(out.from, map.point(a.from), "from");
        expectVec(out.to, map.point(a.to), "to");
        EXPECT_EQ(out.shaftRadius, a.shaftRadius);
        expectSameLook(out.material);
    }
}

TEST(Placement, SegmentEndpointsMapRadiusAndDashStay) {
    for (const Map& map : maps()) {
        SCOPED_TRACE(map.name);
        const SegmentPrim s{{-0.4, 0.2, 0.0}, {0.3, 0.9, -0.2}, 0.01, 0.07, kLook};
        const SegmentPrim out = placed(map.placement(), s);
        expectVec(out.from, map.point(s.from), "from");
        expectVec(out.to, map.point(s.to), "to");
        EXPECT_EQ(out.radius, s.radius);
        EXPECT_EQ(out.dashLength, s.dashLength);
        expectSameLook(out.material);
    }
}

TEST(Placement, PointPositionMaps) {
    for (const Map& map : maps()) {
        SCOPED_TRACE(map.name);
        const PointPrim p{{0.3, -0.6, 0.9}, 0.04, kLook};
        const PointPrim out = placed(map.placement(), p);
        expectVec(out.position, map.point(p.position), "position");
        EXPECT_EQ(out.radius, p.radius);
        expectSameLook(out.material);
    }
}

TEST(Placement, BoxMapsToTheBoxOfTheMappedCorners) {
    for (const Map& map : maps()) {
        SCOPED_TRACE(map.name);
        const BoxPrim box{{0.2, -0.1, 0.3}, {{0.5, 0.1, 0}, {0, 0.7, 0.2}, {0.1, 0, 0.9}}, kLook};
        const BoxPrim out = placed(map.placement(), box);
        expectSameLook(out.material);
        // Each of the eight corners of the placed box is the map of the same corner.
        for (int i = 0; i < 8; ++i) {
            const glm::dvec3 ijk(i & 1, (i >> 1) & 1, (i >> 2) & 1);
            const auto corner = [&](const BoxPrim& b) {
                return b.origin + ijk.x * b.edges[0] + ijk.y * b.edges[1] + ijk.z * b.edges[2];
            };
            expectVec(corner(out), map.point(corner(box)), "corner");
        }
    }
}

TEST(Placement, PlaneCenterAndHalfEdgesMap) {
    for (const Map& map : maps()) {
        SCOPED_TRACE(map.name);
        const PlanePrim plane{{0.1, 0.2, 0.3}, {0.8, 0, 0.1}, {0, 0.6, -0.2}, kLook};
        const PlanePrim out = placed(map.placement(), plane);
        expectVec(out.center, map.point(plane.center), "center");
        expectVec(out.halfU, map.direction(plane.halfU), "halfU");
        expectVec(out.halfV, map.direction(plane.halfV), "halfV");
        expectSameLook(out.material);
    }
}

// Cones, arcs and disks keep their own fields and carry the map, composed
// after the placement they already have.
template <class P>
void expectCarriedAndComposed(P prim) {
    const std::vector<Map> ms = maps();
    const P once = placed(ms[0].placement(), prim);
    const P twice = placed(ms[1].placement(), once);
    EXPECT_EQ(glm::dvec3(twice.material.color.r, twice.material.color.g, twice.material.color.b),
              glm::dvec3(prim.material.color.r, prim.material.color.g, prim.material.color.b));
    for (const glm::dvec3 x : {glm::dvec3(0), glm::dvec3(1, 0, 0), glm::dvec3(0.3, -0.8, 1.7)}) {
        expectVec(once.placement.point(x), ms[0].point(x), "first map");
        // The reflection after the rotation.
        expectVec(twice.placement.point(x), glm::dvec3(ms[1].m * ms[0].m * glm::dvec4(x, 1.0)), "composition");
    }
}

TEST(Placement, ConeCarriesTheMap) {
    const ConeSurfacePrim cone{{0.1, 0, 0.2}, {0, 0, 1}, {1, 0, 0}, 2.0, kLook, {}};
    expectCarriedAndComposed(cone);
    const ConeSurfacePrim out = placed(maps()[0].placement(), cone);
    expectVec(out.apex, cone.apex, "apex");
    expectVec(out.startEdge, cone.startEdge, "edge");
    EXPECT_EQ(out.sweepRad, cone.sweepRad);
}

TEST(Placement, ArcCarriesTheMap) {
    const ArcPrim arc{{0.2, 0.1, 0}, {0, 0, 1}, {0.5, 0, 0}, 1.5, 0.02, kLook, {}};
    expectCarriedAndComposed(arc);
    const ArcPrim out = placed(maps()[0].placement(), arc);
    expectVec(out.center, arc.center, "center");
    EXPECT_EQ(out.tubeRadius, arc.tubeRadius);
}

TEST(Placement, DiskCarriesTheMap) {
    const DiskPrim disk{{0.1, 0.3, -0.2}, {0, 0, 1}, 0.9, kLook, {}};
    expectCarriedAndComposed(disk);
    const DiskPrim out = placed(maps()[0].placement(), disk);
    expectVec(out.center, disk.center, "center");
    EXPECT_EQ(out.radius, disk.radius);
}

TEST(Placement, LabelAnchorAndAwayFromMap) {
    for (const Map& map : maps()) {
        SCOPED_TRACE(map.name);
        const LabelPrim label{"**v**", {1, 0.5, 0.2}, {0.1, 0.1, 0.1}, {3, -4}, 28, kLook};
        const LabelPrim out = placed(map.placement(), label);
        expectVec(out.anchor, map.point(label.anchor), "anchor");
        expectVec(out.awayFrom, map.point(label.awayFrom), "awayFrom");
        EXPECT_EQ(out.markup, label.markup);
        EXPECT_EQ(out.offsetPx, label.offsetPx);
        EXPECT_EQ(out.sizePx, label.sizePx);
    }
}

TEST(Placement, AnyPrimitiveIsPlacedByItsKind) {
    // Through the variant, each kind comes out as its own overload makes it:
    // the same kind and the same tessellation.
    const Placement p = maps()[1].placement();
    const std::vector<Primitive> all = {
        ArrowPrim{{0, 0, 0}, {1, 0.2, 0}, 0.03, kLook},
        SegmentPrim{{0, 0, 0}, {0, 1, 0.3}, 0.01, 0.0, kLook},
        ConeSurfacePrim{{0, 0, 0}, {0, 0, 1}, {1, 0, 0.5}, 2.0, kLook, {}},
        ArcPrim{{0, 0, 0}, {0, 0, 1}, {0.5, 0, 0}, 1.5, 0.02, kLook, {}},
        DiskPrim{{0, 0, 0}, {0, 0, 1}, 0.9, kLook, {}},
        PointPrim{{0.3, 0.2, 0.1}, 0.04, kLook},
        BoxPrim{{0, 0, 0}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, kLook},
        PlanePrim{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, kLook},
    };
    ASSERT_EQ(all.size(), std::variant_size_v<Primitive>);
    for (const Primitive& prim : all) {
        const Primitive viaVariant = placedPrimitive(p, prim);
        ASSERT_EQ(viaVariant.index(), prim.index());
        render::MeshBuilder a, b;
        std::visit([&](const auto& q) { a.add(q); }, viaVariant);
        std::visit([&](const auto& q) { b.add(placed(p, q)); }, prim);
        ASSERT_FALSE(a.vertices().empty()) << "kind " << prim.index();
        ASSERT_EQ(a.vertices().size(), b.vertices().size()) << "kind " << prim.index();
        for (size_t i = 0; i < a.vertices().size(); ++i)
            ASSERT_EQ(a.vertices()[i].position, b.vertices()[i].position) << "kind " << prim.index();
        // And it did move: the reflection moves every one of these primitives.
        render::MeshBuilder unplaced;
        std::visit([&](const auto& q) { unplaced.add(q); }, prim);
        EXPECT_NE(unplaced.vertices().front().position, a.vertices().front().position) << "kind " << prim.index();
    }
}
