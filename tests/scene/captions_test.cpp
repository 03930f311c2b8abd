// Captions and alt text: how the loader reads them, what it refuses (with the
// position), and the timed text a render gets (values at each caption's start).
#include "scene/captions.hpp"
#include "core/limits.hpp"
#include "scene_test_support.hpp"

namespace cgem::scene {
namespace {

using test::load;
using test::loadError;

std::string sceneWith(const std::string& extra) {
    return "cgem: 1\n"
           "settings: {duration: 4}\n"
           "values:\n"
           "  theta: {track: [[0, 0], [4, 180deg]]}\n"
           "  v: {rotate: [1, 0, 0], axis: [0, 0, 1], angle: theta}\n"
           "objects:\n"
           "  - arrow: {to: v}\n" +
           extra;
}

TEST(Captions, ReadInOrderWithTheirValuesAtTheStart) {
    WarningLog log;
    const Scene s = load(sceneWith("captions:\n"
                                   "  - {at: [0, 1.5], text: \"v starts along x\"}\n"
                                   "  - {at: [2, 4], text: \"θ = ${theta:deg}, v = ${v:.2}\"}\n"
                                   "alt: \"An arrow turning about z\"\n"),
                         log);
    ASSERT_EQ(s.captions.size(), 2u);
    EXPECT_EQ(s.alt, "An arrow turning about z");
    const Captions c = timedCaptions(s, log.sink());
    ASSERT_EQ(c.size(), 2u);
    EXPECT_DOUBLE_EQ(c[0].startSec, 0.0);
    EXPECT_DOUBLE_EQ(c[0].endSec, 1.5);
    EXPECT_EQ(c[0].text, "v starts along x");
    // theta at t = 2 is 90 degrees: v = (0, 1, 0).
    EXPECT_EQ(c[1].text, "θ = 90.0°, v = (0.00, 1.00, 0.00)");
    EXPECT_TRUE(log.messages.empty());
}

TEST(Captions, MistakesAreErrorsWithTheirPosition) {
    struct Case {
        std::string yaml;
        std::string expected;
    };
    const std::vector<Case> cases = {
        {"captions:\n  - {at: [0, 5], text: \"x\"}\n", "test.yaml:9:10: error: a caption's at [start, end] must have"},
        {"captions:\n  - {at: [2, 1], text: \"x\"}\n", "0 <= start < end"},
        {"captions:\n  - {at: [0, 2], text: \"a\"}\n  - {at: [1, 3], text: \"b\"}\n",
         "test.yaml:10:10: error: this caption starts at 1 s, before the one above ends (2 s)"},
        {"captions:\n  - {at: [0, 1], text: \"${thetta}\"}\n", "'thetta' is not defined"},
        {"captions:\n  - {at: [0, 1]}\n", "a caption needs text"},
        {"captions:\n  - {at: [0, 1], text: \"x\", colour: red}\n", "colour"},
        {"captions:\n  - {at: 1, text: \"x\"}\n", "a caption's at is [start, end] in seconds"},
        {"captions: \"hello\"\n", "captions is a list of"},
        {"alt: [1, 2]\n", "alt is the text that says what the picture shows"},
        {"captions:\n  - {at: [0, 1], text: \"${theta:.x}\"}\n", "test.yaml:9:"},
    };
    for (const Case& c : cases) {
        const std::string msg = loadError(sceneWith(c.yaml));
        EXPECT_NE(msg.find(c.expected), std::string::npos) << "for:\n" << c.yaml << "got: " << msg;
    }
}

// What a render could not write, or a reader not read, is refused when the
// scene is read (check), at the text's position: an over-long caption (the
// subtitle encoders take at most 64 KiB escaped), control characters (a NUL
// cut the MP4 and WebM tracks short while the .vtt kept it; in alt it went
// raw into the page). At the limit is fine; line breaks and tabs are text.
TEST(Captions, WhatCannotBeWrittenOrReadIsRefusedWithItsPosition) {
    const std::string atLimit(kMaxCaptionBytes, 'a');
    WarningLog log;
    EXPECT_EQ(load(sceneWith("captions:\n  - {at: [0, 1], text: \"" + atLimit + "\"}\n"), log).captions.size(), 1u);
    EXPECT_EQ(load(sceneWith("captions:\n  - {at: [0, 1], text: \"two\\nlines\\tand a tab\"}\n"), log).captions.size(),
              1u);
    std::string msg = loadError(sceneWith("captions:\n  - {at: [0, 1], text: \"" + atLimit + "b\"}\n"));
    EXPECT_NE(msg.find("test.yaml:9:24: error: this caption is 1001 bytes long; a caption holds at most 1000"),
              std::string::npos)
        << msg;
    msg = loadError(sceneWith("captions:\n  - {at: [0, 1], text: \"a\\0b\"}\n"));
    EXPECT_NE(msg.find("test.yaml:9:24: error: a caption's text holds a NUL character (U+0000)"), std::string::npos)
        << msg;
    msg = loadError(sceneWith("captions:\n  - {at: [0, 1], text: \"a\\x1bb\"}\n"));
    EXPECT_NE(msg.find("a control character (U+001B)"), std::string::npos) << msg;
    msg = loadError(sceneWith("alt: \"an arrow\\0<script>\"\n"));
    EXPECT_NE(msg.find("test.yaml:8:6: error: alt holds a NUL character (U+0000)"), std::string::npos) << msg;
}

TEST(Captions, DidYouMeanForAMisspelledValue) {
    const std::string msg = loadError(sceneWith("captions:\n  - {at: [0, 1], text: \"${thetaa}\"}\n"));
    EXPECT_NE(msg.find("theta"), std::string::npos) << msg;
}

}  // namespace
}  // namespace cgem::scene
