#include "math/camera.hpp"

#include <glm/gtc/matrix_transform.hpp>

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
