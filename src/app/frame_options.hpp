#pragma once
// How a command is asked to make its frames: a quality preset, a size, a
// rate, the codec's settings and the edge smoothing; which frames of a scene
// (a part, for renders split across machines); and what that means for the
// renderer. Plain data and checks: the command line fills it in (cli/), every
// front end uses it.
#include "render/render_settings.hpp"
#include "scene/scene.hpp"

#include <optional>
#include <string>

namespace cgem::app {

struct FrameOptions {
    std::string size;  // "WxH"
    int fps = 0;
    std::string codec;
    std::optional<int> crf;
    std::string bitrate;
    std::string quality;
    std::string aa;  // --aa: "fxaa", "msaa" or "none"; empty: the default (fxaa, or msaa when --samples is given)
    int samples = 0;  // --samples: MSAA samples per pixel; 0: not given (4 for msaa)
};

// The preset, then --size and --fps, over the scene's own settings. Throws
// InputError for a malformed --size.
void applyFrameOptions(const FrameOptions& o, scene::Settings& s);

// Frames first..last of a scene, both included, counting from 0.
struct FrameRange {
    long long first = 0;
    long long last = 0;
};
// "A-B" for a scene of `total` frames; InputError naming the form and the
// scene's range otherwise.
FrameRange parseFrameRange(const std::string& text, long long total);

// The renderer's settings for a width x height frame from --aa and --samples.
// Throws InputError for --samples with --aa fxaa or none.
render::RenderSettings renderSettingsFor(const FrameOptions& o, int width, int height);

// A --time must lie within the scene, 0..duration (NaN does not).
double checkedTime(double timeSec, const scene::Settings& s);

}  // namespace cgem::app
