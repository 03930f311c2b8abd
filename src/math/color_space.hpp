#pragma once
// sRGB <-> OKLab (Björn Ottosson, 2020): a perceptual colour space in which a
// straight line between two colours looks like an even blend, so a colour
// track from red to green passes through yellow, not through a dark brown.
// Components: sRGB in [0, 1] (display-encoded); OKLab L in [0, 1], a and b
// roughly in [-0.4, 0.4].
#include <glm/glm.hpp>

namespace cgem::math {

glm::dvec3 oklabFromSrgb(const glm::dvec3& srgb);
// Out-of-gamut results are clamped to [0, 1] per channel.
glm::dvec3 srgbFromOklab(const glm::dvec3& lab);

}  // namespace cgem::math
