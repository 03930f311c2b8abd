// label: text beside a point in 3D, drawn over the picture.
#include "scene/objects/build.hpp"

namespace cgem::scene {
namespace {

KindSpec kind("label", "text beside a 3D point");
const auto at = kind.requiredVector("at", "the point it names");
const auto decimals = kind.count("decimals", 3, 0, 12, "decimals of live numbers");
const auto text = kind.text("text", true, "the text (markup, live `${...}` values)", decimals);
const auto offset = kind.screenPoint("offset", {0, 0}, "[0, 0]",
                                     "pins it at [dx, dy] pixels (at 720 rows) from the point; without it, it is "
                                     "placed automatically, centred on the point when nothing is in the way");
const auto size = kind.number("size", 30, "30", "text size, pixels at 720 rows");

void build(const Props& p, Builder& b) {
    const glm::dvec3 where = p[at];
    // Given an offset, the text stays where it says; otherwise placement may move it off what it names.
    b.out.labels.push_back(LabelPrim{p[text], where, where, p[offset], p[size], p.material(), !p.has(offset)});
}

const bool stepsSet = (kind.build = build, true);

}  // namespace

const KindSpec& kind_label() { return kind; }

}  // namespace cgem::scene
