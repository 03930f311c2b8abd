#include "scene/evaluate.hpp"

#include "math/camera.hpp"
#include "math/rotation.hpp"
#include "scene/text_template.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cgem::scene {

namespace {

constexpr double kPi = 3.14159265358979323846;

[[noreturn]] void fail(const SourceLoc& loc, const std::string& message) {
    throw InputError(loc.str() + ": error: " + message);
}

glm::dvec3 asVector(const Value& v, const Expr& e, const char* role) {
    if (v.type != ValueType::Vector) fail(e.loc, std::string(role) + " must be a vector, got a scalar");
    return v.vector;
}

double asScalar(const Value& v, const Expr& e, const char* role) {
    if (v.type != ValueType::Scalar) fail(e.loc, std::string(role) + " must be a scalar, got a vector");
    return v.scalar;
}

Value scalar(double s) { return Value{ValueType::Scalar, s, glm::dvec3(0)}; }
Value vector(const glm::dvec3& v) { return Value{ValueType::Vector, 0, v}; }

// The handout's warning, enforced: an axis is unit or we say so.
glm::dvec3 unitAxisOf(const Value& v, const Expr& e, const WarningSink& warn, const char* role = "axis") {
    const glm::dvec3 axis = asVector(v, e, role);
    math::CheckedAxis checked;
    try {
        checked = math::checkAxis(axis, role);
    } catch (const InputError& err) {
        fail(e.loc, err.what());
    }
    if (!checked.wasUnit && warn) warn(e.loc.str() + ": warning: " + math::nonUnitAxisWarning(checked, role));
    return checked.unitAxis;
}

}  // namespace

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
    auto next = std::upper_bound(keys.begin(), keys.end(), t,
                                 [](double time, const Keyframe& k) { return time < k.timeSec; });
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
        case Expr::Kind::Number: return scalar(e.number);
        case Expr::Kind::Vector: return vector(e.vector);
        case Expr::Kind::Track: return e.vectorTrack ? vector(sampleVectorTrack(e.keys, t)) : scalar(sampleTrack(e.keys, t));
        case Expr::Kind::Ref: {
            auto it = env.find(e.ref);
            if (it == env.end()) fail(e.loc, "'" + e.ref + "' is not defined");
            return it->second;
        }
        case Expr::Kind::Op: break;
    }
    std::vector<Value> a;
    a.reserve(e.args.size());
    for (const Expr& arg : e.args) a.push_back(evaluateExpr(arg, env, t, warn));
    auto vec = [&](size_t i, const char* role) { return asVector(a[i], e.args[i], role); };
    auto num = [&](size_t i, const char* role) { return asScalar(a[i], e.args[i], role); };
    switch (e.op) {
        case Op::Normalize: {
            const glm::dvec3 v = vec(0, "normalize's operand");
            const double len = glm::length(v);
            if (!(len >= math::kMinAxisLength) || !std::isfinite(len)) fail(e.loc, "cannot normalize a zero vector");
            return vector(v / len);
        }
        case Op::Parallel: return vector(math::parallelPart(vec(0, "vector"), unitAxisOf(a[1], e.args[1], warn)));
        case Op::Perpendicular:
            return vector(math::perpendicularPart(vec(0, "vector"), unitAxisOf(a[1], e.args[1], warn)));
        case Op::Rotate:
            return vector(math::rotateAbout(vec(0, "vector"), unitAxisOf(a[1], e.args[1], warn), num(2, "angle")));
        case Op::FormulaUnnormalized: {
            // Deliberately not normalized, and never silently: say what it means.
            const glm::dvec3 axis = vec(1, "axis");
            const double len = glm::length(axis);
            if (!std::isfinite(len) || len < math::kMinAxisLength) fail(e.args[1].loc, "the axis is zero or not finite");
            if (std::abs(len - 1) > math::kUnitTolerance && warn) {
                char buf[160];
                std::snprintf(buf, sizeof buf,
                              ": warning: formula_unnormalized: axis has length %.6g, not 1; the rotation formula "
                              "applied to it gives a matrix that is not a rotation (as asked)",
                              len);
                warn(e.args[1].loc.str() + buf);
            }
            return vector(math::closedFormMatrixUnchecked(axis, num(2, "angle")) * vec(0, "vector"));
        }
        case Op::Cross: return vector(glm::cross(vec(0, "cross operand"), vec(1, "cross operand")));
        case Op::Dot: return scalar(glm::dot(vec(0, "dot operand"), vec(1, "dot operand")));
        case Op::Add: {
            if (a[0].type == ValueType::Scalar) {
                double s = 0;
                for (size_t i = 0; i < a.size(); ++i) s += num(i, "sum term");
                return scalar(s);
            }
            glm::dvec3 s(0);
            for (size_t i = 0; i < a.size(); ++i) s += vec(i, "sum term");
            return vector(s);
        }
        case Op::Subtract:
            if (a[0].type == ValueType::Scalar) return scalar(num(0, "difference term") - num(1, "difference term"));
            return vector(vec(0, "difference term") - vec(1, "difference term"));
        case Op::Scale:
            if (a[0].type == ValueType::Scalar) return scalar(num(0, "scaled value") * num(1, "factor"));
            return vector(vec(0, "scaled vector") * num(1, "factor"));
        case Op::Length: return scalar(glm::length(vec(0, "length operand")));
        case Op::Divide: {
            const double d = num(1, "divisor");
            if (d == 0 || !std::isfinite(d)) fail(e.args[1].loc, "division by zero");
            if (a[0].type == ValueType::Scalar) return scalar(num(0, "dividend") / d);
            return vector(vec(0, "dividend") / d);
        }
        case Op::Cos: return scalar(std::cos(num(0, "angle")));
        case Op::Sin: return scalar(std::sin(num(0, "angle")));
        case Op::AngleBetween: {
            const glm::dvec3 u = vec(0, "angle operand"), v = vec(1, "angle operand");
            if (glm::length(u) < 1e-12 || glm::length(v) < 1e-12) fail(e.loc, "angle with a zero vector is undefined");
            return scalar(math::angleBetween(u, v));
        }
    }
    fail(e.loc, "unknown operation");
}

