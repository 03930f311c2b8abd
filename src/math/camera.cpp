#include "math/camera.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace cgem::math {

glm::dvec3 guardedUp(const glm::dvec3& forward, const glm::dvec3& upHint) {
    const glm::dvec3 f = glm::normalize(forward);
    glm::dvec3 up = upHint - glm::dot(upHint, f) * f;
    if (glm::length(up) > 1e-6 * glm::length(upHint) && glm::length(upHint) > 0) return glm::normalize(up);
    // Degenerate: pick the world axis least aligned with the view direction.
    const glm::dvec3 af = glm::abs(f);
    glm::dvec3 fallback = (af.y <= af.x && af.y <= af.z) ? glm::dvec3(0, 1, 0)
                          : (af.x <= af.z)               ? glm::dvec3(1, 0, 0)
                                                         : glm::dvec3(0, 0, 1);
    up = fallback - glm::dot(fallback, f) * f;
    return glm::normalize(up);
}

glm::dmat4 lookAtGuarded(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& upHint) {
    return glm::lookAt(eye, target, guardedUp(target - eye, upHint));
}

}  // namespace cgem::math

namespace cgem::math {

ViewFrame orbitFrame(double az, double el) {
    ViewFrame f;
    f.back = glm::dvec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    // Right is horizontal, perpendicular to the azimuth: defined at the poles too.
    f.right = glm::dvec3(-std::sin(az), std::cos(az), 0.0);
    f.up = glm::cross(f.back, f.right);
    return f;
}

namespace {

// The unit direction of azimuth 0 for orbitFrameAbout.
glm::dvec3 azimuthZero(const glm::dvec3& pole, const glm::dvec3& reference) {
    // Scaled to its largest component so that huge or tiny references work alike.
    const double scale = std::max({std::abs(reference.x), std::abs(reference.y), std::abs(reference.z)});
    if (scale > 0 && std::isfinite(scale)) {
        const glm::dvec3 ref = reference / scale;
        const glm::dvec3 perp = ref - glm::dot(ref, pole) * pole;
        // A second pass removes what cancellation left along the pole ("twice is enough").
        if (glm::length(perp) > 1e-9 * glm::length(ref)) return glm::normalize(perp - glm::dot(perp, pole) * pole);
    }
    // No usable reference: x, or y when x is too close to the pole's line to be well conditioned.
    const glm::dvec3 axis = std::abs(pole.x) > 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    const glm::dvec3 perp = axis - glm::dot(axis, pole) * pole;
    return glm::normalize(perp - glm::dot(perp, pole) * pole);
}

}  // namespace

ViewFrame orbitFrameAbout(const glm::dvec3& pole, const glm::dvec3& reference, double az, double el) {
    // The orbit's own x, y, z: azimuth zero, a quarter turn on about the pole, and the pole.
    const glm::dvec3 e1 = azimuthZero(pole, reference);
    const glm::dvec3 e2 = glm::cross(pole, e1);
    const double ce = std::cos(el), se = std::sin(el), ca = std::cos(az), sa = std::sin(az);
    // Written like orbitFrame's components so that pole z, reference x gives its exact bits.
    ViewFrame f;
    f.back = ce * ca * e1 + ce * sa * e2 + se * pole;
    f.right = -sa * e1 + ca * e2;
    f.up = glm::cross(f.back, f.right);
    return f;
}

ViewFrame lookAlongFrame(const glm::dvec3& unitAxis, const glm::dvec3& rightHint) {
    ViewFrame f;
    f.back = unitAxis;
    glm::dvec3 r = rightHint - glm::dot(rightHint, unitAxis) * unitAxis;
    if (glm::length(r) < 1e-9 * std::max(1.0, glm::length(rightHint))) {
        // No usable hint: the world axis least aligned with the view.
        r = guardedUp(unitAxis, glm::dvec3(0, 0, 1));
    }
    f.right = glm::normalize(r);
    f.up = glm::cross(f.back, f.right);
    return f;
}

std::optional<LookAt> lookAtFrame(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& upHint) {
    const glm::dvec3 d = eye - target;
    // Scale by the largest component first so that |d| neither underflows nor overflows.
    const double scale = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
    if (!(scale > 0) || !std::isfinite(scale) || !std::isfinite(d.x + d.y + d.z)) return std::nullopt;
    const glm::dvec3 scaled = d / scale;
    const double length = glm::length(scaled);  // in [1, sqrt 3]
    LookAt out;
    out.distance = scale * length;
    out.frame.back = scaled / length;
    const glm::dvec3 up = guardedUp(-out.frame.back, upHint);
    out.frame.right = glm::normalize(glm::cross(up, out.frame.back));
    out.frame.up = glm::cross(out.frame.back, out.frame.right);
    return out;
}

ViewFrame levelFrame(const glm::dvec3& unitBack, const glm::dvec3& unitUp, const glm::dvec3& fallbackRight) {
    const glm::dvec3 right = glm::cross(unitUp, unitBack);
    const double horizontal = glm::length(right);  // sin of the angle between back and up
    if (!(horizontal > kLevelParallelTolerance)) return lookAlongFrame(unitBack, fallbackRight);
    ViewFrame f;
    f.back = unitBack;
    f.right = right / horizontal;
    f.up = glm::cross(f.back, f.right);
    return f;
}

ViewFrame levelFrame(const ViewFrame& frame, const glm::dvec3& unitUp) {
    return levelFrame(frame.back, unitUp, frame.right);
}

glm::dquat orientationOf(const ViewFrame& f) {
    // Columns: where the camera's x (right), y (up), z (back) axes point.
    return glm::normalize(glm::quat_cast(glm::dmat3(f.right, f.up, f.back)));
}

ViewFrame frameOf(const glm::dquat& q) {
    const glm::dmat3 m = glm::mat3_cast(glm::normalize(q));
    return ViewFrame{m[0], m[1], m[2]};
}

namespace {

// Whether the turn from `from` to `to` must use -to: the half-turn tie rule of slerpShortest.
bool halfTurnUsesNegated(const glm::dquat& from, const glm::dquat& to) {
    const glm::dquat r = glm::normalize(to) * glm::conjugate(glm::normalize(from));  // to = r from
    // r = (cos(angle/2), sin(angle/2) n): with angle ~ 180 deg, r's vector part is ~n.
    const glm::dvec3 n = glm::normalize(glm::dvec3(r.x, r.y, r.z));
    const double decisive = std::abs(n.z) > 1e-9 ? n.z : std::abs(n.y) > 1e-9 ? n.y : n.x;
    return decisive < 0;  // -r turns the other way round about -n
}

}  // namespace

glm::dquat slerpShortest(const glm::dquat& from, const glm::dquat& to, double u) {
    // q and -q are the same orientation; take the nearer one so moves never go the long way round.
    const double d = glm::dot(from, to);
    const bool tie = std::abs(d) < kHalfTurnTieTolerance * glm::length(from) * glm::length(to);
    const bool negate = tie ? halfTurnUsesNegated(from, to) : d < 0;
    // glm::mix, not glm::slerp: glm::slerp negates `to` itself whenever dot < 0,
    // which would undo the tie rule. With dot >= 0 the two compute the same.
    return glm::normalize(glm::mix(from, negate ? -to : to, u));
}

}  // namespace cgem::math
