#include "scene/yaml/reader.hpp"

#include "core/suggestions.hpp"
#include "scene/numbers.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace cgem::scene::yaml {

SourceLoc SceneReader::locOf(const YAML::Mark& m) const {
    if (m.is_null()) return SourceLoc{file_, 0, 0};
    return SourceLoc{file_, m.line + 1, m.column + 1};
}

void SceneReader::error(const SourceLoc& loc, const std::string& msg) {
    errors_.push_back(loc.str() + ": error: " + msg);
}

// An empty value ("fps:") has the position of the token after it, so it is
// reported once, at its key, by checkKeys/readValues; later complaints about
// the same empty node would point at the wrong line and are dropped.
void SceneReader::error(const YAML::Node& n, const std::string& msg) {
    if (n.IsNull() && emptyValuesReported_.count({n.Mark().line, n.Mark().column})) return;
    error(locOf(n), msg);
}

void SceneReader::warning(const SourceLoc& loc, const std::string& msg) {
    if (warn_) warn_(loc.str() + ": warning: " + msg);
}

bool SceneReader::reportIfEmpty(const YAML::Node& key, const YAML::Node& value, const std::string& what) {
    if (!value.IsNull()) return false;
    error(key, what + " '" + key.Scalar() + "' has no value");
    emptyValuesReported_.insert({value.Mark().line, value.Mark().column});
    return true;
}

void SceneReader::finish() {
    if (errors_.empty()) return;
    std::string all;
    std::set<std::string> seen;
    for (const auto& e : errors_)
        if (seen.insert(e).second) all += (all.empty() ? "" : "\n") + e;
    throw InputError(all);
}

// Unknown and repeated keys are errors, so a typo fails loudly.
void SceneReader::checkKeys(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& where) {
    std::set<std::string> seen;
    for (auto it = map.begin(); it != map.end(); ++it) {
        const std::string key = it->first.Scalar();
        if (!seen.insert(key).second) error(it->first, "duplicate key '" + key + "' in " + where);
        reportIfEmpty(it->first, it->second, "key");
        if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
            std::string list;
            for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
            error(it->first, "unknown key '" + key + "' in " + where + didYouMean(key, allowed) +
                                 " (expected one of: " + list + ")");
        }
    }
}

bool SceneReader::readInt(const YAML::Node& n, int& out) {
    double d;
    if (!n.IsScalar() || !parseDecimal(n.Scalar(), d) || d != std::floor(d) || std::abs(d) > 1e9) return false;
    out = static_cast<int>(d);
    return true;
}

bool SceneReader::readNumber(const YAML::Node& n, double& out) { return n.IsScalar() && parseNumber(n.Scalar(), out); }

bool SceneReader::readBool(const YAML::Node& n, bool& out, const std::string& what) {
    if (!n.IsScalar() || (n.Scalar() != "true" && n.Scalar() != "false")) {
        error(n, what + " must be true or false");
        return false;
    }
    out = n.Scalar() == "true";
    return true;
}

// YAML forbids tabs in indentation; yaml-cpp's own message for them is obscure.
void SceneReader::checkIndentation(const std::string& text) {
    std::istringstream in(text);
    int line = 0, reported = 0;
    for (std::string s; std::getline(in, s);) {
        ++line;
        const size_t first = s.find_first_not_of(" \t");
        const size_t tab = s.find('\t');
        if (tab == std::string::npos || first == std::string::npos || tab > first) continue;
        if (reported++ < 5)
            error(SourceLoc{file_, line, static_cast<int>(tab) + 1},
                  "tabs are not allowed in YAML indentation; indent with spaces");
    }
    finish();
}

}  // namespace cgem::scene::yaml
