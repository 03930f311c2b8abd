#include "text/math/parse_tex.hpp"

#include "core/suggestions.hpp"
#include "core/utf8.hpp"
#include "text/markup.hpp"
#include "text/math/symbols.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <optional>

namespace cgem::text::math {

namespace {

// What YAML's double quotes make of "\x" for the control characters a TeX
// command can start with, so the error can say which command it was.
const char* escapeOf(unsigned char c) {
    switch (c) {
        case 0x07: return "\\a (\\alpha, \\approx)";
        case 0x08: return "\\b (\\beta, \\bar, \\binom)";
        case 0x09: return "\\t (\\theta, \\times, \\text, \\tau)";
        case 0x0B: return "\\v (\\vec, \\vee, \\vert)";
        case 0x0C: return "\\f (\\frac, \\forall)";
        case 0x0D: return "\\r (\\rho, \\right, \\rangle)";
        case 0x1B: return "\\e (\\epsilon, \\eta, \\equiv)";
        default: return nullptr;
    }
}

constexpr const char* kQuoteHint =
    ": YAML's double quotes turn a backslash and a letter into a control character; write math in single quotes "
    "('$\\frac{a}{b}$') or a block scalar";

enum class Stop { End, Brace, Bracket, Right, Cell };

// One lexical item of math input.
struct Token {
    enum Kind { End, Char, Command, Open, Close, Sup, Sub, Prime, Align, Newline, Space } kind = End;
    char32_t c = 0;
    std::string name;  // a command's, without the backslash
    std::size_t at = 0, end = 0;
};

class TexParser {
public:
    explicit TexParser(std::string_view tex) : in_(tex) {}

    MathList parse() {
        checkCharacters();
        MathList list = parseList(Stop::End, 0);
        return list;
    }

private:
    [[noreturn]] void fail(const std::string& what, std::size_t at) const { throw MathSyntaxError(what, at); }

    // Control characters are what a double-quoted YAML escape leaves; a
    // newline is whitespace (block scalars have them) unless it stands where
    // \n began a command (\nu, \nabla, \neq).
    void checkCharacters() const {
        const std::string text(in_);
        if (!isValidUtf8(text)) fail("math is not valid UTF-8", 0);
        for (std::size_t i = 0; i < in_.size(); ++i) {
            const auto c = static_cast<unsigned char>(in_[i]);
            if (c == '\n') {
                std::size_t j = i + 1;
                while (j < in_.size() && std::isalpha(static_cast<unsigned char>(in_[j]))) ++j;
                const std::string word = "n" + std::string(in_.substr(i + 1, j - i - 1));
                if (j > i + 1 && (findSymbol(word) || findOperator(word) || word == "nolimits"))
                    fail("a newline stands before '" + word.substr(1) + "' where \\" + word + " was meant" + kQuoteHint,
                         i);
                continue;
            }
            if (c < 0x20 || c == 0x7F) {
                const char* escape = escapeOf(c);
                char code[16];
                std::snprintf(code, sizeof code, "U+%04X", c);
                fail(std::string("control character ") + code + " in math" +
                         (escape ? std::string(", what YAML makes of ") + escape : std::string()) + kQuoteHint,
                     i);
            }
        }
    }

    // ---- lexing -----------------------------------------------------------

    char32_t decodeAt(std::size_t i, std::size_t& length) const {
        const std::string text(in_.substr(i, std::min<std::size_t>(4, in_.size() - i)));
        // Well-formed (checkCharacters): one sequence, decoded as the markup decodes.
        length = std::max<std::size_t>(1, utf8SequenceAt(text, 0));
        return decodeUtf8(text.substr(0, length)).front();
    }

