// The matrix rows of the operation table, through scene files (reader, type
// check and evaluator together), against the math core and GLM. Random inputs
// come from a fixed seed and go into the scene text at full precision (%.17g),
// so both sides see the same doubles.
#include "scene_test_support.hpp"

#include "math/rotation.hpp"

#include <glm/gtc/matrix_transform.hpp>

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

// A matrix literal, written by rows as the scene language reads it.
std::string rows(const glm::dmat3& m) {
    std::string out = "[";
    for (int r = 0; r < 3; ++r)
        out += std::string(r ? ", " : "") + "[" + num(m[0][r]) + ", " + num(m[1][r]) + ", " + num(m[2][r]) + "]";
    return out + "]";
}

std::string str(const glm::dmat3& m) {
    std::string out;
    for (int r = 0; r < 3; ++r) out += "\n  " + test::str(glm::dvec3(m[0][r], m[1][r], m[2][r]));
    return out;
}

::testing::AssertionResult nearM(const glm::dmat3& actual, const glm::dmat3& expected, double tol) {
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            if (!(std::abs(actual[c][r] - expected[c][r]) <= tol))
                return ::testing::AssertionFailure() << "row " << r << " column " << c << " differs; got" << str(actual)
                                                     << "\nexpected" << str(expected) << "\n(tolerance " << tol << ")";
    return ::testing::AssertionSuccess();
}

double largestDifference(const glm::dmat3& a, const glm::dmat3& b) {
    double d = 0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
    return d;
}

class Random {
public:
    explicit Random(unsigned seed) : rng_(seed) {}
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
    glm::dvec3 vector(double r = 2.0) { return {uniform(-r, r), uniform(-r, r), uniform(-r, r)}; }
    glm::dvec3 direction() {
        for (;;) {
            const glm::dvec3 x = vector(1.0);
            if (glm::length(x) > 0.2) return x;  // not unit: the scene normalizes it
        }
    }
    glm::dmat3 matrix() {
        // Well conditioned, so the inverse is accurate to a few ulps.
        for (;;) {
            const glm::dmat3 m(vector(), vector(), vector());
            if (std::abs(glm::determinant(m)) > 0.5) return m;
        }
    }

private:
    std::mt19937_64 rng_;
};

// Loads `values` (the body of values:, two-space indented lines) and evaluates them at t = 0.
Environment valuesOf(const std::string& values, WarningLog& log) {
    const Scene s = test::load("values:\n" + values, log);
    return evaluateValues(s, 0.0, log.sink());
}

const Value& at(const Environment& env, const std::string& name, ValueType type) {
    const Value& v = env.at(name);
    EXPECT_EQ(v.type, type) << name << " is a " << typeName(v.type);
    return v;
}

glm::dmat3 matrixOf(const Environment& env, const std::string& name) { return at(env, name, ValueType::Matrix).matrix; }
glm::dvec3 vectorOf(const Environment& env, const std::string& name) { return at(env, name, ValueType::Vector).vector; }
double numberOf(const Environment& env, const std::string& name) { return at(env, name, ValueType::Scalar).scalar; }

