#include "support/cli_run.hpp"

#include "cli/cli.hpp"
#include "cli_media/media_commands.hpp"

#include <sstream>

namespace cgem::test {

CliResult runCli(const std::vector<std::string>& args) {
    std::ostringstream out, err;
    const int code = cgem::cli::run(args, out, err, cgem::cli::makeMediaCommands().get());
    return {code, out.str(), err.str()};
}

}  // namespace cgem::test
