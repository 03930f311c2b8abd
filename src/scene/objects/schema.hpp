#pragma once
// One home per object kind. Each kind's file (src/scene/objects/kinds/NAME.cpp)
// declares its properties here, once (name, type, default, required, doc
// line), and its build step: evaluated properties -> DrawList primitives. The
// YAML reader validates against the schema, the type check reads the types
// from it, and the evaluator fills properties from it, so a default lives in
// one place and a property name used in C++ is a typed handle, never a string
// that could be misspelt into a silent default.
#include "core/diagnostics.hpp"
#include "core/draw_list.hpp"
#include "core/error.hpp"
#include "scene/value.hpp"

#include <array>
#include <string>
#include <variant>
#include <vector>

namespace cgem::scene {

struct ObjectDef;
struct Expr;
struct Scene;

enum class PropType {
    Number,  // an expression giving a number
    Vector,  // an expression giving a vector
    Axis,  // a vector used as an axis: checked unit, normalized with a warning
    Matrix,  // an expression giving a 3x3 matrix
    Text,  // label markup with live ${...} fields
    Texts3,  // three texts (the axes' x, y, z), or none
    Vectors3,  // three vector expressions (a matrix's columns, a box's edges)
    Colors3,  // three colours, one per column
    Bool,  // true or false
    Count,  // a whole number in [minCount, maxCount]
    ScreenPoint,  // [x, y] pixels at 720 rows
    Anchor,  // top-left, top, ..., bottom-right
    Letters,  // a set of the letters x, y, z
    ObjectRef,  // another object's id
    Seconds,  // a constant time >= 0
    Objects,  // a nested list of objects (groups)
};

struct Anchor {
    HAlign h = HAlign::Left;
    VAlign v = VAlign::Top;
    friend bool operator==(const Anchor&, const Anchor&) = default;
};

// A constant property value: a default, or a property that is not an expression.
using Fixed = std::variant<std::monostate, bool, int, double, glm::dvec2, glm::dvec3, glm::dmat3, Anchor, std::string,
                           std::array<Color, 3>, std::array<glm::dvec3, 3>, std::vector<std::string>>;

struct PropSpec {
    std::string name;
    PropType type = PropType::Number;
    bool required = false;
    Fixed fallback;  // used when the property is not given (monostate: none)
    std::string defaultText;  // the default as the README writes it ("" = none)
    std::string doc;
    int minCount = 0, maxCount = 0;  // Count only
    int decimalsProp = -1;  // Text, Texts3: the Count property giving ${...} decimals (-1: 3)
};

// Tags for text properties: `props[label]` is the text with its ${...} fields
// filled in (one string; three for MarkupList).
struct Markup {};
struct MarkupList {};

// A typed handle on one property of one kind: `props[radius]` is a double.
template <class T>
struct Prop {
    std::size_t index;
};

class Props;
class Builder;
class KindCheck;

struct KindSpec {
    std::string name;
    std::string doc;  // what it draws, for the README
    std::vector<PropSpec> props;
    double defaultOpacity = 1.0;
    std::string defaultColor;  // a palette name; "" = the theme's ink
    bool drawsText = false;  // uses fonts even without a text property (a matrix's entries)
    bool takesColor = true;  // false: it draws others' shapes in their colours (group, ghost, copy)
    void (*check)(const KindCheck&) = nullptr;  // cross-property rules, at load
    void (*build)(const Props&, Builder&) = nullptr;

    KindSpec(std::string kindName, std::string what) : name(std::move(kindName)), doc(std::move(what)) {}

    // Declaring properties (in the kind's file, once each).
    Prop<double> number(const std::string& name, double fallback, const std::string& shown, const std::string& doc);
    Prop<double> requiredNumber(const std::string& name, const std::string& doc);
    Prop<glm::dvec3> vector(const std::string& name, const glm::dvec3& fallback, const std::string& shown,
                            const std::string& doc);
    Prop<glm::dvec3> requiredVector(const std::string& name, const std::string& doc);
    Prop<glm::dvec3> optionalVector(const std::string& name, const std::string& doc);  // no default: has()
    Prop<glm::dvec3> axis(const std::string& name, bool required, const std::string& doc);
    Prop<glm::dmat3> matrix(const std::string& name, const std::string& doc);  // optional: has()
    Prop<Markup> text(const std::string& name, bool required, const std::string& doc, Prop<int> decimals);
    Prop<Markup> text(const std::string& name, bool required, const std::string& doc);
    Prop<MarkupList> texts3(const std::string& name, std::vector<std::string> fallback, const std::string& shown,
                            const std::string& doc);
    Prop<std::array<glm::dvec3, 3>> vectors3(const std::string& name, std::array<glm::dvec3, 3> fallback,
                                             const std::string& shown, const std::string& doc);
    Prop<std::array<Color, 3>> colors3(const std::string& name, const std::string& doc);
    Prop<bool> boolean(const std::string& name, bool fallback, const std::string& doc);
    Prop<int> count(const std::string& name, int fallback, int min, int max, const std::string& doc);
    Prop<glm::dvec2> screenPoint(const std::string& name, glm::dvec2 fallback, const std::string& shown,
                                 const std::string& doc);
    Prop<Anchor> anchor(const std::string& name, const std::string& doc);
    Prop<std::string> letters(const std::string& name, const std::string& fallback, const std::string& doc);
    Prop<std::string> objectRef(const std::string& name, const std::string& doc);
    Prop<double> seconds(const std::string& name, double fallback, const std::string& doc);
    Prop<std::string> objects(const std::string& name, const std::string& doc);  // children: ObjectDef::children

    const PropSpec* find(const std::string& name) const;

private:
    template <class T>
    Prop<T> add(PropSpec spec);
};

// Every kind, from the files in src/scene/objects/kinds/ (the build lists them).
const std::vector<const KindSpec*>& objectKinds();
const KindSpec* findKind(const std::string& name);

// The properties every kind takes, besides its own.
struct CommonProp {
    const char* name;
    const char* doc;
};
const std::vector<CommonProp>& commonProps();

}  // namespace cgem::scene
