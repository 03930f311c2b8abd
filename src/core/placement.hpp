#pragma once
// A Placement applied to draw-list primitives: how a copy of a group under a
// rotation, reflection or any affine map is drawn. Pure functions of plain data.
#include "core/draw_list.hpp"

namespace cgem {

// Points are mapped, and directions by the linear part; sizes that are radii
// (arrow shaft, segment, point) stay as they are. A box or a plane maps to a
// box or a plane exactly. Cones, arcs and disks would leave their own form
// under a general map, so they carry it: their placement becomes
// `placement` after theirs, applied when they are tessellated.
ArrowPrim placed(const Placement& placement, const ArrowPrim& arrow);
SegmentPrim placed(const Placement& placement, const SegmentPrim& segment);
ConeSurfacePrim placed(const Placement& placement, const ConeSurfacePrim& cone);
ArcPrim placed(const Placement& placement, const ArcPrim& arc);
DiskPrim placed(const Placement& placement, const DiskPrim& disk);
PointPrim placed(const Placement& placement, const PointPrim& point);
BoxPrim placed(const Placement& placement, const BoxPrim& box);
PlanePrim placed(const Placement& placement, const PlanePrim& plane);
// Any kind, by its overload above. Named apart so that a new kind without an
// overload fails to compile instead of converting to Primitive and recursing.
Primitive placedPrimitive(const Placement& placement, const Primitive& primitive);

// A label follows its anchor (and the point it points away from); its text
// stays upright on the screen.
LabelPrim placed(const Placement& placement, const LabelPrim& label);

}  // namespace cgem
