// Tests of the handout's rotation construction (src/math/rotation.hpp).
// Random property tests use a fixed seed so that failures are reproducible.
#include "math/rotation.hpp"

#include "core/error.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace cgem::math {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-12;
constexpr int kSamples = 1000;

std::string str(const Vec3& v) {
    std::ostringstream out;
    out.precision(17);
    out << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return out.str();
}

std::string str(const Mat3& m) {
    std::ostringstream out;
    out.precision(17);
    for (int row = 0; row < 3; ++row) out << "\n  | " << m[0][row] << "  " << m[1][row] << "  " << m[2][row] << " |";
    return out.str();
}

double maxAbsDiff(const Mat3& a, const Mat3& b) {
    double d = 0.0;
    for (int col = 0; col < 3; ++col)
        for (int row = 0; row < 3; ++row) d = std::max(d, std::abs(a[col][row] - b[col][row]));
    return d;
}

::testing::AssertionResult matNear(const Mat3& actual, const Mat3& expected, double tol) {
    const double d = maxAbsDiff(actual, expected);
    if (d <= tol) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "max |difference| " << d << " > " << tol << "\nactual:" << str(actual)
                                         << "\nexpected:" << str(expected);
}

::testing::AssertionResult vecNear(const Vec3& actual, const Vec3& expected, double tol) {
    const double d = glm::length(actual - expected);
    if (d <= tol) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "|difference| " << d << " > " << tol << "\nactual:   " << str(actual)
                                         << "\nexpected: " << str(expected);
}

Mat3 upper3x3(const glm::dmat4& m) { return Mat3(m); }

// [a]x: the matrix with [a]x v = a x v.
Mat3 crossMatrix(const Vec3& a) {
    return Mat3(0.0, a.z, -a.y,  // column 0
                -a.z, 0.0, a.x,  // column 1
                a.y, -a.x, 0.0);  // column 2
}

Vec3 basis(int i) {
    Vec3 e(0.0);
    e[i] = 1.0;
    return e;
}

// A random axis, angle and vector for one property-test sample.
struct Sample {
    Vec3 unitAxis;
    double angleRad;
    double angle2Rad;
    Vec3 v;
};

// Unit axes are uniform on the sphere (normalized Gaussians); angles cover
// several full turns either way; vectors have arbitrary length.
std::vector<Sample> randomSamples(unsigned seed = 20240531u) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::uniform_real_distribution<double> angle(-4.0 * kPi, 4.0 * kPi);
    std::uniform_real_distribution<double> coord(-10.0, 10.0);
    std::vector<Sample> samples;
    while (samples.size() < kSamples) {
        const Vec3 g(gauss(rng), gauss(rng), gauss(rng));
        if (glm::length(g) < 1e-3) continue;  // keep the normalization well conditioned
        Sample s;
        s.unitAxis = glm::normalize(g);
        s.angleRad = angle(rng);
        s.angle2Rad = angle(rng);
        s.v = Vec3(coord(rng), coord(rng), coord(rng));
        samples.push_back(s);
    }
    // Include the coordinate axes and their negatives, the special cases of GLM's code.
    for (int i = 0; i < 3; ++i)
        for (double sign : {1.0, -1.0}) samples.push_back({sign * basis(i), 1.234, -0.5, {1, 2, 3}});
    return samples;
}

const std::vector<Sample>& samples() {
    static const std::vector<Sample> s = randomSamples();
    return s;
}

// ---------------------------------------------------------------------------
// Agreement with independent implementations

TEST(RotationMatrix, AgreesWithGlmRotate) {
    for (const Sample& s : samples()) {
        const Mat3 expected = upper3x3(glm::rotate(glm::dmat4(1.0), s.angleRad, s.unitAxis));
        ASSERT_TRUE(matNear(rotationMatrix(s.unitAxis, s.angleRad), expected, kTol))
            << "axis " << str(s.unitAxis) << ", angle " << s.angleRad;
    }
}

