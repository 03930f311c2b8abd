#include "render/mesh_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace cgem;
using render::MeshBuilder;

TEST(MeshBuilder, ArrowEndsExactlyAtItsTip) {
    MeshBuilder mesh;
    const glm::dvec3 to(0.3, -1.2, 0.8);
    mesh.add(ArrowPrim{{0.1, 0.1, 0.1}, to, 0.03, {}});
    ASSERT_FALSE(mesh.vertices().empty());
    double best = 1e9;
    double farthest = 0;
    const glm::dvec3 dir = glm::normalize(to - glm::dvec3(0.1));
    for (const auto& v : mesh.vertices()) {
        best = std::min(best, glm::length(glm::dvec3(v.position) - to));
        farthest = std::max(farthest, glm::dot(glm::dvec3(v.position) - glm::dvec3(0.1), dir));
    }
    EXPECT_LT(best, 1e-6);
    EXPECT_NEAR(farthest, glm::length(to - glm::dvec3(0.1)), 1e-5);
}

TEST(MeshBuilder, ShortArrowKeepsHeadWithinLength) {
    MeshBuilder mesh;
    mesh.add(ArrowPrim{{0, 0, 0}, {0, 0, 0.05}, 0.05, {}});
    for (const auto& v : mesh.vertices()) {
        EXPECT_GE(v.position.z, -1e-6);
        EXPECT_LE(v.position.z, 0.05 + 1e-6);
    }
}

TEST(MeshBuilder, ArcVerticesLieOnTubeAroundCircle) {
    MeshBuilder mesh;
    const glm::dvec3 n = glm::normalize(glm::dvec3(1, 2, 2));
    const glm::dvec3 center(0.2, 0.4, 0.4);
    glm::dvec3 u, w;
    render::orthonormalBasis(n, u, w);
    const double radius = 0.75, tube = 0.02;
    mesh.add(ArcPrim{center, n, radius * u, 2.0, tube, {}, {}});
    ASSERT_FALSE(mesh.vertices().empty());
    size_t onTube = 0;
    for (const auto& v : mesh.vertices()) {
        glm::dvec3 d = glm::dvec3(v.position) - center;
        double h = glm::dot(d, n);
        double rho = glm::length(d - h * n);
        // Tube vertices are exactly the tube radius from the circle; the round
        // end caps are spheres of that radius, so never farther.
        const double dist = std::hypot(rho - radius, h);
        EXPECT_LE(dist, tube + 1e-5);
        if (std::abs(dist - tube) < 1e-5) ++onTube;
    }
    EXPECT_GT(onTube, mesh.vertices().size() * 6 / 10);
}

TEST(MeshBuilder, ConeRimFollowsRotation) {
    MeshBuilder mesh;
    const glm::dvec3 a = glm::dvec3(1, 2, 2) / 3.0;
    const glm::dvec3 v(1.5, 0, 0);
    mesh.add(ConeSurfacePrim{{0, 0, 0}, a, v, 3.0, {}, {}});
    ASSERT_FALSE(mesh.vertices().empty());
    for (const auto& vert : mesh.vertices()) {
        glm::dvec3 p(vert.position);
        if (glm::length(p) < 1e-6) continue;  // apex
        // Every rim point is as far from the apex as v, and at the same height along a.
        EXPECT_NEAR(glm::length(p), glm::length(v), 1e-5);
        EXPECT_NEAR(glm::dot(p, a), glm::dot(v, a), 1e-5);
    }
}

TEST(MeshBuilder, NormalsAreUnit) {
    MeshBuilder mesh;
    mesh.add(ArrowPrim{{0, 0, 0}, {1, 1, 0}, 0.05, {}});
    mesh.add(PointPrim{{0, 0, 0}, 0.1, {}});
    mesh.add(DiskPrim{{0, 0, 0}, {0, 0, 1}, 1.0, {}, {}});
    mesh.add(SegmentPrim{{0, 0, 0}, {0, 1, 0}, 0.01, 0.1, {}});
    for (const auto& v : mesh.vertices()) EXPECT_NEAR(glm::length(glm::dvec3(v.normal)), 1.0, 1e-5);
}

