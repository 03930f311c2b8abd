// cgem: the light entry point. The light commands of cli/command_table.cpp
// (check, eval, lint, plan, matrix) and --version run here without loading
// GL, codec or image libraries; its media commands and the full help go to
// cgem-media (src/media_main.cpp).
#include "cli/process.hpp"

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (cgem::cli::needsMediaCommands(args)) return cgem::cli::execMedia(argv);
    return cgem::cli::runProcess(args, nullptr);
}