TEST(RotationMatrix, AgreesWithGlmQuaternion) {
    for (const Sample& s : samples()) {
        const Mat3 expected = glm::mat3_cast(glm::angleAxis(s.angleRad, s.unitAxis));
        ASSERT_TRUE(matNear(rotationMatrix(s.unitAxis, s.angleRad), expected, kTol))
            << "axis " << str(s.unitAxis) << ", angle " << s.angleRad;
    }
}

TEST(RotationMatrix, AgreesWithClosedFormForUnitAxes) {
    for (const Sample& s : samples())
        ASSERT_TRUE(
            matNear(rotationMatrix(s.unitAxis, s.angleRad), closedFormMatrixUnchecked(s.unitAxis, s.angleRad), kTol))
            << "axis " << str(s.unitAxis) << ", angle " << s.angleRad;
}

TEST(RotationMatrix, QuarterTurnsAboutCoordinateAxesAreRightHanded) {
    const double q = kPi / 2;
    // Right-handed: x -> y about z, y -> z about x, z -> x about y.
    EXPECT_TRUE(vecNear(rotationMatrix({0, 0, 1}, q) * Vec3(1, 0, 0), {0, 1, 0}, kTol));
    EXPECT_TRUE(vecNear(rotationMatrix({1, 0, 0}, q) * Vec3(0, 1, 0), {0, 0, 1}, kTol));
    EXPECT_TRUE(vecNear(rotationMatrix({0, 1, 0}, q) * Vec3(0, 0, 1), {1, 0, 0}, kTol));
}

// ---------------------------------------------------------------------------
// Identities of a rotation

TEST(RotationMatrix, IsOrthonormalWithDeterminantOne) {
    for (const Sample& s : samples()) {
        const Mat3 m = rotationMatrix(s.unitAxis, s.angleRad);
        ASSERT_TRUE(matNear(glm::transpose(m) * m, Mat3(1.0), kTol)) << "angle " << s.angleRad;
        ASSERT_NEAR(glm::determinant(m), 1.0, kTol) << "angle " << s.angleRad;
    }
}

TEST(RotationMatrix, FixesTheAxis) {
    for (const Sample& s : samples()) {
        const Mat3 m = rotationMatrix(s.unitAxis, s.angleRad);
        ASSERT_TRUE(vecNear(m * s.unitAxis, s.unitAxis, kTol)) << "angle " << s.angleRad;
        ASSERT_TRUE(vecNear(rotateAbout(s.unitAxis, s.unitAxis, s.angleRad), s.unitAxis, kTol));
    }
}

TEST(RotationMatrix, ColumnsAreImagesOfCoordinateAxes) {
    for (const Sample& s : samples()) {
        const Mat3 m = rotationMatrix(s.unitAxis, s.angleRad);
        for (int i = 0; i < 3; ++i) ASSERT_EQ(m[i], rotateAbout(basis(i), s.unitAxis, s.angleRad)) << "column " << i;
    }
}

TEST(RotationMatrix, MatrixTimesVectorEqualsRotateAbout) {
    for (const Sample& s : samples()) {
        const double scale = glm::length(s.v);
        ASSERT_TRUE(vecNear(rotationMatrix(s.unitAxis, s.angleRad) * s.v, rotateAbout(s.v, s.unitAxis, s.angleRad),
                            kTol * scale));
    }
}

TEST(RotationMatrix, AnglesAddAboutTheSameAxis) {
    for (const Sample& s : samples()) {
        const Mat3 composed = rotationMatrix(s.unitAxis, s.angleRad) * rotationMatrix(s.unitAxis, s.angle2Rad);
        ASSERT_TRUE(matNear(composed, rotationMatrix(s.unitAxis, s.angleRad + s.angle2Rad), kTol))
            << "angles " << s.angleRad << ", " << s.angle2Rad;
    }
}

