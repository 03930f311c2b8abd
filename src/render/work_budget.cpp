#include "render/work_budget.hpp"

#include "core/error.hpp"
#include "render/frame_texts.hpp"
#include "render/mesh_builder.hpp"
#include "render/overlay.hpp"
#include "render/render_settings.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <variant>

namespace cgem::render {

namespace {

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

std::string count(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
}

[[noreturn]] void over(const std::string& where, const std::string& message) {
    throw InputError((where.empty() ? std::string() : where + ": ") + "error: " + message);
}

// Arcs, cones and dashed lines are cut into pieces by their own properties;
// each primitive kind is named (no catch-all), so a new kind does not compile
// until it says what it is cut into.
struct PieceCheck {
    const DrawList& frame;
    std::size_t index;
    // Named only when over (it is a string built per call).
    std::string where() const { return frame.whereDrawn(DrawnItem::Primitive, index); }
    void sweep(const char* shape, double sweepRad) const {
        const double segments = MeshBuilder::sweepSegments(sweepRad);
        if (segments > WorkLimits::kSegmentsPerSweep)
            over(where(), std::string("the ") + shape + "'s angle of " + num(sweepRad) + " rad needs " +
                              count(segments) + " segments; the limit is " + count(WorkLimits::kSegmentsPerSweep) +
                              " per arc or cone (91 turns)");
    }
    void operator()(const ArcPrim& arc) const { sweep("arc", arc.sweepRad); }
    void operator()(const ConeSurfacePrim& cone) const { sweep("cone", cone.sweepRad); }
    void operator()(const SegmentPrim& line) const {
        const double dashes = MeshBuilder::dashCount(line);
        if (dashes > WorkLimits::kDashesPerLine)
            over(where(), "the line's dash of " + num(line.dashLength) + " on a line " +
                              num(glm::length(line.to - line.from)) + " long makes " + count(dashes) +
                              " dashes; the limit is " + count(WorkLimits::kDashesPerLine) +
                              " per line (make `dash` longer)");
    }
    // Fixed pieces: what maxTriangles counts is their whole cost.
    void operator()(const ArrowPrim&) const {}
    void operator()(const DiskPrim&) const {}
    void operator()(const PointPrim&) const {}
    void operator()(const BoxPrim&) const {}
    void operator()(const PlanePrim&) const {}
};

void checkPieces(const DrawList& frame) {
    for (std::size_t i = 0; i < frame.primitives.size(); ++i) std::visit(PieceCheck{frame, i}, frame.primitives[i]);
}

double checkTriangles(const DrawList& frame) {
    double total = 0, largest = 0;
    std::size_t largestAt = 0;
    for (std::size_t i = 0; i < frame.primitives.size(); ++i) {
        const double n = static_cast<double>(MeshBuilder::maxTriangles(frame.primitives[i]));
        total += n;
        if (n > largest) largest = n, largestAt = i;
    }
    if (total > WorkLimits::kTrianglesPerFrame)
        over(frame.whereDrawn(DrawnItem::Primitive, largestAt),
             "the frame's shapes need " + count(total) + " triangles, the limit is " +
                 count(WorkLimits::kTrianglesPerFrame) + " per frame; the largest share (" + count(largest) +
                 ") is this object's");
    return total;
}

// Every text of the frame as the overlay will set it, with who drew it.
struct TextItem {
    const FrameText* text;
    DrawnItem item;
    std::size_t index;
};

std::vector<TextItem> textItems(const DrawList& frame, const FrameTexts& texts) {
    std::vector<TextItem> out;
    for (std::size_t i = 0; i < frame.labels.size(); ++i) out.push_back({&texts.label(i), DrawnItem::Label, i});
    for (std::size_t i = 0; i < frame.texts.size(); ++i) out.push_back({&texts.text(i), DrawnItem::Text, i});
    // A matrix is set as its entries and its label.
    for (std::size_t m = 0; m < texts.matrixCount(); ++m)
        for (std::size_t k = 0; k < texts.matrix(m).texts.size(); ++k)
            out.push_back({&texts.matrixText(m, k), DrawnItem::Matrix, m});
    return out;
}

void checkText(const DrawList& frame, const FrameTexts& texts, int width, int height,
               const text::Typesetter& typesetter) {
    const std::vector<TextItem> items = textItems(frame, texts);
    double pixels = 0, haloWork = 0;
    for (const TextItem& item : items) {
        const FrameText& t = *item.text;
        if (t.markup().empty()) continue;
        const text::Typesetter::Extent e = typesetter.bound(t.runs(), t.sizePx(), t.haloPx());
        const double area = e.width * e.height;
        pixels += area;
        // The halo is worked out for the part inside the frame only.
        const double visibleW = std::min(e.width, double(width)), visibleH = std::min(e.height, double(height));
        haloWork += (visibleW + 2.0 * t.haloPx()) * visibleH * (2.0 * t.haloPx() + 1);
        auto fail = [&](const std::string& why) {
            over(frame.whereDrawn(item.item, item.index), "the text at `size` " + num(t.sizePx() * 720.0 / height) +
                                                              " (" + num(t.sizePx()) + " px in a frame " +
                                                              std::to_string(height) + " rows tall) is up to " +
                                                              count(e.width) + " x " + count(e.height) + " px; " + why);
        };
        if (pixels > WorkLimits::kTextPixelsPerFrame)
            fail("the frame's texts come to " + count(pixels) + " px, the limit is " +
                 count(WorkLimits::kTextPixelsPerFrame) + " per frame (make the text smaller or shorter)");
        if (haloWork > WorkLimits::kHaloWorkPerFrame)
            fail("the halos around the frame's texts take " + count(haloWork) + " pixel visits, the limit is " +
                 count(WorkLimits::kHaloWorkPerFrame) + " per frame (make the text smaller or the frame lower)");
    }
}

}  // namespace

void checkBufferBudget(const RenderSettings& s) {
    // Multisampled colour and depth (4 + 4 bytes a sample), the resolved
    // colour, the readback and the image (4 bytes a pixel each), OSMesa's own.
    const double bytes = double(s.width) * s.height * (8.0 * std::max(1, s.msaaSamples) + 16);
    if (bytes > WorkLimits::kFrameBufferBytes)
        throw InputError("a " + std::to_string(s.width) + "x" + std::to_string(s.height) + " frame with " +
                         std::to_string(s.msaaSamples) + " samples per pixel needs " + count(bytes / (1 << 20)) +
                         " MiB of frame buffers; the limit is " + count(WorkLimits::kFrameBufferBytes / (1 << 20)) +
                         " MiB (use a smaller --size or fewer --samples)");
}

void checkTotalWork(int width, int height, long long frames) {
    const double pixels = double(width) * height * double(frames);
    if (pixels > WorkLimits::kPixelsPerRender) {
        char amount[64], limit[64];
        std::snprintf(amount, sizeof amount, "%.3g", pixels);
        std::snprintf(limit, sizeof limit, "%.3g", WorkLimits::kPixelsPerRender);
        throw InputError(std::to_string(frames) + " frames of " + std::to_string(width) + "x" + std::to_string(height) +
                         " are " + amount + " pixels to draw and encode; one render may have at most " + limit +
                         " (an hour of 3840x2160 at 60 fps): use a smaller size, fewer fps, a shorter scene, or render "
                         "it in parts (--frames)");
    }
}

std::size_t checkFrameBudget(const DrawList& frame, const RenderSettings& settings, const text::Typesetter* typesetter,
                             const FrameTexts* texts) {
    checkPieces(frame);
    const double triangles = checkTriangles(frame);
    // The renderer reports a frame with text and no fonts. The texts' markup
    // is parsed after the shapes are checked (what a frame over both limits
    // is refused for stays the same).
    if (!typesetter) return static_cast<std::size_t>(triangles);
    if (texts)
        checkText(frame, *texts, settings.width, settings.height, *typesetter);
    else
        checkText(frame, FrameTexts(frame, settings.height), settings.width, settings.height, *typesetter);
    return static_cast<std::size_t>(triangles);
}

}  // namespace cgem::render