    Token lex() {
        while (pos_ < in_.size() && (in_[pos_] == ' ' || in_[pos_] == '\n' || in_[pos_] == '\t')) ++pos_;
        Token t;
        t.at = pos_;
        if (pos_ >= in_.size()) return t;
        const char c = in_[pos_];
        switch (c) {
            case '{':
                t.kind = Token::Open;
                ++pos_;
                break;
            case '}':
                t.kind = Token::Close;
                ++pos_;
                break;
            case '^':
                t.kind = Token::Sup;
                ++pos_;
                break;
            case '_':
                t.kind = Token::Sub;
                ++pos_;
                break;
            case '\'':
                t.kind = Token::Prime;
                ++pos_;
                break;
            case '&':
                t.kind = Token::Align;
                ++pos_;
                break;
            case '~':
                t.kind = Token::Space;
                ++pos_;
                break;
            case '\\': lexCommand(t); break;
            default: {
                std::size_t length = 1;
                t.kind = Token::Char;
                t.c = decodeAt(pos_, length);
                pos_ += length;
            }
        }
        t.end = pos_;
        return t;
    }

    void lexCommand(Token& t) {
        ++pos_;
        if (pos_ >= in_.size()) fail("the math ends with a lone backslash", t.at);
        if (std::isalpha(static_cast<unsigned char>(in_[pos_]))) {
            const std::size_t start = pos_;
            while (pos_ < in_.size() && std::isalpha(static_cast<unsigned char>(in_[pos_]))) ++pos_;
            t.kind = Token::Command;
            t.name = std::string(in_.substr(start, pos_ - start));
            return;
        }
        const char s = in_[pos_++];
        if (s == '\\') {
            t.kind = Token::Newline;
        } else if (s == ' ') {
            t.kind = Token::Space;
        } else {
            t.kind = Token::Command;
            t.name = std::string(1, s);
        }
    }

    Token peek() {
        const std::size_t saved = pos_;
        Token t = lex();
        pos_ = saved;
        return t;
    }

    // ---- lists ------------------------------------------------------------

    void enter(int depth, std::size_t at) const {
        if (depth > MathLimits::kMaxDepth)
            fail("the math is nested deeper than " + std::to_string(MathLimits::kMaxDepth) +
                     " (groups, scripts and fractions inside one another)",
                 at);
    }

    // The list up to what `stop` ends it with (left unread for Right and
    // Cell, which their callers read).
    MathList parseList(Stop stop, int depth) {
        enter(depth, pos_);
        MathList list;
        while (!endsList(peek(), stop)) parseItem(list, depth);
        return list;
    }

    // Whether `t` ends a list that `stop` ends (reading a closing brace or
    // bracket), or an error when it ends another kind of list.
    bool endsList(const Token& t, Stop stop) {
        switch (t.kind) {
            case Token::End:
                if (stop == Stop::End || stop == Stop::Cell) return true;
                fail(stop == Stop::Brace     ? "a '{' is never closed"
                     : stop == Stop::Bracket ? "a '[' after \\sqrt is never closed"
                                             : "\\left is never closed by \\right",
                     opened_.empty() ? t.at : opened_.back());
            case Token::Close:
                if (stop != Stop::Brace) fail("a '}' closes nothing", t.at);
                lex();
                return true;
            case Token::Align:
            case Token::Newline:
                if (stop == Stop::Cell) return true;
                fail(std::string(t.kind == Token::Align ? "'&'" : "'\\\\'") +
                         " outside an environment (pmatrix, bmatrix, array, aligned, cases ...)",
                     t.at);
            case Token::Char:
                if (t.c != U']' || stop != Stop::Bracket) return false;
                lex();
                return true;
            case Token::Command:
                if (t.name == "right" || t.name == "middle") {
                    if (stop == Stop::Right) return true;
                    fail("\\" + t.name + " without a \\left before it", t.at);
                }
                if (t.name == "end") {
                    if (stop == Stop::Cell) return true;
                    fail("\\end without a \\begin before it", t.at);
                }
                return false;
            default: return false;
        }
    }

