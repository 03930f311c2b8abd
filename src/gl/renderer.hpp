#pragma once
// Turns one evaluated frame (DrawList) into an RGBA image with OpenGL. Knows
// nothing of files, scenes or encoders.
#include "core/cancel.hpp"
#include "core/draw_list.hpp"
#include "core/image.hpp"
#include "core/stage_times.hpp"
#include "gl/gl_context.hpp"
#include "render/projection.hpp"  // clipFromWorld, projectToScreen: part of what callers see
#include "render/render_settings.hpp"
#include "text/typesetter.hpp"

#include <functional>
#include <memory>
#include <stdexcept>

namespace cgem::gl {

using render::RenderSettings;

class Renderer {
public:
    // The context (and the typesetter, if any) must outlive the renderer.
    // Without a typesetter, frames with any text (labels, screen text,
    // matrices) are an error. Throws InputError for a bad size, RuntimeError
    // when GL set-up fails.
    Renderer(GlContext& context, const RenderSettings& settings, const text::Typesetter* typesetter = nullptr);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Draws the frame and reads it back, rows top to bottom, alpha 255.
    ImageRGBA8 render(const DrawList& frame);
    // The same into `image`, whose storage is reused when it has the frame's
    // size (a video's frames need no allocation each).
    void renderInto(const DrawList& frame, ImageRGBA8& image);

    // renderInto() in three steps, so that the CPU's part of one frame runs
    // while GL draws the next: draw() tessellates and submits a frame and
    // returns while llvmpipe draws it on its own threads; readBack() waits
    // for it and copies it into `image`; finish() completes that image on
    // the CPU (background, FXAA, overlays) with the frame it was drawn
    // from, also after the next frame's draw(). One frame at a time between
    // draw() and readBack().
    struct DrawnPart {
        PixelRect rect;  // the part of the frame GL drew; the rest is background
    };
    void draw(const DrawList& frame);
    DrawnPart readBack(ImageRGBA8& image);
    void finish(const DrawList& frame, ImageRGBA8& image, const DrawnPart& part);

    int samples() const;  // MSAA samples actually in use

    // Asked between the steps of a frame (tessellating each shape, drawing
    // each large one, reading back, each overlay), so a signal is honoured
    // within a frame, not after it; when it asks, render() throws Cancelled.
    void stopWhen(StopToken stop);

    // Adds each frame's stage times (tessellate, draw, resolve, readback,
    // overlay) to `times` (null: none), finishing GL after each stage so the
    // time is its own; `times` must outlive the frames it measures.
    void measureInto(StageTimes* times);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace cgem::gl
