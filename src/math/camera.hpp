#pragma once
// Camera transforms (double precision, GLM conventions: column vectors, a
// right-handed view space looking down -z).
#include <glm/glm.hpp>

namespace cgem::math {

// viewFromWorld for a camera at eye looking at target. upHint need not be
// perpendicular to the view direction; when it is (nearly) parallel to it, as
// when looking straight down an axis that is "up", a fallback up vector is
// chosen deterministically instead of dividing by zero.
glm::dmat4 lookAtGuarded(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& upHint);

// The unit vector that lookAtGuarded actually uses as "up" (in world space).
glm::dvec3 guardedUp(const glm::dvec3& forward, const glm::dvec3& upHint);

}  // namespace cgem::math

#include <glm/gtc/quaternion.hpp>

namespace cgem::math {

// A camera orientation as an orthonormal right-handed frame in world space:
// `back` points from the target to the eye (the view direction is -back).
struct ViewFrame {
    glm::dvec3 right{1, 0, 0};
    glm::dvec3 up{0, 0, 1};
    glm::dvec3 back{0, -1, 0};
};

// Orbiting about a target with z up: azimuth from +x towards +y, elevation
// above the xy plane. At elevation +-90 deg the frame keeps the azimuth's
// heading instead of becoming undefined.
ViewFrame orbitFrame(double azimuthRad, double elevationRad);

// Looking straight down unitAxis, with the axis pointing at the viewer
// (back = unitAxis) and rightHint's part perpendicular to the axis pointing
// right. When rightHint is (nearly) parallel to the axis, a right vector is
// chosen deterministically.
ViewFrame lookAlongFrame(const glm::dvec3& unitAxis, const glm::dvec3& rightHint);

glm::dquat orientationOf(const ViewFrame& frame);
ViewFrame frameOf(const glm::dquat& orientation);

// Shortest-arc spherical interpolation between two orientations, u in [0, 1].
glm::dquat slerpShortest(const glm::dquat& from, const glm::dquat& to, double u);

}  // namespace cgem::math
