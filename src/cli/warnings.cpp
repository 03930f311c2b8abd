#include "cli/warnings.hpp"

#include <cstdio>

#include <cctype>
#include <ostream>

namespace cgem::cli {

std::string terminalSafe(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        const bool c0 = (c < 0x20 && c != '\n' && c != '\t') || c == 0x7f;
        // U+0080..U+009F in UTF-8: 0xC2 then 0x80..0x9F.
        const bool c1 = c == 0xc2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
                        static_cast<unsigned char>(text[i + 1]) <= 0x9f;
        if (!c0 && !c1) {
            out += text[i];
            continue;
        }
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\x%02x", c1 ? static_cast<unsigned char>(text[++i]) : c);
        out += buf;
    }
    return out;
}

namespace {

constexpr const char* kMarker = ": warning: ";

bool allDigits(const std::string& s) {
    if (s.empty()) return false;
    for (const char c : s)
        if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    return true;
}

// "file:12:5" -> {"file", "12:5"}; {"", position} when it is not of that form.
std::pair<std::string, std::string> splitPosition(const std::string& position) {
    const auto c2 = position.rfind(':');
    if (c2 == std::string::npos || c2 == 0) return {"", position};
    const auto c1 = position.rfind(':', c2 - 1);
    if (c1 == std::string::npos) return {"", position};
    const std::string line = position.substr(c1 + 1, c2 - c1 - 1), column = position.substr(c2 + 1);
    if (!allDigits(line) || !allDigits(column)) return {"", position};
    return {position.substr(0, c1), position.substr(c1 + 1)};
}

}  // namespace

std::string fixFor(const std::string& text) {
    // The text of math::nonUnitAxisWarning: "axis has length 3, not 1; normalized to (...)".
    // (formula_unnormalized's warning says "not 1; the rotation formula ...": deliberate, no fix.)
    if (text.find(", not 1; normalized to (") != std::string::npos)
        return "to normalize on purpose, write the axis as {normalize: ...}, which does not warn";
    return "";
}

WarningPrinter::~WarningPrinter() {
    try {
        flush();
    } catch (...) {  // a destructor must not throw; the stream is stderr
    }
}

WarningSink WarningPrinter::sink() {
    return [this](const std::string& m) { add(m); };
}

void WarningPrinter::add(const std::string& message) {
    if (!seen_.insert(message).second) return;
    const auto cut = message.find(kMarker);
    const bool positioned = cut != std::string::npos && cut > 0;
    const std::string text = positioned ? message.substr(cut + std::char_traits<char>::length(kMarker)) : message;
    auto [it, inserted] = groupOf_.try_emplace(positioned ? text : "\n" + message, groups_.size());
    if (inserted) groups_.push_back(Group{text, {}});
    Group& g = groups_[it->second];
    // A message without a position prints once, as it came.
    g.positions.push_back(positioned ? message.substr(0, cut) : "");
}

void WarningPrinter::flush() {
    for (Group& g : groups_) {
        if (g.positions.empty()) continue;
        const std::string& first = g.positions.front();
        if (first.empty()) {
            err_ << terminalSafe(g.text) << "\n";
            g.positions.clear();
            continue;
        }
        err_ << terminalSafe(first) << kMarker << terminalSafe(g.text);
        if (g.positions.size() > 1) {
            const std::string firstFile = splitPosition(first).first;
            err_ << " (and " << g.positions.size() - 1 << " more " << (g.positions.size() == 2 ? "use" : "uses")
                 << ", at ";
            for (std::size_t i = 1; i < g.positions.size(); ++i) {
                if (i > kListedPositions) {
                    err_ << ", ...";
                    break;
                }
                const auto [file, lineColumn] = splitPosition(g.positions[i]);
                err_ << (i > 1 ? ", " : "")
                     << terminalSafe(!file.empty() && file == firstFile ? lineColumn : g.positions[i]);
            }
            err_ << ")";
        }
        if (const std::string fix = fixFor(g.text); !fix.empty()) err_ << "; " << fix;
        err_ << "\n";
        g.positions.clear();
    }
    err_.flush();
}

}  // namespace cgem::cli
