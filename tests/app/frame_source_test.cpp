// Label placement as frames are drawn: labels crowded at one point stay apart
// while the camera orbits, a still equals the video's frame at its time,
// hysteresis keeps labels from jumping, an offset pins a label, and text
// stays inside the frame and its title-safe margin.
#include "app/frame_source.hpp"
#include "render/label_placement.hpp"
#include "render/overlay.hpp"
#include "scene/evaluate.hpp"
#include "scene/load_yaml.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

using namespace cgem;

namespace {

const text::Typesetter& typesetter() {
    static const text::Typesetter t(text::Typesetter::defaultFonts());
    return t;
}

const WarningSink kQuiet = [](const std::string&) {};

scene::Scene load(const std::string& yaml) { return scene::loadSceneString(yaml, "place.yaml", kQuiet); }

// Seven labels within a few tenths of one point, a camera going half way round.
const char* kCrowd = R"yaml(cgem: 1
settings: {size: [640, 360], fps: 30, duration: 4}
camera:
  keys:
    - {time: 0, orbit: {azimuth: 10deg, elevation: 25deg, distance: 6}}
    - {time: 4, orbit: {azimuth: 190deg, elevation: 40deg, distance: 6}, easing: ease-in-out}
objects:
  - axes: {length: 1.2}
  - arrow: {to: [1, 0, 0], color: red, label: "**a**"}
  - arrow: {to: [0.9, 0.3, 0], color: blue, label: "**v**"}
  - arrow: {to: [0.9, 0, 0.3], color: teal, label: "**a** × **v**"}
  - arrow: {to: [1, 0.2, 0.2], color: orange, label: "R(**v**)"}
  - label: {at: [1, 0, 0], text: "the tip"}
  - label: {at: [0.95, 0.1, 0.1], text: "*θ*"}
  - arrow: {to: [0.8, -0.3, 0.1], color: magenta, label: "**v**_⊥"}
)yaml";

struct Overlaps {
    int pairs = 0;
    double worst = 0;
};

double overlapArea(const render::OverlayBox& a, const render::OverlayBox& b) {
    const double w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0), h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
    return w > 0 && h > 0 ? w * h : 0;
}

Overlaps labelOverlaps(const DrawList& f, int w, int h) {
    std::vector<render::OverlayBox> labels;
    for (const auto& b : render::overlayBoxes(f, w, h, typesetter()))
        if (b.of == render::OverlayBox::Of::Label) labels.push_back(b);
    Overlaps o;
    for (std::size_t i = 0; i < labels.size(); ++i)
        for (std::size_t j = i + 1; j < labels.size(); ++j)
            if (const double a = overlapArea(labels[i], labels[j]); a >= 4) ++o.pairs, o.worst = std::max(o.worst, a);
    return o;
}

TEST(LabelPlacement, CrowdedLabelsNeverOverlapAsTheCameraOrbits) {
    const scene::Scene sc = load(kCrowd);
    app::FrameSource source(sc, 640, 360, &typesetter(), kQuiet);
    int crowdedFrames = 0;
    for (int i = 0; i <= 120; i += 3) {
        const double t = i / 30.0;
        const DrawList placed = source.at(t);
        const Overlaps o = labelOverlaps(placed, 640, 360);
        EXPECT_EQ(o.pairs, 0) << "t = " << t << ": worst overlap " << o.worst << " px²";
        for (const auto& b : render::overlayBoxes(placed, 640, 360, typesetter())) {
            EXPECT_GE(b.x0, 0) << "t = " << t;
            EXPECT_GE(b.y0, 0) << "t = " << t;
            EXPECT_LE(b.x1, 640) << "t = " << t;
            EXPECT_LE(b.y1, 360) << "t = " << t;
        }
        // The scene is a real test: left where the rule puts them, labels collide.
        if (labelOverlaps(scene::evaluate(sc, t, kQuiet), 640, 360).pairs > 0) ++crowdedFrames;
    }
    EXPECT_GT(crowdedFrames, 20);
}

