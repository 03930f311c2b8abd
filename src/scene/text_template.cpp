#include "scene/text_template.hpp"

#include "core/limits.hpp"

#include "core/error.hpp"
#include "scene/scene.hpp"

#include <cmath>
#include <cstdio>

namespace cgem::scene {

std::vector<TemplateField> parseTemplate(const std::string& text) {
    std::vector<TemplateField> fields;
    for (size_t pos = text.find("${"); pos != std::string::npos; pos = text.find("${", pos)) {
        const size_t close = text.find('}', pos);
        if (close == std::string::npos) throw InputError("unclosed '${' in \"" + text + "\"");
        TemplateField f;
        f.begin = pos;
        f.end = close + 1;
        std::string body = text.substr(pos + 2, close - pos - 2);
        const size_t colon = body.find(':');
        f.name = body.substr(0, colon);
        if (!isIdentifier(f.name))
            throw InputError("'${" + body + "}' does not name a value (write ${name} or ${name:.2} or ${name:deg})");
        if (colon != std::string::npos) {
            std::string spec = body.substr(colon + 1);
            if (spec.size() >= 3 && spec.compare(spec.size() - 3, 3, "deg") == 0) {
                f.degrees = true;
                spec.resize(spec.size() - 3);
            }
            if (!spec.empty()) {
                if (spec[0] != '.' || spec.size() < 2 || spec.size() > 3 ||
                    spec.find_first_not_of("0123456789", 1) != std::string::npos)
                    throw InputError("'${" + body + "}': the format is [.N][deg], e.g. .2 or deg or .0deg");
                f.decimals = std::stoi(spec.substr(1));
            }
        }
        fields.push_back(f);
        pos = close + 1;
    }
    return fields;
}

std::string formatNumber(double value, const TemplateField& field, int defaultDecimals) {
    const int decimals = field.decimals >= 0 ? field.decimals : (field.degrees ? 1 : defaultDecimals);
    double v = field.degrees ? value / kRadPerDeg : value;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v));
    // No "-0.000": a value that rounds to zero has no sign.
    const bool negative = v < 0 && std::string(buf).find_first_not_of("0.") != std::string::npos;
    return (negative ? "\u2212" : "") + std::string(buf) + (field.degrees ? "\u00B0" : "");
}

std::string fillTemplate(const std::string& text, const std::vector<Value>& values, int defaultDecimals) {
    const auto fields = parseTemplate(text);
    std::string out;
    out.reserve(text.size());
    std::size_t copied = 0;
    for (std::size_t i = 0; i < fields.size(); ++i) {
        const Value& v = values.at(i);
        auto number = [&](double x) { return formatNumber(x, fields[i], defaultDecimals); };
        auto triple = [&](const glm::dvec3& x) {
            return "(" + number(x.x) + ", " + number(x.y) + ", " + number(x.z) + ")";
        };
        out.append(text, copied, fields[i].begin - copied);
        switch (v.type) {
            case ValueType::Scalar: out += number(v.scalar); break;
            case ValueType::Vector: out += triple(v.vector); break;
            case ValueType::Matrix: {  // rows, as a matrix is read
                const glm::dmat3 t = glm::transpose(v.matrix);
                out += "[" + triple(t[0]) + ", " + triple(t[1]) + ", " + triple(t[2]) + "]";
                break;
            }
        }
        copied = fields[i].end;
    }
    out.append(text, copied, std::string::npos);
    return out;
}

}  // namespace cgem::scene
