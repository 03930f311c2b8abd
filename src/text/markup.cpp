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
        for (std::size_t k = 1; k <= static_cast<std::size_t>(extra); ++k) {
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

// One pass over the markup's code points: the style marks toggle bold and
// italic, each other character goes into the run of its style and shift.
class MarkupParser {
public:
    explicit MarkupParser(const std::string& markup) : markup_(markup), in_(decodeUtf8(markup)) {}

    std::vector<Run> parse() {
        for (i_ = 0; i_ < in_.size(); ++i_) {
            const char32_t c = in_[i_];
            if (c == U'\\') {
                if (i_ + 1 >= in_.size()) fail("ends with a lone backslash");
                emit(in_[++i_], Shift::Baseline);
            } else if (c == U'*') {
                toggleStyleAt(i_);
            } else if (c == U'_' || c == U'^') {
                shifted(c == U'_' ? Shift::Subscript : Shift::Superscript, c);
            } else {
                emit(c, Shift::Baseline);
            }
        }
        if (bold_) fail("unclosed '**'");
        if (italic_) fail("unclosed '*'");
        return std::move(runs_);
    }

private:
    [[noreturn]] void fail(const std::string& why) const { throw InputError("label \"" + markup_ + "\": " + why); }

    void emit(char32_t c, Shift shift) {
        // Greek in mathematics is italic unless bold.
        const Style style = styleOf(bold_, italic_ || (!bold_ && isLowerGreek(c)));
        if (runs_.empty() || runs_.back().style != style || runs_.back().shift != shift)
            runs_.push_back({{}, style, shift});
        runs_.back().text.push_back(c);
    }

    // A '*' at k (the first of two: bold, and k moves past the second) or one (italic).
    void toggleStyleAt(std::size_t& k) {
        if (k + 1 < in_.size() && in_[k + 1] == U'*') {
            bold_ = !bold_;
            ++k;
        } else {
            italic_ = !italic_;
        }
    }

    // The '_' or '^' at i_: the character after it, or a {group}, or a
    // *styled* or **styled** run, all shifted.
    void shifted(Shift shift, char32_t mark) {
        if (i_ + 1 >= in_.size())
            fail(std::string("ends with '") + (mark == U'_' ? "_" : "^") + "' and nothing to shift");
        if (in_[i_ + 1] != U'{' && in_[i_ + 1] != U'*') {
            emit(in_[++i_], shift);
            return;
        }
        const bool group = in_[i_ + 1] == U'{';
        const std::size_t marks = !group && i_ + 2 < in_.size() && in_[i_ + 2] == U'*' ? 2 : 1;
        const std::u32string closer = group ? U"}" : std::u32string(marks, U'*');
        const std::size_t open = i_ + 1 + (group ? 1 : marks);
        const std::size_t close = in_.find(closer, open);
        if (close == std::u32string::npos) fail(group ? "unclosed '{'" : "unclosed '*' after a sub/superscript mark");
        bool& styled = marks == 2 ? bold_ : italic_;
        if (!group) styled = !styled;
        for (std::size_t k = open; k < close; ++k) {
            // Inside a group the style marks work as outside it; a styled
            // run's own closer ends it.
            if (group && in_[k] == U'*' && k + 1 < close)
                toggleStyleAt(k);
            else if (group && in_[k] == U'*')
                italic_ = !italic_;
            else
                emit(in_[k], shift);
        }
        if (!group) styled = !styled;
        i_ = close + closer.size() - 1;
    }

    const std::string& markup_;
    const std::u32string in_;
    std::vector<Run> runs_;
    std::size_t i_ = 0;
    bool bold_ = false, italic_ = false;
};

}  // namespace

std::vector<Run> parseMarkup(const std::string& markup) { return MarkupParser(markup).parse(); }

}  // namespace cgem::text
