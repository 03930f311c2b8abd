// The frame options as every command reads them: presets, then --size and
// --fps over a scene's settings; --frames A-B; and what --aa and --samples
// ask of the renderer.
#include "app/frame_options.hpp"
#include "core/error.hpp"

#include <gtest/gtest.h>

using namespace cgem;

namespace {

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(FrameOptions, APresetThenSizeAndRateOverTheScene) {
    scene::Settings s;
    s.width = 100, s.height = 50, s.fps = 24;
    app::FrameOptions fo;
    app::applyFrameOptions(fo, s);
    EXPECT_EQ(std::tuple(s.width, s.height, s.fps), std::tuple(100, 50, 24));
    fo.quality = "m";
    app::applyFrameOptions(fo, s);
    EXPECT_EQ(std::tuple(s.width, s.height, s.fps), std::tuple(1280, 720, 30));
    fo.size = "640X480";
    fo.fps = 12;
    app::applyFrameOptions(fo, s);
    EXPECT_EQ(std::tuple(s.width, s.height, s.fps), std::tuple(640, 480, 12));
}

TEST(FrameOptions, AMalformedSizeSaysTheForm) {
    for (const char* bad : {"640", "640x", "x480", "640x480x2", "0x480", "640x-1", "99999x10", "640*480"}) {
        scene::Settings s;
        app::FrameOptions fo;
        fo.size = bad;
        const std::string e = errorOf([&] { app::applyFrameOptions(fo, s); });
        EXPECT_NE(e.find("--size: expected WxH"), std::string::npos) << bad << ": " << e;
        EXPECT_NE(e.find(std::string("got '") + bad + "'"), std::string::npos) << e;
    }
}

TEST(FrameOptions, FrameRangesWithinTheScene) {
    const app::FrameRange r = app::parseFrameRange("3-7", 10);
    EXPECT_EQ(std::pair(r.first, r.last), std::pair(3LL, 7LL));
    const app::FrameRange all = app::parseFrameRange("0-9", 10);
    EXPECT_EQ(std::pair(all.first, all.last), std::pair(0LL, 9LL));
    for (const char* bad : {"7-3", "0-10", "-1-3", "3", "3-", "-3", "a-b", "1-2-3", "1 -2", "9223372036854775808-1"}) {
        const std::string e = errorOf([&] { app::parseFrameRange(bad, 10); });
        EXPECT_NE(e.find("0 <= A <= B <= 9 (the scene has 10 frames)"), std::string::npos) << bad << ": " << e;
    }
}

TEST(FrameOptions, EdgeSmoothingAsTheRendererTakesIt) {
    app::FrameOptions fo;
    render::RenderSettings rs = app::renderSettingsFor(fo, 64, 48);
    EXPECT_EQ(rs.antiAliasing, render::AntiAliasing::Fxaa);
    EXPECT_EQ(rs.msaaSamples, 1);
    EXPECT_EQ(std::pair(rs.width, rs.height), std::pair(64, 48));
    fo.samples = 8;  // implies msaa
    rs = app::renderSettingsFor(fo, 64, 48);
    EXPECT_NE(rs.antiAliasing, render::AntiAliasing::Fxaa);
    EXPECT_EQ(rs.msaaSamples, 8);
    fo = {};
    fo.aa = "msaa";
    EXPECT_EQ(app::renderSettingsFor(fo, 64, 48).msaaSamples, 4);
    fo.aa = "none";
    EXPECT_EQ(app::renderSettingsFor(fo, 64, 48).msaaSamples, 1);
    EXPECT_NE(app::renderSettingsFor(fo, 64, 48).antiAliasing, render::AntiAliasing::Fxaa);
    fo.samples = 2;
    EXPECT_NE(errorOf([&] { app::renderSettingsFor(fo, 64, 48); }).find("it does not go with --aa none"),
              std::string::npos);
}

}  // namespace
