#pragma once
// One evaluated frame, as plain data: what to draw and from where, every
// position in world space (right-handed, z up). The scene evaluator produces
// it; the renderer consumes it. No GL, no scene-file concepts.
#include "core/image.hpp"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace cgem {

// Display colour, components in [0, 1] (sRGB-encoded, as in the scene file).
struct Color {
    float r = 0, g = 0, b = 0;
    friend bool operator==(const Color&, const Color&) = default;
};

// `over` laid on `dst` with coverage `alpha` in [0, 1]; dst's alpha is kept
// (pictures are opaque). Shared by every 2D overlay so they blend alike.
inline Rgba8 blendOver(Rgba8 dst, Color over, double alpha) {
    auto mix = [alpha](std::uint8_t d, float c) {
        return static_cast<std::uint8_t>(std::lround(d + (c * 255.0 - d) * alpha));
    };
    return {mix(dst.r, over.r), mix(dst.g, over.g), mix(dst.b, over.b), dst.a};
}

struct CameraView {
    glm::dvec3 eye{6, 4, 3};
    glm::dvec3 target{0, 0, 0};
    glm::dvec3 upHint{0, 0, 1};  // need not be perpendicular to the view direction
    double fovYDeg = 30.0;
    friend bool operator==(const CameraView&, const CameraView&) = default;
};

// An affine map x -> linear x + shift: how a transformed copy of a group
// places its primitives. Surfaces that a general linear map does not keep in
// their own form (an arc may become an ellipse) carry it to the tessellator.
struct Placement {
    glm::dmat3 linear{1.0};
    glm::dvec3 shift{0.0};
    bool isIdentity() const { return linear == glm::dmat3(1.0) && shift == glm::dvec3(0.0); }
    glm::dvec3 point(const glm::dvec3& p) const { return linear * p + shift; }
    glm::dvec3 direction(const glm::dvec3& d) const { return linear * d; }
    // This map after `first`: x -> this(first(x)).
    Placement after(const Placement& first) const { return {linear * first.linear, linear * first.shift + shift}; }
    friend bool operator==(const Placement&, const Placement&) = default;
};

// Common look of every primitive.
struct Material {
    Color color;
    double opacity = 1.0;  // 1 opaque, 0 invisible
    friend bool operator==(const Material&, const Material&) = default;
};

// A shaded 3D arrow: a cylinder shaft and a cone head ending exactly at `to`.
struct ArrowPrim {
    glm::dvec3 from{0}, to{0};
    double shaftRadius = 0.02;  // world units; the head scales with it
    Material material;
    // Seen within a few degrees of the line of sight an arrow reads as a
    // ball; marked, the overlay draws the textbook sign over it there
    // (a circled dot pointing at the viewer, a circled cross pointing away).
    bool markEndOn = false;
    friend bool operator==(const ArrowPrim&, const ArrowPrim&) = default;
};

// A cylinder between two points (guide lines); dashLength > 0 makes it dashed.
struct SegmentPrim {
    glm::dvec3 from{0}, to{0};
    double radius = 0.01;
    double dashLength = 0.0;
    Material material;
    friend bool operator==(const SegmentPrim&, const SegmentPrim&) = default;
};

// The surface swept by the segment apex->apex+startEdge when it turns about
// unitAxis (through apex) by sweepRad. Drawn two-sided.
struct ConeSurfacePrim {
    glm::dvec3 apex{0};
    glm::dvec3 unitAxis{0, 0, 1};
    glm::dvec3 startEdge{1, 0, 0};
    double sweepRad = 0.0;
    Material material;
    Placement placement;  // applied to the tessellated surface (identity unless a copy)
    friend bool operator==(const ConeSurfacePrim&, const ConeSurfacePrim&) = default;
};

// A circular arc drawn as a tube: from center+startRadial, turning about
// unitNormal (right-handed) by sweepRad.
struct ArcPrim {
    glm::dvec3 center{0};
    glm::dvec3 unitNormal{0, 0, 1};
    glm::dvec3 startRadial{1, 0, 0};
    double sweepRad = 0.0;
    double tubeRadius = 0.01;
    Material material;
    Placement placement;  // applied to the tessellated surface (identity unless a copy)
    friend bool operator==(const ArcPrim&, const ArcPrim&) = default;
};

// A flat disk (two-sided), e.g. the plane perpendicular to the axis.
struct DiskPrim {
    glm::dvec3 center{0};
    glm::dvec3 unitNormal{0, 0, 1};
    double radius = 1.0;
    Material material;
    Placement placement;  // applied to the tessellated surface (identity unless a copy)
    friend bool operator==(const DiskPrim&, const DiskPrim&) = default;
};

// A small sphere marking a point.
struct PointPrim {
    glm::dvec3 position{0};
    double radius = 0.04;
    Material material;
    friend bool operator==(const PointPrim&, const PointPrim&) = default;
};