Environment evaluateValues(const Scene& scene, double t, const WarningSink& warn) {
    Environment env;
    for (const NamedValue& nv : scene.values) env[nv.name] = evaluateExpr(nv.expr, env, t, warn);
    return env;
}

namespace {

struct ObjectEvaluator {
    const ObjectDef& obj;
    const Environment& env;
    double t;
    const WarningSink& warn;

    const Expr* find(const char* key) const {
        auto it = obj.props.find(key);
        return it == obj.props.end() ? nullptr : &it->second;
    }
    double num(const char* key, double fallback) const {
        const Expr* e = find(key);
        return e ? asScalar(evaluateExpr(*e, env, t, warn), *e, key) : fallback;
    }
    glm::dvec3 vec(const char* key, const glm::dvec3& fallback) const {
        const Expr* e = find(key);
        return e ? asVector(evaluateExpr(*e, env, t, warn), *e, key) : fallback;
    }
    glm::dvec3 axis(const char* key) const {
        const Expr* e = find(key);
        return unitAxisOf(evaluateExpr(*e, env, t, warn), *e, warn, key);  // required: the loader checked
    }
    Color color() const {
        if (obj.colorKeys.empty()) return obj.color;
        const glm::dvec3 c = sampleVectorTrack(obj.colorKeys, t);
        return {float(c.x), float(c.y), float(c.z)};
    }
    Material material(double defaultOpacity) const {
        return Material{color(), std::clamp(num("opacity", defaultOpacity), 0.0, 1.0)};
    }
    // The object's text with each ${field} replaced by the value's current number.
    std::string text() const {
        std::string out = obj.text;
        const auto fields = parseTemplate(obj.text);
        for (size_t i = fields.size(); i-- > 0;) {
            const auto field = obj.props.find("$" + std::to_string(i));
            if (field == obj.props.end()) fail(obj.loc, "this object's text cannot show live values");
            const Expr& e = field->second;
            const Value v = evaluateExpr(e, env, t, warn);
            std::string s;
            if (v.type == ValueType::Scalar) {
                s = formatNumber(v.scalar, fields[i], obj.decimals);
            } else {
                s = "(" + formatNumber(v.vector.x, fields[i], obj.decimals) + ", " +
                    formatNumber(v.vector.y, fields[i], obj.decimals) + ", " +
                    formatNumber(v.vector.z, fields[i], obj.decimals) + ")";
            }
            out.replace(fields[i].begin, fields[i].end - fields[i].begin, s);
        }
        return out;
    }
};

// A bracketed 3x3 matrix on the screen, its columns given as vectors (so it
// shows exactly what the math core computed) and coloured per column.
void addMatrix(DrawList& out, const ObjectEvaluator& o) {
    const double size = o.num("size", 28);
    const Material m = o.material(1);
    const int decimals = o.obj.decimals;
    const double cellW = size * 0.56 * (decimals + 3), rowH = size * 1.3, gap = size * 0.5;
    const double bracketW = std::max(1.5, size * 0.07), serif = size * 0.3, pad = size * 0.25;
    const double width = 2 * (bracketW + pad) + 3 * cellW + 2 * gap, height = 3 * rowH + pad;
    // The anchor applies to the bracketed block.
    glm::dvec2 topLeft = o.obj.positionPx;
    if (o.obj.halign == HAlign::Center) topLeft.x -= width / 2;
    if (o.obj.halign == HAlign::Right) topLeft.x -= width;
    if (o.obj.valign == VAlign::Middle) topLeft.y -= height / 2;
    if (o.obj.valign == VAlign::Bottom) topLeft.y -= height;
    const double x0 = topLeft.x, y0 = topLeft.y;
    // Brackets: a bar with two serifs on each side.
    for (double side : {0.0, 1.0}) {
        const double bx = side == 0 ? x0 : x0 + width - bracketW;
        const double sx = side == 0 ? x0 : x0 + width - serif;
        out.rects.push_back(ScreenRect{{bx, y0}, {bracketW, height}, m});
        out.rects.push_back(ScreenRect{{sx, y0}, {serif, bracketW}, m});
        out.rects.push_back(ScreenRect{{sx, y0 + height - bracketW}, {serif, bracketW}, m});
    }
    for (int c = 0; c < 3; ++c) {
        const glm::dvec3 col = o.vec(("column" + std::to_string(c)).c_str(), glm::dvec3(0));
        const Material cm{o.obj.columnColors.empty() ? m.color : o.obj.columnColors[static_cast<size_t>(c)], m.opacity};
        const double right = x0 + bracketW + pad + (c + 1) * cellW + c * gap;
        for (int r = 0; r < 3; ++r) {
            TemplateField f;
            out.texts.push_back(ScreenText{formatNumber(col[r], f, decimals),
                                           {right, y0 + pad / 2 + (r + 0.5) * rowH},
                                           HAlign::Right,
                                           VAlign::Middle,
                                           size,
                                           cm});
        }
    }
    if (!o.obj.text.empty())
        out.texts.push_back(ScreenText{o.obj.text, {x0 - size * 0.4, y0 + height / 2}, HAlign::Right, VAlign::Middle,
                                       size, m});
}

// A curved arrow for an angle: either a turn by `angle` about `axis` starting
// towards `start`, or the angle between `from` and `to` (like φ between a and v).
void addAngleMarker(DrawList& out, const ObjectEvaluator& o) {
    const glm::dvec3 center = o.vec("center", glm::dvec3(0));
    const double radius = o.num("radius", 0.5);
    const double tube = o.num("tube", 0.01);
    const Material m = o.material(1);
    glm::dvec3 axis, radial;
    double sweep;
    bool head;
    if (o.find("axis")) {
        axis = o.axis("axis");
        const glm::dvec3 start = math::perpendicularPart(o.vec("start", glm::dvec3(0)), axis);
        if (glm::length(start) < 1e-12) fail(o.find("start")->loc, "the angle's start is parallel to its axis");
        radial = radius * glm::normalize(start);
        sweep = o.num("angle", 0.0);
        head = o.obj.head != 0;
    } else {
        const glm::dvec3 u = o.vec("from", glm::dvec3(0)), w = o.vec("to", glm::dvec3(0));
        const glm::dvec3 n = glm::cross(u, w);
        if (glm::length(u) < 1e-12 || glm::length(w) < 1e-12 || glm::length(n) < 1e-12 * glm::length(u) * glm::length(w))
            fail(o.obj.loc, "the angle between parallel or zero vectors has no plane to draw in");
        axis = glm::normalize(n);
        radial = radius * glm::normalize(u);
        sweep = math::angleBetween(u, w);
        head = o.obj.head == 1;
    }
    if (std::abs(sweep) < 1e-9) return;
    const glm::dvec3 end = math::rotateAbout(radial, axis, sweep);
    double arcSweep = sweep;
    if (head) {
        // The head takes the arc's last stretch, pointing along the turn.
        const double headLen = std::min(0.45 * std::abs(sweep) * radius, 9.0 * tube);
        const double headAngle = headLen / radius * (sweep > 0 ? 1 : -1);
        arcSweep = sweep - headAngle;
        const glm::dvec3 headBase = center + math::rotateAbout(radial, axis, arcSweep);
        out.primitives.push_back(ArrowPrim{headBase - (center + end - headBase) * 1e-3, center + end, tube * 1.1, m});
    }
    out.primitives.push_back(ArcPrim{center, axis, radial, arcSweep, tube, m, {}});
    if (!o.obj.text.empty()) {
        // Centred on a point outside the arc's middle, in 3D: pushing outward on
        // the screen would slide along the arc when the circle is seen at a slant.
        const glm::dvec3 outside = center + 1.45 * math::rotateAbout(radial, axis, sweep / 2);
        out.labels.push_back(LabelPrim{o.text(), outside, outside, o.obj.offsetPx, o.num("label_size", 28), m});
    }
}

void addObject(DrawList& out, const ObjectEvaluator& o) {
    switch (o.obj.kind) {
        case ObjectKind::Arrow: {
            const glm::dvec3 from = o.vec("from", glm::dvec3(0));
            const glm::dvec3 to = o.vec("to", glm::dvec3(0));
            const double grow = std::clamp(o.num("grow", 1.0), 0.0, 1.0);  // draw-on, from the tail
            const glm::dvec3 tip = from + grow * (to - from);
            const Material m = o.material(1);
            out.primitives.push_back(ArrowPrim{from, tip, o.num("radius", 0.025), m});
            if (!o.obj.text.empty() && grow > 0)
                out.labels.push_back(LabelPrim{o.text(), tip, from, o.obj.offsetPx, o.num("label_size", 30), m});
            return;
        }
        case ObjectKind::Line: {
            const glm::dvec3 from = o.vec("from", glm::dvec3(0));
            const glm::dvec3 to = o.vec("to", glm::dvec3(0));
            const double dash = o.obj.dashed ? o.num("dash", 0.07) : 0.0;
            out.primitives.push_back(SegmentPrim{from, to, o.num("radius", 0.008), dash, o.material(1)});
            return;
        }
        case ObjectKind::Cone:
            out.primitives.push_back(ConeSurfacePrim{o.vec("apex", glm::dvec3(0)), o.axis("axis"),
                                                     o.vec("edge", glm::dvec3(0)), o.num("angle", 2 * kPi),
                                                     o.material(0.3), {}});
            return;
        case ObjectKind::Arc:
            out.primitives.push_back(ArcPrim{o.vec("center", glm::dvec3(0)), o.axis("axis"),
                                             o.vec("start", glm::dvec3(0)), o.num("angle", 2 * kPi),
                                             o.num("radius", 0.012), o.material(1), {}});
            return;
        case ObjectKind::Disk:
            out.primitives.push_back(DiskPrim{o.vec("center", glm::dvec3(0)), o.axis("normal"), o.num("radius", 1.0),
                                              o.material(0.2), {}});
            return;
        case ObjectKind::Point:
            out.primitives.push_back(PointPrim{o.vec("at", glm::dvec3(0)), o.num("radius", 0.035), o.material(1)});
            return;
        case ObjectKind::Label: {
            const glm::dvec3 at = o.vec("at", glm::dvec3(0));
            out.labels.push_back(LabelPrim{o.text(), at, at, o.obj.offsetPx, o.num("size", 30), o.material(1)});
            return;
        }
        case ObjectKind::Text:
            out.texts.push_back(ScreenText{o.text(), o.obj.positionPx, o.obj.halign, o.obj.valign, o.num("size", 30),
                                           o.material(1)});
            return;
        case ObjectKind::Matrix: addMatrix(out, o); return;
        case ObjectKind::Angle: addAngleMarker(out, o); return;
        case ObjectKind::Box: {
            // Faces, translucent by default, and the twelve edges, opaque.
            BoxPrim box;
            box.origin = o.vec("origin", glm::dvec3(0));
            for (int i = 0; i < 3; ++i)
                box.edges[i] = o.vec(("column" + std::to_string(i)).c_str(), glm::dvec3(i == 0, i == 1, i == 2));
            box.material = o.material(0.35);
            out.primitives.push_back(box);
            const double r = o.num("edge_radius", 0.008);
            const Material edge{box.material.color, std::min(1.0, 2.5 * box.material.opacity)};
            for (int i = 0; i < 3; ++i) {
                const glm::dvec3 &u = box.edges[(i + 1) % 3], &w = box.edges[(i + 2) % 3];
                for (const glm::dvec3& corner : {glm::dvec3(0), u, w, u + w})
                    out.primitives.push_back(SegmentPrim{box.origin + corner, box.origin + corner + box.edges[i], r, 0.0, edge});
            }
            return;
        }
        case ObjectKind::Ghost: return;  // evaluate() draws ghosts: they need the scene at another time
        case ObjectKind::Axes: {
            const double len = o.num("length", 1.5);
            const double r = o.num("radius", 0.012);
            const Material m = o.material(1);
            const glm::dvec3 unit[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
            for (int i = 0; i < 3; ++i) {
                if (!o.obj.axesShown[static_cast<size_t>(i)]) continue;
                out.primitives.push_back(ArrowPrim{glm::dvec3(0), len * unit[i], r, m});
                if (!o.obj.axisLabels.empty())
                    out.labels.push_back(LabelPrim{o.obj.axisLabels[i], len * unit[i], glm::dvec3(0), glm::dvec2(0),
                                                   o.num("label_size", 24), m});
            }
            return;
        }
    }
}

}  // namespace

namespace {

struct EvaluatedView {
    glm::dquat orientation;
    double distance = 0;
    glm::dvec3 target{0};
};

EvaluatedView evaluateView(const ViewDef& v, const Environment& env, double t, const WarningSink& warn) {
    auto num = [&](const Expr& e, const char* role) { return asScalar(evaluateExpr(e, env, t, warn), e, role); };
    auto vec = [&](const Expr& e, const char* role) { return asVector(evaluateExpr(e, env, t, warn), e, role); };
    const math::ViewFrame frame =
        v.kind == ViewDef::Kind::Orbit
            ? math::orbitFrame(num(v.azimuthRad, "azimuth"), num(v.elevationRad, "elevation"))
            : math::lookAlongFrame(unitAxisOf(evaluateExpr(v.along, env, t, warn), v.along, warn, "look_along axis"),
                                   vec(v.right, "look_along right"));
    const double distance = num(v.distance, "distance");
    if (!(distance > 0)) fail(v.distance.loc, "camera distance must be greater than 0");
    return {math::orientationOf(frame), distance, vec(v.target, "target")};
}

}  // namespace

DrawList evaluateFrame(const Scene& scene, double t, const WarningSink& warn);

CameraView evaluateCamera(const CameraDef& cam, const Environment& env, double t, const WarningSink& warn) {
    // The keys around t; before the first and after the last the view holds.
    const auto& keys = cam.keys;
    auto next = std::upper_bound(keys.begin(), keys.end(), t,
                                 [](double time, const CameraKey& k) { return time < k.timeSec; });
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
    }
    const math::ViewFrame frame = math::frameOf(view.orientation);
    CameraView out;
    out.target = view.target;
    out.eye = view.target + view.distance * frame.back;
    out.upHint = frame.up;  // exact: the renderer's lookAt keeps it
    out.fovYDeg = asScalar(evaluateExpr(cam.fovYRad, env, t, warn), cam.fovYRad, "fov") * 180.0 / kPi;
    return out;
}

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

