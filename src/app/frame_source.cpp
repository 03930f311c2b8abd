#include "app/frame_source.hpp"

#include "core/error.hpp"
#include "scene/evaluate.hpp"

#include <algorithm>
#include <cmath>

namespace cgem::app {

// Fonts are loaded only for scenes that have text.
std::unique_ptr<text::Typesetter> typesetterFor(const scene::Scene& sc) {
    if (!scene::usesLabels(sc)) return nullptr;
    return std::make_unique<text::Typesetter>(text::Typesetter::defaultFonts());
}

FrameSource::FrameSource(const scene::Scene& scene, int width, int height, const text::Typesetter* typesetter,
                         WarningSink warn)
    : scene_(scene), warn_(std::move(warn)) {
    if (typesetter) placer_.emplace(width, height, *typesetter);
}

DrawList FrameSource::at(double t) {
    if (placer_) {
        const long long epoch = static_cast<long long>(std::floor(t / kEpochSec));
        if (epoch != epoch_ || t < lastTime_) {
            placer_->forget();
            epoch_ = epoch;
            nextStep_ = std::max(0LL, (epoch * kEpochSec - kLeadInSec) * kStepsPerSec);
        }
        lastTime_ = t;
        // Remember the grid's choices up to (not including) t. A grid time
        // the scene cannot be evaluated at (it may fail where no frame
        // falls) is passed over: only frames asked for report errors.
        const WarningSink quiet = [](const std::string&) {};
        for (double g; (g = static_cast<double>(nextStep_) / kStepsPerSec) < t; ++nextStep_) {
            ++stepsTaken_;
            try {
                DrawList step = scene::evaluate(scene_, g, quiet);
                placer_->place(step, true);
            } catch (const InputError&) {}
        }
    }
    DrawList frame = scene::evaluate(scene_, t, warn_);
    if (placer_) placer_->place(frame, false);
    return frame;
}

}  // namespace cgem::app
