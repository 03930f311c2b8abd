#pragma once
// cgem build as a plan: from the scenes (the bytes each was loaded from and
// the scene they gave), the frame options and the fingerprints of what
// renders, every output the build would make (its file, manifest entry and
// content key) and the jobs (cgem-media processes) that make them; then, once
// the manifest says what is already there, which jobs to run with which
// arguments; and, once they ran, the manifest to write. Pure: nothing here
// reads a file or starts a process (app/build_run.hpp does), so the whole
// of a build's logic is tested in process.
#include "app/frame_options.hpp"
#include "build/job_runner.hpp"
#include "build/manifest.hpp"
#include "scene/scene.hpp"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace cgem::app {

// A scene file as the build read it: its key is of these bytes.
struct SceneInput {
    std::filesystem::path path;
    std::string bytes;
    scene::Scene scene;
};

// What the outputs' keys share besides their scene and command.
struct BuildFingerprints {
    std::map<std::string, std::string> shared;  // "cgem" (the renderer), "libraries", "fonts"
    std::string plugin;  // the image plugin: stills and the sheet only
};

struct PlannedOutput {
    std::filesystem::path file;  // where its job writes it
    // What its job adds to its command line for it: a render's ("-o",
    // "h264:PATH"), a still's SCENE[@T]; none for the sheet.
    std::vector<std::string> arguments;
    build::ManifestEntry entry;  // what the manifest will say (sha256 and bytes once made)
    std::size_t job = 0;
};

struct BuildPlan {
    std::vector<PlannedOutput> outputs;
    // Each job's command line before its outputs' arguments are added
    // (scheduleJobs adds those of the outputs needed).
    std::vector<build::Job> jobs;
    std::vector<long long> jobFrames;  // what each job renders: the longest start first
    std::optional<std::size_t> sheetJob;  // runs last, once every other job succeeded
};

// The plan for a build into `outDir`, jobs running `program` (cgem-media).
// Scenes named figure-* are one still each (with MSAA, at their own size);
// the others get their settings.output (by default NAME.mp4 and NAME.webm),
// captions beside, and a poster (the middle frame) with the frame options.
// InputError when an output would leave outDir, is not a file, has no known
// format, has a name that is not UTF-8, or when two outputs share a path.
BuildPlan planBuild(const std::vector<SceneInput>& scenes, const std::filesystem::path& outDir,
                    const std::filesystem::path& program, const FrameOptions& fo, const BuildFingerprints& prints);

// `p` relative to `dir`, '/'-separated, as the manifest and the build's
// messages name the files of the output folder.
std::string relativeTo(const std::filesystem::path& p, const std::filesystem::path& dir);

// The content key of an output from its named parts (build/manifest.hpp):
// a version tag that changes when what keys cover does, then the parts.
std::string contentKey(const std::map<std::string, std::string>& parts);

// Why each output must be made (plan.outputs' order); "" when it is not.
using Reasons = std::vector<std::string>;

struct JobSchedule {
    std::vector<build::Job> jobs;  // the plan's, each with its needed outputs' arguments (once each)
    std::vector<std::size_t> order;  // the jobs to run first, longest first (not the sheet)
    bool sheetNeeded = false;  // plan.sheetJob must run after them
};
JobSchedule scheduleJobs(const BuildPlan& plan, const Reasons& reasons);

struct ManifestUpdate {
    build::Manifest next;
    int made = 0, kept = 0, lost = 0;
    std::vector<std::string> report;  // "not made  PATH (...)", "dropped   PATH (...)" lines
};

// The manifest after the jobs ran: what was made (its entry as recorded),
// what was kept, the old entry of what failed (it still describes the file
// left in place), and the entries of other builds into the folder whose
// scenes still exist (`sceneExists`, given the entry's scene path); an
// entry of a scene this build planned something else for is dropped. The
// page's entry is left for the caller.
ManifestUpdate updateManifest(const BuildPlan& plan, const Reasons& reasons, const std::vector<bool>& jobOk,
                              const std::vector<bool>& jobRan, const build::Manifest& before,
                              const std::function<bool(const std::string&)>& sceneExists);

}  // namespace cgem::app
