#pragma once
// The textbook sign for a vector seen along the line of sight: a circled dot
// when it points at the viewer (⊙), a circled cross when it points away (⊗).
// A shaded arrow seen end-on is only a ball; the sign says which way it goes.
// It fades in as the arrow turns within kFadeStartDeg of the line of sight,
// fully drawn from kFullDeg, over the ball, under the labels.
#include "core/draw_list.hpp"
#include "core/image.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace cgem::render {

struct EndOnMark {
    glm::dvec2 center;  // pixels
    double radiusPx;
    bool towardViewer;  // ⊙; otherwise ⊗
    Color color;
    double opacity;
    std::size_t primitive;  // the arrow, in frame.primitives
};

constexpr double kEndOnFadeStartDeg = 17;
constexpr double kEndOnFullDeg = 13;

// The arrows of `frame` that ask for it (markEndOn) and are seen end-on enough.
std::vector<EndOnMark> endOnMarks(const DrawList& frame, int width, int height);

// Draws the mark: a disc of the background colour hiding the ball, a ring and
// a dot or a cross in the arrow's colour, anti-aliased.
void drawEndOnMark(ImageRGBA8& image, const EndOnMark& mark, Color background);

}  // namespace cgem::render
