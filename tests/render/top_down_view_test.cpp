// The handout's "top-down" view, end to end through scene evaluation: looking
// straight down a, a is a red dot at the centre and v points right.
#include "gl/renderer.hpp"
#include "scene/evaluate.hpp"
#include "scene/load_yaml.hpp"

#include <gtest/gtest.h>

using namespace cgem;

TEST(TopDownView, AxisAtCentreAndVectorPointingRight) {
    const char* text = R"(
settings: {size: [64, 64]}
values:
  a: {normalize: [1, 2, 2]}
  v: [1.6, 0, 0]
camera:
  look_along: {axis: a, right: v, distance: 6}
objects:
  - arrow: {to: {scale: a, by: 1.5}, color: red, radius: 0.05}
  - arrow: {to: v, color: blue, radius: 0.05}
)";
    WarningLog log;
    const scene::Scene s = scene::loadSceneString(text, "top-down.yaml", log.sink());
    auto context = gl::createOffscreenContext();
    gl::Renderer r(*context, {64, 64, 4});
    const ImageRGBA8 img = r.render(scene::evaluate(s, 0.0, log.sink()));
    const Rgba8 c = img.at(32, 32);
    EXPECT_TRUE(c.r > 100 && c.r > 2 * c.g && c.r > 2 * c.b) << int(c.r) << "," << int(c.g) << "," << int(c.b);
    int blueLeft = 0, blueRight = 0, blueOffRow = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const Rgba8 p = img.at(x, y);
            if (!(p.b > 100 && p.b > 2 * p.r)) continue;
            (x > 33 ? blueRight : blueLeft)++;
            if (std::abs(y - 32) > 4) ++blueOffRow;
        }
    EXPECT_GT(blueRight, 20);
    EXPECT_LT(blueLeft, 4);  // only around the tail, at the centre
    EXPECT_EQ(blueOffRow, 0);  // v lies along the horizontal through the centre
}