TEST(MatrixOps, RotationIsTheMathCoresMatrixAndRotatesLikeRotate) {
    Random rnd(20260101);
    for (int i = 0; i < 40; ++i) {
        const glm::dvec3 raw = rnd.direction(), v = rnd.vector();
        const double theta = rnd.uniform(-2 * kPi, 2 * kPi);
        WarningLog log;
        const Environment env =
            valuesOf("  a: {normalize: " + vec(raw) + "}\n  theta: " + num(theta) + "\n  v: " + vec(v) +
                         "\n  R: {rotation: {axis: a, angle: theta}}"
                         "\n  Rv: {rotate: v, axis: a, angle: theta}"
                         "\n  Mv: {apply: R, to: v}"
                         "\n  det: {determinant: R}"
                         "\n  RtR: {multiply: [{transpose: R}, R]}"
                         "\n  Rinv: {inverse: R}\n",
                     log);
        EXPECT_TRUE(log.messages.empty()) << log.messages.front();
        const glm::dvec3 a = vectorOf(env, "a");
        const glm::dmat3 R = matrixOf(env, "R");
        SCOPED_TRACE("axis " + test::str(a) + ", angle " + num(theta));
        // The math core, bit for bit: the scene's matrix is math::rotationMatrix of the
        // axis as the axis check hands it on.
        EXPECT_TRUE(nearM(R, math::rotationMatrix(math::checkAxis(a).unitAxis, theta), 0));
        EXPECT_TRUE(nearM(R, math::rotationMatrix(a, theta), 1e-15));
        // GLM, independently.
        EXPECT_TRUE(nearM(R, glm::dmat3(glm::rotate(glm::dmat4(1.0), theta, a)), 1e-13));
        // M_R v = R(v), and both are GLM's rotation of v.
        EXPECT_TRUE(near(vectorOf(env, "Mv"), vectorOf(env, "Rv"), 1e-13));
        EXPECT_TRUE(
            near(vectorOf(env, "Rv"), glm::dvec3(glm::rotate(glm::dmat4(1.0), theta, a) * glm::dvec4(v, 0)), 1e-13));
        EXPECT_NEAR(numberOf(env, "det"), 1.0, 1e-13);
        // Orthogonal: R^T R = I and R^-1 = R^T.
        EXPECT_TRUE(nearM(matrixOf(env, "RtR"), glm::dmat3(1.0), 1e-14));
        EXPECT_TRUE(nearM(matrixOf(env, "Rinv"), glm::transpose(R), 1e-14));
    }
}

TEST(MatrixOps, MultiplyIsTheProductInTheOrderWritten) {
    Random rnd(7);
    for (int i = 0; i < 20; ++i) {
        const glm::dmat3 A = rnd.matrix(), B = rnd.matrix(), C = rnd.matrix();
        const glm::dvec3 v = rnd.vector();
        WarningLog log;
        const Environment env =
            valuesOf("  A: " + rows(A) + "\n  B: " + rows(B) + "\n  C: " + rows(C) + "\n  v: " + vec(v) +
                         "\n  ABC: {multiply: [A, B, C]}"
                         "\n  AB: {multiply: [A, B]}"
                         "\n  ABCv: {apply: ABC, to: v}"
                         "\n  stepwise: {apply: A, to: {apply: B, to: {apply: C, to: v}}}\n",
                     log);
        const glm::dmat3 abc = A * B * C;
        // The literals read back as the matrices written.
        EXPECT_TRUE(nearM(matrixOf(env, "A"), A, 0));
        EXPECT_TRUE(nearM(matrixOf(env, "AB"), A * B, 1e-13));
        EXPECT_TRUE(nearM(matrixOf(env, "ABC"), abc, 1e-12));
        // Order matters for these matrices, so a reversed product would fail above.
        ASSERT_GT(largestDifference(abc, C * B * A), 0.1);
        ASSERT_GT(largestDifference(A * B, B * A), 0.1);
        // Apply the right-most first: (A B C) v = A (B (C v)).
        EXPECT_TRUE(near(vectorOf(env, "ABCv"), abc * v, 1e-12));
        EXPECT_TRUE(near(vectorOf(env, "stepwise"), abc * v, 1e-12));
    }
}

TEST(MatrixOps, LiteralsAreByRows) {
    WarningLog log;
    const Environment env = valuesOf(
        "  M: [[0, 1, 2], [10, 11, 12], [20, 21, 22]]\n"
        "  Mx: {apply: M, to: x}\n"
        "  My: {apply: M, to: y}\n"
        "  c2: {column: M, index: 2}\n"
        "  Mt: {transpose: M}\n"
        "  Mtx: {apply: Mt, to: x}\n"
        "  row0: {apply: {transpose: M}, to: [1, 0, 0]}\n",
        log);
    const glm::dmat3 M = matrixOf(env, "M");
    // M[c][r] is the entry in row r, column c; the text's first list is row 0.
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) EXPECT_EQ(M[c][r], 10.0 * r + c) << "row " << r << " column " << c;
    EXPECT_EQ(vectorOf(env, "Mx"), glm::dvec3(0, 10, 20));  // M x is column 0
    EXPECT_EQ(vectorOf(env, "My"), glm::dvec3(1, 11, 21));
    EXPECT_EQ(vectorOf(env, "c2"), glm::dvec3(2, 12, 22));
    EXPECT_EQ(vectorOf(env, "Mtx"), glm::dvec3(0, 1, 2));  // M^T x is row 0
    EXPECT_EQ(vectorOf(env, "row0"), glm::dvec3(0, 1, 2));
    EXPECT_TRUE(nearM(matrixOf(env, "Mt"), glm::transpose(M), 0));
}

