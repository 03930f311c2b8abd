#pragma once
// A scene's frames rendered into video outputs: every output opened first
// (a bad path fails in milliseconds), then frames drawn two in flight (GL
// draws one while this thread evaluates the next and finishes the one
// before), held frames sent again without drawing, the outputs encoding on
// their own threads; then the outputs finished and moved into place, and
// the captions file written beside each video. What a front end adds is
// said through the hooks: when to stop, progress, the encoding threads'
// start (the CLI takes its stop signals there).
#include "app/frame_options.hpp"
#include "core/cancel.hpp"
#include "core/diagnostics.hpp"
#include "core/stage_times.hpp"
#include "encode/frame_sink.hpp"
#include "scene/scene.hpp"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace cgem::app {

struct VideoRender {
    // With the frame options applied to its settings.
    const scene::Scene& scene;
    // The bytes the scene was loaded from (the part tag's source).
    const std::string& sceneText;
    std::vector<encode::OutputRequest> outputs;
    FrameOptions options;  // codec, crf, bitrate and edge smoothing (the size is in the scene)
    FrameRange frames;  // a part (--frames A-B), or all of them
};

struct RenderHooks {
    StopToken stop;
    WarningSink warn;
    StageTimes* times = nullptr;  // where each stage's time goes; null: not measured
    std::function<void(long long framesDone)> progress;  // after each frame
    // On each output's encoding thread as it starts, before it writes.
    std::function<void(std::size_t output)> encoderStarts;
    // On this thread after the last frame, before the outputs finish there
    // (a GIF's palette and encoding take a while).
    std::function<void()> beforeFinishing;
};

struct VideoRendered {
    long long frames = 0;  // written to each output
    long long drawn = 0;  // drawn by GL (a held frame is sent again)
    std::string antiAliasing;  // "fxaa (1 sample)", "msaa, 4 samples", "none (1 sample)"
    std::vector<std::string> captionFiles;  // written beside the videos
    std::size_t captions = 0;  // in each
};

// Throws InputError for what a request or the scene asks that cannot be
// (over the budgets, a bad output), before any output opens; Cancelled when
// `hooks.stop` asks, leaving no output under its final name.
VideoRendered renderVideo(const VideoRender& request, const RenderHooks& hooks);

}  // namespace cgem::app
