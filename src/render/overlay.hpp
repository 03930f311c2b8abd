#pragma once
// All 2D compositing over the finished 3D picture, in one place: labels
// anchored to world points, screen rectangles and screen text. Sizes and
// positions are pixels at 720 rows and scale with the frame; negative screen
// coordinates count from the right or bottom edge.
#include "core/draw_list.hpp"
#include "core/image.hpp"
#include "text/typesetter.hpp"

namespace cgem::render {

// Composites the frame's labels, then its rects, then its texts, each over
// what came before. Throws RuntimeError when the frame has labels or texts
// but no typesetter.
void drawOverlays(ImageRGBA8& image, const DrawList& frame, const text::Typesetter* typesetter);

}  // namespace cgem::render
