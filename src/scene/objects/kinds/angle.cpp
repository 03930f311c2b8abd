// angle: a curved arrow marking an angle: a turn about an axis (like θ) or the
// angle between two vectors (like φ between a and v).
#include "math/rotation.hpp"
#include "scene/objects/build.hpp"

#include <algorithm>
#include <cmath>

namespace cgem::scene {
namespace {

KindSpec kind("angle",
              "a curved arrow: a turn by `angle` about `axis` starting towards `start` (like θ; head on by "
              "default), or the angle between `from` and `to` (like φ; no head by default)");
const auto center = kind.vector("center", glm::dvec3(0), "", "the vertex of the angle");
const auto axis = kind.axis("axis", false, "turn form: the axis of the turn (unit)");
const auto start = kind.optionalVector("start", "turn form: where the turn starts");
const auto angle = kind.number("angle", 0, "", "turn form: how far it turns (required in that form)");
const auto from = kind.optionalVector("from", "between form: the first vector");
const auto to = kind.optionalVector("to", "between form: the second vector");
const auto radius = kind.number("radius", 0.5, "0.5", "the arc's radius");
const auto tube = kind.number("tube", 0.01, "0.01", "the arc's thickness");
const auto head = kind.boolean("head", false, "an arrowhead at the end (default: on for a turn, off between)");
const auto decimals = kind.count("decimals", 3, 0, 12, "decimals of live numbers in the label");
const auto label = kind.text("label", false, "text outside the arc's middle", decimals);
const auto labelSize = kind.number("label_size", 28, "28", "label size, pixels at 720 rows");
const auto offset = kind.screenPoint("offset", {0, 0}, "[0, 0]", "moves the label: [dx, dy] pixels at 720 rows");

void build(const Props& p, Builder& b) {
    const glm::dvec3 c = p[center];
    const double r = p[radius];
    const double t = p[tube];
    const Material m = p.material();
    glm::dvec3 turnAxis, radial;
    double sweep;
    bool withHead;
    if (p.has(axis)) {
        turnAxis = p[axis];
        const glm::dvec3 s = math::perpendicularPart(p[start], turnAxis);
        if (glm::length(s) < 1e-12) p.fail(p.where(start), "the angle's start is parallel to its axis");
        radial = r * glm::normalize(s);
        sweep = p[angle];
        withHead = p.has(head) ? p[head] : true;
    } else {
        const glm::dvec3 u = p[from], w = p[to];
        const glm::dvec3 n = glm::cross(u, w);
        if (glm::length(u) < 1e-12 || glm::length(w) < 1e-12 ||
            glm::length(n) < 1e-12 * glm::length(u) * glm::length(w))
            p.fail("the angle between parallel or zero vectors has no plane to draw in");
        turnAxis = glm::normalize(n);
        radial = r * glm::normalize(u);
        sweep = math::angleBetween(u, w);
        withHead = p.has(head) && p[head];
    }
    if (std::abs(sweep) < 1e-9) return;
    const glm::dvec3 end = math::rotateAbout(radial, turnAxis, sweep);
    double arcSweep = sweep;
    if (withHead) {
        // The head takes the arc's last stretch, pointing along the turn.
        const double headLen = std::min(0.45 * std::abs(sweep) * r, 9.0 * t);
        const double headAngle = headLen / r * (sweep > 0 ? 1 : -1);
        arcSweep = sweep - headAngle;
        const glm::dvec3 headBase = c + math::rotateAbout(radial, turnAxis, arcSweep);
        b.out.primitives.push_back(ArrowPrim{headBase - (c + end - headBase) * 1e-3, c + end, t * 1.1, m});
    }
    b.out.primitives.push_back(ArcPrim{c, turnAxis, radial, arcSweep, t, m, {}});
    if (p.has(label)) {
        // Centred on a point outside the arc's middle, in 3D: pushing outward on
        // the screen would slide along the arc when the circle is seen at a slant.
        const glm::dvec3 outside = c + 1.45 * math::rotateAbout(radial, turnAxis, sweep / 2);
        b.out.labels.push_back(LabelPrim{p[label], outside, outside, p[offset], p[labelSize], m, !p.has(offset)});
    }
}

// Exactly one complete form, and nothing of the other.
void check(const KindCheck& c) {
    const bool anyTurn = c.given(axis) || c.given(start) || c.given(angle);
    const bool anyBetween = c.given(from) || c.given(to);
    const bool turn = c.given(axis) && c.given(start) && c.given(angle) && !anyBetween;
    const bool between = c.given(from) && c.given(to) && !anyTurn;
    if (turn == between)
        c.error(
            "angle takes either axis, start and angle (a turn about an axis) or from and to (the angle between two "
            "vectors)");
}

const bool stepsSet = (kind.check = check, kind.build = build, true);

}  // namespace

const KindSpec& kind_angle() { return kind; }

}  // namespace cgem::scene
