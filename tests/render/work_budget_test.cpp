// The work budget: what a frame will cost, worked out before anything is
// built, against the limits scenes/README.md documents.
#include "render/work_budget.hpp"
#include "core/error.hpp"
#include "core/limits.hpp"
#include "gl/renderer.hpp"
#include "render/mesh_builder.hpp"
#include "scene/evaluate.hpp"
#include "scene/load_yaml.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>

using namespace cgem;
using render::MeshBuilder;
using render::WorkLimits;

namespace {

const text::Typesetter& typesetter() {
    static const text::Typesetter t(text::Typesetter::defaultFonts());
    return t;
}

// The message checkFrameBudget gives for the scene's frame at t, or "".
std::string budgetError(const std::string& yaml, render::RenderSettings rs = {320, 180, 4}, double t = 0) {
    const scene::Scene sc = scene::loadSceneString(yaml, "budget.yaml", [](const std::string&) {});
    const DrawList frame = scene::evaluate(sc, t, [](const std::string&) {});
    try {
        render::checkFrameBudget(frame, rs, &typesetter());
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

// ---- pieces of one shape ----------------------------------------------------

TEST(WorkBudget, AnArcOfMoreTurnsThanTheLimitIsRefusedAtItsObject) {
    const std::string what =
        budgetError("objects:\n  - point: {at: [0, 0, 0]}\n  - arc: {axis: [0, 0, 1], start: [1, 0, 0], angle: 1e7}\n");
    EXPECT_EQ(what.rfind("budget.yaml:3:5: error: the arc's angle of 1e+07 rad needs 286478898 segments", 0), 0u)
        << what;
    EXPECT_TRUE(contains(what, "the limit is 16384 per arc or cone")) << what;
}

TEST(WorkBudget, SegmentLimitIsExactlyWhereTheMeshBuilderWouldClip) {
    // 16384 segments at 180 a turn is 91.02 turns: just inside, then just over.
    const double inside = 16384.0 / 180.0 * 2 * kPi;
    auto scene = [](double angle) {
        std::ostringstream s;
        s.precision(17);
        s << "objects:\n  - cone: {axis: [0, 0, 1], edge: [1, 0, 1], angle: " << angle << "}\n";
        return s.str();
    };
    EXPECT_EQ(budgetError(scene(inside * (1 - 1e-9))), "");
    EXPECT_TRUE(contains(budgetError(scene(inside * (1 + 1e-6))), "the cone's angle"))
        << budgetError(scene(inside * 1.01));
    EXPECT_EQ(MeshBuilder::sweepSegments(inside * (1 - 1e-9)), WorkLimits::kSegmentsPerSweep);
    EXPECT_EQ(MeshBuilder::kMaxPieces, WorkLimits::kSegmentsPerSweep);
}

TEST(WorkBudget, ATinyDashIsRefusedNamingTheLine) {
    const std::string what =
        budgetError("objects:\n  - line: {from: [0, 0, 0], to: [1, 0, 0], dashed: true, dash: 1e-9}\n");
    EXPECT_EQ(what.rfind("budget.yaml:2:5: error: the line's dash of 1e-09 on a line 1 long makes 500000000 dashes", 0),
              0u)
        << what;
    EXPECT_EQ(budgetError("objects:\n  - line: {from: [0, 0, 0], to: [1, 0, 0], dashed: true, dash: 0.001}\n"), "");
}

TEST(WorkBudget, ALineOfExactlyTheDashLimitPassesOneDashMoreIsRefused) {
    // (length / dash + 1) / 2 dashes: 32767 dash lengths make 16384, 32769 make 16385.
    auto scene = [](int length) {
        return "objects:\n  - line: {from: [0, 0, 0], to: [" + std::to_string(length) +
               ", 0, 0], dashed: true, dash: 1}\n";
    };
    SegmentPrim at{}, over{};
    at.to = {32767, 0, 0}, over.to = {32769, 0, 0};
    at.dashLength = over.dashLength = 1;
    ASSERT_EQ(MeshBuilder::dashCount(at), WorkLimits::kDashesPerLine);
    ASSERT_EQ(MeshBuilder::dashCount(over), WorkLimits::kDashesPerLine + 1);
    EXPECT_EQ(budgetError(scene(32767)), "");
    EXPECT_EQ(budgetError(scene(32769)),
              "budget.yaml:2:5: error: the line's dash of 1 on a line 32769 long makes 16385 dashes; "
              "the limit is 16384 per line (make `dash` longer)");
}

TEST(WorkBudget, ManyLargeArcsTogetherPassTheTriangleLimit) {
    // Each is within its own limit; twenty of them are not, and the message
    // points at the one with the largest share.
    std::string yaml = "objects:\n";
    for (int i = 0; i < 20; ++i)
        yaml += "  - arc: {axis: [0, 0, 1], start: [1, 0, 0], angle: " + std::to_string((50 + i) * 360) + "deg}\n";
    const std::string what = budgetError(yaml);
    EXPECT_EQ(what.rfind("budget.yaml:21:5: error: the frame's shapes need ", 0), 0u) << what;
    EXPECT_TRUE(contains(what, "the limit is 2097152 per frame")) << what;
    EXPECT_EQ(budgetError("objects:\n  - arc: {axis: [0, 0, 1], start: [1, 0, 0], angle: 32400deg}\n"), "");
}

// ---- text -------------------------------------------------------------------

TEST(WorkBudget, AHugeLabelIsRefusedBeforeAnyGlyphIsRasterized) {
    const std::string what = budgetError("objects:\n  - label: {at: [0, 0, 0], text: v, size: 1e6}\n");
    EXPECT_EQ(what.rfind("budget.yaml:2:5: error: the text at `size` 1e+06", 0), 0u) << what;
    EXPECT_TRUE(contains(what, "the limit is 67108864 per frame")) << what;
    EXPECT_EQ(budgetError("objects:\n  - label: {at: [0, 0, 0], text: v, size: 200}\n"), "");
}

TEST(WorkBudget, TextLimitsScaleWithTheFrame) {
    // The same text is fine at 720 rows and too much at 16384 (sizes are pixels at 720 rows).
    const std::string yaml =
        "objects:\n  - text: {position: [10, 10], text: \"" + std::string(400, 'W') + "\", size: 60}\n";
    EXPECT_EQ(budgetError(yaml, {1280, 720, 1}), "");
    const std::string what = budgetError(yaml, {1024, 16384, 1});
    EXPECT_TRUE(contains(what, "budget.yaml:2:5: error: the text at `size` 60")) << what;
}

TEST(WorkBudget, MatrixEntriesCountAsText) {
    const std::string yaml = "objects:\n  - matrix: {value: {rotation: {axis: [0, 0, 1], angle: 30deg}}, size: 9000}\n";
    EXPECT_TRUE(contains(budgetError(yaml), "budget.yaml:2:5: error: the text at `size` 9000")) << budgetError(yaml);
    EXPECT_EQ(budgetError("objects:\n  - matrix: {value: {rotation: {axis: [0, 0, 1], angle: 30deg}}}\n"), "");
}

// ---- buffers ------------------------------------------------------------------

TEST(WorkBudget, FrameBuffersOverTwoGibibytesAreRefusedWithTheFix) {
    try {
        render::checkBufferBudget({8000, 16384, 1});
        ADD_FAILURE() << "8000x16384 should be over the buffer limit";
    } catch (const InputError& e) {
        EXPECT_TRUE(contains(e.what(), "needs 3000 MiB of frame buffers; the limit is 2048 MiB")) << e.what();
        EXPECT_TRUE(contains(e.what(), "--samples")) << e.what();
    }
    EXPECT_NO_THROW(render::checkBufferBudget({7680, 4320, 4}));  // 8K UHD with 4x MSAA fits
    EXPECT_THROW(render::checkBufferBudget({7680, 4320, 16}), InputError);
}

// ---- the triangle counts the budget uses are what the mesh builder makes ----

TEST(WorkBudget, MaxTrianglesIsExactForEveryKindOfPrimitive) {
    const Material m{};
    const std::vector<Primitive> prims = {
        ArrowPrim{{0, 0, 0}, {1, 2, 0}, 0.02, m},
        SegmentPrim{{0, 0, 0}, {1, 0, 0}, 0.01, 0.0, m},
        SegmentPrim{{0, 0, 0}, {1, 0, 0}, 0.01, 0.07, m},
        ConeSurfacePrim{{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, 2.5, m, {}},
        ArcPrim{{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, -7.0, 0.01, m, {}},
        DiskPrim{{0, 0, 0}, {0, 0, 1}, 1.0, m, {}},
        PointPrim{{0, 0, 0}, 0.04, m},
        BoxPrim{{0, 0, 0}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, m},
        PlanePrim{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, m},
    };
    for (const Primitive& p : prims) {
        MeshBuilder mesh;
        std::visit([&](const auto& q) { mesh.add(q); }, p);
        EXPECT_EQ(mesh.vertices().size(), 3 * MeshBuilder::maxTriangles(p)) << "primitive kind " << p.index();
    }
    // Degenerate shapes make fewer, never more.
    for (const Primitive& p : {Primitive(ArrowPrim{{0, 0, 0}, {0, 0, 0}, 0.02, m}),
                               Primitive(BoxPrim{{0, 0, 0}, {{1, 0, 0}, {2, 0, 0}, {0, 0, 1}}, m})}) {
        MeshBuilder mesh;
        std::visit([&](const auto& q) { mesh.add(q); }, p);
        EXPECT_LE(mesh.vertices().size(), 3 * MeshBuilder::maxTriangles(p));
    }
}

// ---- the renderer holds every frame to the budget ---------------------------

TEST(WorkBudget, RendererRefusesAnOverBudgetFrameBeforeDrawing) {
    auto context = gl::createOffscreenContext();
    gl::Renderer renderer(*context, {64, 36, 1}, &typesetter());
    DrawList frame;
    frame.primitives.push_back(ArcPrim{{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, 1e7, 0.01, {}, {}});
    frame.drawnBy.push_back({"scene.yaml:4:5", 1, 0, 0, 0});
    try {
        renderer.render(frame);
        ADD_FAILURE() << "an arc of 1e7 rad should be over budget";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("scene.yaml:4:5: error: the arc's angle", 0), 0u) << e.what();
    }
    EXPECT_THROW(gl::Renderer(*context, {8000, 16384, 1}, nullptr), InputError);
}

// ---- scenes/README.md states the limits the code has ------------------------

TEST(WorkBudget, TheReadmesLimitsTableMatchesTheConstants) {
    std::ifstream in(std::string(CGEM_SOURCE_DIR) + "/scenes/README.md");
    std::map<std::string, double> table;  // first words of a row -> its first number
    const std::regex row(R"(^\| ([^|]+?) \| ([0-9]+)[^|]*\|$)");
    std::string line;
    while (std::getline(in, line)) {
        std::smatch m;
        if (std::regex_match(line, m, row)) table[m[1].str().substr(0, 24)] = std::stod(m[2].str());
    }
    auto limit = [&](const std::string& start) {
        for (const auto& [k, v] : table)
            if (k.rfind(start, 0) == 0) return v;
        ADD_FAILURE() << "README's limits table has no row starting '" << start << "'";
        return -1.0;
    };
    EXPECT_EQ(limit("scene file"), kMaxSceneFileBytes);
    EXPECT_EQ(limit("YAML nodes"), kMaxSceneNodes);
    EXPECT_EQ(limit("frame side"), kMaxFrameSide);
    EXPECT_EQ(limit("frames per second"), kMaxFps);
    EXPECT_EQ(limit("duration"), kMaxDurationSec);
    EXPECT_EQ(limit("shapes and texts drawn"), kMaxDrawnItemsPerFrame);
    EXPECT_EQ(limit("segments of one"), WorkLimits::kSegmentsPerSweep);
    EXPECT_EQ(limit("dashes of one"), WorkLimits::kDashesPerLine);
    EXPECT_EQ(limit("triangles in one frame"), WorkLimits::kTrianglesPerFrame);
    EXPECT_EQ(limit("text bitmaps in one fram"), WorkLimits::kTextPixelsPerFrame);
    EXPECT_EQ(limit("halo work in one frame"), WorkLimits::kHaloWorkPerFrame);
    EXPECT_EQ(limit("frame buffers"), WorkLimits::kFrameBufferBytes);
    EXPECT_EQ(limit("pixels of one render"), WorkLimits::kPixelsPerRender);
    EXPECT_EQ(limit("one caption's text"), kMaxCaptionBytes);
}

// One render's pixels summed: at the limit it passes, past it the message
// gives the numbers and the way out (the reliability issue's scene: 9440²
// at 240 fps for an hour passed check, 864,000 frames).
TEST(WorkBudget, TheTotalWorkOfARenderIsBounded) {
    EXPECT_NO_THROW(render::checkTotalWork(3840, 2160, 60 * 3600));
    EXPECT_NO_THROW(render::checkTotalWork(1000, 1000, 2000000));  // exactly 2e12
    try {
        render::checkTotalWork(9440, 9440, 864000);
        ADD_FAILURE() << "days of work passed";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("864000 frames of 9440x9440 are 7.7e+13 pixels to draw and encode; one "
                                             "render may have at most 2e+12"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_THROW(render::checkTotalWork(1000, 1000, 2000001), InputError);
}
