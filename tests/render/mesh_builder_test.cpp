#include "render/mesh_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace cgem;
using render::MeshBuilder;

TEST(MeshBuilder, ArrowEndsExactlyAtItsTip) {
    MeshBuilder mesh;
    const glm::dvec3 to(0.3, -1.2, 0.8);
    mesh.addArrow(ArrowPrim{{0.1, 0.1, 0.1}, to, 0.03, {}});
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
    mesh.addArrow(ArrowPrim{{0, 0, 0}, {0, 0, 0.05}, 0.05, {}});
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
    mesh.addArc(ArcPrim{center, n, radius * u, 2.0, tube, {}, {}});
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
    mesh.addConeSurface(ConeSurfacePrim{{0, 0, 0}, a, v, 3.0, {}, {}});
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
    mesh.addArrow(ArrowPrim{{0, 0, 0}, {1, 1, 0}, 0.05, {}});
    mesh.addPoint(PointPrim{{0, 0, 0}, 0.1, {}});
    mesh.addDisk(DiskPrim{{0, 0, 0}, {0, 0, 1}, 1.0, {}, {}});
    mesh.addSegment(SegmentPrim{{0, 0, 0}, {0, 1, 0}, 0.01, 0.1, {}});
    for (const auto& v : mesh.vertices()) EXPECT_NEAR(glm::length(glm::dvec3(v.normal)), 1.0, 1e-5);
}

TEST(MeshBuilder, BoxCornersAreTheImagesOfTheUnitCube) {
    MeshBuilder mesh;
    const glm::dvec3 o(1, -1, 0.5), e0(0.5, 0.2, 0), e1(-0.1, 0.7, 0.3), e2(0, 0.1, 0.9);
    mesh.addBox(BoxPrim{o, {e0, e1, e2}, {}});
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
        const glm::dvec3 faceMid = (glm::dvec3(mesh.vertices()[i].position) + glm::dvec3(mesh.vertices()[i + 2].position)) / 2.0;
        EXPECT_GT(glm::dot(glm::dvec3(mesh.vertices()[i].normal), faceMid - centre), 0.0);
    }
}