TEST(RotationMatrix, InverseIsTransposeAndNegativeAngle) {
    for (const Sample& s : samples()) {
        const Mat3 m = rotationMatrix(s.unitAxis, s.angleRad);
        const Mat3 back = rotationMatrix(s.unitAxis, -s.angleRad);
        ASSERT_TRUE(matNear(back, glm::transpose(m), kTol));
        ASSERT_TRUE(matNear(back * m, Mat3(1.0), kTol));
    }
}

TEST(RotationMatrix, ZeroAngleIsIdentity) {
    for (const Sample& s : samples()) ASSERT_TRUE(matNear(rotationMatrix(s.unitAxis, 0.0), Mat3(1.0), 1e-15));
}

TEST(RotationMatrix, WholeTurnsAreIdentity) {
    for (const Sample& s : samples())
        for (int turns : {1, -1, 2, 5})
            ASSERT_TRUE(matNear(rotationMatrix(s.unitAxis, 2.0 * kPi * turns), Mat3(1.0), kTol)) << turns << " turns";
}

TEST(RotationMatrix, HalfTurnIsReflectionThroughAxisLine) {
    // R(a, pi) = 2 a a^T - I.
    for (const Sample& s : samples())
        ASSERT_TRUE(matNear(rotationMatrix(s.unitAxis, kPi),
                            2.0 * glm::outerProduct(s.unitAxis, s.unitAxis) - Mat3(1.0), kTol));
}

TEST(RotationMatrix, NegatedAxisEqualsNegatedAngle) {
    for (const Sample& s : samples())
        ASSERT_TRUE(matNear(rotationMatrix(-s.unitAxis, s.angleRad), rotationMatrix(s.unitAxis, -s.angleRad), kTol));
}

TEST(RotationMatrix, TinyAngleIsIdentityPlusFirstOrderTerm) {
    // M = I + theta [a]x + O(theta^2). At theta = 1e-12 the first-order term must
    // survive rounding: the antisymmetric part (M - M^T)/2, divided by theta, gives
    // back [a]x. (Each entry carries an absolute error of about eps |a_i a_j| from
    // the decomposition's v_par + v_perp, hence 1e-4 relative to theta.)
    const double angleRad = 1e-12;
    for (const Sample& s : samples()) {
        const Mat3 m = rotationMatrix(s.unitAxis, angleRad);
        ASSERT_TRUE(matNear(m, Mat3(1.0) + angleRad * crossMatrix(s.unitAxis), 1e-15));
        const Mat3 antisymmetric = (m - glm::transpose(m)) / 2.0;
        ASSERT_TRUE(matNear(antisymmetric / angleRad, crossMatrix(s.unitAxis), 1e-4)) << "axis " << str(s.unitAxis);
    }
}

TEST(RotationMatrix, HugeAnglesStayRotations) {
    for (double angleRad : {1e6, -1e6, 12345678.9, 1e9}) {
        for (const Sample& s : samples()) {
            const Mat3 m = rotationMatrix(s.unitAxis, angleRad);
            ASSERT_TRUE(matNear(glm::transpose(m) * m, Mat3(1.0), kTol)) << angleRad;
            ASSERT_NEAR(glm::determinant(m), 1.0, kTol) << angleRad;
            ASSERT_TRUE(vecNear(m * s.unitAxis, s.unitAxis, kTol)) << angleRad;
        }
    }
}

// ---------------------------------------------------------------------------
// The decomposition v = v_par + v_perp

TEST(Decomposition, PartsSumToVectorAndAreOrthogonal) {
    for (const Sample& s : samples()) {
        const Vec3 par = parallelPart(s.v, s.unitAxis);
        const Vec3 perp = perpendicularPart(s.v, s.unitAxis);
        const double scale = glm::length(s.v);
        ASSERT_TRUE(vecNear(par + perp, s.v, kTol * scale));
        ASSERT_NEAR(glm::dot(par, perp), 0.0, kTol * scale * scale);
        ASSERT_NEAR(glm::dot(perp, s.unitAxis), 0.0, kTol * scale);
        ASSERT_NEAR(glm::length(glm::cross(par, s.unitAxis)), 0.0, kTol * scale);  // along a
    }
}

