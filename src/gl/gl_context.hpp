#pragma once
// The offscreen OpenGL context behind one tiny interface, so the OSMesa
// implementation can be swapped (e.g. for EGL surfaceless) without touching
// the renderer.
#include <memory>
#include <string>

namespace cgem::gl {

class GlContext {
public:
    virtual ~GlContext() = default;
    virtual void makeCurrent() = 0;
    // "OpenGL 4.5 (Core Profile) Mesa ... llvmpipe ..."
    virtual std::string description() const = 0;
};

// Creates a GL 4.5 core context that draws to no window. The renderer draws
// into its own framebuffer objects, so the context needs no default buffer
// larger than 1x1. Throws RuntimeError when no such context can be made.
std::unique_ptr<GlContext> createOffscreenContext();

}  // namespace cgem::gl
