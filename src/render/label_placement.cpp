#include "render/label_placement.hpp"

#include "render/end_on_marks.hpp"
#include "render/frame_texts.hpp"
#include "render/overlay.hpp"
#include "render/projection.hpp"
#include "render/render_settings.hpp"
#include "render/screen_strokes.hpp"
#include "render/work_budget.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace cgem::render {

namespace {

// The weights of what a position costs. Covering text or leaving the safe
// area is all but forbidden (a fixed price for doing it at all, and more the
// more it does); crossing a shape costs per 2-pixel sample it covers;
// straying from the usual spot costs per em; leaving the position a label
// had costs the hysteresis (PlacementSettings) when that spot is clear, and
// kLeavingBlocked when it is not.
constexpr double kForbidden = 100;
constexpr double kTextOverlapPerEm2 = 100;
constexpr double kOutsidePerEm = 100;
constexpr double kForeignSample = 4.0;
constexpr double kOwnSample = 3.0;
constexpr double kStrayPerEm = 1.0;
constexpr double kMinObstacleOpacity = 0.15;  // as the lint: fainter shapes are not judged

constexpr double kLeavingBlocked = 2;  // or the hysteresis, when that is smaller
constexpr std::size_t kMaxStrokesForSides = 8192;
// Labels x strokes of the per-frame table of what each label may cross cheaply.
constexpr std::size_t kMaxOwnTable = std::size_t{1} << 22;

struct Box {
    double x0, y0, x1, y1;
};

// What a candidate costs: straying from the usual spot, and what it covers.
struct Cost {
    double stray = 0, blocked = 0;
    double total() const { return stray + blocked; }
};

Box boxAround(glm::dvec2 c, double w, double h) { return {c.x - w / 2, c.y - h / 2, c.x + w / 2, c.y + h / 2}; }

double overlapArea(const Box& a, const Box& b) {
    const double w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0), h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
    return w > 0 && h > 0 ? w * h : 0;
}

// Stroke samples binned by screen cell, so counting those under a box reads
// only the cells it covers. One array sorted by cell (no vector per cell:
// the grid is rebuilt every frame).
class SampleGrid {
public:
    SampleGrid(int width, int height, double cellSize, const std::vector<ScreenStroke>& strokes) : cell_(cellSize) {
        cols_ = std::max(1, static_cast<int>(std::ceil(width / cellSize)));
        rows_ = std::max(1, static_cast<int>(std::ceil(height / cellSize)));
        const std::size_t cells = static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_);
        std::vector<std::uint32_t> count(cells + 1, 0);
        auto inside = [&](glm::dvec2 p) { return p.x >= 0 && p.y >= 0 && p.x < cols_ * cell_ && p.y < rows_ * cell_; };
        // Each sample's cell, worked out once for both passes (off screen
        // covers nothing: kOffScreen).
        std::size_t total = 0;
        for (const ScreenStroke& st : strokes) total += st.samples.size();
        std::vector<std::size_t> cellOf;
        cellOf.reserve(total);
        for (const ScreenStroke& st : strokes)
            for (glm::dvec2 p : st.samples) {
                const std::size_t cell = inside(p) ? index(p.x, p.y) : kOffScreen;
                cellOf.push_back(cell);
                if (cell != kOffScreen) ++count[cell + 1];
            }
        for (std::size_t i = 1; i <= cells; ++i) count[i] += count[i - 1];
        start_ = count;
        samples_.resize(count[cells]);
        std::size_t k = 0;
        for (std::size_t s = 0; s < strokes.size(); ++s)
            for (glm::dvec2 p : strokes[s].samples)
                if (const std::size_t cell = cellOf[k++]; cell != kOffScreen)
                    samples_[count[cell]++] = {p, static_cast<int>(s)};
    }
    template <class Weight>
    double weigh(const Box& b, Weight&& weight) const {
        const int c0 = std::clamp(static_cast<int>(std::floor(b.x0 / cell_)), 0, cols_ - 1);
        const int c1 = std::clamp(static_cast<int>(std::floor(b.x1 / cell_)), 0, cols_ - 1);
        const int r0 = std::clamp(static_cast<int>(std::floor(b.y0 / cell_)), 0, rows_ - 1);
        const int r1 = std::clamp(static_cast<int>(std::floor(b.y1 / cell_)), 0, rows_ - 1);
        double sum = 0;
        for (int r = r0; r <= r1; ++r) {
            // The cells of a row are contiguous in the array.
            const std::size_t first = static_cast<std::size_t>(r) * static_cast<std::size_t>(cols_);
            for (std::uint32_t i = start_[first + static_cast<std::size_t>(c0)];
                 i < start_[first + static_cast<std::size_t>(c1) + 1]; ++i) {
                const Sample& s = samples_[i];
                if (s.p.x > b.x0 && s.p.x < b.x1 && s.p.y > b.y0 && s.p.y < b.y1) sum += weight(s.stroke);
            }
        }
        return sum;
    }