    // An atom and its scripts, or what changes the atom before it.
    void parseItem(MathList& list, int depth) {
        const Token t = peek();
        if (t.kind == Token::Sup || t.kind == Token::Sub || t.kind == Token::Prime) {
            // A script with no nucleus before it: TeX gives it an empty one.
            list.push_back(newAtom(AtomClass::Ord, SubList{}, t.at));
        } else if (t.kind == Token::Command && (t.name == "limits" || t.name == "nolimits")) {
            lex();
            if (list.empty() || list.back().cls != AtomClass::Op)
                fail("\\" + t.name + " follows no large operator (\\sum, \\int, \\lim ...)", t.at);
            list.back().limits = t.name == "limits" ? Limits::Above : Limits::Beside;  // its scripts follow
        } else {
            list.push_back(parseNucleus(depth));
        }
        parseScripts(list.back(), depth);
        list.back().span.end = std::max(list.back().span.end, pos_);  // the scripts are the atom's
    }

    void parseScripts(Atom& atom, int depth) {
        for (;;) {
            const Token t = peek();
            if (t.kind == Token::Prime) {
                lex();
                // Primes are a superscript, and come before a ^ that follows.
                if (atom.sup) fail("a prime after a superscript: write x'^2, not x^2'", t.at);
                MathList primes;
                primes.push_back(newAtom(AtomClass::Ord, Symbol{U'\u2032', MathFont::Upright}, t.at));
                while (peek().kind == Token::Prime) {
                    const Token more = lex();
                    primes.push_back(newAtom(AtomClass::Ord, Symbol{U'\u2032', MathFont::Upright}, more.at));
                }
                if (peek().kind == Token::Sup) {
                    lex();
                    MathList rest = parseArgument(depth + 1, "^");
                    primes.insert(primes.end(), std::make_move_iterator(rest.begin()),
                                  std::make_move_iterator(rest.end()));
                }
                atom.sup = std::move(primes);
            } else if (t.kind == Token::Sup || t.kind == Token::Sub) {
                lex();
                std::optional<MathList>& slot = t.kind == Token::Sup ? atom.sup : atom.sub;
                if (slot)
                    fail(t.kind == Token::Sup ? "a double superscript: use braces, x^{a^b}"
                                              : "a double subscript: use braces, x_{a_b}",
                         t.at);
                slot = parseArgument(depth + 1, t.kind == Token::Sup ? "^" : "_");
            } else {
                return;
            }
        }
    }

    // A command's or a script's argument: a {group}, or one atom.
    MathList parseArgument(int depth, const std::string& of) {
        const Token t = peek();
        if (t.kind == Token::Open) {
            lex();
            enter(depth, t.at);
            opened_.push_back(t.at);
            MathList body = parseList(Stop::Brace, depth);
            opened_.pop_back();
            return body;
        }
        if (t.kind == Token::End || t.kind == Token::Close || t.kind == Token::Align || t.kind == Token::Newline ||
            t.kind == Token::Sup || t.kind == Token::Sub)
            fail(of + " has nothing after it to apply to", t.at);
        enter(depth, t.at);
        MathList one;
        one.push_back(parseNucleus(depth));
        return one;
    }

    // ---- atoms ------------------------------------------------------------

    Atom newAtom(AtomClass cls, Nucleus nucleus, std::size_t at) {
        if (++atoms_ > MathLimits::kMaxAtoms)
            fail("the math has more than " + std::to_string(MathLimits::kMaxAtoms) + " symbols", at);
        Atom a;
        a.cls = cls;
        a.nucleus = std::move(nucleus);
        a.span = {at, std::max(at, pos_)};  // an empty nucleus ends where it begins
        return a;
    }

    Atom parseNucleus(int depth) {
        const Token t = lex();
        switch (t.kind) {
            case Token::Open: {
                enter(depth + 1, t.at);
                opened_.push_back(t.at);
                MathList body = parseList(Stop::Brace, depth + 1);
                opened_.pop_back();
                return newAtom(AtomClass::Ord, SubList{std::move(body)}, t.at);
            }
            case Token::Char: return newAtom(classOfCharacter(t.c), Symbol{mathCharacter(t.c), font_}, t.at);
            case Token::Space: return newAtom(AtomClass::Ord, Space{6}, t.at);
            case Token::Command: return parseCommand(t, depth);
            default: fail("unexpected input", t.at);
        }
    }