TEST(Decomposition, CrossProductFacts) {
    // a x v_perp = a x v, and |a x v| = |v_perp| = |v| sin(phi).
    for (const Sample& s : samples()) {
        const Vec3 perp = perpendicularPart(s.v, s.unitAxis);
        const Vec3 axv = glm::cross(s.unitAxis, s.v);
        const double scale = glm::length(s.v);
        ASSERT_TRUE(vecNear(glm::cross(s.unitAxis, perp), axv, kTol * scale));
        ASSERT_NEAR(glm::length(axv), glm::length(perp), kTol * scale);
        ASSERT_NEAR(glm::length(perp), scale * std::sin(angleBetween(s.unitAxis, s.v)), kTol * scale);
        ASSERT_NEAR(glm::dot(axv, perp), 0.0, kTol * scale * scale);
    }
}

TEST(Decomposition, PerpendicularPartRotatesInThePlanePerpendicularToAxis) {
    for (const Sample& s : samples()) {
        const Vec3 perp = perpendicularPart(s.v, s.unitAxis);
        const Vec3 rotated = rotatePerpendicularPart(s.v, s.unitAxis, s.angleRad);
        const double scale = glm::length(s.v);
        ASSERT_NEAR(glm::dot(rotated, s.unitAxis), 0.0, kTol * scale);
        ASSERT_NEAR(glm::length(rotated), glm::length(perp), kTol * scale);
        // It only depends on v through v_perp.
        ASSERT_TRUE(vecNear(rotatePerpendicularPart(perp, s.unitAxis, s.angleRad), rotated, kTol * scale));
        // R(v_perp) = rotating v_perp itself.
        ASSERT_TRUE(vecNear(rotateAbout(perp, s.unitAxis, s.angleRad), rotated, kTol * scale));
    }
}

TEST(Decomposition, RotationIsParallelPartPlusRotatedPerpendicularPart) {
    for (const Sample& s : samples()) {
        const double scale = glm::length(s.v);
        const Vec3 rv = rotateAbout(s.v, s.unitAxis, s.angleRad);
        ASSERT_TRUE(vecNear(rv, parallelPart(s.v, s.unitAxis) + rotatePerpendicularPart(s.v, s.unitAxis, s.angleRad),
                            kTol * scale));
        ASSERT_NEAR(glm::length(rv), scale, kTol * scale);  // |R v| = |v|
        ASSERT_NEAR(glm::dot(rv, s.unitAxis), glm::dot(s.v, s.unitAxis), kTol * scale);
        // The tip moves on a circle centred on the axis at (a.v) a (Animation 2).
        const Vec3 centre = parallelPart(s.v, s.unitAxis);
        ASSERT_NEAR(glm::length(rv - centre), glm::length(perpendicularPart(s.v, s.unitAxis)), kTol * scale);
    }
}

TEST(Decomposition, VectorParallelToAxisIsFixed) {
    for (const Sample& s : samples()) {
        const Vec3 v = -2.5 * s.unitAxis;
        ASSERT_TRUE(vecNear(perpendicularPart(v, s.unitAxis), Vec3(0.0), kTol));
        ASSERT_TRUE(vecNear(rotateAbout(v, s.unitAxis, s.angleRad), v, kTol));
    }
}

TEST(Decomposition, RotationTurnsPerpendicularVectorsByTheAngle) {
    // For v perpendicular to a, the angle between v and R(v) is theta wrapped to [0, pi].
    for (const Sample& s : samples()) {
        const Vec3 perp = perpendicularPart(s.v, s.unitAxis);
        if (glm::length(perp) < 1e-3) continue;
        const double wrapped = std::abs(std::remainder(s.angleRad, 2.0 * kPi));
        ASSERT_NEAR(angleBetween(perp, rotateAbout(perp, s.unitAxis, s.angleRad)), wrapped, 1e-11)
            << "angle " << s.angleRad;
    }
}

