// Every object kind, driven by its own schema: a minimal object loads and
// draws; leaving out each required property, giving each expression property
// the wrong type, and misspelling a property are errors at their positions.
// A new kind is covered by this file without touching it.
#include "scene_test_support.hpp"

#include "scene/objects/schema.hpp"

#include <map>

namespace cgem::scene {
namespace {

using test::hasError;
using test::loadError;

// A value of the right type for a property, as YAML text.
std::string sampleFor(const PropSpec& p) {
    switch (p.type) {
        case PropType::Number: return "0.5";
        case PropType::Vector: return "[0.5, 0.25, 1]";
        case PropType::Axis: return "[0, 0, 1]";
        case PropType::Matrix: return "identity";
        case PropType::Text: return "\"t\"";
        case PropType::Texts3: return "[\"a\", \"b\", \"c\"]";
        case PropType::Vectors3: return "[[1, 0, 0], [0, 1, 0], [0, 0, 1]]";
        case PropType::Colors3: return "[red, green, blue]";
        case PropType::Bool: return "true";
        case PropType::Count: return std::to_string(p.maxCount);
        case PropType::ScreenPoint: return "[10, 20]";
        case PropType::Anchor: return "center";
        case PropType::Letters: return "xy";
        case PropType::ObjectRef: return "target";
        case PropType::Seconds: return "0.5";
        case PropType::Objects: return "[{point: {at: [0, 0, 0]}}]";
    }
    return "?";
}

// A value of a wrong type for an expression property, or "" for other types.
std::string wrongFor(const PropSpec& p) {
    switch (p.type) {
        case PropType::Number: return "[1, 2, 3]";
        case PropType::Vector:
        case PropType::Axis: return "identity";
        case PropType::Matrix: return "[1, 2, 3]";
        default: return "";
    }
}

// Kinds whose rules ask for one of two forms: the properties of one form.
const std::map<std::string, std::vector<std::string>>& formProps() {
    static const std::map<std::string, std::vector<std::string>> m = {
        {"angle", {"axis", "start", "angle"}},
        {"matrix", {"value"}},
    };
    return m;
}

// A property of the form minimalProps does not use (giving it would mix the forms).
bool otherForm(const KindSpec& k, const PropSpec& p) {
    return (k.name == "angle" && (p.name == "from" || p.name == "to")) || (k.name == "matrix" && p.name == "columns") ||
           (k.name == "box" && p.name == "edges");
}

std::vector<std::string> minimalProps(const KindSpec& k) {
    std::vector<std::string> names;
    for (const PropSpec& p : k.props)
        if (p.required) names.push_back(p.name);
    if (auto f = formProps().find(k.name); f != formProps().end())
        names.insert(names.end(), f->second.begin(), f->second.end());
    return names;
}

// A scene with a point to refer to (id: target) and, on line 5, the object.
std::string sceneWith(const KindSpec& k, const std::vector<std::pair<std::string, std::string>>& props) {
    std::string body;
    for (const auto& [name, value] : props) body += (body.empty() ? "" : ", ") + name + ": " + value;
    return "settings: {duration: 1}\n"
           "objects:\n"
           "  - point: {id: target, at: [1, 1, 1]}\n"
           "  - group: {objects: []}\n"
           "  - " +
           k.name + ": {" + body + "}\n";
}

std::vector<std::pair<std::string, std::string>> sampled(const KindSpec& k, const std::vector<std::string>& names) {
    std::vector<std::pair<std::string, std::string>> out;
    for (const std::string& n : names) out.push_back({n, sampleFor(*k.find(n))});
    return out;
}

TEST(Schema, EveryKindHasAFileAndADocumentedSchema) {
    ASSERT_GE(objectKinds().size(), 16u);
    for (const KindSpec* k : objectKinds()) {
        EXPECT_NE(k->build, nullptr) << k->name;
        EXPECT_FALSE(k->doc.empty()) << k->name;
        for (const PropSpec& p : k->props) {
            EXPECT_FALSE(p.doc.empty()) << k->name << "." << p.name;
            for (const CommonProp& c : commonProps())
                EXPECT_NE(p.name, c.name) << k->name << " redeclares a common property";
        }
    }
}

TEST(Schema, AMinimalObjectOfEveryKindLoadsAndEvaluates) {
    for (const KindSpec* k : objectKinds()) {
        WarningLog log;
        const std::string text = sceneWith(*k, sampled(*k, minimalProps(*k)));
        try {
            const Scene s = test::load(text, log);
            ASSERT_EQ(s.objects.back().kind, k);
            evaluate(s, 0.5, log.sink());
        } catch (const InputError& e) {
            ADD_FAILURE() << k->name << ": " << e.what() << "\n" << text;
        }
    }
}

TEST(Schema, EveryPropertyOfEveryKindIsAccepted) {
    for (const KindSpec* k : objectKinds()) {
        // All of one form's properties (the other form's are left out).
        std::vector<std::string> names = minimalProps(*k);
        for (const PropSpec& p : k->props) {
            if (!otherForm(*k, p) && std::find(names.begin(), names.end(), p.name) == names.end())
                names.push_back(p.name);
        }
        WarningLog log;
        const std::string text = sceneWith(*k, sampled(*k, names));
        try {
            evaluate(test::load(text, log), 0.5, log.sink());
        } catch (const InputError& e) {
            ADD_FAILURE() << k->name << ": " << e.what() << "\n" << text;
        }
    }
}

TEST(Schema, EachMissingRequiredPropertyIsAnErrorAtTheObject) {
    size_t checked = 0;
    for (const KindSpec* k : objectKinds())
        for (const PropSpec& missing : k->props) {
            if (!missing.required) continue;
            std::vector<std::string> names;
            for (const std::string& n : minimalProps(*k))
                if (n != missing.name) names.push_back(n);
            const std::string what = loadError(sceneWith(*k, sampled(*k, names)));
            EXPECT_TRUE(hasError(what, "5:5", {k->name + " needs '" + missing.name + "'"})) << k->name;
            ++checked;
        }
    EXPECT_GE(checked, 12u);
}

TEST(Schema, EachExpressionPropertyOfTheWrongTypeIsAnErrorAtItsValue) {
    size_t checked = 0;
    for (const KindSpec* k : objectKinds())
        for (const PropSpec& p : k->props) {
            const std::string wrong = wrongFor(p);
            if (wrong.empty() || otherForm(*k, p)) continue;
            auto props = sampled(*k, minimalProps(*k));
            bool replaced = false;
            for (auto& [name, value] : props)
                if (name == p.name) value = wrong, replaced = true;
            if (!replaced) props.insert(props.begin(), {p.name, wrong});
            const std::string what = loadError(sceneWith(*k, props));
            EXPECT_NE(what.find("'" + p.name + "' must be a"), std::string::npos)
                << k->name << "." << p.name << ": " << what;
            EXPECT_TRUE(test::allLinesAre(what, "error")) << what;
            EXPECT_EQ(what.rfind("test.yaml:5:", 0), 0u) << "on the object's line: " << what;
            ++checked;
        }
    EXPECT_GE(checked, 40u);
}

TEST(Schema, AMisspeltPropertyIsAnErrorListingTheKindsProperties) {
    for (const KindSpec* k : objectKinds()) {
        if (k->props.empty()) continue;
        const PropSpec& first = k->props.front();
        auto props = sampled(*k, minimalProps(*k));
        const std::string typo = first.name + "x";
        props.push_back({typo, sampleFor(first)});
        const std::string what = loadError(sceneWith(*k, props));
        EXPECT_NE(what.find("unknown key '" + typo + "' in " + k->name + " (did you mean '" + first.name + "'?)"),
                  std::string::npos)
            << what;
        for (const PropSpec& p : k->props) EXPECT_NE(what.find(p.name), std::string::npos) << k->name << "." << p.name;
        for (const CommonProp& c : commonProps()) EXPECT_NE(what.find(c.name), std::string::npos) << c.name;
    }
}

}  // namespace
}  // namespace cgem::scene

