#include "scene/load_yaml.hpp"

#include "scene/evaluate.hpp"
#include "scene/yaml/reader.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace cgem::scene {

Scene readSceneString(const std::string& text, const std::string& fileName, const WarningSink& warn) {
    if (text.size() > kMaxSceneFileBytes)
        throw InputError(fileName + ": error: scene file is " + std::to_string(text.size()) + " bytes; the limit is " +
                         std::to_string(kMaxSceneFileBytes));
    return yaml::SceneReader(fileName, warn).read(text);
}

Scene loadSceneString(const std::string& text, const std::string& fileName, const WarningSink& warn) {
    Scene scene = readSceneString(text, fileName, warn);
    // The first and last frames, once: catches zero axes early and reports
    // non-unit axes at load time, with their positions.
    evaluate(scene, 0.0, warn);
    evaluate(scene, scene.settings.durationSec, warn);
    return scene;
}

Scene loadSceneFile(const std::string& path, const WarningSink& warn) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": error: cannot open scene file: " + std::strerror(errno));
    in.seekg(0, std::ios::end);
    const auto size = static_cast<std::size_t>(std::max<std::streamoff>(0, in.tellg()));
    if (size > kMaxSceneFileBytes)
        throw InputError(path + ": error: scene file is " + std::to_string(size) + " bytes; the limit is " +
                         std::to_string(kMaxSceneFileBytes));
    in.seekg(0);
    std::ostringstream text;
    text << in.rdbuf();
    return loadSceneString(text.str(), path, warn);
}

}  // namespace cgem::scene