// A parallelepiped: the corner `origin` plus every combination of the three
// edge vectors (the image of a unit cube under a matrix whose columns are the
// edges). Faces are flat and drawn two-sided, so even a flattened box shows.
struct BoxPrim {
    glm::dvec3 origin{0};
    glm::dvec3 edges[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    Material material;
    friend bool operator==(const BoxPrim&, const BoxPrim&) = default;
};

// A flat parallelogram patch center +- halfU +- halfV (a plane seen in part),
// drawn two-sided like the disk.
struct PlanePrim {
    glm::dvec3 center{0};
    glm::dvec3 halfU{1, 0, 0}, halfV{0, 1, 0};
    Material material;
    friend bool operator==(const PlanePrim&, const PlanePrim&) = default;
};

// What DrawList::whereEach and whereDrawn look up (see DrawnBy below).
// Declared before the type Primitive: GCC's -Wshadow takes a scoped
// enumerator for a shadow of a namespace name declared ahead of it.
enum class DrawnItem { Primitive, Label, Text, Matrix };

using Primitive =
    std::variant<ArrowPrim, SegmentPrim, ConeSurfacePrim, ArcPrim, DiskPrim, PointPrim, BoxPrim, PlanePrim>;

// Text drawn over the 3D picture, so it never hides under geometry. Placed
// beside a world-space anchor: when `awayFrom` differs from the anchor (e.g. an
// arrow's tail), the label sits beyond the anchor on the screen, continuing the
// line awayFrom -> anchor; otherwise it is centred on the anchor plus offsetPx.
struct LabelPrim {
    std::string markup;  // see text/markup.hpp: **v**_⊥, *θ*, ...
    glm::dvec3 anchor{0};
    glm::dvec3 awayFrom{0};
    glm::dvec2 offsetPx{0, 0};  // x right, y down, in pixels at 720 rows
    double sizePx = 30;  // em size in pixels at 720 rows; scales with the frame
    Material material;
    // An automatic label may be moved around its anchor by label placement
    // (render/label_placement.hpp), which writes where its centre goes,
    // relative to the anchor on the screen, in pixels at 720 rows. Unplaced,
    // the overlay uses the rule above.
    bool autoPlace = false;
    std::optional<glm::dvec2> placedPx;
    friend bool operator==(const LabelPrim&, const LabelPrim&) = default;
};

// Text fixed to the screen (titles, live formulas, matrix entries). Position in
// pixels at 720 rows from the top-left corner; negative x or y count from the
// right or bottom edge. The anchor says which point of the text's box sits there.
enum class HAlign { Left, Center, Right };
enum class VAlign { Top, Middle, Bottom };

struct ScreenText {
    std::string markup;
    glm::dvec2 positionPx{0, 0};
    HAlign halign = HAlign::Left;
    VAlign valign = VAlign::Top;
    double sizePx = 30;
    Material material;
    friend bool operator==(const ScreenText&, const ScreenText&) = default;
};

// A filled rectangle on the screen (matrix brackets, rules), same units.
struct ScreenRect {
    glm::dvec2 topLeftPx{0, 0};
    glm::dvec2 sizePx{0, 0};
    Material material;
    friend bool operator==(const ScreenRect&, const ScreenRect&) = default;
};

// A bracketed 3x3 matrix on the screen: entries already formatted, one colour
// per column, an optional label to the left of the brackets. Position and
// anchor as for ScreenText; the overlay lays it out (cells sized for
// `decimals`).
struct ScreenMatrix {
    std::array<std::array<std::string, 3>, 3> entries;  // [row][column]
    std::array<Color, 3> columnColors;
    std::string label;  // markup; empty: none
    glm::dvec2 positionPx{40, 40};
    HAlign halign = HAlign::Left;
    VAlign valign = VAlign::Top;
    double sizePx = 28;
    int decimals = 3;
    Material material;
    friend bool operator==(const ScreenMatrix&, const ScreenMatrix&) = default;
};

// Which object drew what, for messages: each entry covers the primitives,
// labels, texts and matrices up to its ends (exclusive) that follow the entry
// before it. Entries are the innermost objects that drew into the frame (a
// copy's shapes are the copy's).
struct DrawnBy {
    std::string where;  // file:line:column of the object
    std::size_t primitivesEnd = 0, labelsEnd = 0, textsEnd = 0, matricesEnd = 0;
    friend bool operator==(const DrawnBy&, const DrawnBy&) = default;
};

// Two frames that compare equal draw the same pixels (the renderer is
// deterministic), so a hold need not be drawn again.
struct DrawList {
    Color background{1, 1, 1};
    CameraView camera;
    std::vector<Primitive> primitives;
    std::vector<LabelPrim> labels;
    std::vector<ScreenText> texts;
    std::vector<ScreenRect> rects;
    std::vector<ScreenMatrix> matrices;
    std::vector<DrawnBy> drawnBy;  // may be empty (hand-built frames)

    // Where the object that drew each of the first `count` items of that
    // kind is ("" when unknown), in one pass: for every label or shape of a
    // large frame, where whereDrawn for each would be quadratic.
    std::vector<std::string> whereEach(DrawnItem item, std::size_t count) const {
        std::vector<std::string> out(count);
        std::size_t begin = 0;
        for (const DrawnBy& d : drawnBy) {
            const std::size_t end = std::min(count, endOf(d, item));
            for (std::size_t i = begin; i < end; ++i) out[i] = d.where;
            begin = std::max(begin, end);
        }
        return out;
    }

    // Where the object that drew item `index` of that kind is; "" when unknown.
    std::string whereDrawn(DrawnItem item, std::size_t index) const {
        for (const DrawnBy& d : drawnBy)
            if (index < endOf(d, item)) return d.where;
        return "";
    }

    static std::size_t endOf(const DrawnBy& d, DrawnItem item) {
        return item == DrawnItem::Primitive ? d.primitivesEnd
               : item == DrawnItem::Label   ? d.labelsEnd
               : item == DrawnItem::Text    ? d.textsEnd
                                            : d.matricesEnd;
    }
    friend bool operator==(const DrawList&, const DrawList&) = default;
};

}  // namespace cgem