// ---------------------------------------------------------------------------
// The worked example: a = (1, 2, 2)/3, theta = 90 degrees

TEST(WorkedExample, MatchesStoryboardClosedFormEntryByEntry) {
    const Vec3 a = Vec3(1, 2, 2) / 3.0;
    const double angleRad = kPi / 2;
    const double c = std::cos(angleRad);
    const double s = std::sin(angleRad);
    const double ax = a.x, ay = a.y, az = a.z;
    const Mat3 m = rotationMatrix(a, angleRad);
    // m[col][row]; the storyboard writes rows.
    EXPECT_NEAR(m[0][0], c + (1 - c) * ax * ax, kTol);
    EXPECT_NEAR(m[1][0], (1 - c) * ax * ay - s * az, kTol);
    EXPECT_NEAR(m[2][0], (1 - c) * ax * az + s * ay, kTol);
    EXPECT_NEAR(m[0][1], (1 - c) * ax * ay + s * az, kTol);
    EXPECT_NEAR(m[1][1], c + (1 - c) * ay * ay, kTol);
    EXPECT_NEAR(m[2][1], (1 - c) * ay * az - s * ax, kTol);
    EXPECT_NEAR(m[0][2], (1 - c) * ax * az - s * ay, kTol);
    EXPECT_NEAR(m[1][2], (1 - c) * ay * az + s * ax, kTol);
    EXPECT_NEAR(m[2][2], c + (1 - c) * az * az, kTol);
}

TEST(WorkedExample, FirstColumnIsImageOfXAxis) {
    const Vec3 a = Vec3(1, 2, 2) / 3.0;
    const double angleRad = kPi / 2;
    const double c = std::cos(angleRad);
    const double s = std::sin(angleRad);
    const double ax = a.x, ay = a.y, az = a.z;
    const Vec3 expected(c + (1 - c) * ax * ax, (1 - c) * ax * ay + s * az, (1 - c) * ax * az - s * ay);
    const Vec3 x(1, 0, 0);
    EXPECT_TRUE(vecNear(rotationMatrix(a, angleRad)[0], expected, kTol));
    EXPECT_TRUE(vecNear(rotateAbout(x, a, angleRad), expected, kTol));
    // a x x = (0, az, -ay), as the storyboard says.
    EXPECT_EQ(glm::cross(a, x), Vec3(0, az, -ay));
}

TEST(WorkedExample, AxisComesFromCheckAxis) {
    const CheckedAxis checked = checkAxis({1, 2, 2}, "axis a");
    const Mat3 m = rotationMatrix(checked.unitAxis, kPi / 2);
    EXPECT_TRUE(matNear(m, closedFormMatrixUnchecked(Vec3(1, 2, 2) / 3.0, kPi / 2), kTol));
}

// ---------------------------------------------------------------------------
// The handout's warning: the closed form with a non-unit axis is not a rotation

TEST(NonUnitAxis, ClosedFormIsNotARotation) {
    const Vec3 axis(1, 2, 2);  // length 3
    for (double angleRad : {kPi / 2, kPi / 3, kPi, 2.0, -1.0}) {
        SCOPED_TRACE("angle " + std::to_string(angleRad));
        const Mat3 m = closedFormMatrixUnchecked(axis, angleRad);
        const Mat3 mtm = glm::transpose(m) * m;
        EXPECT_GT(maxAbsDiff(mtm, Mat3(1.0)), 1.0);  // not orthonormal
        EXPECT_GT(std::abs(glm::determinant(m) - 1.0), 1.0);  // det != 1

        // Not k Q with Q a rotation either: that would need M^T M = k^2 I.
        const double meanDiagonal = (mtm[0][0] + mtm[1][1] + mtm[2][2]) / 3.0;
        EXPECT_GT(maxAbsDiff(mtm, meanDiagonal * Mat3(1.0)), 1.0);

        // It stretches the axis direction and the perpendicular plane by
        // different factors, so lengths change non-uniformly.
        const Vec3 unitAxis = axis / 3.0;
        const Vec3 perp = glm::normalize(glm::cross(axis, Vec3(1, 0, 0)));
        const double stretchAlong = glm::length(m * unitAxis);
        const double stretchAcross = glm::length(m * perp);
        EXPECT_GT(std::abs(stretchAlong - 1.0), 0.5);
        EXPECT_GT(std::abs(stretchAlong - stretchAcross), 0.5);
    }
}

