#pragma once
// Live numbers in text: "θ = ${theta:deg}" or "|v⊥| = ${len:.2}". A field
// ${name} or ${name:spec} names a value; spec is [.N][deg]: N decimals (default
// `defaultDecimals`), deg to show an angle in degrees with a degree sign.
// Vectors print as (x, y, z). Negative numbers get a true minus sign.
#include "scene/value.hpp"

#include <string>
#include <vector>

namespace cgem::scene {

struct TemplateField {
    std::string name;
    int decimals = -1;  // -1: the caller's default
    bool degrees = false;
    size_t begin = 0, end = 0;  // byte range of "${...}" in the text
};

// Throws InputError (message without position) for a malformed field.
std::vector<TemplateField> parseTemplate(const std::string& text);

// Formats a number as the field asks.
std::string formatNumber(double value, const TemplateField& field, int defaultDecimals);

// The text with its fields replaced by `values` (one per field, in order):
// numbers as formatNumber, vectors (x, y, z), matrices by rows. One pass, left
// to right: linear in the text's length however many fields it has.
std::string fillTemplate(const std::string& text, const std::vector<Value>& values, int defaultDecimals);

}  // namespace cgem::scene
