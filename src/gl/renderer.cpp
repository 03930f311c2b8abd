#include "gl/renderer.hpp"

#include "core/error.hpp"
#include "core/limits.hpp"
#include "gl/gl.hpp"
#include "gl/gl_program.hpp"
#include "math/camera.hpp"
#include "render/content_rect.hpp"
#include "render/fxaa.hpp"
#include "render/mesh_builder.hpp"
#include "render/overlay.hpp"
#include "render/work_budget.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace cgem::gl {

// The render layer's CPU half (meshes, overlays, the work budget) is what
// this GL half draws with.
using namespace render;

namespace {

const char* kVertexShader = R"(#version 450 core
layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
uniform mat4 clipFromWorld;
uniform mat4 viewFromWorld;
out vec3 viewNormal;
out vec3 viewPosition;
void main() {
    gl_Position = clipFromWorld * vec4(worldPosition, 1.0);
    viewPosition = (viewFromWorld * vec4(worldPosition, 1.0)).xyz;
    viewNormal = mat3(viewFromWorld) * worldNormal;  // rigid view: no inverse-transpose needed
}
)";

// Lit in view space: a key light from the upper left behind the viewer, a soft
// fill, hemisphere ambient and a small highlight, so arrows read as 3D.
const char* kFragmentShader = R"(#version 450 core
in vec3 viewNormal;
in vec3 viewPosition;
uniform vec3 baseColor;
uniform float opacity;
uniform bool twoSided;
out vec4 fragColor;
void main() {
    vec3 n = normalize(viewNormal);
    if (twoSided && !gl_FrontFacing) n = -n;
    vec3 toEye = normalize(-viewPosition);
    if (twoSided && dot(n, toEye) < 0.0) n = -n;  // open surfaces: light the side we see
    const vec3 key = normalize(vec3(-0.45, 0.65, 0.6));
    const vec3 fill = normalize(vec3(0.6, -0.2, 0.5));
    float diffuse = max(dot(n, key), 0.0) * 0.62 + max(dot(n, fill), 0.0) * 0.18;
    float ambient = mix(0.30, 0.42, n.y * 0.5 + 0.5);
    vec3 h = normalize(key + toEye);
    // x^48 as x^32 * x^16 by squaring: llvmpipe's pow is exp2(48 log2 x),
    // several times dearer per pixel.
    float s1 = max(dot(n, h), 0.0), s2 = s1 * s1, s4 = s2 * s2, s8 = s4 * s4, s16 = s8 * s8;
    float specular = s16 * s16 * s16 * 0.28;
    vec3 color = baseColor * (ambient + diffuse) + vec3(specular);
    fragColor = vec4(min(color, vec3(1.0)), opacity);
}
)";

// One primitive's slice of the frame's vertex buffer and how to draw it.
struct DrawItem {
    GLint first = 0;
    GLsizei count = 0;
    Material material;
    bool twoSided = false;  // open surfaces (cone, disk, ...) are seen from both sides
    double viewDepth = 0;  // distance of the slice's centroid from the eye, for sorting
};

double centroidDistance(const std::vector<Vertex>& vertices, std::size_t first, std::size_t count,
                        const glm::dvec3& eye) {
    glm::dvec3 centroid(0);
    for (auto i = first; i < first + count; ++i) centroid += glm::dvec3(vertices[i].position);
    centroid /= static_cast<double>(count);
    return glm::length(centroid - eye);
}

// Tessellates one visible primitive into the mesh and says how to draw it;
// nothing for an invisible or empty one.
template <class P>
std::optional<DrawItem> tessellate(MeshBuilder& mesh, const P& prim, const glm::dvec3& eye) {
    if (prim.material.opacity <= 0.0) return std::nullopt;
    const std::size_t first = mesh.vertices().size();
    mesh.add(prim);  // a kind without an overload fails to compile here rather than vanish
    const std::size_t count = mesh.vertices().size() - first;
    if (count == 0) return std::nullopt;
    return DrawItem{static_cast<GLint>(first), static_cast<GLsizei>(count), prim.material, kTwoSided<P>,
                    centroidDistance(mesh.vertices(), first, count, eye)};
}

}  // namespace

