#pragma once
// TeX's math input (what goes between $...$ or $$...$$) read into a math
// list (math_list.hpp): symbols and control words, groups, ^ _ and primes,
// \frac \dfrac \tfrac \binom \sqrt[n], the font commands (\mathbf \mathit
// \mathrm \boldsymbol \mathbb \text \operatorname), accents, \left \middle
// \right, the environments pmatrix bmatrix vmatrix Vmatrix Bmatrix matrix
// array{lcr} aligned cases with & and \\, spacing, \color{name}{...},
// \limits \nolimits and the style commands. Pure: no fonts.
//
// Errors are MathSyntaxError, an InputError that says what is wrong, with a
// did-you-mean for an unknown command, and the byte offset in the formula
// where it is (the caller turns it into file:line:column). A formula is held
// to limits before anything is laid out: nesting depth and atom count.
#include "core/error.hpp"
#include "text/math/math_list.hpp"

#include <cstddef>
#include <string>
#include <string_view>

namespace cgem::text::math {

class MathSyntaxError : public InputError {
public:
    MathSyntaxError(const std::string& what, std::size_t offset) : InputError(what), offset_(offset) {}
    std::size_t offset() const { return offset_; }  // bytes into the formula

private:
    std::size_t offset_;
};

struct MathLimits {
    static constexpr int kMaxDepth = 48;  // groups, scripts, fractions ... inside one another
    static constexpr std::size_t kMaxAtoms = 4096;  // atoms in the whole formula
};

// The formula's math list. `tex` is UTF-8 without the dollar signs.
MathList parseTex(std::string_view tex);

}  // namespace cgem::text::math
