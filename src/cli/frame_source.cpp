#include "cli/frame_source.hpp"

#include "core/error.hpp"
#include "scene/evaluate.hpp"

namespace cgem::cli {

FrameSource::FrameSource(const scene::Scene& scene, int width, int height, const text::Typesetter* typesetter,
                         WarningSink warn)
    : scene_(scene), warn_(std::move(warn)) {
    if (typesetter) placer_.emplace(width, height, *typesetter);
}

DrawList FrameSource::at(double t) {
    if (placer_) {
        if (t < lastTime_) {
            placer_->forget();
            nextStep_ = 0;
        }
        lastTime_ = t;
        // Remember the grid's choices up to (not including) t. A grid time
        // the scene cannot be evaluated at (it may fail where no frame
        // falls) is passed over: only frames asked for report errors.
        const WarningSink quiet = [](const std::string&) {};
        for (double g; (g = nextStep_ / kPlacementStepsPerSec) < t; ++nextStep_) {
            try {
                DrawList step = scene::evaluate(scene_, g, quiet);
                placer_->place(step, true);
            } catch (const InputError&) {
            }
        }
    }
    DrawList frame = scene::evaluate(scene_, t, warn_);
    if (placer_) placer_->place(frame, false);
    return frame;
}

}  // namespace cgem::cli
