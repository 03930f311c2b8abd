// copy: an object or group drawn again under a matrix and a shift, checked
// against the map applied by hand (GLM) to what the original draws.
#include "scene_test_support.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace cgem::scene {
namespace {

const char* kScene = R"(
settings: {duration: 2}
values:
  n: {normalize: [1, -1, 0]}
  F: {reflection: {normal: n}}
  theta: {track: [[0, 0], [2, 90deg]]}
  R: {rotation: {axis: z, angle: theta}}
objects:
  - group:
      id: shape
      objects:
        - arrow: {from: [1, 0, 0], to: [1.5, 0.2, 0.8], color: red, label: "**u**"}
        - box: {origin: [0.2, 0.1, 0], edges: [[1, 0, 0], [0, 0.6, 0], [0, 0, 0.4]], opacity: 0.5}
        - arc: {center: [0, 0, 1], axis: z, start: [0.5, 0, 0], angle: 270deg}
  - copy: {of: shape, transform: F, labels: true}
  - copy: {of: shape, transform: R, shift: [0, 0, 1.5], opacity: 0.5}
)";

template <class P>
std::vector<P> all(const DrawList& d) {
    std::vector<P> out;
    for (const Primitive& p : d.primitives)
        if (const P* q = std::get_if<P>(&p)) out.push_back(*q);
    return out;
}

TEST(Copy, AReflectionMapsEveryPointOfTheGroupAndKeepsItsLabelsOnRequest) {
    WarningLog log;
    const Scene s = test::load(kScene, log);
    const DrawList d = evaluate(s, 1.0, log.sink());
    const glm::dvec3 n = glm::normalize(glm::dvec3(1, -1, 0));
    const glm::dmat3 F = glm::dmat3(1.0) - 2.0 * glm::outerProduct(n, n);
    const auto arrows = all<ArrowPrim>(d);
    ASSERT_EQ(arrows.size(), 3u);  // the original and two copies
    EXPECT_TRUE(test::near(arrows[1].from, F * arrows[0].from, 1e-12));
    EXPECT_TRUE(test::near(arrows[1].to, F * arrows[0].to, 1e-12));
    EXPECT_EQ(arrows[1].shaftRadius, arrows[0].shaftRadius);  // sizes stay
    const auto boxes = all<BoxPrim>(d);
    ASSERT_EQ(boxes.size(), 3u);
    EXPECT_TRUE(test::near(boxes[1].origin, F * boxes[0].origin, 1e-12));
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(test::near(boxes[1].edges[i], F * boxes[0].edges[i], 1e-12));
    // The mirror image turns the other way: its edges' triple product changes sign.
    const auto triple = [](const BoxPrim& b) { return glm::dot(b.edges[0], glm::cross(b.edges[1], b.edges[2])); };
    EXPECT_GT(triple(boxes[0]), 0);
    EXPECT_LT(triple(boxes[1]), 0);
    // An arc keeps its form and carries the map to the tessellator.
    const auto arcs = all<ArcPrim>(d);
    ASSERT_EQ(arcs.size(), 3u);
    EXPECT_TRUE(arcs[0].placement.isIdentity());
    for (int c = 0; c < 3; ++c) EXPECT_TRUE(test::near(arcs[1].placement.linear[c], F[c], 1e-12));
    // labels: true copies the label to the mapped tip; the other copy has none.
    ASSERT_EQ(d.labels.size(), 2u);
    EXPECT_TRUE(test::near(d.labels[1].anchor, F * d.labels[0].anchor, 1e-12));
    EXPECT_EQ(d.labels[1].markup, "**u**");
}

TEST(Copy, ARotationFollowsItsAngleAndTheShiftAndOpacityApply) {
    WarningLog log;
    const Scene s = test::load(kScene, log);
    for (double t : {0.0, 1.0, 2.0}) {
        const DrawList d = evaluate(s, t, log.sink());
        const double theta = evaluateValues(s, t, log.sink()).at("theta").scalar;
        const glm::dmat3 R(glm::rotate(glm::dmat4(1.0), theta, glm::dvec3(0, 0, 1)));
        const auto arrows = all<ArrowPrim>(d);
        ASSERT_EQ(arrows.size(), 3u);
        EXPECT_TRUE(test::near(arrows[2].to, R * arrows[0].to + glm::dvec3(0, 0, 1.5), 1e-12)) << "t=" << t;
        EXPECT_DOUBLE_EQ(arrows[2].material.opacity, 0.5 * arrows[0].material.opacity);
        const auto boxes = all<BoxPrim>(d);
        EXPECT_DOUBLE_EQ(boxes[2].material.opacity, 0.5 * boxes[0].material.opacity);
        const auto arcs = all<ArcPrim>(d);
        EXPECT_TRUE(test::near(arcs[2].placement.shift, glm::dvec3(0, 0, 1.5), 1e-12));
    }
}

TEST(Copy, BadReferencesAreErrors) {
    EXPECT_TRUE(
        test::hasError(test::loadError("objects:\n  - copy: {of: nothing}\n"), "2:16", {"no object has that id"}));
    EXPECT_TRUE(
        test::hasError(test::loadError("objects:\n  - copy: {id: c, of: c}\n"), "2:23", {"cannot copy itself"}));
    EXPECT_TRUE(test::hasError(test::loadError("objects:\n  - copy: {transform: identity}\n"), "2:5", {"needs 'of'"}));
    // A copy inside the group it copies would never end.
    const std::string inside =
        test::loadError("objects:\n  - group: {id: g, objects: [{point: {at: [0, 0, 0]}}, {copy: {of: g}}]}\n");
    EXPECT_TRUE(test::hasError(inside, "2:68", {"copy of 'g' would draw itself"})) << inside;
}

}  // namespace
}  // namespace cgem::scene
