#include "text/math/symbols.hpp"

#include <algorithm>
#include <array>

namespace cgem::text::math {

namespace {

using C = AtomClass;

// Sorted by nothing: looked up linearly (a few hundred entries, once per
// control word a formula has, at parse time only).
constexpr NamedSymbol kSymbols[] = {
    // Greek, lower case (Ord, italic by default) and upper case (Ord, upright).
    {"alpha", U'\u03B1', C::Ord},
    {"beta", U'\u03B2', C::Ord},
    {"gamma", U'\u03B3', C::Ord},
    {"delta", U'\u03B4', C::Ord},
    {"epsilon", U'\u03F5', C::Ord},
    {"varepsilon", U'\u03B5', C::Ord},
    {"zeta", U'\u03B6', C::Ord},
    {"eta", U'\u03B7', C::Ord},
    {"theta", U'\u03B8', C::Ord},
    {"vartheta", U'\u03D1', C::Ord},
    {"iota", U'\u03B9', C::Ord},
    {"kappa", U'\u03BA', C::Ord},
    {"lambda", U'\u03BB', C::Ord},
    {"mu", U'\u03BC', C::Ord},
    {"nu", U'\u03BD', C::Ord},
    {"xi", U'\u03BE', C::Ord},
    {"pi", U'\u03C0', C::Ord},
    {"varpi", U'\u03D6', C::Ord},
    {"rho", U'\u03C1', C::Ord},
    {"varrho", U'\u03F1', C::Ord},
    {"sigma", U'\u03C3', C::Ord},
    {"varsigma", U'\u03C2', C::Ord},
    {"tau", U'\u03C4', C::Ord},
    {"upsilon", U'\u03C5', C::Ord},
    {"phi", U'\u03D5', C::Ord},
    {"varphi", U'\u03C6', C::Ord},
    {"chi", U'\u03C7', C::Ord},
    {"psi", U'\u03C8', C::Ord},
    {"omega", U'\u03C9', C::Ord},
    {"Gamma", U'\u0393', C::Ord},
    {"Delta", U'\u0394', C::Ord},
    {"Theta", U'\u0398', C::Ord},
    {"Lambda", U'\u039B', C::Ord},
    {"Xi", U'\u039E', C::Ord},
    {"Pi", U'\u03A0', C::Ord},
    {"Sigma", U'\u03A3', C::Ord},
    {"Upsilon", U'\u03A5', C::Ord},
    {"Phi", U'\u03A6', C::Ord},
    {"Psi", U'\u03A8', C::Ord},
    {"Omega", U'\u03A9', C::Ord},
    // Binary operators.
    {"cdot", U'\u22C5', C::Bin},
    {"times", U'\u00D7', C::Bin},
    {"div", U'\u00F7', C::Bin},
    {"pm", U'\u00B1', C::Bin},
    {"mp", U'\u2213', C::Bin},
    {"ast", U'\u2217', C::Bin},
    {"star", U'\u22C6', C::Bin},
    {"circ", U'\u2218', C::Bin},
    {"bullet", U'\u2219', C::Bin},
    {"oplus", U'\u2295', C::Bin},
    {"ominus", U'\u2296', C::Bin},
    {"otimes", U'\u2297', C::Bin},
    {"odot", U'\u2299', C::Bin},
    {"cup", U'\u222A', C::Bin},
    {"cap", U'\u2229', C::Bin},
    {"wedge", U'\u2227', C::Bin},
    {"land", U'\u2227', C::Bin},
    {"vee", U'\u2228', C::Bin},
    {"lor", U'\u2228', C::Bin},
    {"setminus", U'\u2216', C::Bin},
    {"wr", U'\u2240', C::Bin},
    // Relations.
    {"le", U'\u2264', C::Rel},
    {"leq", U'\u2264', C::Rel},
    {"ge", U'\u2265', C::Rel},
    {"geq", U'\u2265', C::Rel},
    {"ne", U'\u2260', C::Rel},
    {"neq", U'\u2260', C::Rel},
    {"approx", U'\u2248', C::Rel},
    {"equiv", U'\u2261', C::Rel},
    {"sim", U'\u223C', C::Rel},
    {"simeq", U'\u2243', C::Rel},
    {"cong", U'\u2245', C::Rel},
    {"propto", U'\u221D', C::Rel},
    {"in", U'\u2208', C::Rel},
    {"notin", U'\u2209', C::Rel},
    {"ni", U'\u220B', C::Rel},
    {"subset", U'\u2282', C::Rel},
    {"supset", U'\u2283', C::Rel},
    {"subseteq", U'\u2286', C::Rel},
    {"supseteq", U'\u2287', C::Rel},
    {"perp", U'\u27C2', C::Rel},
    {"parallel", U'\u2225', C::Rel},
    {"mid", U'\u2223', C::Rel},
    {"to", U'\u2192', C::Rel},
    {"rightarrow", U'\u2192', C::Rel},
    {"leftarrow", U'\u2190', C::Rel},
    {"gets", U'\u2190', C::Rel},
    {"leftrightarrow", U'\u2194', C::Rel},
    {"mapsto", U'\u21A6', C::Rel},
    {"Rightarrow", U'\u21D2', C::Rel},
    {"implies", U'\u27F9', C::Rel},
    {"Leftarrow", U'\u21D0', C::Rel},
    {"Leftrightarrow", U'\u21D4', C::Rel},
    {"iff", U'\u27FA', C::Rel},
    {"longrightarrow", U'\u27F6', C::Rel},
    {"ll", U'\u226A', C::Rel},
    {"gg", U'\u226B', C::Rel},
    {"prec", U'\u227A', C::Rel},
    {"succ", U'\u227B', C::Rel},
    {"coloneqq", U'\u2254', C::Rel},
    {"triangleq", U'\u225C', C::Rel},
    // Ordinary symbols.
    {"infty", U'\u221E', C::Ord},
    {"partial", U'\u2202', C::Ord},
    {"nabla", U'\u2207', C::Ord},
    {"forall", U'\u2200', C::Ord},
    {"exists", U'\u2203', C::Ord},
    {"emptyset", U'\u2205', C::Ord},
    {"varnothing", U'\u2205', C::Ord},
    {"ell", U'\u2113', C::Ord},
    {"hbar", U'\u210F', C::Ord},
    {"prime", U'\u2032', C::Ord},
    {"angle", U'\u2220', C::Ord},
    {"triangle", U'\u25B3', C::Ord},
    {"neg", U'\u00AC', C::Ord},
    {"lnot", U'\u00AC', C::Ord},
    {"top", U'\u22A4', C::Ord},
    {"bot", U'\u22A5', C::Ord},
    {"vdots", U'\u22EE', C::Ord},
    {"ddots", U'\u22F1', C::Ord},
    {"ldots", U'\u2026', C::Inner},
    {"dots", U'\u2026', C::Inner},
    {"cdots", U'\u22EF', C::Inner},
    {"Re", U'\u211C', C::Ord},
    {"Im", U'\u2111', C::Ord},
    {"aleph", U'\u2135', C::Ord},
    {"imath", U'\u0131', C::Ord},
    {"jmath", U'\u0237', C::Ord},
    {"backslash", U'\\', C::Ord},
    {"vert", U'|', C::Ord},
    {"Vert", U'\u2016', C::Ord},
    {"|", U'\u2016', C::Ord},
    // Delimiters as atoms.
    {"langle", U'\u27E8', C::Open},
    {"rangle", U'\u27E9', C::Close},
    {"lbrace", U'{', C::Open},
    {"rbrace", U'}', C::Close},
    {"{", U'{', C::Open},
    {"}", U'}', C::Close},
    {"lbrack", U'[', C::Open},
    {"rbrack", U']', C::Close},
    {"lvert", U'|', C::Open},
    {"rvert", U'|', C::Close},
    {"lVert", U'\u2016', C::Open},
    {"rVert", U'\u2016', C::Close},
    {"lceil", U'\u2308', C::Open},
    {"rceil", U'\u2309', C::Close},
    {"lfloor", U'\u230A', C::Open},
    {"rfloor", U'\u230B', C::Close},
    // Large operators.
    {"sum", U'\u2211', C::Op},
    {"prod", U'\u220F', C::Op},
    {"coprod", U'\u2210', C::Op},
    {"int", U'\u222B', C::Op},
    {"iint", U'\u222C', C::Op},
    {"iiint", U'\u222D', C::Op},
    {"oint", U'\u222E', C::Op},
    {"bigcup", U'\u22C3', C::Op},
    {"bigcap", U'\u22C2', C::Op},
    {"bigoplus", U'\u2A01', C::Op},
    {"bigotimes", U'\u2A02', C::Op},
    {"bigvee", U'\u22C1', C::Op},
    {"bigwedge", U'\u22C0', C::Op},
    // Punctuation.
    {"colon", U':', C::Punct},
    // Escaped characters.
    {"#", U'#', C::Ord},
    {"%", U'%', C::Ord},
    {"&", U'&', C::Ord},
    {"$", U'$', C::Ord},
    {"_", U'_', C::Ord},
};

constexpr NamedOperator kOperators[] = {
    {"sin", false},    {"cos", false},    {"tan", false},    {"cot", false},  {"sec", false},  {"csc", false},
    {"arcsin", false}, {"arccos", false}, {"arctan", false}, {"sinh", false}, {"cosh", false}, {"tanh", false},
    {"exp", false},    {"log", false},    {"ln", false},     {"lg", false},   {"det", true},   {"dim", false},
    {"ker", false},    {"hom", false},    {"arg", false},    {"deg", false},  {"gcd", true},   {"Pr", true},
    {"lim", true},     {"liminf", true},  {"limsup", true},  {"max", true},   {"min", true},   {"sup", true},
    {"inf", true},
};

constexpr NamedAccent kAccents[] = {
    {"hat", U'\u0302', false},     {"check", U'\u030C', false},         {"tilde", U'\u0303', false},
    {"acute", U'\u0301', false},   {"grave", U'\u0300', false},         {"dot", U'\u0307', false},
    {"ddot", U'\u0308', false},    {"breve", U'\u0306', false},         {"bar", U'\u0304', false},
    {"vec", U'\u20D7', false},     {"widehat", U'\u0302', true},        {"widetilde", U'\u0303', true},
    {"overline", U'\u0305', true}, {"overrightarrow", U'\u20D7', true},
};

template <class Entry, std::size_t N>
const Entry* findIn(const Entry (&table)[N], std::string_view name) {
    const auto it = std::find_if(std::begin(table), std::end(table), [&](const Entry& e) { return e.name == name; });
    return it == std::end(table) ? nullptr : it;
}

}  // namespace

const NamedSymbol* findSymbol(std::string_view name) { return findIn(kSymbols, name); }
const NamedOperator* findOperator(std::string_view name) { return findIn(kOperators, name); }
const NamedAccent* findAccent(std::string_view name) { return findIn(kAccents, name); }

AtomClass classOfCharacter(char32_t c) {
    switch (c) {
        case U'+':
        case U'-':
        case U'*':
        case U'\u2212': return C::Bin;
        case U'=':
        case U'<':
        case U'>':
        case U':': return C::Rel;
        case U',':
        case U';': return C::Punct;
        case U'(':
        case U'[': return C::Open;
        case U')':
        case U']':
        case U'!':
        case U'?': return C::Close;
        default: break;
    }
    if (c < 0x80) return C::Ord;
    const auto it =
        std::find_if(std::begin(kSymbols), std::end(kSymbols), [&](const NamedSymbol& s) { return s.codepoint == c; });
    return it == std::end(kSymbols) ? C::Ord : it->cls;
}

char32_t mathCharacter(char32_t c) {
    if (c == U'-') return U'\u2212';
    if (c == U'*') return U'\u2217';
    return c;
}

Delimiter findDelimiter(std::string_view name) {
    if (name == ".") return {true, 0};
    if (name.size() == 1 && std::string_view("()[]|/<>").find(name[0]) != std::string_view::npos) {
        if (name == "<") return {true, U'\u27E8'};
        if (name == ">") return {true, U'\u27E9'};
        return {true, static_cast<char32_t>(name[0])};
    }
    if (name == "backslash") return {true, U'\\'};
    static constexpr std::array<std::string_view, 16> kNamed = {
        "{",     "}",      "|",      "langle", "rangle", "lvert",  "rvert",  "lVert",
        "rVert", "lfloor", "rfloor", "lceil",  "rceil",  "lbrace", "rbrace", "vert"};
    if (std::find(kNamed.begin(), kNamed.end(), name) != kNamed.end())
        if (const NamedSymbol* s = findSymbol(name)) return {true, s->codepoint};
    if (name == "Vert") return {true, U'\u2016'};
    return {};
}

const std::vector<std::string>& knownCommands() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> out;
        for (const NamedSymbol& s : kSymbols) out.emplace_back(s.name);
        for (const NamedOperator& o : kOperators) out.emplace_back(o.name);
        for (const NamedAccent& a : kAccents) out.emplace_back(a.name);
        for (const char* c : {"frac",     "dfrac",        "tfrac",        "binom",       "sqrt",
                              "left",     "right",        "middle",       "begin",       "end",
                              "text",     "textrm",       "operatorname", "mathrm",      "mathit",
                              "mathbf",   "boldsymbol",   "mathbb",       "color",       "limits",
                              "nolimits", "displaystyle", "textstyle",    "scriptstyle", "scriptscriptstyle",
                              "quad",     "qquad"})
            out.emplace_back(c);
        return out;
    }();
    return names;
}

}  // namespace cgem::text::math
