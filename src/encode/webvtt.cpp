#include "encode/webvtt.hpp"

#include <cmath>
#include <cstdio>

namespace cgem::encode {

std::string webvttTimestamp(double seconds) {
    const long long ms = std::llround(std::max(0.0, seconds) * 1000.0);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%02lld:%02lld:%02lld.%03lld", ms / 3600000, ms / 60000 % 60, ms / 1000 % 60,
                  ms % 1000);
    return buf;
}

std::string webvttText(const Captions& captions) {
    std::string out = "WEBVTT\n";
    int number = 0;
    for (const TimedText& c : captions) {
        out += "\n" + std::to_string(++number) + "\n" + webvttTimestamp(c.startSec) + " --> " +
               webvttTimestamp(c.endSec) + "\n";
        std::string text;
        for (const char ch : c.text) {
            switch (ch) {
                case '&': text += "&amp;"; break;
                case '<': text += "&lt;"; break;
                case '>': text += "&gt;"; break;
                case '\r': break;
                case '\n':
                    if (!text.empty() && text.back() != '\n') text += '\n';  // no blank line inside a cue
                    break;
                default: text += ch;
            }
        }
        while (!text.empty() && text.back() == '\n') text.pop_back();
        out += text + "\n";
    }
    return out;
}

}  // namespace cgem::encode
