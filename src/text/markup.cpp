#include "text/markup.hpp"

#include "core/error.hpp"

namespace cgem::text {

std::u32string decodeUtf8(const std::string& s) {
    std::u32string out;
    for (size_t i = 0; i < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        int extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
        if (extra < 0 || s.size() - i <= static_cast<size_t>(extra))
            throw InputError("label text is not valid UTF-8: \"" + s + "\"");
        char32_t cp = extra == 0 ? c : (c & (0x3F >> extra));
        for (int k = 1; k <= extra; ++k) {
            const unsigned char cc = static_cast<unsigned char>(s[i + k]);
            if ((cc >> 6) != 0x2) throw InputError("label text is not valid UTF-8: \"" + s + "\"");
            cp = (cp << 6) | (cc & 0x3F);
        }
        out.push_back(cp);
        i += static_cast<size_t>(extra) + 1;
    }
    return out;
}

namespace {

bool isLowerGreek(char32_t c) { return c >= U'\u03B1' && c <= U'\u03C9'; }

Style styleOf(bool bold, bool italic) {
    return bold ? (italic ? Style::BoldItalic : Style::Bold) : (italic ? Style::Italic : Style::Regular);
}

}  // namespace

std::vector<Run> parseMarkup(const std::string& markup) {
    const std::u32string in = decodeUtf8(markup);
    std::vector<Run> runs;
    bool bold = false, italic = false;
    auto emit = [&](char32_t c, Shift shift) {
        // Greek in mathematics is italic unless bold.
        const Style style = styleOf(bold, italic || (!bold && isLowerGreek(c)));
        if (runs.empty() || runs.back().style != style || runs.back().shift != shift)
            runs.push_back({{}, style, shift});
        runs.back().text.push_back(c);
    };
    auto fail = [&](const std::string& why) { throw InputError("label \"" + markup + "\": " + why); };

    for (size_t i = 0; i < in.size(); ++i) {
        const char32_t c = in[i];
        if (c == U'\\') {
            if (i + 1 >= in.size()) fail("ends with a lone backslash");
            emit(in[++i], Shift::Baseline);
        } else if (c == U'*') {
            if (i + 1 < in.size() && in[i + 1] == U'*') {
                bold = !bold;
                ++i;
            } else {
                italic = !italic;
            }
        } else if (c == U'_' || c == U'^') {
            const Shift shift = c == U'_' ? Shift::Subscript : Shift::Superscript;
            if (i + 1 >= in.size())
                fail(std::string("ends with '") + (c == U'_' ? "_" : "^") + "' and nothing to shift");
            if (in[i + 1] == U'{' || in[i + 1] == U'*') {
                // A {group}, or a *styled* or **styled** run, all shifted.
                const bool group = in[i + 1] == U'{';
                const size_t marks = !group && i + 2 < in.size() && in[i + 2] == U'*' ? 2 : 1;
                const std::u32string closer = group ? U"}" : std::u32string(marks, U'*');
                const size_t open = i + 1 + (group ? 1 : marks);
                const size_t close = in.find(closer, open);
                if (close == std::u32string::npos)
                    fail(group ? "unclosed '{'" : "unclosed '*' after a sub/superscript mark");
                if (!group) (marks == 2 ? bold : italic) = !(marks == 2 ? bold : italic);
                for (size_t k = open; k < close; ++k) {
                    if (group && in[k] == U'*' && k + 1 < close && in[k + 1] == U'*') {
                        bold = !bold;
                        ++k;
                    } else if (group && in[k] == U'*') {
                        italic = !italic;
                    } else {
                        emit(in[k], shift);
                    }
                }
                if (!group) (marks == 2 ? bold : italic) = !(marks == 2 ? bold : italic);
                i = close + closer.size() - 1;
            } else {
                emit(in[++i], shift);
            }
        } else {
            emit(c, Shift::Baseline);
        }
    }
    if (bold) fail("unclosed '**'");
    if (italic) fail("unclosed '*'");
    return runs;
}

}  // namespace cgem::text
