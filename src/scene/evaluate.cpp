#include "scene/evaluate.hpp"

#include "core/limits.hpp"
#include "math/camera.hpp"
#include "math/rotation.hpp"
#include "scene/objects/build.hpp"
#include "scene/operations.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cgem::scene {

namespace {

[[noreturn]] void fail(const SourceLoc& loc, const std::string& message) {
    throw InputError(loc.str() + ": error: " + message);
}

std::string describe(const Value& v) {
    char buf[96];
    if (v.type == ValueType::Scalar)
        std::snprintf(buf, sizeof buf, "%g", v.scalar);
    else if (v.type == ValueType::Vector)
        std::snprintf(buf, sizeof buf, "(%g, %g, %g)", v.vector.x, v.vector.y, v.vector.z);
    else
        std::snprintf(buf, sizeof buf, "a matrix with a non-finite entry");
    return buf;
}

}  // namespace

glm::dvec3 unitAxisAt(const glm::dvec3& axis, const SourceLoc& at, const WarningSink& warn, const std::string& role) {
    math::CheckedAxis checked;
    try {
        checked = math::checkAxis(axis, role);
    } catch (const InputError& err) {
        fail(at, err.what());
    }
    if (!checked.wasUnit && warn) warn(at.str() + ": warning: " + math::nonUnitAxisWarning(checked, role));
    return checked.unitAxis;
}

double ease(Easing easing, double u) {
    u = std::clamp(u, 0.0, 1.0);
    switch (easing) {
        case Easing::Linear: return u;
        case Easing::EaseIn: return u * u * u;
        case Easing::EaseOut: return 1 - (1 - u) * (1 - u) * (1 - u);
        case Easing::EaseInOut: return u * u * (3 - 2 * u);  // smoothstep
        case Easing::Cubic:  // cubic ease-in-out: flatter ends than smoothstep
            return u < 0.5 ? 4 * u * u * u : 1 - std::pow(-2 * u + 2, 3) / 2;
        case Easing::Hold: return u < 1.0 ? 0.0 : 1.0;
    }
    return u;
}

namespace {

// The keys around t and the eased fraction between them; a == b outside the keys.
struct TrackSegment {
    const Keyframe* a;
    const Keyframe* b;
    double u;
};

TrackSegment segmentAt(const std::vector<Keyframe>& keys, double t) {
    if (t <= keys.front().timeSec) return {&keys.front(), &keys.front(), 0.0};
    if (t >= keys.back().timeSec) return {&keys.back(), &keys.back(), 0.0};
    // First key strictly after t; keys are sorted by the loader.
    auto next =
        std::upper_bound(keys.begin(), keys.end(), t, [](double time, const Keyframe& k) { return time < k.timeSec; });
    const Keyframe& b = *next;
    const Keyframe& a = *(next - 1);
    const double span = b.timeSec - a.timeSec;
    return {&a, &b, ease(b.easing, span > 0 ? (t - a.timeSec) / span : 1.0)};
}

}  // namespace

double sampleTrack(const std::vector<Keyframe>& keys, double t) {
    if (keys.empty()) return 0;
    const TrackSegment s = segmentAt(keys, t);
    return s.a->value + (s.b->value - s.a->value) * s.u;
}

glm::dvec3 sampleVectorTrack(const std::vector<Keyframe>& keys, double t) {
    if (keys.empty()) return glm::dvec3(0);
    const TrackSegment s = segmentAt(keys, t);
    return s.a->vector + (s.b->vector - s.a->vector) * s.u;
}

