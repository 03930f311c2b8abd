#pragma once
// A formula as TeX's math lists hold it (The TeXbook, chapters 17 and 26,
// Appendix G): a list of atoms, each of a class that decides the spacing
// around it (Ord, Op, Bin, Rel, Open, Close, Punct, Inner), with a nucleus
// and optional sub- and superscripts. Nuclei beyond a symbol or a sublist
// are TeX's generalized fractions, radicals, accents, \left...\right and the
// alignments of the matrix environments. Plain data: what parse_tex makes
// and the math layout reads. Pure: no fonts.
#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace cgem::text::math {

enum class AtomClass { Ord, Op, Bin, Rel, Open, Close, Punct, Inner };

// Which face a symbol is set in. Auto is TeX's default: Latin letters and
// lower-case Greek italic, the rest upright.
enum class MathFont { Auto, Upright, Italic, Bold, BoldItalic, DoubleStruck };

enum class MathStyle { Display, Text, Script, ScriptScript };

struct Atom;
using MathList = std::vector<Atom>;

// Where in the formula's text an atom came from (bytes), for errors and lint.
struct Span {
    std::size_t begin = 0, end = 0;
};

struct Symbol {
    char32_t codepoint = 0;
    MathFont font = MathFont::Auto;
};

// {...}: a sublist as one Ord atom.
struct SubList {
    MathList body;
};

// \frac, \dfrac, \tfrac, \binom: numerator over denominator, with or
// without the rule, in a given style or the surrounding one.
struct Fraction {
    MathList numerator, denominator;
    bool rule = true;
    std::optional<MathStyle> style;
    char32_t left = 0, right = 0;  // delimiters around it (\binom's parentheses), 0 for none
};

// \sqrt[degree]{body}.
struct Radical {
    MathList degree, body;
};

// \hat, \vec, \bar, \tilde, \dot, \ddot, \check, \breve and their wide forms.
struct Accent {
    char32_t mark = 0;
    MathList base;
    bool wide = false;  // stretches over the base (\widehat, \overline)
};

// \left( ... \middle| ... \right): delimiters grown to what they enclose.
// 0 is the null delimiter ('.').
struct Delimited {
    char32_t left = 0, right = 0;
    std::vector<MathList> parts;  // split at each \middle
    std::vector<char32_t> middles;
};

// An alignment: the matrix environments, array, aligned and cases. Cells by
// row, each row's cells; columns aligned as `align` says ('l', 'c', 'r').
struct Alignment {
    std::vector<std::vector<MathList>> rows;
    std::vector<char> align;
    char32_t left = 0, right = 0;  // pmatrix ( ), bmatrix [ ], vmatrix | |, Vmatrix ‖ ‖, Bmatrix { }, cases {
    bool pairs = false;  // aligned: columns alternate right- and left-aligned, as in TeX's \halign template
    double columnGapEm = 1.0;  // between columns (matrices 2 \arraycolsep, cases 1 em)
};

// \text{...}, \operatorname{...}, \mathrm on words: text set in the text face.
struct Text {
    std::u32string text;
    MathFont font = MathFont::Upright;
};

// \, \: \; \! \quad \qquad and '\ ': horizontal space in mu (18 mu = 1 em).
struct Space {
    double mu = 0;
};

// \color{name}{...}: a sublist in a named colour (the scene's palette).
struct Colored {
    std::string color;
    MathList body;
};

// \displaystyle and its kin: the style for the rest of the list.
struct StyleChange {
    MathStyle style = MathStyle::Text;
};

using Nucleus =
    std::variant<Symbol, SubList, Fraction, Radical, Accent, Delimited, Alignment, Text, Space, Colored, StyleChange>;

enum class Limits { Default, Above, Beside };  // \limits, \nolimits on an Op

struct Atom {
    AtomClass cls = AtomClass::Ord;
    Nucleus nucleus;
    std::optional<MathList> sub, sup;
    Limits limits = Limits::Default;
    Span span;
};

}  // namespace cgem::text::math
