#include "encode/part_tag.hpp"

#include <cctype>
#include <cstdlib>

namespace cgem::encode {

std::string formatPartTag(const PartTag& tag) {
    return "cgem frames " + std::to_string(tag.first) + "-" + std::to_string(tag.last) + " of " +
           std::to_string(tag.total) + ", source " + tag.source;
}

namespace {

// Reads decimal digits at `at` (no sign, no leading zero but "0", at most
// 18 digits: no overflow), advancing it.
std::optional<std::int64_t> number(const std::string& s, std::size_t& at) {
    const std::size_t begin = at;
    while (at < s.size() && std::isdigit(static_cast<unsigned char>(s[at])) && at - begin < 19) ++at;
    const std::size_t n = at - begin;
    if (n == 0 || n > 18 || (n > 1 && s[begin] == '0')) return std::nullopt;
    return std::strtoll(s.c_str() + begin, nullptr, 10);
}

bool literal(const std::string& s, std::size_t& at, const char* text) {
    const std::string t(text);
    if (s.compare(at, t.size(), t) != 0) return false;
    at += t.size();
    return true;
}

}  // namespace

std::optional<PartTag> parsePartTag(const std::string& s) {
    std::size_t at = 0;
    PartTag tag;
    std::optional<std::int64_t> first, last, total;
    if (!literal(s, at, "cgem frames ") || !(first = number(s, at)) || !literal(s, at, "-") ||
        !(last = number(s, at)) || !literal(s, at, " of ") || !(total = number(s, at)) || !literal(s, at, ", source "))
        return std::nullopt;
    tag.source = s.substr(at);
    if (tag.source.empty() || tag.source.size() > 64) return std::nullopt;
    for (char c : tag.source)
        if (!std::isxdigit(static_cast<unsigned char>(c))) return std::nullopt;
    tag.first = *first;
    tag.last = *last;
    tag.total = *total;
    if (tag.last < tag.first || tag.last >= tag.total) return std::nullopt;
    return tag;
}

}  // namespace cgem::encode
