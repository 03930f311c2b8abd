#include "render/mesh_builder.hpp"

#include "core/limits.hpp"
#include "math/rotation.hpp"

#include <algorithm>
#include <cmath>

namespace cgem::render {

namespace {
constexpr int kArrowSides = 28;
constexpr int kTubeSides = 14;
// Segments per full turn for arcs and cone surfaces: smooth at 1080p.
constexpr int kSegmentsPerTurn = 180;

// A count computed in double becomes an int only within bounds: a huge or NaN
// input must not be undefined behaviour (a float-to-int overflow).
int boundedCount(double n) {
    if (!(n >= 1)) return 1;
    return n >= MeshBuilder::kMaxPieces ? MeshBuilder::kMaxPieces : static_cast<int>(n);
}

// Segments for a sweep at `perTurn` segments a full turn.
double segmentsOfSweep(double sweepRad, int perTurn) { return std::ceil(std::abs(sweepRad) / (2 * kPi) * perTurn); }

// The fewest sides level of detail leaves a circle: below them a lit tube
// or sphere looks faceted however small.
constexpr int kMinTubeSides = 10;
constexpr int kMinArrowSides = 14;
constexpr int kMinSegmentsPerTurn = 32;
constexpr int kMinPointStacks = 6, kMinPointSlices = 10;

constexpr int kPointStacks = 12, kPointSlices = 20;
constexpr std::size_t kPointTriangles = 2 * kPointStacks * kPointSlices - 2 * kPointSlices;  // no slivers at the poles
constexpr std::size_t kTubeTriangles = 4 * kTubeSides;  // a capped cylinder: sides and both caps

// The cofactor matrix det(m) * inverse(transpose(m)): maps a surface normal
// like the inverse transpose but stays defined when m flattens space.
glm::dmat3 cofactor(const glm::dmat3& m) {
    return glm::dmat3(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1]));
}

glm::dvec3 unitOrUp(const glm::dvec3& v) {
    const double len = glm::length(v);
    // Zero only under a singular map, where the surface keeps no area here to shade.
    return len > 0 ? v / len : glm::dvec3(0, 0, 1);
}
}  // namespace

double MeshBuilder::sweepSegments(double sweepRad) { return segmentsOfSweep(sweepRad, kSegmentsPerTurn); }

int MeshBuilder::sidesFor(double radius, double distance, int minSides, int maxSides) const {
    // A placed surface keeps full detail: its map may stretch the circle.
    if (!(detail_.pixelsPerUnit > 0) || placement_ || !(distance > 0)) return maxSides;
    const double pixels = radius * detail_.pixelsPerUnit / distance;
    // An inscribed n-gon strays r (1 - cos(pi / n)) from its circle.
    if (!(pixels > detail_.tolerancePixels)) return minSides;
    const double needed = kPi / std::acos(1 - detail_.tolerancePixels / pixels);
    if (!(needed < maxSides)) return maxSides;  // also NaN
    return std::max(minSides, static_cast<int>(std::ceil(needed)));
}

int MeshBuilder::sweepSegmentsFor(double sweepRad, double radius, double distance) const {
    const int perTurn = sidesFor(radius, distance, kMinSegmentsPerTurn, kSegmentsPerTurn);
    return boundedCount(segmentsOfSweep(sweepRad, perTurn));
}

double MeshBuilder::eyeDistanceToSegment(const glm::dvec3& p0, const glm::dvec3& p1) const {
    const glm::dvec3 d = p1 - p0;
    const double len2 = glm::dot(d, d);
    const double t = len2 > 0 ? std::clamp(glm::dot(detail_.eye - p0, d) / len2, 0.0, 1.0) : 0.0;
    return glm::length(detail_.eye - (p0 + t * d));
}

double MeshBuilder::dashCount(const SegmentPrim& s) {
    if (s.dashLength <= 0) return 0;
    return std::round((glm::length(s.to - s.from) / s.dashLength + 1) / 2);
}

