// ghost: a faded copy of another object as it was at an earlier time.
#include "scene/numbers.hpp"
#include "scene/objects/build.hpp"

namespace cgem::scene {
namespace {

KindSpec kind("ghost",
              "a faded copy of that object (or group) as it was at `time`, drawn for the whole scene (fade it in "
              "with an opacity track or `show` to show it only later)");
const auto of = kind.objectRef("of", "the id of the object it copies");
const auto time = kind.seconds("time", 0, "the moment it copies");

void build(const Props& p, Builder& b) {
    const ObjectDef* original = b.find(p[of]);
    if (!original) p.fail("ghost of '" + p[of] + "': no object has that id");
    DrawList copy;
    b.draw(*original, p[time], copy, 1.0);
    const double opacity = p.opacity();
    for (Primitive& prim : copy.primitives) {
        std::visit([&](auto& q) { q.material.opacity *= opacity; }, prim);
        b.out.primitives.push_back(prim);
    }
}

void check(const KindCheck& c) {
    if (!c.given(of)) return;  // reported as a missing required property
    const std::string& id = std::get<std::string>(c[of].fixed);
    const ObjectDef* original = c.find(id);
    if (!original)
        c.error("ghost of '" + id + "': no object has that id");
    else if (original->kind == c.def.kind)
        c.error("a ghost cannot copy another ghost");
    else if (c.reaches(*original, c.def))
        c.error("ghost of '" + id + "' would draw itself: drawing '" + id + "' draws this ghost again");
    if (!c.given(time)) return;
    const double t = std::get<double>(c[time].fixed);
    if (t > c.scene.settings.durationSec)
        c.error(c[time].loc, "ghost time " + seconds(t) + " is after the end of the scene (" +
                                 seconds(c.scene.settings.durationSec) + ")");
}

const bool stepsSet =
    (kind.takesColor = false, kind.defaultOpacity = 0.3, kind.check = check, kind.build = build, true);

}  // namespace

const KindSpec& kind_ghost() { return kind; }

}  // namespace cgem::scene
