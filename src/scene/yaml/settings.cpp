#include "core/limits.hpp"
#include "scene/yaml/reader.hpp"

namespace cgem::scene::yaml {

// One output or a list; each like an -o argument.
void SceneReader::readOutputs(const YAML::Node& out, Settings& s) {
    if (out.IsScalar() && !out.Scalar().empty()) {
        s.outputs.push_back(out.Scalar());
    } else if (out.IsSequence() && out.size() > 0) {
        for (const auto& o : out) {
            if (o.IsScalar() && !o.Scalar().empty())
                s.outputs.push_back(o.Scalar());
            else
                error(o, "each output is a path like out/clip.mp4 (or CODEC:PATH)");
        }
    } else {
        error(out, "output is a path like out/clip.mp4, or a list of them (CODEC:PATH picks a codec)");
    }
}

void SceneReader::readSettings(const YAML::Node& n, Settings& s) {
    if (!n.IsMap()) return error(n, "settings must be a mapping");
    checkKeys(n, {"size", "fps", "duration", "theme", "background", "output"}, "settings");
    if (auto out = n["output"]) readOutputs(out, s);
    if (auto size = n["size"]) {
        if (!size.IsSequence() || size.size() != 2 || !readInt(size[0], s.width) || !readInt(size[1], s.height))
            error(size, "size must be [width, height] in pixels");
        else if (s.width <= 0 || s.height <= 0 || s.width > kMaxFrameSide || s.height > kMaxFrameSide)
            error(size, "size must be between 1 and " + std::to_string(kMaxFrameSide) + " pixels per side, got " +
                            std::to_string(s.width) + "x" + std::to_string(s.height));
    }
    if (auto fps = n["fps"]) {
        if (!readInt(fps, s.fps) || s.fps <= 0 || s.fps > kMaxFps)
            error(fps, "fps must be a whole number in 1.." + std::to_string(kMaxFps));
    }
    if (auto d = n["duration"]) {
        if (!readNumber(d, s.durationSec) || s.durationSec <= 0 || s.durationSec > kMaxDurationSec)
            error(d, "duration must be a number of seconds in (0, " +
                         std::to_string(static_cast<int>(kMaxDurationSec)) + "]");
    }
    if (auto th = n["theme"]) {
        if (!th.IsScalar() || (th.Scalar() != "light" && th.Scalar() != "dark")) {
            error(th, "theme must be light or dark");
        } else {
            s.theme = th.Scalar();
            if (s.theme == "dark") s.background = {0.09f, 0.10f, 0.12f};
        }
    }
    if (auto bg = n["background"]) s.background = readColor(bg);
}

}  // namespace cgem::scene::yaml