private:
    struct Sample {
        glm::dvec2 p;
        int stroke;
    };
    std::size_t index(double x, double y) const {
        return static_cast<std::size_t>(static_cast<int>(y / cell_)) * static_cast<std::size_t>(cols_) +
               static_cast<std::size_t>(x / cell_);
    }
    static constexpr std::size_t kOffScreen = ~std::size_t{0};
    double cell_;
    int cols_, rows_;
    std::vector<std::uint32_t> start_;  // per cell, its first sample; one more at the end
    std::vector<Sample> samples_;
};

// One automatic label being placed.
struct Candidate {
    glm::dvec2 center;
    double stray;  // in em
};

struct Placing {
    std::size_t label;
    std::string key;
    std::string where;
    glm::dvec2 anchor;
    double width, height, em;
    std::vector<Candidate> candidates;
    int previous = -1;
    int chosen = 0;
    // Per candidate, the parts of its cost that do not depend on where the
    // other labels are: worked out on the first pass, reused on the second.
    struct Settled {
        double overFixed = -1, outside = 0, strokes = 0;  // overFixed < 0: not yet
    };
    std::vector<Settled> settled;
};

// The screen segment of the straight stroke a label sits on the middle of
// (a parallelogram's side), if any: such a label may also slide along it.
struct Side {
    glm::dvec2 from, to;
};

std::optional<Side> sideOf(const LabelPrim& label, const std::vector<ScreenStroke>& strokes) {
    if (glm::length(label.anchor - label.awayFrom) > 1e-12) return std::nullopt;  // an arrow's tip label
    for (const ScreenStroke& s : strokes) {
        if (s.points.size() != 2 || s.samples.size() < 2 || !labelNames(label, s)) continue;
        const glm::dvec3 d = s.points[1] - s.points[0];
        const double u = glm::dot(label.anchor - s.points[0], d) / glm::dot(d, d);
        if (u > 0.05 && u < 0.95) return Side{s.samples.front(), s.samples.back()};
    }
    return std::nullopt;
}

std::vector<Candidate> candidatesFor(const LabelPrim& label, const ScreenPoint& anchor, const ScreenPoint& away,
                                     double w, double h, double scale, const std::optional<Side>& side) {
    const double em = label.sizePx * scale;
    const glm::dvec2 usual = labelRuleCenter(label, anchor, away, w, h, scale);
    const bool pointsAway = away.visible && glm::length(label.anchor - label.awayFrom) > 1e-12;
    const bool endOn = pointsAway && glm::length(anchor.px - away.px) < 1.2 * em;
    // Clear an arrow's tip by a few pixels, its end-on head disc by half an
    // em, and a point by a third of an em.
    const double gap = endOn ? 0.5 * em : pointsAway ? 6.0 * scale : em / 3;
    std::vector<Candidate> out;
    out.push_back({usual, 0.0});
    constexpr double kRingStepEm[3] = {0, 0.6, 1.4};  // how much farther out each ring is
    // Sixteen directions, a sixteenth of a turn apart (worked out once).
    static const std::array<glm::dvec2, 16> kDirections = [] {
        std::array<glm::dvec2, 16> d;
        for (int k = 0; k < 16; ++k) {
            const double angle = k * (3.14159265358979323846 / 8);
            d[static_cast<std::size_t>(k)] = {std::cos(angle), std::sin(angle)};
        }
        return d;
    }();
    for (int ring = 0; ring < 3; ++ring)
        for (const glm::dvec2& u : kDirections) {
            const glm::dvec2 c = anchor.px + u * (boxReach(u, w, h) + gap + kRingStepEm[ring] * em);
            out.push_back({c, glm::length(c - usual) / em});
        }
    // Beside its side, on either hand, a third, half and two thirds along it.
    if (side && glm::length(side->to - side->from) > 1e-9) {
        const glm::dvec2 along = glm::normalize(side->to - side->from);
        const glm::dvec2 normal{-along.y, along.x};
        for (double f : {1.0 / 3, 0.5, 2.0 / 3})
            for (double hand : {1.0, -1.0}) {
                const glm::dvec2 u = hand * normal;
                const glm::dvec2 c = side->from + f * (side->to - side->from) + u * (boxReach(u, w, h) + gap);
                out.push_back({c, glm::length(c - usual) / em});
            }
    }
    return out;
}

