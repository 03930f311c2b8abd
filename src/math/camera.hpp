#pragma once
// Camera transforms (double precision, GLM conventions: column vectors, a
// right-handed view space looking down -z).
#include <glm/glm.hpp>

namespace cgem::math {

// viewFromWorld for a camera at eye looking at target. upHint need not be
// perpendicular to the view direction; when it is (nearly) parallel to it, as
// when looking straight down an axis that is "up", a fallback up vector is
// chosen deterministically instead of dividing by zero.
glm::dmat4 lookAtGuarded(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& upHint);

// The unit vector that lookAtGuarded actually uses as "up" (in world space).
glm::dvec3 guardedUp(const glm::dvec3& forward, const glm::dvec3& upHint);

}  // namespace cgem::math

#include <glm/gtc/quaternion.hpp>

#include <optional>

namespace cgem::math {

// A camera orientation as an orthonormal right-handed frame in world space:
// `back` points from the target to the eye (the view direction is -back).
struct ViewFrame {
    glm::dvec3 right{1, 0, 0};
    glm::dvec3 up{0, 0, 1};
    glm::dvec3 back{0, -1, 0};
};

// Orbiting about a target with z up: azimuth from +x towards +y, elevation
// above the xy plane. At elevation +-90 deg the frame keeps the azimuth's
// heading instead of becoming undefined.
ViewFrame orbitFrame(double azimuthRad, double elevationRad);

// Orbiting about a target with any unit axis as "up" (e.g. a rotation axis).
// Azimuth 0 is the direction of reference's part perpendicular to unitPole;
// azimuth turns right-handedly about unitPole; elevation is the angle above
// the plane perpendicular to unitPole (positive towards +unitPole). Right is
// perpendicular to the pole (no roll), also at elevation +-90 deg, and
// with unitPole = z, reference = x this is exactly orbitFrame. If reference
// is zero or within ~1e-9 rad of the pole's line, azimuth 0 is the world x
// axis's perpendicular part instead, or the y axis's when |unitPole.x| > 0.9.
// Lengths of reference do not matter; unitPole must be unit (see checkAxis).
ViewFrame orbitFrameAbout(const glm::dvec3& unitPole, const glm::dvec3& reference, double azimuthRad,
                          double elevationRad);

// Looking straight down unitAxis, with the axis pointing at the viewer
// (back = unitAxis) and rightHint's part perpendicular to the axis pointing
// right. When rightHint is (nearly) parallel to the axis, a right vector is
// chosen deterministically.
ViewFrame lookAlongFrame(const glm::dvec3& unitAxis, const glm::dvec3& rightHint);

// A camera placed by eye and target: its frame and its distance |eye - target|.
struct LookAt {
    ViewFrame frame;
    double distance = 0;
};

// The frame every renderer's lookAt uses: back = (eye - target) / |eye - target|,
// up = upHint's part perpendicular to the view direction (normalized), right =
// up x back. When upHint is zero or (nearly) parallel to the view direction, up
// falls back exactly as in lookAtGuarded (guardedUp), so the frame's rows are
// lookAtGuarded's rotation. std::nullopt when eye == target or eye - target is
// not finite: the caller reports that. Accurate for tiny and huge separations.
std::optional<LookAt> lookAtFrame(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& upHint);

// Below this angle (radians, as sin) between back and up, levelFrame has no
// horizon to level to and keeps the fallback right vector.
inline constexpr double kLevelParallelTolerance = 1e-6;

// The frame looking along -unitBack with no roll about unitUp: back = unitBack
// (exactly), right = normalize(unitUp x unitBack), so right . unitUp = 0 and
// up . unitUp > 0 (upright). Used after a slerp so camera moves keep the
// horizon level. When unitBack is within kLevelParallelTolerance of +-unitUp,
// right is fallbackRight's part perpendicular to unitBack (normalized), as in
// lookAlongFrame(unitBack, fallbackRight), which also covers a fallbackRight
// along unitBack. Both vectors must be unit.
ViewFrame levelFrame(const glm::dvec3& unitBack, const glm::dvec3& unitUp, const glm::dvec3& fallbackRight);

// levelFrame(frame.back, unitUp, frame.right): a frame with its roll removed.
ViewFrame levelFrame(const ViewFrame& frame, const glm::dvec3& unitUp);

glm::dquat orientationOf(const ViewFrame& frame);
ViewFrame frameOf(const glm::dquat& orientation);

// Below this |dot(from, to)| (of the normalized quaternions), two orientations
// count as a half turn apart and slerpShortest's tie rule decides the way round.
inline constexpr double kHalfTurnTieTolerance = 1e-9;

// Spherical interpolation between two orientations, u in [0, 1] (u = 0 gives
// from, u = 1 gives to or -to, the same orientation), at constant angular speed
// about one world axis. Of the two ways round it takes the shorter, i.e. the
// nearer of to and -to by the sign of dot(from, to).
// Tie rule, when the two are a half turn apart (|dot| < kHalfTurnTieTolerance,
// so rounding noise would pick the way): let n be the unit axis of the turn,
// expressed in the world frame (to = r from, r = rotation by ~180 deg about n).
// The turn goes right-handedly about the n that has n.z > 0; if |n.z| <= 1e-9,
// the one with n.y > 0; if |n.y| <= 1e-9 too, the one with n.x > 0. E.g. an
// orbit from azimuth 0 to azimuth 180 deg about +z passes azimuth +90 deg, and
// so does one from 180 deg back to 0 via 270 deg: half turns about a vertical
// axis always go counterclockwise seen from above.
glm::dquat slerpShortest(const glm::dquat& from, const glm::dquat& to, double u);

}  // namespace cgem::math
