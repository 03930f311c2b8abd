#include "math/rotation.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cgem::math {

namespace {

// %.*g formatting; std::format's shortest round-trip would print 0.3333333333333333.
std::string formatNumber(double x, int precision = 6) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", precision, x);
    return buf;
}

std::string formatVec(const Vec3& v) {
    return "(" + formatNumber(v.x) + ", " + formatNumber(v.y) + ", " + formatNumber(v.z) + ")";
}

// A length just off 1 would print as "1" at 6 digits ("length 1, not 1"), so add
// digits until the printed value visibly differs from 1.
std::string formatLength(double length) {
    std::string text = formatNumber(length);
    for (int precision = 7; text == "1" && precision <= 17; ++precision) text = formatNumber(length, precision);
    return text;
}

}  // namespace

CheckedAxis checkAxis(const Vec3& axis, const std::string& what) {
    if (!std::isfinite(axis.x) || !std::isfinite(axis.y) || !std::isfinite(axis.z))
        throw InputError(what + " " + formatVec(axis) + " is not finite (it has a NaN or infinite component)");
    if (axis == Vec3(0.0)) throw InputError(what + " is the zero vector (0, 0, 0); a rotation axis needs a direction");

    // hypot avoids the overflow/underflow of squaring very large or small components.
    const double length = std::hypot(axis.x, axis.y, axis.z);
    if (length < kMinAxisLength)
        throw InputError(what + " " + formatVec(axis) + " has length " + formatNumber(length) +
                         ", too close to zero to normalize (need at least " + formatNumber(kMinAxisLength) + ")");

    // Dividing by the largest component first keeps the normalization finite even
    // when the length itself overflows.
    const double maxAbs = std::max({std::abs(axis.x), std::abs(axis.y), std::abs(axis.z)});
    const Vec3 scaled = axis / maxAbs;

    CheckedAxis checked;
    checked.unitAxis = scaled / glm::length(scaled);
    checked.length = length;
    checked.wasUnit = std::abs(length - 1.0) <= kUnitTolerance;
    return checked;
}

std::string nonUnitAxisWarning(const CheckedAxis& checked, const std::string& what) {
    return what + " has length " + formatLength(checked.length) + ", not 1; normalized to " +
           formatVec(checked.unitAxis);
}

Vec3 parallelPart(const Vec3& v, const Vec3& unitAxis) { return glm::dot(unitAxis, v) * unitAxis; }

Vec3 perpendicularPart(const Vec3& v, const Vec3& unitAxis) { return v - parallelPart(v, unitAxis); }

Vec3 rotatePerpendicularPart(const Vec3& v, const Vec3& unitAxis, double angleRad) {
    // The handout's basis of the perpendicular plane: v_perp and a x v (= a x v_perp).
    return std::cos(angleRad) * perpendicularPart(v, unitAxis) + std::sin(angleRad) * glm::cross(unitAxis, v);
}

Vec3 rotateAbout(const Vec3& v, const Vec3& unitAxis, double angleRad) {
    // v_par is fixed by the rotation; only v_perp turns.
    return parallelPart(v, unitAxis) + rotatePerpendicularPart(v, unitAxis, angleRad);
}

Mat3 rotationMatrix(const Vec3& unitAxis, double angleRad) {
    Mat3 m(1.0);
    for (int i = 0; i < 3; ++i) {
        Vec3 e(0.0);
        e[i] = 1.0;
        m[i] = rotateAbout(e, unitAxis, angleRad);  // col_i(M_R) = R(e_i)
    }
    return m;
}

Mat3 closedFormMatrixUnchecked(const Vec3& axis, double angleRad) {
    const double c = std::cos(angleRad);
    const double s = std::sin(angleRad);
    const Vec3& a = axis;
    // [a]x, the matrix of v -> a x v (GLM constructors take columns).
    const Mat3 cross(0.0, a.z, -a.y,  // column 0
                     -a.z, 0.0, a.x,  // column 1
                     a.y, -a.x, 0.0);  // column 2
    return c * Mat3(1.0) + (1.0 - c) * glm::outerProduct(a, a) + s * cross;
}

double angleBetween(const Vec3& u, const Vec3& v) {
    // acos(u.v / |u||v|) loses all precision near 0 and pi; atan2 does not.
    return std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v));
}

}  // namespace cgem::math