std::size_t MeshBuilder::maxTriangles(const Primitive& primitive) {
    struct Count {
        static std::size_t pieces(double n) { return static_cast<std::size_t>(boundedCount(n)); }
        std::size_t operator()(const ArrowPrim&) const { return 5 * kArrowSides; }  // shaft 2 + cap 1, head 1 + cap 1
        std::size_t operator()(const SegmentPrim& s) const {
            return s.dashLength > 0 ? pieces(dashCount(s)) * kTubeTriangles : kTubeTriangles;
        }
        std::size_t operator()(const ConeSurfacePrim& c) const { return pieces(sweepSegments(c.sweepRad)); }
        std::size_t operator()(const ArcPrim& a) const {
            return pieces(sweepSegments(a.sweepRad)) * 2 * kTubeSides + 2 * kPointTriangles;
        }
        std::size_t operator()(const DiskPrim&) const { return kSegmentsPerTurn; }
        std::size_t operator()(const PointPrim&) const { return kPointTriangles; }
        std::size_t operator()(const BoxPrim&) const { return 12; }
        std::size_t operator()(const PlanePrim&) const { return 2; }
    };
    return std::visit(Count{}, primitive);
}

void orthonormalBasis(const glm::dvec3& n, glm::dvec3& u, glm::dvec3& w) {
    // Pick the world axis least aligned with n, so the basis is stable.
    const glm::dvec3 an = glm::abs(n);
    glm::dvec3 helper = (an.x <= an.y && an.x <= an.z) ? glm::dvec3(1, 0, 0)
                        : (an.y <= an.z)               ? glm::dvec3(0, 1, 0)
                                                       : glm::dvec3(0, 0, 1);
    u = glm::normalize(glm::cross(helper, n));
    w = glm::cross(n, u);
}

template <class Tessellate>
void MeshBuilder::addPlaced(const Placement& placement, Tessellate&& tessellate) {
    if (placement.isIdentity()) {
        tessellate();
        return;
    }
    const bool mirrored = glm::determinant(placement.linear) < 0;
    const ActivePlacement active{placement, (mirrored ? -1.0 : 1.0) * cofactor(placement.linear), mirrored};
    struct Reset {
        const ActivePlacement*& p;
        ~Reset() { p = nullptr; }
    } reset{placement_};
    placement_ = &active;
    tessellate();
}

void MeshBuilder::addPlacedTriangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& na,
                                    const glm::dvec3& nb, const glm::dvec3& nc) {
    const ActivePlacement& p = *placement_;
    const glm::dvec3 pa = p.map.point(a), pb = p.map.point(b), pc = p.map.point(c);
    const glm::dvec3 ma = unitOrUp(p.normalMap * na), mb = unitOrUp(p.normalMap * nb), mc = unitOrUp(p.normalMap * nc);
    if (p.mirrored)
        emitTriangle(pa, pc, pb, ma, mc, mb);
    else
        emitTriangle(pa, pb, pc, ma, mb, mc);
}

void MeshBuilder::addTriangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& na,
                              const glm::dvec3& nb, const glm::dvec3& nc) {
    if (placement_)
        addPlacedTriangle(a, b, c, na, nb, nc);
    else
        emitTriangle(a, b, c, na, nb, nc);
}

void MeshBuilder::emitTriangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& na,
                               const glm::dvec3& nb, const glm::dvec3& nc) {
    vertices_.push_back({glm::vec3(a), glm::vec3(na)});
    vertices_.push_back({glm::vec3(b), glm::vec3(nb)});
    vertices_.push_back({glm::vec3(c), glm::vec3(nc)});
}