struct Renderer::Impl {
    GlContext& context;
    RenderSettings settings;
    const text::Typesetter* typesetter = nullptr;
    GLint samples = 1;
    GLuint program = 0;
    GLuint vao = 0, vbo = 0;
    GLuint msaaFbo = 0, msaaColor = 0, msaaDepth = 0;
    GLuint resolveFbo = 0, resolveColor = 0;
    int targetWidth = 0, targetHeight = 0;  // the framebuffers' size: the part of the frame drawn, rounded up
    PixelRect drawnPart;  // of the frame draw() drew last
    GLint locClipFromWorld = -1, locViewFromWorld = -1, locBaseColor = -1, locOpacity = -1, locTwoSided = -1;
    MeshBuilder mesh;
    FxaaScratch fxaaScratch;
    StopToken stop;
    StageTimes* times = nullptr;

    Impl(GlContext& ctx, const RenderSettings& s, const text::Typesetter* t)
        : context(ctx), settings(s), typesetter(t) {
        context.makeCurrent();
        try {
            createResources();
        } catch (...) {
            release();  // no destructor runs for a half-made Impl
            throw;
        }
    }

    ~Impl() {
        context.makeCurrent();
        release();
    }

    void createResources() {
        program = linkProgram(kVertexShader, kFragmentShader);
        locClipFromWorld = uniformLocation(program, "clipFromWorld");
        locViewFromWorld = uniformLocation(program, "viewFromWorld");
        locBaseColor = uniformLocation(program, "baseColor");
        locOpacity = uniformLocation(program, "opacity");
        locTwoSided = uniformLocation(program, "twoSided");
        createVertexBuffer();
        GLint maxSamples = 1;
        glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
        checkGl("querying the sample count");
        samples = std::clamp(settings.msaaSamples, 1, std::max(1, static_cast<int>(maxSamples)));
        if (settings.antiAliasing == AntiAliasing::Fxaa) samples = 1;  // smoothed after readback
        createFramebuffers(settings.width, settings.height);
    }

