#include "scene/palette.hpp"
#include "scene/yaml/reader.hpp"

namespace cgem::scene::yaml {

// The scene's own colour names, declared once: colors: {parallel: green, ...}
void SceneReader::readColors(const YAML::Node& n) {
    if (!n.IsMap()) return error(n, "colors must be a mapping of name: colour");
    for (auto it = n.begin(); it != n.end(); ++it) {
        const std::string name = it->first.Scalar();
        if (reportIfEmpty(it->first, it->second, "colour")) continue;
        if (palette().count(name)) {
            error(it->first, "'" + name + "' is a palette colour; give your colour a new name");
            continue;
        }
        if (sceneColors_.count(name)) error(it->first, "colour '" + name + "' is defined twice");
        sceneColors_[name] = readColor(it->second);
    }
}

Color SceneReader::readColor(const YAML::Node& n) {
    if (n.IsScalar()) {
        const std::string& s = n.Scalar();
        if (auto own = sceneColors_.find(s); own != sceneColors_.end()) return own->second;
        auto it = palette().find(s);
        if (it != palette().end()) return it->second;
        if (s.size() == 7 && s[0] == '#' && s.find_first_not_of("0123456789abcdefABCDEF", 1) == std::string::npos) {
            // Two hex digits, 0..255: exact as a float.
            auto byte = [&](std::size_t i) {
                return static_cast<float>(std::stoi(s.substr(1 + 2 * i, 2), nullptr, 16)) / 255.0f;
            };
            return {byte(0), byte(1), byte(2)};
        }
    } else if (n.IsSequence() && n.size() == 3) {
        double c[3];
        bool ok = true;
        for (int i = 0; i < 3; ++i) ok = ok && readNumber(n[i], c[i]) && c[i] >= 0 && c[i] <= 1;
        if (ok) return {float(c[0]), float(c[1]), float(c[2])};
    }
    std::string names;
    for (const auto& [k, v] : palette()) names += (names.empty() ? "" : ", ") + k;
    for (const auto& [k, v] : sceneColors_) names += ", " + k;
    error(n, "expected a colour: a name (" + names + "), \"#rrggbb\", or [r, g, b] in 0..1");
    return {};
}

// A colour, or a colour track: color: {track: [[0, blue], [2, red, linear]]}.
void SceneReader::readObjectColor(const YAML::Node& n, ObjectDef& obj) {
    if (!n.IsMap()) {
        obj.color = readColor(n);
        return;
    }
    checkKeys(n, {"track"}, "colour track");
    const YAML::Node keys = n["track"];
    if (!keys || !keys.IsSequence() || keys.size() == 0)
        return error(n, "a colour track is {track: [[time, colour], [time, colour, easing], ...]}");
    for (const auto& k : keys) {
        Keyframe key;
        key.loc = locOf(k);
        if (!k.IsSequence() || k.size() < 2 || k.size() > 3) {
            error(k, "a colour keyframe is [time, colour] or [time, colour, easing]");
            continue;
        }
        if (!readNumber(k[0], key.timeSec) || key.timeSec < 0)
            error(k[0], "keyframe time must be a number of seconds >= 0");
        else
            noteKeyTime(key.timeSec, key.loc, "colour keyframe");
        const Color c = readColor(k[1]);
        key.vector = glm::dvec3(c.r, c.g, c.b);
        if (k.size() == 3) key.easing = readEasing(k[2]);
        if (!obj.colorKeys.empty() && key.timeSec <= obj.colorKeys.back().timeSec)
            error(k, "keyframes must be in increasing time order");
        obj.colorKeys.push_back(key);
    }
    if (!obj.colorKeys.empty()) {
        const glm::dvec3 first = obj.colorKeys.front().vector;
        obj.color = {float(first.x), float(first.y), float(first.z)};
    }
}

}  // namespace cgem::scene::yaml
