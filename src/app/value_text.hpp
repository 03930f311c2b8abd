#pragma once
// How cgem prints numbers and scene values (cgem eval, cgem matrix): every
// number in the shortest form that reads back (strtod) as the same double.
#include "scene/evaluate.hpp"

#include <string>

namespace cgem::app {

// Shortest text that reads back as the same double: "0.1", "1.5707963267948966",
// "1e+300"; non-finite values print as "inf", "-inf", "nan".
std::string exact(double v);

// Plain text: "1.5", "(x, y, z)", or a matrix by rows "[[r0c0, r0c1, r0c2], [r1...], [r2...]]".
std::string valueText(const scene::Value& value);

// JSON: {"type": "number", "value": 1.5}, {"type": "vector", "value": [x, y, z]},
// {"type": "matrix", "value": [[row 0], [row 1], [row 2]]}. A non-finite number
// (which JSON cannot hold) is written as null; check scene::isFinite to warn.
std::string valueJson(const scene::Value& value);

// A JSON string literal: quotes, backslashes and control characters escaped;
// bytes that are not UTF-8 (a file name's, on Linux any bytes) each become
// U+FFFD, so --progress json and plan --json always print valid JSON.
std::string jsonString(const std::string& text);

}  // namespace cgem::app
