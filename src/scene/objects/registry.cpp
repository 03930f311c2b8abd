// The object kinds: one file each in objects/kinds/; the build generates the
// list from the file names (kinds/NAME.cpp defines kind_NAME()), so adding a
// kind is adding its file.
#include "scene/objects/schema.hpp"

namespace cgem::scene {

#include "scene/registered_kinds_decl.inc"

const std::vector<const KindSpec*>& objectKinds() {
    static const std::vector<const KindSpec*> kinds = {
#include "scene/registered_kinds_list.inc"
    };
    return kinds;
}

const KindSpec* findKind(const std::string& name) {
    for (const KindSpec* k : objectKinds())
        if (k->name == name) return k;
    return nullptr;
}

}  // namespace cgem::scene
