#include "scene/value_graph.hpp"

#include "core/suggestions.hpp"
#include "scene/objects/build.hpp"
#include "scene/operations.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <set>

namespace cgem::scene {

namespace {

void collectRefs(const Expr& e, std::vector<const Expr*>& out) {
    if (e.kind == Expr::Kind::Ref) out.push_back(&e);
    for (const auto& a : e.args) collectRefs(a, out);
}

std::optional<ValueType> propertyType(PropType t) {
    switch (t) {
        case PropType::Number: return ValueType::Scalar;
        case PropType::Vector:
        case PropType::Axis:
        case PropType::Vectors3: return ValueType::Vector;
        case PropType::Matrix: return ValueType::Matrix;
        default: return std::nullopt;
    }
}

void objectExprs(const ObjectDef& o, std::vector<TypedExpr>& out) {
    out.push_back({&o.opacity, ValueType::Scalar, "'opacity'"});
    for (size_t i = 0; i < o.props.size(); ++i) {
        const PropertyDef& d = o.props[i];
        if (!d.given) continue;
        const PropSpec& spec = o.kind->props[i];
        const std::string what = "'" + spec.name + "'";
        if (spec.type == PropType::Vectors3)
            for (const Expr& e : d.exprs) out.push_back({&e, ValueType::Vector, what});
        else if (propertyType(spec.type))
            out.push_back({&d.expr, propertyType(spec.type), what});
        for (const TextDef& t : d.texts)
            for (const Expr& f : t.fields) out.push_back({&f, std::nullopt, "a ${...} field"});
    }
    for (const ObjectDef& child : o.children) objectExprs(child, out);
}

class GraphCheck {
public:
    explicit GraphCheck(Scene& scene) : scene_(scene) {}

    std::vector<std::string> run() {
        // Collected once: they point into objects and the camera, which sorting the values leaves alone.
        exprs_ = expressionsOf(scene_);
        order();
        if (!errors_.empty()) return errors_;
        types();
        return errors_;
    }

private:
    Scene& scene_;
    std::vector<std::string> errors_;
    std::map<std::string, std::optional<ValueType>> types_;
    std::map<std::string, SourceLoc> definedAt_;
    std::vector<TypedExpr> exprs_;  // every object and camera expression with its type

    void error(const SourceLoc& loc, const std::string& msg) { errors_.push_back(loc.str() + ": error: " + msg); }

    void order() {
        std::map<std::string, size_t> index;
        for (size_t i = 0; i < scene_.values.size(); ++i) index[scene_.values[i].name] = i;
        std::vector<std::string> known;
        for (const auto& [name, v] : builtinValues()) known.push_back(name);
        for (const auto& v : scene_.values) known.push_back(v.name);
        auto checkDefined = [&](const Expr& e) {
            std::vector<const Expr*> refs;
            collectRefs(e, refs);
            for (const Expr* r : refs)
                if (!index.count(r->ref) && !builtinValues().count(r->ref))
                    error(r->loc,
                          "'" + r->ref + "' is not defined" + didYouMean(r->ref, known) + " (define it under values:)");
        };
        for (const auto& v : scene_.values) checkDefined(v.expr);
        for (const TypedExpr& t : exprs_) checkDefined(*t.expr);
        if (!errors_.empty()) return;

        enum Mark { Unvisited, Active, Done };
        std::vector<Mark> mark(scene_.values.size(), Unvisited);
        std::vector<size_t> order, stack;
        std::function<void(size_t)> visit = [&](size_t i) {
            if (mark[i] == Done) return;
            if (mark[i] == Active) {
                std::string cycle;
                auto start = std::find(stack.begin(), stack.end(), i);
                for (auto it = start; it != stack.end(); ++it) cycle += scene_.values[*it].name + " -> ";
                cycle += scene_.values[i].name;
                error(scene_.values[i].loc, "values depend on each other in a cycle: " + cycle);
                return;
            }
            mark[i] = Active;
            stack.push_back(i);
            std::vector<const Expr*> refs;
            collectRefs(scene_.values[i].expr, refs);
            for (const Expr* r : refs) {
                if (auto it = index.find(r->ref); it != index.end()) visit(it->second);
                if (!errors_.empty()) break;
            }
            stack.pop_back();
            mark[i] = Done;
            order.push_back(i);
        };
        for (size_t i = 0; i < scene_.values.size() && errors_.empty(); ++i) visit(i);
        if (!errors_.empty()) return;
        std::vector<NamedValue> sorted;
        sorted.reserve(order.size());
        for (size_t i : order) sorted.push_back(std::move(scene_.values[i]));
        scene_.values = std::move(sorted);
    }