    Atom parseCommand(const Token& t, int depth) {
        const std::string& name = t.name;
        if (const NamedSymbol* s = findSymbol(name)) {
            Atom a = newAtom(s->cls, Symbol{s->codepoint, font_}, t.at);
            // plain.tex: \int is \intop\nolimits, its scripts beside it.
            if (name == "int" || name == "iint" || name == "iiint" || name == "oint") a.limits = Limits::Beside;
            return a;
        }
        if (const NamedOperator* op = findOperator(name)) {
            Atom a = newAtom(AtomClass::Op, Text{std::u32string(name.begin(), name.end()), MathFont::Upright}, t.at);
            a.limits = op->limits ? Limits::Default : Limits::Beside;
            return a;
        }
        if (const NamedAccent* accent = findAccent(name))
            return newAtom(AtomClass::Ord, Accent{accent->mark, parseArgument(depth + 1, "\\" + name), accent->wide},
                           t.at);
        if (const double mu = spaceOf(name); mu != 0) return newAtom(AtomClass::Ord, Space{mu}, t.at);
        if (name == "frac" || name == "dfrac" || name == "tfrac" || name == "binom") {
            Fraction f;
            f.numerator = parseArgument(depth + 1, "\\" + name);
            f.denominator = parseArgument(depth + 1, "\\" + name);
            if (name == "dfrac") f.style = MathStyle::Display;
            if (name == "tfrac") f.style = MathStyle::Text;
            if (name == "binom") f.rule = false, f.left = U'(', f.right = U')';
            return newAtom(AtomClass::Inner, std::move(f), t.at);  // TeX: a generalized fraction is Inner
        }
        if (name == "sqrt") {
            Radical r;
            if (const Token next = peek(); next.kind == Token::Char && next.c == U'[') {
                lex();
                opened_.push_back(next.at);
                r.degree = parseList(Stop::Bracket, depth + 1);
                opened_.pop_back();
            }
            r.body = parseArgument(depth + 1, "\\sqrt");
            return newAtom(AtomClass::Ord, std::move(r), t.at);
        }
        if (const std::optional<MathFont> font = fontOf(name)) return parseFontGroup(t, *font, depth);
        if (name == "text" || name == "textrm" || name == "mbox")
            return newAtom(AtomClass::Ord, Text{readTextArgument(t), MathFont::Upright}, t.at);
        if (name == "operatorname") {
            const bool limits = peek().kind == Token::Char && peek().c == U'*';
            if (limits) lex();
            Atom a = newAtom(AtomClass::Op, Text{readTextArgument(t), MathFont::Upright}, t.at);
            a.limits = limits ? Limits::Default : Limits::Beside;
            return a;
        }
        if (name == "color") return parseColor(t, depth);
        if (name == "left") return parseDelimited(t, depth);
        if (name == "begin") return parseEnvironment(t, depth);
        if (const std::optional<MathStyle> style = styleOf(name))
            return newAtom(AtomClass::Ord, StyleChange{*style}, t.at);
        fail("unknown command \\" + name + suggestion(name), t.at);
    }

    static double spaceOf(const std::string& name) {
        if (name == ",") return 3;
        if (name == ":" || name == ">") return 4;
        if (name == ";") return 5;
        if (name == "!") return -3;
        if (name == "quad") return 18;
        if (name == "qquad") return 36;
        return 0;
    }

    static std::optional<MathFont> fontOf(const std::string& name) {
        if (name == "mathbf") return MathFont::Bold;
        if (name == "boldsymbol" || name == "bm") return MathFont::BoldItalic;
        if (name == "mathit") return MathFont::Italic;
        if (name == "mathrm") return MathFont::Upright;
        if (name == "mathbb") return MathFont::DoubleStruck;
        return std::nullopt;
    }