Value evaluateExpr(const Expr& e, const Environment& env, double t, const WarningSink& warn) {
    switch (e.kind) {
        case Expr::Kind::Number: return Value::of(e.number);
        case Expr::Kind::Vector: return Value::of(e.vector);
        case Expr::Kind::Matrix: return Value::of(e.matrix);
        case Expr::Kind::Track:
            return e.vectorTrack ? Value::of(sampleVectorTrack(e.keys, t)) : Value::of(sampleTrack(e.keys, t));
        case Expr::Kind::Ref: {
            if (auto it = env.find(e.ref); it != env.end()) return it->second;
            if (auto b = builtinValues().find(e.ref); b != builtinValues().end()) return b->second;
            fail(e.loc, "'" + e.ref + "' is not defined");
        }
        case Expr::Kind::Op: break;
    }
    if (!e.op) fail(e.loc, "unknown operation");
    const Operation& op = *e.op;
    std::vector<Value> a;
    a.reserve(e.args.size());
    for (size_t i = 0; i < e.args.size(); ++i) {
        a.push_back(evaluateExpr(e.args[i], env, t, warn));
        const OperandSpec& spec = op.form == OperandForm::List ? op.operands[0] : op.operands.at(i);
        // The type check has made this impossible for loaded scenes; hand-built
        // expressions get the same message instead of a wrong number.
        if (!(spec.accepts & typeBit(a.back().type)))
            fail(e.args[i].loc, std::string(spec.role) + " must be " + describeTypes(spec.accepts) + ", got a " +
                                    typeName(a.back().type));
        if (spec.unitAxis) a.back().vector = unitAxisAt(a.back().vector, e.args[i].loc, warn, spec.key);
    }
    const Value result = op.evaluate(OperandValues(e, a, warn));
    // A value that overflowed or lost its meaning is said where it is computed,
    // not drawn as a blank frame or a "(nan, ...)" label later.
    if (!isFinite(result))
        fail(e.loc, std::string("'") + op.key + "' gives a value that is not finite: " + describe(result) +
                        "; check its operands");
    return result;
}

Environment evaluateValues(const Scene& scene, double t, const WarningSink& warn) {
    Environment env;
    for (const NamedValue& nv : scene.values) env[nv.name] = evaluateExpr(nv.expr, env, t, warn);
    return env;
}

double timelineFactor(const Timeline& show, double t) {
    if (!show.given) return 1.0;
    if (t < show.fromSec || (!show.untilEnd && t > show.untilSec)) return 0.0;
    if (show.fadeSec <= 0) return 1.0;
    double u = (t - show.fromSec) / show.fadeSec;
    if (!show.untilEnd) u = std::min(u, (show.untilSec - t) / show.fadeSec);
    return ease(Easing::EaseInOut, std::min(1.0, u));
}

namespace {

struct EvaluatedView {
    glm::dquat orientation;
    double distance = 0;
    glm::dvec3 target{0};
    glm::dvec3 pole{0, 0, 1};  // what "level" keeps upright
};

EvaluatedView evaluateView(const ViewDef& v, const Environment& env, double t, const WarningSink& warn) {
    auto num = [&](const Expr& e) { return evaluateExpr(e, env, t, warn).scalar; };
    auto vec = [&](const Expr& e) { return evaluateExpr(e, env, t, warn).vector; };
    EvaluatedView out;
    out.target = vec(v.target);
    math::ViewFrame frame;
    switch (v.kind) {
        case ViewDef::Kind::Orbit:
            if (v.aboutGiven) {
                out.pole = unitAxisAt(vec(v.about), v.about.loc, warn, "orbit about");
                frame = math::orbitFrameAbout(out.pole, glm::dvec3(1, 0, 0), num(v.azimuthRad), num(v.elevationRad));
            } else {
                frame = math::orbitFrame(num(v.azimuthRad), num(v.elevationRad));
            }
            out.distance = num(v.distance);
            break;
        case ViewDef::Kind::LookAlong:
            frame = math::lookAlongFrame(unitAxisAt(vec(v.along), v.along.loc, warn, "look_along axis"), vec(v.right));
            out.distance = num(v.distance);
            break;
        case ViewDef::Kind::LookAt: {
            const glm::dvec3 eye = vec(v.eye);
            // `up` is a hint (only its part across the view counts), so any length will do.
            const glm::dvec3 up = vec(v.up);
            if (!(glm::length(up) > 1e-12) || !std::isfinite(glm::length(up)))
                fail(v.up.loc, "camera up must be a non-zero vector");
            out.pole = glm::normalize(up);
            const auto look = math::lookAtFrame(eye, out.target, out.pole);
            if (!look) fail(v.eye.loc, "the camera's eye is at its target: there is no direction to look");
            frame = look->frame;
            out.distance = look->distance;
            break;
        }
    }
    if (!(out.distance > 0)) fail(v.distance.loc, "camera distance must be greater than 0");
    out.orientation = math::orientationOf(frame);
    return out;
}

}  // namespace

