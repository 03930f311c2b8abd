#include "app/frame_options.hpp"

#include "app/value_text.hpp"
#include "core/error.hpp"
#include "core/limits.hpp"

#include <algorithm>
#include <charconv>
#include <sstream>

namespace cgem::app {

render::RenderSettings renderSettingsFor(const FrameOptions& o, int width, int height) {
    render::RenderSettings rs{width, height};
    const std::string aa = !o.aa.empty() ? o.aa : o.samples > 0 ? "msaa" : "fxaa";
    if (o.samples > 0 && aa != "msaa")
        throw InputError("--samples sets the samples of --aa msaa; it does not go with --aa " + aa);
    if (aa == "fxaa") {
        rs.antiAliasing = render::AntiAliasing::Fxaa;
        rs.msaaSamples = 1;
    } else {
        rs.msaaSamples = aa == "none" ? 1 : o.samples > 0 ? o.samples : 4;
    }
    return rs;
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

FrameRange parseFrameRange(const std::string& text, long long total) {
    const auto bad = [&] {
        return InputError("--frames: expected A-B, frame numbers from 0 with 0 <= A <= B <= " +
                          std::to_string(total - 1) + " (the scene has " + std::to_string(total) + " frames), e.g. 0-" +
                          std::to_string(std::max(0LL, total / 2 - 1)) + "; got '" + text + "'");
    };
    const auto dash = text.find('-');
    if (dash == std::string::npos || dash == 0 || dash + 1 >= text.size()) throw bad();
    FrameRange r;
    const char* begin = text.data();
    const char* end = text.data() + text.size();
    auto [p1, e1] = std::from_chars(begin, begin + dash, r.first);
    auto [p2, e2] = std::from_chars(begin + dash + 1, end, r.last);
    if (e1 != std::errc() || p1 != begin + dash || e2 != std::errc() || p2 != end) throw bad();
    if (r.first < 0 || r.first > r.last || r.last >= total) throw bad();
    return r;
}

// A --time must lie within the scene, 0..duration (NaN does not).
double checkedTime(double timeSec, const scene::Settings& s) {
    if (!(timeSec >= 0) || timeSec > s.durationSec)
        throw InputError("--time " + exact(timeSec) + ": must be within the scene's duration, 0.." +
                         exact(s.durationSec) + " s");
    return timeSec;
}

}  // namespace cgem::app