void MeshBuilder::addFrustum(const glm::dvec3& p0, double r0, const glm::dvec3& p1, double r1, int sides, bool capStart,
                             bool capEnd) {
    const glm::dvec3 axisVec = p1 - p0;
    const double len = glm::length(axisVec);
    if (len <= 0) return;
    const glm::dvec3 dir = axisVec / len;
    glm::dvec3 u, w;
    orthonormalBasis(dir, u, w);
    // Side normals tilt towards the narrow end by the slope of the side.
    const double slope = (r0 - r1) / len;
    for (int i = 0; i < sides; ++i) {
        const double t0 = 2 * kPi * i / sides, t1 = 2 * kPi * (i + 1) / sides;
        const glm::dvec3 d0 = std::cos(t0) * u + std::sin(t0) * w;
        const glm::dvec3 d1 = std::cos(t1) * u + std::sin(t1) * w;
        const glm::dvec3 n0 = glm::normalize(d0 + slope * dir);
        const glm::dvec3 n1 = glm::normalize(d1 + slope * dir);
        const glm::dvec3 a0 = p0 + r0 * d0, a1 = p0 + r0 * d1;
        const glm::dvec3 b0 = p1 + r1 * d0, b1 = p1 + r1 * d1;
        if (r1 > 0) {
            addTriangle(a0, a1, b1, n0, n1, n1);
            addTriangle(a0, b1, b0, n0, n1, n0);
        } else {
            // Apex: the mid normal keeps the tip shading smooth.
            addTriangle(a0, a1, b1, n0, n1, glm::normalize(n0 + n1));
        }
        if (capStart && r0 > 0) addTriangle(p0, a1, a0, -dir, -dir, -dir);
        if (capEnd && r1 > 0) addTriangle(p1, b0, b1, dir, dir, dir);
    }
}

void MeshBuilder::add(const ArrowPrim& arrow) {
    const glm::dvec3 d = arrow.to - arrow.from;
    const double len = glm::length(d);
    if (len < 1e-12) return;
    const glm::dvec3 dir = d / len;
    double r = arrow.shaftRadius;
    double headLen = kHeadLengthPerShaft * r;
    // A short arrow keeps its head proportions but shrinks so the head is at
    // most 60% of it: it stays an arrow while growing from zero length.
    const double maxHead = 0.6 * len;
    if (headLen > maxHead) {
        r *= maxHead / headLen;
        headLen = maxHead;
    }
    const double headRadius = kHeadRadiusPerShaft * r;
    const glm::dvec3 headBase = arrow.to - headLen * dir;
    // One count for shaft and head, so the head's base meets the shaft's cap.
    const int sides =
        sidesFor(headRadius, eyeDistanceToSegment(arrow.from, arrow.to) - headRadius, kMinArrowSides, kArrowSides);
    addFrustum(arrow.from, r, headBase, r, sides, true, false);
    addFrustum(headBase, headRadius, arrow.to, 0.0, sides, true, false);
}

void MeshBuilder::add(const SegmentPrim& s) {
    const glm::dvec3 d = s.to - s.from;
    const double len = glm::length(d);
    if (len < 1e-12) return;
    const int sides = sidesFor(s.radius, eyeDistanceToSegment(s.from, s.to) - s.radius, kMinTubeSides, kTubeSides);
    if (s.dashLength <= 0) {
        addFrustum(s.from, s.radius, s.to, s.radius, sides, true, true);
        return;
    }
    // Dash and gap of equal length, starting and ending with a dash.
    const int dashes = boundedCount(dashCount(s));
    const double period = len / (2 * dashes - 1);
    for (int i = 0; i < dashes; ++i) {
        const double a = 2 * i * period, b = a + period;
        addFrustum(s.from + d * (a / len), s.radius, s.from + d * (b / len), s.radius, sides, true, true);
    }
}

void MeshBuilder::add(const ConeSurfacePrim& cone) {
    addPlaced(cone.placement, [&] { addConeUnplaced(cone); });
}

