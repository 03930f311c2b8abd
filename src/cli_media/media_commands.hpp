#pragma once
// The commands that need OpenGL, FFmpeg or OpenImageIO (the media ones of
// command_table.cpp): their options and how each runs. They live in their own library (cgem_cli_media), so the light
// `cgem` binary, which runs the light commands itself, loads none of those libraries and starts in milliseconds; it
// hands these commands to `cgem-media`, which has everything.
#include "cli/cli.hpp"

#include <memory>

namespace cgem::cli {

std::unique_ptr<MediaCommands> makeMediaCommands();

}  // namespace cgem::cli
