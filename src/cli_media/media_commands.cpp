#include "cli_media/media_commands.hpp"

#include "app/build_run.hpp"
#include "app/frame_source.hpp"
#include "app/render_session.hpp"
#include "cli/command_support.hpp"
#include "cli/command_table.hpp"
#include "cli/progress.hpp"
#include "core/atomic_file.hpp"
#include "core/limits.hpp"
#include "encode/concat.hpp"
#include "encode/frame_sink.hpp"
#include "gl/renderer.hpp"
#include "imageio/image_files.hpp"
#include "render/work_budget.hpp"
#include "scene/evaluate.hpp"
#include "scene/numbers.hpp"
#include "sheet/contact_sheet.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <pthread.h>
#include <set>

namespace cgem::cli {

namespace {

extern "C" void onStopSignal(int sig) { gStopSignal = sig; }

// Installed before any output is opened. Without SA_RESTART, so a write
// blocked on a full pipe returns (EINTR) instead of ignoring the signal until
// the reader goes away.
struct SignalGuard {
    struct sigaction oldInt {
    }, oldTerm{}, oldPipe{};
    SignalGuard() {
        gStopSignal = 0;
        struct sigaction stop {};
        stop.sa_handler = onStopSignal;
        sigemptyset(&stop.sa_mask);
        stop.sa_flags = 0;
        sigaction(SIGINT, &stop, &oldInt);
        sigaction(SIGTERM, &stop, &oldTerm);
        struct sigaction ignore {};
        ignore.sa_handler = SIG_IGN;
        sigemptyset(&ignore.sa_mask);
        sigaction(SIGPIPE, &ignore, &oldPipe);
    }
    ~SignalGuard() {
        sigaction(SIGINT, &oldInt, nullptr);
        sigaction(SIGTERM, &oldTerm, nullptr);
        sigaction(SIGPIPE, &oldPipe, nullptr);
    }
};

// While a render runs, SIGINT and SIGTERM are blocked on the drawing thread
// and on every thread it starts (llvmpipe's, the codecs'), and taken by the
// outputs' encoding threads alone (takeStopSignals): a signal must interrupt
// the write that may be blocked on a full pipe there, which it does only when
// it arrives on that thread (so with standard output among the outputs, its
// thread alone takes them).
struct StopSignalsElsewhere {
    sigset_t old{};
    bool blocked = true;
    StopSignalsElsewhere() {
        sigset_t stop = stopSignals();
        pthread_sigmask(SIG_BLOCK, &stop, &old);
    }
    ~StopSignalsElsewhere() { restore(); }
    // This thread takes them again (one that arrived meanwhile is delivered now).
    void restore() {
        if (blocked) pthread_sigmask(SIG_SETMASK, &old, nullptr);
        blocked = false;
    }
    static sigset_t stopSignals() {
        sigset_t set;
        sigemptyset(&set);
        sigaddset(&set, SIGINT);
        sigaddset(&set, SIGTERM);
        return set;
    }
    static void takeStopSignals() {
        sigset_t stop = stopSignals();
        pthread_sigmask(SIG_UNBLOCK, &stop, nullptr);
    }
};

// ---- render ---------------------------------------------------------------

// `render --timings`: where the time went, per stage, after the render.
void printTimings(std::ostream& err, const StageTimes& times, long long frames, long long drawn, double wallSec,
                  const std::string& antiAliasing) {
    char line[160];
    err << "timings (ms per frame; evaluate per frame, drawing stages per drawn frame):\n";
    err << "  anti-aliasing: " << antiAliasing << "\n";
    for (std::size_t i = 0; i < static_cast<std::size_t>(Stage::Count); ++i) {
        const Stage stage = static_cast<Stage>(i);
        const bool perDrawn = stage >= Stage::Tessellate && stage <= Stage::Overlay;
        const long long n = std::max(1LL, perDrawn ? drawn : frames);
        std::snprintf(line, sizeof line, "  %-10s %8.2f ms  (%.3f s)\n", stageName(stage),
                      1e3 * times.seconds(stage) / static_cast<double>(n), times.seconds(stage));
        err << line;
    }
    std::snprintf(line, sizeof line, "  wall       %8.2f ms  (%.3f s, %.1f frames/s)\n",
                  1e3 * wallSec / static_cast<double>(std::max(1LL, frames)), wallSec,
                  static_cast<double>(frames) / std::max(wallSec, 1e-9));
    err << line;
}

int cmdRender(const std::string& scenePath, const std::vector<std::string>& outputs, const app::FrameOptions& fo,
              bool timings, bool progressJson, const std::string& framesRange, std::ostream& err) {
    const auto started = std::chrono::steady_clock::now();
    StageTimes times;
    WarningPrinter warnings(err);
    std::string sceneText;  // what the part tag's source is a digest of
    scene::Scene sc = loadScene(scenePath, warnings, &sceneText);
    app::applyFrameOptions(fo, sc.settings);
    const scene::Settings& s = sc.settings;

    // "-o CODEC:PATH" picks the codec of one output; --codec is for the rest.
    // Without -o, the scene's own settings.output say where.
    const std::vector<std::string>& chosen = outputs.empty() ? s.outputs : outputs;
    if (chosen.empty())
        throw InputError("no output: give -o FILE (e.g. -o out/clip.mp4), or settings: {output: ...} in " + scenePath);
    app::VideoRender request{sc, sceneText, {}, fo, {}};
    for (const auto& o : chosen) request.outputs.push_back(encode::parseOutputArgument(o));
    const auto toStdout = [](const encode::OutputRequest& r) { return r.path == "-"; };
    if (std::count_if(request.outputs.begin(), request.outputs.end(), toStdout) > 1)
        throw InputError("-o -: standard output can be given only once");
    const long long total = scene::frameCount(s);
    // --frames A-B: a part, frames A..B of the whole (see VideoSettings::firstFrame).
    request.frames = framesRange.empty() ? app::FrameRange{0, total - 1} : app::parseFrameRange(framesRange, total);

    SignalGuard signals;  // before anything is opened; also ignores SIGPIPE (a closed pipe is a write error)
    StopSignalsElsewhere signalsToEncoder;  // before any thread starts, so they all inherit it
    std::vector<std::string> outputPaths;
    for (const auto& r : request.outputs) outputPaths.push_back(r.path);
    Progress progress(scenePath, request.frames.last - request.frames.first + 1,
                      progressJson ? Progress::Mode::Json : Progress::Mode::Auto, outputPaths);
    // With standard output among the outputs, its thread alone takes the stop signals.
    const auto pipe = std::find_if(request.outputs.begin(), request.outputs.end(), toStdout);
    const std::size_t pipeOutput =
        pipe == request.outputs.end() ? SIZE_MAX : static_cast<std::size_t>(pipe - request.outputs.begin());
    app::RenderHooks hooks;
    hooks.stop = stopOnSignal();
    hooks.warn = warnings.sink();
    hooks.times = timings ? &times : nullptr;
    hooks.progress = [&](long long done) { progress.update(done); };
    hooks.encoderStarts = [pipeOutput](std::size_t k) {
        if (pipeOutput == SIZE_MAX || k == pipeOutput) StopSignalsElsewhere::takeStopSignals();
    };
    // The outputs finish on this thread: it must see a stop signal again.
    hooks.beforeFinishing = [&] { signalsToEncoder.restore(); };
    const app::VideoRendered done = app::renderVideo(request, hooks);

    progress.finish();
    warnings.flush();  // any a frame gave that loading did not
    for (const auto& r : request.outputs)
        if (r.path != "-")
            err << "wrote " << r.path << " (" << s.width << "x" << s.height << ", " << s.fps << " fps, " << done.frames
                << " frames, " << done.drawn << " drawn)\n";
    for (const std::string& file : done.captionFiles)
        err << "wrote " << file << " (" << done.captions << " captions)\n";
    if (timings)
        printTimings(err, times, done.frames, done.drawn,
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(),
                     done.antiAliasing);
    return 0;
}

// ---- still ----------------------------------------------------------------

// SCENE, or SCENE@SECONDS / SCENE@end (the still's and the sheet's inputs).
// Text after the last '@' that is a time is always the time, whatever files
// exist: cgem build passes SCENE@T, and a file named "alpha.yaml@1" beside
// alpha.yaml must not stand in for it (write "alpha.yaml@1@end" for that
// file). Otherwise a path that names a file is taken whole, '@' and all.
struct SceneAt {
    std::string path;
    std::optional<std::string> when;  // what followed the last '@'
};

SceneAt splitSceneAt(const std::string& input) {
    const std::size_t at = input.rfind('@');
    if (at == std::string::npos) return {input, std::nullopt};
    const std::string when = input.substr(at + 1);
    double seconds = 0;
    std::error_code ec;
    const bool isTime = when == "end" || scene::parseNumber(when, seconds);
    if (!isTime && std::filesystem::is_regular_file(input, ec)) return {input, std::nullopt};
    return {input.substr(0, at), when};  // not a time: timeOf says so
}

// The time SCENE@T asks for, within the scene; `fallback` without one.
double timeOf(const SceneAt& s, const std::string& input, const scene::Scene& sc, double fallback) {
    double t = fallback;
    if (s.when) {
        if (*s.when == "end")
            t = sc.settings.durationSec;
        else if (!scene::parseNumber(*s.when, t))
            throw InputError(input + ": expected SCENE@SECONDS or SCENE@end");
    }
    return app::checkedTime(t, sc.settings);
}

int cmdStill(const std::vector<std::string>& inputs, std::optional<double> time, const std::string& output,
             const app::FrameOptions& fo, std::ostream& err) {
    WarningPrinter warnings(err);
    // Several scenes go into a directory, DIR/NAME.png each, in one process:
    // the GL context and the image plugin (some 0.4 s to load) serve them all.
    std::error_code ec;
    const bool intoDirectory = (!output.empty() && output.back() == '/') || std::filesystem::is_directory(output, ec);
    if (inputs.size() > 1 && !intoDirectory)
        throw InputError("still: " + std::to_string(inputs.size()) +
                         " scenes need -o DIR/ (each is written to DIR/NAME.png), not " + output);
    struct Still {
        scene::Scene sc;
        render::RenderSettings rs;
        double timeSec;
        std::string file;
    };
    // Every scene is read and checked before any is drawn: a mistake in the
    // last one fails in milliseconds.
    std::vector<Still> stills;
    std::set<std::string> files;
    for (const std::string& input : inputs) {
        const SceneAt s = splitSceneAt(input);
        scene::Scene sc = loadScene(s.path, warnings);
        app::applyFrameOptions(fo, sc.settings);
        // Without a time: the end of the scene, where a figure settles.
        const double t = timeOf(s, input, sc, time.value_or(sc.settings.durationSec));
        const render::RenderSettings rs = app::renderSettingsFor(fo, sc.settings.width, sc.settings.height);
        render::checkBufferBudget(rs);
        std::string file = output;
        if (intoDirectory) {
            file = (std::filesystem::path(output) / (std::filesystem::path(s.path).stem().string() + ".png")).string();
            if (!files.insert(file).second) throw InputError("still: two scenes would both write " + file);
        }
        stills.push_back({std::move(sc), rs, t, std::move(file)});
    }
    if (intoDirectory) {
        // A file where the folder should be is the user's mistake (exit 2),
        // not a failure of the work.
        std::string folder = output;
        while (folder.size() > 1 && folder.back() == '/') folder.pop_back();
        if (std::filesystem::exists(folder, ec) && !std::filesystem::is_directory(folder, ec))
            throw InputError("still: " + output + " names a folder, but " + folder + " is a file");
        std::filesystem::create_directories(output, ec);
        if (ec) throw RuntimeError("still: cannot create " + output + ": " + ec.message());
    }
    imageio::load();  // before the frames are drawn
    SignalGuard signals;
    auto context = gl::createOffscreenContext();
    for (const Still& still : stills) {
        const scene::Scene& sc = still.sc;
        const auto typesetter = app::typesetterFor(sc);
        gl::Renderer renderer(*context, still.rs, typesetter.get());
        renderer.stopWhen(stopOnSignal());
        const DrawList frame =
            app::FrameSource(sc, sc.settings.width, sc.settings.height, typesetter.get(), warnings.sink())
                .at(still.timeSec);
        const ImageRGBA8 image = app::atTime(still.timeSec, [&] { return renderer.render(frame); });
        stopOnSignal().throwIfAsked();  // asked to stop: write nothing more
        imageio::writeStill(still.file, image);
        warnings.flush();
        err << "wrote " << still.file << " (" << sc.settings.width << "x" << sc.settings.height
            << ", t = " << still.timeSec << " s)\n";
    }
    return 0;
}

// ---- sheet ----------------------------------------------------------------

// An option whose value may not be empty ("--frames ''" rendered every
// frame; "--out ''" made folders in the current one).
CLI::Validator nonEmpty(const std::string& expected) {
    return CLI::Validator(
        [expected](std::string& value) { return value.empty() ? "expected " + expected + ", got ''" : std::string(); },
        "NON-EMPTY");
}

// One picture of a contact sheet: an image file as it is, or a scene's frame
// (SCENE.yaml: its middle; SCENE.yaml@T or @end: that time) rendered at twice
// the cell width, so the sheet's downscale keeps edges smooth.
sheet::SheetItem sheetItem(const std::string& input, int cellWidth, std::unique_ptr<gl::GlContext>& context,
                           WarningPrinter& warnings) {
    const SceneAt s = splitSceneAt(input);
    const std::string ext = std::filesystem::path(s.path).extension().string();
    const std::string stem = std::filesystem::path(s.path).stem().string();
    // Scaled to its cell as it is read: a 16384x16384 picture is held at
    // full size only while it is scaled, not until the sheet is put together.
    if (ext != ".yaml" && ext != ".yml") return {sheet::fitToCell(imageio::readImage(input), cellWidth), stem};
    scene::Scene sc = loadScene(s.path, warnings);
    const double t = timeOf(s, input, sc, sc.settings.durationSec / 2);
    const int w = std::min(sc.settings.width, 2 * cellWidth);
    const int h = std::max(1, static_cast<int>(std::lround(double(sc.settings.height) * w / sc.settings.width)));
    if (!context) context = gl::createOffscreenContext();
    const auto typesetter = app::typesetterFor(sc);
    gl::Renderer renderer(*context, app::renderSettingsFor(app::FrameOptions{}, w, h), typesetter.get());
    renderer.stopWhen(stopOnSignal());
    const DrawList frame = app::FrameSource(sc, w, h, typesetter.get(), warnings.sink()).at(t);
    return {app::atTime(t, [&] { return renderer.render(frame); }), stem + " (t = " + app::exact(t) + " s)"};
}

// A sheet no larger than a frame may be holds no more than this of pictures.
constexpr std::size_t kMaxSheetPictureBytes = std::size_t{4} * kMaxFrameSide * kMaxFrameSide;

int cmdSheet(const std::vector<std::string>& inputs, const std::string& output, const sheet::SheetLayout& layout,
             std::ostream& err) {
    WarningPrinter warnings(err);
    imageio::load();  // before any picture is drawn
    SignalGuard signals;
    std::unique_ptr<gl::GlContext> context;
    std::vector<sheet::SheetItem> items;
    std::size_t heldBytes = 0;
    for (const std::string& input : inputs) {
        stopOnSignal().throwIfAsked();
        items.push_back(sheetItem(input, layout.cellWidth, context, warnings));
        // What the pictures hold, scaled: the sheet's own size bound, known
        // before every picture is read (each is at most a frame's size).
        heldBytes += items.back().image.sizeBytes();
        if (heldBytes > kMaxSheetPictureBytes)
            throw InputError("sheet: the pictures up to " + input + " take " + std::to_string(heldBytes >> 20) +
                             " MiB scaled to their cells; a sheet holds at most " +
                             std::to_string(kMaxSheetPictureBytes >> 20) +
                             " MiB of them (fewer pictures or narrower cells)");
    }
    const text::Typesetter typesetter(text::Typesetter::defaultFonts());
    const ImageRGBA8 sheetImage = sheet::composeSheet(items, layout, typesetter);
    stopOnSignal().throwIfAsked();
    imageio::writeStill(output, sheetImage);
    warnings.flush();
    err << "wrote " << output << " (" << sheetImage.width() << "x" << sheetImage.height() << ", " << items.size()
        << " pictures)\n";
    return 0;
}

class Media final : public MediaCommands {
public:
    void add(CLI::App& app, ParsedArgs& args) override {
        render_ = commandIn(app, "render");
        render_->add_option("scene", args.scenePath, "Scene file (YAML)")->required();
        render_->add_option("-o,--output", outputs_,
                            "Output: FILE.mp4|.webm|.avi|.gif|.y4m, DIR/ (PNG sequence) or - (y4m on stdout); "
                            "CODEC:OUTPUT picks that output's codec (e.g. divx:out.avi); repeat for several outputs "
                            "from one render (default: the scene's settings.output)");
        addFrameOptions(render_, args.fo, true);
        render_->add_flag("--timings", timings_,
                          "After rendering, print where the time went: ms per frame for each stage (evaluate, "
                          "tessellate, draw, antialias, readback, overlay, convert, encode); finishes GL after each "
                          "stage, so a measured render runs a little slower");
        render_
            ->add_option("--frames", framesRange_,
                         "Render frames A-B only (from 0, both included) as a part that plays on its own: "
                         "timestamps from A; parts from `cgem plan` join with `cgem concat` into the whole render")
            ->check(nonEmpty("A-B, e.g. 0-59"));
        render_
            ->add_option("--progress", progress_,
                         "auto: a live bar on a terminal, one summary line otherwise; json: one JSON line a "
                         "second on stderr (frame, frames, fps, eta_s, output) and a last one with \"done\": true")
            ->check(CLI::IsMember({"auto", "json"}))
            ->capture_default_str();
        // The names come from src/encode's format table, so a codec added there shows up here.
        render_
            ->add_option("--codec", args.fo.codec,
                         "Codec for outputs without a CODEC: prefix (default: the container's first): " +
                             encode::codecChoicesText())
            ->check(CLI::Validator(
                [](std::string& name) {
                    return encode::isCodecName(name)
                               ? std::string()
                               : "unknown codec '" + name + "'; codecs: " + encode::codecChoicesText();
                },
                "CODEC"));
        render_->add_option("--crf", args.fo.crf,
                            "Constant quality where the codec has one: h264 0..51 (default 18), hevc 0..51 (22), "
                            "vp9 0..63 (31), av1 1..63 (32), msmpeg4v3 and divx quantizer 1..31 (3)");
        render_->add_option("--bitrate", args.fo.bitrate,
                            "Average bit rate instead of constant quality, e.g. 2500k or 2.5M (h264, hevc, vp9, av1, "
                            "msmpeg4v3, divx)");

        still_ = commandIn(app, "still");
        still_->add_option("scenes", stillScenes_, "Scene files (YAML); SCENE.yaml@T or @end gives one its own time")
            ->required();
        still_->add_option("-t,--time", args.timeSec,
                           "Time in seconds (default: the end of the scene, where figures settle)");
        still_
            ->add_option("-o,--output", stillOut_,
                         "Output image; for several scenes a directory, DIR/: DIR/NAME.png each")
            ->required();
        addFrameOptions(still_, args.fo, false);

        sheet_ = commandIn(app, "sheet");
        sheet_->add_option("inputs", sheetInputs_, "Images (.png, .jpg, ...) and scenes")->required();
        sheet_->add_option("-o,--output", sheetOut_, "The sheet image (.png, .jpg, .tif)")->required();
        sheet_->add_option("--columns", sheetLayout_.columns, "Pictures per row")
            ->capture_default_str()
            ->check(CLI::Range(1, 256));
        sheet_->add_option("--cell-width", sheetLayout_.cellWidth, "Width of every picture, pixels")
            ->capture_default_str()
            ->check(CLI::Range(16, 4096));  // composeSheet's bounds, before 2 x cell width is worked out

        concat_ = commandIn(app, "concat");
        concat_->add_option("parts", concatParts_, "The parts, in order")->required();
        concat_->add_option("-o,--output", concatOut_, "The joined file")->required();
        concat_->add_flag("--whole", concatWhole_,
                          "The parts must be the whole clip, first frame to last (a missing part is an error)");

        build_ = commandIn(app, "build");
        build_->add_option("inputs", buildOptions_.inputs, "Scene files and directories of them (default: scenes/)");
        build_->add_option("--out", buildOptions_.outDir, "Where the outputs and manifest.json go")
            ->capture_default_str()
            ->check(nonEmpty("a folder, e.g. out"));
        build_->add_option("-j,--jobs", buildOptions_.jobs, "Renders side by side (default: one per core)")
            ->check(CLI::Range(1, 256));
        build_->add_flag("--force", buildOptions_.force, "Render everything, whatever the manifest says");
        build_->add_flag("--check", buildCheck_,
                         "Render nothing: verify OUT's files against OUT/manifest.json (exit 1 listing any that "
                         "differ or are missing)");
        build_->add_option("-q,--quality", buildOptions_.fo.quality, "Animations: -q l, m, h or k as for render")
            ->check(CLI::IsMember({"l", "m", "h", "k"}));
        build_->add_option("--size", buildOptions_.fo.size, "Animations: frame size WxH");
        build_->add_option("--fps", buildOptions_.fo.fps, "Animations: frames per second")->check(CLI::Range(1, 240));
    }

