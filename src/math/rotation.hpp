#pragma once
// The handout's construction of a rotation about an arbitrary axis, in double
// precision. Knows nothing of OpenGL, FFmpeg or scenes.
//
// Notation (STORYBOARD.md): a is the unit axis, theta the angle in radians,
//   v_par  = (a.v) a
//   v_perp = v - (a.v) a
//   R(v)   = v_par + cos(theta) v_perp + sin(theta) (a x v)
// and M_R is built column by column as col_i(M_R) = R(e_i).
#include <glm/glm.hpp>

#include <string>

namespace cgem::math {

using Vec3 = glm::dvec3;
using Mat3 = glm::dmat3;  // column-major, as GLM: m[i] is column i

// Axes shorter than this cannot be normalized meaningfully.
inline constexpr double kMinAxisLength = 1e-9;
// A length within this of 1 counts as unit (no warning).
inline constexpr double kUnitTolerance = 1e-9;

// The result of checking a user-supplied axis.
struct CheckedAxis {
    Vec3 unitAxis;  // the normalized axis
    double length = 1.0;  // the length the user gave
    bool wasUnit = true;  // false: it was normalized, and the caller must warn
};

// Validates an axis: throws cgem::InputError for a zero, near-zero (length <
// kMinAxisLength) or non-finite axis; otherwise normalizes it and reports the
// original length. `what` names the axis in the error message (e.g. "axis a").
CheckedAxis checkAxis(const Vec3& axis, const std::string& what = "axis");

// The warning text for a non-unit axis, e.g.
// "axis has length 3, not 1; normalized to (0.333333, 0.666667, 0.666667)".
std::string nonUnitAxisWarning(const CheckedAxis& checked, const std::string& what = "axis");

// Decomposition; unitAxis must be unit length (the names say so).
Vec3 parallelPart(const Vec3& v, const Vec3& unitAxis);  // v_par
Vec3 perpendicularPart(const Vec3& v, const Vec3& unitAxis);  // v_perp
// R(v_perp) = cos(theta) v_perp + sin(theta) (a x v)
Vec3 rotatePerpendicularPart(const Vec3& v, const Vec3& unitAxis, double angleRad);
// R(v) = v_par + R(v_perp), by the handout's decomposition.
Vec3 rotateAbout(const Vec3& v, const Vec3& unitAxis, double angleRad);

// M_R with col_i = rotateAbout(e_i, unitAxis, angleRad).
Mat3 rotationMatrix(const Vec3& unitAxis, double angleRad);

// The closed form c I + (1-c) a a^T + s [a]x applied to whatever axis it is
// given, without checking or normalizing. Exists to show the handout's warning:
// for a non-unit axis the result is not a rotation.
Mat3 closedFormMatrixUnchecked(const Vec3& axis, double angleRad);

// Angle in radians between two non-zero vectors, in [0, pi] (robust near 0 and pi).
double angleBetween(const Vec3& u, const Vec3& v);

}  // namespace cgem::math
