// The value-graph check on a Scene built in C++, with no YAML: it orders
// values by dependency, types them, and reports undefined names, cycles and
// type errors at the expressions' positions.
#include "scene_test_support.hpp"

#include "scene/operations.hpp"
#include "scene/value_graph.hpp"

namespace cgem::scene {
namespace {

SourceLoc at(int line, int column) { return SourceLoc{"built.yaml", line, column}; }

Expr number(double v, int line = 1) {
    Expr e;
    e.kind = Expr::Kind::Number;
    e.number = v;
    e.loc = at(line, 9);
    return e;
}
Expr vector(glm::dvec3 v, int line = 1) {
    Expr e;
    e.kind = Expr::Kind::Vector;
    e.vector = v;
    e.loc = at(line, 9);
    return e;
}
Expr ref(const std::string& name, int line, int column) {
    Expr e;
    e.kind = Expr::Kind::Ref;
    e.ref = name;
    e.loc = at(line, column);
    return e;
}
Expr op(const char* key, std::vector<Expr> args, int line) {
    Expr e;
    e.kind = Expr::Kind::Op;
    e.op = findOperation(key);
    e.args = std::move(args);
    e.loc = at(line, 7);
    return e;
}
NamedValue value(const std::string& name, Expr e, int line) {
    return NamedValue{name, std::move(e), ValueType::Scalar, at(line, 3)};
}

TEST(ValueGraph, SortsByDependencyAndInfersTypes) {
    Scene s;
    s.values.push_back(value("Rv", op("rotate", {ref("v", 1, 15), ref("a", 1, 24), ref("theta", 1, 34)}, 1), 1));
    s.values.push_back(value("a", op("normalize", {vector({1, 2, 2}, 2)}, 2), 2));
    s.values.push_back(value("M", op("rotation", {ref("a", 3, 20), ref("theta", 3, 30)}, 3), 3));
    s.values.push_back(value("v", vector({1, 0, 0}, 4), 4));
    s.values.push_back(value("theta", number(1.0, 5), 5));
    EXPECT_TRUE(checkValueGraph(s).empty());
    std::vector<std::string> order;
    for (const NamedValue& v : s.values) order.push_back(v.name);
    auto pos = [&](const std::string& n) { return std::find(order.begin(), order.end(), n) - order.begin(); };
    EXPECT_LT(pos("v"), pos("Rv"));
    EXPECT_LT(pos("a"), pos("Rv"));
    EXPECT_LT(pos("theta"), pos("M"));
    for (const NamedValue& v : s.values) {
        const ValueType want = v.name == "theta" ? ValueType::Scalar
                               : v.name == "M"   ? ValueType::Matrix
                                                 : ValueType::Vector;
        EXPECT_EQ(v.type, want) << v.name;
    }
}

TEST(ValueGraph, UndefinedNamesCyclesAndTypeErrorsAtTheirPositions) {
    Scene undefined;
    undefined.values.push_back(value("w", op("add", {ref("thetta", 2, 13), number(1, 2)}, 2), 2));
    undefined.values.push_back(value("theta", number(1, 3), 3));
    auto errors = checkValueGraph(undefined);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0],
              "built.yaml:2:13: error: 'thetta' is not defined (did you mean 'theta'?) (define it under values:)");

    Scene cycle;
    cycle.values.push_back(value("p", op("add", {ref("q", 1, 12), number(1)}, 1), 1));
    cycle.values.push_back(value("q", op("add", {ref("p", 2, 12), number(1)}, 2), 2));
    errors = checkValueGraph(cycle);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_NE(errors[0].find("values depend on each other in a cycle: p -> q -> p"), std::string::npos) << errors[0];

    Scene typed;
    typed.values.push_back(value("s", number(2, 1), 1));
    typed.values.push_back(value("bad", op("cross", {ref("s", 2, 15), vector({1, 0, 0}, 2)}, 2), 2));
    typed.values.push_back(value("uses", op("rotate", {vector({1, 0, 0}, 3), ref("bad", 3, 20), number(1, 3)}, 3), 3));
    errors = checkValueGraph(typed);
    ASSERT_EQ(errors.size(), 1u) << "one error, not one per value built on it";
    EXPECT_EQ(errors[0].rfind("built.yaml:2:15: error: cross operand must be a vector, but 's' is a number", 0), 0u)
        << errors[0];
}

}  // namespace
}  // namespace cgem::scene

namespace cgem::scene {
namespace {

TEST(MatrixLiteral, TheWrongNumberOfRowsSaysMatrix) {
    const std::string what = test::loadError("values:\n  M: [[1, 0, 0], [0, 1, 0]]\n");
    EXPECT_TRUE(test::hasError(what, "2:6", {"a matrix is three rows", "got 2 rows"})) << what;
}

}  // namespace
}  // namespace cgem::scene

namespace cgem::scene {
namespace {

TEST(Finite, AComputedValueThatIsNotFiniteIsAnErrorWhereItIsComputedAndWhen) {
    const std::string what = test::loadError(
        "settings: {duration: 2}\n"
        "values:\n"
        "  s: {track: [[0, 1], [2, 1e300]]}\n"
        "  big: {scale: [1e300, 0, 0], by: s}\n"
        "objects: [{arrow: {to: big}}]\n");
    EXPECT_TRUE(test::hasError(what, "4:8", {"'scale' gives a value that is not finite: (inf, 0, 0)", "(at t = 2 s)"}))
        << what;
}

TEST(Finite, TheFieldOfViewIsBetweenZeroAndHalfATurn) {
    for (const char* fov : {"0", "-10deg", "180deg", "200deg"}) {
        const std::string what = test::loadError(std::string("camera: {orbit: {azimuth: 0}, fov: ") + fov +
                                                 "}\nobjects: [{arrow: {to: x}}]\n");
        EXPECT_TRUE(test::hasError(what, "1:36", {"camera fov must be between 0 and 180 degrees"}))
            << fov << ": " << what;
    }
    WarningLog log;
    EXPECT_NO_THROW(test::load("camera: {orbit: {azimuth: 0}, fov: 179deg}\n", log));
}

}  // namespace
}  // namespace cgem::scene
