// cgem-media: every command of cli/command_table.cpp, the media ones included
// (cgem hands those here; it can be run directly too).
#include "cli/process.hpp"
#include "cli_media/media_commands.hpp"

int main(int argc, char** argv) {
    cgem::cli::keepFreedHeapMemory();
    const auto media = cgem::cli::makeMediaCommands();
    return cgem::cli::runProcess(std::vector<std::string>(argv + 1, argv + argc), media.get());
}