DrawList evaluateFrame(const Scene& scene, double t, const WarningSink& warn) {
    const Environment env = evaluateValues(scene, t, warn);
    DrawList out;
    out.background = scene.settings.background;

    out.camera = evaluateCamera(scene.camera, env, t, warn);

    std::map<double, Environment> ghostTimes;
    for (const ObjectDef& obj : scene.objects) {
        if (obj.kind != ObjectKind::Ghost) {
            addObject(out, ObjectEvaluator{obj, env, t, warn});
            continue;
        }
        // A faded copy of another object as it was at the ghost's time.
        const auto original = std::find_if(scene.objects.begin(), scene.objects.end(),
                                           [&](const ObjectDef& o) { return o.id == obj.ghostOf; });
        if (original == scene.objects.end()) fail(obj.loc, "ghost of '" + obj.ghostOf + "': no object has that id");
        DrawList copy;
        // Ghosts of one moment share one evaluation of the values.
        auto then = ghostTimes.find(obj.ghostTimeSec);
        if (then == ghostTimes.end())
            then = ghostTimes.emplace(obj.ghostTimeSec, evaluateValues(scene, obj.ghostTimeSec, warn)).first;
        addObject(copy, ObjectEvaluator{*original, then->second, obj.ghostTimeSec, warn});
        const double opacity = std::clamp(ObjectEvaluator{obj, env, t, warn}.num("opacity", 0.3), 0.0, 1.0);
        for (Primitive& p : copy.primitives) {
            std::visit([&](auto& prim) { prim.material.opacity *= opacity; }, p);
            out.primitives.push_back(std::move(p));
        }
    }
    return out;
}

}  // namespace cgem::scene
