#pragma once
// The frames of a scene as they are drawn: evaluated at a time, then their
// automatic labels placed. Placement remembers its choices (hysteresis) on a
// fixed grid, every 1/30 s from t = 0, and never on the frames asked for, so
// the frame at t is the same whether it is one of a video's frames, a still,
// or a lint sample: frame k of a render equals the still at k / fps.
#include "core/diagnostics.hpp"
#include "core/draw_list.hpp"
#include "render/label_placement.hpp"
#include "scene/scene.hpp"
#include "text/typesetter.hpp"

#include <optional>

namespace cgem::cli {

class FrameSource {
public:
    static constexpr double kPlacementStepsPerSec = 30;

    // Without a typesetter (a scene with no text) frames are only evaluated.
    FrameSource(const scene::Scene& scene, int width, int height, const text::Typesetter* typesetter,
                WarningSink warn);

    // Times asked for in increasing order cost one grid step per 1/30 s;
    // an earlier time replays from t = 0.
    DrawList at(double timeSec);

private:
    const scene::Scene& scene_;
    WarningSink warn_;
    std::optional<render::LabelPlacer> placer_;
    long long nextStep_ = 0;  // the first grid time not yet remembered
    double lastTime_ = 0;
};

}  // namespace cgem::cli
