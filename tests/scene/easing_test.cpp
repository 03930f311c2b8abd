// Tests of the easing curves and scalar tracks (src/scene/evaluate.hpp).
#include "scene_test_support.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace cgem::scene {
namespace {

constexpr Easing kAll[] = {Easing::Linear,    Easing::EaseIn, Easing::EaseOut,
                           Easing::EaseInOut, Easing::Cubic,  Easing::Hold};

const char* name(Easing e) {
    switch (e) {
        case Easing::Linear: return "linear";
        case Easing::EaseIn: return "ease-in";
        case Easing::EaseOut: return "ease-out";
        case Easing::EaseInOut: return "ease-in-out";
        case Easing::Cubic: return "cubic";
        case Easing::Hold: return "hold";
    }
    return "?";
}

TEST(Ease, EndpointsMapZeroToZeroAndOneToOne) {
    for (Easing e : kAll) {
        EXPECT_EQ(ease(e, 0.0), 0.0) << name(e);
        EXPECT_EQ(ease(e, 1.0), 1.0) << name(e);
    }
}

TEST(Ease, Midpoints) {
    EXPECT_DOUBLE_EQ(ease(Easing::Linear, 0.5), 0.5);
    EXPECT_DOUBLE_EQ(ease(Easing::EaseInOut, 0.5), 0.5);  // smoothstep
    EXPECT_DOUBLE_EQ(ease(Easing::EaseIn, 0.5), 0.125);  // u^3
    EXPECT_DOUBLE_EQ(ease(Easing::EaseOut, 0.5), 0.875);  // 1 - (1-u)^3
    EXPECT_EQ(ease(Easing::Hold, 0.5), 0.0);
    EXPECT_DOUBLE_EQ(ease(Easing::Cubic, 0.5), 0.5);
    EXPECT_DOUBLE_EQ(ease(Easing::Cubic, 0.25), 4 * 0.25 * 0.25 * 0.25);  // 4u^3 in the first half
    EXPECT_NEAR(ease(Easing::Cubic, 0.75), 1 - 4 * 0.25 * 0.25 * 0.25, 1e-15);
}

TEST(Ease, KnownValues) {
    for (double u : {0.1, 0.25, 0.3, 0.7, 0.9}) {
        EXPECT_DOUBLE_EQ(ease(Easing::Linear, u), u);
        EXPECT_NEAR(ease(Easing::EaseIn, u), u * u * u, 1e-15);
        EXPECT_NEAR(ease(Easing::EaseOut, u), 1 - std::pow(1 - u, 3), 1e-15);
        EXPECT_NEAR(ease(Easing::EaseInOut, u), 3 * u * u - 2 * u * u * u, 1e-15);
        EXPECT_EQ(ease(Easing::Hold, u), 0.0);
    }
    EXPECT_EQ(ease(Easing::Hold, 0.999999), 0.0);
}

TEST(Ease, SymmetriesBetweenCurves) {
    for (int i = 0; i <= 100; ++i) {
        const double u = i / 100.0;
        EXPECT_NEAR(ease(Easing::EaseOut, u), 1 - ease(Easing::EaseIn, 1 - u), 1e-15);
        EXPECT_NEAR(ease(Easing::EaseInOut, u) + ease(Easing::EaseInOut, 1 - u), 1.0, 1e-15);
    }
}

TEST(Ease, MonotonicAndWithinZeroOne) {
    for (Easing e : kAll) {
        double previous = ease(e, 0.0);
        for (int i = 1; i <= 1000; ++i) {
            const double y = ease(e, i / 1000.0);
            EXPECT_GE(y, previous) << name(e) << " at u = " << i / 1000.0;
            EXPECT_GE(y, 0.0) << name(e);
            EXPECT_LE(y, 1.0) << name(e);
            previous = y;
        }
    }
}

TEST(Ease, ArgumentsOutsideTheUnitIntervalAreClamped) {
    for (Easing e : kAll) {
        EXPECT_EQ(ease(e, -0.5), 0.0) << name(e);
        EXPECT_EQ(ease(e, 1.5), 1.0) << name(e);
    }
}

Keyframe key(double t, double v, Easing e = Easing::EaseInOut) {
    Keyframe k;
    k.timeSec = t;
    k.value = v;
    k.easing = e;
    return k;
}

TEST(SampleTrack, EmptyAndSingleKey) {
    EXPECT_EQ(sampleTrack({}, 1.0), 0.0);
    const std::vector<Keyframe> one = {key(2, 7)};
    for (double t : {-1.0, 0.0, 2.0, 3.0, 100.0}) EXPECT_EQ(sampleTrack(one, t), 7.0) << t;
}

TEST(SampleTrack, HeldBeforeTheFirstAndAfterTheLastKey) {
    const std::vector<Keyframe> keys = {key(1, 3), key(2, 5, Easing::Linear), key(4, -2)};
    EXPECT_EQ(sampleTrack(keys, -10.0), 3.0);
    EXPECT_EQ(sampleTrack(keys, 0.0), 3.0);
    EXPECT_EQ(sampleTrack(keys, 1.0), 3.0);
    EXPECT_EQ(sampleTrack(keys, 4.0), -2.0);
    EXPECT_EQ(sampleTrack(keys, 4.5), -2.0);
    EXPECT_EQ(sampleTrack(keys, 1e9), -2.0);
}

TEST(SampleTrack, SegmentsUseTheEasingOfTheArrivingKey) {
    const std::vector<Keyframe> keys = {
        key(0, 0, Easing::Hold),  // the first key's easing shapes nothing
        key(2, 10, Easing::Linear),  // 0..2
        key(4, 20, Easing::EaseIn),  // 2..4
        key(6, 0, Easing::Hold),  // 4..6
        key(8, 8, Easing::EaseOut),  // 6..8
        key(10, 0, Easing::EaseInOut),
    };
    EXPECT_DOUBLE_EQ(sampleTrack(keys, 1.0), 5.0);
    EXPECT_DOUBLE_EQ(sampleTrack(keys, 0.5), 2.5);
    EXPECT_DOUBLE_EQ(sampleTrack(keys, 3.0), 10 + 10 * 0.125);
    EXPECT_DOUBLE_EQ(sampleTrack(keys, 5.0), 20.0);  // held until the hold key arrives
    EXPECT_DOUBLE_EQ(sampleTrack(keys, 5.99), 20.0);
    EXPECT_DOUBLE_EQ(sampleTrack(keys, 6.0), 0.0);  // then jumps
    EXPECT_DOUBLE_EQ(sampleTrack(keys, 7.0), 8 * 0.875);
    EXPECT_DOUBLE_EQ(sampleTrack(keys, 8.5), 8 - 8 * (0.25 * 0.25 * (3 - 0.5)));
    EXPECT_DOUBLE_EQ(sampleTrack(keys, 9.0), 4.0);
    // Exactly at each key: the key's value.
    for (const Keyframe& k : keys) EXPECT_DOUBLE_EQ(sampleTrack(keys, k.timeSec), k.value) << k.timeSec;
}

TEST(SampleTrack, ContinuousAtKeysWithoutHold) {
    const std::vector<Keyframe> keys = {key(0, 1), key(1, 4, Easing::EaseIn), key(3, -2, Easing::Linear),
                                        key(3.5, 0, Easing::EaseOut)};
    for (const Keyframe& k : keys) {
        EXPECT_NEAR(sampleTrack(keys, k.timeSec - 1e-9), k.value, 1e-6) << k.timeSec;
        EXPECT_NEAR(sampleTrack(keys, k.timeSec + 1e-9), k.value, 1e-6) << k.timeSec;
    }
}

TEST(SampleTrack, StaysWithinTheKeysRangeForMonotonicEasings) {
    const std::vector<Keyframe> keys = {key(0, 0), key(1, 2, Easing::EaseIn), key(2, 5, Easing::EaseOut),
                                        key(3, 6, Easing::Linear), key(4, 9)};
    double previous = sampleTrack(keys, 0.0);
    for (int i = 1; i <= 400; ++i) {
        const double y = sampleTrack(keys, i / 100.0);
        EXPECT_GE(y, previous) << i / 100.0;
        previous = y;
    }
    EXPECT_EQ(previous, 9.0);
}

TEST(SampleTrack, LoadedTracksDefaultToEaseInOut) {
    WarningLog log;
    const Scene s = test::load(
        "settings: {duration: 4}\n"
        "values:\n"
        "  t: {track: [[0, 0], [2, 10]]}\n"
        "  u: {track: [[0, 0], [2, 10, smooth], [4, 0, linear]]}\n"
        "  h: {track: [[1, 1], [3, 2, hold]]}\n",
        log);
    auto at = [&](const char* nm, double t) { return evaluateValues(s, t, log.sink()).at(nm).scalar; };
    EXPECT_DOUBLE_EQ(at("t", 1.0), 5.0);
    EXPECT_DOUBLE_EQ(at("t", 0.5), 10 * 0.25 * 0.25 * (3 - 2 * 0.25));
    EXPECT_DOUBLE_EQ(at("u", 0.5), at("t", 0.5));
    EXPECT_DOUBLE_EQ(at("u", 3.0), 5.0);
    EXPECT_DOUBLE_EQ(at("t", 3.0), 10.0);
    EXPECT_DOUBLE_EQ(at("h", 0.0), 1.0);
    EXPECT_DOUBLE_EQ(at("h", 2.9), 1.0);
    EXPECT_DOUBLE_EQ(at("h", 3.0), 2.0);
    EXPECT_DOUBLE_EQ(at("h", 4.0), 2.0);
}

TEST(SampleTrack, AngleKeyframesInTheSceneLanguage) {
    WarningLog log;
    const Scene s = test::load("values:\n  a: {track: [[0, 0deg], [1, 2pi/3, linear]]}\n", log);
    EXPECT_NEAR(evaluateValues(s, 0.5, log.sink()).at("a").scalar, std::numbers::pi / 3, 1e-15);
}

}  // namespace
}  // namespace cgem::scene
