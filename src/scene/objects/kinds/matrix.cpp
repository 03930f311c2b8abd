// matrix: a bracketed 3x3 matrix on the screen, showing exactly what the math
// core computed, coloured per column.
#include "scene/objects/build.hpp"
#include "scene/text_template.hpp"

namespace cgem::scene {
namespace {

KindSpec kind("matrix", "a bracketed 3×3 matrix whose entries are the current values");
const auto value = kind.matrix("value", "the matrix to show (or give `columns`)");
const auto columns = kind.vectors3("columns", {glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1)}, "",
                                   "three vectors, its columns (or give `value`)");
const auto colors = kind.colors3("colors", "one colour per column");
const auto decimals = kind.count("decimals", 3, 0, 12, "decimals of the entries and of live numbers in the label");
const auto label = kind.text("label", false, "text left of the brackets, e.g. `\"**M**_R =\"`", decimals);
const auto position = kind.screenPoint("position", {40, 40}, "[40, 40]", "as for `text`");
const auto anchor = kind.anchor("anchor", "as for `text`");
const auto size = kind.number("size", 28, "28", "text size, pixels at 720 rows");

void build(const Props& p, Builder& b) {
    ScreenMatrix out;
    out.sizePx = p[size];
    out.material = p.material();
    out.decimals = p[decimals];
    glm::dmat3 m;
    if (p.has(value)) {
        m = p[value];
    } else {
        const auto cols = p[columns];
        m = glm::dmat3(cols[0], cols[1], cols[2]);
    }
    const TemplateField plain;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            out.entries[static_cast<size_t>(r)][static_cast<size_t>(c)] = formatNumber(m[c][r], plain, out.decimals);
    out.columnColors = p[colors];
    if (p.has(label)) out.label = p[label];
    out.positionPx = p[position];
    const Anchor a = p[anchor];
    out.halign = a.h;
    out.valign = a.v;
    b.out.matrices.push_back(out);
}

void check(const KindCheck& c) {
    if (c.given(value) == c.given(columns))
        c.error("matrix takes either value (a matrix) or columns (three vectors, e.g. [Rx, Ry, Rz])");
}

const bool stepsSet = (kind.drawsText = true, kind.check = check, kind.build = build, true);

}  // namespace

const KindSpec& kind_matrix() { return kind; }

}  // namespace cgem::scene
