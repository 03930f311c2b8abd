#pragma once
// Numbers and angles as the scene language writes them.
#include <string>

namespace cgem::scene {

// 1.5, 90deg, 1.2rad, pi, 2pi/3, -pi/4, 3/4. Returns false if the text is not one.
bool parseNumber(const std::string& text, double& out);

// A plain decimal number, whole string (no hex, inf or nan, which strtod takes).
bool parseDecimal(const std::string& text, double& out);

// Seconds, as short as exact: "0.5 s", not "0.500000 s".
std::string seconds(double t);

}  // namespace cgem::scene
