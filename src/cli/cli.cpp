#include "cli/cli.hpp"

#include "cli/progress.hpp"
#include "cli/value_text.hpp"
#include "cli/warnings.hpp"
#include "core/error.hpp"
#include "core/limits.hpp"
#include "encode/frame_sink.hpp"
#include "imageio/still_writer.hpp"
#include "lint/layout_lint.hpp"
#include "sheet/contact_sheet.hpp"
#include "math/rotation.hpp"
#include "render/overlay.hpp"
#include "render/renderer.hpp"
#include "render/work_budget.hpp"
#include "cli/frame_source.hpp"
#include "scene/evaluate.hpp"
#include "scene/load_yaml.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <csignal>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

namespace cgem::cli {

namespace {

constexpr const char* kVersion = "0.1.0";

// Set by SIGINT/SIGTERM; the render loop stops at the next frame and the
// outputs' destructors remove their temporary files.
std::atomic<int> gStopSignal{0};

extern "C" void onStopSignal(int sig) { gStopSignal = sig; }

// Installed before any output is opened. Without SA_RESTART, so a write
// blocked on a full pipe returns (EINTR) instead of ignoring the signal until
// the reader goes away.
struct SignalGuard {
    struct sigaction oldInt {}, oldTerm {}, oldPipe {};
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

struct Interrupted {
    int signal;
};

int reportInterrupted(std::ostream& err, int signal) {
    err << "\ncgem: interrupted by signal " << signal << "; no output was left behind\n";
    return 128 + signal;
}

struct FrameOptions {
    std::string size;  // "WxH"
    int fps = 0;
    std::string codec;
    std::optional<int> crf;
    std::string bitrate;
    std::string quality;
    int samples = 4;
};

void addFrameOptions(CLI::App* cmd, FrameOptions& o, bool withFps) {
    cmd->add_option("-q,--quality", o.quality, "Preset: l 854x480@15, m 1280x720@30, h 1920x1080@60, k 3840x2160@60")
        ->check(CLI::IsMember({"l", "m", "h", "k"}));
    cmd->add_option("--size", o.size, "Frame size WxH (overrides the scene and -q)");
    if (withFps) cmd->add_option("--fps", o.fps, "Frames per second (overrides the scene and -q)")->check(CLI::Range(1, kMaxFps));
    cmd->add_option("--samples", o.samples, "MSAA samples per pixel (1 = off)")->capture_default_str()->check(CLI::Range(1, 16));
}

void applyFrameOptions(const FrameOptions& o, scene::Settings& s) {
    if (o.quality == "l") s.width = 854, s.height = 480, s.fps = 15;
    if (o.quality == "m") s.width = 1280, s.height = 720, s.fps = 30;
    if (o.quality == "h") s.width = 1920, s.height = 1080, s.fps = 60;
    if (o.quality == "k") s.width = 3840, s.height = 2160, s.fps = 60;
    if (!o.size.empty()) {
        int w = 0, h = 0;
        char x = 0, extra = 0;
        std::istringstream in(o.size);
        if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || (in >> extra) || w <= 0 || h <= 0 || w > kMaxFrameSide ||
            h > kMaxFrameSide)
            throw InputError("--size: expected WxH with each side in 1.." + std::to_string(kMaxFrameSide) +
                             ", e.g. 1280x720; got '" + o.size + "'");
        s.width = w, s.height = h;
    }
    if (o.fps > 0) s.fps = o.fps;
}

// Loads a scene and prints the warnings loading gave, grouped; also when it
// fails, before the error.
scene::Scene loadScene(const std::string& path, WarningPrinter& warnings) {
    try {
        scene::Scene sc = scene::loadSceneFile(path, warnings.sink());
        warnings.flush();
        return sc;
    } catch (...) {
        warnings.flush();
        throw;
    }
}

// Fonts are loaded only for scenes that have text.
std::unique_ptr<text::Typesetter> typesetterFor(const scene::Scene& sc) {
    if (!scene::usesLabels(sc)) return nullptr;
    return std::make_unique<text::Typesetter>(text::Typesetter::defaultFonts());
}

// A --time must lie within the scene, 0..duration (NaN does not).
double checkedTime(double timeSec, const scene::Settings& s) {
    if (!(timeSec >= 0) || timeSec > s.durationSec)
        throw InputError("--time " + exact(timeSec) + ": must be within the scene's duration, 0.." +
                         exact(s.durationSec) + " s");
    return timeSec;
}

// Text that runs off the frame is a mistake nobody sees until the video plays:
// say so, once per object, with the first time it happens.
void warnClippedText(const DrawList& frame, const scene::Settings& s, double t, const text::Typesetter& typesetter,
                     std::set<std::string>& reported, const WarningSink& warn) {
    for (const render::OverlayBox& box : render::overlayBoxes(frame, s.width, s.height, typesetter)) {
        const bool inside = box.x0 >= 0 && box.y0 >= 0 && box.x1 <= s.width && box.y1 <= s.height;
        if (inside) continue;
        const std::string where = render::drawnBy(frame, box);
        if (where.empty() || !reported.insert(where).second) continue;
        const char* what = box.of == render::OverlayBox::Of::Label  ? "a label"
                           : box.of == render::OverlayBox::Of::Text ? "the text"
                                                                    : "the matrix";
        warn(where + ": warning: " + what + " is cut off by the frame's edge at t = " + exact(t) + " s (" +
             std::to_string(s.width) + "x" + std::to_string(s.height) + "); move it inside or give it an offset");
    }
}

// Runs `work` for the frame at t; an InputError it throws (a frame over the
// work budget) says when, as the evaluator's own errors do.
template <class Work>
auto atTime(double t, Work&& work) {
    try {
        return work();
    } catch (const InputError& e) {
        throw InputError(std::string(e.what()) + " (at t = " + exact(t) + " s)");
    }
}

// ---- render ---------------------------------------------------------------

int cmdRender(const std::string& scenePath, const std::vector<std::string>& outputs, const FrameOptions& fo,
              std::ostream& err) {
    WarningPrinter warnings(err);
    scene::Scene sc = loadScene(scenePath, warnings);
    applyFrameOptions(fo, sc.settings);
    const scene::Settings& s = sc.settings;

    // "-o CODEC:PATH" picks the codec of one output; --codec is for the rest.
    // Without -o, the scene's own settings.output say where.
    const std::vector<std::string>& chosen = outputs.empty() ? s.outputs : outputs;
    if (chosen.empty())
        throw InputError("no output: give -o FILE (e.g. -o out/clip.mp4), or settings: {output: ...} in " + scenePath);
    std::vector<encode::OutputRequest> requests;
    for (const auto& o : chosen) requests.push_back(encode::parseOutputArgument(o));
    if (std::count_if(requests.begin(), requests.end(), [](const auto& r) { return r.path == "-"; }) > 1)
        throw InputError("-o -: standard output can be given only once");

    const long long frames = scene::frameCount(s);
    render::checkBufferBudget({s.width, s.height, fo.samples});  // a size too large is bad input, before any output opens
    SignalGuard signals;  // before anything is opened; also ignores SIGPIPE (a closed pipe is a write error)
    encode::VideoSettings vs;
    vs.stopRequested = [] { return gStopSignal != 0; };
    vs.width = s.width;
    vs.height = s.height;
    vs.fps = s.fps;
    vs.codec = fo.codec;
    vs.crf = fo.crf;
    if (!fo.bitrate.empty()) vs.bitRate = encode::parseBitRate(fo.bitrate);
    vs.frameCount = frames;  // lets GIF refuse a clip too long to buffer before rendering it
    // Open every output before rendering, so a bad path fails in milliseconds.
    std::vector<std::unique_ptr<encode::FrameSink>> sinks;
    for (const auto& r : requests) {
        encode::VideoSettings each = vs;
        if (!r.codec.empty()) each.codec = r.codec;
        sinks.push_back(encode::openVideoOutput(r.path, each));
    }

    auto context = render::createOffscreenContext();
    const auto typesetter = typesetterFor(sc);
    render::Renderer renderer(*context, {s.width, s.height, fo.samples}, typesetter.get());
    renderer.stopWhen(vs.stopRequested);
    Progress progress(scenePath, frames);
    FrameSource source(sc, s.width, s.height, typesetter.get(), warnings.sink());
    DrawList drawnFrame;  // the frame `image` shows
    ImageRGBA8 image;
    long long drawn = 0;
    for (long long i = 0; i < frames; ++i) {
        if (gStopSignal) throw Interrupted{gStopSignal};
        // Time is an argument: frame i is at i / fps, and is the still at that time.
        const double t = static_cast<double>(i) / s.fps;
        DrawList frame = source.at(t);
        // In a hold the frame equals the one before: the same pixels, sent again.
        if (drawn == 0 || !(frame == drawnFrame)) {
            image = atTime(t, [&] { return renderer.render(frame); });
            drawnFrame = std::move(frame);
            ++drawn;
        }
        for (auto& sink : sinks) sink->write(image);
        progress.update(i + 1);
    }
    try {
        for (auto& sink : sinks) sink->finish();
    } catch (const encode::Stopped&) {
        throw Interrupted{gStopSignal};
    }
    progress.finish();
    warnings.flush();  // any a frame gave that loading did not
    for (const auto& r : requests)
        if (r.path != "-")
            err << "wrote " << r.path << " (" << s.width << "x" << s.height << ", " << s.fps << " fps, " << frames
                << " frames, " << drawn << " drawn)\n";
    return 0;
}

// ---- still ----------------------------------------------------------------

int cmdStill(const std::string& scenePath, std::optional<double> time, const std::string& output, const FrameOptions& fo,
             std::ostream& err) {
    WarningPrinter warnings(err);
    scene::Scene sc = loadScene(scenePath, warnings);
    applyFrameOptions(fo, sc.settings);
    // Without --time: the end of the scene, where a figure settles.
    const double timeSec = checkedTime(time.value_or(sc.settings.durationSec), sc.settings);
    render::checkBufferBudget({sc.settings.width, sc.settings.height, fo.samples});
    SignalGuard signals;
    auto context = render::createOffscreenContext();
    const auto typesetter = typesetterFor(sc);
    render::Renderer renderer(*context, {sc.settings.width, sc.settings.height, fo.samples}, typesetter.get());
    renderer.stopWhen([] { return gStopSignal != 0; });
    const DrawList frame = FrameSource(sc, sc.settings.width, sc.settings.height, typesetter.get(), warnings.sink())
                               .at(timeSec);
    const ImageRGBA8 image = atTime(timeSec, [&] { return renderer.render(frame); });
    if (gStopSignal) throw Interrupted{gStopSignal};  // asked to stop: write nothing
    imageio::writeStill(output, image);
    warnings.flush();
    err << "wrote " << output << " (" << sc.settings.width << "x" << sc.settings.height << ", t = " << timeSec
        << " s)\n";
    return 0;
}

// ---- check ----------------------------------------------------------------

int cmdCheck(const std::string& scenePath, const FrameOptions& fo, std::ostream& out, std::ostream& err) {
    WarningPrinter warnings(err);
    scene::Scene sc = loadScene(scenePath, warnings);
    applyFrameOptions(fo, sc.settings);
    const scene::Settings& s = sc.settings;
    const render::RenderSettings rs{s.width, s.height, fo.samples};
    render::checkBufferBudget(rs);
    const long long frames = scene::frameCount(s);
    // Evaluate every frame and hold it to the renderer's work budget: catches
    // failures that only appear mid-animation. Text cut off by the frame's
    // edge is looked for ten times a second.
    const auto typesetter = typesetterFor(sc);
    const long long stride = std::max(1, s.fps / 10);
    std::set<std::string> clippedReported;
    FrameSource placed(sc, s.width, s.height, typesetter.get(), warnings.sink());
    for (long long i = 0; i < frames; ++i) {
        const double t = static_cast<double>(i) / s.fps;
        const DrawList frame = scene::evaluate(sc, t, warnings.sink());
        atTime(t, [&] { render::checkFrameBudget(frame, rs, typesetter.get()); });
        // Where text lands depends on label placement: look at the frame as drawn.
        if (typesetter && (i % stride == 0 || i == frames - 1))
            warnClippedText(placed.at(t), s, t, *typesetter, clippedReported, warnings.sink());
    }
    warnings.flush();
    out << scenePath << ": ok (" << s.width << "x" << s.height << ", " << s.fps << " fps, " << frames << " frames, "
        << sc.values.size() << " values, " << sc.objects.size() << " objects)\n";
    return 0;
}

// ---- lint -----------------------------------------------------------------

// Lints the frames a lecturer could pause on: every `every` seconds and the
// last frame, at each size asked for (the scene's own when none is).
int cmdLint(const std::string& scenePath, const std::vector<std::string>& sizes, double every, const FrameOptions& fo,
            std::ostream& out, std::ostream& err) {
    WarningPrinter warnings(err);
    scene::Scene sc = loadScene(scenePath, warnings);
    applyFrameOptions(fo, sc.settings);
    if (!(every > 0)) throw InputError("--every: expected a positive number of seconds, got " + exact(every));
    const text::Typesetter typesetter(text::Typesetter::defaultFonts());
    const long long frames = scene::frameCount(sc.settings);
    const long long stride = std::max(1LL, static_cast<long long>(std::llround(every * sc.settings.fps)));
    std::size_t problems = 0;
    for (const std::string& size : sizes.empty() ? std::vector<std::string>{""} : sizes) {
        scene::Settings s = sc.settings;
        FrameOptions sized;
        sized.size = size;
        applyFrameOptions(sized, s);
        lint::LintSettings ls;
        ls.width = s.width;
        ls.height = s.height;
        lint::Report report;
        std::vector<long long> sampled;
        for (long long i = 0; i < frames; i += stride) sampled.push_back(i);
        if (sampled.back() != frames - 1) sampled.push_back(frames - 1);  // the end hold, always
        FrameSource source(sc, s.width, s.height, &typesetter, warnings.sink());
        for (long long i : sampled) {
            const double t = static_cast<double>(i) / s.fps;
            const DrawList frame = source.at(t);
            report.add(lint::lintFrame(frame, ls, typesetter), t, i == 0, i == frames - 1);
        }
        const std::vector<std::string> lines = report.lines();
        for (const std::string& line : lines) out << terminalSafe(line) << " [" << s.width << "x" << s.height << "]\n";
        problems += lines.size();
    }
    warnings.flush();
    err << scenePath << ": " << (problems ? std::to_string(problems) + " layout problem" + (problems == 1 ? "" : "s") : "lint clean")
        << "\n";
    return problems ? 1 : 0;
}

// ---- sheet ----------------------------------------------------------------

// One picture of a contact sheet: an image file as it is, or a scene's frame
// (SCENE.yaml: its middle; SCENE.yaml@T or @end: that time) rendered at twice
// the cell width, so the sheet's downscale keeps edges smooth.
sheet::SheetItem sheetItem(const std::string& input, int cellWidth, std::unique_ptr<render::GlContext>& context,
                           WarningPrinter& warnings) {
    const std::size_t at = input.rfind('@');
    const std::string path = at == std::string::npos ? input : input.substr(0, at);
    const std::string ext = std::filesystem::path(path).extension().string();
    const std::string stem = std::filesystem::path(path).stem().string();
    if (ext != ".yaml" && ext != ".yml") return {imageio::readImage(input), stem};
    scene::Scene sc = loadScene(path, warnings);
    double t = sc.settings.durationSec / 2;
    if (at != std::string::npos) {
        const std::string when = input.substr(at + 1);
        if (when == "end") t = sc.settings.durationSec;
        else if (!scene::parseNumber(when, t)) throw InputError(input + ": expected SCENE@SECONDS or SCENE@end");
        t = checkedTime(t, sc.settings);
    }
    const int w = std::min(sc.settings.width, 2 * cellWidth);
    const int h = std::max(1, static_cast<int>(std::lround(double(sc.settings.height) * w / sc.settings.width)));
    if (!context) context = render::createOffscreenContext();
    const auto typesetter = typesetterFor(sc);
    render::Renderer renderer(*context, {w, h, 4}, typesetter.get());
    renderer.stopWhen([] { return gStopSignal != 0; });
    const DrawList frame = FrameSource(sc, w, h, typesetter.get(), warnings.sink()).at(t);
    return {atTime(t, [&] { return renderer.render(frame); }), stem + " (t = " + exact(t) + " s)"};
}

int cmdSheet(const std::vector<std::string>& inputs, const std::string& output, const sheet::SheetLayout& layout,
             std::ostream& err) {
    WarningPrinter warnings(err);
    SignalGuard signals;
    std::unique_ptr<render::GlContext> context;
    std::vector<sheet::SheetItem> items;
    for (const std::string& input : inputs) {
        if (gStopSignal) throw Interrupted{gStopSignal};
        items.push_back(sheetItem(input, layout.cellWidth, context, warnings));
    }
    const text::Typesetter typesetter(text::Typesetter::defaultFonts());
    const ImageRGBA8 sheetImage = sheet::composeSheet(items, layout, typesetter);
    if (gStopSignal) throw Interrupted{gStopSignal};
    imageio::writeStill(output, sheetImage);
    warnings.flush();
    err << "wrote " << output << " (" << sheetImage.width() << "x" << sheetImage.height() << ", " << items.size()
        << " pictures)\n";
    return 0;
}

// ---- eval -----------------------------------------------------------------

int cmdEval(const std::string& scenePath, std::optional<double> time, bool json, std::ostream& out,
            std::ostream& err) {
    WarningPrinter warnings(err);
    scene::Scene sc = loadScene(scenePath, warnings);
    const double t = checkedTime(time.value_or(0.0), sc.settings);
    const scene::Environment env = scene::evaluateValues(sc, t, warnings.sink());
    warnings.flush();
    // The loader keeps values in dependency order; print them as the file has them.
    std::vector<const scene::NamedValue*> order;
    for (const scene::NamedValue& nv : sc.values) order.push_back(&nv);
    std::stable_sort(order.begin(), order.end(), [](const scene::NamedValue* a, const scene::NamedValue* b) {
        return std::pair(a->loc.line, a->loc.column) < std::pair(b->loc.line, b->loc.column);
    });
    std::string text = json ? "{\"time\": " + exact(t) + ", \"values\": {" : "";
    bool first = true;
    for (const scene::NamedValue* nv : order) {
        const scene::Value& v = env.at(nv->name);
        if (json) {
            // JSON has no inf or nan: such a number is written as null, and said so.
            if (!scene::isFinite(v))
                warnings.sink()(nv->loc.str() + ": warning: value " + nv->name + " = " + valueText(v) + " at t = " +
                                exact(t) + " s is not finite; JSON has no such number, so it is written as null");
            text += (first ? "" : ", ") + jsonString(nv->name) + ": " + valueJson(v);
        } else {
            text += nv->name + " = " + valueText(v) + "\n";
        }
        first = false;
    }
    if (json) text += "}}\n";
    out << text;
    warnings.flush();
    return 0;
}

// ---- matrix ---------------------------------------------------------------

math::Vec3 parseAxis(const std::string& text) {
    std::vector<double> parts;
    std::string item;
    std::istringstream in(text);
    while (std::getline(in, item, ',')) {
        double v;
        if (!scene::parseNumber(item, v)) throw InputError("--axis: '" + item + "' is not a number (expected X,Y,Z)");
        parts.push_back(v);
    }
    if (parts.size() != 3) throw InputError("--axis: expected three numbers X,Y,Z, got '" + text + "'");
    return {parts[0], parts[1], parts[2]};
}

double parseAngle(const std::string& text) {
    double v;
    const bool hasUnit = text.find("deg") != std::string::npos || text.find("rad") != std::string::npos ||
                         text.find("pi") != std::string::npos;
    if (!hasUnit || !scene::parseNumber(text, v))
        throw InputError("--angle: expected an angle with a unit, e.g. 90deg, 1.5708rad or pi/2; got '" + text + "'");
    return v;
}

int cmdMatrix(const std::string& axisText, const std::string& angleText, bool json, std::ostream& out,
              std::ostream& err) {
    const math::Vec3 axis = parseAxis(axisText);
    const double angle = parseAngle(angleText);
    const math::CheckedAxis checked = math::checkAxis(axis, "--axis");
    if (!checked.wasUnit) err << "cgem: warning: " << math::nonUnitAxisWarning(checked, "--axis") << "\n";
    const math::Mat3 m = math::rotationMatrix(checked.unitAxis, angle);
    if (json) {
        const math::Vec3& a = checked.unitAxis;
        out << "{\"axis\": [" << exact(a.x) << ", " << exact(a.y) << ", " << exact(a.z) << "], \"axis_length\": "
            << exact(checked.length) << ", \"angle_rad\": " << exact(angle) << ", \"matrix\": [";
        for (int r = 0; r < 3; ++r)
            out << (r ? ", " : "") << "[" << exact(m[0][r]) << ", " << exact(m[1][r]) << ", " << exact(m[2][r]) << "]";
        out << "]}\n";
    } else {
        // Rows of M_R (GLM stores columns: m[col][row]).
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c) {
                const double v = std::abs(m[c][r]) < 5e-16 ? 0.0 : m[c][r];  // no "-0.000000000"
                out << (c ? "  " : "") << std::setw(13) << std::fixed << std::setprecision(9) << v;
            }
            out << "\n";
        }
    }
    return 0;
}

}  // namespace

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    CLI::App app{"cgem: renders the media of \"Rotation About an Arbitrary Axis\" from scene files, headless.", "cgem"};
    app.set_version_flag("--version", kVersion);
    app.require_subcommand(1);
    app.fallthrough(false);

    std::string scenePath, axisText, angleText, stillOut;
    std::vector<std::string> outputs;
    std::optional<double> timeSec;  // unset: still, the end of the scene; eval, 0
    bool json = false;
    FrameOptions fo;

    auto* render = app.add_subcommand(
        "render", "Render a scene to video (.mp4, .webm, .avi, .gif, DIR/ for PNGs, .y4m, or - for y4m on stdout)");
    render->add_option("scene", scenePath, "Scene file (YAML)")->required();
    render->add_option("-o,--output", outputs,
                       "Output: FILE.mp4|.webm|.avi|.gif|.y4m, DIR/ (PNG sequence) or - (y4m on stdout); "
                       "CODEC:OUTPUT picks that output's codec (e.g. divx:out.avi); repeat for several outputs "
                       "from one render (default: the scene's settings.output)");
    addFrameOptions(render, fo, true);
    // The names come from src/encode's format table, so a codec added there shows up here.
    render
        ->add_option("--codec", fo.codec,
                     "Codec for outputs without a CODEC: prefix (default: the container's first): " +
                         encode::codecChoicesText())
        ->check(CLI::Validator(
            [](std::string& name) {
                return encode::isCodecName(name) ? std::string()
                                                 : "unknown codec '" + name + "'; codecs: " + encode::codecChoicesText();
            },
            "CODEC"));
    render->add_option("--crf", fo.crf,
                       "Constant quality where the codec has one: h264 0..51 (default 18), hevc 0..51 (22), "
                       "vp9 0..63 (31), av1 1..63 (32), msmpeg4v3 and divx quantizer 1..31 (3)");
    render->add_option("--bitrate", fo.bitrate,
                       "Average bit rate instead of constant quality, e.g. 2500k or 2.5M (h264, hevc, vp9, av1, "
                       "msmpeg4v3, divx)");

    auto* still = app.add_subcommand("still", "Render one frame of a scene to an image (.png; .tif, .jpg and .exr work too)");
    still->add_option("scene", scenePath, "Scene file (YAML)")->required();
    still->add_option("-t,--time", timeSec, "Time in seconds (default: the end of the scene, where figures settle)");
    still->add_option("-o,--output", stillOut, "Output image")->required();
    addFrameOptions(still, fo, false);

    auto* check = app.add_subcommand("check", "Validate a scene without rendering (no GL needed)");
    check->add_option("scene", scenePath, "Scene file (YAML)")->required();
    addFrameOptions(check, fo, true);  // the work budget depends on them, as render's does

    std::vector<std::string> lintSizes;
    double lintEvery = 0.1;
    auto* lintCmd = app.add_subcommand("lint", "Find what a paused frame would show wrong: text over text or shapes, "
                                               "text or shapes cut off, text too small, arrows end-on, shapes on top "
                                               "of each other (no GL needed); exit 1 when it finds any");
    lintCmd->add_option("scene", scenePath, "Scene file (YAML)")->required();
    lintCmd->add_option("--size", lintSizes, "Frame size WxH to lint at; give it again for more (default: the scene's)");
    lintCmd->add_option("--every", lintEvery, "Seconds between the frames looked at (default 0.1; the last frame always)");

    std::vector<std::string> sheetInputs;
    std::string sheetOut;
    sheet::SheetLayout sheetLayout;
    auto* sheetCmd = app.add_subcommand("sheet", "Put pictures in one grid, each captioned: image files, or scenes "
                                                 "(SCENE.yaml: its middle frame; SCENE.yaml@T or @end)");
    sheetCmd->add_option("inputs", sheetInputs, "Images (.png, .jpg, ...) and scenes")->required();
    sheetCmd->add_option("-o,--output", sheetOut, "The sheet image (.png, .jpg, .tif)")->required();
    sheetCmd->add_option("--columns", sheetLayout.columns, "Pictures per row")->capture_default_str();
    sheetCmd->add_option("--cell-width", sheetLayout.cellWidth, "Width of every picture, pixels")->capture_default_str();

    auto* eval = app.add_subcommand("eval", "Print every named value of a scene at a time, as the file lists them (no GL needed)");
    eval->add_option("scene", scenePath, "Scene file (YAML)")->required();
    eval->add_option("-t,--time", timeSec, "Time in seconds, within 0..the scene's duration (default: 0)");
    eval->add_flag("--json", json,
                   "Print JSON: {\"time\": T, \"values\": {NAME: {\"type\": number|vector|matrix, \"value\": ...}}} "
                   "(matrices by rows; a non-finite number is null, with a warning)");

    auto* matrix = app.add_subcommand("matrix", "Print M_R, the matrix of the rotation about an axis");
    matrix->add_option("--axis", axisText, "Rotation axis X,Y,Z (a non-unit axis is normalized, with a warning)")
        ->required()
        ->allow_extra_args(false);
    matrix->add_option("--angle", angleText, "Angle with unit: 90deg, 1.5708rad, pi/2")->required();
    matrix->add_flag("--json", json, "Print JSON: axis, axis_length, angle_rad, matrix (rows)");

    gStopSignal = 0;  // a signal belongs to the run it arrived in
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes arguments in reverse
    try {
        app.parse(reversed);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) {  // --help, --version
            app.exit(e, out, err);
            return 0;
        }
        err << "cgem: " << terminalSafe(e.what()) << "\nRun 'cgem --help' for usage.\n";
        return 2;
    }

    try {
        if (*render) return cmdRender(scenePath, outputs, fo, err);
        if (*still) return cmdStill(scenePath, timeSec, stillOut, fo, err);
        if (*check) return cmdCheck(scenePath, fo, out, err);
        if (*eval) return cmdEval(scenePath, timeSec, json, out, err);
        if (*lintCmd) return cmdLint(scenePath, lintSizes, lintEvery, fo, out, err);
        if (*sheetCmd) return cmdSheet(sheetInputs, sheetOut, sheetLayout, err);
        if (*matrix) return cmdMatrix(axisText, angleText, json, out, err);
    } catch (const InputError& e) {
        const std::string msg = e.what();
        // Scene errors already start with file:line:column.
        err << (msg.rfind(scenePath, 0) == 0 && !scenePath.empty() ? "" : "cgem: error: ") << terminalSafe(msg) << "\n";
        return 2;
    } catch (const Interrupted& i) {
        return reportInterrupted(err, i.signal);
    } catch (const render::Stopped&) {  // a signal arrived within a frame
        return reportInterrupted(err, gStopSignal);
    } catch (const std::exception& e) {
        // A write that a signal interrupted (EINTR) fails like any other; the
        // signal is the reason, so say that.
        if (const int sig = gStopSignal.load()) return reportInterrupted(err, sig);
        err << "cgem: error: " << terminalSafe(e.what()) << "\n";
        return 1;
    }
    return 2;
}

}  // namespace cgem::cli
