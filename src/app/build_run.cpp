#include "app/build_run.hpp"

#include "app/build_plan.hpp"
#include "build/fingerprint.hpp"
#include "build/job_runner.hpp"
#include "build/leftovers.hpp"
#include "build/manifest.hpp"
#include "build/output_lock.hpp"
#include "build/sha256.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/helper_paths.hpp"
#include "scene/load_yaml.hpp"
#include "text/typesetter.hpp"

#include <algorithm>
#include <fstream>
#include <ostream>
#include <thread>

namespace cgem::app {

namespace fs = std::filesystem;
using build::ManifestEntry;

namespace {

constexpr const char* kManifestName = "manifest.json";
constexpr const char* kPageName = "index.html";

// Scene files in command-line order, a directory's *.yaml sorted by name.
std::vector<fs::path> sceneFiles(const std::vector<std::string>& inputs) {
    std::vector<fs::path> out;
    for (const std::string& in : inputs.empty() ? std::vector<std::string>{"scenes"} : inputs) {
        std::error_code ec;
        if (fs::is_directory(in, ec)) {
            std::vector<fs::path> found;
            for (const auto& e : fs::directory_iterator(in))
                if (e.path().extension() == ".yaml" && e.is_regular_file()) found.push_back(e.path());
            std::sort(found.begin(), found.end());
            if (found.empty()) throw InputError("build: no scenes (*.yaml) in " + in);
            out.insert(out.end(), found.begin(), found.end());
        } else if (fs::is_regular_file(in, ec)) {
            out.emplace_back(in);
        } else {
            throw InputError("build: no such scene or directory: " + in);
        }
    }
    return out;
}

// What renders: this program when it is cgem-media, else the cgem-media it
// would hand media commands to (a test binary runs builds too).
fs::path mediaProgram() {
    fs::path self = fs::read_symlink("/proc/self/exe");
    if (self.filename() == "cgem-media") return self;
    const std::vector<fs::path> tried = helperCandidates("cgem-media");
    std::error_code ec;
    for (const fs::path& p : tried)
        if (fs::exists(p, ec)) return p;
    throw RuntimeError("build: cgem-media not found " + lookedFor(tried));
}

// The folders the stills go into, made if missing, never a link (to a
// folder elsewhere: the stills would be written through it, over whatever
// files that folder holds).
void makeStillFolders(const fs::path& outDir) {
    std::error_code ec;
    for (const char* sub : {"figures", "posters"}) {
        if (fs::is_symlink(fs::symlink_status(outDir / sub, ec)))
            throw InputError(
                "build: " + (outDir / sub).string() +
                " is a symbolic link; cgem build writes only into folders of its own there (remove the link)");
        fs::create_directories(outDir / sub, ec);
        if (ec) throw RuntimeError("build: cannot create " + (outDir / sub).string() + ": " + ec.message());
    }
}

BuildFingerprints fingerprints(const fs::path& program) {
    BuildFingerprints prints;
    prints.shared["cgem"] = build::filesFingerprint({program});
    prints.shared["libraries"] = build::loadedLibrariesFingerprint();
    try {
        std::vector<fs::path> fonts;
        for (const std::string& f : text::Typesetter::defaultFonts().byStyle) fonts.emplace_back(f);
        prints.shared["fonts"] = build::filesFingerprint(fonts);
    } catch (const RuntimeError&) {
        prints.shared["fonts"] = "missing";  // scenes with labels will say so when they render
    }
    std::vector<fs::path> plugin;
    std::error_code ec;
    for (const fs::path& p : helperCandidates("cgem-imageio.so"))
        if (fs::exists(p, ec)) {
            plugin.push_back(p);
            break;
        }
    prints.plugin = build::filesFingerprint(plugin);
    return prints;
}

// A PNG's size from its IHDR (the sheet's size is known only once it is made).
std::pair<int, int> pngSize(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    unsigned char h[24] = {};
    if (!in.read(reinterpret_cast<char*>(h), sizeof h)) return {0, 0};
    auto be32 = [&](int at) { return int(h[at]) << 24 | int(h[at + 1]) << 16 | int(h[at + 2]) << 8 | int(h[at + 3]); };
    return {be32(16), be32(20)};
}

// Why an output must be made again, or "" when its file is the one its key asks for.
std::string whyRender(const fs::path& outDir, const fs::path& file, const ManifestEntry& planned,
                      const ManifestEntry* before, bool force) {
    if (force) return "--force";
    if (!before) return "new";
    if (before->key != planned.key) {
        std::string changed;
        for (const auto& [name, value] : planned.keyParts) {
            const auto it = before->keyParts.find(name);
            if (it == before->keyParts.end() || it->second != value) changed += (changed.empty() ? "" : ", ") + name;
        }
        return (changed.empty() ? std::string("key") : changed) + " changed";
    }
    switch (build::outputFileState(outDir, planned.path)) {
        case build::OutputFileState::Missing: return "file missing";
        case build::OutputFileState::NotARegularFile: return "not a regular file";
        case build::OutputFileState::RegularFile: break;
    }
    std::error_code ec;
    if (static_cast<std::int64_t>(fs::file_size(file, ec)) != before->bytes ||
        build::sha256OfFile(file) != before->sha256)
        return "file differs from the manifest";
    return "";
}

// The temporaries killed renders left beside these paths (relative to outDir).
std::vector<fs::path> leftoversBeside(const fs::path& outDir, const std::vector<const build::Manifest*>& manifests,
                                      const BuildPlan* plan = nullptr) {
    std::vector<std::string> paths;
    if (plan)
        for (const PlannedOutput& o : plan->outputs) paths.push_back(o.entry.path);
    for (const build::Manifest* m : manifests)
        for (const ManifestEntry& e : m->outputs) paths.push_back(e.path);
    return build::abandonedTemporaries(outDir, paths);
}

// Runs the scheduled jobs, then the sheet when all of them succeeded,
// recording the bytes and SHA-256 of what each made into `plan`.
void runScheduled(BuildPlan& plan, const Reasons& reasons, const JobSchedule& schedule, int parallel,
                  std::vector<bool>& jobOk, std::vector<bool>& jobRan, int& stopSignal) {
    auto record = [&](std::size_t job) {
        for (std::size_t i = 0; i < plan.outputs.size(); ++i) {
            PlannedOutput& o = plan.outputs[i];
            if (o.job != job || reasons[i].empty()) continue;
            o.entry.bytes = static_cast<std::int64_t>(fs::file_size(o.file));
            o.entry.sha256 = build::sha256OfFile(o.file);
            if (o.entry.kind == "sheet") std::tie(o.entry.width, o.entry.height) = pngSize(o.file);
        }
    };
    auto run = [&](const std::vector<std::size_t>& which) {
        std::vector<build::Job> batch;
        batch.reserve(which.size());
        for (std::size_t j : which) batch.push_back(schedule.jobs[j]);
        // Every job makes other files: one that fails is no reason to skip the rest.
        build::runJobs(
            batch, parallel, build::AfterFailure::KeepGoing,
            [&](std::size_t i, const build::JobResult& r) {
                jobOk[which[i]] = r.ok();
                jobRan[which[i]] = true;
                if (r.ok()) record(which[i]);
            },
            stopSignal);
    };
    run(schedule.order);
    const bool failed =
        std::any_of(schedule.order.begin(), schedule.order.end(), [&](std::size_t j) { return !jobOk[j]; });
    if (schedule.sheetNeeded && !failed && stopSignal == 0) run({*plan.sheetJob});
}

// The gallery page, from what the manifest now lists: written when its text
// changes, its key its own contents. Returns its manifest entry.
ManifestEntry writePage(const build::Manifest& next, const build::Manifest& before, const BuildOptions& options,
                        std::ostream& out) {
    const fs::path outDir = options.outDir;
    std::error_code ec;
    const std::string html = build::galleryHtml(
        galleryOf(next, options.course, [&](const std::string& path) { return fs::exists(outDir / path, ec); }));
    ManifestEntry e;
    e.path = kPageName;
    e.kind = "page";
    e.codec = "html";
    e.sha256 = build::sha256Hex(html);
    e.bytes = static_cast<std::int64_t>(html.size());
    e.keyParts["contents"] = e.sha256;
    e.key = contentKey(e.keyParts);
    const std::string why = whyRender(outDir, outDir / kPageName, e, before.find(kPageName), options.force);
    if (why.empty()) {
        out << "unchanged " << kPageName << "\n";
    } else {
        writeFileAtomically(outDir / kPageName, reinterpret_cast<const unsigned char*>(html.data()), html.size(),
                            "gallery page");
        out << "wrote     " << kPageName << " (" << why << ")\n";
    }
    return e;
}

}  // namespace

BuildOutcome runBuild(const BuildOptions& options, std::ostream& out, std::ostream& err) {
    const fs::path outDir = options.outDir;
    const fs::path program = mediaProgram();
    // The scenes are loaded and planned before anything is made or locked:
    // a bad scene or output fails with nothing changed in outDir.
    std::vector<SceneInput> scenes;
    for (const fs::path& path : sceneFiles(options.inputs)) {
        SceneInput in{path, {}, {}};
        in.scene = scene::loadSceneFile(
            path.string(), [](const std::string&) {}, &in.bytes);
        scenes.push_back(std::move(in));
    }
    BuildPlan plan = planBuild(scenes, outDir, program, options.fo, fingerprints(program));
    makeStillFolders(outDir);
    // Held to the end: the manifest is read, the outputs made and it is
    // written back with no other build in between.
    const build::OutputLock lock(outDir, build::OutputLock::Mode::Exclusive, [&] {
        err << "build: waiting for another cgem build into " << outDir.string() << " to finish\n";
        err.flush();
    });

    // What to make: an output whose key, file and manifest agree is skipped;
    // a render runs when any of its outputs is needed (it writes them all).
    const fs::path manifestFile = outDir / kManifestName;
    const build::Manifest before = build::readManifest(manifestFile);
    // What a killed render left (nothing is writing it: this build holds the folder's lock).
    for (const fs::path& t : leftoversBeside(outDir, {&before}, &plan)) {
        build::removeTemporary(t);
        out << "removed   " << relativeTo(t, outDir) << " (a temporary a killed render left)\n";
    }
    Reasons reasons;
    for (const PlannedOutput& o : plan.outputs)
        reasons.push_back(whyRender(outDir, o.file, o.entry, before.find(o.entry.path), options.force));
    const JobSchedule schedule = scheduleJobs(plan, reasons);
    for (std::size_t i = 0; i < plan.outputs.size(); ++i)
        if (reasons[i].empty())
            out << "unchanged " << plan.outputs[i].entry.path << "\n";
        else
            out << "render    " << plan.outputs[i].entry.path << " (" << reasons[i] << ")\n";
    out.flush();

    BuildOutcome outcome;
    std::vector<bool> jobOk(plan.jobs.size(), false), jobRan(plan.jobs.size(), false);
    const int parallel =
        options.jobs > 0 ? options.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    runScheduled(plan, reasons, schedule, parallel, jobOk, jobRan, outcome.stopSignal);

    std::error_code ec;
    ManifestUpdate update = updateManifest(plan, reasons, jobOk, jobRan, before,
                                           [&](const std::string& scene) { return fs::exists(outDir / scene, ec); });
    for (const std::string& line : update.report) out << line << "\n";
    update.next.outputs.push_back(writePage(update.next, before, options, out));
    build::writeManifest(manifestFile, update.next);
    out << "build: " << update.made << " rendered, " << update.kept << " unchanged, " << update.lost << " not made; "
        << manifestFile.string() << "\n";
    outcome.made = update.made;
    outcome.kept = update.kept;
    outcome.lost = update.lost;
    return outcome;
}

bool checkBuild(const std::string& outDirName, std::ostream& out, std::ostream& err) {
    const fs::path outDir = outDirName;
    const fs::path manifestFile = outDir / kManifestName;
    std::error_code ec;
    const build::OutputLock lock(outDir, build::OutputLock::Mode::Shared, [&] {
        err << "build --check: waiting for the cgem build into " << outDir.string() << " to finish\n";
    });
    if (!fs::exists(manifestFile, ec)) {
        err << "build --check: no " << manifestFile.string() << " (run cgem build first)\n";
        return false;
    }
    const build::Manifest m = build::readManifest(manifestFile);
    int bad = 0;
    for (const ManifestEntry& e : m.outputs) {
        const fs::path f = outDir / e.path;
        switch (build::outputFileState(outDir, e.path)) {
            case build::OutputFileState::Missing: err << "missing: " << e.path << "\n", ++bad; continue;
            // Never opened: a FIFO would hang, a link lead out.
            case build::OutputFileState::NotARegularFile:
                err << "not a regular file: " << e.path << "\n", ++bad;
                continue;
            case build::OutputFileState::RegularFile: break;
        }
        const auto bytes = static_cast<std::int64_t>(fs::file_size(f, ec));
        const std::string sha = build::sha256OfFile(f);
        if (bytes != e.bytes || sha != e.sha256) {
            err << "differs: " << e.path << " (" << bytes << " bytes, sha256 " << sha << "; the manifest says "
                << e.bytes << " bytes, " << e.sha256 << ")\n";
            ++bad;
        }
    }
    const std::vector<fs::path> leftovers = leftoversBeside(outDir, {&m});
    for (const fs::path& t : leftovers)
        err << "stale temporary: " << relativeTo(t, outDir)
            << " (a killed render left it; the next cgem build removes it)\n";
    if (bad > 0)
        err << "build --check: " << bad << " of " << m.outputs.size() << " files do not match " << manifestFile.string()
            << "\n";
    if (!leftovers.empty())
        err << "build --check: " << leftovers.size() << " stale temporaries in " << outDir.string() << "\n";
    if (bad > 0 || !leftovers.empty()) return false;
    out << "build --check: " << m.outputs.size() << " files match " << manifestFile.string() << "\n";
    return true;
}

}  // namespace cgem::app
