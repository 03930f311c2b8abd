#include "app/render_session.hpp"

#include "app/frame_source.hpp"
#include "app/render_source.hpp"
#include "core/atomic_file.hpp"
#include "encode/encode_pipeline.hpp"
#include "encode/webvtt.hpp"
#include "gl/renderer.hpp"
#include "render/work_budget.hpp"
#include "scene/captions.hpp"

#include <set>

namespace cgem::app {

namespace {

// The settings every output shares; a part's subtitle track holds the
// captions shown during it (concat keeps one of each).
encode::VideoSettings videoSettings(const VideoRender& r, const Captions& allCaptions, const RenderHooks& hooks) {
    const scene::Settings& s = r.scene.settings;
    encode::VideoSettings vs;
    vs.stop = hooks.stop;
    vs.width = s.width;
    vs.height = s.height;
    vs.fps = s.fps;
    vs.codec = r.options.codec;
    vs.crf = r.options.crf;
    vs.firstFrame = r.frames.first;
    const double from = static_cast<double>(r.frames.first) / s.fps;
    const double to = static_cast<double>(r.frames.last + 1) / s.fps;
    for (const TimedText& c : allCaptions)
        if (c.endSec > from && c.startSec < to) vs.captions.push_back(c);
    if (!r.options.bitrate.empty()) vs.bitRate = encode::parseBitRate(r.options.bitrate);
    vs.frameCount = r.frames.last - r.frames.first + 1;  // lets GIF refuse a clip too long to buffer up front
    vs.part =
        encode::PartTag{r.frames.first, r.frames.last, scene::frameCount(s), renderSourceId(r.sceneText, s, r.options)};
    vs.times = hooks.times;
    return vs;
}

std::string antiAliasingText(const render::RenderSettings& rs, const gl::Renderer& renderer) {
    if (rs.antiAliasing == render::AntiAliasing::Fxaa) return "fxaa (1 sample)";
    if (renderer.samples() > 1) return "msaa, " + std::to_string(renderer.samples()) + " samples";
    return "none (1 sample)";
}

// Two frames in flight: while GL draws one, this thread evaluates the next
// and finishes the one before (background, FXAA, overlays), so llvmpipe's
// threads and this one work at once. In a hold the frame equals the one
// before: the same pixels, sent again.
class FrameLoop {
public:
    FrameLoop(gl::Renderer& renderer, encode::EncodePipeline& pipeline) : renderer_(renderer), pipeline_(pipeline) {}

    void add(DrawList frame, double t) {
        if (drawn_ > 0 && frame == drawnFrame_) {
            if (inFlight_) handOn(nullptr, 0);
            inFlight_ = false;
            pipeline_.repeat();
            return;
        }
        if (inFlight_)
            handOn(&frame, t);
        else
            atTime(t, [&] { renderer_.draw(frame); });
        drawnFrame_ = std::move(frame);
        drawnAt_ = t;
        inFlight_ = true;
        ++drawn_;
    }

    void end() {
        if (inFlight_) handOn(nullptr, 0);
        inFlight_ = false;
    }

    long long drawn() const { return drawn_; }

private:
    // Reads the frame in flight back, finishes it and hands it on; `next`,
    // if any, is drawn in between, so GL draws it while the CPU finishes
    // this one.
    void handOn(const DrawList* next, double nextAt) {
        ImageRGBA8& image = pipeline_.nextBuffer();
        const gl::Renderer::DrawnPart part = atTime(drawnAt_, [&] { return renderer_.readBack(image); });
        if (next) atTime(nextAt, [&] { renderer_.draw(*next); });
        atTime(drawnAt_, [&] { renderer_.finish(drawnFrame_, image, part); });
        pipeline_.submit();
    }

    gl::Renderer& renderer_;
    encode::EncodePipeline& pipeline_;
    DrawList drawnFrame_;  // the frame drawn last, still to be read back and finished
    double drawnAt_ = 0;
    bool inFlight_ = false;
    long long drawn_ = 0;
};

// The captions file beside each video (one for a.mp4 and a.webm), after
// the videos are in place.
std::vector<std::string> writeCaptionFiles(const std::vector<encode::OutputRequest>& outputs,
                                           const Captions& captions) {
    std::set<std::string> files;
    if (!captions.empty())
        for (const auto& r : outputs)
            if (encode::captionsBesideVideo(r.path)) files.insert(encode::captionsPathFor(r.path));
    const std::string vtt = encode::webvttText(captions);
    for (const std::string& file : files)
        writeFileAtomically(file, reinterpret_cast<const unsigned char*>(vtt.data()), vtt.size(), "captions");
    return {files.begin(), files.end()};
}

}  // namespace

VideoRendered renderVideo(const VideoRender& r, const RenderHooks& hooks) {
    const scene::Settings& s = r.scene.settings;
    VideoRendered done;
    done.frames = r.frames.last - r.frames.first + 1;
    const render::RenderSettings rs = renderSettingsFor(r.options, s.width, s.height);
    render::checkBufferBudget(rs);  // a size too large is bad input, before any output opens
    render::checkTotalWork(s.width, s.height, done.frames);
    // Its .vtt beside is the whole scene's, as the full render's is.
    const Captions allCaptions = scene::timedCaptions(r.scene, hooks.warn);
    const encode::VideoSettings vs = videoSettings(r, allCaptions, hooks);
    // Open every output before rendering, so a bad path fails in milliseconds.
    std::vector<std::unique_ptr<encode::FrameSink>> sinks;
    for (const auto& out : r.outputs) {
        encode::VideoSettings each = vs;
        if (!out.codec.empty()) each.codec = out.codec;
        sinks.push_back(encode::openVideoOutput(out.path, each));
    }

    auto context = gl::createOffscreenContext();
    const auto typesetter = typesetterFor(r.scene);
    gl::Renderer renderer(*context, rs, typesetter.get());
    renderer.stopWhen(hooks.stop);
    renderer.measureInto(hooks.times);
    FrameSource source(r.scene, s.width, s.height, typesetter.get(), hooks.warn);
    // The outputs encode on their own threads while the next frame is drawn.
    encode::EncodePipeline pipeline(std::move(sinks), s.width, s.height,
                                    encode::EncodePipeline::buffersFor(s.width, s.height), hooks.encoderStarts);
    FrameLoop loop(renderer, pipeline);
    for (long long i = r.frames.first; i <= r.frames.last; ++i) {
        hooks.stop.throwIfAsked();
        // Time is an argument: frame i is at i / fps, and is the still at that time.
        const double t = static_cast<double>(i) / s.fps;
        DrawList frame;
        {
            StageClock clock(hooks.times, Stage::Evaluate);
            frame = source.at(t);
        }
        loop.add(std::move(frame), t);
        if (hooks.progress) hooks.progress(i - r.frames.first + 1);
    }
    loop.end();
    pipeline.drain();
    if (hooks.beforeFinishing) hooks.beforeFinishing();
    pipeline.finish();
    done.drawn = loop.drawn();
    done.antiAliasing = antiAliasingText(rs, renderer);
    done.captionFiles = writeCaptionFiles(r.outputs, allCaptions);
    done.captions = allCaptions.size();
    return done;
}

}  // namespace cgem::app
