#include "scene/objects/schema.hpp"

#include <stdexcept>

namespace cgem::scene {

template <class T>
Prop<T> KindSpec::add(PropSpec spec) {
    if (find(spec.name)) throw std::logic_error(name + ": property '" + spec.name + "' is declared twice");
    props.push_back(std::move(spec));
    return Prop<T>{props.size() - 1};
}

const PropSpec* KindSpec::find(const std::string& n) const {
    for (const PropSpec& p : props)
        if (p.name == n) return &p;
    return nullptr;
}

namespace {
std::string fmt(const glm::dvec3& v) {
    auto num = [](double x) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", x);
        return std::string(buf);
    };
    return "[" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + "]";
}
}  // namespace

Prop<double> KindSpec::number(const std::string& n, double fallback, const std::string& shown, const std::string& d) {
    return add<double>({n, PropType::Number, false, fallback, shown, d});
}
Prop<double> KindSpec::requiredNumber(const std::string& n, const std::string& d) {
    return add<double>({n, PropType::Number, true, {}, "", d});
}
Prop<glm::dvec3> KindSpec::vector(const std::string& n, const glm::dvec3& fallback, const std::string& shown,
                                  const std::string& d) {
    return add<glm::dvec3>({n, PropType::Vector, false, fallback, shown.empty() ? fmt(fallback) : shown, d});
}
Prop<glm::dvec3> KindSpec::requiredVector(const std::string& n, const std::string& d) {
    return add<glm::dvec3>({n, PropType::Vector, true, {}, "", d});
}
Prop<glm::dvec3> KindSpec::optionalVector(const std::string& n, const std::string& d) {
    return add<glm::dvec3>({n, PropType::Vector, false, {}, "", d});
}
Prop<glm::dvec3> KindSpec::axis(const std::string& n, bool required, const std::string& d) {
    return add<glm::dvec3>({n, PropType::Axis, required, {}, "", d});
}
Prop<glm::dmat3> KindSpec::matrix(const std::string& n, const std::string& d) {
    return add<glm::dmat3>({n, PropType::Matrix, false, {}, "", d});
}
Prop<Markup> KindSpec::text(const std::string& n, bool required, const std::string& d, Prop<int> decimals) {
    PropSpec spec{n, PropType::Text, required, std::string(), "", d};
    spec.decimalsProp = static_cast<int>(decimals.index);
    return add<Markup>(spec);
}
Prop<Markup> KindSpec::text(const std::string& n, bool required, const std::string& d) {
    return add<Markup>({n, PropType::Text, required, std::string(), "", d});
}
Prop<MarkupList> KindSpec::texts3(const std::string& n, std::vector<std::string> fallback, const std::string& shown,
                                  const std::string& d) {
    return add<MarkupList>({n, PropType::Texts3, false, std::move(fallback), shown, d});
}
Prop<std::array<glm::dvec3, 3>> KindSpec::vectors3(const std::string& n, std::array<glm::dvec3, 3> fallback,
                                                   const std::string& shown, const std::string& d) {
    return add<std::array<glm::dvec3, 3>>({n, PropType::Vectors3, false, fallback, shown, d});
}
Prop<std::array<Color, 3>> KindSpec::colors3(const std::string& n, const std::string& d) {
    return add<std::array<Color, 3>>({n, PropType::Colors3, false, {}, "", d});
}
Prop<bool> KindSpec::boolean(const std::string& n, bool fallback, const std::string& d) {
    return add<bool>({n, PropType::Bool, false, fallback, fallback ? "true" : "false", d});
}
Prop<int> KindSpec::count(const std::string& n, int fallback, int min, int max, const std::string& d) {
    return add<int>({n, PropType::Count, false, fallback, std::to_string(fallback), d, min, max});
}
Prop<glm::dvec2> KindSpec::screenPoint(const std::string& n, glm::dvec2 fallback, const std::string& shown,
                                       const std::string& d) {
    return add<glm::dvec2>({n, PropType::ScreenPoint, false, fallback, shown, d});
}
Prop<Anchor> KindSpec::anchor(const std::string& n, const std::string& d) {
    return add<Anchor>({n, PropType::Anchor, false, Anchor{}, "top-left", d});
}
Prop<std::string> KindSpec::letters(const std::string& n, const std::string& fallback, const std::string& d) {
    return add<std::string>({n, PropType::Letters, false, fallback, fallback, d});
}
Prop<std::string> KindSpec::objectRef(const std::string& n, const std::string& d) {
    return add<std::string>({n, PropType::ObjectRef, true, {}, "", d});
}
Prop<double> KindSpec::seconds(const std::string& n, double fallback, const std::string& d) {
    char shown[32];
    std::snprintf(shown, sizeof shown, "%g", fallback);
    return add<double>({n, PropType::Seconds, false, fallback, shown, d});
}
Prop<std::string> KindSpec::objects(const std::string& n, const std::string& d) {
    return add<std::string>({n, PropType::Objects, true, {}, "", d});
}

const std::vector<CommonProp>& commonProps() {
    static const std::vector<CommonProp> c = {
        {"id", "a unique name, for `ghost`, `copy` and messages"},
        {"color", "a palette name, `\"#rrggbb\"`, `[r, g, b]` in 0..1, or a colour track"},
        {"opacity", "0..1, an expression (a track fades the object)"},
        {"show", "`[t0, t1]` (or `[t0, end]`): on screen only then"},
        {"fade", "seconds to fade in at `t0` and out at `t1` (0)"},
    };
    return c;
}

}  // namespace cgem::scene
