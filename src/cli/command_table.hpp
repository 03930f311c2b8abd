#pragma once
// Every cgem command, once: its name, whether it needs the media libraries
// (GL, FFmpeg, OpenImageIO: cgem-media runs it, the light cgem hands it
// over), and what its help says it does. The light binary's hand-over and
// both binaries' subcommands come from here; the README's command list is
// tested against it (cli.CommandTable.*).
#include <CLI/CLI.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace cgem::cli {

enum class CommandWeight { Light, Media };

struct CommandInfo {
    std::string_view name;
    CommandWeight weight;
    std::string_view summary;  // the help's line for it
};

// In the order the README lists them.
const std::vector<CommandInfo>& commandTable();

// The media commands' names for a sentence: "render, still, sheet, build and concat".
std::string mediaCommandsText();

// Adds the table's commands to `app`, in its order (the help's), each with
// its summary: the light ones, and the media ones too when `withMedia`.
void addCommands(CLI::App& app, bool withMedia);

// The subcommand `name` addCommands added, for its options to be bound.
// Throws std::logic_error when it is not there (a programming error).
CLI::App* commandIn(CLI::App& app, std::string_view name);

}  // namespace cgem::cli
