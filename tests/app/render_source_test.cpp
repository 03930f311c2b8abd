// What a part's tag says its frames are of: the same for the same scene and
// options (whatever the scene's comments or outputs), and different when
// anything that changes a frame or a packet does.
#include "app/render_source.hpp"
#include "scene/load_yaml.hpp"

#include <gtest/gtest.h>

#include <set>

using namespace cgem;

namespace {

const char* kScene = R"(cgem: 1
settings: {size: [64, 48], fps: 10, duration: 0.5}
values:
  a: {normalize: [1, 2, 2]}
  theta: {track: [[0, 0], [0.5, 90deg]]}
objects:
  - arrow: {to: a, color: red}
)";

scene::Settings settingsOf(const std::string& text) {
    return scene::loadSceneString(text, "part.yaml", [](const std::string&) {}).settings;
}

std::string idOf(const std::string& text, const app::FrameOptions& fo = {}) {
    scene::Settings s = settingsOf(text);
    app::applyFrameOptions(fo, s);
    return app::renderSourceId(text, s, fo);
}

TEST(RenderSource, IsSixteenHexDigitsAndTheSameEachTime) {
    const std::string id = idOf(kScene);
    ASSERT_EQ(id.size(), 16u);
    EXPECT_EQ(id.find_first_not_of("0123456789abcdef"), std::string::npos) << id;
    EXPECT_EQ(idOf(kScene), id);
}

// Comments, spacing and where the outputs go decide no picture.
TEST(RenderSource, IgnoresCommentsSpacingAndOutputs) {
    const std::string edited = std::string("# a comment\n") + R"(cgem: 1
settings:   {size: [64, 48], fps: 10, duration: 0.5, output: elsewhere/clip.mp4}
values:
  a:     {normalize: [1, 2, 2]}   # the axis
  theta: {track: [[0, 0], [0.5, 90deg]]}
objects:
  - arrow: {to: a, color: red}
)";
    EXPECT_EQ(idOf(edited), idOf(kScene));
}

TEST(RenderSource, ChangesWithTheScenesPictures) {
    std::string moved = kScene;
    moved.replace(moved.find("90deg"), 5, "91deg");
    EXPECT_NE(idOf(moved), idOf(kScene));
}

// Each of width, height and rate on its own, including a size whose sides
// are swapped (the same pixel count).
TEST(RenderSource, ChangesWithTheFrameSizeAndRate) {
    const scene::Settings base = settingsOf(kScene);
    std::set<std::string> ids;
    for (auto [w, h, fps] : {std::tuple{64, 48, 10}, {65, 48, 10}, {64, 49, 10}, {64, 48, 11}, {48, 64, 10}}) {
        scene::Settings s = base;
        s.width = w, s.height = h, s.fps = fps;
        ids.insert(app::renderSourceId(kScene, s, {}));
    }
    EXPECT_EQ(ids.size(), 5u);
}

// Every option that changes frames or packets, one at a time.
TEST(RenderSource, ChangesWithEachFrameOption) {
    const scene::Settings s = settingsOf(kScene);
    std::vector<app::FrameOptions> variants(7);
    variants[1].quality = "l";
    variants[2].codec = "vp9";
    variants[3].crf = 20;
    variants[4].bitrate = "2M";
    variants[5].aa = "none";
    variants[6].samples = 8;
    std::set<std::string> ids;
    for (const app::FrameOptions& fo : variants) ids.insert(app::renderSourceId(kScene, s, fo));
    EXPECT_EQ(ids.size(), variants.size());
}

}  // namespace