void MeshBuilder::addConeUnplaced(const ConeSurfacePrim& cone) {
    if (std::abs(cone.sweepRad) < 1e-9 || glm::length(cone.startEdge) < 1e-12) return;
    const glm::dvec3 a = cone.unitAxis;
    // The rim's circle; the whole surface lies within |edge| of the apex.
    const double rimRadius = glm::length(cone.startEdge - glm::dot(cone.startEdge, a) * a);
    const int n =
        sweepSegmentsFor(cone.sweepRad, rimRadius, glm::length(detail_.eye - cone.apex) - glm::length(cone.startEdge));
    // Rim points follow the exact rotation the scene describes.
    std::vector<glm::dvec3> rim;
    rim.reserve(static_cast<std::size_t>(n) + 1);
    for (int i = 0; i <= n; ++i) rim.push_back(cone.apex + math::rotateAbout(cone.startEdge, a, cone.sweepRad * i / n));
    // Shading normal of the exact cone at each rim point: perpendicular to the
    // generator and to the tangent of the rim circle.
    const double sign = cone.sweepRad >= 0 ? 1.0 : -1.0;
    auto normalAt = [&](const glm::dvec3& edge) {
        // Same orientation as the triangles' winding (apex, rim i, rim i+1).
        const glm::dvec3 tangent = sign * glm::cross(a, edge);
        glm::dvec3 nrm = glm::cross(edge, tangent);
        const double l = glm::length(nrm);
        return l > 1e-12 ? nrm / l : a;
    };
    for (std::size_t i = 0; i + 1 < rim.size(); ++i) {
        const glm::dvec3 e0 = rim[i] - cone.apex, e1 = rim[i + 1] - cone.apex;
        const glm::dvec3 n0 = normalAt(e0), n1 = normalAt(e1);
        addTriangle(cone.apex, rim[i], rim[i + 1], glm::normalize(n0 + n1), n0, n1);
    }
}

void MeshBuilder::add(const ArcPrim& arc) {
    addPlaced(arc.placement, [&] { addArcUnplaced(arc); });
}

void MeshBuilder::addArcUnplaced(const ArcPrim& arc) {
    const double radius = glm::length(arc.startRadial);
    if (std::abs(arc.sweepRad) < 1e-9 || radius < 1e-12) return;
    const double r = arc.tubeRadius;
    // No point of the tube is nearer the eye than this.
    const double nearest = glm::length(detail_.eye - arc.center) - radius - r;
    const int n = sweepSegmentsFor(arc.sweepRad, radius, nearest);
    const int sides = sidesFor(r, nearest, kMinTubeSides, kTubeSides);
    const glm::dvec3 axis = arc.unitNormal;
    std::vector<glm::dvec3> ring;
    ring.reserve(static_cast<std::size_t>(n) + 1);
    for (int i = 0; i <= n; ++i) ring.push_back(math::rotateAbout(arc.startRadial, axis, arc.sweepRad * i / n));
    for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
        // A tube around the arc: a cross-section circle in the plane spanned by
        // the radial direction and the normal at each end.
        const glm::dvec3 radial0 = ring[i] / radius, radial1 = ring[i + 1] / radius;
        for (int k = 0; k < sides; ++k) {
            const double t0 = 2 * kPi * k / sides, t1 = 2 * kPi * (k + 1) / sides;
            const glm::dvec3 n00 = std::cos(t0) * radial0 + std::sin(t0) * axis;
            const glm::dvec3 n01 = std::cos(t1) * radial0 + std::sin(t1) * axis;
            const glm::dvec3 n10 = std::cos(t0) * radial1 + std::sin(t0) * axis;
            const glm::dvec3 n11 = std::cos(t1) * radial1 + std::sin(t1) * axis;
            const glm::dvec3 p00 = arc.center + ring[i] + r * n00, p01 = arc.center + ring[i] + r * n01;
            const glm::dvec3 p10 = arc.center + ring[i + 1] + r * n10, p11 = arc.center + ring[i + 1] + r * n11;
            addTriangle(p00, p10, p11, n00, n10, n11);
            addTriangle(p00, p11, p01, n00, n11, n01);
        }
    }
    // Round the ends so the growing tip looks finished.
    add(PointPrim{arc.center + ring.front(), r, arc.material});
    add(PointPrim{arc.center + ring.back(), r, arc.material});
}

