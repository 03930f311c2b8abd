#include "core/placement.hpp"

namespace cgem {

ArrowPrim placed(const Placement& placement, const ArrowPrim& arrow) {
    ArrowPrim out = arrow;
    out.from = placement.point(arrow.from);
    out.to = placement.point(arrow.to);
    return out;
}

SegmentPrim placed(const Placement& placement, const SegmentPrim& segment) {
    SegmentPrim out = segment;
    out.from = placement.point(segment.from);
    out.to = placement.point(segment.to);
    return out;
}

namespace {
// Surfaces a linear map does not keep in their own form carry the map to the tessellator.
template <class Surface>
Surface carrying(const Placement& placement, const Surface& surface) {
    Surface out = surface;
    out.placement = placement.after(surface.placement);
    return out;
}
}  // namespace

ConeSurfacePrim placed(const Placement& placement, const ConeSurfacePrim& cone) { return carrying(placement, cone); }
ArcPrim placed(const Placement& placement, const ArcPrim& arc) { return carrying(placement, arc); }
DiskPrim placed(const Placement& placement, const DiskPrim& disk) { return carrying(placement, disk); }

PointPrim placed(const Placement& placement, const PointPrim& point) {
    PointPrim out = point;
    out.position = placement.point(point.position);
    return out;
}

BoxPrim placed(const Placement& placement, const BoxPrim& box) {
    // The image of origin + M [0,1]^3 under x -> Lx + s is L origin + s + (L M) [0,1]^3.
    BoxPrim out = box;
    out.origin = placement.point(box.origin);
    for (int i = 0; i < 3; ++i) out.edges[i] = placement.direction(box.edges[i]);
    return out;
}

PlanePrim placed(const Placement& placement, const PlanePrim& plane) {
    PlanePrim out = plane;
    out.center = placement.point(plane.center);
    out.halfU = placement.direction(plane.halfU);
    out.halfV = placement.direction(plane.halfV);
    return out;
}

Primitive placedPrimitive(const Placement& placement, const Primitive& primitive) {
    return std::visit([&](const auto& prim) -> Primitive { return placed(placement, prim); }, primitive);
}

LabelPrim placed(const Placement& placement, const LabelPrim& label) {
    LabelPrim out = label;
    out.anchor = placement.point(label.anchor);
    out.awayFrom = placement.point(label.awayFrom);
    return out;
}

}  // namespace cgem