TEST(MatrixOps, TransposeAndInverseAgreeWithGlm) {
    Random rnd(99);
    for (int i = 0; i < 20; ++i) {
        const glm::dmat3 A = rnd.matrix();
        WarningLog log;
        const Environment env = valuesOf("  A: " + rows(A) +
                                             "\n  At: {transpose: A}\n  Ai: {inverse: A}\n  AAi: {multiply: [A, Ai]}"
                                             "\n  AiA: {multiply: [Ai, A]}\n  d: {determinant: A}"
                                             "\n  dt: {determinant: At}\n  di: {determinant: Ai}\n",
                                         log);
        EXPECT_TRUE(nearM(matrixOf(env, "At"), glm::transpose(A), 0));
        EXPECT_TRUE(nearM(matrixOf(env, "Ai"), glm::inverse(A), 1e-12));
        EXPECT_TRUE(nearM(matrixOf(env, "AAi"), glm::dmat3(1.0), 1e-12));
        EXPECT_TRUE(nearM(matrixOf(env, "AiA"), glm::dmat3(1.0), 1e-12));
        EXPECT_NEAR(numberOf(env, "d"), glm::determinant(A), 1e-12);
        EXPECT_NEAR(numberOf(env, "dt"), glm::determinant(A), 1e-12);
        EXPECT_NEAR(numberOf(env, "di") * numberOf(env, "d"), 1.0, 1e-12);
    }
}

TEST(MatrixOps, InverseOfASingularMatrixIsAnErrorAtTheOperation) {
    // Rows 0 and 1 are parallel: determinant 0.
    const std::string err = test::loadError(
        "values:\n"
        "  S: [[1, 2, 3], [2, 4, 6], [0, 0, 1]]\n"
        "  Si: {inverse: S}\n");
    EXPECT_TRUE(test::hasError(err, "3:7", {"singular"})) << err;
    EXPECT_TRUE(test::allLinesAre(err, "error"));
    // Also when it becomes singular only later: a scaling track through 0.
    const std::string later = test::loadError(
        "settings: {duration: 2}\n"
        "values:\n"
        "  s: {track: [[0, 1], [2, 0, linear]]}\n"
        "  Si: {inverse: {scaling: s}}\n");
    EXPECT_TRUE(test::hasError(later, "4:7", {"singular", "at t = 2 s"})) << later;
}

TEST(MatrixOps, ReflectionIsIMinus2nnTAnInvolutionWithDeterminantMinusOne) {
    Random rnd(5);
    for (int i = 0; i < 30; ++i) {
        const glm::dvec3 raw = rnd.direction(), p = rnd.vector();
        WarningLog log;
        const Environment env = valuesOf("  n: {normalize: " + vec(raw) + "}\n  p: " + vec(p) +
                                             "\n  F: {reflection: {normal: n}}"
                                             "\n  FF: {multiply: [F, F]}"
                                             "\n  Fn: {apply: F, to: n}"
                                             "\n  pperp: {perpendicular: p, axis: n}"
                                             "\n  Fpperp: {apply: F, to: pperp}"
                                             "\n  det: {determinant: F}"
                                             "\n  Ft: {transpose: F}\n",
                                         log);
        EXPECT_TRUE(log.messages.empty()) << log.messages.front();
        const glm::dvec3 n = vectorOf(env, "n");
        const glm::dmat3 F = matrixOf(env, "F");
        EXPECT_TRUE(nearM(F, glm::dmat3(1.0) - 2.0 * glm::outerProduct(n, n), 1e-15));
        EXPECT_TRUE(nearM(matrixOf(env, "FF"), glm::dmat3(1.0), 1e-14));
        EXPECT_TRUE(near(vectorOf(env, "Fn"), -n, 1e-15));
        // The mirror plane stays put.
        EXPECT_TRUE(near(vectorOf(env, "Fpperp"), vectorOf(env, "pperp"), 1e-14));
        EXPECT_NEAR(numberOf(env, "det"), -1.0, 1e-14);
        EXPECT_TRUE(nearM(matrixOf(env, "Ft"), F, 0));  // symmetric
    }
}

