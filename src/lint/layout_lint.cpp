#include "lint/layout_lint.hpp"

#include "render/overlay.hpp"
#include "render/projection.hpp"
#include "render/screen_strokes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace cgem::lint {

namespace {

constexpr double kDegPerRad = 57.29577951308232;

std::string num(double v, const char* format = "%.0f") {
    char buf[32];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

const char* itemName(render::OverlayBox::Of of) {
    return of == render::OverlayBox::Of::Label ? "label" : of == render::OverlayBox::Of::Text ? "text" : "matrix";
}

double opacityOf(const DrawList& f, const render::OverlayBox& b) {
    switch (b.of) {
        case render::OverlayBox::Of::Label: return f.labels[b.index].material.opacity;
        case render::OverlayBox::Of::Text: return f.texts[b.index].material.opacity;
        case render::OverlayBox::Of::Matrix: return f.matrices[b.index].material.opacity;
    }
    return 0;
}

using render::ScreenStroke;

bool inside(const render::OverlayBox& b, glm::dvec2 p, double inset) {
    return p.x > b.x0 + inset && p.x < b.x1 - inset && p.y > b.y0 + inset && p.y < b.y1 - inset;
}

double overlapArea(const render::OverlayBox& a, const render::OverlayBox& b) {
    const double w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0), h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
    return w > 0 && h > 0 ? w * h : 0;
}

// Does the label name this stroke? Its anchor is the stroke's tip.
bool labels(const DrawList& f, const render::OverlayBox& box, const ScreenStroke& s) {
    return box.of == render::OverlayBox::Of::Label && render::labelNames(f.labels[box.index], s);
}

// Two straight strokes along one line, overlapping by more than their width.
bool coincident(const ScreenStroke& a, const ScreenStroke& b) {
    if (a.points.size() != 2 || b.points.size() != 2) return false;
    const glm::dvec3 da = a.points[1] - a.points[0], db = b.points[1] - b.points[0];
    const double la = glm::length(da), lb = glm::length(db);
    if (la < 1e-9 || lb < 1e-9) return false;
    const glm::dvec3 u = da / la;
    if (glm::length(glm::cross(u, db / lb)) > std::sin(1.0 / kDegPerRad)) return false;  // not parallel
    // A thin line inside a thick arrow is hidden, not fighting: only surfaces
    // of about the same size fight for the same pixels.
    if (std::min(a.radius, b.radius) < 0.75 * std::max(a.radius, b.radius)) return false;
    const double width = std::max(a.radius, b.radius);
    auto offLine = [&](const glm::dvec3& p) { return glm::length(glm::cross(p - a.points[0], u)); };
    if (offLine(b.points[0]) > width || offLine(b.points[1]) > width) return false;
    const double b0 = glm::dot(b.points[0] - a.points[0], u), b1 = glm::dot(b.points[1] - a.points[0], u);
    const double overlap = std::min(la, std::max(b0, b1)) - std::max(0.0, std::min(b0, b1));
    return overlap > 4 * width;
}

class Linter {
public:
    Linter(const DrawList& f, const LintSettings& s, const text::Typesetter& t)
        : f_(f),
          s_(s),
          boxes_(render::overlayBoxes(f, s.width, s.height, t)),
          strokes_(render::screenStrokes(f, s.width, s.height, s.minOpacity)),
          labelsWhere_(f.whereEach(DrawnItem::Label, f.labels.size())),
          textsWhere_(f.whereEach(DrawnItem::Text, f.texts.size())),
          matricesWhere_(f.whereEach(DrawnItem::Matrix, f.matrices.size())),
          primitivesWhere_(f.whereEach(DrawnItem::Primitive, f.primitives.size())) {
        boxes_.erase(std::remove_if(boxes_.begin(), boxes_.end(),
                                    [&](const render::OverlayBox& b) { return opacityOf(f, b) < s.minOpacity; }),
                     boxes_.end());
    }

