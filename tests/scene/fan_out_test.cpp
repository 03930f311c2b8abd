// A few lines of YAML must not stand for billions of anything: aliases that
// multiply, and copies of groups that hold copies, are stopped at their limit
// with a message at the place that multiplies, quickly and in little memory.
#include "core/limits.hpp"
#include "scene_test_support.hpp"

namespace cgem::scene {
namespace {

using test::load;
using test::loadError;

// Six levels of an anchor used sixteen times: 16^6 nodes from 700 bytes.
std::string aliasBomb(int levels) {
    std::string yaml = "values:\n  b0: &b0 [1, 1, 1]\n";
    for (int i = 1; i <= levels; ++i) {
        yaml += "  b" + std::to_string(i) + ": &b" + std::to_string(i) + " {add: [";
        for (int k = 0; k < 16; ++k) yaml += (k ? ", *b" : "*b") + std::to_string(i - 1);
        yaml += "]}\n";
    }
    return yaml + "objects:\n  - arrow: {to: b" + std::to_string(levels) + "}\n";
}

TEST(FanOut, AliasesThatMultiplyPastTheNodeLimitAreAnError) {
    const std::string what = loadError(aliasBomb(6));
    EXPECT_EQ(what.rfind("test.yaml:", 0), 0u) << what;
    EXPECT_NE(what.find("more than 1048576 YAML nodes once its aliases (*name) are expanded"), std::string::npos)
        << what;
}

TEST(FanOut, AliasesWithinTheNodeLimitLoadAndEvaluate) {
    // 16^3 = 4096 copies of [1, 1, 1] added up.
    WarningLog log;
    const Scene sc = load(aliasBomb(3), log);
    const DrawList frame = evaluate(sc, 0, log.sink());
    ASSERT_EQ(frame.primitives.size(), 1u);
    EXPECT_EQ(std::get<ArrowPrim>(frame.primitives[0]).to, glm::dvec3(4096, 4096, 4096));
}

// Group g(i) holds `copies` copies of g(i-1): copies^levels arrows.
std::string copyBomb(int levels, int copies) {
    std::string yaml = "objects:\n  - group: {id: g0, objects: [{arrow: {to: [1, 0, 0]}}]}\n";
    for (int i = 1; i <= levels; ++i) {
        yaml += "  - group: {id: g" + std::to_string(i) + ", objects: [";
        for (int k = 0; k < copies; ++k)
            yaml += std::string(k ? ", " : "") + "{copy: {of: g" + std::to_string(i - 1) + ", shift: [0, 0, " +
                    std::to_string(k) + "]}}";
        yaml += "]}\n";
    }
    return yaml;
}

TEST(FanOut, CopiesOfCopiesPastTheItemLimitAreAnErrorAtTheCopy) {
    // 16^8 arrows asked for; loading evaluates the first frame and stops at the limit.
    const std::string what = loadError(copyBomb(8, 16));
    EXPECT_EQ(what.rfind("test.yaml:6:", 0), 0u) << what;  // a copy in g5, the first group past the limit
    EXPECT_NE(what.find(": error: copy makes the frame draw more than 262144 shapes and texts"), std::string::npos)
        << what;
    EXPECT_NE(what.find("(at t = 0 s)"), std::string::npos) << what;
}

TEST(FanOut, CopiesWithinTheLimitDrawEveryArrow) {
    WarningLog log;
    const Scene sc = load(copyBomb(3, 4), log);
    const DrawList frame = evaluate(sc, 0, log.sink());
    // g0 draws 1, g1 4, g2 16, g3 64: every group is drawn where it is listed.
    EXPECT_EQ(frame.primitives.size(), 1u + 4 + 16 + 64);
}

TEST(FanOut, EachShapeIsAttributedToTheInnermostObjectThatDrewIt) {
    WarningLog log;
    const Scene sc = load(
        "objects:\n"
        "  - group:\n"
        "      id: g\n"
        "      objects:\n"
        "        - arrow: {to: [1, 0, 0]}\n"
        "        - label: {at: [1, 0, 0], text: v}\n"
        "  - copy: {of: g, shift: [0, 1, 0], labels: true}\n",
        log);
    const DrawList frame = evaluate(sc, 0, log.sink());
    ASSERT_EQ(frame.primitives.size(), 2u);
    EXPECT_EQ(frame.whereDrawn(DrawnItem::Primitive, 0), "test.yaml:5:11");
    EXPECT_EQ(frame.whereDrawn(DrawnItem::Label, 0), "test.yaml:6:11");
    EXPECT_EQ(frame.whereDrawn(DrawnItem::Primitive, 1), "test.yaml:7:5");  // the copy's image is the copy's
    EXPECT_EQ(frame.whereDrawn(DrawnItem::Label, 1), "test.yaml:7:5");
    EXPECT_EQ(frame.whereDrawn(DrawnItem::Primitive, 2), "");
}

// whereEach, the one-pass form placement uses, agrees with whereDrawn for
// every item, past the end included.
TEST(DrawnBy, WhereEachAgreesWithWhereDrawnForEveryItem) {
    DrawList f;
    f.drawnBy = {{"a:1:1", 2, 1, 0, 0}, {"b:2:1", 2, 3, 1, 0}, {"c:3:1", 5, 3, 1, 1}};
    for (DrawnItem item : {DrawnItem::Primitive, DrawnItem::Label, DrawnItem::Text, DrawnItem::Matrix}) {
        const std::vector<std::string> each = f.whereEach(item, 7);
        ASSERT_EQ(each.size(), 7u);
        for (std::size_t i = 0; i < each.size(); ++i) EXPECT_EQ(each[i], f.whereDrawn(item, i)) << i;
    }
}

}  // namespace
}  // namespace cgem::scene

namespace cgem::scene {
namespace {

TEST(Nesting, YamlNestedTooDeepSaysSoAtItsPosition) {
    const std::string what = test::loadError("values:\n  x: " + std::string(600, '[') + std::string(600, ']') + "\n");
    EXPECT_EQ(what.rfind("test.yaml:2:", 0), 0u) << what;
    EXPECT_NE(what.find("levels deep here, more than the reader allows"), std::string::npos) << what;
    EXPECT_EQ(what.find("bad file"), std::string::npos) << what;
}

}  // namespace
}  // namespace cgem::scene
