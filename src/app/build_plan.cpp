#include "app/build_plan.hpp"

#include "build/sha256.hpp"
#include "core/error.hpp"
#include "core/utf8.hpp"
#include "encode/frame_sink.hpp"
#include "scene/render_identity.hpp"

#include <algorithm>
#include <cstdio>
#include <set>

namespace cgem::app {

namespace fs = std::filesystem;
using build::ManifestEntry;

namespace {

constexpr const char* kVersionTag = "cgem build 1";  // bump when what keys cover changes
constexpr const char* kSheetName = "contact-sheet.png";

std::string codecOf(const std::string& path, const std::string& codec) {
    const encode::CodecChoice choice = encode::codecFor(path, codec);
    if (!choice.formatKnown) throw InputError("build: cannot tell the format of output " + path);
    if (choice.codec.empty()) throw InputError("build: codec \"" + codec + "\" cannot go into " + path);
    return choice.codec;
}

// The frame options a job is given: a render's all of them; a still's (a
// poster) all but --fps, which `still` has no use for (its time is given).
std::vector<std::string> frameArgs(const FrameOptions& fo, bool withFps = true) {
    std::vector<std::string> a;
    if (!fo.quality.empty()) a.insert(a.end(), {"-q", fo.quality});
    if (!fo.size.empty()) a.insert(a.end(), {"--size", fo.size});
    if (withFps && fo.fps > 0) a.insert(a.end(), {"--fps", std::to_string(fo.fps)});
    return a;
}

// Builds the plan scene by scene; the figures, and the posters, are each one
// `still` of several scenes (one process loads the image plugin, some 0.4 s
// of a still's 0.9, for all of them), made when the first asks.
class Planner {
public:
    Planner(const fs::path& outDir, const fs::path& program, const FrameOptions& fo, const BuildFingerprints& prints)
        : outDir_(outDir), program_(program), fo_(fo), prints_(prints) {}

    void addScene(const SceneInput& in) {
        const std::string name = in.path.stem().string();
        const std::string sceneKey = build::sha256Hex(scene::renderIdentity(in.bytes));
        if (name.rfind("figure-", 0) == 0)
            addFigure(in, name, sceneKey);
        else
            addAnimation(in, name, sceneKey);
    }

    BuildPlan finish() {
        addSheet();
        std::set<std::string> seen;
        for (const PlannedOutput& o : plan_.outputs)
            if (!seen.insert(o.entry.path).second)
                throw InputError("build: two outputs write " + o.entry.path +
                                 " (give the scenes different settings.output)");
        return std::move(plan_);
    }

private:
    // One output of scene `in`, made by `job`; `how` is what of its command
    // decides its bytes (its key's "command" part).
    PlannedOutput& add(const SceneInput& in, const std::string& sceneKey, const fs::path& file,
                       const std::string& codec, const std::string& kind, const std::vector<std::string>& how,
                       const scene::Settings& s, long long frames, std::size_t job) {
        PlannedOutput o;
        o.file = file;
        o.job = job;
        ManifestEntry& e = o.entry;
        e.path = relativeTo(file, outDir_);
        if (const std::string why = build::whyNotAnOutputPath(e.path); !why.empty())
            throw InputError(in.path.string() + ": cgem build writes inside " + outDir_.string() + " only; output " +
                             file.string() + " is not in it");
        e.scene = relativeTo(in.path, outDir_);
        // The manifest and the page are UTF-8 text: a name that is not
        // could be neither written nor linked as it is.
        for (const std::string& name : {e.path, e.scene})
            if (!isValidUtf8(name))
                throw InputError("build: " + name +
                                 " is not a UTF-8 name; the manifest and gallery are UTF-8 "
                                 "text (rename the scene, or its settings.output)");
        e.kind = kind;
        e.codec = codec;
        e.width = s.width;
        e.height = s.height;
        e.fps = s.fps;
        e.frames = frames;
        e.durationSec = kind == "video" ? static_cast<double>(frames) / s.fps : 0.0;
        e.alt = in.scene.alt;
        e.keyParts = prints_.shared;
        if (kind == "figure") e.keyParts["plugin"] = prints_.plugin;
        e.keyParts["scene"] = sceneKey;
        build::Sha256 command;
        command.addField(e.path);
        for (const std::string& a : how) command.addField(a);
        e.keyParts["command"] = command.hex();
        e.key = contentKey(e.keyParts);
        plan_.outputs.push_back(std::move(o));
        return plan_.outputs.back();
    }

    std::size_t stillsJob(std::optional<std::size_t>& job, const std::vector<std::string>& options, const char* dir) {
        if (!job) {
            job = newJob({program_.string(), "still"}, 1);
            std::vector<std::string>& argv = plan_.jobs[*job].argv;
            argv.insert(argv.end(), options.begin(), options.end());
            argv.insert(argv.end(), {"-o", (outDir_ / dir).string() + "/"});
        }
        return *job;
    }

