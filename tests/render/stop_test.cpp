// A stop request is honoured within a frame: the renderer asks between its
// steps (each shape, each overlay), so a signal never waits for a slow frame.
#include "gl/renderer.hpp"

#include <csignal>

#include <gtest/gtest.h>

using namespace cgem;

namespace {

// Five shapes and three labels.
DrawList busyFrame() {
    DrawList f;
    f.camera.eye = {4, 3, 2};
    for (int i = 0; i < 5; ++i) f.primitives.push_back(PointPrim{{0.2 * i, 0, 0}, 0.1, {{1, 0, 0}, 1.0}});
    for (int i = 0; i < 3; ++i) f.labels.push_back(LabelPrim{"v", {0, 0.2 * i, 0}, {0, 0.2 * i, 0}, {0, 0}, 20, {}});
    return f;
}

const text::Typesetter& typesetter() {
    static const text::Typesetter t(text::Typesetter::defaultFonts());
    return t;
}

}  // namespace

TEST(Stop, TheRendererAsksBeforeEachShapeAndEachLabel) {
    auto context = gl::createOffscreenContext();
    gl::Renderer r(*context, {64, 48, 1}, &typesetter());
    int asked = 0;
    r.stopWhen(StopToken([&] {
        ++asked;
        return 0;
    }));
    const ImageRGBA8 whole = r.render(busyFrame());
    EXPECT_GE(asked, 5 + 3 + 1);  // every shape, every label, and before reading back

    // Stopping at any one of those questions abandons the frame.
    const int questions = asked;
    for (int stopAt = 1; stopAt <= questions; ++stopAt) {
        asked = 0;
        r.stopWhen(StopToken([&] { return ++asked == stopAt ? SIGTERM : 0; }));
        EXPECT_THROW(r.render(busyFrame()), Cancelled) << "stop at question " << stopAt;
    }
    // And a renderer that was stopped renders the next frame as before.
    r.stopWhen({});
    EXPECT_TRUE(r.render(busyFrame()) == whole);
}
