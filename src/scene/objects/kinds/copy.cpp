// copy: another object or group drawn again under a matrix (rotation,
// reflection, any linear map) and a shift: "the cube and its image".
#include "core/placement.hpp"
#include "scene/objects/build.hpp"

namespace cgem::scene {
namespace {

KindSpec kind("copy",
              "that object (or group) as it is now, mapped by `transform` and moved by `shift`; a reflection (det −1) "
              "keeps the image's faces and orientation correct");
const auto of = kind.objectRef("of", "the id of the object or group it copies");
const auto transform = kind.matrix("transform", "the linear map, e.g. {rotation: {axis: a, angle: theta}} (identity)");
const auto shift = kind.vector("shift", glm::dvec3(0), "", "moves the image after the map");
const auto labels = kind.boolean("labels", false, "copy the labels too (their anchors follow the map)");

void build(const Props& p, Builder& b) {
    const ObjectDef* original = b.find(p[of]);
    if (!original) p.fail("copy of '" + p[of] + "': no object has that id");
    Placement placement;
    if (p.has(transform)) placement.linear = p[transform];
    placement.shift = p[shift];
    DrawList image;
    b.draw(*original, p.time(), image, p.opacity());
    for (const Primitive& prim : image.primitives) b.out.primitives.push_back(placedPrimitive(placement, prim));
    if (p[labels])
        for (const LabelPrim& l : image.labels) b.out.labels.push_back(placed(placement, l));
}

void check(const KindCheck& c) {
    if (!c.given(of)) return;  // reported as a missing required property
    const std::string& id = std::get<std::string>(c[of].fixed);
    const ObjectDef* original = c.find(id);
    if (!original)
        c.error(c[of].loc, "copy of '" + id + "': no object has that id");
    else if (original == &c.def)
        c.error(c[of].loc, "a copy cannot copy itself");
    else if (original->kind == c.def.kind)
        c.error(c[of].loc, "a copy cannot copy another copy (copy its original)");
    else if (c.reaches(*original, c.def))
        c.error(c[of].loc, "copy of '" + id + "' would draw itself: drawing '" + id + "' draws this copy again");
}

const bool stepsSet = (kind.takesColor = false, kind.check = check, kind.build = build, true);

}  // namespace

const KindSpec& kind_copy() { return kind; }

}  // namespace cgem::scene
