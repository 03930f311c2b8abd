#pragma once
// What a frame will cost the renderer, worked out from the evaluated DrawList
// before anything is allocated, against fixed limits (scenes/README.md,
// "Limits"). The renderer checks it before every frame and `cgem check` checks
// the same for every frame, so whatever check accepts, render and still can do.
// Pure arithmetic over the frame and the fonts' metrics: no GL.
#include "core/draw_list.hpp"
#include "text/typesetter.hpp"

#include <cstddef>

namespace cgem::render {

struct RenderSettings;
class FrameTexts;

struct WorkLimits {
    static constexpr double kSegmentsPerSweep = 16384;  // one arc or cone: 91 turns
    static constexpr double kDashesPerLine = 16384;
    static constexpr double kTrianglesPerFrame = 1 << 21;  // about 150 MB of vertices
    static constexpr double kTextPixelsPerFrame = 1 << 26;  // every text's bitmap, halo margin included
    static constexpr double kHaloWorkPerFrame = 1 << 30;  // pixel visits of the halos' dilation
    static constexpr double kFrameBufferBytes = 2.0 * (1 << 30);  // GL buffers, readback and image
    // Pixels of every frame of one render, summed: an hour of 3840x2160 at
    // 60 fps (1.8e12), which is already half a day of drawing and encoding
    // here. Each limit alone allowed 16384x16384 at 240 fps for an hour.
    static constexpr double kPixelsPerRender = 2e12;
};

// Throws InputError, with the numbers, when `frames` frames of width x height
// are more work than kPixelsPerRender.
void checkTotalWork(int width, int height, long long frames);

// Throws InputError when frames of this size and sample count need more
// buffer memory than the limit.
void checkBufferBudget(const RenderSettings& settings);

// Throws InputError naming the object (DrawList::whereDrawn), the property
// and the limit when the frame asks for more than a limit. The typesetter may
// be null for a frame without text. Returns the bound on the frame's
// triangles it checked (MeshBuilder::maxTriangles summed), to size buffers by.
// The frame's texts, when the caller has them laid out already, are used
// rather than parsed again.
std::size_t checkFrameBudget(const DrawList& frame, const RenderSettings& settings, const text::Typesetter* typesetter,
                             const FrameTexts* texts = nullptr);

}  // namespace cgem::render
