#include "scene/render_identity.hpp"

#include <yaml-cpp/yaml.h>

namespace cgem::scene {

std::string renderIdentity(const std::string& yamlText) {
    YAML::Node doc = YAML::Load(yamlText);
    if (doc.IsMap() && doc["settings"] && doc["settings"].IsMap()) doc["settings"].remove("output");
    YAML::Emitter out;
    out.SetMapFormat(YAML::Block);
    out.SetSeqFormat(YAML::Block);
    out << doc;
    return out.c_str();
}

}  // namespace cgem::scene