CameraView evaluateCamera(const CameraDef& cam, const Environment& env, double t, const WarningSink& warn) {
    // The keys around t; before the first and after the last the view holds.
    const auto& keys = cam.keys;
    auto next =
        std::upper_bound(keys.begin(), keys.end(), t, [](double time, const CameraKey& k) { return time < k.timeSec; });
    EvaluatedView view;
    if (next == keys.begin() || next == keys.end()) {
        view = evaluateView((next == keys.end() ? keys.back() : keys.front()).view, env, t, warn);
    } else {
        const CameraKey& a = *(next - 1);
        const CameraKey& b = *next;
        const double u = ease(b.easing, (t - a.timeSec) / (b.timeSec - a.timeSec));
        const EvaluatedView va = evaluateView(a.view, env, t, warn), vb = evaluateView(b.view, env, t, warn);
        view.orientation = math::slerpShortest(va.orientation, vb.orientation, u);
        view.distance = va.distance + (vb.distance - va.distance) * u;
        view.target = va.target + (vb.target - va.target) * u;
        if (b.level) {
            // Keep the horizon level: the slerped direction, with the roll each key
            // has about the pole blended from one to the other (none when both are
            // level), so the camera never snaps at either key.
            auto rollOf = [&](const math::ViewFrame& f) {
                const math::ViewFrame l = math::levelFrame(f, vb.pole);
                return std::atan2(glm::dot(glm::cross(l.right, f.right), f.back), glm::dot(l.right, f.right));
            };
            const math::ViewFrame turned = math::frameOf(view.orientation);
            const math::ViewFrame level = math::levelFrame(turned, vb.pole);
            const double roll =
                (1 - u) * rollOf(math::frameOf(va.orientation)) + u * rollOf(math::frameOf(vb.orientation));
            view.orientation = glm::angleAxis(roll, level.back) * math::orientationOf(level);
        }
    }
    const math::ViewFrame frame = math::frameOf(view.orientation);
    CameraView out;
    out.target = view.target;
    out.eye = view.target + view.distance * frame.back;
    out.upHint = frame.up;  // exact: the renderer's lookAt keeps it
    out.fovYDeg = evaluateExpr(cam.fovYRad, env, t, warn).scalar * 180.0 / kPi;
    if (!(out.fovYDeg > 0 && out.fovYDeg < 180))
        fail(cam.fovYRad.loc,
             "camera fov must be between 0 and 180 degrees, got " + describe(Value::of(out.fovYDeg)) + " degrees");
    return out;
}

namespace {

// How much of a DrawList there is, so what one object adds can be found.
struct DrawCounts {
    std::size_t primitives, labels, texts, rects, matrices;
    explicit DrawCounts(const DrawList& d)
        : primitives(d.primitives.size()),
          labels(d.labels.size()),
          texts(d.texts.size()),
          rects(d.rects.size()),
          matrices(d.matrices.size()) {}
};

// Fades what was added to `d` since `from` (a group's, ghost's or copy's own opacity).
void scaleOpacityFrom(DrawList& d, const DrawCounts& from, double s) {
    auto scale = [s](auto& items, std::size_t first) {
        for (std::size_t i = first; i < items.size(); ++i) items[i].material.opacity *= s;
    };
    for (std::size_t i = from.primitives; i < d.primitives.size(); ++i)
        std::visit([&](auto& q) { q.material.opacity *= s; }, d.primitives[i]);
    scale(d.labels, from.labels);
    scale(d.texts, from.texts);
    scale(d.rects, from.rects);
    scale(d.matrices, from.matrices);
}

// The items one frame has drawn so far, copies' intermediate images included,
// against kMaxDrawnItemsPerFrame: a copy of a group of copies multiplies, so a
// few lines could otherwise ask for billions.
struct FrameTally {
    std::size_t items = 0;
};

std::size_t itemsAddedSince(const DrawList& d, const DrawCounts& from) {
    return (d.primitives.size() - from.primitives) + (d.labels.size() - from.labels) + (d.texts.size() - from.texts) +
           (d.rects.size() - from.rects) + (d.matrices.size() - from.matrices);
}

bool drawsAnother(const ObjectDef& def) {
    return std::any_of(def.kind->props.begin(), def.kind->props.end(),
                       [](const PropSpec& p) { return p.type == PropType::ObjectRef; });
}

// Draws objects for one frame; ghosts and copies reach other objects, at other
// times, through it. Values are evaluated once per distinct time.
class FrameBuilder : public Builder {
public:
    FrameBuilder(DrawList& drawInto, DrawList& frame, const Scene& scene, std::map<double, Environment>& envs,
                 const WarningSink& warn, FrameTally& tally, int depth = 0, const ObjectDef* copier = nullptr)
        : Builder(drawInto),
          frame_(frame),
          scene_(scene),
          envs_(envs),
          warn_(warn),
          tally_(tally),
          depth_(depth),
          copier_(copier) {}

