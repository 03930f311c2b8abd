#pragma once
// Helpers shared by the camera tests (src/math/camera.hpp).
#include "math/camera.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

namespace cgem::math::test {

inline constexpr double kPi = std::numbers::pi;

inline std::string str(const glm::dvec3& v) {
    std::ostringstream out;
    out.precision(17);
    out << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return out.str();
}

inline std::string str(const ViewFrame& f) {
    return "{right " + str(f.right) + ", up " + str(f.up) + ", back " + str(f.back) + "}";
}

inline ::testing::AssertionResult vecNear(const glm::dvec3& actual, const glm::dvec3& expected, double tol) {
    const double d = glm::length(actual - expected);
    if (d <= tol) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "|difference| " << d << " > " << tol << "\nactual:   " << str(actual)
                                         << "\nexpected: " << str(expected);
}

inline ::testing::AssertionResult frameNear(const ViewFrame& actual, const ViewFrame& expected, double tol) {
    const double d = std::max({glm::length(actual.right - expected.right), glm::length(actual.up - expected.up),
                               glm::length(actual.back - expected.back)});
    if (d <= tol) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "max |difference| " << d << " > " << tol << "\nactual:   " << str(actual)
                                         << "\nexpected: " << str(expected);
}

// Unit vectors, mutually perpendicular, right x up = back.
inline ::testing::AssertionResult isOrthonormalRightHanded(const ViewFrame& f, double tol) {
    const double errors[] = {
        std::abs(glm::length(f.right) - 1.0),
        std::abs(glm::length(f.up) - 1.0),
        std::abs(glm::length(f.back) - 1.0),
        std::abs(glm::dot(f.right, f.up)),
        std::abs(glm::dot(f.up, f.back)),
        std::abs(glm::dot(f.back, f.right)),
        glm::length(glm::cross(f.right, f.up) - f.back),
    };
    for (double e : errors)
        if (!(e <= tol)) return ::testing::AssertionFailure() << "error " << e << " > " << tol << " in " << str(f);
    return ::testing::AssertionSuccess();
}

// Angle between two orientations (the angle of the rotation taking one to the other), in [0, pi].
inline double rotationAngle(const glm::dquat& a, const glm::dquat& b) {
    const glm::dquat r = glm::normalize(b) * glm::conjugate(glm::normalize(a));
    return 2.0 * std::atan2(glm::length(glm::dvec3(r.x, r.y, r.z)), std::abs(r.w));
}

// Uniform on the unit sphere.
inline glm::dvec3 randomUnit(std::mt19937& rng) {
    std::normal_distribution<double> gauss(0.0, 1.0);
    for (;;) {
        const glm::dvec3 g(gauss(rng), gauss(rng), gauss(rng));
        if (glm::length(g) > 1e-3) return glm::normalize(g);
    }
}

}  // namespace cgem::math::test