TEST(LabelPlacement, AStillIsTheVideoFrameAtItsTime) {
    const scene::Scene sc = load(kCrowd);
    app::FrameSource video(sc, 640, 360, &typesetter(), kQuiet);
    for (int k = 0; k <= 120; ++k) {
        const double t = k / 24.0 > 4 ? 4 : k / 24.0;  // a frame rate off the placement grid
        const DrawList inVideo = video.at(t);
        if (k % 7 != 0) continue;
        const DrawList still = app::FrameSource(sc, 640, 360, &typesetter(), kQuiet).at(t);
        ASSERT_EQ(inVideo.labels.size(), still.labels.size());
        for (std::size_t i = 0; i < still.labels.size(); ++i) {
            ASSERT_EQ(inVideo.labels[i].placedPx.has_value(), still.labels[i].placedPx.has_value());
            if (still.labels[i].placedPx) {
                EXPECT_EQ(*inVideo.labels[i].placedPx, *still.labels[i].placedPx) << "t = " << t;
            }
        }
    }
}

// An arrow whose tip wobbles a little left and right, its usual label spot
// (straight above the tip) blocked by a rule: the spots left and right of the
// tip are both clear, and which is nearer the usual spot flips with the wobble.
const char* kWobble = R"yaml(cgem: 1
settings: {size: [640, 360], fps: 30, duration: 4}
values:
  tip: {track: [[0, [-0.05, 0, 1]], [0.5, [0.05, 0, 1]], [1, [-0.05, 0, 1]], [1.5, [0.05, 0, 1]], [2, [-0.05, 0, 1]],
                [2.5, [0.05, 0, 1]], [3, [-0.05, 0, 1]], [3.5, [0.05, 0, 1]], [4, [-0.05, 0, 1]]]}
camera: {orbit: {azimuth: -90deg, elevation: 0deg, distance: 6, target: [0, 0, 0.6]}}
objects:
  - line: {from: [-1.2, 0, 1.12], to: [1.2, 0, 1.12], radius: 0.01}
  - arrow: {to: tip, label: "**v**"}
)yaml";

TEST(LabelPlacement, AcrossPlacementEpochsAStillIsStillTheVideoFrame) {
    // The crowd, orbiting for an hour: placement memory starts afresh every
    // 10 s (warmed up over the 2 s before), the same for a video and a still.
    std::string yaml = kCrowd;
    yaml.replace(yaml.find("duration: 4"), 11, "duration: 3600");
    yaml.replace(yaml.find("time: 4, orbit"), 7, "time: 40");
    const scene::Scene sc = load(yaml);
    app::FrameSource video(sc, 640, 360, &typesetter(), kQuiet);
    for (int k = 7 * 30; k <= 22 * 30; ++k) {
        const double t = k / 30.0;
        const DrawList inVideo = video.at(t);
        if (k % 29 != 0 && k != 300 && k != 301 && k != 600) continue;
        const DrawList still = app::FrameSource(sc, 640, 360, &typesetter(), kQuiet).at(t);
        for (std::size_t i = 0; i < still.labels.size(); ++i) {
            ASSERT_EQ(inVideo.labels[i].placedPx.has_value(), still.labels[i].placedPx.has_value()) << "t = " << t;
            if (still.labels[i].placedPx) {
                EXPECT_EQ(*inVideo.labels[i].placedPx, *still.labels[i].placedPx) << "t = " << t << ", label " << i;
            }
        }
    }
    // The last frame of the hour costs one epoch and its lead-in, not 108000 steps.
    app::FrameSource late(sc, 640, 360, &typesetter(), kQuiet);
    late.at(3600);
    EXPECT_LE(late.stepsTaken(), (app::FrameSource::kEpochSec + app::FrameSource::kLeadInSec) * 30 + 1);
    EXPECT_GE(late.stepsTaken(), app::FrameSource::kLeadInSec * 30) << "the lead-in is replayed";
}

// How often some label moves more than 4 pixels between frames 1/60 s apart.
int jumps(const char* yaml, double hysteresis) {
    const scene::Scene sc = load(yaml);
    render::PlacementSettings settings;
    settings.hysteresis = hysteresis;
    render::LabelPlacer placer(640, 360, typesetter(), settings);
    std::vector<glm::dvec2> last;
    int count = 0;
    for (int i = 0; i <= 240; ++i) {
        DrawList f = scene::evaluate(sc, i / 60.0, kQuiet);
        placer.place(f, true);
        std::vector<glm::dvec2> now;
        for (const LabelPrim& l : f.labels) now.push_back(l.placedPx.value_or(glm::dvec2(1e9)));
        if (last.size() == now.size())
            for (std::size_t j = 0; j < now.size(); ++j)
                if (glm::length(now[j] - last[j]) > 4 * 720.0 / 360) ++count;
        last = now;
    }
    return count;
}

