#include "cli/build_command.hpp"

#include "build/fingerprint.hpp"
#include "build/gallery.hpp"
#include "build/job_runner.hpp"
#include "build/leftovers.hpp"
#include "build/manifest.hpp"
#include "build/output_lock.hpp"
#include "build/sha256.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/helper_paths.hpp"
#include "core/utf8.hpp"
#include "encode/frame_sink.hpp"
#include "encode/video_formats.hpp"
#include "scene/load_yaml.hpp"
#include "scene/render_identity.hpp"
#include "scene/scene.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <ostream>
#include <set>
#include <sstream>
#include <thread>

namespace cgem::cli {

namespace fs = std::filesystem;
using build::ManifestEntry;

namespace {

constexpr const char* kVersionTag = "cgem build 1";  // bump when what keys cover changes
constexpr const char* kManifestName = "manifest.json";
constexpr const char* kSheetName = "contact-sheet.png";
constexpr const char* kPageName = "index.html";

struct Output {
    fs::path file;  // where the child writes it
    fs::path outDir;  // the build's --out, which entry.path is relative to
    std::vector<std::string>
        arguments;  // what its job adds for it: a render's ("-o", "h264:PATH"), a still's SCENE[@T]
    ManifestEntry entry;  // what the manifest will say (sha256 and bytes once made)
    std::size_t job = 0;  // which render makes it
    std::string reason;  // why it is rendered; empty: skipped
};

std::string relativeTo(const fs::path& p, const fs::path& dir) {
    return fs::absolute(p).lexically_normal().lexically_relative(fs::absolute(dir).lexically_normal()).generic_string();
}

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

std::string codecOf(const std::string& path, const std::string& codec) {
    const encode::ContainerSpec* container = encode::findContainer(path);
    if (!container) throw InputError("build: cannot tell the format of output " + path);
    const encode::CodecSpec* spec = encode::findCodec(*container, codec);
    if (!spec) throw InputError("build: codec \"" + codec + "\" cannot go into " + path);
    return std::string(spec->names.front());
}

// The frame options a job is given: a render's all of them; a still's (a
// poster) all but --fps, which `still` has no use for (its time is given).
std::vector<std::string> frameArgs(const app::FrameOptions& fo, bool withFps = true) {
    std::vector<std::string> a;
    if (!fo.quality.empty()) a.insert(a.end(), {"-q", fo.quality});
    if (!fo.size.empty()) a.insert(a.end(), {"--size", fo.size});
    if (withFps && fo.fps > 0) a.insert(a.end(), {"--fps", std::to_string(fo.fps)});
    return a;
}

// A PNG's size from its IHDR (the sheet's size is known only once it is made).
std::pair<int, int> pngSize(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    unsigned char h[24] = {};
    if (!in.read(reinterpret_cast<char*>(h), sizeof h)) return {0, 0};
    auto be32 = [&](int at) { return int(h[at]) << 24 | int(h[at + 1]) << 16 | int(h[at + 2]) << 8 | int(h[at + 3]); };
    return {be32(16), be32(20)};
}

std::string joinedKey(const std::map<std::string, std::string>& parts) {
    build::Sha256 h;
    h.addField(kVersionTag);
    for (const auto& [name, value] : parts) h.addField(name).addField(value);  // std::map: a fixed order
    return h.hex();
}

// Why an output must be made again, or "" when its file is the one its key asks for.
std::string whyRender(const Output& o, const ManifestEntry* before, bool force) {
    if (force) return "--force";
    if (!before) return "new";
    if (before->key != o.entry.key) {
        std::string changed;
        for (const auto& [name, value] : o.entry.keyParts) {
            const auto it = before->keyParts.find(name);
            if (it == before->keyParts.end() || it->second != value) changed += (changed.empty() ? "" : ", ") + name;
        }
        return (changed.empty() ? std::string("key") : changed) + " changed";
    }
    switch (build::outputFileState(o.outDir, o.entry.path)) {
        case build::OutputFileState::Missing: return "file missing";
        case build::OutputFileState::NotARegularFile: return "not a regular file";
        case build::OutputFileState::RegularFile: break;
    }
    std::error_code ec;
    if (static_cast<std::int64_t>(fs::file_size(o.file, ec)) != before->bytes ||
        build::sha256OfFile(o.file) != before->sha256)
        return "file differs from the manifest";
    return "";
}

std::string downloadLabel(const std::string& codec, const std::string& path) {
    const std::string ext = fs::path(path).extension().string();
    if (codec == "h264") return "MP4 (H.264)";
    if (codec == "hevc") return "MP4 (HEVC)";
    if (codec == "vp9") return "WebM (VP9)";
    if (codec == "av1") return "WebM (AV1)";
    if (codec == "cinepak") return "AVI (Cinepak)";
    if (codec == "msmpeg4v3") return "AVI (Microsoft MPEG-4)";
    if (codec == "divx") return "AVI (DivX)";
    if (codec == "gif") return "GIF";
    return ext.empty() ? codec : ext.substr(1);
}

// The page's contents from the manifest: per animation scene its videos (WebM,
// then MP4, to play), captions, poster and downloads, with the handout's AVI
// sets where render-avi-sets.sh made them; the figures; the sheet.
build::Gallery galleryOf(const build::Manifest& m, const fs::path& outDir) {
    build::Gallery g;
    g.title = "Rotation About an Arbitrary Axis";
    std::error_code ec;
    std::map<std::string, std::vector<const ManifestEntry*>> byScene;
    std::vector<std::string> sceneOrder;
    for (const ManifestEntry& e : m.outputs) {
        if (e.kind == "figure") {
            g.figures.push_back({fs::path(e.scene).stem().string(),
                                 build::titleFromName(fs::path(e.scene).stem().string()), e.alt, e.path, e.width,
                                 e.height});
        } else if (e.kind == "sheet") {
            g.sheets.push_back(
                {"contact-sheet", "Every animation's middle frame and every figure",
                 "A grid of every animation's middle frame and every figure, each captioned with its scene's name",
                 e.path, e.width, e.height});
        } else if (!e.scene.empty()) {
            if (!byScene.count(e.scene)) sceneOrder.push_back(e.scene);
            byScene[e.scene].push_back(&e);
        }
    }
    std::sort(sceneOrder.begin(), sceneOrder.end());
    for (const std::string& scene : sceneOrder) {
        build::GalleryVideo v;
        v.id = fs::path(scene).stem().string();
        v.title = build::titleFromName(v.id);
        const ManifestEntry* first = nullptr;
        for (const char* ext : {".webm", ".mp4"})
            for (const ManifestEntry* e : byScene[scene])
                if (e->kind == "video" && fs::path(e->path).extension() == ext) {
                    v.sources.push_back({"", e->path});
                    if (!first) first = e;
                }
        for (const ManifestEntry* e : byScene[scene]) {
            if (e->kind == "video") v.downloads.push_back({downloadLabel(e->codec, e->path), e->path});
            if (e->kind == "captions" && v.captions.empty())
                v.captions = e->path, v.captionCount = static_cast<int>(e->frames);
            if (e->kind == "poster") v.poster = e->path;
            if (!e->alt.empty()) v.alt = e->alt;
        }
        if (!first) continue;  // a scene with no video a browser plays (GIF only, say)
        v.durationSec = first->durationSec;
        v.width = first->width;
        v.height = first->height;
        for (const auto& [dir, label] : std::vector<std::pair<std::string, std::string>>{
                 {"cinepak", "Cinepak AVI"}, {"msmpeg4", "Microsoft MPEG-4 AVI"}, {"divx", "DivX AVI"}}) {
            const std::string path = dir + "/" + v.id + ".avi";
            if (fs::exists(outDir / path, ec)) v.downloads.push_back({label, path});
        }
        g.videos.push_back(std::move(v));
    }
    for (const auto& [file, label] : std::vector<std::pair<std::string, std::string>>{
             {"MicrosoftMPEG4.zip", "Microsoft MPEG-4 set (zip)"}, {"DivxMPEG4.zip", "DivX MPEG-4 set (zip)"}})
        if (fs::exists(outDir / file, ec)) g.sets.push_back({label, file});
    return g;
}

// What renders: this program when it is cgem-media, else the cgem-media it
// would hand media commands to (a test binary runs builds too).
fs::path mediaProgram() {
    const fs::path self = fs::read_symlink("/proc/self/exe");
    if (self.filename() == "cgem-media") return self;
    const std::vector<fs::path> tried = helperCandidates("cgem-media");
    std::error_code ec;
    for (const fs::path& p : tried)
        if (fs::exists(p, ec)) return p;
    throw RuntimeError("build: cgem-media not found " + lookedFor(tried));
}

int checkAgainstManifest(const fs::path& outDir, std::ostream& out, std::ostream& err) {
    const fs::path manifestFile = outDir / kManifestName;
    std::error_code ec;
    const build::OutputLock lock(outDir, build::OutputLock::Mode::Shared, [&] {
        err << "build --check: waiting for the cgem build into " << outDir.string() << " to finish\n";
    });
    if (!fs::exists(manifestFile, ec)) {
        err << "build --check: no " << manifestFile.string() << " (run cgem build first)\n";
        return 1;
    }
    const build::Manifest m = build::readManifest(manifestFile);
    int bad = 0;
    for (const ManifestEntry& e : m.outputs) {
        const fs::path f = outDir / e.path;
        const build::OutputFileState state = build::outputFileState(outDir, e.path);
        if (state == build::OutputFileState::Missing) {
            err << "missing: " << e.path << "\n";
            ++bad;
            continue;
        }
        if (state == build::OutputFileState::NotARegularFile) {  // never opened: a FIFO would hang, a link lead out
            err << "not a regular file: " << e.path << "\n";
            ++bad;
            continue;
        }
        const auto bytes = static_cast<std::int64_t>(fs::file_size(f, ec));
        const std::string sha = build::sha256OfFile(f);
        if (bytes != e.bytes || sha != e.sha256) {
            err << "differs: " << e.path << " (" << bytes << " bytes, sha256 " << sha << "; the manifest says "
                << e.bytes << " bytes, " << e.sha256 << ")\n";
            ++bad;
        }
    }
    std::vector<std::string> paths;
    for (const ManifestEntry& e : m.outputs) paths.push_back(e.path);
    const std::vector<fs::path> leftovers = build::abandonedTemporaries(outDir, paths);
    for (const fs::path& t : leftovers)
        err << "stale temporary: " << relativeTo(t, outDir)
            << " (a killed render left it; the next cgem build removes it)\n";
    if (bad > 0 || !leftovers.empty()) {
        if (bad > 0)
            err << "build --check: " << bad << " of " << m.outputs.size() << " files do not match "
                << manifestFile.string() << "\n";
        if (!leftovers.empty())
            err << "build --check: " << leftovers.size() << " stale temporaries in " << outDir.string() << "\n";
        return 1;
    }
    out << "build --check: " << m.outputs.size() << " files match " << manifestFile.string() << "\n";
    return 0;
}

}  // namespace

int cmdBuild(const BuildOptions& options, std::ostream& out, std::ostream& err) {
    const fs::path outDir = options.outDir;
    if (options.check) return checkAgainstManifest(outDir, out, err);

    const std::vector<fs::path> scenes = sceneFiles(options.inputs);
    const fs::path self = mediaProgram();
    std::error_code ec;
    for (const char* sub : {"figures", "posters"}) {
        // A link there (to a folder elsewhere) would have the stills written
        // through it, over whatever files that folder holds.
        if (fs::is_symlink(fs::symlink_status(outDir / sub, ec)))
            throw InputError(
                "build: " + (outDir / sub).string() +
                " is a symbolic link; cgem build writes only into folders of its own there (remove the link)");
        fs::create_directories(outDir / sub, ec);
        if (ec) throw RuntimeError("build: cannot create " + (outDir / sub).string() + ": " + ec.message());
    }
    // Held to the end: the manifest is read, the outputs made and it is
    // written back with no other build in between.
    const build::OutputLock lock(outDir, build::OutputLock::Mode::Exclusive, [&] {
        err << "build: waiting for another cgem build into " << outDir.string() << " to finish\n";
        err.flush();
    });

    // What every output's key shares: the program, its libraries, the fonts,
    // the image plugin (stills and the sheet only).
    std::map<std::string, std::string> shared;
    shared["cgem"] = build::filesFingerprint({self});
    shared["libraries"] = build::loadedLibrariesFingerprint();
    try {
        std::vector<fs::path> fonts;
        for (const std::string& f : text::Typesetter::defaultFonts().byStyle) fonts.emplace_back(f);
        shared["fonts"] = build::filesFingerprint(fonts);
    } catch (const RuntimeError&) {
        shared["fonts"] = "missing";  // scenes with labels will say so when they render
    }
    std::vector<fs::path> plugin;
    for (const fs::path& p : helperCandidates("cgem-imageio.so"))
        if (fs::exists(p, ec)) {
            plugin.push_back(p);
            break;
        }
    const std::string pluginPrint = build::filesFingerprint(plugin);

    std::vector<Output> outputs;
    std::vector<build::Job> jobs;
    std::vector<long long> jobFrames;  // for the order: longest first
    std::vector<fs::path> sheetScenes, sheetFigures;
    std::string sheetInputsKey;
    // The figures, and the posters, are each one `still` of several scenes
    // (into figures/ and posters/): one process loads the image plugin, some
    // 0.4 s of a still's 0.9, for all of them. Made when the first asks.
    std::optional<std::size_t> figures, posters;
    auto stillsJob = [&](std::optional<std::size_t>& job, const std::vector<std::string>& options, const char* dir) {
        if (!job) {
            job = jobs.size();
            build::Job still{{self.string(), "still"}};
            still.argv.insert(still.argv.end(), options.begin(), options.end());
            still.argv.insert(still.argv.end(), {"-o", (outDir / dir).string() + "/"});
            jobs.push_back(still);
            jobFrames.push_back(1);
        }
        return *job;
    };
    auto figureJob = [&] { return stillsJob(figures, {"--aa", "msaa"}, "figures"); };
    auto posterJob = [&] { return stillsJob(posters, frameArgs(options.fo, false), "posters"); };
    for (const fs::path& scenePath : scenes) {
        std::string bytes;  // what the scene was made from: its key is of these
        scene::Scene sc = scene::loadSceneFile(
            scenePath.string(), [](const std::string&) {}, &bytes);
        const std::string name = scenePath.stem().string();
        const std::string sceneKey = build::sha256Hex(scene::renderIdentity(bytes));
        const bool figure = name.rfind("figure-", 0) == 0;
        auto addOutput = [&](const fs::path& file, const std::string& codec, const std::string& kind,
                             const std::vector<std::string>& how, const scene::Settings& s, long long frames) {
            Output o;
            o.file = file;
            o.outDir = outDir;
            ManifestEntry& e = o.entry;
            e.path = relativeTo(file, outDir);
            if (const std::string why = build::whyNotAnOutputPath(e.path); !why.empty())
                throw InputError(scenePath.string() + ": cgem build writes inside " + outDir.string() +
                                 " only; output " + file.string() + " is not in it");
            e.scene = relativeTo(scenePath, outDir);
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
            e.durationSec = kind == "figure" ? 0.0 : static_cast<double>(frames) / s.fps;
            e.alt = sc.alt;
            e.keyParts = shared;
            if (kind == "figure") e.keyParts["plugin"] = pluginPrint;
            e.keyParts["scene"] = sceneKey;
            build::Sha256 command;
            command.addField(e.path);
            for (const std::string& a : how) command.addField(a);
            e.keyParts["command"] = command.hex();
            e.key = joinedKey(e.keyParts);
            outputs.push_back(std::move(o));
        };
        if (figure) {
            const fs::path file = outDir / "figures" / (name + ".png");
            // Print figures are single frames: MSAA's finer edges cost nothing that matters.
            const std::vector<std::string> how = {"still", "--aa", "msaa"};
            addOutput(file, "png", "figure", how, sc.settings, 1);
            outputs.back().job = figureJob();
            outputs.back().arguments = {scenePath.string()};
            sheetFigures.push_back(file);
            sheetInputsKey += outputs.back().entry.key;
            continue;
        }
        app::applyFrameOptions(options.fo, sc.settings);
        const long long frames = scene::frameCount(sc.settings);
        std::vector<encode::OutputRequest> requests;
        for (const std::string& o : sc.settings.outputs) requests.push_back(encode::parseOutputArgument(o));
        // The lesson's default: H.264 and VP9 (what every browser plays), one render.
        if (requests.empty()) {
            requests.push_back({(outDir / (name + ".mp4")).string(), ""});
            requests.push_back({(outDir / (name + ".webm")).string(), ""});
        }
        build::Job job{{self.string(), "render", scenePath.string()}};
        for (const std::string& a : frameArgs(options.fo)) job.argv.push_back(a);
        std::set<std::string> captionFiles;
        for (const encode::OutputRequest& r : requests) {
            if (!r.path.empty() && (r.path.back() == '/' || r.path == "-"))
                throw InputError(scenePath.string() + ": cgem build writes files; output " + r.path +
                                 " is for cgem render");
            const std::string codec = codecOf(r.path, r.codec);
            std::vector<std::string> how = {"render", codec};
            for (const std::string& a : frameArgs(options.fo)) how.push_back(a);
            addOutput(r.path, codec, "video", how, sc.settings, frames);
            outputs.back().job = jobs.size();
            outputs.back().arguments = {"-o", codec + ":" + r.path};
            // Its captions, written by the same render beside it (one file
            // for a.mp4 and a.webm): remade by rendering this video again.
            const std::string vtt = encode::captionsPathFor(r.path);
            if (!sc.captions.empty() && encode::captionsBesideVideo(r.path) && captionFiles.insert(vtt).second) {
                const std::vector<std::string> videoArguments = outputs.back().arguments;
                addOutput(vtt, "webvtt", "captions", {"captions"}, sc.settings,
                          static_cast<long long>(sc.captions.size()));
                outputs.back().entry.durationSec = sc.settings.durationSec;
                outputs.back().arguments = videoArguments;
                outputs.back().job = jobs.size();
            }
        }
        jobs.push_back(job);
        jobFrames.push_back(frames);
        // The poster: the middle frame, as the contact sheet shows it.
        {
            const fs::path file = outDir / "posters" / (name + ".png");
            char time[40];
            std::snprintf(time, sizeof time, "%.17g", static_cast<double>(frames / 2) / sc.settings.fps);
            std::vector<std::string> how = {"still", "--time", time};
            for (const std::string& a : frameArgs(options.fo)) how.push_back(a);
            addOutput(file, "png", "poster", how, sc.settings, 1);
            outputs.back().entry.durationSec = 0;
            outputs.back().job = posterJob();
            outputs.back().arguments = {scenePath.string() + "@" + time};
        }
        sheetScenes.push_back(scenePath);
        sheetInputsKey += sceneKey;
    }
    // The contact sheet: every animation's middle frame and every figure.
    const bool withSheet = !sheetScenes.empty() || !sheetFigures.empty();
    std::size_t sheetJob = jobs.size();
    if (withSheet) {
        const fs::path file = outDir / kSheetName;
        Output o;
        o.file = file;
        o.outDir = outDir;
        ManifestEntry& e = o.entry;
        e.path = relativeTo(file, outDir);
        e.kind = "sheet";
        e.codec = "png";
        e.frames = 1;
        e.keyParts = shared;
        e.keyParts["plugin"] = pluginPrint;
        e.keyParts["scene"] = build::sha256Hex(sheetInputsKey);
        e.keyParts["command"] = build::sha256Hex("sheet --columns 4");
        e.key = joinedKey(e.keyParts);
        o.job = sheetJob;
        build::Job job{{self.string(), "sheet"}};
        for (const fs::path& s : sheetScenes) job.argv.push_back(s.string());
        for (const fs::path& f : sheetFigures) job.argv.push_back(f.string());
        for (const char* a : {"-o", file.c_str(), "--columns", "4"}) job.argv.emplace_back(a);
        jobs.push_back(job);
        jobFrames.push_back(0);
        outputs.push_back(std::move(o));
    }

    std::set<std::string> seen;
    for (const Output& o : outputs)
        if (!seen.insert(o.entry.path).second)
            throw InputError("build: two outputs write " + o.entry.path +
                             " (give the scenes different settings.output)");

    // What to make: an output whose key, file and manifest agree is skipped;
    // a render runs when any of its outputs is needed (it writes them all).
    const fs::path manifestFile = outDir / kManifestName;
    build::Manifest manifest = build::readManifest(manifestFile);
    {
        // What a killed render left (nothing is writing it: this build holds the folder's lock).
        std::vector<std::string> paths;
        for (const Output& o : outputs) paths.push_back(o.entry.path);
        for (const ManifestEntry& e : manifest.outputs) paths.push_back(e.path);
        for (const fs::path& t : build::abandonedTemporaries(outDir, paths)) {
            build::removeTemporary(t);
            out << "removed   " << relativeTo(t, outDir) << " (a temporary a killed render left)\n";
        }
    }
    std::vector<bool> jobNeeded(jobs.size(), false);
    for (Output& o : outputs) {
        o.reason = whyRender(o, manifest.find(o.entry.path), options.force);
        if (!o.reason.empty()) jobNeeded[o.job] = true;
    }
    // A job makes only the outputs that are needed: a render's -o, a
    // still's scene (a video and its captions ask for the same -o once).
    for (const Output& o : outputs) {
        if (o.reason.empty() || o.arguments.empty()) continue;
        std::vector<std::string>& argv = jobs[o.job].argv;
        if (std::search(argv.begin(), argv.end(), o.arguments.begin(), o.arguments.end()) == argv.end())
            argv.insert(argv.end(), o.arguments.begin(), o.arguments.end());
    }
    // The sheet waits for the figures: it runs after everything else.
    std::vector<std::size_t> order;
    for (std::size_t j = 0; j < jobs.size(); ++j)
        if (jobNeeded[j] && !(withSheet && j == sheetJob)) order.push_back(j);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return jobFrames[a] > jobFrames[b]; });
    for (const Output& o : outputs)
        if (o.reason.empty())
            out << "unchanged " << o.entry.path << "\n";
        else
            out << "render    " << o.entry.path << " (" << o.reason << ")\n";
    out.flush();

    std::vector<bool> jobOk(jobs.size(), false), jobRan(jobs.size(), false);
    auto record = [&](std::size_t job) {
        for (Output& o : outputs) {
            if (o.job != job || o.reason.empty()) continue;
            o.entry.bytes = static_cast<std::int64_t>(fs::file_size(o.file));
            o.entry.sha256 = build::sha256OfFile(o.file);
            if (o.entry.kind == "sheet") std::tie(o.entry.width, o.entry.height) = pngSize(o.file);
        }
    };
    const int parallel =
        options.jobs > 0 ? options.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    int stopSignal = 0;
    auto run = [&](const std::vector<std::size_t>& which) {
        std::vector<build::Job> batch;
        for (std::size_t j : which) batch.push_back(jobs[j]);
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
    run(order);
    bool failed = false;
    for (std::size_t j : order) failed = failed || !jobOk[j];
    if (withSheet && jobNeeded[sheetJob] && !failed && stopSignal == 0) run({sheetJob});

    // The manifest: what this build made, what it kept, and entries of other
    // builds into this directory whose scenes still exist (a build of one
    // scene keeps the rest); a failed render keeps its old entry, which still
    // describes the file it left in place.
    build::Manifest next;
    std::set<std::string> planned;
    int made = 0, kept = 0, lost = 0;
    for (const Output& o : outputs) {
        planned.insert(o.entry.path);
        const ManifestEntry* before = manifest.find(o.entry.path);
        if (o.reason.empty()) {
            next.outputs.push_back(*before);
            ++kept;
        } else if (jobOk[o.job]) {
            next.outputs.push_back(o.entry);
            ++made;
        } else {
            if (before) next.outputs.push_back(*before);
            out << "not made  " << o.entry.path
                << (jobRan[o.job] ? " (its render failed)" : " (not started: the build failed or was stopped first)")
                << "\n";
            ++lost;
        }
    }
    // Entries of scenes this build did not plan are kept while their scenes
    // exist; one this build planned something else for (its output moved)
    // is dropped, so the manifest lists only what the scene now makes. (The
    // sheet, of no scene, has one path: planned whenever there is one.)
    std::set<std::string> builtScenes;
    for (const Output& o : outputs)
        if (!o.entry.scene.empty()) builtScenes.insert(o.entry.scene);
    for (const ManifestEntry& e : manifest.outputs) {
        if (planned.count(e.path) || e.kind == "page") continue;
        if (builtScenes.count(e.scene)) {
            out << "dropped   " << e.path << " (" << e.scene << " no longer makes it)\n";
            continue;
        }
        if (e.scene.empty() || fs::exists(outDir / e.scene, ec)) next.outputs.push_back(e);
    }

    // The gallery page, from what the manifest now lists: written when its
    // text changes, its key its own contents.
    {
        const std::string html = build::galleryHtml(galleryOf(next, outDir));
        const fs::path page = outDir / kPageName;
        ManifestEntry e;
        e.path = kPageName;
        e.kind = "page";
        e.codec = "html";
        e.sha256 = build::sha256Hex(html);
        e.bytes = static_cast<std::int64_t>(html.size());
        e.keyParts["contents"] = e.sha256;
        e.key = joinedKey(e.keyParts);
        const ManifestEntry* before = manifest.find(kPageName);
        const std::string why = whyRender(Output{page, outDir, {}, e, 0, ""}, before, options.force);
        if (why.empty()) {
            out << "unchanged " << kPageName << "\n";
        } else {
            writeFileAtomically(page, reinterpret_cast<const unsigned char*>(html.data()), html.size(), "gallery page");
            out << "wrote     " << kPageName << " (" << why << ")\n";
        }
        next.outputs.push_back(e);
    }
    build::writeManifest(manifestFile, next);

    out << "build: " << made << " rendered, " << kept << " unchanged, " << lost << " not made; "
        << manifestFile.string() << "\n";
    if (stopSignal != 0) return reportInterrupted(err, stopSignal);
    if (lost > 0) {
        err << "build: a render failed (see above)\n";
        return 1;
    }
    return 0;
}

}  // namespace cgem::cli
