#include "cli/command_support.hpp"

#include <charconv>

#include "core/limits.hpp"
#include "scene/load_yaml.hpp"

#include <sstream>

namespace cgem::cli {

std::atomic<int> gStopSignal{0};

int reportInterrupted(std::ostream& err, int signal) {
    err << "\ncgem: interrupted by signal " << signal << "; no output was left behind\n";
    return 128 + signal;
}

void addFrameOptions(CLI::App* cmd, app::FrameOptions& o, bool withFps) {
    cmd->add_option("-q,--quality", o.quality, "Preset: l 854x480@15, m 1280x720@30, h 1920x1080@60, k 3840x2160@60")
        ->check(CLI::IsMember({"l", "m", "h", "k"}));
    cmd->add_option("--size", o.size, "Frame size WxH (overrides the scene and -q)");
    if (withFps)
        cmd->add_option("--fps", o.fps, "Frames per second (overrides the scene and -q)")
            ->check(CLI::Range(1, kMaxFps));
    cmd->add_option("--aa", o.aa,
                    "Edge smoothing: fxaa (one sample and a post pass; the default), msaa (several samples per "
                    "pixel, see --samples), none")
        ->check(CLI::IsMember({"fxaa", "msaa", "none"}));
    cmd->add_option("--samples", o.samples, "MSAA samples per pixel (implies --aa msaa; default 4; 1 = none)")
        ->check(CLI::Range(1, 16));
}

// Loads a scene and prints the warnings loading gave, grouped; also when it
// fails, before the error.
scene::Scene loadScene(const std::string& path, WarningPrinter& warnings, std::string* textRead) {
    try {
        scene::Scene sc = scene::loadSceneFile(path, warnings.sink(), textRead);
        warnings.flush();
        return sc;
    } catch (...) {
        warnings.flush();
        throw;
    }
}

}  // namespace cgem::cli