namespace cgem::scene {
namespace {

TEST(Schema, KindsThatDrawOthersTakeNoColour) {
    for (const char* kind :
         {"group: {objects: [], color: red}", "ghost: {of: p, color: red}", "copy: {of: p, color: red}"}) {
        const std::string what =
            test::loadError(std::string("objects:\n  - point: {id: p, at: [0, 0, 0]}\n  - ") + kind + "\n");
        EXPECT_TRUE(test::hasError(what, "3:", {"takes no color"}) || what.find("takes no color") != std::string::npos)
            << what;
    }
    WarningLog log;
    EXPECT_NO_THROW(test::load("objects:\n  - point: {id: p, at: [0, 0, 0], color: red}\n", log));
}

TEST(Schema, AnAngleTurnWithoutItsAngleIsAnError) {
    // It would draw nothing at all: a sweep of 0.
    const std::string what = test::loadError("objects:\n  - angle: {axis: z, start: x}\n");
    EXPECT_TRUE(test::hasError(what, "2:5", {"angle takes either axis, start and angle"})) << what;
}

TEST(Schema, TheCameraUpIsAHintOfAnyLength) {
    WarningLog log;
    const Scene s = test::load("camera: {eye: [5, -5, 3], up: [0, 0, 7]}\n", log);
    EXPECT_TRUE(log.messages.empty()) << log.messages.front();
    const DrawList d = evaluate(s, 0, log.sink());
    EXPECT_GT(glm::dot(d.camera.upHint, glm::dvec3(0, 0, 1)), 0.5);
    EXPECT_TRUE(test::hasError(test::loadError("camera: {eye: [5, -5, 3], up: [0, 0, 0]}\n"), "1:31", {"camera up"}));
}

}  // namespace
}  // namespace cgem::scene
