#pragma once
// What the cgem commands share: the stop signal, the frame options (-q,
// --size, --fps, --samples), loading a scene with its warnings, the
// typesetter, time checks, and the arguments the parser fills in. Used by the
// light commands (cli.cpp) and the media ones (media_commands.cpp).
#include "app/frame_options.hpp"
#include "app/value_text.hpp"
#include "cli/warnings.hpp"
#include "core/cancel.hpp"
#include "core/error.hpp"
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

// What the media commands' work asks (renderer, encoders, frame loops):
// gStopSignal, so what a handler stored stops them with Cancelled.
inline StopToken stopOnSignal() { return StopToken::onFlag(gStopSignal); }

int reportInterrupted(std::ostream& err, int signal);

// The frame options on a command line (-q, --size, --fps, --aa, --samples;
// --codec, --crf, --bitrate where a video is made).
void addFrameOptions(CLI::App* cmd, app::FrameOptions& o, bool withFps);

// Loads a scene and prints the warnings loading gave, grouped; also when it
// fails, before the error. `textRead`: see scene::loadSceneFile.
scene::Scene loadScene(const std::string& path, WarningPrinter& warnings, std::string* textRead = nullptr);

// What the parser fills in that every command may use; the scene path also
// decides how an error is prefixed.
struct ParsedArgs {
    std::string scenePath;
    std::optional<double> timeSec;  // unset: still, the end of the scene; eval, 0
    bool json = false;
    app::FrameOptions fo;
};

}  // namespace cgem::cli