TEST(MeshBuilder, BoxCornersAreTheImagesOfTheUnitCube) {
    MeshBuilder mesh;
    const glm::dvec3 o(1, -1, 0.5), e0(0.5, 0.2, 0), e1(-0.1, 0.7, 0.3), e2(0, 0.1, 0.9);
    mesh.add(BoxPrim{o, {e0, e1, e2}, {}});
    ASSERT_EQ(mesh.vertices().size(), 36u);  // 6 faces, 2 triangles each
    for (const auto& v : mesh.vertices()) {
        // Every vertex is o + i e0 + j e1 + k e2 with i, j, k in {0, 1}.
        const glm::dmat3 m(e0, e1, e2);
        const glm::dvec3 ijk = glm::inverse(m) * (glm::dvec3(v.position) - o);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(std::min(std::abs(ijk[c]), std::abs(ijk[c] - 1)), 0.0, 1e-5);
    }
    // Outward normals: each points away from the centre.
    const glm::dvec3 centre = o + 0.5 * (e0 + e1 + e2);
    for (size_t i = 0; i < mesh.vertices().size(); i += 3) {
        const glm::dvec3 faceMid =
            (glm::dvec3(mesh.vertices()[i].position) + glm::dvec3(mesh.vertices()[i + 2].position)) / 2.0;
        EXPECT_GT(glm::dot(glm::dvec3(mesh.vertices()[i].normal), faceMid - centre), 0.0);
    }
}

TEST(MeshBuilder, DashedSegmentStaysOnItsLineWithGaps) {
    MeshBuilder mesh;
    const glm::dvec3 from(0.2, -0.3, 0.1), to(1.2, -0.3, 0.1);  // length 1
    const double radius = 0.01, dash = 0.1;
    mesh.add(SegmentPrim{from, to, radius, dash, {}});
    ASSERT_FALSE(mesh.vertices().empty());
    // round((1 / 0.1 + 1) / 2) = 6 dashes and 5 gaps of equal length.
    const double period = 1.0 / 11;
    std::set<long> ends;  // dash ends reached, in periods from `from`
    for (const auto& v : mesh.vertices()) {
        const glm::dvec3 d = glm::dvec3(v.position) - from;
        const double along = d.x;
        EXPECT_LE(std::hypot(d.y, d.z), radius + 1e-6);
        EXPECT_GE(along, -1e-6);
        EXPECT_LE(along, 1.0 + 1e-6);
        // Even periods are dashes, odd ones gaps: no vertex strictly inside a gap.
        const double k = along / period;
        const int slot = static_cast<int>(std::floor(k));
        if (slot % 2 == 1) {
            EXPECT_NEAR(k, std::round(k), 1e-4) << "vertex inside gap " << slot;
        }
        if (std::abs(k - std::round(k)) < 1e-4) ends.insert(std::lround(k));
    }
    EXPECT_EQ(ends.size(), 12u) << "every dash starts and ends on its period";
}

TEST(MeshBuilder, DiskIsAFanFromItsCentreToItsRim) {
    MeshBuilder mesh;
    const glm::dvec3 c(0.5, -0.2, 0.3), n = glm::normalize(glm::dvec3(2, -1, 2));
    mesh.add(DiskPrim{c, n, 0.8, {}, {}});
    ASSERT_FALSE(mesh.vertices().empty());
    for (size_t i = 0; i < mesh.vertices().size(); i += 3) {
        // (centre, rim, rim), counter-clockwise about the normal.
        const glm::dvec3 a(mesh.vertices()[i].position), b(mesh.vertices()[i + 1].position),
            d(mesh.vertices()[i + 2].position);
        EXPECT_NEAR(glm::length(a - c), 0.0, 1e-6);
        EXPECT_NEAR(glm::length(b - c), 0.8, 1e-6);
        EXPECT_NEAR(glm::length(d - c), 0.8, 1e-6);
        EXPECT_NEAR(glm::dot(b - c, n), 0.0, 1e-6);
        EXPECT_NEAR(glm::dot(d - c, n), 0.0, 1e-6);
        EXPECT_GT(glm::dot(glm::cross(b - a, d - a), n), 0.0);
    }
    for (const auto& v : mesh.vertices()) EXPECT_NEAR(glm::length(glm::dvec3(v.normal) - n), 0.0, 1e-6);
}

TEST(MeshBuilder, PointIsASphereOfItsRadius) {
    MeshBuilder mesh;
    const glm::dvec3 c(-0.4, 0.7, 1.1);
    mesh.add(PointPrim{c, 0.05, {}});
    ASSERT_FALSE(mesh.vertices().empty());
    for (const auto& v : mesh.vertices()) {
        const glm::dvec3 d = glm::dvec3(v.position) - c;
        EXPECT_NEAR(glm::length(d), 0.05, 1e-6);
        EXPECT_NEAR(glm::length(glm::dvec3(v.normal) - d / 0.05), 0.0, 1e-4);  // radial, outward
    }
}

