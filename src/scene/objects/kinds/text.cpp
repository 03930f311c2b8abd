// text: text fixed to the screen (titles, live formulas).
#include "scene/objects/build.hpp"

namespace cgem::scene {
namespace {

KindSpec kind("text", "text fixed to the screen");
const auto decimals = kind.count("decimals", 2, 0, 12, "decimals of live numbers");
const auto text = kind.text("text", true, "the text (markup, live `${...}` values)", decimals);
const auto position = kind.screenPoint("position", {40, 40}, "[40, 40]",
                                       "[x, y] pixels at 720 rows from the top-left (negative: from the right/bottom)");
const auto anchor = kind.anchor("anchor", "which point of the text's box sits at `position`");
const auto size = kind.number("size", 30, "30", "text size, pixels at 720 rows");

void build(const Props& p, Builder& b) {
    const Anchor a = p[anchor];
    b.out.texts.push_back(ScreenText{p[text], p[position], a.h, a.v, p[size], p.material()});
}

const bool stepsSet = (kind.build = build, true);

}  // namespace

const KindSpec& kind_text() { return kind; }

}  // namespace cgem::scene
