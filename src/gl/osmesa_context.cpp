// GlContext implemented with Mesa's OSMesa (software llvmpipe, no display).
#include "gl/gl.hpp"
#include "gl/gl_context.hpp"

#include "core/error.hpp"

#include <GL/osmesa.h>

#include <vector>

namespace cgem::gl {

void checkGl(const char* what) {
    GLenum err = glGetError();
    if (err == GL_NO_ERROR) return;
    std::string codes;
    while (err != GL_NO_ERROR) {
        char buf[16];
        std::snprintf(buf, sizeof buf, "0x%04x", err);
        codes += (codes.empty() ? "" : ", ") + std::string(buf);
        err = glGetError();
    }
    throw RuntimeError(std::string("OpenGL error in ") + what + ": " + codes);
}

namespace {

class OsMesaContext final : public GlContext {
public:
    OsMesaContext() {
        const int attribs[] = {
            OSMESA_FORMAT,
            OSMESA_RGBA,
            OSMESA_DEPTH_BITS,
            0,  // depth lives in the renderer's own framebuffers
            OSMESA_PROFILE,
            OSMESA_CORE_PROFILE,
            OSMESA_CONTEXT_MAJOR_VERSION,
            4,
            OSMESA_CONTEXT_MINOR_VERSION,
            5,
            0,
        };
        ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
        if (!ctx_)
            throw RuntimeError(
                "OSMesaCreateContextAttribs failed: Mesa could not create an OpenGL 4.5 core context "
                "(is libosmesa6 with the llvmpipe driver installed?)");
        makeCurrent();
        const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
        const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
        description_ = std::string("OpenGL ") + (version ? version : "?") + " on " + (renderer ? renderer : "?");
    }
    ~OsMesaContext() override { OSMesaDestroyContext(ctx_); }

    void makeCurrent() override {
        // OSMesa needs a client buffer to bind; 1x1 is enough since every frame
        // is drawn into framebuffer objects.
        if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1))
            throw RuntimeError("OSMesaMakeCurrent failed");
    }
    std::string description() const override { return description_; }

private:
    OSMesaContext ctx_ = nullptr;
    std::vector<unsigned char> buffer_ = std::vector<unsigned char>(4, 0);
    std::string description_;
};

}  // namespace

std::unique_ptr<GlContext> createOffscreenContext() { return std::make_unique<OsMesaContext>(); }

}  // namespace cgem::gl
