#include "scene/load_yaml.hpp"

#include "scene/evaluate.hpp"
#include "scene/text_template.hpp"
#include "text/markup.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cmath>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

namespace cgem::scene {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Named colours of the lesson's palette. Every symbol keeps one colour across
// all media; scenes name them rather than repeat RGB values.
const std::map<std::string, Color>& palette() {
    static const std::map<std::string, Color> p = {
        {"red", {0.86f, 0.13f, 0.13f}},    {"blue", {0.13f, 0.37f, 0.85f}},   {"green", {0.12f, 0.62f, 0.30f}},
        {"orange", {0.95f, 0.55f, 0.10f}}, {"purple", {0.52f, 0.28f, 0.76f}}, {"teal", {0.05f, 0.60f, 0.62f}},
        {"gold", {0.85f, 0.68f, 0.10f}},   {"gray", {0.55f, 0.55f, 0.57f}},   {"black", {0.08f, 0.08f, 0.09f}},
        {"white", {1.0f, 1.0f, 1.0f}},     {"magenta", {0.80f, 0.18f, 0.60f}}, {"brown", {0.55f, 0.35f, 0.18f}},
        {"olive", {0.48f, 0.55f, 0.12f}},  {"navy", {0.12f, 0.23f, 0.48f}},
    };
    return p;
}

std::string trim(const std::string& s) {
    size_t b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
    return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// Edit distance counting a swap of neighbours as one edit (fsp -> fps), for
// "did you mean" hints on typos.
size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
    for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (size_t i = 1; i <= a.size(); ++i)
        for (size_t j = 1; j <= b.size(); ++j) {
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[a.size()][b.size()];
}

// The allowed name nearest to a typo, if it is near enough to be meant.
std::string closestName(const std::string& typo, const std::vector<std::string>& allowed) {
    std::string best;
    size_t bestDistance = std::max<size_t>(1, typo.size() / 3) + 1;
    for (const auto& name : allowed) {
        const size_t d = editDistance(typo, name);
        if (d < bestDistance) bestDistance = d, best = name;
    }
    return best;
}

// A plain decimal number, whole string (no hex, inf or nan, which strtod takes).
bool parseDecimal(const std::string& s, double& out) {
    if (s.empty() || s.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
    char* end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size() && std::isfinite(out);
}

// The colour of text and uncoloured objects: dark ink on light, light on dark.
Color foreground(const Settings& s) {
    const float luminance = 0.2126f * s.background.r + 0.7152f * s.background.g + 0.0722f * s.background.b;
    return luminance > 0.5f ? Color{0.08f, 0.08f, 0.09f} : Color{0.93f, 0.93f, 0.94f};
}

// Seconds, as short as exact: 0.5, not 0.500000.
std::string seconds(double t) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g s", t);
    return buf;
}

class Loader {
public:
    Loader(std::string file, const WarningSink& warn) : file_(std::move(file)), warn_(warn) {}

    Scene load(const std::string& text) {
        YAML::Node root;
        try {
            root = YAML::Load(text);
        } catch (const YAML::ParserException& e) {
            throw InputError(locOf(e.mark).str() + ": error: YAML syntax: " + e.msg);
        }
        Scene scene;
        scene.file = file_;
        if (!root.IsMap()) {
            error(root, "a scene file must be a mapping with keys settings, values, camera, objects");
            finish();
        }
        checkKeys(root, {"cgem", "settings", "colors", "values", "camera", "objects"}, "top level");
        if (root["colors"]) readColors(root["colors"]);
        if (root["cgem"]) {
            int version = 0;
            if (!readInt(root["cgem"], version) || version != 1) error(root["cgem"], "unsupported scene format version (expected cgem: 1)");
        }
        if (root["settings"]) readSettings(root["settings"], scene.settings);
        if (root["values"]) readValues(root["values"], scene);
        readCamera(root["camera"], scene.camera);
        if (root["objects"]) readObjects(root["objects"], scene);
        checkGhosts(scene);
        finish();
        orderValues(scene);
        finish();
        checkTypes(scene);
        finish();
        // Evaluate the first and last frames once: catches zero axes early and
        // reports non-unit axes at load time, with their positions.
        evaluate(scene, 0.0, warn_);
        evaluate(scene, scene.settings.durationSec, warn_);
        return scene;
    }

private:
    std::string file_;
    const WarningSink& warn_;
    std::vector<std::string> errors_;
    std::map<std::string, ValueType> types_;
    std::set<std::pair<int, int>> emptyValuesReported_;
    std::map<std::string, Color> sceneColors_;
    std::map<std::string, SourceLoc> definedAt_;

    SourceLoc locOf(const YAML::Mark& m) const {
        if (m.is_null()) return SourceLoc{file_, 0, 0};
        return SourceLoc{file_, m.line + 1, m.column + 1};
    }
    SourceLoc locOf(const YAML::Node& n) const { return locOf(n.Mark()); }

    void error(const SourceLoc& loc, const std::string& msg) { errors_.push_back(loc.str() + ": error: " + msg); }
    // An empty value ("fps:") has the position of the token after it, so it is
    // reported once, at its key, by checkKeys/readValues; later complaints about
    // the same empty node would point at the wrong line and are dropped.
    void error(const YAML::Node& n, const std::string& msg) {
        if (n.IsNull() && emptyValuesReported_.count({n.Mark().line, n.Mark().column})) return;
        error(locOf(n), msg);
    }
    bool reportIfEmpty(const YAML::Node& key, const YAML::Node& value, const std::string& what) {
        if (!value.IsNull()) return false;
        error(key, what + " '" + key.Scalar() + "' has no value");
        emptyValuesReported_.insert({value.Mark().line, value.Mark().column});
        return true;
    }

    void finish() {
        if (errors_.empty()) return;
        std::string all;
        std::set<std::string> seen;  // one use reported twice (e.g. at t = 0 and at the end) is one error
        for (const auto& e : errors_)
            if (seen.insert(e).second) all += (all.empty() ? "" : "\n") + e;
        throw InputError(all);
    }

    // Unknown and repeated keys are errors, so a typo fails loudly.
    void checkKeys(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& where) {
        std::set<std::string> seen;
        for (auto it = map.begin(); it != map.end(); ++it) {
            const std::string key = it->first.Scalar();
            if (!seen.insert(key).second) error(it->first, "duplicate key '" + key + "' in " + where);
            reportIfEmpty(it->first, it->second, "key");
            if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
                std::string list;
                for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
                const std::string near = closestName(key, allowed);
                error(it->first, "unknown key '" + key + "' in " + where +
                                     (near.empty() ? "" : " (did you mean '" + near + "'?)") + " (expected one of: " +
                                     list + ")");
            }
        }
    }

    bool readInt(const YAML::Node& n, int& out) {
        double d;
        if (!n.IsScalar() || !parseDecimal(n.Scalar(), d) || d != std::floor(d) || std::abs(d) > 1e9) return false;
        out = static_cast<int>(d);
        return true;
    }

    bool readNumber(const YAML::Node& n, double& out) { return n.IsScalar() && parseNumber(n.Scalar(), out); }

    // The scene's own colour names, declared once: colors: {parallel: green, ...}
    void readColors(const YAML::Node& n) {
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

    Color readColor(const YAML::Node& n) {
        if (n.IsScalar()) {
            const std::string s = n.Scalar();
            if (auto own = sceneColors_.find(s); own != sceneColors_.end()) return own->second;
            auto it = palette().find(s);
            if (it != palette().end()) return it->second;
            if (s.size() == 7 && s[0] == '#' && s.find_first_not_of("0123456789abcdefABCDEF", 1) == std::string::npos) {
                auto byte = [&](int i) { return std::stoi(s.substr(1 + 2 * i, 2), nullptr, 16) / 255.0f; };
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
    void readObjectColor(const YAML::Node& n, ObjectDef& obj) {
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
            if (!readNumber(k[0], key.timeSec) || key.timeSec < 0) error(k[0], "keyframe time must be a number of seconds >= 0");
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

    // Ids are unique; a ghost copies an object that exists and is no ghost itself.
    void checkGhosts(const Scene& scene) {
        std::map<std::string, const ObjectDef*> byId;
        for (const ObjectDef& o : scene.objects)
            if (!o.id.empty() && !byId.emplace(o.id, &o).second) error(o.loc, "object id '" + o.id + "' is used twice");
        for (const ObjectDef& o : scene.objects) {
            if (o.kind != ObjectKind::Ghost || o.ghostOf.empty()) continue;
            auto it = byId.find(o.ghostOf);
            if (it == byId.end()) error(o.loc, "ghost of '" + o.ghostOf + "': no object has that id");
            else if (it->second->kind == ObjectKind::Ghost) error(o.loc, "a ghost cannot copy another ghost");
            else if (o.ghostTimeSec > scene.settings.durationSec)
                error(o.ghostTimeLoc, "ghost time " + seconds(o.ghostTimeSec) + " is after the end of the scene (" +
                                          seconds(scene.settings.durationSec) + ")");
        }
    }

    // ${name} fields in an object's text become expressions "$0", "$1", ...
    // so undefined names are caught like any other reference.
    void addTemplateFields(ObjectDef& obj, const YAML::Node& where) {  // where: the text's node
        if (obj.text.empty()) return;
        try {
            const auto fields = parseTemplate(obj.text);
            for (size_t i = 0; i < fields.size(); ++i) {
                Expr ref;
                ref.kind = Expr::Kind::Ref;
                ref.ref = fields[i].name;
                ref.loc = locOf(where);
                obj.props["$" + std::to_string(i)] = ref;
            }
        } catch (const InputError&) {
            // Already reported with the text by readLabelText.
        }
    }

    void readAnchor(const YAML::Node& n, ObjectDef& obj) {
        static const std::map<std::string, std::pair<HAlign, VAlign>> anchors = {
            {"top-left", {HAlign::Left, VAlign::Top}},         {"top", {HAlign::Center, VAlign::Top}},
            {"top-right", {HAlign::Right, VAlign::Top}},       {"left", {HAlign::Left, VAlign::Middle}},
            {"center", {HAlign::Center, VAlign::Middle}},      {"right", {HAlign::Right, VAlign::Middle}},
            {"bottom-left", {HAlign::Left, VAlign::Bottom}},   {"bottom", {HAlign::Center, VAlign::Bottom}},
            {"bottom-right", {HAlign::Right, VAlign::Bottom}},
        };
        auto it = n.IsScalar() ? anchors.find(n.Scalar()) : anchors.end();
        if (it == anchors.end())
            return error(n, "anchor must be one of top-left, top, top-right, left, center, right, bottom-left, bottom, bottom-right");
        obj.halign = it->second.first;
        obj.valign = it->second.second;
    }

    // Label markup is checked at load, so a typo fails with its position.
    std::string readLabelText(const YAML::Node& n) {
        try {
            // Fields are checked separately; the markup is checked with them filled in.
            std::string sample = n.Scalar();
            const auto fields = parseTemplate(sample);
            for (auto f = fields.rbegin(); f != fields.rend(); ++f) sample.replace(f->begin, f->end - f->begin, "0");
            text::parseMarkup(sample);
        } catch (const InputError& e) {
            error(n, e.what());
        }
        return n.Scalar();
    }

    void readSettings(const YAML::Node& n, Settings& s) {
        if (!n.IsMap()) return error(n, "settings must be a mapping");
        checkKeys(n, {"size", "fps", "duration", "theme", "background", "output"}, "settings");
        if (auto out = n["output"]) {
            // One output or a list; each like an -o argument.
            if (out.IsScalar() && !out.Scalar().empty()) {
                s.outputs.push_back(out.Scalar());
            } else if (out.IsSequence() && out.size() > 0) {
                for (const auto& o : out) {
                    if (o.IsScalar() && !o.Scalar().empty()) s.outputs.push_back(o.Scalar());
                    else error(o, "each output is a path like out/clip.mp4 (or CODEC:PATH)");
                }
            } else {
                error(out, "output is a path like out/clip.mp4, or a list of them (CODEC:PATH picks a codec)");
            }
        }
        if (auto size = n["size"]) {
            if (!size.IsSequence() || size.size() != 2 || !readInt(size[0], s.width) || !readInt(size[1], s.height))
                error(size, "size must be [width, height] in pixels");
            else if (s.width <= 0 || s.height <= 0 || s.width > 16384 || s.height > 16384)
                error(size, "size must be between 1 and 16384 pixels per side, got " + std::to_string(s.width) + "x" +
                                std::to_string(s.height));
        }
        if (auto fps = n["fps"]) {
            if (!readInt(fps, s.fps) || s.fps <= 0 || s.fps > 240) error(fps, "fps must be a whole number in 1..240");
        }
        if (auto d = n["duration"]) {
            if (!readNumber(d, s.durationSec) || s.durationSec <= 0 || s.durationSec > 3600)
                error(d, "duration must be a number of seconds in (0, 3600]");
        }
        if (auto th = n["theme"]) {
            if (!th.IsScalar() || (th.Scalar() != "light" && th.Scalar() != "dark"))
                error(th, "theme must be light or dark");
            else {
                s.theme = th.Scalar();
                if (s.theme == "dark") s.background = {0.09f, 0.10f, 0.12f};
            }
        }
        if (auto bg = n["background"]) s.background = readColor(bg);
    }

    // ---- expressions -----------------------------------------------------

    Expr readExpr(const YAML::Node& n) {
        Expr e;
        e.loc = locOf(n);
        if (n.IsScalar()) {
            double v;
            if (parseNumber(n.Scalar(), v)) {
                Expr number = constant(v);
                number.loc = e.loc;
                return number;
            }
            const std::string& s = n.Scalar();
            if (isIdentifier(s)) {
                e.kind = Expr::Kind::Ref;
                e.ref = s;
                return e;
            }
            error(n, "expected a number (e.g. 1.5, 90deg, 2pi/3), a vector [x, y, z], a value name, or an operation; got '" + s + "'");
            return e;
        }
        if (n.IsSequence()) {
            e.kind = Expr::Kind::Vector;
            if (n.size() != 3) {
                error(n, "a vector needs exactly 3 numbers [x, y, z], got " + std::to_string(n.size()));
                return e;
            }
            for (int i = 0; i < 3; ++i)
                if (!readNumber(n[i], e.vector[i])) error(n[i], "vector component must be a number");
            return e;
        }
        if (n.IsMap()) return readOp(n);
        error(n, "expected a value");
        return e;
    }

    Expr readOp(const YAML::Node& n) {
        Expr e;
        e.kind = Expr::Kind::Op;
        e.loc = locOf(n);
        // The operation is the one key that names an operation.
        struct OpSpec { const char* key; Op op; std::vector<std::string> extra; bool list; size_t minArgs, maxArgs; };
        static const std::vector<OpSpec> specs = {
            {"normalize", Op::Normalize, {}, false, 1, 1},
            {"parallel", Op::Parallel, {"axis"}, false, 1, 1},
            {"perpendicular", Op::Perpendicular, {"axis"}, false, 1, 1},
            {"rotate", Op::Rotate, {"axis", "angle"}, false, 1, 1},
            {"cross", Op::Cross, {}, true, 2, 2},
            {"dot", Op::Dot, {}, true, 2, 2},
            {"add", Op::Add, {}, true, 2, 16},
            {"subtract", Op::Subtract, {}, true, 2, 2},
            {"scale", Op::Scale, {"by"}, false, 1, 1},
            {"length", Op::Length, {}, false, 1, 1},
            {"angle_between", Op::AngleBetween, {}, true, 2, 2},
            {"divide", Op::Divide, {"by"}, false, 1, 1},
            {"formula_unnormalized", Op::FormulaUnnormalized, {"axis", "angle"}, false, 1, 1},
            {"cos", Op::Cos, {}, false, 1, 1},
            {"sin", Op::Sin, {}, false, 1, 1},
        };
        if (n["track"]) return readTrack(n);
        const OpSpec* spec = nullptr;
        for (const auto& s : specs)
            if (n[s.key]) {
                if (spec) {
                    error(n, std::string("an operation has one operation key; found both '") + spec->key + "' and '" + s.key + "'");
                    return e;
                }
                spec = &s;
            }
        if (!spec) {
            std::string names = "track";
            for (const auto& s : specs) names += std::string(", ") + s.key;
            error(n, "unknown operation (expected one of: " + names + ")");
            return e;
        }
        e.op = spec->op;
        std::vector<std::string> allowed{spec->key};
        allowed.insert(allowed.end(), spec->extra.begin(), spec->extra.end());
        checkKeys(n, allowed, std::string("'") + spec->key + "' operation");
        const YAML::Node main = n[spec->key];
        if (spec->list) {
            if (!main.IsSequence() || main.size() < spec->minArgs || main.size() > spec->maxArgs) {
                error(main, std::string("'") + spec->key + "' takes a list of " +
                                (spec->minArgs == spec->maxArgs
                                     ? std::to_string(spec->minArgs)
                                     : std::to_string(spec->minArgs) + " to " + std::to_string(spec->maxArgs)) +
                                " operands, e.g. " + spec->key + ": [u, v]");
                return e;
            }
            for (const auto& item : main) e.args.push_back(readExpr(item));
        } else {
            e.args.push_back(readExpr(main));
        }
        for (const auto& key : spec->extra) {
            if (!n[key]) {
                error(n, std::string("'") + spec->key + "' needs '" + key + "'");
                e.args.push_back(Expr{});
            } else {
                e.args.push_back(readExpr(n[key]));
            }
        }
        return e;
    }

    Easing readEasing(const YAML::Node& n) {
        static const std::map<std::string, Easing> easings = {
            {"linear", Easing::Linear},       {"ease-in", Easing::EaseIn},       {"ease-out", Easing::EaseOut},
            {"ease-in-out", Easing::EaseInOut}, {"smooth", Easing::EaseInOut}, {"cubic", Easing::Cubic},
            {"hold", Easing::Hold}};
        auto it = n.IsScalar() ? easings.find(n.Scalar()) : easings.end();
        if (it != easings.end()) return it->second;
        std::vector<std::string> names;
        for (const auto& [k, v] : easings) names.push_back(k);
        const std::string near = n.IsScalar() ? closestName(n.Scalar(), names) : "";
        error(n, "unknown easing '" + (n.IsScalar() ? n.Scalar() : std::string("?")) + "'" +
                     (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                     " (expected linear, ease-in, ease-out, ease-in-out, smooth, cubic or hold)");
        return Easing::EaseInOut;
    }

    Expr readTrack(const YAML::Node& n) {
        Expr e;
        e.kind = Expr::Kind::Track;
        e.loc = locOf(n);
        checkKeys(n, {"track"}, "track");
        const YAML::Node keys = n["track"];
        if (!keys.IsSequence() || keys.size() == 0) {
            error(keys, "track takes a list of keyframes [time, value] or [time, value, easing]");
            return e;
        }
        for (const auto& k : keys) {
            Keyframe key;
            key.loc = locOf(k);
            if (!k.IsSequence() || k.size() < 2 || k.size() > 3) {
                error(k, "a keyframe is [time, value] or [time, value, easing]");
                continue;
            }
            if (!readNumber(k[0], key.timeSec) || key.timeSec < 0) error(k[0], "keyframe time must be a number of seconds >= 0");
            const bool isVector = k[1].IsSequence();
            if (e.keys.empty()) e.vectorTrack = isVector;
            if (isVector != e.vectorTrack) {
                error(k[1], std::string("every keyframe of a track holds the same kind of value; this track holds ") +
                                (e.vectorTrack ? "vectors" : "numbers"));
            } else if (isVector) {
                if (k[1].size() != 3) error(k[1], "a vector keyframe value is [x, y, z]");
                else
                    for (int i = 0; i < 3; ++i)
                        if (!readNumber(k[1][i], key.vector[i])) error(k[1][i], "vector component must be a number");
            } else if (!readNumber(k[1], key.value)) {
                error(k[1], "keyframe value must be a number (e.g. 1.5, 90deg, 2pi/3) or a vector [x, y, z]");
            }
            if (k.size() == 3) key.easing = readEasing(k[2]);
            if (!e.keys.empty() && key.timeSec <= e.keys.back().timeSec)
                error(k, "keyframes must be in increasing time order (" + seconds(key.timeSec) + " comes after " +
                             seconds(e.keys.back().timeSec) + ")");
            e.keys.push_back(key);
        }
        return e;
    }

    // ---- values ----------------------------------------------------------

    void readValues(const YAML::Node& n, Scene& scene) {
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
                error(it->first, "'" + name + "' is not a valid value name (letters, digits and _, not starting with a digit; pi is reserved)");
            scene.values.push_back(NamedValue{name, readExpr(it->second), ValueType::Scalar, locOf(it->first)});
        }
    }

    static void collectRefs(const Expr& e, std::vector<const Expr*>& out) {
        if (e.kind == Expr::Kind::Ref) out.push_back(&e);
        for (const auto& a : e.args) collectRefs(a, out);
    }

    // Sorts values so each comes after what it uses; reports undefined names and cycles.
    void orderValues(Scene& scene) {
        std::map<std::string, size_t> index;
        for (size_t i = 0; i < scene.values.size(); ++i) index[scene.values[i].name] = i;
        auto checkRefsDefined = [&](const Expr& e) {
            std::vector<const Expr*> refs;
            collectRefs(e, refs);
            for (const Expr* r : refs)
                if (!index.count(r->ref)) error(r->loc, "'" + r->ref + "' is not defined (define it under values:)");
        };
        for (const auto& v : scene.values) checkRefsDefined(v.expr);
        for (const auto& o : scene.objects)
            for (const auto& [k, e] : o.props) checkRefsDefined(e);
        for (const Expr* e : cameraExprs(scene.camera)) checkRefsDefined(*e);
        if (!errors_.empty()) return;

        enum Mark { Unvisited, Active, Done };
        std::vector<Mark> mark(scene.values.size(), Unvisited);
        std::vector<size_t> order, stack;
        std::function<void(size_t)> visit = [&](size_t i) {
            if (mark[i] == Done) return;
            if (mark[i] == Active) {
                std::string cycle;
                auto start = std::find(stack.begin(), stack.end(), i);
                for (auto it = start; it != stack.end(); ++it) cycle += scene.values[*it].name + " -> ";
                cycle += scene.values[i].name;
                error(scene.values[i].loc, "values depend on each other in a cycle: " + cycle);
                return;
            }
            mark[i] = Active;
            stack.push_back(i);
            std::vector<const Expr*> refs;
            collectRefs(scene.values[i].expr, refs);
            for (const Expr* r : refs) {
                visit(index[r->ref]);
                if (!errors_.empty()) break;
            }
            stack.pop_back();
            mark[i] = Done;
            order.push_back(i);
        };
        for (size_t i = 0; i < scene.values.size() && errors_.empty(); ++i) visit(i);
        if (!errors_.empty()) return;
        std::vector<NamedValue> sorted;
        for (size_t i : order) sorted.push_back(std::move(scene.values[i]));
        scene.values = std::move(sorted);
    }

    // Static types, so a vector used where a number belongs fails at load with its position.
    std::optional<ValueType> typeOf(const Expr& e) {
        switch (e.kind) {
            case Expr::Kind::Number: return ValueType::Scalar;
            case Expr::Kind::Track: return e.vectorTrack ? ValueType::Vector : ValueType::Scalar;
            case Expr::Kind::Vector: return ValueType::Vector;
            case Expr::Kind::Ref: {
                auto it = types_.find(e.ref);
                if (it == types_.end()) return std::nullopt;
                return it->second;
            }
            case Expr::Kind::Op: break;
        }
        std::vector<std::optional<ValueType>> t;
        for (const auto& a : e.args) t.push_back(typeOf(a));
        for (const auto& x : t)
            if (!x) return std::nullopt;
        auto need = [&](size_t i, ValueType want, const char* role) {
            if (*t[i] != want) {
                std::string msg = std::string(role) + " must be a " + (want == ValueType::Vector ? "vector" : "number");
                if (e.args[i].kind == Expr::Kind::Ref)
                    if (auto d = definedAt_.find(e.args[i].ref); d != definedAt_.end())
                        msg += ", but '" + e.args[i].ref + "' is a " +
                               (*t[i] == ValueType::Vector ? "vector" : "number") + " (defined at " + d->second.str() + ")";
                error(e.args[i].loc, msg);
                return false;
            }
            return true;
        };
        const ValueType V = ValueType::Vector, S = ValueType::Scalar;
        switch (e.op) {
            case Op::Normalize: return need(0, V, "normalize's operand") ? std::optional(V) : std::nullopt;
            case Op::Parallel:
            case Op::Perpendicular:
                return need(0, V, "the vector to split") && need(1, V, "the axis") ? std::optional(V) : std::nullopt;
            case Op::Rotate:
            case Op::FormulaUnnormalized:
                return need(0, V, "the vector to rotate") && need(1, V, "the axis") && need(2, S, "the angle")
                           ? std::optional(V)
                           : std::nullopt;
            case Op::Cross: return need(0, V, "cross operand") && need(1, V, "cross operand") ? std::optional(V) : std::nullopt;
            case Op::Dot: return need(0, V, "dot operand") && need(1, V, "dot operand") ? std::optional(S) : std::nullopt;
            case Op::Add:
            case Op::Subtract:
                for (size_t i = 1; i < t.size(); ++i)
                    if (!need(i, *t[0], "every term")) return std::nullopt;
                return t[0];
            case Op::Scale: return need(1, S, "the factor 'by'") ? t[0] : std::nullopt;
            case Op::Length: return need(0, V, "length's operand") ? std::optional(S) : std::nullopt;
            case Op::AngleBetween:
                return need(0, V, "angle operand") && need(1, V, "angle operand") ? std::optional(S) : std::nullopt;
            case Op::Divide: return need(1, S, "the divisor 'by'") ? t[0] : std::nullopt;
            case Op::Cos:
            case Op::Sin: return need(0, S, "the angle") ? std::optional(S) : std::nullopt;
        }
        return std::nullopt;
    }

    void expectType(const Expr& e, ValueType want, const std::string& what) {
        auto t = typeOf(e);
        if (t && *t != want) error(e.loc, what + " must be a " + (want == ValueType::Vector ? "vector [x, y, z]" : "number"));
    }

    void checkTypes(Scene& scene) {
        for (const auto& v : scene.values) definedAt_[v.name] = v.loc;
        for (auto& v : scene.values) {
            auto t = typeOf(v.expr);
            if (t) v.type = *t;
            types_[v.name] = v.type;
        }
        for (const auto& o : scene.objects)
            for (const auto& [key, e] : o.props)
                if (key[0] != '$')  // text fields print numbers and vectors alike
                    expectType(e, vectorKeys().count(key) ? ValueType::Vector : ValueType::Scalar, "'" + key + "'");
        expectType(scene.camera.fovYRad, ValueType::Scalar, "camera fov");
        for (const CameraKey& k : scene.camera.keys) {
            if (k.view.kind == ViewDef::Kind::Orbit) {
                expectType(k.view.azimuthRad, ValueType::Scalar, "camera azimuth");
                expectType(k.view.elevationRad, ValueType::Scalar, "camera elevation");
            } else {
                expectType(k.view.along, ValueType::Vector, "look_along axis");
                expectType(k.view.right, ValueType::Vector, "look_along right");
            }
            expectType(k.view.distance, ValueType::Scalar, "camera distance");
            expectType(k.view.target, ValueType::Vector, "camera target");
        }
    }

    // ---- camera and objects ---------------------------------------------

    static const std::set<std::string>& vectorKeys() {
        static const std::set<std::string> k = {"from",  "to",     "apex", "axis",    "edge",    "center",  "start",
                                                "normal", "at",   "origin", "column0", "column1", "column2"};
        return k;
    }

    static Expr constant(double v) {
        Expr e;
        e.kind = Expr::Kind::Number;
        e.number = v;
        return e;
    }
    static Expr constant(const glm::dvec3& v) {
        Expr e;
        e.kind = Expr::Kind::Vector;
        e.vector = v;
        return e;
    }

    // Defaults: an oblique view of the origin from the +x, -y side, above.
    static ViewDef defaultView() {
        ViewDef v;
        v.azimuthRad = constant(-55.0 * kPi / 180);
        v.elevationRad = constant(25.0 * kPi / 180);
        v.distance = constant(7.0);
        v.target = constant(glm::dvec3(0));
        v.along = constant(glm::dvec3(0, 0, 1));
        v.right = constant(glm::dvec3(1, 0, 0));
        return v;
    }

    // `orbit: {...}` or `look_along: {...}` inside `node` (one of them).
    bool readView(const YAML::Node& node, ViewDef& view, const YAML::Node& where) {
        view = defaultView();
        view.loc = locOf(where);
        const YAML::Node o = node["orbit"], l = node["look_along"];
        if (o && l) {
            error(l, "a camera view is either orbit or look_along, not both");
            return false;
        }
        if (o) {
            if (!o.IsMap()) {
                error(o, "orbit must be a mapping with azimuth, elevation, distance, target");
                return false;
            }
            checkKeys(o, {"azimuth", "elevation", "distance", "target"}, "camera orbit");
            view.kind = ViewDef::Kind::Orbit;
            if (o["azimuth"]) view.azimuthRad = readExpr(o["azimuth"]);
            if (o["elevation"]) view.elevationRad = readExpr(o["elevation"]);
            if (o["distance"]) view.distance = readExpr(o["distance"]);
            if (o["target"]) view.target = readExpr(o["target"]);
            return true;
        }
        if (l) {
            if (!l.IsMap() || !l["axis"]) {
                error(l, "look_along must be a mapping with axis (seen end-on), and optionally right, distance, target");
                return false;
            }
            checkKeys(l, {"axis", "right", "distance", "target"}, "camera look_along");
            view.kind = ViewDef::Kind::LookAlong;
            view.along = readExpr(l["axis"]);
            if (l["right"]) view.right = readExpr(l["right"]);
            if (l["distance"]) view.distance = readExpr(l["distance"]);
            if (l["target"]) view.target = readExpr(l["target"]);
            return true;
        }
        return false;
    }

    void readCamera(const YAML::Node& n, CameraDef& cam) {
        cam.fovYRad = constant(30.0 * kPi / 180);
        CameraKey single;
        single.view = defaultView();
        if (!n) {
            cam.keys.push_back(single);
            return;
        }
        if (!n.IsMap()) {
            cam.keys.push_back(single);
            return error(n, "camera must be a mapping, e.g. camera: {orbit: {azimuth: -55deg, elevation: 25deg}}");
        }
        checkKeys(n, {"orbit", "look_along", "keys", "fov"}, "camera");
        if (n["fov"]) cam.fovYRad = readExpr(n["fov"]);
        if (const YAML::Node keys = n["keys"]) {
            if (n["orbit"] || n["look_along"]) error(keys, "give either one view (orbit or look_along) or keys, not both");
            if (!keys.IsSequence() || keys.size() == 0) {
                cam.keys.push_back(single);
                return error(keys, "camera keys is a list of {time: T, orbit: {...}} or {time: T, look_along: {...}}");
            }
            for (const auto& k : keys) {
                CameraKey key;
                key.loc = locOf(k);
                if (!k.IsMap()) {
                    error(k, "a camera key is a mapping {time: T, orbit: {...} or look_along: {...}, easing: E}");
                    continue;
                }
                checkKeys(k, {"time", "orbit", "look_along", "easing"}, "camera key");
                if (!k["time"] || !readNumber(k["time"], key.timeSec) || key.timeSec < 0)
                    error(k["time"] ? k["time"] : k, "a camera key needs time: seconds >= 0");
                if (!readView(k, key.view, k) && !(k["orbit"] || k["look_along"]))
                    error(k, "a camera key needs a view: orbit: {...} or look_along: {...}");
                if (k["easing"]) key.easing = readEasing(k["easing"]);
                if (!cam.keys.empty() && key.timeSec <= cam.keys.back().timeSec)
                    error(k, "camera keys must be in increasing time order");
                cam.keys.push_back(key);
            }
            return;
        }
        readView(n, single.view, n);
        cam.keys.push_back(single);
    }

    void readObjects(const YAML::Node& n, Scene& scene) {
        if (!n.IsSequence()) return error(n, "objects must be a list, e.g. objects: [ {arrow: {to: v}} ]");
        struct KindSpec { const char* name; ObjectKind kind; std::vector<std::string> props; std::vector<std::string> required; };
        static const std::vector<KindSpec> kinds = {
            {"arrow", ObjectKind::Arrow, {"from", "to", "radius", "opacity", "grow", "label_size"}, {"to"}},
            {"line", ObjectKind::Line, {"from", "to", "radius", "opacity", "dash"}, {"from", "to"}},
            {"cone", ObjectKind::Cone, {"apex", "axis", "edge", "angle", "opacity"}, {"axis", "edge"}},
            {"arc", ObjectKind::Arc, {"center", "axis", "start", "angle", "radius", "opacity"}, {"axis", "start"}},
            {"disk", ObjectKind::Disk, {"center", "normal", "radius", "opacity"}, {"normal"}},
            {"point", ObjectKind::Point, {"at", "radius", "opacity"}, {"at"}},
            {"axes", ObjectKind::Axes, {"length", "radius", "opacity", "label_size"}, {}},
            {"label", ObjectKind::Label, {"at", "size", "opacity"}, {"at"}},
            {"text", ObjectKind::Text, {"size", "opacity"}, {}},
            {"angle", ObjectKind::Angle,
             {"center", "axis", "start", "angle", "from", "to", "radius", "tube", "opacity", "label_size"}, {}},
            {"ghost", ObjectKind::Ghost, {"opacity"}, {}},
            {"box", ObjectKind::Box, {"origin", "edge_radius", "opacity"}, {}},
            {"matrix", ObjectKind::Matrix, {"size", "opacity"}, {}},
        };
        for (const auto& item : n) {
            if (!item.IsMap() || item.size() != 1) {
                error(item, "each object is a one-key mapping such as '- arrow: {to: v, color: blue}'");
                continue;
            }
            const std::string kindName = item.begin()->first.Scalar();
            const YAML::Node body = item.begin()->second;
            auto spec = std::find_if(kinds.begin(), kinds.end(), [&](const KindSpec& k) { return kindName == k.name; });
            if (spec == kinds.end()) {
                std::string names;
                for (const auto& k : kinds) names += (names.empty() ? "" : ", ") + std::string(k.name);
                error(item.begin()->first, "unknown object kind '" + kindName + "' (expected one of: " + names + ")");
                continue;
            }
            ObjectDef obj;
            obj.kind = spec->kind;
            obj.loc = locOf(item.begin()->first);
            // Uncoloured objects take the theme's ink, so they show on either background.
            obj.color = spec->kind == ObjectKind::Axes ? palette().at("gray") : foreground(scene.settings);
            if (!body.IsMap() && !body.IsNull()) {
                error(body, std::string(spec->name) + " takes a mapping of properties");
                continue;
            }
            std::vector<std::string> allowed = spec->props;
            allowed.insert(allowed.end(), {"id", "color"});
            if (spec->kind == ObjectKind::Line) allowed.push_back("dashed");
            if (spec->kind == ObjectKind::Arrow || spec->kind == ObjectKind::Angle)
                allowed.insert(allowed.end(), {"label", "offset", "decimals"});
            if (spec->kind == ObjectKind::Label) allowed.push_back("decimals");
            if (spec->kind == ObjectKind::Angle) allowed.push_back("head");
            if (spec->kind == ObjectKind::Ghost) allowed.insert(allowed.end(), {"of", "time"});
            if (spec->kind == ObjectKind::Label) allowed.insert(allowed.end(), {"text", "offset"});
            if (spec->kind == ObjectKind::Text) allowed.insert(allowed.end(), {"text", "position", "anchor", "decimals"});
            if (spec->kind == ObjectKind::Matrix)
                allowed.insert(allowed.end(), {"columns", "colors", "label", "position", "anchor", "decimals"});
            if (spec->kind == ObjectKind::Box) allowed.push_back("edges");
            if (spec->kind == ObjectKind::Matrix || spec->kind == ObjectKind::Text) obj.decimals = spec->kind == ObjectKind::Matrix ? 3 : 2;
            if (spec->kind == ObjectKind::Axes) {
                allowed.insert(allowed.end(), {"labels", "show"});
                obj.axisLabels = {"*x*", "*y*", "*z*"};
            }
            if (body.IsMap()) {
                checkKeys(body, allowed, spec->name);
                for (auto it = body.begin(); it != body.end(); ++it) {
                    const std::string key = it->first.Scalar();
                    if (key == "id") obj.id = it->second.Scalar();
                    else if (key == "color") readObjectColor(it->second, obj);
                    else if (key == "dashed") {
                        if (!it->second.IsScalar() || (it->second.Scalar() != "true" && it->second.Scalar() != "false"))
                            error(it->second, "dashed must be true or false");
                        obj.dashed = it->second.Scalar() == "true";
                    } else if (key == "text" || key == "label") {
                        if (!it->second.IsScalar() || it->second.Scalar().empty())
                            error(it->second, key + " must be non-empty text, e.g. \"**v**_⊥\"");
                        else
                            obj.text = readLabelText(it->second);
                    } else if (key == "show") {
                        const std::string which = it->second.IsScalar() ? it->second.Scalar() : "";
                        if (which.empty() || which.find_first_not_of("xyz") != std::string::npos)
                            error(it->second, "show takes the axes to draw, e.g. xy or xyz");
                        else
                            for (int i = 0; i < 3; ++i) obj.axesShown[static_cast<size_t>(i)] = which.find("xyz"[i]) != std::string::npos;
                    } else if (key == "labels") {
                        const YAML::Node l = it->second;
                        if (l.IsScalar() && l.Scalar() == "none") {
                            obj.axisLabels.clear();
                        } else if (l.IsSequence() && l.size() == 3 && l[0].IsScalar() && l[1].IsScalar() &&
                                   l[2].IsScalar()) {
                            for (int i = 0; i < 3; ++i) obj.axisLabels[i] = readLabelText(l[i]);
                        } else {
                            error(l, "labels must be three texts [x, y, z] or none");
                        }
                    } else if (key == "head") {
                        if (!it->second.IsScalar() || (it->second.Scalar() != "true" && it->second.Scalar() != "false"))
                            error(it->second, "head must be true or false");
                        obj.head = it->second.Scalar() == "true" ? 1 : 0;
                    } else if (key == "of") {
                        obj.ghostOf = it->second.IsScalar() ? it->second.Scalar() : "";
                        if (obj.ghostOf.empty()) error(it->second, "of must name an object by its id");
                    } else if (key == "time") {
                        obj.ghostTimeLoc = locOf(it->second);
                        if (!readNumber(it->second, obj.ghostTimeSec) || obj.ghostTimeSec < 0)
                            error(it->second, "time must be a number of seconds >= 0");
                    } else if (key == "position") {
                        const YAML::Node pos = it->second;
                        if (!pos.IsSequence() || pos.size() != 2 || !readNumber(pos[0], obj.positionPx.x) ||
                            !readNumber(pos[1], obj.positionPx.y))
                            error(pos, "position must be [x, y] in pixels at 720 rows from the top-left (negative: from the right/bottom)");
                    } else if (key == "anchor") {
                        readAnchor(it->second, obj);
                    } else if (key == "decimals") {
                        if (!readInt(it->second, obj.decimals) || obj.decimals < 0 || obj.decimals > 12)
                            error(it->second, "decimals must be a whole number in 0..12");
                    } else if (key == "columns") {
                        const YAML::Node cols = it->second;
                        if (!cols.IsSequence() || cols.size() != 3) {
                            error(cols, "columns must be a list of three vectors, e.g. [Rx, Ry, Rz]");
                        } else {
                            for (int c = 0; c < 3; ++c) obj.props["column" + std::to_string(c)] = readExpr(cols[c]);
                        }
                    } else if (key == "edges") {
                        const YAML::Node edges = it->second;
                        if (!edges.IsSequence() || edges.size() != 3)
                            error(edges, "edges must be a list of three vectors from the corner, e.g. [Rx, Ry, Rz]");
                        else
                            for (int c = 0; c < 3; ++c) obj.props["column" + std::to_string(c)] = readExpr(edges[c]);
                    } else if (key == "colors") {
                        const YAML::Node cols = it->second;
                        if (!cols.IsSequence() || cols.size() != 3)
                            error(cols, "colors must be a list of three colours, one per column");
                        else
                            for (int c = 0; c < 3; ++c) obj.columnColors.push_back(readColor(cols[c]));
                    } else if (key == "offset") {
                        const YAML::Node off = it->second;
                        if (!off.IsSequence() || off.size() != 2 || !readNumber(off[0], obj.offsetPx.x) ||
                            !readNumber(off[1], obj.offsetPx.y))
                            error(off, "offset must be [dx, dy] in pixels at 720 rows (x right, y down)");
                    } else if (std::find(spec->props.begin(), spec->props.end(), key) != spec->props.end())
                        obj.props[key] = readExpr(it->second);
                }
            }
            for (const auto& req : spec->required)
                if (!obj.props.count(req)) error(obj.loc, std::string(spec->name) + " needs '" + req + "'");
            if ((spec->kind == ObjectKind::Label || spec->kind == ObjectKind::Text) && obj.text.empty())
                error(obj.loc, std::string(spec->name) + " needs 'text'");
            if (spec->kind == ObjectKind::Angle) {
                // Exactly one complete form, and nothing of the other.
                const bool anyTurn = obj.props.count("axis") || obj.props.count("start") || obj.props.count("angle");
                const bool anyBetween = obj.props.count("from") || obj.props.count("to");
                const bool rotation = obj.props.count("axis") && obj.props.count("start") && !anyBetween;
                const bool between = obj.props.count("from") && obj.props.count("to") && !anyTurn;
                if (rotation == between)
                    error(obj.loc, "angle takes either axis, start and angle (a turn about an axis) or from and to "
                                   "(the angle between two vectors)");
            }
            if (spec->kind == ObjectKind::Ghost && obj.ghostOf.empty()) error(obj.loc, "ghost needs 'of': an object's id");
            if (auto op = obj.props.find("opacity");
                op != obj.props.end() && op->second.kind == Expr::Kind::Number && (op->second.number < 0 || op->second.number > 1))
                error(op->second.loc, "opacity must be in 0..1");
            if (spec->kind == ObjectKind::Matrix && !obj.props.count("column0"))
                error(obj.loc, "matrix needs 'columns': three vectors, e.g. [Rx, Ry, Rz]");
            const bool labelKey = spec->kind == ObjectKind::Arrow || spec->kind == ObjectKind::Angle;
            if (spec->kind == ObjectKind::Label || spec->kind == ObjectKind::Text || labelKey)
                addTemplateFields(obj, body.IsMap() ? body[labelKey ? "label" : "text"] : body);
            scene.objects.push_back(std::move(obj));
        }
    }
};

}  // namespace

bool parseNumber(const std::string& raw, double& out) {
    std::string s = trim(raw);
    if (s.empty()) return false;
    double unit = 1.0;
    auto endsWith = [&](const char* suffix) {
        const size_t n = std::strlen(suffix);
        return s.size() > n && s.compare(s.size() - n, n, suffix) == 0;
    };
    if (endsWith("deg")) {
        unit = kPi / 180.0;
        s = trim(s.substr(0, s.size() - 3));
    } else if (endsWith("rad")) {
        s = trim(s.substr(0, s.size() - 3));
    }
    // [sign][number][pi][/number]
    double denom = 1.0;
    if (auto slash = s.find('/'); slash != std::string::npos) {
        if (!parseDecimal(trim(s.substr(slash + 1)), denom) || denom == 0) return false;
        s = trim(s.substr(0, slash));
    }
    double factor = 1.0;
    if (s.size() >= 2 && s.compare(s.size() - 2, 2, "pi") == 0) {
        factor = kPi;
        s = trim(s.substr(0, s.size() - 2));
        if (s.empty() || s == "+") s = "1";
        else if (s == "-") s = "-1";
    }
    double value;
    if (!parseDecimal(s, value)) return false;
    out = value * factor / denom * unit;
    return std::isfinite(out);
}

Scene loadSceneString(const std::string& text, const std::string& fileName, const WarningSink& warn) {
    if (text.size() > kMaxSceneFileBytes)
        throw InputError(fileName + ": error: scene file is " + std::to_string(text.size()) + " bytes; the limit is " +
                         std::to_string(kMaxSceneFileBytes));
    return Loader(fileName, warn).load(text);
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