bool isAutomatic(const LabelPrim& l) { return l.autoPlace && l.material.opacity > 0 && !l.markup.empty(); }

// What stays put: screen text, matrices, pinned labels, and the ⊙ and ⊗
// marks (read as shapes, so no text covers them, their own arrow's label
// included).
std::vector<Box> fixedBoxes(const DrawList& frame, const FrameTexts& texts, int width, int height,
                            const text::Typesetter& typesetter) {
    std::vector<Box> fixed;
    for (const OverlayBox& b : overlayBoxes(frame, texts, width, height, typesetter, OverlayLabels::PinnedOnly))
        fixed.push_back({b.x0, b.y0, b.x1, b.y1});
    for (const EndOnMark& m : endOnMarks(frame, width, height))
        if (m.opacity >= kMinObstacleOpacity)
            fixed.push_back(
                {m.center.x - m.radiusPx, m.center.y - m.radiusPx, m.center.x + m.radiusPx, m.center.y + m.radiusPx});
    return fixed;
}

// The frame's automatic labels, each with its candidates, key and the
// candidate it had (`chosen`), as a Placing.
std::vector<Placing> placingsOf(const DrawList& frame, const FrameTexts& texts, int width, int height,
                                const std::vector<ScreenStroke>& strokes, const std::map<std::string, int>& chosen,
                                const text::Typesetter& typesetter) {
    const double scale = height / 720.0;
    // Sides to slide along are looked for among this many strokes at most.
    const std::vector<ScreenStroke> noSides;
    const std::vector<ScreenStroke>& sideStrokes = strokes.size() <= kMaxStrokesForSides ? strokes : noSides;
    const std::vector<std::string> labelWhere = frame.whereEach(DrawnItem::Label, frame.labels.size());
    std::vector<Placing> placing;
    std::map<std::string, int> ordinal;
    for (std::size_t i = 0; i < frame.labels.size(); ++i) {
        const LabelPrim& label = frame.labels[i];
        // Who drew the label, and its number among that object's labels: a
        // key that stays the same from frame to frame.
        const std::string& where = labelWhere[i];
        const std::string key = where + "#" + std::to_string(ordinal[where]++);
        if (!isAutomatic(label)) continue;
        const ScreenPoint anchor = projectToScreen(frame.camera, label.anchor, width, height);
        if (!anchor.visible) continue;
        // The ink box: the bitmap the overlay draws, without its halo margin.
        const FrameText& text = texts.label(i);
        const text::TextBitmap& set = text.bitmap(typesetter);
        const double w = set.width - 2.0 * text.haloPx(), h = set.height - 2.0 * text.haloPx();
        const ScreenPoint away = projectToScreen(frame.camera, label.awayFrom, width, height);
        Placing p{i,
                  key,
                  where,
                  anchor.px,
                  w,
                  h,
                  label.sizePx * scale,
                  candidatesFor(label, anchor, away, w, h, scale, sideOf(label, sideStrokes))};
        if (auto it = chosen.find(key); it != chosen.end() && it->second < static_cast<int>(p.candidates.size()))
            p.previous = it->second;
        placing.push_back(std::move(p));
    }
    return placing;
}

