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
