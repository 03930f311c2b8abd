#include "cli/cli.hpp"

#include "app/frame_source.hpp"
#include "app/value_text.hpp"
#include "cli/chunk_plan.hpp"
#include "cli/command_support.hpp"
#include "cli/command_table.hpp"
#include "cli/warnings.hpp"
#include "core/error.hpp"
#include "core/keyframes.hpp"
#include "lint/layout_lint.hpp"
#include "math/rotation.hpp"
#include "render/overlay.hpp"
#include "render/work_budget.hpp"
#include "scene/evaluate.hpp"
#include "scene/load_yaml.hpp"
#include "scene/numbers.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iomanip>
#include <optional>
#include <set>
#include <sstream>

namespace cgem::cli {

namespace {

constexpr const char* kVersion = "0.1.0";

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
        warn(where + ": warning: " + what + " is cut off by the frame's edge at t = " + app::exact(t) + " s (" +
             std::to_string(s.width) + "x" + std::to_string(s.height) + "); move it inside or give it an offset");
    }
}

// ---- check ----------------------------------------------------------------

int cmdCheck(const std::string& scenePath, const app::FrameOptions& fo, std::ostream& out, std::ostream& err) {
    WarningPrinter warnings(err);
    scene::Scene sc = loadScene(scenePath, warnings);
    app::applyFrameOptions(fo, sc.settings);
    const scene::Settings& s = sc.settings;
    const render::RenderSettings rs = app::renderSettingsFor(fo, s.width, s.height);
    render::checkBufferBudget(rs);
    const long long frames = scene::frameCount(s);
    render::checkTotalWork(s.width, s.height, frames);  // before evaluating what could be days of frames
    // Evaluate every frame and hold it to the renderer's work budget: catches
    // failures that only appear mid-animation. Text cut off by the frame's
    // edge is looked for ten times a second.
    const auto typesetter = app::typesetterFor(sc);
    const long long stride = std::max(1, s.fps / 10);
    std::set<std::string> clippedReported;
    app::FrameSource placed(sc, s.width, s.height, typesetter.get(), warnings.sink());
    for (long long i = 0; i < frames; ++i) {
        const double t = static_cast<double>(i) / s.fps;
        const DrawList frame = scene::evaluate(sc, t, warnings.sink());
        app::atTime(t, [&] { render::checkFrameBudget(frame, rs, typesetter.get()); });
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
int cmdLint(const std::string& scenePath, const std::vector<std::string>& sizes, double every,
            const app::FrameOptions& fo, std::ostream& out, std::ostream& err) {
    WarningPrinter warnings(err);
    scene::Scene sc = loadScene(scenePath, warnings);
    app::applyFrameOptions(fo, sc.settings);
    if (!(every > 0)) throw InputError("--every: expected a positive number of seconds, got " + app::exact(every));
    const text::Typesetter typesetter(text::Typesetter::defaultFonts());
    const long long frames = scene::frameCount(sc.settings);
    const long long stride = std::max(1LL, static_cast<long long>(std::llround(every * sc.settings.fps)));
    std::size_t problems = 0;
    for (const std::string& size : sizes.empty() ? std::vector<std::string>{""} : sizes) {
        scene::Settings s = sc.settings;
        app::FrameOptions sized;
        sized.size = size;
        app::applyFrameOptions(sized, s);
        lint::LintSettings ls;
        ls.width = s.width;
        ls.height = s.height;
        lint::Report report;
        std::vector<long long> sampled;
        for (long long i = 0; i < frames; i += stride) sampled.push_back(i);
        if (sampled.back() != frames - 1) sampled.push_back(frames - 1);  // the end hold, always
        app::FrameSource source(sc, s.width, s.height, &typesetter, warnings.sink());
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
    err << scenePath << ": "
        << (problems ? std::to_string(problems) + " layout problem" + (problems == 1 ? "" : "s") : "lint clean")
        << "\n";
    return problems ? 1 : 0;
}

// ---- eval -----------------------------------------------------------------

int cmdEval(const std::string& scenePath, std::optional<double> time, bool json, std::ostream& out, std::ostream& err) {
    WarningPrinter warnings(err);
    scene::Scene sc = loadScene(scenePath, warnings);
    const double t = app::checkedTime(time.value_or(0.0), sc.settings);
    const scene::Environment env = scene::evaluateValues(sc, t, warnings.sink());
    warnings.flush();
    // The loader keeps values in dependency order; print them as the file has them.
    std::vector<const scene::NamedValue*> order;
    for (const scene::NamedValue& nv : sc.values) order.push_back(&nv);
    std::stable_sort(order.begin(), order.end(), [](const scene::NamedValue* a, const scene::NamedValue* b) {
        return std::pair(a->loc.line, a->loc.column) < std::pair(b->loc.line, b->loc.column);
    });
    std::string text = json ? "{\"time\": " + app::exact(t) + ", \"values\": {" : "";
    bool first = true;
    for (const scene::NamedValue* nv : order) {
        const scene::Value& v = env.at(nv->name);
        if (json) {
            // JSON has no inf or nan: such a number is written as null, and said so.
            if (!scene::isFinite(v))
                warnings.sink()(nv->loc.str() + ": warning: value " + nv->name + " = " + app::valueText(v) +
                                " at t = " + app::exact(t) +
                                " s is not finite; JSON has no such number, so it is written as null");
            text += (first ? "" : ", ") + app::jsonString(nv->name) + ": " + app::valueJson(v);
        } else {
            text += nv->name + " = " + app::valueText(v) + "\n";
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
        out << "{\"axis\": [" << app::exact(a.x) << ", " << app::exact(a.y) << ", " << app::exact(a.z)
            << "], \"axis_length\": " << app::exact(checked.length) << ", \"angle_rad\": " << app::exact(angle)
            << ", \"matrix\": [";
        for (int r = 0; r < 3; ++r)
            out << (r ? ", " : "") << "[" << app::exact(m[0][r]) << ", " << app::exact(m[1][r]) << ", "
                << app::exact(m[2][r]) << "]";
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

// Scene errors already start with where they are: the scene's path, or
// FILE:LINE:COLUMN (any of the scenes a still or sheet was given).
bool saysWhere(const std::string& msg, const std::string& scenePath) {
    if (!scenePath.empty() && msg.rfind(scenePath, 0) == 0) return true;
    const std::size_t error = msg.find(": error: ");
    if (error == std::string::npos) return false;
    // ...:LINE:COLUMN just before it.
    std::size_t end = error;
    for (int field = 0; field < 2; ++field) {
        std::size_t start = end;
        while (start > 0 && std::isdigit(static_cast<unsigned char>(msg[start - 1]))) --start;
        if (start == end || start == 0 || msg[start - 1] != ':') return false;
        end = start - 1;
    }
    return end > 0;
}

}  // namespace

// ---- plan -----------------------------------------------------------------

int cmdPlan(const std::string& scenePath, int chunks, bool json, const app::FrameOptions& fo, std::ostream& out,
            std::ostream& err) {
    WarningPrinter warnings(err);
    scene::Scene sc = loadScene(scenePath, warnings);
    app::applyFrameOptions(fo, sc.settings);
    const long long frames = scene::frameCount(sc.settings);
    const std::vector<app::FrameRange> plan = planChunks(frames, sc.settings.fps, chunks);
    if (!json) {
        for (const app::FrameRange& r : plan) out << r.first << "-" << r.last << "\n";
        return 0;
    }
    out << "{\"scene\": " << app::jsonString(scenePath) << ", \"frames\": " << frames
        << ", \"fps\": " << sc.settings.fps << ", \"keyframe_interval\": " << keyframeInterval(sc.settings.fps)
        << ", \"chunks\": [";
    for (std::size_t i = 0; i < plan.size(); ++i)
        out << (i ? ", " : "") << "{\"index\": " << i << ", \"first\": " << plan[i].first
            << ", \"last\": " << plan[i].last << ", \"frames\": \"" << plan[i].first << "-" << plan[i].last << "\"}";
    out << "]}\n";
    return 0;
}

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err, MediaCommands* media) {
    CLI::App app{"cgem: renders the media of \"Rotation About an Arbitrary Axis\" from scene files, headless.", "cgem"};
    app.set_version_flag("--version", kVersion);
    app.require_subcommand(1);
    app.fallthrough(false);

    ParsedArgs parsed;
    std::string& scenePath = parsed.scenePath;
    std::optional<double>& timeSec = parsed.timeSec;
    bool& json = parsed.json;
    app::FrameOptions& fo = parsed.fo;
    std::string axisText, angleText;
    addCommands(app, media != nullptr);  // in the table's order, which the help follows
    if (media) media->add(app, parsed);  // the media commands' options

    auto* check = commandIn(app, "check");
    check->add_option("scene", scenePath, "Scene file (YAML)")->required();
    addFrameOptions(check, fo, true);  // the work budget depends on them, as render's does

    std::vector<std::string> lintSizes;
    double lintEvery = 0.1;
    auto* lintCmd = commandIn(app, "lint");
    lintCmd->add_option("scene", scenePath, "Scene file (YAML)")->required();
    lintCmd->add_option("--size", lintSizes,
                        "Frame size WxH to lint at; give it again for more (default: the scene's)");
    lintCmd->add_option("--every", lintEvery,
                        "Seconds between the frames looked at (default 0.1; the last frame always)");

    auto* eval = commandIn(app, "eval");
    eval->add_option("scene", scenePath, "Scene file (YAML)")->required();
    eval->add_option("-t,--time", timeSec, "Time in seconds, within 0..the scene's duration (default: 0)");
    eval->add_flag("--json", json,
                   "Print JSON: {\"time\": T, \"values\": {NAME: {\"type\": number|vector|matrix, \"value\": ...}}} "
                   "(matrices by rows; a non-finite number is null, with a warning)");

    int planChunksWanted = 1;
    auto* plan = commandIn(app, "plan");
    plan->add_option("scene", scenePath, "Scene file (YAML)")->required();
    plan->add_option("--chunks", planChunksWanted, "How many parts (fewer when the scene has fewer 2 s segments)")
        ->check(CLI::Range(1, 100000))
        ->capture_default_str();
    plan->add_flag("--json", json,
                   "Print JSON: {\"scene\", \"frames\", \"fps\", \"keyframe_interval\", \"chunks\": [{\"index\", "
                   "\"first\", \"last\", \"frames\": \"A-B\"}]} (e.g. for a CI matrix)");
    addFrameOptions(plan, fo, true);  // -q, --size, --fps: the parts must be rendered with the same

    auto* matrix = commandIn(app, "matrix");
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
        if (media)
            if (const std::optional<int> code = media->runChosen(parsed, out, err)) return *code;
        if (*check) return cmdCheck(scenePath, fo, out, err);
        if (*eval) return cmdEval(scenePath, timeSec, json, out, err);
        if (*lintCmd) return cmdLint(scenePath, lintSizes, lintEvery, fo, out, err);
        if (*matrix) return cmdMatrix(axisText, angleText, json, out, err);
        if (*plan) return cmdPlan(scenePath, planChunksWanted, json, fo, out, err);
    } catch (const InputError& e) {
        const std::string msg = e.what();
        err << (saysWhere(msg, scenePath) ? "" : "cgem: error: ") << terminalSafe(msg) << "\n";
        return 2;
    } catch (const Cancelled& c) {  // a stop signal, between frames or within one
        return reportInterrupted(err, c.signal != 0 ? c.signal : gStopSignal.load());
    } catch (const std::exception& e) {
        // A write that a signal interrupted (EINTR) fails like any other; the
        // signal is the reason, so say that.
        if (const int sig = gStopSignal.load()) return reportInterrupted(err, sig);
        err << "cgem: error: " << terminalSafe(e.what()) << "\n";
        return 1;
    }
    return 2;
}

bool needsMediaCommands(const std::vector<std::string>& args) {
    if (args.empty()) return false;
    if (args[0] == "--help" || args[0] == "-h") return true;  // the full help lists every command
    for (const CommandInfo& c : commandTable())
        if (c.weight == CommandWeight::Media && args[0] == c.name) return true;
    return false;
}

}  // namespace cgem::cli
