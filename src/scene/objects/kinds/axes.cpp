// axes: the coordinate axes as gray arrows with their letters.
#include "scene/objects/build.hpp"

namespace cgem::scene {
namespace {

KindSpec kind("axes", "the coordinate axes");
const auto length = kind.number("length", 1.5, "1.5", "length of each axis");
const auto radius = kind.number("radius", 0.012, "0.012", "shaft radius");
const auto labels = kind.texts3("labels", {"*x*", "*y*", "*z*"}, "`[\"*x*\", \"*y*\", \"*z*\"]`",
                                "texts at the x, y, z tips, or `none`");
const auto labelSize = kind.number("label_size", 24, "24", "label size, pixels at 720 rows");
const auto which = kind.letters("which", "xyz", "which axes to draw, e.g. `xy` for a plane");

void build(const Props& p, Builder& b) {
    const double len = p[length];
    const double r = p[radius];
    const Material m = p.material();
    // The letters a shade darker than the shafts: thin gray text fades into a
    // light background at small sizes, where a gray shaft still reads.
    Material letters = m;
    letters.color = {m.color.r * 0.7f, m.color.g * 0.7f, m.color.b * 0.7f};
    const std::string shown = p[which];
    const std::vector<std::string> tips = p[labels];
    const glm::dvec3 unit[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (size_t i = 0; i < 3; ++i) {
        if (shown.find("xyz"[i]) == std::string::npos) continue;
        b.out.primitives.push_back(ArrowPrim{glm::dvec3(0), len * unit[i], r, m, true});
        if (!tips.empty())
            b.out.labels.push_back(
                LabelPrim{tips[i], len * unit[i], glm::dvec3(0), glm::dvec2(0), p[labelSize], letters, true});
    }
}

const bool stepsSet = (kind.defaultColor = "gray", kind.build = build, true);

}  // namespace

const KindSpec& kind_axes() { return kind; }

}  // namespace cgem::scene
