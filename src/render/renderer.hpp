#pragma once
// Turns one evaluated frame (DrawList) into an RGBA image with OpenGL. Knows
// nothing of files, scenes or encoders.
#include "core/draw_list.hpp"
#include "core/image.hpp"
#include "render/gl_context.hpp"
#include "render/projection.hpp"  // clipFromWorld, projectToScreen: part of what callers see
#include "text/typesetter.hpp"

#include <functional>
#include <memory>
#include <stdexcept>

namespace cgem::render {

struct RenderSettings {
    int width = 1280;
    int height = 720;
    int msaaSamples = 4;  // clamped to what the driver offers; 1 disables MSAA
};

// A frame was abandoned because stopRequested said so.
struct Stopped : std::runtime_error {
    Stopped() : std::runtime_error("frame stopped on request") {}
};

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

    int samples() const;  // MSAA samples actually in use

    // Asked between the steps of a frame (tessellating each shape, drawing
    // each large one, reading back, each overlay), so a signal is honoured
    // within a frame, not after it; when it says stop, render() throws Stopped.
    void stopWhen(std::function<bool()> stopRequested);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace cgem::render