TEST(LabelPlacement, HysteresisKeepsALabelFromJumpingBetweenEqualSpots) {
    EXPECT_GT(jumps(kWobble, 0.0), 4) << "without memory the label hops as the wobble favours one side, then the other";
    EXPECT_EQ(jumps(kWobble, render::PlacementSettings{}.hysteresis), 0);
}

TEST(LabelPlacement, HysteresisCutsJumpsInACrowd) {
    const int without = jumps(kCrowd, 0.0), with = jumps(kCrowd, render::PlacementSettings{}.hysteresis);
    EXPECT_LT(2 * with, without) << "with hysteresis " << with << " jumps, without " << without;
}

TEST(LabelPlacement, AnOffsetPinsALabelAndTheOthersMoveAroundIt) {
    const scene::Scene sc = load(R"(cgem: 1
settings: {size: [640, 360], duration: 1}
camera: {orbit: {azimuth: 0deg, elevation: 0deg, distance: 5}}
objects:
  - label: {at: [0, 0, 0], text: "pinned", offset: [0, 0]}
  - label: {at: [0, 0, 0], text: "free"}
)");
    const DrawList f = app::FrameSource(sc, 640, 360, &typesetter(), kQuiet).at(0);
    ASSERT_EQ(f.labels.size(), 2u);
    EXPECT_FALSE(f.labels[0].autoPlace);
    EXPECT_FALSE(f.labels[0].placedPx.has_value());
    ASSERT_TRUE(f.labels[1].placedPx.has_value());
    EXPECT_GT(glm::length(*f.labels[1].placedPx), 10.0) << "the free label left the pinned one's spot";
    EXPECT_EQ(labelOverlaps(f, 640, 360).pairs, 0);
}

TEST(LabelPlacement, ALabelOnASideSlidesAlongItWhenItsMiddleIsTaken) {
    // A long line, seen side-on; a tall pinned letter covers its middle and
    // every spot of the rings around it, so "side" goes beside the line, a
    // third of the way along.
    const scene::Scene sc = load(R"yaml(cgem: 1
settings: {size: [640, 360], duration: 1}
camera: {look_along: {axis: [0, 0, 1], right: [1, 0, 0], distance: 6}}
objects:
  - line: {from: [-2, 0, 0], to: [2, 0, 0], radius: 0.01}
  - label: {at: [0, 0, 0], text: "X", size: 150, offset: [0, 0]}
  - label: {at: [0, 0, 0], text: "side", size: 24}
)yaml");
    const DrawList f = app::FrameSource(sc, 640, 360, &typesetter(), kQuiet).at(0);
    ASSERT_TRUE(f.labels[1].placedPx.has_value());
    EXPECT_EQ(labelOverlaps(f, 640, 360).pairs, 0);
    const glm::dvec2 moved = *f.labels[1].placedPx;
    // The line is 4 units long: a sixth of it off the middle is 2/3 of a
    // unit; at distance 6 with a 30° field of view, half the frame's height
    // (360 px at 720 rows) is 6 tan 15° units.
    const double third = (2.0 / 3) * 360 / (6 * std::tan(15 * 3.14159265358979 / 180));
    EXPECT_NEAR(std::abs(moved.x), third, 1.0) << moved.x;
    EXPECT_GT(std::abs(moved.y), 10) << "beside the line, not on it";
    EXPECT_LT(std::abs(moved.y), 40) << "close beside it";
}

TEST(LabelPlacement, MoreAutomaticLabelsThanTheLimitAreLeftWhereTheRulePutsThem) {
    const scene::Scene sc = load(kCrowd);  // 10 automatic labels
    render::PlacementSettings few;
    few.maxLabels = 9;
    render::LabelPlacer placer(640, 360, typesetter(), few);
    DrawList f = scene::evaluate(sc, 1.0, kQuiet);
    placer.place(f, true);
    for (const LabelPrim& l : f.labels) EXPECT_FALSE(l.placedPx.has_value());
    few.maxLabels = 10;
    render::LabelPlacer enough(640, 360, typesetter(), few);
    enough.place(f, true);
    EXPECT_TRUE(
        std::all_of(f.labels.begin(), f.labels.end(), [](const LabelPrim& l) { return l.placedPx.has_value(); }));
}