TEST(MatrixOps, ReflectionNormalIsAnAxisNormalizedWithAWarning) {
    WarningLog log;
    const Environment env = valuesOf("  F: {reflection: {normal: [0, 0, 2]}}\n", log);
    EXPECT_TRUE(
        nearM(matrixOf(env, "F"), glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, -1)), 0));
    EXPECT_TRUE(test::hasWarning(log, "2:28", {"length 2"}));
    EXPECT_TRUE(
        test::hasError(test::loadError("values:\n  F: {reflection: {normal: [0, 0, 0]}}\n"), "2:28", {"zero vector"}));
}

TEST(MatrixOps, ScalingByThreeFactorsOrOne) {
    WarningLog log;
    const Environment env = valuesOf(
        "  D: {scaling: [2, -3, 0.5]}\n"
        "  S: {scaling: 4}\n"
        "  Dv: {apply: D, to: [1, 1, 1]}\n"
        "  dD: {determinant: D}\n"
        "  dS: {determinant: S}\n"
        "  s: 1.5\n"
        "  Ss: {scaling: s}\n",
        log);
    glm::dmat3 d(0.0);
    d[0][0] = 2, d[1][1] = -3, d[2][2] = 0.5;
    EXPECT_TRUE(nearM(matrixOf(env, "D"), d, 0));
    EXPECT_TRUE(nearM(matrixOf(env, "S"), glm::dmat3(4.0), 0));
    EXPECT_TRUE(nearM(matrixOf(env, "Ss"), glm::dmat3(1.5), 0));
    EXPECT_EQ(vectorOf(env, "Dv"), glm::dvec3(2, -3, 0.5));
    EXPECT_EQ(numberOf(env, "dD"), -3.0);
    EXPECT_EQ(numberOf(env, "dS"), 64.0);
}

TEST(MatrixOps, ColumnsBuildAMatrixAndColumnTakesOneBack) {
    Random rnd(11);
    const glm::dvec3 u = rnd.vector(), v = rnd.vector(), w = rnd.vector();
    WarningLog log;
    const Environment env = valuesOf("  u: " + vec(u) + "\n  v: " + vec(v) + "\n  w: " + vec(w) +
                                         "\n  M: {columns: [u, v, w]}"
                                         "\n  c0: {column: M, index: 0}\n  c1: {column: M, index: 1}"
                                         "\n  c2: {column: M, index: 2}"
                                         "\n  Mx: {apply: M, to: x}\n  My: {apply: M, to: y}\n  Mz: {apply: M, to: z}"
                                         "\n  I: {columns: [x, y, z]}\n",
                                     log);
    const glm::dmat3 M = matrixOf(env, "M");
    EXPECT_TRUE(nearM(M, glm::dmat3(u, v, w), 0));
    EXPECT_EQ(vectorOf(env, "c0"), u);
    EXPECT_EQ(vectorOf(env, "c1"), v);
    EXPECT_EQ(vectorOf(env, "c2"), w);
    // col_i(M) = M e_i.
    EXPECT_EQ(vectorOf(env, "Mx"), u);
    EXPECT_EQ(vectorOf(env, "My"), v);
    EXPECT_EQ(vectorOf(env, "Mz"), w);
    EXPECT_TRUE(nearM(matrixOf(env, "I"), glm::dmat3(1.0), 0));
}

TEST(MatrixOps, ColumnIndexIsZeroOneOrTwo) {
    for (const char* bad : {"3", "-1", "0.5"}) {
        const std::string err = test::loadError(std::string("values:\n  c: {column: identity, index: ") + bad + "}\n");
        EXPECT_TRUE(test::hasError(err, "2:32", {"0, 1 or 2"})) << bad << ": " << err;
    }
}

