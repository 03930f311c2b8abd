#include "scene/numbers.hpp"
#include "scene/operations.hpp"
#include "scene/palette.hpp"
#include "scene/value_graph.hpp"
#include "scene/yaml/reader.hpp"

#include "core/limits.hpp"

#include <yaml-cpp/depthguard.h>

#include <cstdio>
#include <optional>
#include <vector>

namespace cgem::scene::yaml {

namespace {

// "a control character (U+0001)" for the first one in text, other than a
// line break or a tab; "" when there is none.
std::string controlCharacterIn(const std::string& text) {
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        if ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7f) {
            char code[16];
            std::snprintf(code, sizeof code, "U+%04X", c);
            return std::string(c == 0 ? "a NUL character (" : "a control character (") + code + ")";
        }
    }
    return "";
}

}  // namespace

namespace {
// Aliases (*name) make a small file stand for a huge tree: each use is the
// whole anchored node again, and uses nest. Every later pass walks the
// expanded tree, so its size is bounded before any of them runs. Returns a
// node at which the count passed the limit, or nothing.
std::optional<YAML::Node> nodePastLimit(const YAML::Node& root) {
    std::vector<YAML::Node> pending{root};
    std::size_t seen = 0;
    while (!pending.empty()) {
        const YAML::Node n = pending.back();
        pending.pop_back();
        if (++seen > kMaxSceneNodes) return n;
        if (n.IsSequence())
            for (const YAML::Node& child : n) pending.push_back(child);
        else if (n.IsMap())
            for (const auto& kv : n) {
                pending.push_back(kv.first);
                pending.push_back(kv.second);
            }
    }
    return std::nullopt;
}
}  // namespace

Scene SceneReader::read(const std::string& text) {
    checkIndentation(text);
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::DeepRecursion& e) {
        // yaml-cpp's own message for this is only "bad file".
        throw InputError(locOf(e.mark).str() + ": error: YAML nested " + std::to_string(e.depth()) +
                         " levels deep here, more than the reader allows; a scene needs only a few levels");
    } catch (const YAML::ParserException& e) {
        throw InputError(locOf(e.mark).str() + ": error: YAML syntax: " + e.msg);
    }
    if (const auto past = nodePastLimit(root))
        throw InputError(locOf(*past).str() + ": error: the scene has more than " + std::to_string(kMaxSceneNodes) +
                         " YAML nodes once its aliases (*name) are expanded, the limit; the count passes it at this "
                         "node (an anchor used many times inside another anchor used many times multiplies)");
    Scene scene;
    scene.file = file_;
    if (!root.IsMap()) {
        error(root, "a scene file must be a mapping with keys settings, values, camera, objects");
        finish();
    }
    checkKeys(root, {"cgem", "settings", "colors", "values", "camera", "objects", "captions", "alt"}, "top level");
    if (root["colors"]) readColors(root["colors"]);
    if (root["cgem"]) {
        int version = 0;
        if (!readInt(root["cgem"], version) || version != 1)
            error(root["cgem"], "unsupported scene format version (expected cgem: 1)");
    }
    if (root["settings"]) readSettings(root["settings"], scene.settings);
    if (root["values"]) readValues(root["values"], scene);
    readCamera(root["camera"], scene.camera);
    if (root["objects"]) readObjects(root["objects"], scene.objects, scene.settings);
    if (root["captions"]) readCaptions(root["captions"], scene);
    if (auto alt = root["alt"]) {
        if (!alt.IsScalar() || alt.Scalar().empty())
            error(alt, "alt is the text that says what the picture shows, for readers who cannot see it");
        else if (const std::string why = controlCharacterIn(alt.Scalar()); !why.empty())
            error(alt, "alt holds " + why + ", which no reader can read");
        else
            scene.alt = alt.Scalar();
    }
    checkObjects(scene);
    finish();
    for (const std::string& e : checkValueGraph(scene)) errors_.push_back(e);
    finish();
    warnPastEnd(scene);
    return scene;
}

void SceneReader::readValues(const YAML::Node& n, Scene& scene) {
    if (!n.IsMap()) return error(n, "values must be a mapping of name: value");
    std::set<std::string> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
        const std::string name = it->first.Scalar();
        if (!seen.insert(name).second) {
            error(it->first, "value '" + name + "' is defined twice");
            continue;
        }
        if (reportIfEmpty(it->first, it->second, "value")) continue;
        double number;
        if (!isIdentifier(name) || parseNumber(name, number) || palette().count(name))
            error(it->first, "'" + name +
                                 "' is not a valid value name (letters, digits and _, not starting with a digit; pi is "
                                 "reserved)");
        scene.values.push_back(NamedValue{name, readExpr(it->second), ValueType::Scalar, locOf(it->first)});
    }
}

// captions: [{at: [t0, t1], text: "..."}, ...], in time order, each within
// the scene and none overlapping the one before (players show at most one).
void SceneReader::readCaptions(const YAML::Node& n, Scene& scene) {
    if (!n.IsSequence() || n.size() == 0)
        return error(n, "captions is a list of {at: [start, end], text: \"...\"} (seconds)");
    const double end = scene.settings.durationSec;
    for (const auto& item : n) {
        if (!item.IsMap()) {
            error(item, "a caption is {at: [start, end], text: \"...\"}");
            continue;
        }
        checkKeys(item, {"at", "text"}, "caption");
        Caption c;
        const YAML::Node at = item["at"];
        if (!at || !at.IsSequence() || at.size() != 2 || !readNumber(at[0], c.startSec) ||
            !readNumber(at[1], c.endSec)) {
            error(at ? at : item, "a caption's at is [start, end] in seconds");
            continue;
        }
        if (!(c.startSec >= 0) || !(c.endSec > c.startSec) || c.endSec > end + 1e-9) {
            error(at, "a caption's at [start, end] must have 0 <= start < end <= the duration (" + seconds(end) + ")");
            continue;
        }
        if (!scene.captions.empty() && c.startSec < scene.captions.back().endSec - 1e-9) {
            error(at, "this caption starts at " + seconds(c.startSec) + ", before the one above ends (" +
                          seconds(scene.captions.back().endSec) + "): captions go in time order, one at a time");
            continue;
        }
        const YAML::Node text = item["text"];
        if (!text || !text.IsScalar() || text.Scalar().empty()) {
            error(text ? text : item, "a caption needs text: \"...\"");
            continue;
        }
        if (text.Scalar().size() > kMaxCaptionBytes) {
            error(text, "this caption is " + std::to_string(text.Scalar().size()) +
                            " bytes long; a caption holds at most " + std::to_string(kMaxCaptionBytes) +
                            " (split it into captions shown one after another)");
            continue;
        }
        if (const std::string why = controlCharacterIn(text.Scalar()); !why.empty()) {
            error(text,
                  "a caption's text holds " + why + ", which no player shows (and a NUL would cut the track short)");
            continue;
        }
        c.text = readPlainText(text);
        scene.captions.push_back(std::move(c));
    }
}

// A keyframe after the end never plays: almost always a typo in a time.
void SceneReader::warnPastEnd(const Scene& scene) {
    const double end = scene.settings.durationSec;
    for (const KeyTime& k : keyTimes_)
        if (k.t > end + 1e-9)
            warning(k.loc, std::string(k.what) + " at " + seconds(k.t) + " is after the end of the scene (" +
                               seconds(end) + "); it is never reached");
}

}  // namespace cgem::scene::yaml
