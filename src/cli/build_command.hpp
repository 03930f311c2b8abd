#pragma once
// cgem build: every scene's outputs, rendered only when their content key
// changed, recorded in DIR/manifest.json; --check verifies the files against
// that manifest. Renders run as cgem-media child processes, -j at a time.
#include "cli/command_support.hpp"

#include <iosfwd>
#include <string>
#include <vector>

namespace cgem::cli {

struct BuildOptions {
    std::vector<std::string> inputs;  // scene files and directories of them; empty: scenes/
    std::string outDir = "out";
    int jobs = 0;  // renders side by side; 0: one per core
    bool force = false;
    bool check = false;  // verify DIR's files against its manifest, render nothing
    app::FrameOptions fo;  // -q, --size, --fps for the animations (figures keep their print size)
};

int cmdBuild(const BuildOptions& options, std::ostream& out, std::ostream& err);

}  // namespace cgem::cli
