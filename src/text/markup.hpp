#pragma once
// The label markup: plain UTF-8 with a few marks borrowed from Markdown and TeX,
// enough for the handout's symbols:
//   **v**      bold (vectors)          *x*     italic
//   v_⊥, v_{par}, e_*i*   subscript     x^2, x^{n+1}  superscript
//   \* \_ \^ \\   a literal character
// Lower-case Greek letters are set in italic, as in mathematics, unless bold.
// Pure: no fonts, no FreeType.
#include <string>
#include <vector>

namespace cgem::text {

enum class Style { Regular, Bold, Italic, BoldItalic };
enum class Shift { Baseline, Subscript, Superscript };

struct Run {
    std::u32string text;
    Style style = Style::Regular;
    Shift shift = Shift::Baseline;
    friend bool operator==(const Run&, const Run&) = default;
};

// Splits markup into runs of one style and shift. Throws InputError on
// malformed markup (unclosed ** or {, invalid UTF-8) with the offending text.
std::vector<Run> parseMarkup(const std::string& markup);

// UTF-8 to code points; throws InputError on invalid UTF-8.
std::u32string decodeUtf8(const std::string& s);

}  // namespace cgem::text
