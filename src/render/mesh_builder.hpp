#pragma once
// Tessellates the draw-list primitives into triangles, in world space, on the
// CPU. Pure geometry: no GL here, so it can be tested on its own.
#include "core/draw_list.hpp"

#include <glm/glm.hpp>

#include <cstddef>
#include <vector>

namespace cgem::render {

struct Vertex {
    glm::vec3 position;  // world space
    glm::vec3 normal;  // world space, unit
};

// Triangles (every three vertices one triangle, counter-clockwise seen from
// the side the normal points to). One add() per primitive kind, so a new kind
// without one fails to compile where the renderer visits the Primitive.
class MeshBuilder {
public:
    void add(const ArrowPrim& arrow);
    void add(const SegmentPrim& segment);
    void add(const ConeSurfacePrim& cone);
    void add(const ArcPrim& arc);
    void add(const DiskPrim& disk);
    void add(const PointPrim& point);
    void add(const BoxPrim& box);
    void add(const PlanePrim& plane);

    // Screen-space level of detail: circles (tube and arrow cross-sections,
    // arcs, cone rims, disks, spheres) get as many sides as keep the polygon
    // within `tolerancePixels` of the true circle where it comes nearest the
    // eye, between a floor that keeps shading round and the full detail
    // maxTriangles() counts. Without it (or for a placed surface, whose map
    // may stretch it) every circle gets the full detail.
    struct Detail {
        glm::dvec3 eye{0.0};
        double pixelsPerUnit = 0;  // image pixels per world unit at distance 1 (0: off)
        double tolerancePixels = 0.25;
    };
    void setDetail(const Detail& detail) { detail_ = detail; }
    // The sides of a circle of `radius` whose nearest point is `distance`
    // from the eye, between minSides and maxSides (maxSides without detail).
    int sidesFor(double radius, double distance, int minSides, int maxSides) const;

    const std::vector<Vertex>& vertices() const { return vertices_; }
    void clear() { vertices_.clear(); }  // keeps the capacity for the next frame
    void reserveTriangles(std::size_t n) { vertices_.reserve(3 * n); }

    // Head proportions relative to the shaft radius (exposed for tests).
    static constexpr double kHeadRadiusPerShaft = 2.6;
    static constexpr double kHeadLengthPerShaft = 7.0;
    // At most this many segments in one arc or cone, or dashes in one line.
    // The work budget (work_budget.hpp) refuses more; the clamp in add() only
    // keeps a caller that skips the budget from undefined behaviour.
    static constexpr int kMaxPieces = 1 << 14;

    // What add() makes of a primitive, worked out without making it. Piece
    // counts are not clamped, so a budget can refuse what kMaxPieces would cut.
    static double sweepSegments(double sweepRad);  // an arc's or cone's segments
    static double dashCount(const SegmentPrim& segment);  // 0 for a solid line
    static std::size_t maxTriangles(const Primitive& primitive);  // an upper bound

private:
    // The affine map applied to the triangles being emitted, while a placed
    // surface is tessellated.
    struct ActivePlacement {
        Placement map;
        glm::dmat3 normalMap;  // positive multiple of the inverse transpose (the cofactor matrix)
        bool mirrored;  // det < 0: winding reversed so front faces stay outward
    };
    // Runs `tessellate` with its triangles mapped by `placement`; the
    // identity is skipped, so unplaced surfaces stay bit-identical.
    template <class Tessellate>
    void addPlaced(const Placement& placement, Tessellate&& tessellate);
    void addConeUnplaced(const ConeSurfacePrim& cone);
    void addArcUnplaced(const ArcPrim& arc);
    void addDiskUnplaced(const DiskPrim& disk);
    // A capped or open frustum from p0 (radius r0) to p1 (radius r1).
    void addFrustum(const glm::dvec3& p0, double r0, const glm::dvec3& p1, double r1, int sides, bool capStart,
                    bool capEnd);
    void addTriangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& na,
                     const glm::dvec3& nb, const glm::dvec3& nc);
    void addPlacedTriangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& na,
                           const glm::dvec3& nb, const glm::dvec3& nc);
    void emitTriangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& na,
                      const glm::dvec3& nb, const glm::dvec3& nc);

    // Segments for an arc or cone sweep of `sweepRad` on a circle of `radius`
    // whose nearest point is `distance` from the eye.
    int sweepSegmentsFor(double sweepRad, double radius, double distance) const;
    // Distance from the eye to the nearest point of the segment p0-p1.
    double eyeDistanceToSegment(const glm::dvec3& p0, const glm::dvec3& p1) const;

    std::vector<Vertex> vertices_;
    const ActivePlacement* placement_ = nullptr;  // null: emit as tessellated
    Detail detail_;
};

// Whether the renderer lights a kind from whichever side is seen: open or flat
// surfaces, whose back is as visible as their front.
template <class P>
inline constexpr bool kTwoSided = false;
template <>
inline constexpr bool kTwoSided<ConeSurfacePrim> = true;
template <>
inline constexpr bool kTwoSided<DiskPrim> = true;
template <>
inline constexpr bool kTwoSided<BoxPrim> = true;
template <>
inline constexpr bool kTwoSided<PlanePrim> = true;

// Two unit vectors completing unitDir to a right-handed orthonormal basis.
void orthonormalBasis(const glm::dvec3& unitDir, glm::dvec3& u, glm::dvec3& w);

}  // namespace cgem::render
