#pragma once
// cgem's command line run in process (cgem::cli::run with the media
// commands, the code path of the binary), its streams captured: the
// command-line tests' Result and run(), of which each had a copy.
#include <string>
#include <vector>

namespace cgem::test {

struct CliResult {
    int code;
    std::string out, err;
};

CliResult runCli(const std::vector<std::string>& args);

}  // namespace cgem::test
