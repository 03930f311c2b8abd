#pragma once
// The value graph check, a pure pass over the Scene model (no YAML): every name
// used is defined (with a "did you mean"), values do not depend on each other in
// a cycle, and every operand and property has the type its operation or kind
// asks for. It also sorts the values so each comes after what it uses and
// records each value's type.
#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace cgem::scene {

// Returns the errors, one "file:line:column: error: ..." line each; a type
// error is reported once, not again by every value built on it.
std::vector<std::string> checkValueGraph(Scene& scene);

// Every expression of an object (its properties, opacity and ${...} fields) with
// the type it must have (nullopt: any type, as a text field prints anything).
struct TypedExpr {
    const Expr* expr;
    std::optional<ValueType> type;
    std::string what;  // for messages: "'to'", "camera distance"
};
std::vector<TypedExpr> expressionsOf(const Scene& scene);

}  // namespace cgem::scene
