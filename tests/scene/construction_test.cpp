// The scene language's constructions, evaluated for random inputs (fixed seed)
// and compared to direct calls into the math core and GLM. Numbers go into the
// scene text at full precision (%.17g), so both sides see the same doubles.
#include "scene_test_support.hpp"

#include "math/rotation.hpp"
#include "scene/operations.hpp"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace cgem::scene {
namespace {

using test::near;
using test::num;
using test::vec;

constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-12;
constexpr int kScenes = 40;

struct Inputs {
    glm::dvec3 v, w, a, b;  // a is unit, b is not
    double s = 0, theta1 = 0;
};

class Random {
public:
    explicit Random(unsigned seed) : rng_(seed) {}
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
    glm::dvec3 vector(double r = 2.0) { return {uniform(-r, r), uniform(-r, r), uniform(-r, r)}; }
    glm::dvec3 unit() {
        for (;;) {
            const glm::dvec3 x = vector(1.0);
            const double len = glm::length(x);
            if (len > 0.2 && len <= 1.0) return x / len;
        }
    }
    Inputs inputs() {
        Inputs in;
        in.v = vector();
        in.w = vector();
        in.a = unit();
        in.b = unit() * uniform(0.2, 5.0);
        in.s = uniform(-3, 3);
        in.theta1 = uniform(-2 * kPi, 2 * kPi);
        return in;
    }

private:
    std::mt19937_64 rng_;
};

constexpr double kDuration = 4.0;

std::string sceneText(const Inputs& in) {
    return "settings: {duration: " + num(kDuration) +
           "}\n"
           "values:\n"
           "  v: " +
           vec(in.v) +
           "\n"
           "  w: " +
           vec(in.w) +
           "\n"
           "  a: " +
           vec(in.a) +
           "\n"
           "  s: " +
           num(in.s) +
           "\n"
           "  theta: {track: [[0, 0], [" +
           num(kDuration) + ", " + num(in.theta1) +
           ", linear]]}\n"
           "  phi: {track: [[0, 0], [" +
           num(kDuration) + ", " + num(in.theta1) +
           ", ease-in]]}\n"
           "  par: {parallel: v, axis: a}\n"
           "  perp: {perpendicular: v, axis: a}\n"
           "  Rv: {rotate: v, axis: a, angle: theta}\n"
           "  Rv_phi: {rotate: v, axis: a, angle: phi}\n"
           "  Rperp: {rotate: perp, axis: a, angle: theta}\n"
           "  axv: {cross: [a, v]}\n"
           "  rebuilt: {add: [par, {scale: perp, by: 1}]}\n"
           "  cr: {cross: [v, w]}\n"
           "  dt: {dot: [v, w]}\n"
           "  sum: {add: [v, w, par]}\n"
           "  diff: {subtract: [v, w]}\n"
           "  sc: {scale: v, by: s}\n"
           "  len: {length: v}\n"
           "  ang: {angle_between: [v, w]}\n"
           "  nw: {normalize: w}\n"
           "  ssum: {add: [s, dt, 1.5]}\n"
           "  sdiff: {subtract: [len, s]}\n"
           "  sscale: {scale: s, by: 2pi/3}\n"
           "  nested: {rotate: {cross: [v, w]}, axis: {normalize: w}, angle: 90deg}\n"
           "  Rb: {rotate: v, axis: b, angle: theta}\n"
           "  b: " +
           vec(in.b) + "\n";
}

TEST(Construction, RandomScenesMatchTheMathCore) {
    Random random(20240611);
    for (int n = 0; n < kScenes; ++n) {
        const Inputs in = random.inputs();
        const std::string text = sceneText(in);
        SCOPED_TRACE("scene " + std::to_string(n) + ":\n" + text);
        WarningLog log;
        const Scene scene = test::load(text, log);
        const glm::dvec3 v = in.v, w = in.w, a = in.a;

        for (double t : {0.0, 0.37, 1.0, 2.0, 2.9, kDuration, kDuration + 1}) {
            SCOPED_TRACE("t = " + num(t));
            const Environment env = evaluateValues(scene, t, log.sink());
            const double theta = in.theta1 * std::min(t / kDuration, 1.0);
            const double u = std::min(t / kDuration, 1.0);
            const double phi = in.theta1 * u * u * u;

            EXPECT_NEAR(env.at("theta").scalar, theta, kTol);
            EXPECT_NEAR(env.at("phi").scalar, phi, kTol);

            // The decomposition.
            const glm::dvec3 par = env.at("par").vector, perp = env.at("perp").vector;
            EXPECT_TRUE(near(par, math::parallelPart(v, a), kTol));
            EXPECT_TRUE(near(par, glm::dot(a, v) * a, kTol));
            EXPECT_TRUE(near(perp, math::perpendicularPart(v, a), kTol));
            EXPECT_TRUE(near(perp, v - glm::dot(a, v) * a, kTol));
            EXPECT_NEAR(glm::dot(perp, a), 0.0, kTol);
            EXPECT_TRUE(near(env.at("rebuilt").vector, v, kTol));

            // Rv = M_R(a, theta(t)) v, by the matrix, by a quaternion, and by the handout's formula.
            const glm::dvec3 rv = env.at("Rv").vector;
            EXPECT_TRUE(near(rv, math::rotationMatrix(a, theta) * v, kTol));
            EXPECT_TRUE(near(rv, glm::angleAxis(theta, a) * v, kTol));
            EXPECT_TRUE(near(rv, par + std::cos(theta) * perp + std::sin(theta) * glm::cross(a, v), kTol));
            EXPECT_NEAR(glm::length(rv), glm::length(v), kTol);
            EXPECT_NEAR(glm::dot(rv, a), glm::dot(v, a), kTol);
            EXPECT_TRUE(near(env.at("Rv_phi").vector, math::rotationMatrix(a, phi) * v, kTol));
            EXPECT_TRUE(near(env.at("Rperp").vector, math::rotatePerpendicularPart(v, a, theta), kTol));
            EXPECT_TRUE(near(env.at("axv").vector, glm::cross(a, v), kTol));

            // A non-unit axis rotates about its direction (and is reported, below).
            EXPECT_TRUE(near(env.at("Rb").vector, math::rotationMatrix(glm::normalize(in.b), theta) * v, kTol));

            // The rest of the operations.
            EXPECT_TRUE(near(env.at("cr").vector, glm::cross(v, w), kTol));
            EXPECT_NEAR(env.at("dt").scalar, glm::dot(v, w), kTol);
            EXPECT_TRUE(near(env.at("sum").vector, v + w + math::parallelPart(v, a), kTol));
            EXPECT_TRUE(near(env.at("diff").vector, v - w, kTol));
            EXPECT_TRUE(near(env.at("sc").vector, in.s * v, kTol));
            EXPECT_NEAR(env.at("len").scalar, glm::length(v), kTol);
            EXPECT_NEAR(env.at("ang").scalar, math::angleBetween(v, w), kTol);
            EXPECT_NEAR(env.at("ang").scalar, std::acos(glm::dot(v, w) / (glm::length(v) * glm::length(w))), 1e-7);
            EXPECT_TRUE(near(env.at("nw").vector, glm::normalize(w), kTol));
            EXPECT_NEAR(env.at("ssum").scalar, in.s + glm::dot(v, w) + 1.5, kTol);
            EXPECT_NEAR(env.at("sdiff").scalar, glm::length(v) - in.s, kTol);
            EXPECT_NEAR(env.at("sscale").scalar, in.s * 2 * kPi / 3, kTol);
            EXPECT_TRUE(near(env.at("nested").vector,
                             math::rotationMatrix(glm::normalize(w), kPi / 2) * glm::cross(v, w), kTol));
            for (const char* vectorName : {"par", "Rv", "cr", "nw", "nested"})
                EXPECT_EQ(env.at(vectorName).type, ValueType::Vector) << vectorName;
            for (const char* scalarName : {"theta", "dt", "len", "ang", "ssum"})
                EXPECT_EQ(env.at(scalarName).type, ValueType::Scalar) << scalarName;
        }

        // Only b is not unit; every warning is about its one use, with its length.
        ASSERT_FALSE(log.messages.empty());
        const math::CheckedAxis checked = math::checkAxis(in.b, "axis");
        const std::string expected = "test.yaml:28:25: warning: " + math::nonUnitAxisWarning(checked, "axis");
        for (const auto& m : log.messages) EXPECT_EQ(m, expected);
    }
}

TEST(Construction, RotateEqualsTheMatrixAtSeveralTimesWithEasedAngle) {
    // The storyboard's default example: a = (1, 2, 2)/3, v = x; theta eases 0 -> 2pi over 1..7 s.
    WarningLog log;
    const Scene s = test::load(
        "settings: {duration: 8}\n"
        "values:\n"
        "  a: {normalize: [1, 2, 2]}\n"
        "  v: [1, 0, 0]\n"
        "  theta: {track: [[0, 0], [1, 0], [7, 2pi, ease-in-out]]}\n"
        "  Rv: {rotate: v, axis: a, angle: theta}\n",
        log);
    EXPECT_TRUE(log.messages.empty());
    const glm::dvec3 a = glm::dvec3(1, 2, 2) / 3.0;
    for (double t : {0.0, 0.5, 1.0, 1.25, 2.0, 3.3, 4.0, 5.5, 6.9, 7.0, 8.0}) {
        const double u = std::clamp((t - 1) / 6, 0.0, 1.0);
        const double theta = 2 * kPi * u * u * (3 - 2 * u);
        const Environment env = evaluateValues(s, t, log.sink());
        EXPECT_NEAR(env.at("theta").scalar, theta, 1e-14) << t;
        EXPECT_TRUE(near(env.at("Rv").vector, math::rotationMatrix(a, theta) * glm::dvec3(1, 0, 0), kTol)) << t;
    }
    // Half way through the sweep the rotation is by pi: first column of M_R(a, pi) = 2 ax a - x.
    const glm::dvec3 half = evaluateValues(s, 4.0, log.sink()).at("Rv").vector;
    EXPECT_TRUE(near(half, 2 * a.x * a - glm::dvec3(1, 0, 0), kTol));
    EXPECT_TRUE(near(evaluateValues(s, 8.0, log.sink()).at("Rv").vector, glm::dvec3(1, 0, 0), kTol));
}

TEST(Construction, EvaluateValuesIsDeterministic) {
    Random random(7);
    const Inputs in = random.inputs();
    WarningLog log;
    const Scene s = test::load(sceneText(in), log);
    const Environment first = evaluateValues(s, 1.7, log.sink());
    evaluateValues(s, 3.1, log.sink());
    const Environment second = evaluateValues(s, 1.7, log.sink());
    ASSERT_EQ(first.size(), second.size());
    for (const auto& [name, value] : first) {
        const Value& other = second.at(name);
        EXPECT_EQ(value.type, other.type) << name;
        EXPECT_EQ(value.scalar, other.scalar) << name;
        EXPECT_EQ(value.vector, other.vector) << name;
    }
}

// evaluateExpr on hand-built expressions, with no loader involved.
Expr number(double x) {
    Expr e;
    e.kind = Expr::Kind::Number;
    e.number = x;
    return e;
}
Expr vector(const glm::dvec3& v, int line = 0, int column = 0) {
    Expr e;
    e.kind = Expr::Kind::Vector;
    e.vector = v;
    e.loc = SourceLoc{"hand.yaml", line, column};
    return e;
}
Expr ref(const std::string& name, int line, int column) {
    Expr e;
    e.kind = Expr::Kind::Ref;
    e.ref = name;
    e.loc = SourceLoc{"hand.yaml", line, column};
    return e;
}
Expr op(const char* key, std::vector<Expr> args, int line = 0, int column = 0) {
    Expr e;
    e.kind = Expr::Kind::Op;
    e.op = findOperation(key);
    e.args = std::move(args);
    e.loc = SourceLoc{"hand.yaml", line, column};
    return e;
}

TEST(EvaluateExpr, HandBuiltRotateMatchesTheMathCore) {
    Environment env;
    env["v"] = Value{ValueType::Vector, 0, glm::dvec3(0.3, -1.2, 2.0)};
    env["theta"] = Value{ValueType::Scalar, 0.9, glm::dvec3(0)};
    const glm::dvec3 a = glm::normalize(glm::dvec3(-1, 4, 2));
    const Expr e = op("rotate", {ref("v", 1, 1), vector(a), ref("theta", 1, 9)});
    WarningLog log;
    const Value r = evaluateExpr(e, env, 0.0, log.sink());
    EXPECT_EQ(r.type, ValueType::Vector);
    EXPECT_TRUE(near(r.vector, math::rotationMatrix(a, 0.9) * env["v"].vector, kTol));
    EXPECT_TRUE(log.messages.empty());
}

TEST(EvaluateExpr, NonUnitAxisWarnsAtTheAxisPositionAndZeroAxisThrows) {
    WarningLog log;
    const Expr e = op("parallel", {vector({1, 1, 1}), vector({0, 3, 4}, 7, 12)});
    const Value r = evaluateExpr(e, {}, 0.0, log.sink());
    EXPECT_TRUE(near(r.vector, glm::dvec3(0, 0.84, 1.12), 1e-15));
    ASSERT_EQ(log.messages.size(), 1u);
    EXPECT_EQ(log.messages[0], "hand.yaml:7:12: warning: axis has length 5, not 1; normalized to (0, 0.6, 0.8)");

    const Expr zero = op("perpendicular", {vector({1, 1, 1}), vector({0, 0, 0}, 3, 4)});
    try {
        evaluateExpr(zero, {}, 0.0, log.sink());
        FAIL() << "expected InputError";
    } catch (const InputError& err) {
        EXPECT_EQ(std::string(err.what()).rfind("hand.yaml:3:4: error: ", 0), 0u) << err.what();
        EXPECT_NE(std::string(err.what()).find("zero vector"), std::string::npos) << err.what();
    }
}

TEST(EvaluateExpr, NoSinkMeansNoWarningButTheSameResult) {
    const Expr e = op("rotate", {vector({1, 0, 0}), vector({0, 0, 2}), number(kPi / 2)});
    const Value r = evaluateExpr(e, {}, 0.0, WarningSink{});
    EXPECT_TRUE(near(r.vector, glm::dvec3(0, 1, 0), 1e-15));
}

TEST(EvaluateExpr, UndefinedReferenceAndRuntimeTypeErrorsThrowWithPosition) {
    WarningLog log;
    try {
        evaluateExpr(ref("nowhere", 4, 2), {}, 0.0, log.sink());
        FAIL() << "expected InputError";
    } catch (const InputError& err) {
        EXPECT_EQ(std::string(err.what()), "hand.yaml:4:2: error: 'nowhere' is not defined");
    }
    Environment env;
    env["s"] = Value{ValueType::Scalar, 2, glm::dvec3(0)};
    try {
        evaluateExpr(op("cross", {ref("s", 5, 8), vector({1, 0, 0})}), env, 0.0, log.sink());
        FAIL() << "expected InputError";
    } catch (const InputError& err) {
        EXPECT_EQ(std::string(err.what()).rfind("hand.yaml:5:8: error: ", 0), 0u) << err.what();
        EXPECT_NE(std::string(err.what()).find("must be a vector"), std::string::npos) << err.what();
    }
}

TEST(EvaluateExpr, ZeroVectorsInNormalizeAndAngleBetweenThrow) {
    WarningLog log;
    EXPECT_THROW(evaluateExpr(op("normalize", {vector({0, 0, 0})}, 2, 3), {}, 0.0, log.sink()), InputError);
    EXPECT_THROW(evaluateExpr(op("angle_between", {vector({0, 0, 0}), vector({1, 0, 0})}, 2, 3), {}, 0.0, log.sink()),
                 InputError);
}

TEST(EvaluateExpr, AngleBetweenIsAccurateNearZeroAndPi) {
    WarningLog log;
    const double tiny = 1e-9;
    const Value small = evaluateExpr(op("angle_between", {vector({1, 0, 0}), vector({1, tiny, 0})}), {}, 0, log.sink());
    EXPECT_NEAR(small.scalar, tiny, 1e-20);
    const Value opposite =
        evaluateExpr(op("angle_between", {vector({1, 0, 0}), vector({-1, tiny, 0})}), {}, 0, log.sink());
    EXPECT_NEAR(opposite.scalar, kPi - tiny, 1e-15);
}

}  // namespace
}  // namespace cgem::scene