TEST(NonUnitAxis, QuarterTurnScalesAxisByNineAndPlaneByThree) {
    // With |a| = L: M a = (c + (1-c) L^2) a, and in the perpendicular plane
    // |M u| = sqrt(c^2 + s^2 L^2) |u|. At theta = 90 degrees: 9 and 3.
    const Vec3 axis(1, 2, 2);
    const Mat3 m = closedFormMatrixUnchecked(axis, kPi / 2);
    EXPECT_TRUE(vecNear(m * axis, 9.0 * axis, kTol));
    const Vec3 perp = glm::normalize(glm::cross(axis, Vec3(0, 0, 1)));
    EXPECT_NEAR(glm::length(m * perp), 3.0, kTol);
    EXPECT_NEAR(glm::determinant(m), 81.0, 1e-9);
    // The image of the x axis is not even a unit vector.
    EXPECT_GT(std::abs(glm::length(m[0]) - 1.0), 0.5);
}

TEST(NonUnitAxis, NormalizingRestoresTheRotation) {
    const CheckedAxis checked = checkAxis({1, 2, 2});
    const Mat3 m = closedFormMatrixUnchecked(checked.unitAxis, kPi / 2);
    EXPECT_TRUE(matNear(glm::transpose(m) * m, Mat3(1.0), kTol));
    EXPECT_NEAR(glm::determinant(m), 1.0, kTol);
}

// ---------------------------------------------------------------------------
// checkAxis and its messages

// Runs checkAxis expecting InputError; returns the message ("" if it did not throw).
std::string inputErrorMessage(const Vec3& axis, const std::string& what) {
    try {
        checkAxis(axis, what);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "checkAxis" << str(axis) << " did not throw InputError";
    return "";
}

TEST(CheckAxis, ZeroAxisThrows) {
    const std::string message = inputErrorMessage({0, 0, 0}, "axis a");
    EXPECT_NE(message.find("axis a"), std::string::npos) << message;
    EXPECT_NE(message.find("zero"), std::string::npos) << message;
    EXPECT_THROW(checkAxis(Vec3(-0.0, 0.0, -0.0)), InputError);
}

TEST(CheckAxis, NearZeroAxisThrows) {
    for (const Vec3& axis : {Vec3(1e-12, 0, 0), Vec3(0, -6e-13, 8e-13), Vec3(1e-300, 0, 0), Vec3(5e-324, 0, 0)}) {
        const std::string message = inputErrorMessage(axis, "rotation axis");
        EXPECT_NE(message.find("rotation axis"), std::string::npos) << message;
        EXPECT_NE(message.find("zero"), std::string::npos) << message;
    }
    const std::string message = inputErrorMessage({0, -6e-13, 8e-13}, "axis a");
    EXPECT_NE(message.find("length 1e-12"), std::string::npos) << message;
}

TEST(CheckAxis, NonFiniteAxisThrows) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (const Vec3& axis : {Vec3(nan, 0, 1), Vec3(0, 1, inf), Vec3(-inf, 0, 0), Vec3(nan), Vec3(inf, inf, inf)}) {
        const std::string message = inputErrorMessage(axis, "axis a");
        EXPECT_NE(message.find("axis a"), std::string::npos) << message;
        EXPECT_NE(message.find("finite"), std::string::npos) << message;
    }
}

