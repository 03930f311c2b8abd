// libFuzzer target: any bytes as TeX math, through parseTex. It may only
// return a math list within the limits, every atom's span inside the input,
// or throw MathSyntaxError at an offset inside the input. Built by
// scripts/fuzz.sh.
#include "text/math/parse_tex.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <variant>

namespace {

using namespace cgem::text::math;

std::size_t countAtoms(const MathList& list, std::size_t size, int depth);

std::size_t countNucleus(const Nucleus& n, std::size_t size, int depth) {
    struct Count {
        std::size_t size;
        int depth;
        std::size_t list(const MathList& l) const { return countAtoms(l, size, depth + 1); }
        std::size_t operator()(const Symbol&) const { return 0; }
        std::size_t operator()(const SubList& s) const { return list(s.body); }
        std::size_t operator()(const Fraction& f) const { return list(f.numerator) + list(f.denominator); }
        std::size_t operator()(const Radical& r) const { return list(r.degree) + list(r.body); }
        std::size_t operator()(const Accent& a) const { return list(a.base); }
        std::size_t operator()(const Delimited& d) const {
            if (d.parts.size() != d.middles.size() + 1) __builtin_trap();
            std::size_t n = 0;
            for (const MathList& p : d.parts) n += list(p);
            return n;
        }
        std::size_t operator()(const Alignment& a) const {
            std::size_t n = 0;
            for (const auto& row : a.rows) {
                if (row.size() > a.align.size()) __builtin_trap();  // every column has its alignment
                for (const MathList& cell : row) n += list(cell);
            }
            return n;
        }
        std::size_t operator()(const Text& t) const { return t.text.size(); }
        std::size_t operator()(const Space&) const { return 0; }
        std::size_t operator()(const Colored& c) const { return list(c.body); }
        std::size_t operator()(const StyleChange&) const { return 0; }
    };
    return std::visit(Count{size, depth}, n);
}

std::size_t countAtoms(const MathList& list, std::size_t size, int depth) {
    if (depth > 4 * MathLimits::kMaxDepth) __builtin_trap();  // nesting is bounded
    std::size_t n = list.size();
    for (const Atom& a : list) {
        if (a.span.begin > a.span.end || a.span.end > size) __builtin_trap();
        n += countNucleus(a.nucleus, size, depth);
        if (a.sub) n += countAtoms(*a.sub, size, depth + 1);
        if (a.sup) n += countAtoms(*a.sup, size, depth + 1);
    }
    return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view tex(reinterpret_cast<const char*>(data), size);
    try {
        const MathList list = parseTex(tex);
        if (countAtoms(list, size, 0) > 2 * MathLimits::kMaxAtoms) __builtin_trap();
    } catch (const MathSyntaxError& e) {
        if (e.offset() > size) __builtin_trap();
    }
    return 0;
}