TEST(LabelPlacement, ALabelBeyondTheFrameEdgeComesBackInside) {
    // The arrow ends 10 px from the right edge: beyond its tip there is no room.
    const scene::Scene sc = load(R"(cgem: 1
settings: {size: [640, 360], duration: 1}
camera: {look_along: {axis: [0, 0, 1], right: [1, 0, 0], distance: 5}}
objects:
  - arrow: {to: [2.35, 0, 0], label: "**long label**"}
)");
    const DrawList unplaced = scene::evaluate(sc, 0, kQuiet);
    const DrawList placed = app::FrameSource(sc, 640, 360, &typesetter(), kQuiet).at(0);
    auto rightEdge = [](const DrawList& f) {
        const auto boxes = render::overlayBoxes(f, 640, 360, typesetter());
        return boxes.empty() ? 1e9 : boxes[0].x1;
    };
    EXPECT_GT(rightEdge(unplaced), 640) << "the rule alone would cut it off";
    EXPECT_LE(rightEdge(placed), 640 * 0.98);
}

}  // namespace

namespace {

// A label whose usual spot would leave it in the frame but in the title-safe
// band along one side (the outer 2 %) is moved inside the safe area: the
// anchor is stepped towards each side in turn, and every step whose
// unplaced label ends in that band is checked.
TEST(LabelPlacement, ALabelInTheTitleSafeBandComesInsideIt) {
    const int w = 640, h = 360;
    const double mx = 0.02 * w, my = 0.02 * h;
    struct Side {
        const char* name;
        glm::dvec3 direction;  // of the anchor from the middle
        double from, to;  // how far along it, in units
    };
    // At distance 5 with a 30° field of view a unit is 180 / (5 tan 15°) = 134 px.
    for (const Side& side : {Side{"bottom", {0, -1, 0}, 0.9, 1.6}, Side{"top", {0, 1, 0}, 0.9, 1.6},
                             Side{"left", {-1, 0, 0}, 1.8, 2.6}, Side{"right", {1, 0, 0}, 1.8, 2.6}}) {
        int inBand = 0;
        for (double d = side.from; d <= side.to; d += 0.004) {
            const glm::dvec3 at = side.direction * d;
            char yaml[256];
            std::snprintf(yaml, sizeof yaml,
                          "cgem: 1\nsettings: {size: [%d, %d], duration: 1}\n"
                          "camera: {look_along: {axis: [0, 0, 1], right: [1, 0, 0], distance: 5}}\n"
                          "objects:\n  - label: {at: [%.4f, %.4f, 0], text: \"safe\"}\n",
                          w, h, at.x, at.y);
            const scene::Scene sc = load(yaml);
            const auto unplaced = render::overlayBoxes(scene::evaluate(sc, 0, kQuiet), w, h, typesetter());
            ASSERT_EQ(unplaced.size(), 1u);
            const render::OverlayBox& u = unplaced[0];
            const double into = side.name[0] == 'b'   ? u.y1 - (h - my)
                                : side.name[0] == 't' ? my - u.y0
                                : side.name[0] == 'l' ? mx - u.x0
                                                      : u.x1 - (w - mx);
            const double beyond = std::max({-u.x0, -u.y0, u.x1 - w, u.y1 - h});
            if (into <= 0.5 || beyond > 0) continue;  // clear of the band, or past the frame's edge
            ++inBand;
            const DrawList placed = app::FrameSource(sc, w, h, &typesetter(), kQuiet).at(0);
            const auto boxes = render::overlayBoxes(placed, w, h, typesetter());
            ASSERT_EQ(boxes.size(), 1u);
            const render::OverlayBox& b = boxes[0];
            EXPECT_GE(b.x0, mx) << side.name << " at " << d;
            EXPECT_GE(b.y0, my) << side.name << " at " << d;
            EXPECT_LE(b.x1, w - mx) << side.name << " at " << d;
            EXPECT_LE(b.y1, h - my) << side.name << " at " << d;
        }
        EXPECT_GE(inBand, 3) << side.name << ": no step put the label in the band";
    }
}

}  // namespace