void MeshBuilder::add(const DiskPrim& disk) {
    addPlaced(disk.placement, [&] { addDiskUnplaced(disk); });
}

void MeshBuilder::addDiskUnplaced(const DiskPrim& disk) {
    if (disk.radius <= 0) return;
    glm::dvec3 u, w;
    orthonormalBasis(disk.unitNormal, u, w);
    const int n = sidesFor(disk.radius, glm::length(detail_.eye - disk.center) - disk.radius, kMinSegmentsPerTurn,
                           kSegmentsPerTurn);
    const glm::dvec3 nrm = disk.unitNormal;
    for (int i = 0; i < n; ++i) {
        const double t0 = 2 * kPi * i / n, t1 = 2 * kPi * (i + 1) / n;
        const glm::dvec3 p0 = disk.center + disk.radius * (std::cos(t0) * u + std::sin(t0) * w);
        const glm::dvec3 p1 = disk.center + disk.radius * (std::cos(t1) * u + std::sin(t1) * w);
        addTriangle(disk.center, p0, p1, nrm, nrm, nrm);
    }
}

void MeshBuilder::add(const BoxPrim& box) {
    const glm::dvec3 center = box.origin + 0.5 * (box.edges[0] + box.edges[1] + box.edges[2]);
    for (int axis = 0; axis < 3; ++axis) {
        const glm::dvec3& u = box.edges[(axis + 1) % 3];
        const glm::dvec3& w = box.edges[(axis + 2) % 3];
        for (double side : {0.0, 1.0}) {
            const glm::dvec3 p0 = box.origin + side * box.edges[axis];
            glm::dvec3 n = glm::cross(u, w);
            if (glm::length(n) < 1e-12) continue;  // a face flattened to a line
            n = glm::normalize(n);
            // Outward: away from the box's centre.
            if (glm::dot(n, p0 + 0.5 * (u + w) - center) < 0) n = -n;
            addTriangle(p0, p0 + u, p0 + u + w, n, n, n);
            addTriangle(p0, p0 + u + w, p0 + w, n, n, n);
        }
    }
}

void MeshBuilder::add(const PlanePrim& plane) {
    const glm::dvec3 n = glm::cross(plane.halfU, plane.halfV);
    const double len = glm::length(n);
    if (len < 1e-12) return;  // flattened to a line or a point: nothing to fill
    const glm::dvec3 nrm = n / len;
    const glm::dvec3 &c = plane.center, &u = plane.halfU, &v = plane.halfV;
    // Counter-clockwise about u x v, so the front face is the side nrm points to.
    addTriangle(c - u - v, c + u - v, c + u + v, nrm, nrm, nrm);
    addTriangle(c - u - v, c + u + v, c - u + v, nrm, nrm, nrm);
}

void MeshBuilder::add(const PointPrim& point) {
    const double nearest = glm::length(detail_.eye - point.position) - point.radius;
    const int slices = sidesFor(point.radius, nearest, kMinPointSlices, kPointSlices);
    // Stacks span half a turn: about half the slices, in proportion to the full detail's.
    const int stacks =
        std::clamp((slices * kPointStacks + kPointSlices - 1) / kPointSlices, kMinPointStacks, kPointStacks);
    auto at = [&](int i, int j) {
        const double phi = kPi * i / stacks, lam = 2 * kPi * j / slices;
        return glm::dvec3(std::sin(phi) * std::cos(lam), std::sin(phi) * std::sin(lam), std::cos(phi));
    };
    for (int i = 0; i < stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            const glm::dvec3 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            const glm::dvec3 p = point.position;
            const double r = point.radius;
            if (i > 0) addTriangle(p + r * a, p + r * b, p + r * d, a, b, d);
            if (i < stacks - 1) addTriangle(p + r * b, p + r * c, p + r * d, b, c, d);
        }
}

}  // namespace cgem::render
