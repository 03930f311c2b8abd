#include "core/suggestions.hpp"
#include "scene/objects/build.hpp"
#include "scene/palette.hpp"
#include "scene/yaml/reader.hpp"

#include <algorithm>
#include <map>

namespace cgem::scene::yaml {

namespace {

std::string kindNames() {
    std::string names;
    for (const KindSpec* k : objectKinds()) names += (names.empty() ? "" : ", ") + k->name;
    return names;
}

const std::map<std::string, Anchor>& anchors() {
    static const std::map<std::string, Anchor> a = {
        {"top-left", {HAlign::Left, VAlign::Top}},         {"top", {HAlign::Center, VAlign::Top}},
        {"top-right", {HAlign::Right, VAlign::Top}},       {"left", {HAlign::Left, VAlign::Middle}},
        {"center", {HAlign::Center, VAlign::Middle}},      {"right", {HAlign::Right, VAlign::Middle}},
        {"bottom-left", {HAlign::Left, VAlign::Bottom}},   {"bottom", {HAlign::Center, VAlign::Bottom}},
        {"bottom-right", {HAlign::Right, VAlign::Bottom}},
    };
    return a;
}

}  // namespace

void SceneReader::readTimeline(const YAML::Node& n, Timeline& show) {
    show.given = true;
    show.loc = locOf(n);
    if (!n.IsSequence() || n.size() != 2) {
        error(n, "show takes [t0, t1] in seconds (t1 may be end), e.g. show: [2, 5]");
        return;
    }
    if (!readNumber(n[0], show.fromSec) || show.fromSec < 0)
        error(n[0], "show's start must be a number of seconds >= 0");
    else
        noteKeyTime(show.fromSec, locOf(n[0]), "show's start");
    if (n[1].IsScalar() && n[1].Scalar() == "end") {
        show.untilEnd = true;
    } else if (!readNumber(n[1], show.untilSec) || show.untilSec < show.fromSec) {
        error(n[1], "show's end must be a number of seconds after its start, or end");
    } else {
        show.untilEnd = false;
        noteKeyTime(show.untilSec, locOf(n[1]), "show's end");
    }
}

// A property whose value is fixed when the scene is read (not an expression).
void SceneReader::readFixed(const PropSpec& spec, const YAML::Node& v, PropertyDef& out) {
    const std::string& name = spec.name;
    switch (spec.type) {
        case PropType::Colors3: {
            if (!v.IsSequence() || v.size() != 3) {
                error(v, name + " must be a list of three colours, one per column");
                return;
            }
            std::array<Color, 3> colors;
            for (size_t i = 0; i < 3; ++i) colors[i] = readColor(v[i]);
            out.fixed = colors;
            return;
        }
        case PropType::Bool: {
            bool b = false;
            readBool(v, b, name);
            out.fixed = b;
            return;
        }
        case PropType::Count: {
            int c = 0;
            if (!readInt(v, c) || c < spec.minCount || c > spec.maxCount)
                error(v, name + " must be a whole number in " + std::to_string(spec.minCount) + ".." +
                             std::to_string(spec.maxCount));
            out.fixed = c;
            return;
        }
        case PropType::ScreenPoint: {
            glm::dvec2 p(0);
            if (!v.IsSequence() || v.size() != 2 || !readNumber(v[0], p.x) || !readNumber(v[1], p.y))
                error(v, name == "offset" ? "offset must be [dx, dy] in pixels at 720 rows (x right, y down)"
                                          : name +
                                                " must be [x, y] in pixels at 720 rows from the top-left "
                                                "(negative: from the right/bottom)");
            out.fixed = p;
            return;
        }
        case PropType::Anchor: {
            auto it = v.IsScalar() ? anchors().find(v.Scalar()) : anchors().end();
            if (it == anchors().end())
                error(v, name +
                             " must be one of top-left, top, top-right, left, center, right, bottom-left, bottom, "
                             "bottom-right");
            else
                out.fixed = it->second;
            return;
        }
        case PropType::Letters: {
            const std::string which = v.IsScalar() ? v.Scalar() : "";
            if (which.empty() || which.find_first_not_of("xyz") != std::string::npos)
                error(v, name + " takes the axes to draw, e.g. xy or xyz");
            out.fixed = which;
            return;
        }
        case PropType::ObjectRef: {
            const std::string id = v.IsScalar() ? v.Scalar() : "";
            if (id.empty()) error(v, name + " must name an object by its id");
            out.fixed = id;
            return;
        }
        case PropType::Seconds: {
            double t = 0;
            if (!readNumber(v, t) || t < 0) error(v, name + " must be a number of seconds >= 0");
            out.fixed = t;
            return;
        }
        case PropType::Number:
        case PropType::Vector:
        case PropType::Axis:
        case PropType::Matrix:
        case PropType::Text:
        case PropType::Texts3:
        case PropType::Vectors3:
        case PropType::Objects: return;  // read by readProperty
    }
}

void SceneReader::readProperty(const PropSpec& spec, const YAML::Node& v, PropertyDef& out, const Settings& settings,
                               ObjectDef& obj) {
    out.given = true;
    out.loc = locOf(v);
    const std::string& name = spec.name;
    auto readTexts = [&](size_t count) {
        for (size_t i = 0; i < count; ++i) out.texts.push_back(readText(count == 1 ? v : v[i]));
    };
    switch (spec.type) {
        case PropType::Number:
        case PropType::Vector:
        case PropType::Axis:
        case PropType::Matrix: out.expr = readExpr(v); return;
        case PropType::Text:
            if (!v.IsScalar() || v.Scalar().empty())
                error(v, name + " must be non-empty text, e.g. \"**v**_⊥\"");
            else
                readTexts(1);
            return;
        case PropType::Texts3:
            if (v.IsScalar() && v.Scalar() == "none") return;  // given, with no texts: none drawn
            if (v.IsSequence() && v.size() == 3 && v[0].IsScalar() && v[1].IsScalar() && v[2].IsScalar())
                readTexts(3);
            else
                error(v, name + " must be three texts [x, y, z] or none");
            return;
        case PropType::Vectors3:
            if (!v.IsSequence() || v.size() != 3) {
                error(v, name + " must be a list of three vectors, e.g. [Rx, Ry, Rz]");
                return;
            }
            for (const auto& item : v) out.exprs.push_back(readExpr(item));
            return;
        case PropType::Colors3:
        case PropType::Bool:
        case PropType::Count:
        case PropType::ScreenPoint:
        case PropType::Anchor:
        case PropType::Letters:
        case PropType::ObjectRef:
        case PropType::Seconds: readFixed(spec, v, out); return;
        case PropType::Objects:
            if (!v.IsSequence())
                error(v, name + " must be a list of objects");
            else
                readObjects(v, obj.children, settings);
            return;
    }
}

// One of the properties every kind has (id, color, opacity, show, fade):
// true when `key` is one and was read, false for a key of the kind's own.
bool SceneReader::readCommonProperty(const std::string& key, const YAML::Node& keyNode, const YAML::Node& value,
                                     const KindSpec& kind, ObjectDef& obj) {
    if (key == "id") {
        obj.id = value.IsScalar() ? value.Scalar() : "";
        if (obj.id.empty()) error(value, "id must be a name");
    } else if (key == "color" && !kind.takesColor) {
        error(keyNode, kind.name +
                           " takes no color: it draws its objects in their own colours "
                           "(colour those)");
    } else if (key == "color") {
        readObjectColor(value, obj);
    } else if (key == "opacity") {
        obj.opacity = readExpr(value);
        if (obj.opacity.kind == Expr::Kind::Number && (obj.opacity.number < 0 || obj.opacity.number > 1))
            error(obj.opacity.loc, "opacity must be in 0..1");
    } else if (key == "show" && value.IsScalar() && kind.find("which")) {
        error(value, "show takes [t0, t1] (when the object is on screen); to pick axes write which: " + value.Scalar());
    } else if (key == "show") {
        readTimeline(value, obj.show);
    } else if (key == "fade") {
        if (!readNumber(value, obj.show.fadeSec) || obj.show.fadeSec < 0)
            error(value, "fade must be a number of seconds >= 0");
    } else {
        return false;
    }
    return true;
}

// An object's mapping of properties: the common ones, then its kind's.
void SceneReader::readObjectProperties(const YAML::Node& body, const KindSpec& kind, ObjectDef& obj,
                                       const Settings& settings) {
    std::vector<std::string> allowed;
    for (const PropSpec& p : kind.props) allowed.push_back(p.name);
    for (const CommonProp& c : commonProps()) allowed.push_back(c.name);
    checkKeys(body, allowed, kind.name);
    for (auto it = body.begin(); it != body.end(); ++it) {
        const std::string key = it->first.Scalar();
        if (it->second.IsNull()) continue;  // reported by checkKeys
        if (readCommonProperty(key, it->first, it->second, kind, obj)) continue;
        if (const PropSpec* spec = kind.find(key)) {
            const size_t index = static_cast<size_t>(spec - kind.props.data());
            readProperty(*spec, it->second, obj.props[index], settings, obj);
        }
    }
    if (body["fade"] && !body["show"]) error(body["fade"], "fade goes with show: [t0, t1]");
}

void SceneReader::readObjects(const YAML::Node& n, std::vector<ObjectDef>& into, const Settings& settings) {
    if (!n.IsSequence()) return error(n, "objects must be a list, e.g. objects: [ {arrow: {to: v}} ]");
    std::vector<std::string> kindList;
    for (const KindSpec* k : objectKinds()) kindList.push_back(k->name);
    for (const auto& item : n) {
        if (!item.IsMap() || item.size() != 1) {
            error(item, "each object is a one-key mapping such as '- arrow: {to: v, color: blue}'");
            continue;
        }
        const std::string kindName = item.begin()->first.Scalar();
        const YAML::Node body = item.begin()->second;
        const KindSpec* kind = findKind(kindName);
        if (!kind) {
            error(item.begin()->first, "unknown object kind '" + kindName + "'" + didYouMean(kindName, kindList) +
                                           " (expected one of: " + kindNames() + ")");
            continue;
        }
        ObjectDef obj;
        obj.kind = kind;
        obj.loc = locOf(item.begin()->first);
        obj.props.resize(kind->props.size());
        // Uncoloured objects take the theme's ink, so they show on either background.
        obj.color = kind->defaultColor.empty() ? inkFor(settings.background) : palette().at(kind->defaultColor);
        obj.opacity = constant(kind->defaultOpacity, obj.loc);
        if (!body.IsMap() && !body.IsNull()) {
            error(body, kind->name + " takes a mapping of properties");
            continue;
        }
        if (body.IsMap()) readObjectProperties(body, *kind, obj, settings);
        for (size_t i = 0; i < kind->props.size(); ++i)
            if (kind->props[i].required && !obj.props[i].given)
                error(obj.loc, kind->name + " needs '" + kind->props[i].name + "'");
        into.push_back(std::move(obj));
    }
}

// Ids are unique; each kind's own rules (one of two forms, an id that exists).
void SceneReader::checkObjects(const Scene& scene) {
    std::map<std::string, SourceLoc> ids;
    forEachObject(scene.objects, [&](const ObjectDef& o) {
        if (!o.id.empty() && !ids.emplace(o.id, o.loc).second) error(o.loc, "object id '" + o.id + "' is used twice");
    });
    forEachObject(scene.objects, [&](const ObjectDef& o) {
        if (o.kind->check)
            o.kind->check(KindCheck(o, scene, [this](const SourceLoc& loc, const std::string& m) { error(loc, m); }));
    });
}

}  // namespace cgem::scene::yaml