// Chooses each label's candidate: what it covers (fixed text, other labels
// placed so far, strokes: its own cheaper) plus how far it strays and, with
// hysteresis, whether it leaves where it was.
class CandidateChooser {
public:
    CandidateChooser(const DrawList& frame, std::vector<Placing>& placing, std::vector<Box> fixed,
                     const std::vector<ScreenStroke>& strokes, int width, int height, const PlacementSettings& settings)
        : frame_(frame),
          placing_(placing),
          fixed_(std::move(fixed)),
          strokes_(strokes),
          grid_(width, height, 24.0, strokes),
          width_(width),
          height_(height),
          settings_(settings),
          placedBoxes_(placing.size()),
          isPlaced_(placing.size(), false) {
        const std::vector<std::string> primitiveWhere = frame.whereEach(DrawnItem::Primitive, frame.primitives.size());
        strokeWhere_.reserve(strokes.size());
        for (const ScreenStroke& stroke : strokes) strokeWhere_.push_back(primitiveWhere[stroke.index]);
        // Which strokes each label may cross at the lower price: decided once
        // a frame into a table, not per sample, unless the table would be
        // large (a hostile frame).
        tabled_ = placing.size() * strokes.size() <= kMaxOwnTable;
        ownStroke_.resize(tabled_ ? placing.size() : 0);
        for (std::size_t n = 0; n < ownStroke_.size(); ++n) {
            ownStroke_[n].resize(strokes.size());
            for (std::size_t st = 0; st < strokes.size(); ++st) ownStroke_[n][st] = ownOf(n, st);
        }
    }

    // Greedy in drawing order, then once more with every other label in place.
    void chooseAll() {
        for (std::size_t n = 0; n < placing_.size(); ++n) choose(n);
        for (std::size_t n = 0; n < placing_.size(); ++n) choose(n);
    }

private:
    // Strokes label n names, or its own object drew.
    bool ownOf(std::size_t n, std::size_t stroke) const {
        return labelNames(frame_.labels[placing_[n].label], strokes_[stroke]) ||
               (!placing_[n].where.empty() && strokeWhere_[stroke] == placing_[n].where);
    }

    // The parts of candidate c's cost that do not depend on the other labels.
    const Placing::Settled& settledCost(std::size_t n, int c, const Box& b) {
        Placing& p = placing_[n];
        if (p.settled.empty()) p.settled.resize(p.candidates.size());
        Placing::Settled& settled = p.settled[static_cast<std::size_t>(c)];
        if (settled.overFixed >= 0) return settled;
        settled.overFixed = 0;
        for (const Box& f : fixed_) addOverText(settled.overFixed, b, f, p.em);
        const double mx = settings_.safeMargin * width_, my = settings_.safeMargin * height_;
        const double outside = std::max(0.0, mx - b.x0) + std::max(0.0, my - b.y0) +
                               std::max(0.0, b.x1 - (width_ - mx)) + std::max(0.0, b.y1 - (height_ - my));
        settled.outside = outside > 0 ? kForbidden + kOutsidePerEm * outside / p.em : 0;
        settled.strokes = grid_.weigh(b, [&](int st) {
            const auto stroke = static_cast<std::size_t>(st);
            return (tabled_ ? ownStroke_[n][stroke] != 0 : ownOf(n, stroke)) ? kOwnSample : kForeignSample;
        });
        return settled;
    }

    static void addOverText(double& sum, const Box& b, const Box& other, double em) {
        const double area = overlapArea(b, other);
        if (area > 0) sum += kForbidden + kTextOverlapPerEm2 * area / (em * em);
    }

    Cost cost(std::size_t n, int c) {
        const Placing& p = placing_[n];
        const Candidate& cand = p.candidates[static_cast<std::size_t>(c)];
        const double pad = 2.0 * (height_ / 720.0);  // keep a hair of air between text and what it avoids
        const Box b = boxAround(cand.center, p.width + 2 * pad, p.height + 2 * pad);
        const Placing::Settled& settled = settledCost(n, c, b);
        // Summed in the same order as when nothing was kept, so the same
        // frame costs the same to the last bit.
        double sum = settled.overFixed;
        for (std::size_t o = 0; o < placing_.size(); ++o)
            if (o != n && isPlaced_[o] && frame_.labels[placing_[o].label].material.opacity >= kMinObstacleOpacity)
                addOverText(sum, b, placedBoxes_[o], p.em);
        sum += settled.outside;
        sum += settled.strokes;
        return Cost{kStrayPerEm * cand.stray, sum};
    }

