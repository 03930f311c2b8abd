#pragma once
// Automatic label placement. A label the scene did not pin with an offset
// (LabelPrim::autoPlace) goes at one of a ring of positions around its
// anchor: the one that covers least of the other text, the projected shapes
// and the frame's title-safe edge, and strays least from the usual spot
// (beyond an arrow's tip). A label keeps the position it had unless another
// is clearly better (hysteresis), so labels do not jump from frame to frame.
// The placer knows no time: whoever steps it decides which frames it
// remembers (scene/frame_source does so on a fixed grid, so a still and a
// video frame at the same time agree).
#include "core/draw_list.hpp"
#include "text/typesetter.hpp"

#include <glm/glm.hpp>

#include <map>
#include <string>

namespace cgem::render {

struct PlacementSettings {
    double safeMargin = 0.02;  // of each side, as the layout lint's title-safe margin
    std::size_t maxLabels = 512;  // a frame with more automatic labels keeps them where the rule puts them
    double hysteresis = 8;  // what leaving the position a label had costs (a crossed 2-px stroke sample costs 4)
};

class LabelPlacer {
public:
    LabelPlacer(int width, int height, const text::Typesetter& typesetter, PlacementSettings settings = {});

    // Writes placedPx for every automatic label of `frame` that is drawn.
    // With `remember`, these choices become the ones the next frames prefer.
    void place(DrawList& frame, bool remember);

    // Drops what was remembered (a new scene, or time going backwards).
    void forget() { chosen_.clear(); }

    // How many candidate positions every label has: the usual one, then
    // three rings of 16 directions around the anchor. A label on the middle
    // of a straight stroke (a side it names) has six more, beside the side at
    // a third, a half and two thirds along it, on either hand.
    static constexpr int kCandidates = 49;

private:
    int width_, height_;
    const text::Typesetter& typesetter_;
    PlacementSettings settings_;
    std::map<std::string, int> chosen_;  // label key -> candidate it had
};

}  // namespace cgem::render