    std::vector<Finding> run() {
        textOverText();
        textOverShapes();
        clipped();
        tooSmall();
        endOnArrows();
        coincidentShapes();
        if (unlisted_ > 0)
            out_.push_back({FindingKind::More, "", "",
                            std::to_string(unlisted_) +
                                " more problems in this frame are not listed (lint lists at most " +
                                std::to_string(kMaxFindingsPerFrame) + " a frame): fix those above and lint again"});
        return std::move(out_);
    }

private:
    // Where each box's and stroke's object is, looked up in what the
    // constructor worked out in one pass per kind (whereDrawn scans every
    // object: per pair of texts it made lint cubic).
    const std::string& whereBox(const render::OverlayBox& b) const {
        const std::vector<std::string>& of = b.of == render::OverlayBox::Of::Label  ? labelsWhere_
                                             : b.of == render::OverlayBox::Of::Text ? textsWhere_
                                                                                    : matricesWhere_;
        return b.index < of.size() ? of[b.index] : kUnknown;
    }
    const std::string& whereStroke(const ScreenStroke& s) const {
        return s.index < primitivesWhere_.size() ? primitivesWhere_[s.index] : kUnknown;
    }
    // Whether another finding is listed; counts it among the unlisted if not,
    // before its message is built.
    bool listing() {
        if (out_.size() < kMaxFindingsPerFrame) return true;
        ++unlisted_;
        return false;
    }
    void add(FindingKind k, std::string where, std::string other, std::string what) {
        if (!listing()) return;
        out_.push_back({k, std::move(where), std::move(other), std::move(what)});
    }

    void textOverText() {
        for (std::size_t i = 0; i < boxes_.size(); ++i)
            for (std::size_t j = i + 1; j < boxes_.size(); ++j) {
                const double area = overlapArea(boxes_[i], boxes_[j]);
                if (area < 4) continue;  // touching corners are not a collision
                if (!listing()) continue;
                add(FindingKind::TextOverText, whereBox(boxes_[i]), whereBox(boxes_[j]),
                    std::string("the ") + itemName(boxes_[i].of) + " overlaps the " + itemName(boxes_[j].of) +
                        " drawn at " + whereBox(boxes_[j]) + " by " + num(area) + " px²");
            }
    }

    void textOverShapes() {
        for (const ScreenStroke& s : strokes_) {
            const std::vector<glm::dvec2>& samples = s.samples;
            for (const render::OverlayBox& b : boxes_) {
                if (labels(f_, b, s) || whereBox(b) == whereStroke(s)) continue;  // its own shape
                const auto hit =
                    std::count_if(samples.begin(), samples.end(), [&](glm::dvec2 p) { return inside(b, p, 1.0); });
                if (hit == 0) continue;
                add(FindingKind::TextOverShape, whereBox(b), whereStroke(s),
                    std::string("the ") + itemName(b.of) + " lies over the " + s.name + " drawn at " + whereStroke(s));
            }
        }
    }

    void clipped() {
        const double mx = s_.safeMargin * s_.width, my = s_.safeMargin * s_.height;
        for (const render::OverlayBox& b : boxes_) {
            const double out = std::max({mx - b.x0, my - b.y0, b.x1 - (s_.width - mx), b.y1 - (s_.height - my)});
            if (out > 0.5)
                add(FindingKind::TextClipped, whereBox(b), "",
                    std::string("the ") + itemName(b.of) + " reaches " + num(out) + " px past the title-safe margin (" +
                        num(100 * s_.safeMargin) + "% of the frame)" +
                        (b.x0 < 0 || b.y0 < 0 || b.x1 > s_.width || b.y1 > s_.height ? ", off the frame" : ""));
        }
        for (const ScreenStroke& s : strokes_) {
            double out = 0;
            for (glm::dvec2 p : s.samples) out = std::max({out, -p.x, -p.y, p.x - s_.width, p.y - s_.height});
            if (out > 1)
                add(FindingKind::ShapeClipped, whereStroke(s), "",
                    std::string("the ") + s.name + " runs " + num(out) + " px off the frame");
        }
    }

    void tooSmall() {
        const double scale = s_.height / 720.0;
        auto check = [&](double sizePx, double opacity, DrawnItem item, std::size_t i, const char* name) {
            if (opacity < s_.minOpacity || sizePx * scale >= s_.minTextPx) return;
            add(FindingKind::TextTooSmall, f_.whereDrawn(item, i), "",
                std::string("the ") + name + " is " + num(sizePx * scale, "%.1f") + " px at " +
                    std::to_string(s_.height) + " rows; text is legible from " + num(s_.minTextPx) + " px (`size` " +
                    num(std::ceil(s_.minTextPx / scale)) + " or more)");
        };
        for (std::size_t i = 0; i < f_.labels.size(); ++i)
            check(f_.labels[i].sizePx, f_.labels[i].material.opacity, DrawnItem::Label, i, "label");
        for (std::size_t i = 0; i < f_.texts.size(); ++i)
            check(f_.texts[i].sizePx, f_.texts[i].material.opacity, DrawnItem::Text, i, "text");
        for (std::size_t i = 0; i < f_.matrices.size(); ++i)
            check(f_.matrices[i].sizePx, f_.matrices[i].material.opacity, DrawnItem::Matrix, i, "matrix");
    }