    std::optional<int> runChosen(const ParsedArgs& args, std::ostream& out, std::ostream& err) override {
        if (*render_)
            return cmdRender(args.scenePath, outputs_, args.fo, timings_, progress_ == "json", framesRange_, err);
        if (*still_) return cmdStill(stillScenes_, args.timeSec, stillOut_, args.fo, err);
        if (*sheet_) return cmdSheet(sheetInputs_, sheetOut_, sheetLayout_, err);
        if (*build_) return cmdBuild(out, err);
        if (*concat_) {
            const encode::ConcatResult r = encode::concatParts(concatParts_, concatOut_, concatWhole_);
            err << "wrote " << concatOut_ << " (" << concatParts_.size() << " parts, " << r.frames << " frames"
                << (r.captionsCopied ? ", captions beside" : "") << ")\n";
            return 0;
        }
        return std::nullopt;
    }

private:
    // cgem build, and build --check: the plan's lines to `out`; exit 1 when
    // a render failed or a file does not match, 128+N after signal N.
    int cmdBuild(std::ostream& out, std::ostream& err) const {
        if (buildCheck_) return app::checkBuild(buildOptions_.outDir, out, err) ? 0 : 1;
        const app::BuildOutcome r = app::runBuild(buildOptions_, out, err);
        if (r.stopSignal != 0) return reportInterrupted(err, r.stopSignal);
        if (r.lost > 0) {
            err << "build: a render failed (see above)\n";
            return 1;
        }
        return 0;
    }

    CLI::App* render_ = nullptr;
    CLI::App* still_ = nullptr;
    CLI::App* sheet_ = nullptr;
    std::vector<std::string> outputs_;
    bool timings_ = false;
    std::string progress_ = "auto";
    std::string framesRange_;
    std::vector<std::string> stillScenes_;
    std::string stillOut_;
    std::vector<std::string> sheetInputs_;
    std::string sheetOut_;
    sheet::SheetLayout sheetLayout_;
    CLI::App* build_ = nullptr;
    CLI::App* concat_ = nullptr;
    std::vector<std::string> concatParts_;
    std::string concatOut_;
    bool concatWhole_ = false;
    app::BuildOptions buildOptions_;
    bool buildCheck_ = false;  // build --check
};

}  // namespace

std::unique_ptr<MediaCommands> makeMediaCommands() { return std::make_unique<Media>(); }

}  // namespace cgem::cli
