#include "scene/numbers.hpp"

#include "core/limits.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace cgem::scene {

namespace {
std::string trim(const std::string& s) {
    size_t b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
    return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}
}  // namespace

bool parseDecimal(const std::string& s, double& out) {
    if (s.empty() || s.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
    char* end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size() && std::isfinite(out);
}

bool parseNumber(const std::string& raw, double& out) {
    std::string s = trim(raw);
    if (s.empty()) return false;
    double unit = 1.0;
    auto endsWith = [&](const char* suffix) {
        const size_t n = std::strlen(suffix);
        return s.size() > n && s.compare(s.size() - n, n, suffix) == 0;
    };
    if (endsWith("deg")) {
        unit = kRadPerDeg;
        s = trim(s.substr(0, s.size() - 3));
    } else if (endsWith("rad")) {
        s = trim(s.substr(0, s.size() - 3));
    }
    // [sign][number][pi][/number]
    double denom = 1.0;
    if (auto slash = s.find('/'); slash != std::string::npos) {
        if (!parseDecimal(trim(s.substr(slash + 1)), denom) || denom == 0) return false;
        s = trim(s.substr(0, slash));
    }
    double factor = 1.0;
    if (s.size() >= 2 && s.compare(s.size() - 2, 2, "pi") == 0) {
        factor = kPi;
        s = trim(s.substr(0, s.size() - 2));
        if (s.empty() || s == "+")
            s = "1";
        else if (s == "-")
            s = "-1";
    }
    double value;
    if (!parseDecimal(s, value)) return false;
    out = value * factor / denom * unit;
    return std::isfinite(out);
}

std::string seconds(double t) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g s", t);
    return buf;
}

}  // namespace cgem::scene
