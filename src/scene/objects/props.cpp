#include "scene/objects/build.hpp"

#include "math/color_space.hpp"
#include "scene/evaluate.hpp"
#include "scene/text_template.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace cgem::scene {

Props::Props(const ObjectDef& def, const Environment& env, double t, const WarningSink& warn)
    : def_(def), env_(env), t_(t), warn_(warn) {}

void Props::fail(const std::string& message) const { fail(def_.loc, message); }
void Props::fail(const SourceLoc& loc, const std::string& message) const {
    throw InputError(loc.str() + ": error: " + message);
}

// A handle used with the wrong type is a bug in a kind's file, never a default.
const PropertyDef& Props::given(std::size_t index, PropType expected) const {
    const PropSpec& spec = def_.kind->props.at(index);
    if (spec.type != expected && !(expected == PropType::Vector && spec.type == PropType::Axis) &&
        !(expected == PropType::Number && spec.type == PropType::Seconds) &&
        !(expected == PropType::Letters && spec.type == PropType::ObjectRef) &&
        !(expected == PropType::Texts3 && spec.type == PropType::Text))
        throw std::logic_error(def_.kind->name + "." + spec.name + " read with the wrong type");
    return def_.props.at(index);
}

const Fixed& Props::fallback(std::size_t index) const {
    const PropSpec& spec = def_.kind->props[index];
    if (std::holds_alternative<std::monostate>(spec.fallback))
        throw std::logic_error(def_.kind->name + "." + spec.name + " has no default and was not given; check has()");
    return spec.fallback;
}

Value Props::evaluate(const Expr& e) const { return evaluateExpr(e, env_, t_, warn_); }

double Props::operator[](Prop<double> p) const {
    const PropertyDef& d = given(p.index, PropType::Number);
    if (def_.kind->props[p.index].type == PropType::Seconds) return fixed<double>(p.index, PropType::Number);
    return d.given ? evaluate(d.expr).scalar : std::get<double>(fallback(p.index));
}

glm::dvec3 Props::operator[](Prop<glm::dvec3> p) const {
    const PropertyDef& d = given(p.index, PropType::Vector);
    const PropSpec& spec = def_.kind->props[p.index];
    if (!d.given) return std::get<glm::dvec3>(fallback(p.index));
    const glm::dvec3 v = evaluate(d.expr).vector;
    return spec.type == PropType::Axis ? unitAxisAt(v, d.expr.loc, warn_, spec.name) : v;
}

glm::dmat3 Props::operator[](Prop<glm::dmat3> p) const {
    const PropertyDef& d = given(p.index, PropType::Matrix);
    return d.given ? evaluate(d.expr).matrix : std::get<glm::dmat3>(fallback(p.index));
}

int Props::decimalsFor(std::size_t index) const {
    const int d = def_.kind->props[index].decimalsProp;
    return d < 0 ? 3 : (*this)[Prop<int>{static_cast<std::size_t>(d)}];
}

std::string Props::fill(const TextDef& text, int decimals) const {
    std::vector<Value> values;
    for (const Expr& f : text.fields) values.push_back(evaluate(f));
    return fillTemplate(text.markup, values, decimals);
}

std::string Props::operator[](Prop<Markup> p) const {
    const PropertyDef& d = given(p.index, PropType::Text);
    if (!d.given || d.texts.empty()) return std::get<std::string>(fallback(p.index));
    return fill(d.texts.front(), decimalsFor(p.index));
}

std::vector<std::string> Props::operator[](Prop<MarkupList> p) const {
    const PropertyDef& d = given(p.index, PropType::Texts3);
    if (!d.given) return std::get<std::vector<std::string>>(fallback(p.index));
    std::vector<std::string> out;
    for (const TextDef& t : d.texts) out.push_back(fill(t, decimalsFor(p.index)));
    return out;
}

