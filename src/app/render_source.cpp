#include "app/render_source.hpp"

#include "build/sha256.hpp"
#include "scene/render_identity.hpp"

namespace cgem::app {

std::string renderSourceId(const std::string& sceneText, const scene::Settings& s, const FrameOptions& fo) {
    build::Sha256 h;
    h.addField(scene::renderIdentity(sceneText));
    h.addField(std::to_string(s.width) + "x" + std::to_string(s.height) + "@" + std::to_string(s.fps));
    for (const std::string& option : {fo.quality, fo.codec, fo.crf ? std::to_string(*fo.crf) : std::string(),
                                      fo.bitrate, fo.aa, std::to_string(fo.samples)})
        h.addField(option);
    return h.hex().substr(0, 16);
}

}  // namespace cgem::app
