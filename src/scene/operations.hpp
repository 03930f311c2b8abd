#pragma once
// The table of operations of the scene language: each row says how an
// operation is written (its key and operands), which types it takes and gives,
// and how it is computed. The YAML reader, the type check and the evaluator all
// read this one table, so an operation lives in one place.
#include "core/diagnostics.hpp"
#include "core/error.hpp"
#include "scene/value.hpp"

#include <string>
#include <vector>

namespace cgem::scene {

struct Expr;

// How the operation's own key holds its operands:
//   Single  {normalize: v}                 one operand, then any extra keys
//   List    {add: [u, v, w]}               a list, every item alike
//   Fields  {rotation: {axis: a, angle: t}} a mapping of named operands
enum class OperandForm { Single, List, Fields };

struct OperandSpec {
    const char* key;  // Single: extra keys after the first (the first is the op's key); Fields: the field
    TypeSet accepts;
    const char* role;  // for messages: "the axis", "the angle"
    bool unitAxis = false;  // a vector used as an axis: checked unit (normalized with a warning)
};

enum class ResultRule {
    Declared,  // always `resultType` (not "Fixed": scene::Fixed is a property's fallback)
    SameAsFirst,  // the first operand's type (add, scale, ...)
};

// What an evaluation function gets: the operands' values and where each was written.
class OperandValues {
public:
    OperandValues(const Expr& expr, const std::vector<Value>& values, const WarningSink& warn)
        : expr_(expr), values_(values), warn_(warn) {}
    std::size_t size() const { return values_.size(); }
    const Value& operator[](std::size_t i) const { return values_[i]; }
    double number(std::size_t i) const { return values_[i].scalar; }
    const glm::dvec3& vector(std::size_t i) const { return values_[i].vector; }
    const glm::dmat3& matrix(std::size_t i) const { return values_[i].matrix; }
    [[noreturn]] void fail(const std::string& message) const;  // at the operation
    [[noreturn]] void failAt(std::size_t i, const std::string& message) const;  // at operand i
    void warnAt(std::size_t i, const std::string& message) const;
    const Expr& expr() const { return expr_; }

private:
    const Expr& expr_;
    const std::vector<Value>& values_;
    const WarningSink& warn_;
};

struct Operation {
    const char* key;
    OperandForm form;
    std::vector<OperandSpec> operands;  // List: operands[0] describes every item
    std::size_t minItems = 1, maxItems = 1;  // List only
    ResultRule rule = ResultRule::Declared;
    ValueType resultType = ValueType::Vector;
    bool sameTypes = false;  // every operand has the first one's type (add, subtract)
    const char* syntax;  // how it is written, for messages and the README
    const char* meaning;  // what it computes, for the README
    Value (*evaluate)(const OperandValues& operands);
};

// Every operation, in the order the README lists them.
const std::vector<Operation>& operations();
// The operation with this key, or nullptr.
const Operation* findOperation(const std::string& key);

// Values with fixed meanings: x, y, z (the unit axes) and identity.
const std::map<std::string, Value>& builtinValues();

}  // namespace cgem::scene