    std::size_t newJob(std::vector<std::string> argv, long long frames) {
        plan_.jobs.push_back(build::Job{std::move(argv)});
        plan_.jobFrames.push_back(frames);
        return plan_.jobs.size() - 1;
    }

    void addFigure(const SceneInput& in, const std::string& name, const std::string& sceneKey) {
        const fs::path file = outDir_ / "figures" / (name + ".png");
        // Print figures are single frames: MSAA's finer edges cost nothing that matters.
        const std::size_t job = stillsJob(figures_, {"--aa", "msaa"}, "figures");
        PlannedOutput& o =
            add(in, sceneKey, file, "png", "figure", {"still", "--aa", "msaa"}, in.scene.settings, 1, job);
        o.arguments = {in.path.string()};
        sheetFigures_.push_back(file);
        sheetInputsKey_ += o.entry.key;
    }

    void addAnimation(const SceneInput& in, const std::string& name, const std::string& sceneKey) {
        scene::Settings s = in.scene.settings;
        applyFrameOptions(fo_, s);
        const long long frames = scene::frameCount(s);
        std::vector<encode::OutputRequest> requests;
        for (const std::string& o : s.outputs) requests.push_back(encode::parseOutputArgument(o));
        // The lesson's default: H.264 and VP9 (what every browser plays), one render.
        if (requests.empty()) {
            requests.push_back({(outDir_ / (name + ".mp4")).string(), ""});
            requests.push_back({(outDir_ / (name + ".webm")).string(), ""});
        }
        std::vector<std::string> argv = {program_.string(), "render", in.path.string()};
        for (const std::string& a : frameArgs(fo_)) argv.push_back(a);
        const std::size_t job = newJob(argv, frames);
        std::set<std::string> captionFiles;
        for (const encode::OutputRequest& r : requests) {
            if (!r.path.empty() && (r.path.back() == '/' || r.path == "-"))
                throw InputError(in.path.string() + ": cgem build writes files; output " + r.path +
                                 " is for cgem render");
            const std::string codec = codecOf(r.path, r.codec);
            std::vector<std::string> how = {"render", codec};
            for (const std::string& a : frameArgs(fo_)) how.push_back(a);
            const std::vector<std::string> videoArguments = {"-o", codec + ":" + r.path};
            add(in, sceneKey, r.path, codec, "video", how, s, frames, job).arguments = videoArguments;
            // Its captions, written by the same render beside it (one file
            // for a.mp4 and a.webm): remade by rendering this video again.
            const std::string vtt = encode::captionsPathFor(r.path);
            if (!in.scene.captions.empty() && encode::captionsBesideVideo(r.path) && captionFiles.insert(vtt).second) {
                PlannedOutput& c = add(in, sceneKey, vtt, "webvtt", "captions", {"captions"}, s,
                                       static_cast<long long>(in.scene.captions.size()), job);
                c.entry.durationSec = s.durationSec;
                c.arguments = videoArguments;
            }
        }
        addPoster(in, name, sceneKey, s, frames);
        sheetScenes_.push_back(in.path);
        sheetInputsKey_ += sceneKey;
    }

    // The poster: the middle frame, as the contact sheet shows it.
    void addPoster(const SceneInput& in, const std::string& name, const std::string& sceneKey, const scene::Settings& s,
                   long long frames) {
        const fs::path file = outDir_ / "posters" / (name + ".png");
        char time[40];
        // The middle frame's index (an integer), at its time.
        // NOLINTNEXTLINE(bugprone-integer-division)
        std::snprintf(time, sizeof time, "%.17g", static_cast<double>(frames / 2) / s.fps);
        std::vector<std::string> how = {"still", "--time", time};
        for (const std::string& a : frameArgs(fo_)) how.push_back(a);
        const std::size_t job = stillsJob(posters_, frameArgs(fo_, false), "posters");
        add(in, sceneKey, file, "png", "poster", how, s, 1, job).arguments = {in.path.string() + "@" + time};
    }

    // The contact sheet: every animation's middle frame and every figure.
    void addSheet() {
        if (sheetScenes_.empty() && sheetFigures_.empty()) return;
        const fs::path file = outDir_ / kSheetName;
        std::vector<std::string> argv = {program_.string(), "sheet"};
        for (const fs::path& s : sheetScenes_) argv.push_back(s.string());
        for (const fs::path& f : sheetFigures_) argv.push_back(f.string());
        for (const char* a : {"-o", file.c_str(), "--columns", "4"}) argv.emplace_back(a);
        plan_.sheetJob = newJob(argv, 0);
        PlannedOutput o;
        o.file = file;
        o.job = *plan_.sheetJob;
        ManifestEntry& e = o.entry;
        e.path = relativeTo(file, outDir_);
        e.kind = "sheet";
        e.codec = "png";
        e.frames = 1;
        e.keyParts = prints_.shared;
        e.keyParts["plugin"] = prints_.plugin;
        e.keyParts["scene"] = build::sha256Hex(sheetInputsKey_);
        e.keyParts["command"] = build::sha256Hex("sheet --columns 4");
        e.key = contentKey(e.keyParts);
        plan_.outputs.push_back(std::move(o));
    }

