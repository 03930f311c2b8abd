#pragma once
// The control sequences of TeX math that stand for one symbol (\alpha, \le,
// \sum, \langle ...), with the Unicode character and the atom class TeX
// gives them (plain.tex's \mathchardef and \mathcode, as unicode-math maps
// them), and the class of a character typed directly (+ is Bin, = Rel, ...).
#include "text/math/math_list.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace cgem::text::math {

struct NamedSymbol {
    std::string_view name;  // without the backslash
    char32_t codepoint;
    AtomClass cls;
};

// The symbol a control word names, or null.
const NamedSymbol* findSymbol(std::string_view name);

// Operator names set upright as Op atoms (\sin, \log, \det, \lim ...), and
// whether their scripts go above and below in display style (\lim, \max).
struct NamedOperator {
    std::string_view name;
    bool limits;
};
const NamedOperator* findOperator(std::string_view name);

// Accents: \hat, \vec, ... (the combining mark) and whether it stretches.
struct NamedAccent {
    std::string_view name;
    char32_t mark;
    bool wide;
};
const NamedAccent* findAccent(std::string_view name);

// The class of a character typed in math: letters and digits Ord, + - * Bin
// (- becomes U+2212), = < > : Rel, , ; Punct, ( [ Open, ) ] ! ? Close, and
// for other Unicode the class of the named symbol it is, or Ord.
AtomClass classOfCharacter(char32_t c);

// The character a typed one stands for in math ('-' is the minus sign U+2212, '*' U+2217).
char32_t mathCharacter(char32_t c);

// A delimiter after \left, \right, \middle or a \big: ( ) [ ] | / . and
// \{ \} \| \langle \rangle \lvert \rvert \lVert \rVert \lfloor \rfloor
// \lceil \rceil \backslash. `name` is the control word or the character;
// 0 with found = true for '.' (the null delimiter).
struct Delimiter {
    bool found = false;
    char32_t codepoint = 0;
};
Delimiter findDelimiter(std::string_view name);

// Every control word the parser knows, for "did you mean".
const std::vector<std::string>& knownCommands();

}  // namespace cgem::text::math
