// group: objects that appear, fade and are copied together.
#include "scene/objects/build.hpp"

namespace cgem::scene {
namespace {

KindSpec kind("group",
              "its objects, drawn as if listed in its place; its `opacity` and `show` apply to all of them, and "
              "`copy` or `ghost` can name it");
const auto objects = kind.objects("objects", "a list of objects, as under `objects:`");

// The children as if listed here, faded by the group's own opacity and timeline.
void build(const Props& p, Builder& b) {
    (void)objects;  // the children are ObjectDef::children; the handle declares the key
    const double opacity = p.opacity();
    for (const ObjectDef& child : p.def().children) b.draw(child, p.time(), b.out, opacity);
}

const bool stepsSet = (kind.takesColor = false, kind.build = build, true);

}  // namespace

const KindSpec& kind_group() { return kind; }

}  // namespace cgem::scene
