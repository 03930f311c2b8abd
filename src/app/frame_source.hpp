#pragma once
// The frames of a scene as they are drawn: evaluated at a time, then their
// automatic labels placed. Placement remembers its choices (hysteresis) on a
// fixed grid, every 1/30 s, and never on the frames asked for, so the frame at
// t is the same whether it is one of a video's frames, a still, or a lint
// sample: frame k of a render equals the still at k / fps. So that a still
// late in a long scene costs no more than a few hundred grid steps, memory
// starts afresh every kEpochSec, warmed up over the kLeadInSec before.
#include "app/value_text.hpp"
#include "core/diagnostics.hpp"
#include "core/draw_list.hpp"
#include "core/error.hpp"
#include "render/label_placement.hpp"
#include "scene/scene.hpp"
#include "text/typesetter.hpp"

#include <memory>
#include <optional>

namespace cgem::app {

// Fonts are loaded only for scenes that have text.
std::unique_ptr<text::Typesetter> typesetterFor(const scene::Scene& sc);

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

class FrameSource {
public:
    static constexpr long long kStepsPerSec = 30;
    static constexpr long long kEpochSec = 10;
    static constexpr long long kLeadInSec = 2;

    // Without a typesetter (a scene with no text) frames are only evaluated.
    FrameSource(const scene::Scene& scene, int width, int height, const text::Typesetter* typesetter, WarningSink warn);

    // Times asked for in increasing order cost one grid step per 1/30 s
    // (and a lead-in per epoch); an earlier time replays its epoch.
    DrawList at(double timeSec);

    // Grid steps placed so far (what a late still costs).
    long long stepsTaken() const { return stepsTaken_; }

private:
    const scene::Scene& scene_;
    WarningSink warn_;
    std::optional<render::LabelPlacer> placer_;
    long long epoch_ = -1;  // the epoch the placer's memory belongs to
    long long nextStep_ = 0;  // the first grid time (in steps) not yet remembered
    double lastTime_ = 0;
    long long stepsTaken_ = 0;
};

}  // namespace cgem::app
