#include "scene/load_yaml.hpp"

#include "scene/evaluate.hpp"
#include "scene/yaml/reader.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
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

std::string readSceneFile(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": error: is a directory, not a scene file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": error: cannot open scene file: " + std::strerror(errno));
    // Read at most one byte past the limit, so /dev/zero or an endless pipe
    // stops at the limit instead of filling memory.
    std::string text;
    char chunk[65536];
    while (text.size() <= kMaxSceneFileBytes && in.read(chunk, sizeof chunk).gcount() > 0)
        text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (in.bad()) throw InputError(path + ": error: cannot read scene file: " + std::strerror(errno));
    if (text.size() > kMaxSceneFileBytes)
        throw InputError(path + ": error: scene file is larger than the limit of " +
                         std::to_string(kMaxSceneFileBytes) + " bytes");
    return text;
}

Scene loadSceneFile(const std::string& path, const WarningSink& warn, std::string* textRead) {
    std::string text = readSceneFile(path);
    Scene scene = loadSceneString(text, path, warn);
    if (textRead) *textRead = std::move(text);
    return scene;
}

}  // namespace cgem::scene