    void endOnArrows() {
        for (const ScreenStroke& s : strokes_) {
            if (!s.arrow || s.arrow->markEndOn) continue;  // marked: the overlay draws ⊙ or ⊗ over it
            const glm::dvec3 d = s.arrow->to - s.arrow->from;
            if (glm::length(d) < 1e-6) continue;  // not grown yet
            const glm::dvec3 sight = 0.5 * (s.arrow->from + s.arrow->to) - f_.camera.eye;
            const double cosine = std::abs(glm::dot(glm::normalize(d), glm::normalize(sight)));
            const double deg = std::acos(std::min(1.0, cosine)) * kDegPerRad;
            if (deg < s_.endOnDegrees)
                add(FindingKind::EndOnArrow, whereStroke(s), "",
                    "the arrow is " + num(deg, "%.1f") + "° from the line of sight (under " + num(s_.endOnDegrees) +
                        "°): it reads as a ball; turn the camera or mark it ⊙/⊗");
        }
    }

    void coincidentShapes() {
        for (std::size_t i = 0; i < strokes_.size(); ++i)
            for (std::size_t j = i + 1; j < strokes_.size(); ++j)
                if (coincident(strokes_[i], strokes_[j]) || coincident(strokes_[j], strokes_[i]))
                    add(FindingKind::Coincident, whereStroke(strokes_[i]), whereStroke(strokes_[j]),
                        std::string("the ") + strokes_[i].name + " lies on the " + strokes_[j].name + " drawn at " +
                            whereStroke(strokes_[j]) + ": the two fight for the same pixels");
    }

    const DrawList& f_;
    const LintSettings& s_;
    std::vector<render::OverlayBox> boxes_;
    std::vector<ScreenStroke> strokes_;
    std::vector<std::string> labelsWhere_, textsWhere_, matricesWhere_, primitivesWhere_;
    static inline const std::string kUnknown;
    std::vector<Finding> out_;
    std::size_t unlisted_ = 0;  // findings past kMaxFindingsPerFrame
};

}  // namespace

std::vector<Finding> lintFrame(const DrawList& frame, const LintSettings& settings,
                               const text::Typesetter& typesetter) {
    return Linter(frame, settings, typesetter).run();
}

void Report::add(const std::vector<Finding>& findings, double t, bool firstFrame, bool lastFrame) {
    std::unordered_map<std::string, std::size_t> seen;  // this frame's problems, as open_
    for (const Finding& f : findings) {
        std::string key = std::to_string(static_cast<int>(f.kind));
        key.append(1, '\0').append(f.where).append(1, '\0').append(f.other);
        std::size_t index = 0;
        if (const auto it = open_.find(key); it != open_.end()) {
            index = it->second;
            Problem& p = problems_[index];
            p.to = t;
            p.endHold = p.endHold || lastFrame;
        } else if (const auto again = seen.find(key); again != seen.end()) {
            index = again->second;  // twice in one frame: one problem
        } else {
            index = problems_.size();
            problems_.push_back({f, t, t, firstFrame, lastFrame});
        }
        seen.emplace(std::move(key), index);
    }
    // A problem not seen in this frame has ended (it leaves open_); if it
    // comes back it is told again.
    open_ = std::move(seen);
}

std::vector<std::string> Report::lines() const {
    std::vector<const Problem*> order;
    for (const Problem& p : problems_) order.push_back(&p);
    std::stable_sort(order.begin(), order.end(),
                     [](const Problem* a, const Problem* b) { return a->first.where < b->first.where; });
    std::vector<std::string> out;
    for (const Problem* p : order) {
        std::string when = p->from == p->to ? "t = " + num(p->from, "%g") + " s"
                                            : "t = " + num(p->from, "%g") + "–" + num(p->to, "%g") + " s";
        if (p->startHold) when += ", in the start hold";
        if (p->endHold) when += ", in the end hold";
        out.push_back((p->first.where.empty() ? std::string("?") : p->first.where) +
                      ": lint: " + kindName(p->first.kind) + ": " + p->first.what + " (" + when + ")");
    }
    return out;
}

const char* kindName(FindingKind kind) {
    switch (kind) {
        case FindingKind::TextOverText: return "text over text";
        case FindingKind::TextOverShape: return "text over a shape";
        case FindingKind::TextClipped: return "text cut off";
        case FindingKind::ShapeClipped: return "shape cut off";
        case FindingKind::TextTooSmall: return "text too small";
        case FindingKind::EndOnArrow: return "arrow end-on";
        case FindingKind::Coincident: return "shapes coincide";
        case FindingKind::More: return "more problems";
    }
    return "";
}

}  // namespace cgem::lint
