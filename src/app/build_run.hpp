#pragma once
// cgem build run against the world: find the scenes, hold the output
// folder's lock, fingerprint what renders, plan (app/build_plan.hpp), say
// what is stale and why, remove what killed renders left, run the jobs as
// cgem-media child processes (-j at a time), record what they made, write
// the gallery page and the manifest. And --check: the folder's files against
// its manifest.
#include "app/frame_options.hpp"
#include "app/gallery_contents.hpp"

#include <iosfwd>
#include <string>
#include <vector>

namespace cgem::app {

struct BuildOptions {
    std::vector<std::string> inputs;  // scene files and directories of them; empty: scenes/
    std::string outDir = "out";
    int jobs = 0;  // renders side by side; 0: one per core
    bool force = false;
    FrameOptions fo;  // -q, --size, --fps for the animations (figures keep their print size)
    Course course = lessonCourse();
};

struct BuildOutcome {
    int made = 0, kept = 0, lost = 0;  // outputs rendered, unchanged, not made (their render failed or never ran)
    int stopSignal = 0;  // the SIGINT/SIGTERM that stopped the build, 0 if none
};

// Writes the plan ("render    PATH (why)", "unchanged PATH") and what
// happened to `out`, waiting notes to `err`. Throws InputError for bad
// scenes or outputs before anything renders.
BuildOutcome runBuild(const BuildOptions& options, std::ostream& out, std::ostream& err);

// Every file the manifest in outDir lists, against its bytes and SHA-256,
// and the temporaries killed renders left: problems to `err` ("missing:",
// "differs:", "stale temporary:", ...), the all-clear to `out`. True when
// all match and nothing is stale.
bool checkBuild(const std::string& outDir, std::ostream& out, std::ostream& err);

}  // namespace cgem::app