    // Hysteresis: leaving a clear spot costs the full amount, so a label
    // stays put while it can; leaving a spot that has become blocked costs
    // little, so it does not stay over what it should avoid.
    double leavingCost(std::size_t n) {
        const int previous = placing_[n].previous;
        if (previous < 0) return 0;
        return cost(n, previous).blocked <= 0 ? settings_.hysteresis : std::min(kLeavingBlocked, settings_.hysteresis);
    }

    void choose(std::size_t n) {
        Placing& p = placing_[n];
        const int count = static_cast<int>(p.candidates.size());
        const double leaving = leavingCost(n);
        int best = 0;
        double bestCost = std::numeric_limits<double>::infinity();
        for (int c = 0; c < count; ++c) {
            // What covering things adds is never negative: a candidate whose
            // stray and leaving alone cannot beat the best so far is not
            // weighed (most of them, when the usual spot is clear). The
            // choice is the one weighing them all would make.
            const double leavingIt = c == p.previous ? 0 : leaving;
            if (kStrayPerEm * p.candidates[static_cast<std::size_t>(c)].stray + leavingIt >= bestCost) continue;
            const double k = cost(n, c).total() + leavingIt;
            if (k < bestCost) bestCost = k, best = c;  // ties: the earlier, so deterministic
        }
        p.chosen = best;
        const Candidate& cand = p.candidates[static_cast<std::size_t>(best)];
        placedBoxes_[n] = boxAround(cand.center, p.width, p.height);
        isPlaced_[n] = true;
    }

    const DrawList& frame_;
    std::vector<Placing>& placing_;
    std::vector<Box> fixed_;
    const std::vector<ScreenStroke>& strokes_;
    std::vector<std::string> strokeWhere_;
    SampleGrid grid_;
    int width_, height_;
    PlacementSettings settings_;
    bool tabled_ = false;
    std::vector<std::vector<char>> ownStroke_;
    std::vector<Box> placedBoxes_;
    std::vector<bool> isPlaced_;
};

}  // namespace

LabelPlacer::LabelPlacer(int width, int height, const text::Typesetter& typesetter, PlacementSettings settings)
    : width_(width), height_(height), typesetter_(typesetter), settings_(settings) {}

void LabelPlacer::place(DrawList& frame, bool remember) {
    // A frame with more automatic labels than settings_.maxLabels keeps them
    // where the rule puts them: placement's work stays bounded, and is
    // nothing for a frame without automatic labels.
    std::size_t automaticCount = 0;
    for (LabelPrim& label : frame.labels) {
        label.placedPx.reset();
        if (isAutomatic(label)) ++automaticCount;
    }
    if (automaticCount == 0 || automaticCount > settings_.maxLabels) return;
    // A frame over the work budget (a label a million pixels tall) is not
    // laid out: typesetting it is what the budget forbids. The renderer
    // refuses the frame with the reason.
    std::optional<FrameTexts> texts;
    try {
        texts.emplace(frame, height_);
        checkFrameBudget(frame, RenderSettings{width_, height_, 1}, &typesetter_, &*texts);
    } catch (const InputError&) {
        return;
    }

    const std::vector<ScreenStroke> strokes = screenStrokes(frame, width_, height_, kMinObstacleOpacity, 1u << 20);
    std::vector<Placing> placing = placingsOf(frame, *texts, width_, height_, strokes, chosen_, typesetter_);
    if (placing.empty()) return;
    CandidateChooser(frame, placing, fixedBoxes(frame, *texts, width_, height_, typesetter_), strokes, width_, height_,
                     settings_)
        .chooseAll();

    const double scale = height_ / 720.0;
    for (const Placing& p : placing) {
        const glm::dvec2 center = p.candidates[static_cast<std::size_t>(p.chosen)].center;
        frame.labels[p.label].placedPx = (center - p.anchor) / scale;
        if (remember) chosen_[p.key] = p.chosen;
    }
}

}  // namespace cgem::render
