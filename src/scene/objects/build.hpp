#pragma once
// What a kind's build step sees: its evaluated properties (Props) and where
// its drawing goes (Builder). Included by the files in objects/kinds/ only.
#include "core/diagnostics.hpp"
#include "core/draw_list.hpp"
#include "scene/objects/schema.hpp"
#include "scene/scene.hpp"
#include "scene/value.hpp"

#include <functional>

namespace cgem::scene {

// One object's properties at one time, evaluated when asked for. A property
// that is not given takes its schema default.
class Props {
public:
    Props(const ObjectDef& def, const Environment& env, double timeSec, const WarningSink& warn);

    double operator[](Prop<double> p) const;
    glm::dvec3 operator[](Prop<glm::dvec3> p) const;  // an Axis property is unit (normalized with a warning)
    glm::dmat3 operator[](Prop<glm::dmat3> p) const;
    std::string operator[](Prop<Markup> p) const;  // with ${...} fields filled in
    std::vector<std::string> operator[](Prop<MarkupList> p) const;
    std::string operator[](Prop<std::string> p) const;
    bool operator[](Prop<bool> p) const;
    int operator[](Prop<int> p) const;
    glm::dvec2 operator[](Prop<glm::dvec2> p) const;
    Anchor operator[](Prop<Anchor> p) const;
    std::array<glm::dvec3, 3> operator[](Prop<std::array<glm::dvec3, 3>> p) const;
    std::array<Color, 3> operator[](Prop<std::array<Color, 3>> p) const;

    template <class T>
    bool has(Prop<T> p) const {
        return def_.props[p.index].given;
    }
    // Where the property was written (the object's position if it was not).
    template <class T>
    const SourceLoc& where(Prop<T> p) const {
        return has(p) ? def_.props[p.index].loc : def_.loc;
    }

    // The object's colour at this time, and its opacity (clamped to 0..1) times
    // its timeline's fade (a group, ghost or copy scales what its objects draw).
    Material material() const;
    double opacity() const;
    Color color() const;

    const ObjectDef& def() const { return def_; }
    double time() const { return t_; }
    const Environment& env() const { return env_; }
    const WarningSink& warn() const { return warn_; }

    [[noreturn]] void fail(const std::string& message) const;  // at the object
    [[noreturn]] void fail(const SourceLoc& loc, const std::string& message) const;

private:
    const PropertyDef& given(std::size_t index, PropType expected) const;
    const Fixed& fallback(std::size_t index) const;
    template <class T>
    T fixed(std::size_t index, PropType type) const;
    Value evaluate(const Expr& e) const;
    std::string fill(const TextDef& text, int decimals) const;
    int decimalsFor(std::size_t index) const;

    const ObjectDef& def_;
    const Environment& env_;
    double t_;
    const WarningSink& warn_;
};

// Where a kind draws, and how it reaches other objects (ghosts, copies, groups).
class Builder {
public:
    explicit Builder(DrawList& drawInto) : out(drawInto) {}
    virtual ~Builder() = default;
    DrawList& out;

    // `def` as it is at time `t` (its values evaluated then), drawn into `into`
    // with its opacity multiplied by `opacityScale`.
    virtual void draw(const ObjectDef& def, double t, DrawList& into, double opacityScale) const = 0;
    virtual const ObjectDef* find(const std::string& id) const = 0;
};

// Load-time rules a schema cannot say alone (one of two forms, an id that must exist).
class KindCheck {
public:
    KindCheck(const ObjectDef& checked, const Scene& in,
              std::function<void(const SourceLoc&, const std::string&)> error)
        : def(checked), scene(in), error_(std::move(error)) {}
    const ObjectDef& def;
    const Scene& scene;
    template <class T>
    bool given(Prop<T> p) const {
        return def.props[p.index].given;
    }
    template <class T>
    const PropertyDef& operator[](Prop<T> p) const {
        return def.props[p.index];
    }
    void error(const SourceLoc& loc, const std::string& message) const { error_(loc, message); }
    void error(const std::string& message) const { error_(def.loc, message); }
    const ObjectDef* find(const std::string& id) const;
    // Whether drawing `from` draws `target`: through a group's objects and the
    // objects that ghosts and copies name (so one inside what it copies never ends).
    bool reaches(const ObjectDef& from, const ObjectDef& target) const;

private:
    std::function<void(const SourceLoc&, const std::string&)> error_;
};

// Every object of the scene and of its groups, depth first.
void forEachObject(const std::vector<ObjectDef>& objects, const std::function<void(const ObjectDef&)>& f);

// The object (at any depth) with this id, or nullptr.
const ObjectDef* findObject(const std::vector<ObjectDef>& objects, const std::string& id);

}  // namespace cgem::scene
