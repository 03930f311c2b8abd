#pragma once
// The cgem command line. run() is main() minus the process: it takes the
// arguments and streams, and returns the exit code (0 ok, 1 runtime failure,
// 2 bad usage or bad input), so tests can drive it in-process.
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace cgem::cli {

struct ParsedArgs;  // cli/command_support.hpp

// The commands that need OpenGL, FFmpeg or OpenImageIO (render, still,
// sheet), added to the parser by whoever has them linked
// (cli_media/media_commands.hpp).
class MediaCommands {
public:
    virtual ~MediaCommands() = default;
    // Adds the subcommands; what they parse goes to `args` or stays inside.
    virtual void add(CLI::App& app, ParsedArgs& args) = 0;
    // Runs the one the command line chose, if it chose one of these.
    virtual std::optional<int> runChosen(const ParsedArgs& args, std::ostream& out, std::ostream& err) = 0;
};

// Without `media`, only the light commands of command_table.cpp (and --version) exist.
int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err, MediaCommands* media = nullptr);

// Whether a command line is for a media command, or asks for the help that
// lists every command: what the light binary hands to cgem-media.
bool needsMediaCommands(const std::vector<std::string>& args);

}  // namespace cgem::cli
