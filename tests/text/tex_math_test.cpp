// TeX math input read into TeX's math lists: atoms of the right class with
// their scripts, fractions, radicals, delimiters and alignments, and errors
// that say what is wrong and where.
#include "text/math/parse_tex.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace cgem::text::math;

namespace {

const Symbol& symbolOf(const Atom& a) { return std::get<Symbol>(a.nucleus); }

char32_t codepointOf(const Atom& a) { return symbolOf(a).codepoint; }

// The first atom of a formula, kept (what std::get reads must outlive the parse).
Atom firstAtom(const std::string& tex) { return parseTex(tex).at(0); }

// The error parseTex gives, its message and offset.
MathSyntaxError errorOf(const std::string& tex) {
    try {
        parseTex(tex);
    } catch (const MathSyntaxError& e) {
        return e;
    }
    ADD_FAILURE() << "accepted: " << tex;
    return MathSyntaxError("", 0);
}

void expectError(const std::string& tex, const std::string& says, std::size_t at) {
    const MathSyntaxError e = errorOf(tex);
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << tex << " -> " << e.what();
    EXPECT_EQ(e.offset(), at) << tex << " -> " << e.what();
}

}  // namespace

TEST(TexMath, CharactersAreAtomsOfTheirClass) {
    const MathList l = parseTex("a + b = c, (x) - 1");
    const std::vector<AtomClass> want = {AtomClass::Ord,   AtomClass::Bin,   AtomClass::Ord,  AtomClass::Rel,
                                         AtomClass::Ord,   AtomClass::Punct, AtomClass::Open, AtomClass::Ord,
                                         AtomClass::Close, AtomClass::Bin,   AtomClass::Ord};
    ASSERT_EQ(l.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(l[i].cls, want[i]) << i;
    EXPECT_EQ(codepointOf(l[9]), U'\u2212');  // the minus sign, not a hyphen
}

TEST(TexMath, NamedSymbolsHaveTeXsClasses) {
    const MathList l = parseTex(R"(\alpha\cdot\theta \le \perp \sum \langle \rangle \infty)");
    ASSERT_EQ(l.size(), 9u);
    EXPECT_EQ(codepointOf(l[0]), U'α');
    EXPECT_EQ(l[1].cls, AtomClass::Bin);
    EXPECT_EQ(l[3].cls, AtomClass::Rel);
    EXPECT_EQ(l[4].cls, AtomClass::Rel);
    EXPECT_EQ(l[5].cls, AtomClass::Op);
    EXPECT_EQ(l[6].cls, AtomClass::Open);
    EXPECT_EQ(l[7].cls, AtomClass::Close);
}

TEST(TexMath, ScriptsStackOnOneNucleusInEitherOrder) {
    for (const char* tex : {"a_x^2", "a^2_x"}) {
        const MathList l = parseTex(tex);
        ASSERT_EQ(l.size(), 1u) << tex;
        ASSERT_TRUE(l[0].sub && l[0].sup) << tex;
        EXPECT_EQ(codepointOf(l[0].sub->at(0)), U'x');
        EXPECT_EQ(codepointOf(l[0].sup->at(0)), U'2');
    }
    const MathList nested = parseTex("e^{i\\pi_{k}}");
    ASSERT_EQ(nested[0].sup->size(), 2u);
    EXPECT_TRUE(nested[0].sup->at(1).sub.has_value());
}

TEST(TexMath, PrimesAreSuperscriptsBeforeAnother) {
    const MathList twice = parseTex("f''");
    ASSERT_EQ(twice[0].sup->size(), 2u);
    EXPECT_EQ(codepointOf(twice[0].sup->at(1)), U'\u2032');
    const MathList thenSquared = parseTex("v'^2");
    ASSERT_EQ(thenSquared[0].sup->size(), 2u);
    EXPECT_EQ(codepointOf(thenSquared[0].sup->at(1)), U'2');
    expectError("x^2'", "a prime after a superscript", 3);
}

TEST(TexMath, FractionsAndRadicals) {
    const MathList f = parseTex(R"(\frac{1 - c}{2})");
    ASSERT_EQ(f.size(), 1u);
    const auto& frac = std::get<Fraction>(f[0].nucleus);
    EXPECT_EQ(frac.numerator.size(), 3u);
    EXPECT_EQ(frac.denominator.size(), 1u);
    EXPECT_TRUE(frac.rule);
    EXPECT_EQ(std::get<Fraction>(firstAtom(R"(\dfrac12)").nucleus).style, MathStyle::Display);
    const Atom binomAtom = firstAtom(R"(\binom{n}{k})");
    const auto& binom = std::get<Fraction>(binomAtom.nucleus);
    EXPECT_FALSE(binom.rule);
    EXPECT_EQ(binom.left, U'(');
    const Atom rootAtom = firstAtom(R"(\sqrt[3]{x^2+1})");
    const auto& root = std::get<Radical>(rootAtom.nucleus);
    ASSERT_EQ(root.degree.size(), 1u);
    EXPECT_EQ(codepointOf(root.degree[0]), U'3');
    EXPECT_EQ(root.body.size(), 3u);
    EXPECT_TRUE(std::get<Radical>(firstAtom(R"(\sqrt2)").nucleus).degree.empty());
}

TEST(TexMath, FontsAccentsTextAndColour) {
    const Atom boldAtom = firstAtom(R"(\mathbf{v})");
    const auto& bold = std::get<SubList>(boldAtom.nucleus);
    EXPECT_EQ(symbolOf(bold.body[0]).font, MathFont::Bold);
    EXPECT_EQ(symbolOf(firstAtom("v")).font, MathFont::Auto);
    const Atom hatAtom = firstAtom(R"(\hat{\mathbf{a}})");
    const auto& hat = std::get<Accent>(hatAtom.nucleus);
    EXPECT_EQ(hat.mark, U'\u0302');
    EXPECT_FALSE(hat.wide);
    const Atom textAtom = firstAtom(R"(\text{if } x)");
    const auto& text = std::get<Text>(textAtom.nucleus);
    EXPECT_EQ(text.text, U"if ");
    const Atom redAtom = firstAtom(R"(\color{a-color}{\theta})");
    const auto& red = std::get<Colored>(redAtom.nucleus);
    EXPECT_EQ(red.color, "a-color");
    EXPECT_EQ(codepointOf(red.body[0]), U'θ');
}

TEST(TexMath, OperatorsTakeLimitsAsTeXDefinesThem) {
    const MathList l = parseTex(R"(\sin x \lim_{n} \sum\nolimits_i \int\limits_0^1 \operatorname{tr} A)");
    EXPECT_EQ(l[0].cls, AtomClass::Op);
    EXPECT_EQ(std::get<Text>(l[0].nucleus).text, U"sin");
    EXPECT_EQ(l[0].limits, Limits::Beside);
    EXPECT_EQ(l[2].limits, Limits::Default);
    EXPECT_EQ(l[3].limits, Limits::Beside);
    EXPECT_EQ(l[4].limits, Limits::Above);
    EXPECT_EQ(l[5].cls, AtomClass::Op);
    expectError(R"(x\limits)", "follows no large operator", 1);
}

TEST(TexMath, LeftRightGrowAroundWhatTheyEnclose) {
    const MathList l = parseTex(R"(\left( \frac{a}{b} \middle| c \right.)");
    ASSERT_EQ(l.size(), 1u);
    const auto& d = std::get<Delimited>(l[0].nucleus);
    EXPECT_EQ(d.left, U'(');
    EXPECT_EQ(d.right, 0u);  // '.', the null delimiter
    ASSERT_EQ(d.parts.size(), 2u);
    EXPECT_EQ(d.middles, std::vector<char32_t>{U'|'});
    EXPECT_EQ(std::get<Delimited>(firstAtom(R"(\left\langle v \right\rangle)").nucleus).left, U'\u27E8');
}

TEST(TexMath, MatrixEnvironmentsAreAlignments) {
    const MathList l = parseTex(R"(\begin{pmatrix} a & b \\ c & d \\ \end{pmatrix})");
    const auto& m = std::get<Alignment>(l[0].nucleus);
    ASSERT_EQ(m.rows.size(), 2u);  // the last \\ makes no empty row
    EXPECT_EQ(m.rows[1].size(), 2u);
    EXPECT_EQ(m.left, U'(');
    EXPECT_EQ(m.align, (std::vector<char>{'c', 'c'}));
    EXPECT_EQ(std::get<Alignment>(firstAtom(R"(\begin{vmatrix}1\end{vmatrix})").nucleus).right, U'|');
    const Atom arrAtom = firstAtom(R"(\begin{array}{l|r} 1 & 2 \end{array})");
    const auto& arr = std::get<Alignment>(arrAtom.nucleus);
    EXPECT_EQ(arr.align, (std::vector<char>{'l', 'r'}));
    const Atom alAtom = firstAtom(R"(\begin{aligned} x &= 1 \\ y &= 2 \end{aligned})");
    const auto& al = std::get<Alignment>(alAtom.nucleus);
    EXPECT_TRUE(al.pairs);
    EXPECT_EQ(al.align, (std::vector<char>{'r', 'l'}));
    const Atom casesAtom = firstAtom(R"(\begin{cases} 1 & x > 0 \\ 0 & \text{else} \end{cases})");
    const auto& cases = std::get<Alignment>(casesAtom.nucleus);
    EXPECT_EQ(cases.left, U'{');
    EXPECT_EQ(cases.right, 0u);
}

TEST(TexMath, TheHandoutsMatrixAndTheQuaternionParse) {
    const MathList mr = parseTex(R"(M_R = \begin{bmatrix}
        c + a_x^2(1-c) & a_x a_y (1-c) - s a_z & a_x a_z (1-c) + s a_y \\
        a_x a_y (1-c) + s a_z & c + a_y^2 (1-c) & a_y a_z (1-c) - s a_x \\
        a_x a_z (1-c) - s a_y & a_y a_z (1-c) + s a_x & c + a_z^2 (1-c)
    \end{bmatrix})");
    ASSERT_EQ(mr.size(), 3u);
    const auto& m = std::get<Alignment>(mr[2].nucleus);
    ASSERT_EQ(m.rows.size(), 3u);
    for (const auto& row : m.rows) EXPECT_EQ(row.size(), 3u);
    const MathList q =
        parseTex(R"(q = \left(\cos\frac{\theta}{2},\ \sin\frac{\theta}{2}\,\mathbf{a}\right), \quad q\,v\,q^*)");
    EXPECT_EQ(std::get<Delimited>(q[2].nucleus).parts.size(), 1u);
    EXPECT_EQ(codepointOf(q.back().sup->at(0)), U'\u2217');  // q^* is q with an asterisk superscript
}

TEST(TexMath, ErrorsSayWhatAndWhere) {
    expectError(R"(x + \fracc{1}{2})", "unknown command \\fracc (did you mean \\frac?)", 4);
    expectError("{a + b", "a '{' is never closed", 0);
    expectError("a + b}", "a '}' closes nothing", 5);
    expectError("a & b", "'&' outside an environment", 2);
    expectError(R"(a \\ b)", "outside an environment", 2);
    expectError(R"(\frac{a})", "\\frac has nothing after it", 8);
    expectError(R"(x \right))", "\\right without a \\left", 2);
    expectError(R"(\left( x)", "\\left is never closed by \\right", 0);
    expectError(R"(\begin{pmatrix} a \end{bmatrix})", "\\begin{pmatrix} is ended by \\end{bmatrix}", 18);
    expectError(R"(\begin{pmatrx} a \end{pmatrx})", "did you mean 'pmatrix'?", 0);
    expectError("x^a^b", "a double superscript", 3);
    expectError("x_a_b", "a double subscript", 3);
    expectError(R"(\left< x \right)", "needs a delimiter", 15);
    expectError("x\\", "a lone backslash", 1);
}

TEST(TexMath, WhatYAMLsDoubleQuotesLeaveIsAnErrorSayingHowToQuote) {
    // "\frac" in double quotes reaches cgem as a form feed and "rac".
    expectError("\frac{a}{b}", "control character U+000C in math, what YAML makes of \\f (\\frac", 0);
    expectError("x = \theta", "\\t (\\theta", 4);
    expectError("\nu + 1", "a newline stands before 'u' where \\nu was meant", 0);
    expectError("a\x01", "single quotes", 1);
    // A newline in a block scalar is whitespace.
    EXPECT_EQ(parseTex("a +\n b").size(), 3u);
}

TEST(TexMath, FormulasAreHeldToLimitsBeforeLayout) {
    std::string deep;
    for (int i = 0; i < 60; ++i) deep += "{";
    deep += "x";
    for (int i = 0; i < 60; ++i) deep += "}";
    expectError(deep, "nested deeper than 48", 48);
    std::string scripts = "x";
    for (int i = 0; i < 60; ++i) scripts += "^{x";
    scripts += std::string(60, '}');
    EXPECT_NE(std::string(errorOf(scripts).what()).find("nested deeper"), std::string::npos);
    EXPECT_NE(std::string(errorOf(std::string(5000, 'x')).what()).find("more than 4096 symbols"), std::string::npos);
    EXPECT_EQ(parseTex(std::string(4096, 'x')).size(), 4096u);
}

TEST(TexMath, EachAtomSpansItsSourceWithItsScripts) {
    const MathList l = parseTex(R"(x + \frac{a}{b}^2)");
    ASSERT_EQ(l.size(), 3u);
    EXPECT_EQ(l[0].span.begin, 0u);
    EXPECT_EQ(l[0].span.end, 1u);
    EXPECT_EQ(l[2].span.begin, 4u);
    EXPECT_EQ(l[2].span.end, 17u);
    // Spaces are nothing in math: a_x is one atom however it is spaced.
    EXPECT_EQ(parseTex("a _x").size(), 1u);
    // A script with no nucleus (first in a group, after a space) spans its mark and argument.
    const MathList group = parseTex("{ _x}");
    const MathList& inside = std::get<SubList>(group.at(0).nucleus).body;
    ASSERT_EQ(inside.size(), 1u);
    EXPECT_EQ(inside[0].span.begin, 2u);
    EXPECT_EQ(inside[0].span.end, 4u);
}

TEST(TexMath, UnicodeTypedInMathIsItsSymbolAndClass) {
    const MathList l = parseTex("α × β ≤ ∞");
    ASSERT_EQ(l.size(), 5u);
    EXPECT_EQ(codepointOf(l[0]), U'α');
    EXPECT_EQ(l[1].cls, AtomClass::Bin);
    EXPECT_EQ(codepointOf(l[2]), U'β');
    EXPECT_EQ(l[3].cls, AtomClass::Rel);
    EXPECT_EQ(codepointOf(l[4]), U'∞');
}