// A property that is not an expression: as given, or its default.
template <class T>
T Props::fixed(std::size_t index, PropType type) const {
    const PropertyDef& d = given(index, type);
    return std::get<T>(d.given ? d.fixed : fallback(index));
}

std::string Props::operator[](Prop<std::string> p) const { return fixed<std::string>(p.index, PropType::Letters); }
bool Props::operator[](Prop<bool> p) const { return fixed<bool>(p.index, PropType::Bool); }
int Props::operator[](Prop<int> p) const { return fixed<int>(p.index, PropType::Count); }
glm::dvec2 Props::operator[](Prop<glm::dvec2> p) const { return fixed<glm::dvec2>(p.index, PropType::ScreenPoint); }
Anchor Props::operator[](Prop<Anchor> p) const { return fixed<Anchor>(p.index, PropType::Anchor); }
std::array<glm::dvec3, 3> Props::operator[](Prop<std::array<glm::dvec3, 3>> p) const {
    const PropertyDef& d = given(p.index, PropType::Vectors3);
    if (!d.given) return std::get<std::array<glm::dvec3, 3>>(fallback(p.index));
    std::array<glm::dvec3, 3> out;
    for (size_t i = 0; i < 3; ++i) out[i] = evaluate(d.exprs.at(i)).vector;
    return out;
}
std::array<Color, 3> Props::operator[](Prop<std::array<Color, 3>> p) const {
    const PropertyDef& d = given(p.index, PropType::Colors3);
    if (d.given) return std::get<std::array<Color, 3>>(d.fixed);
    const Color c = color();
    return {c, c, c};
}

// A colour track blends in OKLab, so red -> green passes through yellow,
// not a dark brown; the keys themselves come out exactly as written.
Color Props::color() const {
    if (def_.colorKeys.empty()) return def_.color;
    std::vector<Keyframe> lab = def_.colorKeys;
    for (Keyframe& k : lab) k.vector = math::oklabFromSrgb(k.vector);
    const glm::dvec3 mixed = sampleVectorTrack(lab, t_);
    glm::dvec3 c = math::srgbFromOklab(mixed);
    for (std::size_t i = 0; i < lab.size(); ++i)
        if (lab[i].vector == mixed) c = def_.colorKeys[i].vector;  // on a key (or held): as written, no round trip
    return {float(c.x), float(c.y), float(c.z)};
}

double Props::opacity() const {
    const double own = std::clamp(evaluate(def_.opacity).scalar, 0.0, 1.0);
    return own * timelineFactor(def_.show, t_);
}

Material Props::material() const { return Material{color(), opacity()}; }

const ObjectDef* KindCheck::find(const std::string& id) const { return findObject(scene.objects, id); }

const ObjectDef* findObject(const std::vector<ObjectDef>& objects, const std::string& id) {
    for (const ObjectDef& o : objects) {
        if (o.id == id) return &o;
        if (const ObjectDef* inside = findObject(o.children, id)) return inside;
    }
    return nullptr;
}

bool KindCheck::reaches(const ObjectDef& from, const ObjectDef& target) const {
    std::set<const ObjectDef*> seen;
    std::function<bool(const ObjectDef&)> walk = [&](const ObjectDef& o) {
        if (&o == &target) return true;
        if (!seen.insert(&o).second) return false;
        for (size_t i = 0; i < o.props.size(); ++i)
            if (o.kind->props[i].type == PropType::ObjectRef && o.props[i].given)
                if (const ObjectDef* named = find(std::get<std::string>(o.props[i].fixed)); named && walk(*named))
                    return true;
        for (const ObjectDef& child : o.children)
            if (walk(child)) return true;
        return false;
    };
    return walk(from);
}

void forEachObject(const std::vector<ObjectDef>& objects, const std::function<void(const ObjectDef&)>& f) {
    for (const ObjectDef& o : objects) {
        f(o);
        forEachObject(o.children, f);
    }
}

}  // namespace cgem::scene
