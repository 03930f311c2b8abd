// arrow: a shaded 3D arrow, with an optional label beyond its tip.
#include "scene/objects/build.hpp"

#include <algorithm>

namespace cgem::scene {
namespace {

KindSpec kind("arrow", "a shaded 3D arrow: shaft and head");
const auto from = kind.vector("from", glm::dvec3(0), "", "the tail");
const auto to = kind.requiredVector("to", "the tip");
const auto radius = kind.number("radius", 0.025, "0.025", "shaft radius; the head scales with it");
const auto grow = kind.number("grow", 1.0, "1", "0..1: draws the arrow on from the tail");
const auto decimals = kind.count("decimals", 3, 0, 12, "decimals of live numbers in the label");
const auto label = kind.text("label", false, "text just beyond the tip", decimals);
const auto labelSize = kind.number("label_size", 30, "30", "label size, pixels at 720 rows");
const auto offset = kind.screenPoint("offset", {0, 0}, "[0, 0]",
                                     "pins the label at [dx, dy] pixels (at 720 rows) from where it would go; "
                                     "without it the label is placed automatically");
const auto markEndOn =
    kind.boolean("mark_end_on", true, "seen end-on, drawn with ⊙ (towards the viewer) or ⊗ (away) over it");

void build(const Props& p, Builder& b) {
    const glm::dvec3 tail = p[from];
    const glm::dvec3 head = p[to];
    const double g = std::clamp(p[grow], 0.0, 1.0);
    const glm::dvec3 tip = tail + g * (head - tail);
    const Material m = p.material();
    b.out.primitives.push_back(ArrowPrim{tail, tip, p[radius], m, p[markEndOn]});
    // Given an offset, the label stays where it says; otherwise placement may move it.
    if (p.has(label) && g > 0)
        b.out.labels.push_back(LabelPrim{p[label], tip, tail, p[offset], p[labelSize], m, !p.has(offset)});
}

const bool stepsSet = (kind.build = build, true);

}  // namespace

const KindSpec& kind_arrow() { return kind; }

}  // namespace cgem::scene
