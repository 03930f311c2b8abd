#include "math/color_space.hpp"

#include <algorithm>
#include <cmath>

namespace cgem::math {

namespace {

// The sRGB transfer curve (IEC 61966-2-1).
double linearFromSrgb(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
double srgbFromLinear(double l) { return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1 / 2.4) - 0.055; }

// Ottosson's two matrices (rows as published; GLM is column-major, hence the
// transposes): linear sRGB -> cone responses, and cube-rooted cones -> Lab.
// The way back uses their exact inverses, so a colour round-trips to the
// last bits rather than to the published inverses' ten digits.
const glm::dmat3 kConesFromLinear = glm::transpose(glm::dmat3(0.4122214708, 0.5363325363, 0.0514459929,  //
                                                              0.2119034982, 0.6806995451, 0.1073969566,  //
                                                              0.0883024619, 0.2817188376, 0.6299787005));
const glm::dmat3 kLabFromCones = glm::transpose(glm::dmat3(0.2104542553, 0.7936177850, -0.0040720468,  //
                                                           1.9779984951, -2.4285922050, 0.4505937099,  //
                                                           0.0259040371, 0.7827717662, -0.8086757660));
const glm::dmat3 kLinearFromCones = glm::inverse(kConesFromLinear);
const glm::dmat3 kConesFromLab = glm::inverse(kLabFromCones);

}  // namespace

glm::dvec3 oklabFromSrgb(const glm::dvec3& srgb) {
    const glm::dvec3 linear(linearFromSrgb(srgb.x), linearFromSrgb(srgb.y), linearFromSrgb(srgb.z));
    const glm::dvec3 cones = kConesFromLinear * linear;
    return kLabFromCones * glm::dvec3(std::cbrt(cones.x), std::cbrt(cones.y), std::cbrt(cones.z));
}

glm::dvec3 srgbFromOklab(const glm::dvec3& lab) {
    const glm::dvec3 root = kConesFromLab * lab;
    const glm::dvec3 linear = kLinearFromCones * (root * root * root);
    auto channel = [](double v) { return srgbFromLinear(std::clamp(v, 0.0, 1.0)); };
    return {channel(linear.x), channel(linear.y), channel(linear.z)};
}

}  // namespace cgem::math
