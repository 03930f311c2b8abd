#pragma once
// The values a scene computes: numbers, vectors and 3x3 matrices, with the
// names the language uses for their types in messages.
#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>
#include <map>
#include <string>

namespace cgem::scene {

enum class ValueType { Scalar, Vector, Matrix };

struct Value {
    ValueType type = ValueType::Scalar;
    double scalar = 0;
    glm::dvec3 vector{0};
    glm::dmat3 matrix{1.0};  // ValueType::Matrix; GLM's column-major: matrix[c] is column c

    static Value of(double s) { return Value{ValueType::Scalar, s, glm::dvec3(0), glm::dmat3(1.0)}; }
    static Value of(const glm::dvec3& v) { return Value{ValueType::Vector, 0, v, glm::dmat3(1.0)}; }
    static Value of(const glm::dmat3& m) { return Value{ValueType::Matrix, 0, glm::dvec3(0), m}; }
};

using Environment = std::map<std::string, Value>;

// True when every number of the value is finite.
inline bool isFinite(const Value& v) {
    switch (v.type) {
        case ValueType::Scalar: return std::isfinite(v.scalar);
        case ValueType::Vector:
            return std::isfinite(v.vector.x) && std::isfinite(v.vector.y) && std::isfinite(v.vector.z);
        case ValueType::Matrix:
            for (int c = 0; c < 3; ++c)
                for (int r = 0; r < 3; ++r)
                    if (!std::isfinite(v.matrix[c][r])) return false;
            return true;
    }
    return false;
}

// "number", "vector", "matrix": the words messages use.
inline const char* typeName(ValueType t) {
    switch (t) {
        case ValueType::Scalar: return "number";
        case ValueType::Vector: return "vector";
        case ValueType::Matrix: return "matrix";
    }
    return "value";
}

// A set of types an operand accepts.
using TypeSet = std::uint8_t;
inline constexpr TypeSet typeBit(ValueType t) { return static_cast<TypeSet>(1u << static_cast<unsigned>(t)); }
inline constexpr TypeSet kNumber = typeBit(ValueType::Scalar);
inline constexpr TypeSet kVector = typeBit(ValueType::Vector);
inline constexpr TypeSet kMatrix = typeBit(ValueType::Matrix);
inline constexpr TypeSet kAnyType = kNumber | kVector | kMatrix;

// "a number or a vector", for messages.
std::string describeTypes(TypeSet set);

}  // namespace cgem::scene
