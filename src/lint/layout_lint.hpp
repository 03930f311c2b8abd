#pragma once
// The layout lint: what a lecturer would see wrong in a paused frame, found
// by a program. It reads one evaluated frame (the DrawList, with who drew
// what) and where the overlay puts each text, and reports text over text,
// text over shapes it does not label, text or shapes cut off by the frame,
// text too small to read, arrows seen end-on, and shapes drawn on top of each
// other. No GL: shapes are judged by their projected geometry.
#include "core/draw_list.hpp"
#include "text/typesetter.hpp"

#include <string>
#include <unordered_map>
#include <vector>

namespace cgem::lint {

struct LintSettings {
    int width = 1280;
    int height = 720;
    double safeMargin = 0.02;  // of each side: text must stay this far inside the frame
    double minTextPx = 12;  // em size in this frame's pixels below which text is unreadable
    double endOnDegrees = 15;  // an arrow this close to the line of sight reads as a ball
    double minOpacity = 0.15;  // fainter things (ghosts fading out) are not judged
};

enum class FindingKind {
    TextOverText,
    TextOverShape,
    TextClipped,
    ShapeClipped,
    TextTooSmall,
    EndOnArrow,
    Coincident,
    More
};

// A frame's findings beyond this many are counted, not listed (one More
// finding says how many): n labels that all overlap are n² findings, and a
// scene check accepts tens of thousands of labels.
inline constexpr std::size_t kMaxFindingsPerFrame = 256;

// One problem in one frame: the object that has it, and the other one
// involved (another text, the shape under a text, the coincident shape).
struct Finding {
    FindingKind kind;
    std::string where;  // file:line:column of the object ("" when the frame does not say)
    std::string other;  // the other object's position, or ""
    std::string what;  // a sentence: what is wrong and by how much
};

std::vector<Finding> lintFrame(const DrawList& frame, const LintSettings& settings, const text::Typesetter& typesetter);

// "text over text", ...: the finding's kind as the report names it.
const char* kindName(FindingKind kind);

// Findings over the frames of a scene, one line per problem: the same kind,
// object and other object over consecutive sampled frames is one problem, told
// with its first message and the times it lasts, and whether it shows in the
// start or end hold (the frames a lecturer pauses on).
class Report {
public:
    void add(const std::vector<Finding>& findings, double timeSec, bool firstFrame, bool lastFrame);
    // "file:L:C: lint: kind: what (t = a-b s, in the end hold)", in order of position, then time.
    std::vector<std::string> lines() const;
    bool empty() const { return problems_.empty(); }

private:
    struct Problem {
        Finding first;
        double from = 0, to = 0;
        bool startHold = false, endHold = false;
    };
    std::vector<Problem> problems_;
    // The open problem (seen in the last sampled frame) of each (kind,
    // object, other object), by index into
    // problems_: each finding finds its problem in constant time (a scan of
    // every problem per finding made lint super-quadratic).
    std::unordered_map<std::string, std::size_t> open_;
};

}  // namespace cgem::lint