TEST(CheckAxis, DefaultNameIsAxis) {
    try {
        checkAxis(Vec3(0.0));
        FAIL() << "no exception";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("axis", 0), 0u) << e.what();
    }
}

TEST(CheckAxis, NonUnitAxisIsNormalizedAndReported) {
    const CheckedAxis checked = checkAxis({1, 2, 2}, "axis a");
    EXPECT_DOUBLE_EQ(checked.length, 3.0);
    EXPECT_FALSE(checked.wasUnit);
    EXPECT_TRUE(vecNear(checked.unitAxis, Vec3(1, 2, 2) / 3.0, 1e-16));
    EXPECT_NEAR(glm::length(checked.unitAxis), 1.0, 1e-15);
}

TEST(CheckAxis, UnitAxisIsUnchanged) {
    for (const Vec3& axis : {Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(1, 2, 2) / 3.0, Vec3(0.6, 0.0, 0.8)}) {
        const CheckedAxis checked = checkAxis(axis);
        EXPECT_TRUE(checked.wasUnit) << str(axis);
        EXPECT_NEAR(checked.length, 1.0, 1e-15);
        EXPECT_TRUE(vecNear(checked.unitAxis, axis, 1e-15));
    }
}

TEST(CheckAxis, UnitToleranceBoundary) {
    EXPECT_TRUE(checkAxis({1.0 + 0.5 * kUnitTolerance, 0, 0}).wasUnit);
    EXPECT_TRUE(checkAxis({0, 0, 1.0 - 0.5 * kUnitTolerance}).wasUnit);
    EXPECT_FALSE(checkAxis({1.0 + 10 * kUnitTolerance, 0, 0}).wasUnit);
    EXPECT_FALSE(checkAxis({0, 1.0 - 10 * kUnitTolerance, 0}).wasUnit);
}

TEST(CheckAxis, ExtremeButValidLengthsNormalize) {
    // Just above the minimum length, and lengths whose squares would overflow.
    const Vec3 tiny = Vec3(0, 3, 4) * 1e-9;
    EXPECT_TRUE(vecNear(checkAxis(tiny).unitAxis, Vec3(0, 0.6, 0.8), 1e-15));
    EXPECT_NEAR(checkAxis(tiny).length, 5e-9, 1e-23);

    const Vec3 huge = Vec3(3, 0, -4) * 1e300;
    const CheckedAxis checked = checkAxis(huge);
    EXPECT_TRUE(vecNear(checked.unitAxis, Vec3(0.6, 0, -0.8), 1e-15));
    EXPECT_NEAR(checked.length / 5e300, 1.0, 1e-15);

    const double big = std::numeric_limits<double>::max();
    const CheckedAxis biggest = checkAxis({big, big, big});
    EXPECT_TRUE(vecNear(biggest.unitAxis, Vec3(1.0) / std::sqrt(3.0), 1e-15));
    EXPECT_FALSE(biggest.wasUnit);
}

TEST(CheckAxis, RandomAxesNormalizeToUnitWithTheirLength) {
    std::mt19937 rng(7u);
    std::uniform_real_distribution<double> coord(-100.0, 100.0);
    for (int i = 0; i < kSamples; ++i) {
        const Vec3 axis(coord(rng), coord(rng), coord(rng));
        const CheckedAxis checked = checkAxis(axis);
        ASSERT_NEAR(glm::length(checked.unitAxis), 1.0, 1e-15);
        ASSERT_NEAR(checked.length, glm::length(axis), 1e-13 * glm::length(axis));
        ASSERT_TRUE(vecNear(checked.unitAxis * checked.length, axis, 1e-13 * checked.length));
    }
}

TEST(NonUnitAxisWarning, ExactTextForWorkedExample) {
    const CheckedAxis checked = checkAxis({1, 2, 2});
    EXPECT_EQ(nonUnitAxisWarning(checked), "axis has length 3, not 1; normalized to (0.333333, 0.666667, 0.666667)");
}

