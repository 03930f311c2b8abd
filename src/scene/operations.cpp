#include "scene/operations.hpp"

#include "math/rotation.hpp"
#include "scene/scene.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdio>

namespace cgem::scene {

std::string describeTypes(TypeSet set) {
    std::vector<std::string> names;
    for (ValueType t : {ValueType::Scalar, ValueType::Vector, ValueType::Matrix})
        if (set & typeBit(t)) names.push_back(typeName(t));
    std::string out;
    for (size_t i = 0; i < names.size(); ++i)
        out += (i == 0 ? "a " : i + 1 == names.size() ? " or a " : ", a ") + names[i];
    return out;
}

void OperandValues::fail(const std::string& message) const {
    throw InputError(expr_.loc.str() + ": error: " + message);
}

void OperandValues::failAt(std::size_t i, const std::string& message) const {
    throw InputError(expr_.args[i].loc.str() + ": error: " + message);
}

void OperandValues::warnAt(std::size_t i, const std::string& message) const {
    if (warn_) warn_(expr_.args[i].loc.str() + ": warning: " + message);
}

namespace {

using V = const OperandValues&;

// A sum or difference of numbers, vectors or matrices alike.
template <class Combine>
Value combine(V a, Combine op) {
    Value acc = a[0];
    for (size_t i = 1; i < a.size(); ++i) {
        acc.scalar = op(acc.scalar, a[i].scalar);
        acc.vector = op(acc.vector, a[i].vector);
        acc.matrix = op(acc.matrix, a[i].matrix);
    }
    return acc;
}

Value scaled(const Value& x, double s) {
    switch (x.type) {
        case ValueType::Scalar: return Value::of(x.scalar * s);
        case ValueType::Vector: return Value::of(x.vector * s);
        case ValueType::Matrix: return Value::of(x.matrix * s);
    }
    return x;
}

glm::dmat3 reflectionAcross(const glm::dvec3& unitNormal) {
    return glm::dmat3(1.0) - 2.0 * glm::outerProduct(unitNormal, unitNormal);
}

}  // namespace

const std::vector<Operation>& operations() {
    using F = OperandForm;
    using R = ResultRule;
    const ValueType S = ValueType::Scalar, Vec = ValueType::Vector, M = ValueType::Matrix;
    static const std::vector<Operation> table = {
        {"normalize",
         F::Single,
         {{"normalize", kVector, "normalize's operand"}},
         1,
         1,
         R::Declared,
         Vec,
         false,
         "{normalize: v}",
         "`v / |v|`",
         [](V a) {
             const double len = glm::length(a.vector(0));
             if (!(len >= math::kMinAxisLength) || !std::isfinite(len)) a.fail("cannot normalize a zero vector");
             return Value::of(a.vector(0) / len);
         }},
        {"parallel",
         F::Single,
         {{"parallel", kVector, "the vector to split"}, {"axis", kVector, "the axis", true}},
         1,
         1,
         R::Declared,
         Vec,
         false,
         "{parallel: v, axis: a}",
         "`v∥ = (a·v) a`",
         [](V a) { return Value::of(math::parallelPart(a.vector(0), a.vector(1))); }},
        {"perpendicular",
         F::Single,
         {{"perpendicular", kVector, "the vector to split"}, {"axis", kVector, "the axis", true}},
         1,
         1,
         R::Declared,
         Vec,
         false,
         "{perpendicular: v, axis: a}",
         "`v⊥ = v − (a·v) a`",
         [](V a) { return Value::of(math::perpendicularPart(a.vector(0), a.vector(1))); }},
        {"rotate",
         F::Single,
         {{"rotate", kVector, "the vector to rotate"},
          {"axis", kVector, "the axis", true},
          {"angle", kNumber, "the angle"}},
         1,
         1,
         R::Declared,
         Vec,
         false,
         "{rotate: v, axis: a, angle: theta}",
         "`R(v)`, the rotation of `v` about `a` by `theta`",
         [](V a) { return Value::of(math::rotateAbout(a.vector(0), a.vector(1), a.number(2))); }},
        {"cross",
         F::List,
         {{"", kVector, "cross operand"}},
         2,
         2,
         R::Declared,
         Vec,
         false,
         "{cross: [u, v]}",
         "`u × v`",
         [](V a) { return Value::of(glm::cross(a.vector(0), a.vector(1))); }},
        {"dot",
         F::List,
         {{"", kVector, "dot operand"}},
         2,
         2,
         R::Declared,
         S,
         false,
         "{dot: [u, v]}",
         "`u · v`",
         [](V a) { return Value::of(glm::dot(a.vector(0), a.vector(1))); }},
        {"add",
         F::List,
         {{"", kAnyType, "every term"}},
         2,
         16,
         R::SameAsFirst,
         S,
         true,
         "{add: [u, v, ...]}",
         "the sum (numbers, vectors or matrices)",
         [](V a) { return combine(a, [](auto x, auto y) { return x + y; }); }},
        {"subtract",
         F::List,
         {{"", kAnyType, "every term"}},
         2,
         2,
         R::SameAsFirst,
         S,
         true,
         "{subtract: [u, v]}",
         "the difference `u − v`",
         [](V a) { return combine(a, [](auto x, auto y) { return x - y; }); }},
        {"scale",
         F::Single,
         {{"scale", kAnyType, "the scaled value"}, {"by", kNumber, "the factor 'by'"}},
         1,
         1,
         R::SameAsFirst,
         S,
         false,
         "{scale: v, by: s}",
         "`s v` (a number, vector or matrix times `s`)",
         [](V a) { return scaled(a[0], a.number(1)); }},
        {"length",
         F::Single,
         {{"length", kVector, "length's operand"}},
         1,
         1,
         R::Declared,
         S,
         false,
         "{length: v}",
         "`|v|`",
         [](V a) { return Value::of(glm::length(a.vector(0))); }},
        {"angle_between",
         F::List,
         {{"", kVector, "angle operand"}},
         2,
         2,
         R::Declared,
         S,
         false,
         "{angle_between: [u, v]}",
         "the angle between `u` and `v`, radians",
         [](V a) {
             if (glm::length(a.vector(0)) < 1e-12 || glm::length(a.vector(1)) < 1e-12)
                 a.fail("angle with a zero vector is undefined");
             return Value::of(math::angleBetween(a.vector(0), a.vector(1)));
         }},
        {"divide",
         F::Single,
         {{"divide", kAnyType, "the dividend"}, {"by", kNumber, "the divisor 'by'"}},
         1,
         1,
         R::SameAsFirst,
         S,
         false,
         "{divide: v, by: s}",
         "`v / s`; dividing by zero is an error",
         [](V a) {
             const double d = a.number(1);
             if (d == 0 || !std::isfinite(d)) a.failAt(1, "division by zero");
             return scaled(a[0], 1.0 / d);
         }},
        {"cos",
         F::Single,
         {{"cos", kNumber, "the angle"}},
         1,
         1,
         R::Declared,
         S,
         false,
         "{cos: theta}",
         "cosine of an angle",
         [](V a) { return Value::of(std::cos(a.number(0))); }},
        {"sin",
         F::Single,
         {{"sin", kNumber, "the angle"}},
         1,
         1,
         R::Declared,
         S,
         false,
         "{sin: theta}",
         "sine of an angle",
         [](V a) { return Value::of(std::sin(a.number(0))); }},
        {"formula_unnormalized",
         F::Single,
         {{"formula_unnormalized", kVector, "the vector to rotate"},
          {"axis", kVector, "the axis"},
          {"angle", kNumber, "the angle"}},
         1,
         1,
         R::Declared,
         Vec,
         false,
         "{formula_unnormalized: v, axis: b, angle: theta}",
         "the closed form `c I + (1−c) b bᵀ + s [b]×` applied to `v` with `b` as given, *not* normalized: the "
         "handout's warning made visible (a non-unit `b` is reported, and the result is not a rotation)",
         [](V a) {
             // Deliberately not normalized, and never silently: say what it means.
             const double len = glm::length(a.vector(1));
             if (!std::isfinite(len) || len < math::kMinAxisLength) a.failAt(1, "the axis is zero or not finite");
             if (std::abs(len - 1) > math::kUnitTolerance) {
                 char buf[200];
                 std::snprintf(buf, sizeof buf,
                               "formula_unnormalized: axis has length %.6g, not 1; the rotation formula applied to it "
                               "gives a matrix that is not a rotation (as asked)",
                               len);
                 a.warnAt(1, buf);
             }
             return Value::of(math::closedFormMatrixUnchecked(a.vector(1), a.number(2)) * a.vector(0));
         }},
        // ---- matrices ----
        {"rotation",
         F::Fields,
         {{"axis", kVector, "the axis", true}, {"angle", kNumber, "the angle"}},
         1,
         1,
         R::Declared,
         M,
         false,
         "{rotation: {axis: a, angle: theta}}",
         "the matrix `M_R` of the rotation about `a` by `theta`",
         [](V a) { return Value::of(math::rotationMatrix(a.vector(0), a.number(1))); }},
        {"reflection",
         F::Fields,
         {{"normal", kVector, "the normal", true}},
         1,
         1,
         R::Declared,
         M,
         false,
         "{reflection: {normal: n}}",
         "the mirror across the plane through the origin with normal `n`: `I − 2 n nᵀ`",
         [](V a) { return Value::of(reflectionAcross(a.vector(0))); }},
        {"scaling",
         F::Single,
         {{"scaling", kNumber | kVector, "the scale factors"}},
         1,
         1,
         R::Declared,
         M,
         false,
         "{scaling: [sx, sy, sz]} or {scaling: s}",
         "the diagonal matrix that scales each axis",
         [](V a) {
             const glm::dvec3 s = a[0].type == ValueType::Scalar ? glm::dvec3(a.number(0)) : a.vector(0);
             glm::dmat3 m(0.0);
             for (int i = 0; i < 3; ++i) m[i][i] = s[i];
             return Value::of(m);
         }},
        {"columns",
         F::List,
         {{"", kVector, "a column"}},
         3,
         3,
         R::Declared,
         M,
         false,
         "{columns: [c0, c1, c2]}",
         "the matrix with these columns (e.g. `[Rx, Ry, Rz]`: `col_i(M) = R(e_i)`)",
         [](V a) { return Value::of(glm::dmat3(a.vector(0), a.vector(1), a.vector(2))); }},
        {"multiply",
         F::List,
         {{"", kMatrix, "every factor"}},
         2,
         16,
         R::Declared,
         M,
         false,
         "{multiply: [A, B, ...]}",
         "the product `A B ...` (apply the right-most first)",
         [](V a) {
             glm::dmat3 m = a.matrix(0);
             for (size_t i = 1; i < a.size(); ++i) m = m * a.matrix(i);
             return Value::of(m);
         }},
        {"apply",
         F::Single,
         {{"apply", kMatrix, "the matrix"}, {"to", kVector, "the vector 'to'"}},
         1,
         1,
         R::Declared,
         Vec,
         false,
         "{apply: M, to: v}",
         "the vector `M v`",
         [](V a) { return Value::of(a.matrix(0) * a.vector(1)); }},
        {"transpose",
         F::Single,
         {{"transpose", kMatrix, "the matrix"}},
         1,
         1,
         R::Declared,
         M,
         false,
         "{transpose: M}",
         "`Mᵀ`",
         [](V a) { return Value::of(glm::transpose(a.matrix(0))); }},
        {"inverse",
         F::Single,
         {{"inverse", kMatrix, "the matrix"}},
         1,
         1,
         R::Declared,
         M,
         false,
         "{inverse: M}",
         "`M⁻¹`; a singular matrix is an error",
         [](V a) {
             const double det = glm::determinant(a.matrix(0));
             if (!(std::abs(det) > 1e-12)) a.fail("the matrix is singular (determinant " + std::to_string(det) + ")");
             return Value::of(glm::inverse(a.matrix(0)));
         }},
        {"determinant",
         F::Single,
         {{"determinant", kMatrix, "the matrix"}},
         1,
         1,
         R::Declared,
         S,
         false,
         "{determinant: M}",
         "`det M` (1 for a rotation, −1 for a reflection)",
         [](V a) { return Value::of(glm::determinant(a.matrix(0))); }},
        {"column",
         F::Single,
         {{"column", kMatrix, "the matrix"}, {"index", kNumber, "the column index"}},
         1,
         1,
         R::Declared,
         Vec,
         false,
         "{column: M, index: 0}",
         "column 0, 1 or 2 of `M`",
         [](V a) {
             const double i = a.number(1);
             if (!(i == 0 || i == 1 || i == 2)) a.failAt(1, "a column index is 0, 1 or 2");
             return Value::of(a.matrix(0)[static_cast<int>(i)]);
         }},
    };
    return table;
}

const Operation* findOperation(const std::string& key) {
    for (const Operation& op : operations())
        if (key == op.key) return &op;
    return nullptr;
}

const std::map<std::string, Value>& builtinValues() {
    static const std::map<std::string, Value> v = {
        {"x", Value::of(glm::dvec3(1, 0, 0))},
        {"y", Value::of(glm::dvec3(0, 1, 0))},
        {"z", Value::of(glm::dvec3(0, 0, 1))},
        {"identity", Value::of(glm::dmat3(1.0))},
    };
    return v;
}

}  // namespace cgem::scene