TEST(MeshBuilder, PlaneFillsItsParallelogramFacingUCrossV) {
    MeshBuilder mesh;
    const glm::dvec3 c(0.3, 0.1, -0.2), u(0.8, 0.1, 0), v(0.2, 0.5, 0.4);
    mesh.add(PlanePrim{c, u, v, {}});
    ASSERT_EQ(mesh.vertices().size(), 6u);  // two triangles
    const glm::dvec3 n = glm::normalize(glm::cross(u, v));
    double area = 0;
    for (size_t i = 0; i < 6; i += 3) {
        const glm::dvec3 a(mesh.vertices()[i].position), b(mesh.vertices()[i + 1].position),
            d(mesh.vertices()[i + 2].position);
        const glm::dvec3 winding = glm::cross(b - a, d - a);
        area += glm::length(winding) / 2;
        EXPECT_GT(glm::dot(winding, n), 0.0) << "front face must be the side u x v points to";
    }
    for (const auto& vert : mesh.vertices()) {
        // Each vertex is a corner c +- u +- v, and carries the plane's normal.
        const glm::dvec3 st = glm::inverse(glm::dmat3(u, v, n)) * (glm::dvec3(vert.position) - c);
        EXPECT_NEAR(std::abs(st.x), 1.0, 1e-5);
        EXPECT_NEAR(std::abs(st.y), 1.0, 1e-5);
        EXPECT_NEAR(st.z, 0.0, 1e-5);
        EXPECT_NEAR(glm::length(glm::dvec3(vert.normal) - n), 0.0, 1e-6);
    }
    EXPECT_NEAR(area, 4 * glm::length(glm::cross(u, v)), 1e-5);  // the whole parallelogram, once
}

TEST(MeshBuilder, FlattenedPlaneAddsNothing) {
    MeshBuilder mesh;
    mesh.add(PlanePrim{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {}});
    EXPECT_TRUE(mesh.vertices().empty());
}