    const fs::path& outDir_;
    const fs::path& program_;
    const FrameOptions& fo_;
    const BuildFingerprints& prints_;
    BuildPlan plan_;
    std::optional<std::size_t> figures_, posters_;
    std::vector<fs::path> sheetScenes_, sheetFigures_;
    std::string sheetInputsKey_;
};

}  // namespace

std::string relativeTo(const fs::path& p, const fs::path& dir) {
    return fs::absolute(p).lexically_normal().lexically_relative(fs::absolute(dir).lexically_normal()).generic_string();
}

std::string contentKey(const std::map<std::string, std::string>& parts) {
    build::Sha256 h;
    h.addField(kVersionTag);
    for (const auto& [name, value] : parts) h.addField(name).addField(value);  // std::map: a fixed order
    return h.hex();
}

BuildPlan planBuild(const std::vector<SceneInput>& scenes, const fs::path& outDir, const fs::path& program,
                    const FrameOptions& fo, const BuildFingerprints& prints) {
    Planner planner(outDir, program, fo, prints);
    for (const SceneInput& in : scenes) planner.addScene(in);
    return planner.finish();
}

JobSchedule scheduleJobs(const BuildPlan& plan, const Reasons& reasons) {
    JobSchedule s;
    s.jobs = plan.jobs;
    std::vector<bool> needed(plan.jobs.size(), false);
    // A job makes only the outputs that are needed: a render's -o, a
    // still's scene (a video and its captions ask for the same -o once).
    for (std::size_t i = 0; i < plan.outputs.size(); ++i) {
        const PlannedOutput& o = plan.outputs[i];
        if (reasons[i].empty()) continue;
        needed[o.job] = true;
        std::vector<std::string>& argv = s.jobs[o.job].argv;
        if (!o.arguments.empty() &&
            std::search(argv.begin(), argv.end(), o.arguments.begin(), o.arguments.end()) == argv.end())
            argv.insert(argv.end(), o.arguments.begin(), o.arguments.end());
    }
    // The sheet waits for the figures: it runs after everything else.
    for (std::size_t j = 0; j < plan.jobs.size(); ++j)
        if (needed[j] && j != plan.sheetJob) s.order.push_back(j);
    std::stable_sort(s.order.begin(), s.order.end(),
                     [&](std::size_t a, std::size_t b) { return plan.jobFrames[a] > plan.jobFrames[b]; });
    s.sheetNeeded = plan.sheetJob && needed[*plan.sheetJob];
    return s;
}

ManifestUpdate updateManifest(const BuildPlan& plan, const Reasons& reasons, const std::vector<bool>& jobOk,
                              const std::vector<bool>& jobRan, const build::Manifest& before,
                              const std::function<bool(const std::string&)>& sceneExists) {
    ManifestUpdate u;
    std::set<std::string> planned, builtScenes;
    for (std::size_t i = 0; i < plan.outputs.size(); ++i) {
        const PlannedOutput& o = plan.outputs[i];
        planned.insert(o.entry.path);
        if (!o.entry.scene.empty()) builtScenes.insert(o.entry.scene);
        const ManifestEntry* old = before.find(o.entry.path);
        if (reasons[i].empty() && old) {
            u.next.outputs.push_back(*old);
            ++u.kept;
        } else if (!reasons[i].empty() && jobOk[o.job]) {
            u.next.outputs.push_back(o.entry);
            ++u.made;
        } else {
            if (old) u.next.outputs.push_back(*old);
            u.report.push_back(
                "not made  " + o.entry.path +
                (jobRan[o.job] ? " (its render failed)" : " (not started: the build failed or was stopped first)"));
            ++u.lost;
        }
    }
    // Entries of scenes this build did not plan are kept while their scenes
    // exist; one this build planned something else for (its output moved)
    // is dropped, so the manifest lists only what the scene now makes. (The
    // sheet, of no scene, has one path: planned whenever there is one.)
    for (const ManifestEntry& e : before.outputs) {
        if (planned.count(e.path) || e.kind == "page") continue;
        if (builtScenes.count(e.scene)) {
            u.report.push_back("dropped   " + e.path + " (" + e.scene + " no longer makes it)");
            continue;
        }
        if (e.scene.empty() || sceneExists(e.scene)) u.next.outputs.push_back(e);
    }
    return u;
}

}  // namespace cgem::app
