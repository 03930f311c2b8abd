#pragma once
// What the cgem commands share: the stop signal, the frame options (-q,
// --size, --fps, --samples), loading a scene with its warnings, the
// typesetter, time checks, and the arguments the parser fills in. Used by the
// light commands (cli.cpp) and the media ones (media_commands.cpp).
#include "cli/value_text.hpp"
#include "cli/warnings.hpp"
#include "core/error.hpp"
#include "render/renderer.hpp"  // RenderSettings: plain data, no GL
#include "scene/scene.hpp"
#include "text/typesetter.hpp"

#include <CLI/CLI.hpp>

#include <atomic>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

namespace cgem::cli {

// Set by SIGINT/SIGTERM while a media command runs (its SignalGuard); the
// render loop stops at the next frame and the outputs' destructors remove
// their temporary files.
extern std::atomic<int> gStopSignal;

struct Interrupted {
    int signal;
};

int reportInterrupted(std::ostream& err, int signal);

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

void addFrameOptions(CLI::App* cmd, FrameOptions& o, bool withFps);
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

// Loads a scene and prints the warnings loading gave, grouped; also when it
// fails, before the error.
scene::Scene loadScene(const std::string& path, WarningPrinter& warnings);

// Fonts are loaded only for scenes that have text.
std::unique_ptr<text::Typesetter> typesetterFor(const scene::Scene& sc);

// A --time must lie within the scene, 0..duration (NaN does not).
double checkedTime(double timeSec, const scene::Settings& s);

// Runs `work` for the frame at t; an InputError it throws (a frame over the
// work budget) says when, as the evaluator's own errors do.
template <class Work>
auto atTime(double t, Work&& work) {
    try {
        return work();
    } catch (const InputError& e) {
        throw InputError(std::string(e.what()) + " (at t = " + exact(t) + " s)");
    }
}

// What the parser fills in that every command may use; the scene path also
// decides how an error is prefixed.
struct ParsedArgs {
    std::string scenePath;
    std::optional<double> timeSec;  // unset: still, the end of the scene; eval, 0
    bool json = false;
    FrameOptions fo;
};

}  // namespace cgem::cli