    void draw(const ObjectDef& def, double t, DrawList& into, double opacityScale) const override {
        if (timelineFactor(def.show, t) <= 0) return;  // off screen: not evaluated at all
        // Groups, ghosts and copies nest; a copy inside the group it copies would never end.
        if (depth_ > kMaxNesting)
            throw InputError(def.loc.str() + ": error: objects copy or contain each other more than " +
                             std::to_string(kMaxNesting) + " deep (a copy or ghost inside what it copies?)");
        const Environment& env = environmentAt(t);
        const Props props(def, env, t, warn_);
        const DrawCounts before(into);
        FrameBuilder b(into, frame_, scene_, envs_, warn_, tally_, depth_ + 1,
                       copier_ || !drawsAnother(def) ? copier_ : &def);
        def.kind->build(props, b);
        tally_.items += itemsAddedSince(into, before);
        if (&into == &frame_)
            frame_.drawnBy.push_back({def.loc.str(), frame_.primitives.size(), frame_.labels.size(),
                                      frame_.texts.size(), frame_.matrices.size()});
        if (tally_.items > kMaxDrawnItemsPerFrame) {
            const ObjectDef& blame = copier_ ? *copier_ : def;
            throw InputError(blame.loc.str() + ": error: " + blame.kind->name + " makes the frame draw more than " +
                             std::to_string(kMaxDrawnItemsPerFrame) +
                             " shapes and texts, the limit per frame (a copy or ghost of a group that holds copies "
                             "multiplies)");
        }
        if (opacityScale != 1.0) scaleOpacityFrom(into, before, opacityScale);
    }

    const ObjectDef* find(const std::string& id) const override { return findObject(scene_.objects, id); }

    const Environment& environmentAt(double t) const {
        auto it = envs_.find(t);
        if (it == envs_.end()) it = envs_.emplace(t, evaluateValues(scene_, t, warn_)).first;
        return it->second;
    }

private:
    static constexpr int kMaxNesting = 32;
    DrawList& frame_;  // the frame being built; a copy draws its original into a list of its own first
    const Scene& scene_;
    std::map<double, Environment>& envs_;
    const WarningSink& warn_;
    FrameTally& tally_;
    int depth_;
    const ObjectDef* copier_;  // the outermost copy or ghost this drawing happens through
};

DrawList evaluateFrame(const Scene& scene, double t, const WarningSink& warn) {
    std::map<double, Environment> envs;
    DrawList out;
    out.background = scene.settings.background;
    FrameTally tally;
    FrameBuilder builder(out, out, scene, envs, warn, tally);
    out.camera = evaluateCamera(scene.camera, builder.environmentAt(t), t, warn);
    for (const ObjectDef& obj : scene.objects) builder.draw(obj, t, out, 1.0);
    return out;
}

}  // namespace

DrawList evaluate(const Scene& scene, double t, const WarningSink& warn) {
    try {
        return evaluateFrame(scene, t, warn);
    } catch (const InputError& e) {
        // A value that goes wrong mid-animation: say when.
        char when[48];
        std::snprintf(when, sizeof when, " (at t = %g s)", t);
        throw InputError(e.what() + std::string(when));
    }
}

bool usesLabels(const Scene& scene) {
    bool any = false;
    forEachObject(scene.objects, [&](const ObjectDef& o) {
        if (o.kind->drawsText) any = true;
        for (size_t i = 0; i < o.props.size(); ++i) {
            const PropSpec& spec = o.kind->props[i];
            const bool text = spec.type == PropType::Text || spec.type == PropType::Texts3;
            if (!text) continue;
            if (o.props[i].given ? !o.props[i].texts.empty() : spec.type == PropType::Texts3) any = true;
        }
    });
    return any;
}

}  // namespace cgem::scene