namespace cgem::render {
namespace {

// Counts computed in double are bounded before they become ints: no undefined
// float-to-int conversion (UBSan's float-cast-overflow) and bounded memory.
TEST(MeshBuilderBounds, HugeOrNaNSweepsAndDashesStayBounded) {
    const double nan = std::nan("");
    for (double sweep : {-5e299, nan}) {
        MeshBuilder mesh;
        mesh.add(ArcPrim{{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, sweep, 0.01, {}, {}});
        EXPECT_LE(mesh.vertices().size(), 2 * static_cast<size_t>(MeshBuilder::kMaxPieces) * 14 * 6) << sweep;
        // Not one segment, as a wrapped-around int used to give: the arc is drawn at the bound.
        if (!std::isnan(sweep)) {
            EXPECT_GE(mesh.vertices().size(), static_cast<size_t>(MeshBuilder::kMaxPieces) * 14 * 6 / 2);
        }
        MeshBuilder cone;
        cone.add(ConeSurfacePrim{{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, sweep, {}, {}});
        EXPECT_LE(cone.vertices().size(), 2 * static_cast<size_t>(MeshBuilder::kMaxPieces) * 12) << sweep;
    }
    for (double dash : {1e-300}) {
        MeshBuilder mesh;
        mesh.add(SegmentPrim{{0, 0, 0}, {1, 0, 0}, 0.01, dash, {}});
        EXPECT_GT(mesh.vertices().size(), 0u);
        EXPECT_LE(mesh.vertices().size(), 2 * static_cast<size_t>(MeshBuilder::kMaxPieces) * 14 * 12) << dash;
    }
}

}  // namespace
}  // namespace cgem::render

// ---- screen-space level of detail -------------------------------------------

namespace {
constexpr double kFocal = 1343.0;  // 720 rows at a 30 degree field of view
MeshBuilder::Detail detailFrom(const glm::dvec3& eye) { return {eye, kFocal, 0.25}; }
// How far an inscribed n-gon of a circle strays from it, in pixels, at `distance`.
double sagittaPixels(double radius, int sides, double distance) {
    return radius * (1 - std::cos(M_PI / sides)) * kFocal / distance;
}
}  // namespace

TEST(MeshBuilderDetail, ATubeGetsTheFewestSidesThatKeepItWithinTheTolerance) {
    const glm::dvec3 eye(0, -6, 0);
    MeshBuilder mesh;
    mesh.setDetail(detailFrom(eye));
    for (double radius : {0.006, 0.02, 0.05}) {
        const double distance = 6.0 - radius;  // the tube's nearest point
        const int sides = mesh.sidesFor(radius, distance, 3, 64);
        EXPECT_LE(sagittaPixels(radius, sides, distance), 0.25) << radius;
        if (sides > 3) {
            EXPECT_GT(sagittaPixels(radius, sides - 1, distance), 0.25) << radius;
        }
        // What a solid segment is made of: 4 triangles a side (sides and caps).
        MeshBuilder tube;
        tube.setDetail(detailFrom(eye));
        tube.add(SegmentPrim{{-1, 0, 0}, {1, 0, 0}, radius, 0.0, {}});
        const int made = static_cast<int>(tube.vertices().size() / 12);
        EXPECT_LE(made, 14) << radius;  // never more than the full detail...
        // ...which is what a tube too thick for it gets (0.05: 11 pixels wide).
        if (made < 14) {
            EXPECT_LE(sagittaPixels(radius, made, distance), 0.25) << radius;
        } else {
            EXPECT_GT(sagittaPixels(radius, 13, distance), 0.25) << radius;
        }
    }
    // Thin and far: fewer triangles than full detail; near and thick: the full detail.
    MeshBuilder full, far, near;
    far.setDetail(detailFrom({0, -40, 0}));
    near.setDetail(detailFrom({0, -0.5, 0}));
    for (MeshBuilder* m : {&full, &far, &near}) m->add(SegmentPrim{{-1, 0, 0}, {1, 0, 0}, 0.01, 0.0, {}});
    EXPECT_LT(far.vertices().size(), full.vertices().size());
    EXPECT_EQ(near.vertices().size(), full.vertices().size());
}

TEST(MeshBuilderDetail, AnArcsChordsStayWithinTheToleranceWhereItComesNearest) {
    const glm::dvec3 n(0, 0, 1), center(0, 0, 0), start(1.5, 0, 0);
    const glm::dvec3 eye(0, -7, 3);
    MeshBuilder mesh, full;
    mesh.setDetail(detailFrom(eye));
    const ArcPrim arc{center, n, start, 2 * M_PI, 0.016, {}, {}};
    mesh.add(arc);
    full.add(arc);
    EXPECT_LT(mesh.vertices().size(), full.vertices().size() / 2);
    // Ring points are the vertices nearest the axis of the tube: recover the
    // segment count from the angle between neighbouring ring positions.
    std::set<long> angles;
    for (const auto& v : mesh.vertices()) {
        const glm::dvec3 p(v.position);
        if (std::abs(glm::length(glm::dvec2(p)) - 1.5) > 0.02 || std::abs(p.z) > 0.02) continue;
        angles.insert(std::lround(std::atan2(p.y, p.x) * 1e4));
    }
    ASSERT_GT(angles.size(), 10u);
    double widest = 0;
    long previous = *angles.begin();
    for (long a : angles) {
        widest = std::max(widest, static_cast<double>(a - previous) * 1e-4);
        previous = a;
    }
    // The chord over the widest step, seen from the nearest the circle comes
    // to the eye, strays at most the tolerance (plus the tube's cross-section
    // rounding the recovered angles).
    const double nearest = glm::length(eye - center) - 1.5 - 0.016;
    EXPECT_LE(1.5 * (1 - std::cos(widest / 2)) * kFocal / nearest, 0.25 + 0.05);
}

TEST(MeshBuilderDetail, APlacedSurfaceAndAMissingDetailKeepTheFullDetail) {
    const ArcPrim unplaced{{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, 3.0, 0.01, {}, {}};
    ArcPrim placed = unplaced;
    placed.placement.linear = glm::dmat3(3.0);  // stretched: the unplaced size says nothing
    MeshBuilder full, far, farPlaced;
    far.setDetail(detailFrom({0, -50, 0}));
    farPlaced.setDetail(detailFrom({0, -50, 0}));
    full.add(unplaced);
    far.add(unplaced);
    farPlaced.add(placed);
    EXPECT_LT(far.vertices().size(), full.vertices().size());
    EXPECT_EQ(farPlaced.vertices().size(), full.vertices().size());
    EXPECT_EQ(full.vertices().size(), 3 * MeshBuilder::maxTriangles(unplaced));
}