TEST(NonUnitAxisWarning, NamesTheAxisAndLength) {
    const std::string warning = nonUnitAxisWarning(checkAxis({2, 4, 4}, "axis a"), "axis a");
    EXPECT_NE(warning.find("axis a"), std::string::npos) << warning;
    EXPECT_NE(warning.find("length 6"), std::string::npos) << warning;
    const std::string three = nonUnitAxisWarning(checkAxis({1, 2, 2}), "axis a");
    EXPECT_NE(three.find("length 3"), std::string::npos) << three;
}

TEST(NonUnitAxisWarning, LengthNearOneIsNotPrintedAsOne) {
    // 1 + 1e-7 is outside the tolerance; "length 1, not 1" would be nonsense.
    const CheckedAxis checked = checkAxis({1.0 + 1e-7, 0, 0});
    ASSERT_FALSE(checked.wasUnit);
    const std::string warning = nonUnitAxisWarning(checked);
    EXPECT_EQ(warning.find("length 1,"), std::string::npos) << warning;
    EXPECT_NE(warning.find("length 1.0000001"), std::string::npos) << warning;
}

// ---------------------------------------------------------------------------
// angleBetween

TEST(AngleBetween, SpecialDirections) {
    EXPECT_EQ(angleBetween({1, 2, 3}, {2, 4, 6}), 0.0);
    EXPECT_NEAR(angleBetween({1, 2, 3}, {-2, -4, -6}), kPi, 1e-15);
    EXPECT_NEAR(angleBetween({1, 0, 0}, {0, 5, 0}), kPi / 2, 1e-15);
    EXPECT_NEAR(angleBetween({1, 2, 2}, {2, -2, 1}), kPi / 2, 1e-15);
    EXPECT_NEAR(angleBetween({1, 0, 0}, {1, 1, 0}), kPi / 4, 1e-15);
}

TEST(AngleBetween, AccurateNearParallelAndAntiparallel) {
    // acos(u.v / |u||v|) returns 0 (or pi) here; atan2 keeps full relative precision.
    for (double tiny : {1e-5, 1e-8, 1e-10, 1e-14}) {
        EXPECT_NEAR(angleBetween({1, 0, 0}, {1, tiny, 0}), tiny, 1e-6 * tiny);
        EXPECT_NEAR(angleBetween({0, 0, 3}, {3 * tiny, 0, 3}), tiny, 1e-6 * tiny);
        EXPECT_NEAR(angleBetween({1, 0, 0}, {-1, tiny, 0}), kPi - tiny, 1e-15);
    }
}

TEST(AngleBetween, KnownAnglesAcrossTheRange) {
    for (int i = 0; i <= 1000; ++i) {
        const double t = kPi * i / 1000.0;
        ASSERT_NEAR(angleBetween({2, 0, 0}, {std::cos(t), std::sin(t), 0}), t, 1e-15) << t;
    }
}

TEST(AngleBetween, SymmetricScaleInvariantAndInRange) {
    std::mt19937 rng(11u);
    std::uniform_real_distribution<double> coord(-10.0, 10.0);
    std::uniform_real_distribution<double> scale(1e-3, 1e3);
    for (int i = 0; i < kSamples; ++i) {
        const Vec3 u(coord(rng), coord(rng), coord(rng));
        const Vec3 v(coord(rng), coord(rng), coord(rng));
        const double angle = angleBetween(u, v);
        ASSERT_GE(angle, 0.0);
        ASSERT_LE(angle, kPi);
        ASSERT_EQ(angleBetween(v, u), angle);
        ASSERT_NEAR(angleBetween(scale(rng) * u, scale(rng) * v), angle, 1e-14);
        ASSERT_NEAR(angleBetween(-u, v), kPi - angle, 1e-14);
    }
}

}  // namespace
}  // namespace cgem::math
