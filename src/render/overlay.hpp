#pragma once
// All 2D compositing over the finished 3D picture, in one place: labels
// anchored to world points, screen rectangles, screen text and bracketed
// matrices. Sizes and positions are pixels at 720 rows and scale with the
// frame; negative screen coordinates count from the right or bottom edge.
#include "core/cancel.hpp"
#include "core/draw_list.hpp"
#include "core/image.hpp"
#include "render/projection.hpp"
#include "text/typesetter.hpp"

#include <functional>
#include <vector>

namespace cgem::render {

class FrameTexts;

// What a ScreenMatrix becomes: plain rects and texts, no pixels, so tests and
// layout checks can read where each part lands.
struct MatrixLayout {
    std::vector<ScreenRect> brackets;  // per side: the bar, the top serif, the bottom serif
    std::vector<ScreenText> texts;  // entries column by column, top to bottom; then the label, if any
};
MatrixLayout layoutMatrix(const ScreenMatrix& matrix);

// How far from the centre of a w x h box its edge is along the unit direction u.
double boxReach(glm::dvec2 u, double w, double h);

// Where a label's centre goes when placement has not moved it (placedPx
// unset): beside its projected anchor plus offsetPx, or beyond the anchor
// along awayFrom -> anchor when the two differ, far enough that a box of
// boxW x boxH pixels clears it. `scale` is the frame's rows / 720.
glm::dvec2 labelRuleCenter(const LabelPrim& label, const ScreenPoint& anchor, const ScreenPoint& away, double boxW,
                           double boxH, double scale);

// Where each piece of text lands in a width x height frame: its ink box in
// pixels (without the halo), so a layout check can see what is cut off by the
// frame's edge. Matrices give one box for the bracketed block and its label.
struct OverlayBox {
    enum class Of { Label, Text, Matrix };
    Of of;
    std::size_t index;  // into frame.labels, frame.texts or frame.matrices
    double x0, y0, x1, y1;
};
// PinnedOnly leaves out the labels placement moves (autoPlace), which it
// lays out itself: they are not typeset for nothing.
enum class OverlayLabels { All, PinnedOnly };
std::vector<OverlayBox> overlayBoxes(const DrawList& frame, int width, int height, const text::Typesetter& typesetter,
                                     OverlayLabels labels = OverlayLabels::All);
// The same from the frame's texts laid out already (render/frame_texts.hpp).
std::vector<OverlayBox> overlayBoxes(const DrawList& frame, const FrameTexts& texts, int width, int height,
                                     const text::Typesetter& typesetter, OverlayLabels labels = OverlayLabels::All);

// The object that drew a box, "file:line:column", or "" when the frame does not say.
std::string drawnBy(const DrawList& frame, const OverlayBox& box);

// The halo around a label and around screen text, in pixels of a frame this tall.
int labelHaloPx(int height);
int textHaloPx(int height);

// Composites the frame's labels, then its rects, the matrices' brackets, its
// texts and the matrices' texts, each over what came before. Throws
// RuntimeError when the frame has labels, texts or matrices but no typesetter.
// `stop` is asked before each label and text; when it asks, throws Cancelled.
void drawOverlays(ImageRGBA8& image, const DrawList& frame, const text::Typesetter* typesetter,
                  const StopToken& stop = {});

}  // namespace cgem::render