    void createVertexBuffer() {
        glGenVertexArrays(1, &vao);
        glGenBuffers(1, &vbo);
        glBindVertexArray(vao);
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                              // GL takes a buffer offset as a pointer.
                              // NOLINTNEXTLINE(performance-no-int-to-ptr)
                              reinterpret_cast<void*>(offsetof(Vertex, position)));
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                              // NOLINTNEXTLINE(performance-no-int-to-ptr)
                              reinterpret_cast<void*>(offsetof(Vertex, normal)));
        checkGl("vertex buffer set-up");
    }

    // Framebuffers big enough for a drawn part of `need` pixels: kept while
    // they hold it without being a tile row or column too large (llvmpipe
    // clears all of them), otherwise made again at its size rounded up to
    // tiles. Making them costs about as much as drawing a frame, and a
    // moving figure changes size by a tile only now and then.
    void fitFramebuffers(int needWidth, int needHeight) {
        constexpr int kTile = 64;  // llvmpipe's tile
        auto rounded = [](int n, int limit) { return std::min(limit, (n + kTile - 1) / kTile * kTile); };
        const int w = rounded(needWidth, settings.width), h = rounded(needHeight, settings.height);
        if (targetWidth >= needWidth && targetHeight >= needHeight && targetWidth <= w + kTile &&
            targetHeight <= h + kTile)
            return;
        releaseFramebuffers();
        createFramebuffers(w, h);
    }

    void createFramebuffers(int w, int h) {
        targetWidth = w;
        targetHeight = h;
        // Multisampled colour + depth to draw into...
        // One sample means plain storage: Mesa rounds a multisample request of 1 up to 4.
        auto storage = [&](GLenum format) {
            if (samples > 1)
                glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
            else
                glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
        };
        glGenRenderbuffers(1, &msaaColor);
        glBindRenderbuffer(GL_RENDERBUFFER, msaaColor);
        storage(GL_RGBA8);
        if (samples > 1) glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &samples);
        glGenRenderbuffers(1, &msaaDepth);
        glBindRenderbuffer(GL_RENDERBUFFER, msaaDepth);
        storage(GL_DEPTH_COMPONENT24);
        glGenFramebuffers(1, &msaaFbo);
        glBindFramebuffer(GL_FRAMEBUFFER, msaaFbo);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaaColor);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaaDepth);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw RuntimeError("multisampled framebuffer is incomplete (" + std::to_string(samples) + " samples, " +
                               std::to_string(w) + "x" + std::to_string(h) + ")");
        // ...resolved into a single-sample colour buffer that is read back
        // (with one sample, what was drawn is read back as it is).
        if (samples == 1) {
            checkGl("framebuffer set-up");
            return;
        }
        glGenRenderbuffers(1, &resolveColor);
        glBindRenderbuffer(GL_RENDERBUFFER, resolveColor);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
        glGenFramebuffers(1, &resolveFbo);
        glBindFramebuffer(GL_FRAMEBUFFER, resolveFbo);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolveColor);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw RuntimeError("resolve framebuffer is incomplete");
        checkGl("framebuffer set-up");
    }

    // GL ignores the name 0, so this also frees a partly created set.
    void releaseFramebuffers() {
        glDeleteFramebuffers(1, &msaaFbo);
        glDeleteFramebuffers(1, &resolveFbo);
        glDeleteRenderbuffers(1, &msaaColor);
        glDeleteRenderbuffers(1, &msaaDepth);
        glDeleteRenderbuffers(1, &resolveColor);
        msaaFbo = resolveFbo = msaaColor = msaaDepth = resolveColor = 0;
        targetWidth = targetHeight = 0;
    }

    void release() {
        releaseFramebuffers();
        glDeleteBuffers(1, &vbo);
        glDeleteVertexArrays(1, &vao);
        glDeleteProgram(program);
    }

    // Tessellates and draws the frame, and returns with llvmpipe drawing it
    // on its own threads; readBack() waits for it.
    void draw(const DrawList& frame) {
        std::vector<DrawItem> opaque, translucent;
        const glm::mat4 clip = clipMatrix(frame);
        PixelRect drawn;
        {
            StageClock clock(times, Stage::Tessellate);
            const std::size_t triangles = checkFrameBudget(frame, settings, typesetter);  // before anything is built
            context.makeCurrent();
            tessellateFrame(frame, triangles, opaque, translucent);
            drawn = partToDraw(clip);
        }
        {
            StageClock clock(times, Stage::Draw);
            fitFramebuffers(drawn.width(), drawn.height());
            drawScene(frame, clip, drawn, opaque, translucent);
            finishWhenMeasuring();
        }
        stopIfAsked();
        if (samples > 1) {
            StageClock clock(times, Stage::AntiAlias);
            resolve(drawn);
            finishWhenMeasuring();
        }
        glFlush();  // llvmpipe starts drawing now, not when read back
        checkGl("drawing the frame");
        drawnPart = drawn;
    }

    // The CPU's part of a frame read back: the background around the drawn
    // part, FXAA, the overlays.
    void finish(const DrawList& frame, ImageRGBA8& image, const PixelRect& drawn) {
        {
            StageClock clock(times, Stage::Readback);
            fillBackground(drawn, image);
        }
        if (settings.antiAliasing == AntiAliasing::Fxaa) {
            StageClock clock(times, Stage::AntiAlias);
            // Outside the drawn part the picture is flat: nothing to smooth.
            applyFxaa(image, fxaaScratch, drawn);  // before the overlays: text is smoothed already
        }
        StageClock clock(times, Stage::Overlay);
        drawOverlays(image, frame, typesetter, stop);
    }

    // llvmpipe draws when it must; a stage is timed only once it has finished.
    void finishWhenMeasuring() const {
        if (times) glFinish();
    }

    void stopIfAsked() const { stop.throwIfAsked(); }

    // Drawn upside down (clip y negated), so glReadPixels, which returns
    // rows bottom-up, gives the picture's rows top-down with no flip pass;
    // the mirror turns front faces clockwise on screen.
    glm::mat4 clipMatrix(const DrawList& frame) const {
        const glm::dmat4 flipY(glm::dvec4(1, 0, 0, 0), glm::dvec4(0, -1, 0, 0), glm::dvec4(0, 0, 1, 0),
                               glm::dvec4(0, 0, 0, 1));
        return glm::mat4(flipY * clipFromWorld(frame.camera, static_cast<double>(settings.width) / settings.height));
    }

    // The part of the frame drawn with GL: what the triangles can cover, with
    // a ring of background at least kRing pixels wide wherever it stops short
    // of the frame's edge (FXAA's region needs one; the spare pixel absorbs
    // float rounding). Never empty, so the background colour is always read
    // back from GL rather than guessed.
    static constexpr int kRing = 2;
    PixelRect partToDraw(const glm::mat4& clip) const {
        const PixelRect whole{0, 0, settings.width, settings.height};
        if (!settings.cropToContent) return whole;
        const PixelRect r = contentRect(mesh.vertices(), clip, settings.width, settings.height, kRing);
        return r.empty() ? PixelRect{0, 0, 1, 1} : r;
    }

    // Every visible primitive into one buffer, remembering slices; translucent
    // ones sorted back to front, to be blended over the opaque scene.
    void tessellateFrame(const DrawList& frame, std::size_t triangles, std::vector<DrawItem>& opaque,
                         std::vector<DrawItem>& translucent) {
        mesh.clear();
        // Circles get the sides this frame's size and camera need, no more.
        const double focalPixels = 0.5 * settings.height / std::tan(0.5 * glm::radians(frame.camera.fovYDeg));
        mesh.setDetail({frame.camera.eye, focalPixels});  // the default tolerance
        // One allocation, sized by the bound the work budget checked: growing
        // the buffer by copies mid-frame would cost time no stop request can cut.
        mesh.reserveTriangles(triangles);
        for (const Primitive& p : frame.primitives) {
            stopIfAsked();
            const std::optional<DrawItem> item =
                std::visit([&](const auto& prim) { return tessellate(mesh, prim, frame.camera.eye); }, p);
            if (item) (item->material.opacity >= 1.0 ? opaque : translucent).push_back(*item);
        }
        std::stable_sort(translucent.begin(), translucent.end(),
                         [](const DrawItem& a, const DrawItem& b) { return a.viewDepth > b.viewDepth; });
    }

    // Draws the `drawn` part of the frame into the framebuffers' corner: the
    // whole frame's viewport, moved so that part's corner lands there.
    void drawScene(const DrawList& frame, const glm::mat4& clip, const PixelRect& drawn,
                   const std::vector<DrawItem>& opaque, const std::vector<DrawItem>& translucent) {
        const glm::mat4 view(math::lookAtGuarded(frame.camera.eye, frame.camera.target, frame.camera.upHint));

        glBindFramebuffer(GL_FRAMEBUFFER, msaaFbo);
        glViewport(-drawn.x0, -drawn.y0, settings.width, settings.height);
        glClearColor(frame.background.r, frame.background.g, frame.background.b, 1.0f);
        glClearDepth(1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        verticesSinceFinish = 0;
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glFrontFace(GL_CW);
        if (samples > 1) glEnable(GL_MULTISAMPLE);

        glUseProgram(program);
        glUniformMatrix4fv(locClipFromWorld, 1, GL_FALSE, glm::value_ptr(clip));
        glUniformMatrix4fv(locViewFromWorld, 1, GL_FALSE, glm::value_ptr(view));
        glBindVertexArray(vao);
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices().size() * sizeof(Vertex)),
                     mesh.vertices().data(), GL_STREAM_DRAW);
        checkGl("uploading the frame's vertices");

        glDisable(GL_BLEND);
        glDepthMask(GL_TRUE);
        // A closed opaque mesh shows only its front faces: culling the back
        // ones halves what llvmpipe rasterizes and shades, same pixels.
        glCullFace(GL_BACK);
        for (const DrawItem& item : opaque) {
            if (item.twoSided)
                glDisable(GL_CULL_FACE);
            else
                glEnable(GL_CULL_FACE);
            draw(item);
        }
        glDisable(GL_CULL_FACE);

        glEnable(GL_BLEND);
        // Alpha stays 1 in the framebuffer: the picture is opaque.
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
        glDepthMask(GL_FALSE);
        glEnable(GL_CULL_FACE);
        for (const DrawItem& item : translucent) {
            // Far side first, then near side, so a closed or convex surface
            // blends in the right order with itself.
            glCullFace(GL_FRONT);
            draw(item);
            glCullFace(GL_BACK);
            draw(item);
        }
        glDisable(GL_CULL_FACE);
        glDepthMask(GL_TRUE);
        glDisable(GL_BLEND);
        checkGl("drawing the frame");
    }

    void draw(const DrawItem& item) {
        glUniform3f(locBaseColor, item.material.color.r, item.material.color.g, item.material.color.b);
        glUniform1f(locOpacity, static_cast<float>(item.material.opacity));
        glUniform1i(locTwoSided, item.twoSided ? 1 : 0);
        glDrawArrays(GL_TRIANGLES, item.first, item.count);
        // llvmpipe may draw only when asked to finish: after every large share
        // of the frame it is finished here, so a stop request is seen within
        // the frame rather than after it. Typical frames never reach one share.
        verticesSinceFinish += item.count;
        if (verticesSinceFinish >= kVerticesPerFinish && stop.canAsk()) {
            glFinish();
            verticesSinceFinish = 0;
            stopIfAsked();
        }
    }
    static constexpr GLsizei kVerticesPerFinish = 3 * 65536;
    GLsizei verticesSinceFinish = 0;

    // Averages the samples into the single-sample buffer that is read back.
    void resolve(const PixelRect& drawn) {
        const int w = drawn.width(), h = drawn.height();
        glBindFramebuffer(GL_READ_FRAMEBUFFER, msaaFbo);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo);
        glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }

    // Reads the drawn part back into its place in `image` (storage reused
    // when the size fits), rows top to bottom.
    PixelRect readBack(ImageRGBA8& image) {
        StageClock clock(times, Stage::Readback);
        context.makeCurrent();
        const PixelRect drawn = drawnPart;
        const int w = settings.width, h = settings.height;
        // One sample needs no resolve: read what was drawn.
        glBindFramebuffer(GL_READ_FRAMEBUFFER, samples > 1 ? resolveFbo : msaaFbo);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glPixelStorei(GL_PACK_ROW_LENGTH, w);
        if (image.width() != w || image.height() != h) image = ImageRGBA8(w, h);
        // The frame was drawn upside down: its bottom-up rows are the
        // picture's, top-down.
        std::uint8_t* corner = image.data() + static_cast<std::size_t>(drawn.y0) * image.rowBytes() +
                               4 * static_cast<std::size_t>(drawn.x0);
        glReadPixels(0, 0, drawn.width(), drawn.height(), GL_RGBA, GL_UNSIGNED_BYTE, corner);
        checkGl("reading back the frame");
        return drawn;
    }

    // Fills `image` around the drawn part with the background.
    static void fillBackground(const PixelRect& drawn, ImageRGBA8& image) {
        const int w = image.width(), h = image.height();
        if (drawn == PixelRect{0, 0, w, h}) return;
        // A pixel of the background ring on a side that stops short of the
        // frame's edge: the clear colour exactly as GL stored it.
        Rgba8 background;
        // (Two sides may give the same pixel: the order says which side is looked at first.)
        if (drawn.x0 > 0)
            background = image.at(drawn.x0, drawn.y0);  // NOLINT(bugprone-branch-clone)
        else if (drawn.x1 < w)
            background = image.at(drawn.x1 - 1, drawn.y0);
        else if (drawn.y0 > 0)
            background = image.at(drawn.x0, drawn.y0);
        else
            background = image.at(drawn.x0, drawn.y1 - 1);
        fillOutside(image, drawn, background);
    }
};

