#include "app/value_text.hpp"

#include "core/utf8.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace cgem::app {

namespace {

// A number as JSON has it: null for what JSON cannot say.
std::string jsonNumber(double v) { return std::isfinite(v) ? exact(v) : "null"; }

template <class Number>
std::string vectorText(const glm::dvec3& v, Number number) {
    return number(v.x) + ", " + number(v.y) + ", " + number(v.z);
}

// Rows of a GLM matrix (m[c][r] is row r of column c), each as "[a, b, c]".
template <class Number>
std::string rowsText(const glm::dmat3& m, Number number) {
    std::string out = "[";
    for (int r = 0; r < 3; ++r)
        out += (r ? ", [" : "[") + number(m[0][r]) + ", " + number(m[1][r]) + ", " + number(m[2][r]) + "]";
    return out + "]";
}

}  // namespace

std::string exact(double v) {
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, res.ptr);
}

std::string valueText(const scene::Value& value) {
    switch (value.type) {
        case scene::ValueType::Scalar: return exact(value.scalar);
        case scene::ValueType::Vector: return "(" + vectorText(value.vector, exact) + ")";
        case scene::ValueType::Matrix: return rowsText(value.matrix, exact);
    }
    return "?";
}

std::string valueJson(const scene::Value& value) {
    switch (value.type) {
        case scene::ValueType::Scalar: return "{\"type\": \"number\", \"value\": " + jsonNumber(value.scalar) + "}";
        case scene::ValueType::Vector:
            return "{\"type\": \"vector\", \"value\": [" + vectorText(value.vector, jsonNumber) + "]}";
        case scene::ValueType::Matrix:
            return "{\"type\": \"matrix\", \"value\": " + rowsText(value.matrix, jsonNumber) + "}";
    }
    return "null";
}

std::string jsonString(const std::string& text) {
    std::string out = "\"";
    for (std::size_t i = 0; i < text.size();) {
        const char ch = text[i];
        const auto c = static_cast<unsigned char>(ch);
        const std::size_t length = utf8SequenceAt(text, i);
        if (length == 0) {
            out += "\\ufffd";  // JSON is UTF-8: a byte that is not (a path's, say) becomes U+FFFD
            ++i;
            continue;
        }
        if (ch == '"' || ch == '\\') {
            out += '\\';
            out += ch;
        } else if (c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
        } else {
            out.append(text, i, length);
        }
        i += length;
    }
    return out + "\"";
}

}  // namespace cgem::app