    static std::optional<MathStyle> styleOf(const std::string& name) {
        if (name == "displaystyle") return MathStyle::Display;
        if (name == "textstyle") return MathStyle::Text;
        if (name == "scriptstyle") return MathStyle::Script;
        if (name == "scriptscriptstyle") return MathStyle::ScriptScript;
        return std::nullopt;
    }

    std::string suggestion(const std::string& name) const {
        const std::string near = closestName(name, knownCommands());
        return near.empty() ? std::string() : " (did you mean \\" + near + "?)";
    }

    Atom parseFontGroup(const Token& t, MathFont font, int depth) {
        const MathFont outer = font_;
        font_ = font;
        MathList body = parseArgument(depth + 1, "\\" + t.name);
        font_ = outer;
        return newAtom(AtomClass::Ord, SubList{std::move(body)}, t.at);
    }

    // {text}: the characters as written (braces nest; \{ \} \\ \$ and
    // \% are the characters; spaces are kept).
    std::u32string readTextArgument(const Token& command) {
        if (peek().kind != Token::Open) fail("\\" + command.name + " needs its text in braces", command.end);
        const Token open = lex();
        std::string raw;
        int nesting = 0;
        for (;;) {
            if (pos_ >= in_.size()) fail("the text of \\" + command.name + " is never closed", open.at);
            const char c = in_[pos_++];
            if (c == '\\' && pos_ < in_.size() &&
                std::string_view("{}$%&_#\\").find(in_[pos_]) != std::string_view::npos) {
                raw += in_[pos_++];
                continue;
            }
            if (c == '{') ++nesting;
            if (c == '}' && nesting-- == 0) break;
            raw += c;
        }
        std::u32string out = decodeUtf8(raw);  // well-formed: checkCharacters saw the whole formula
        if (++atoms_ + out.size() > MathLimits::kMaxAtoms)
            fail("the math has more than " + std::to_string(MathLimits::kMaxAtoms) + " symbols", command.at);
        atoms_ += out.size();
        return out;
    }

    // A name in braces: \color's, \begin's, \end's.
    std::string readName(const Token& command) {
        if (peek().kind != Token::Open) fail("\\" + command.name + " needs a name in braces", command.end);
        const Token open = lex();
        const std::size_t start = pos_;
        while (pos_ < in_.size() && in_[pos_] != '}') {
            if (in_[pos_] == '{' || in_[pos_] == '\\') fail("\\" + command.name + "'s name is a plain word", pos_);
            ++pos_;
        }
        if (pos_ >= in_.size()) fail("the name after \\" + command.name + " is never closed", open.at);
        std::string name(in_.substr(start, pos_ - start));
        ++pos_;
        name.erase(0, name.find_first_not_of(' '));
        name.erase(name.find_last_not_of(' ') + 1);
        return name;
    }

    Atom parseColor(const Token& t, int depth) {
        std::string color = readName(t);
        if (color.empty()) fail("\\color needs a colour's name", t.at);
        if (peek().kind != Token::Open)
            fail("\\color{" + color + "} needs the math it colours in braces after it", pos_);
        MathList body = parseArgument(depth + 1, "\\color");
        return newAtom(AtomClass::Ord, Colored{std::move(color), std::move(body)}, t.at);
    }

    // After \left, \middle or \right: the delimiter.
    char32_t readDelimiter(const Token& command) {
        const Token d = lex();
        Delimiter found;
        if (d.kind == Token::Char && d.c < 0x80) found = findDelimiter(std::string(1, static_cast<char>(d.c)));
        if (d.kind == Token::Command) found = findDelimiter(d.name);
        if (!found.found)
            fail("\\" + command.name + " needs a delimiter after it: ( ) [ ] \\{ \\} | \\| \\langle \\rangle or .",
                 d.at);
        return found.codepoint;
    }

    Atom parseDelimited(const Token& t, int depth) {
        Delimited d;
        d.left = readDelimiter(t);
        opened_.push_back(t.at);
        for (;;) {
            d.parts.push_back(parseList(Stop::Right, depth + 1));
            const Token end = lex();  // \middle or \right
            if (end.name == "right") {
                d.right = readDelimiter(end);
                break;
            }
            d.middles.push_back(readDelimiter(end));
        }
        opened_.pop_back();
        return newAtom(AtomClass::Inner, std::move(d), t.at);
    }

