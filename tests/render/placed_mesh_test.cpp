// Placed cones, arcs and disks: the tessellation is the placement applied to
// the unplaced tessellation, with normals by the inverse transpose and front
// faces kept outward under a reflection.
#include "render/mesh_builder.hpp"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace cgem;
using render::MeshBuilder;
using render::Vertex;

namespace {

struct NamedPlacement {
    std::string name;
    Placement placement;
};

// A rotation, a reflection, and a non-orthogonal map with det < 0 (where the
// inverse transpose differs from the linear part), each with a shift.
std::vector<NamedPlacement> placements() {
    const glm::dmat3 rotation(glm::rotate(glm::dmat4(1.0), 0.9, glm::normalize(glm::dvec3(1, 2, 2))));
    const glm::dvec3 n = glm::normalize(glm::dvec3(1, -1, 0.5));
    const glm::dmat3 reflection = glm::dmat3(1.0) - 2.0 * glm::outerProduct(n, n);
    const glm::dmat3 skewMirror(glm::dvec3(1.2, 0.3, 0), glm::dvec3(0.1, 0.8, 0.2), glm::dvec3(0, 0.4, -1.1));
    return {{"rotation", {rotation, {0.5, -0.2, 0.3}}},
            {"reflection", {reflection, {-0.3, 0.1, 0.4}}},
            {"skew mirror", {skewMirror, {0.2, 0.2, -0.1}}}};
}

template <class P>
std::vector<Vertex> tessellate(const P& prim) {
    MeshBuilder mesh;
    mesh.add(prim);
    return mesh.vertices();
}

template <class P>
P withPlacement(P prim, const Placement& placement) {
    prim.placement = placement;
    return prim;
}

// The three kinds a placement is carried to, one of each.
ConeSurfacePrim cone() { return {{0.1, 0, 0.2}, glm::dvec3(1, 2, 2) / 3.0, {1.2, 0, 0}, 2.5, {}, {}}; }
ArcPrim arc() { return {{0.2, 0.1, 0}, glm::dvec3(2, -1, 2) / 3.0, {0.3, 0.6, 0}, 2.0, 0.03, {}, {}}; }
DiskPrim disk() { return {{0.1, 0.3, -0.2}, glm::dvec3(0, 0.6, 0.8), 0.9, {}, {}}; }

// Vertex by vertex: placed[i] is the placement of unplaced[i], except that a
// mirrored triangle lists its last two vertices swapped.
template <class P>
void expectPlacedIsMappedUnplaced(const P& prim) {
    const std::vector<Vertex> unplaced = tessellate(prim);
    ASSERT_FALSE(unplaced.empty());
    for (const auto& [name, p] : placements()) {
        SCOPED_TRACE(name);
        const std::vector<Vertex> placed = tessellate(withPlacement(prim, p));
        ASSERT_EQ(placed.size(), unplaced.size());
        const glm::dmat3 normalMap = glm::inverseTranspose(p.linear);
        const bool mirrored = glm::determinant(p.linear) < 0;
        for (size_t i = 0; i < placed.size(); ++i) {
            const size_t corner = i % 3, source = mirrored && corner > 0 ? i - corner + (3 - corner) : i;
            const glm::dvec3 position = p.linear * glm::dvec3(unplaced[source].position) + p.shift;
            const glm::dvec3 normal = glm::normalize(normalMap * glm::dvec3(unplaced[source].normal));
            ASSERT_NEAR(glm::length(glm::dvec3(placed[i].position) - position), 0.0, 1e-5) << "vertex " << i;
            ASSERT_NEAR(glm::length(glm::dvec3(placed[i].normal) - normal), 0.0, 1e-4) << "vertex " << i;
        }
    }
}

// Every triangle's winding (counter-clockwise) normal agrees with the normals
// at its vertices: front faces are the outward ones.
::testing::AssertionResult windingAgreesWithNormals(const std::vector<Vertex>& vertices) {
    for (size_t i = 0; i + 2 < vertices.size(); i += 3) {
        const glm::dvec3 a(vertices[i].position), b(vertices[i + 1].position), c(vertices[i + 2].position);
        const glm::dvec3 winding = glm::cross(b - a, c - a);
        if (glm::length(winding) < 1e-12) continue;  // no area, no face
        for (size_t k = 0; k < 3; ++k)
            if (glm::dot(winding, glm::dvec3(vertices[i + k].normal)) <= 0)
                return ::testing::AssertionFailure() << "triangle " << i / 3 << " is wound against its normals";
    }
    return ::testing::AssertionSuccess();
}

glm::dvec3 windingOf(const std::vector<Vertex>& vertices, size_t first) {
    const glm::dvec3 a(vertices[first].position), b(vertices[first + 1].position), c(vertices[first + 2].position);
    return glm::cross(b - a, c - a);
}

// Front faces are outward on the unplaced surface; placed, each triangle's
// front is the image of its unplaced front (normals map by the inverse
// transpose), and agrees with the placed vertex normals.
template <class P>
void expectOutwardUnderEveryPlacement(const P& prim) {
    const std::vector<Vertex> unplaced = tessellate(prim);
    ASSERT_TRUE(windingAgreesWithNormals(unplaced)) << "unplaced";
    for (const auto& [name, p] : placements()) {
        SCOPED_TRACE(name);
        const std::vector<Vertex> placed = tessellate(withPlacement(prim, p));
        ASSERT_EQ(placed.size(), unplaced.size());
        EXPECT_TRUE(windingAgreesWithNormals(placed));
        const glm::dmat3 normalMap = glm::inverseTranspose(p.linear);
        for (size_t i = 0; i + 2 < placed.size(); i += 3) {
            const glm::dvec3 before = windingOf(unplaced, i);
            if (glm::length(before) < 1e-12) continue;
            ASSERT_GT(glm::dot(windingOf(placed, i), normalMap * before), 0.0)
                << "triangle " << i / 3 << " turned inside out";
        }
    }
}

}  // namespace

TEST(PlacedMesh, ConeIsThePlacementOfTheUnplacedCone) { expectPlacedIsMappedUnplaced(cone()); }
TEST(PlacedMesh, ArcIsThePlacementOfTheUnplacedArc) { expectPlacedIsMappedUnplaced(arc()); }
TEST(PlacedMesh, DiskIsThePlacementOfTheUnplacedDisk) { expectPlacedIsMappedUnplaced(disk()); }

TEST(PlacedMesh, ConeFrontFacesStayOutward) { expectOutwardUnderEveryPlacement(cone()); }
TEST(PlacedMesh, ArcFrontFacesStayOutward) { expectOutwardUnderEveryPlacement(arc()); }
TEST(PlacedMesh, DiskFrontFacesStayOutward) { expectOutwardUnderEveryPlacement(disk()); }

TEST(PlacedMesh, ShiftOnlyMovesEveryVertex) {
    const Placement shift{glm::dmat3(1.0), {0.5, -1.0, 2.0}};
    const std::vector<Vertex> unplaced = tessellate(disk()), placed = tessellate(withPlacement(disk(), shift));
    ASSERT_EQ(placed.size(), unplaced.size());
    for (size_t i = 0; i < placed.size(); ++i) {
        EXPECT_NEAR(glm::length(glm::dvec3(placed[i].position - unplaced[i].position) - shift.shift), 0.0, 1e-6);
        EXPECT_NEAR(glm::length(glm::dvec3(placed[i].normal - unplaced[i].normal)), 0.0, 1e-6);
    }
}
