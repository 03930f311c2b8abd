#include "cli/value_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace cgem::cli {

namespace {

// A number as JSON has it: null for what JSON cannot say.
std::string jsonNumber(double v) {
    return std::isfinite(v) ? exact(v) : "null";
}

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

namespace {

// The length of the well-formed UTF-8 sequence at text[i] (1..4), or 0 when
// the bytes there are not one (a stray continuation byte, an overlong form,
// a surrogate, past U+10FFFF, or cut short).
std::size_t utf8SequenceAt(const std::string& text, std::size_t i) {
    const auto byte = [&](std::size_t k) { return i + k < text.size() ? static_cast<unsigned char>(text[i + k]) : 0u; };
    const unsigned c = byte(0);
    if (c < 0x80) return 1;
    const auto continuation = [&](std::size_t k) { return (byte(k) & 0xC0u) == 0x80u; };
    if (c >= 0xC2 && c <= 0xDF) return continuation(1) ? 2 : 0;
    if (c >= 0xE0 && c <= 0xEF) {
        const unsigned lo = c == 0xE0 ? 0xA0 : 0x80, hi = c == 0xED ? 0x9F : 0xBF;  // no overlongs, no surrogates
        return byte(1) >= lo && byte(1) <= hi && continuation(2) ? 3 : 0;
    }
    if (c >= 0xF0 && c <= 0xF4) {
        const unsigned lo = c == 0xF0 ? 0x90 : 0x80, hi = c == 0xF4 ? 0x8F : 0xBF;  // no overlongs, nothing past U+10FFFF
        return byte(1) >= lo && byte(1) <= hi && continuation(2) && continuation(3) ? 4 : 0;
    }
    return 0;
}

}  // namespace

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

}  // namespace cgem::cli
