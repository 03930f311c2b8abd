#pragma once
// Helpers shared by the scene-layer tests: loading scenes from in-memory text,
// checking diagnostics by position and text, printing numbers exactly, and
// flattening a DrawList so two frames can be compared bit for bit.
#include "core/diagnostics.hpp"
#include "core/draw_list.hpp"
#include "core/error.hpp"
#include "scene/evaluate.hpp"
#include "scene/load_yaml.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

namespace cgem::scene::test {

inline constexpr const char* kFile = "test.yaml";

// Loads `text` as test.yaml; warnings go to `log`.
inline Scene load(const std::string& text, WarningLog& log) { return loadSceneString(text, kFile, log.sink()); }

// The what() of the InputError that loading `text` throws, or "" (with a test
// failure) if it loads.
inline std::string loadError(const std::string& text) {
    WarningLog log;
    try {
        loadSceneString(text, kFile, log.sink());
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected an InputError when loading:\n" << text;
    return "";
}

inline std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

// Every line is "test.yaml:line:column: <severity>: message".
inline ::testing::AssertionResult allLinesAre(const std::string& text, const std::string& severity) {
    const std::regex form("^test\\.yaml:[0-9]+:[0-9]+: " + severity + ": .+$");
    const auto lines = splitLines(text);
    if (lines.empty()) return ::testing::AssertionFailure() << "no diagnostics at all";
    for (const auto& line : lines)
        if (!std::regex_match(line, form))
            return ::testing::AssertionFailure() << "malformed " << severity << " line: '" << line << "' in:\n" << text;
    return ::testing::AssertionSuccess();
}

// Some line of `text` starts with "test.yaml:<where>: <severity>: " and contains
// every fragment.
inline ::testing::AssertionResult hasDiagnostic(const std::vector<std::string>& lines, const std::string& severity,
                                                const std::string& where,
                                                std::initializer_list<std::string> fragments) {
    const std::string prefix = std::string(kFile) + ":" + where + ": " + severity + ": ";
    for (const auto& line : lines) {
        if (line.rfind(prefix, 0) != 0) continue;
        bool all = true;
        for (const auto& f : fragments) all = all && line.find(f) != std::string::npos;
        if (all) return ::testing::AssertionSuccess();
    }
    auto failure = ::testing::AssertionFailure();
    failure << "no line starting '" << prefix << "' containing";
    for (const auto& f : fragments) failure << " '" << f << "'";
    failure << "; got:";
    for (const auto& line : lines) failure << "\n  " << line;
    return failure;
}

inline ::testing::AssertionResult hasError(const std::string& what, const std::string& where,
                                           std::initializer_list<std::string> fragments) {
    return hasDiagnostic(splitLines(what), "error", where, fragments);
}

inline ::testing::AssertionResult hasWarning(const WarningLog& log, const std::string& where,
                                             std::initializer_list<std::string> fragments) {
    return hasDiagnostic(log.messages, "warning", where, fragments);
}

// Full precision, so a number printed into a scene reads back as the same double.
inline std::string num(double x) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
}

inline std::string vec(const glm::dvec3& v) { return "[" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + "]"; }

inline std::string str(const glm::dvec3& v) {
    std::ostringstream out;
    out.precision(17);
    out << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return out.str();
}

inline ::testing::AssertionResult near(const glm::dvec3& actual, const glm::dvec3& expected, double tol) {
    for (int i = 0; i < 3; ++i)
        if (!(std::abs(actual[i] - expected[i]) <= tol))
            return ::testing::AssertionFailure()
                   << "got " << str(actual) << ", expected " << str(expected) << " (tolerance " << tol << ")";
    return ::testing::AssertionSuccess();
}

// An object's property as read, by its name in the kind's schema (tests only:
// kinds' C++ code uses typed handles).
inline const PropertyDef& prop(const ObjectDef& o, const std::string& name) {
    const PropSpec* spec = o.kind->find(name);
    if (!spec) throw std::logic_error(o.kind->name + " has no property '" + name + "'");
    return o.props[static_cast<size_t>(spec - o.kind->props.data())];
}
inline bool flag(const ObjectDef& o, const std::string& name) {
    const PropertyDef& d = prop(o, name);
    return d.given && std::get<bool>(d.fixed);
}

// Every number in a DrawList, in order, tagged with each primitive's kind.
inline std::vector<double> flatten(const DrawList& d) {
    std::vector<double> out;
    // push_back rather than insert(end, {...}): GCC 12 misreports the latter
    // (-Wstringop-overflow) at -O2.
    auto push = [&](std::initializer_list<double> values) {
        for (double x : values) out.push_back(x);
    };
    auto put = [&](const glm::dvec3& v) { push({v.x, v.y, v.z}); };
    auto placed = [&](const Placement& p) {
        for (int c = 0; c < 3; ++c) put(p.linear[c]);
        put(p.shift);
    };
    auto mat = [&](const Material& m) { push({m.color.r, m.color.g, m.color.b, m.opacity}); };
    push({d.background.r, d.background.g, d.background.b});
    put(d.camera.eye);
    put(d.camera.target);
    put(d.camera.upHint);
    out.push_back(d.camera.fovYDeg);
    for (const Primitive& p : d.primitives) {
        out.push_back(static_cast<double>(p.index()));
        std::visit(
            [&](const auto& q) {
                using T = std::decay_t<decltype(q)>;
                if constexpr (std::is_same_v<T, ArrowPrim>) {
                    put(q.from), put(q.to), out.push_back(q.shaftRadius);
                } else if constexpr (std::is_same_v<T, SegmentPrim>) {
                    put(q.from), put(q.to), out.push_back(q.radius), out.push_back(q.dashLength);
                } else if constexpr (std::is_same_v<T, ConeSurfacePrim>) {
                    put(q.apex), put(q.unitAxis), put(q.startEdge), out.push_back(q.sweepRad);
                    placed(q.placement);
                } else if constexpr (std::is_same_v<T, ArcPrim>) {
                    put(q.center), put(q.unitNormal), put(q.startRadial), out.push_back(q.sweepRad);
                    out.push_back(q.tubeRadius);
                    placed(q.placement);
                } else if constexpr (std::is_same_v<T, DiskPrim>) {
                    put(q.center), put(q.unitNormal), out.push_back(q.radius);
                    placed(q.placement);
                } else if constexpr (std::is_same_v<T, BoxPrim>) {
                    put(q.origin), put(q.edges[0]), put(q.edges[1]), put(q.edges[2]);
                } else if constexpr (std::is_same_v<T, PlanePrim>) {
                    put(q.center), put(q.halfU), put(q.halfV);
                } else {
                    static_assert(std::is_same_v<T, PointPrim>);
                    put(q.position), out.push_back(q.radius);
                }
                mat(q.material);
            },
            p);
    }
    for (const LabelPrim& l : d.labels) {
        for (char c : l.markup) out.push_back(static_cast<double>(c));
        put(l.anchor), put(l.awayFrom), push({l.offsetPx.x, l.offsetPx.y, l.sizePx});
        mat(l.material);
    }
    return out;
}

}  // namespace cgem::scene::test