Renderer::Renderer(GlContext& context, const RenderSettings& settings, const text::Typesetter* typesetter) {
    if (settings.width <= 0 || settings.height <= 0 || settings.width > kMaxFrameSide ||
        settings.height > kMaxFrameSide)
        throw InputError("frame size " + std::to_string(settings.width) + "x" + std::to_string(settings.height) +
                         " is out of range (1.." + std::to_string(kMaxFrameSide) + " per side)");
    checkBufferBudget(settings);
    impl_ = std::make_unique<Impl>(context, settings, typesetter);
}

Renderer::~Renderer() = default;

ImageRGBA8 Renderer::render(const DrawList& frame) {
    ImageRGBA8 image;
    renderInto(frame, image);
    return image;
}

void Renderer::renderInto(const DrawList& frame, ImageRGBA8& image) {
    draw(frame);
    finish(frame, image, readBack(image));
}

void Renderer::draw(const DrawList& frame) { impl_->draw(frame); }

Renderer::DrawnPart Renderer::readBack(ImageRGBA8& image) { return {impl_->readBack(image)}; }

void Renderer::finish(const DrawList& frame, ImageRGBA8& image, const DrawnPart& part) {
    impl_->finish(frame, image, part.rect);
}

int Renderer::samples() const { return impl_->samples; }

void Renderer::stopWhen(StopToken stop) { impl_->stop = std::move(stop); }

void Renderer::measureInto(StageTimes* times) { impl_->times = times; }

}  // namespace cgem::gl