TEST(MatrixOps, ScaleDivideAddAndSubtractMatrices) {
    Random rnd(3);
    const glm::dmat3 A = rnd.matrix(), B = rnd.matrix(), C = rnd.matrix();
    WarningLog log;
    const Environment env = valuesOf("  A: " + rows(A) + "\n  B: " + rows(B) + "\n  C: " + rows(C) +
                                         "\n  sA: {scale: A, by: -2.5}"
                                         "\n  Ad: {divide: A, by: 4}"
                                         "\n  sum: {add: [A, B, C]}"
                                         "\n  diff: {subtract: [A, B]}"
                                         "\n  back: {subtract: [{add: [A, B]}, B]}\n",
                                     log);
    EXPECT_TRUE(nearM(matrixOf(env, "sA"), -2.5 * A, 0));
    EXPECT_TRUE(nearM(matrixOf(env, "Ad"), A / 4.0, 0));
    EXPECT_TRUE(nearM(matrixOf(env, "sum"), A + B + C, 1e-15));
    EXPECT_TRUE(nearM(matrixOf(env, "diff"), A - B, 0));
    EXPECT_TRUE(nearM(matrixOf(env, "back"), A, 1e-14));
    EXPECT_TRUE(
        test::hasError(test::loadError("values:\n  A: {divide: identity, by: 0}\n"), "2:29", {"division by zero"}));
}

TEST(MatrixOps, BuiltInAxesAndIdentity) {
    Random rnd(8);
    const glm::dmat3 A = rnd.matrix();
    WarningLog log;
    const Environment env = valuesOf("  A: " + rows(A) +
                                         "\n  ax: x\n  ay: y\n  az: z\n  I: identity"
                                         "\n  IA: {multiply: [identity, A]}\n  AI: {multiply: [A, identity]}"
                                         "\n  xy: {cross: [x, y]}\n  Iz: {apply: identity, to: z}"
                                         "\n  dI: {determinant: identity}\n",
                                     log);
    EXPECT_EQ(vectorOf(env, "ax"), glm::dvec3(1, 0, 0));
    EXPECT_EQ(vectorOf(env, "ay"), glm::dvec3(0, 1, 0));
    EXPECT_EQ(vectorOf(env, "az"), glm::dvec3(0, 0, 1));
    EXPECT_TRUE(nearM(matrixOf(env, "I"), glm::dmat3(1.0), 0));
    EXPECT_TRUE(nearM(matrixOf(env, "IA"), A, 0));
    EXPECT_TRUE(nearM(matrixOf(env, "AI"), A, 0));
    EXPECT_EQ(vectorOf(env, "xy"), glm::dvec3(0, 0, 1));
    EXPECT_EQ(vectorOf(env, "Iz"), glm::dvec3(0, 0, 1));
    EXPECT_EQ(numberOf(env, "dI"), 1.0);
    // Built-ins are not scene values: evaluateValues lists only what the scene defines.
    EXPECT_EQ(env.count("x"), 0u);
    EXPECT_EQ(env.count("identity"), 0u);
}

TEST(MatrixOps, ASceneValueNamedLikeABuiltInShadowsIt) {
    WarningLog log;
    // x is a number here and identity a scaling; y stays the built-in axis.
    const Environment env = valuesOf(
        "  twice: {scale: x, by: 2}\n"  // uses x before it is written: order follows dependencies
        "  x: 3\n"
        "  identity: {scaling: 2}\n"
        "  Iv: {apply: identity, to: y}\n"
        "  yy: {scale: y, by: x}\n",
        log);
    EXPECT_EQ(numberOf(env, "x"), 3.0);
    EXPECT_EQ(numberOf(env, "twice"), 6.0);
    EXPECT_EQ(vectorOf(env, "Iv"), glm::dvec3(0, 2, 0));
    EXPECT_EQ(vectorOf(env, "yy"), glm::dvec3(0, 3, 0));
    // The type check sees the scene's x too: as a number it is no axis.
    const std::string err = test::loadError("values:\n  x: 3\n  r: {rotate: [1, 0, 0], axis: x, angle: 1}\n");
    EXPECT_TRUE(test::hasError(err, "3:32", {"must be a vector", "'x' is a number"})) << err;
    // ... and objects see it: an arrow to the scene's x.
    const Scene s = test::load("values:\n  x: [0, 0, 5]\nobjects:\n  - arrow: {to: x}\n", log);
    const DrawList d = evaluate(s, 0.0, log.sink());
    ASSERT_EQ(d.primitives.size(), 1u);
    EXPECT_EQ(std::get<ArrowPrim>(d.primitives[0]).to, glm::dvec3(0, 0, 5));
}

}  // namespace
}  // namespace cgem::scene