    Atom parseEnvironment(const Token& t, int depth) {
        const std::string env = readName(t);
        Alignment a;
        if (env == "pmatrix")
            a.left = U'(', a.right = U')';
        else if (env == "bmatrix")
            a.left = U'[', a.right = U']';
        else if (env == "Bmatrix")
            a.left = U'{', a.right = U'}';
        else if (env == "vmatrix")
            a.left = U'|', a.right = U'|';
        else if (env == "Vmatrix")
            a.left = U'\u2016', a.right = U'\u2016';
        else if (env == "cases")
            a.left = U'{', a.align = {'l', 'l'};
        else if (env == "aligned")
            a.pairs = true, a.columnGapEm = 0;
        else if (env == "array")
            a.align = readColumns(t);
        else if (env != "matrix")
            fail("unknown environment '" + env + "'" +
                     (closestName(env, kEnvironments()).empty()
                          ? std::string()
                          : " (did you mean '" + closestName(env, kEnvironments()) + "'?)") +
                     ": pmatrix, bmatrix, Bmatrix, vmatrix, Vmatrix, matrix, array, aligned, cases",
                 t.at);
        opened_.push_back(t.at);
        std::vector<MathList> row;
        for (;;) {
            row.push_back(parseList(Stop::Cell, depth + 1));
            const Token end = lex();
            if (end.kind == Token::End) fail("\\begin{" + env + "} is never ended by \\end{" + env + "}", t.at);
            if (end.kind == Token::Align) continue;
            a.rows.push_back(std::move(row));
            row.clear();
            if (end.kind == Token::Command && end.name == "end") {
                const std::string closing = readName(end);
                if (closing != env) fail("\\begin{" + env + "} is ended by \\end{" + closing + "}", end.at);
                break;
            }
        }
        opened_.pop_back();
        // A last \\ before \end makes no empty row.
        if (a.rows.size() > 1 && a.rows.back().size() == 1 && a.rows.back().front().empty()) a.rows.pop_back();
        std::size_t columns = 0;
        for (const auto& r : a.rows) columns = std::max(columns, r.size());
        if (!a.align.empty() && columns > a.align.size())
            fail("a row of the array has " + std::to_string(columns) + " cells but its columns say " +
                     std::to_string(a.align.size()),
                 t.at);
        if (a.align.empty() && !a.pairs) a.align.assign(columns, 'c');
        if (a.pairs)
            for (std::size_t c = 0; c < columns; ++c) a.align.push_back(c % 2 == 0 ? 'r' : 'l');
        return newAtom(AtomClass::Inner, std::move(a), t.at);
    }

    static const std::vector<std::string>& kEnvironments() {
        static const std::vector<std::string> names = {"pmatrix", "bmatrix", "Bmatrix", "vmatrix", "Vmatrix",
                                                       "matrix",  "array",   "aligned", "cases"};
        return names;
    }

    // array's {lcr}: one letter a column ('|' rules are not drawn).
    std::vector<char> readColumns(const Token& t) {
        const std::string spec = readName(t);
        std::vector<char> align;
        for (char c : spec) {
            if (c == 'l' || c == 'c' || c == 'r')
                align.push_back(c);
            else if (c != '|' && c != ' ')
                fail("array's columns are l, c and r (not '" + std::string(1, c) + "')", t.at);
        }
        if (align.empty()) fail("array needs its columns, as in \\begin{array}{lcr}", t.at);
        return align;
    }

    std::string_view in_;
    std::size_t pos_ = 0;
    std::size_t atoms_ = 0;
    MathFont font_ = MathFont::Auto;
    std::vector<std::size_t> opened_;  // where each open group began, for "never closed"
};

}  // namespace

MathList parseTex(std::string_view tex) { return TexParser(tex).parse(); }

}  // namespace cgem::text::math