    // The type of an expression, or nullopt when it has an error (reported
    // once here) or is built on one (not reported again).
    std::optional<ValueType> typeOf(const Expr& e) {
        switch (e.kind) {
            case Expr::Kind::Number: return ValueType::Scalar;
            case Expr::Kind::Track: return e.vectorTrack ? ValueType::Vector : ValueType::Scalar;
            case Expr::Kind::Vector: return ValueType::Vector;
            case Expr::Kind::Matrix: return ValueType::Matrix;
            case Expr::Kind::Ref: {
                // A scene's own value of a built-in name (x, y, z, identity) wins.
                if (auto it = types_.find(e.ref); it != types_.end()) return it->second;
                if (auto b = builtinValues().find(e.ref); b != builtinValues().end()) return b->second.type;
                return std::nullopt;
            }
            case Expr::Kind::Op: break;
        }
        if (!e.op) return std::nullopt;  // a malformed operation, already reported by the reader
        const Operation& op = *e.op;
        std::vector<std::optional<ValueType>> t;
        for (const auto& a : e.args) t.push_back(typeOf(a));
        bool ok = true;
        for (size_t i = 0; i < t.size(); ++i) {
            if (!t[i]) {
                ok = false;
                continue;
            }
            const OperandSpec& spec = op.form == OperandForm::List ? op.operands[0] : op.operands.at(i);
            TypeSet accepts = spec.accepts;
            if (op.sameTypes && i > 0 && t[0]) accepts = typeBit(*t[0]);
            if (!(accepts & typeBit(*t[i]))) {
                reportType(e.args[i], *t[i], accepts, spec.role);
                ok = false;
            }
        }
        if (!ok) return std::nullopt;
        return op.rule == ResultRule::SameAsFirst ? *t[0] : op.resultType;
    }

    void reportType(const Expr& arg, ValueType got, TypeSet want, const std::string& role) {
        std::string msg = role + " must be " + describeTypes(want);
        if (arg.kind == Expr::Kind::Ref) {
            if (auto d = definedAt_.find(arg.ref); d != definedAt_.end())
                msg += ", but '" + arg.ref + "' is a " + typeName(got) + " (defined at " + d->second.str() + ")";
            else
                msg += ", but '" + arg.ref + "' is a " + typeName(got);
        } else {
            msg += std::string(", got a ") + typeName(got);
        }
        error(arg.loc, msg);
    }

    void expect(const Expr& e, ValueType want, const std::string& what) {
        const auto t = typeOf(e);
        if (t && *t != want) {
            std::string msg =
                what + " must be a " +
                (want == ValueType::Vector ? std::string("vector [x, y, z]") : std::string(typeName(want)));
            if (e.kind == Expr::Kind::Ref)
                msg += ", but '" + e.ref + "' is a " + typeName(*t);
            else
                msg += std::string(", got a ") + typeName(*t);
            error(e.loc, msg);
        }
    }

    void types() {
        for (const auto& v : scene_.values) definedAt_[v.name] = v.loc;
        for (auto& v : scene_.values) {
            const auto t = typeOf(v.expr);
            if (t) v.type = *t;
            types_[v.name] = t;
        }
        for (const TypedExpr& t : exprs_) {
            if (t.type)
                expect(*t.expr, *t.type, t.what);
            else
                typeOf(*t.expr);
        }
    }
};

}  // namespace

std::vector<TypedExpr> expressionsOf(const Scene& scene) {
    std::vector<TypedExpr> out;
    for (const ObjectDef& o : scene.objects) objectExprs(o, out);
    for (const Caption& c : scene.captions)
        for (const Expr& f : c.text.fields) out.push_back({&f, std::nullopt, "a caption's ${...} field"});
    const ValueType S = ValueType::Scalar, V = ValueType::Vector;
    out.push_back({&scene.camera.fovYRad, S, "camera fov"});
    for (const CameraKey& k : scene.camera.keys) {
        const ViewDef& v = k.view;
        switch (v.kind) {
            case ViewDef::Kind::Orbit:
                out.push_back({&v.azimuthRad, S, "camera azimuth"});
                out.push_back({&v.elevationRad, S, "camera elevation"});
                out.push_back({&v.about, V, "orbit about"});
                break;
            case ViewDef::Kind::LookAlong:
                out.push_back({&v.along, V, "look_along axis"});
                out.push_back({&v.right, V, "look_along right"});
                break;
            case ViewDef::Kind::LookAt:
                out.push_back({&v.eye, V, "camera eye"});
                out.push_back({&v.up, V, "camera up"});
                break;
        }
        out.push_back({&v.distance, S, "camera distance"});
        out.push_back({&v.target, V, "camera target"});
    }
    return out;
}

std::vector<std::string> checkValueGraph(Scene& scene) { return GraphCheck(scene).run(); }

}  // namespace cgem::scene
