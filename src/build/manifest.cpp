#include "build/manifest.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <sys/stat.h>

namespace cgem::build {

namespace {

using nlohmann::json;

constexpr int kFormat = 1;  // manifest format version

nlohmann::ordered_json toJson(const ManifestEntry& e) {
    // ordered_json keeps the fields in this order: the file reads like a table.
    nlohmann::ordered_json j;
    j["path"] = e.path;
    j["scene"] = e.scene;
    j["kind"] = e.kind;
    j["codec"] = e.codec;
    if (!e.alt.empty()) j["alt"] = e.alt;
    j["width"] = e.width;
    j["height"] = e.height;
    j["fps"] = e.fps;
    j["frames"] = e.frames;
    j["duration"] = e.durationSec;
    j["bytes"] = e.bytes;
    j["sha256"] = e.sha256;
    j["key"] = e.key;
    j["key_parts"] = e.keyParts;
    return j;
}

template <class T>
T field(const json& j, const char* name, const std::string& where) {
    if (!j.contains(name)) throw InputError(where + ": missing \"" + name + "\"");
    try {
        return j.at(name).get<T>();
    } catch (const json::exception&) {
        throw InputError(where + ": \"" + name + "\" has the wrong type");
    }
}

// A whole number that fits T: a number written as 1e30 or 2.5 is refused,
// never converted (a float outside T's range is undefined behaviour).
template <class T>
T integer(const json& j, const char* name, const std::string& where) {
    if (!j.contains(name)) throw InputError(where + ": missing \"" + name + "\"");
    const json& v = j.at(name);
    if (!v.is_number_integer()) throw InputError(where + ": \"" + name + "\" is not a whole number");
    if (v.is_number_unsigned() ? v.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<T>::max())
                               : (v.get<std::int64_t>() < std::numeric_limits<T>::min() ||
                                  v.get<std::int64_t>() > std::numeric_limits<T>::max()))
        throw InputError(where + ": \"" + name + "\" is out of range");
    return static_cast<T>(v.get<std::int64_t>());
}

}  // namespace

std::string whyNotAnOutputPath(const std::string& path) {
    if (path.empty()) return "it is empty";
    if (path.front() == '/') return "it is absolute";
    for (const char ch : path)
        if (const auto c = static_cast<unsigned char>(ch); c < 0x20 || c == 0x7f) return "it holds a control character";
    std::size_t start = 0;
    for (;;) {
        const std::size_t slash = path.find('/', start);
        const std::string part = path.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
        if (part.empty()) return "it has an empty component";
        if (part == "." || part == "..") return "it has a \"" + part + "\" component";
        if (slash == std::string::npos) return "";
        start = slash + 1;
    }
}

OutputFileState outputFileState(const std::filesystem::path& dir, const std::string& path) {
    std::filesystem::path at = dir;
    std::size_t start = 0;
    for (;;) {
        const std::size_t slash = path.find('/', start);
        at /= path.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
        struct stat st {};
        if (::lstat(at.c_str(), &st) != 0) return OutputFileState::Missing;
        if (slash == std::string::npos)
            return S_ISREG(st.st_mode) ? OutputFileState::RegularFile : OutputFileState::NotARegularFile;
        if (!S_ISDIR(st.st_mode)) return OutputFileState::NotARegularFile;  // a link or a file on the way
        start = slash + 1;
    }
}

const ManifestEntry* Manifest::find(const std::string& path) const {
    for (const ManifestEntry& e : outputs)
        if (e.path == path) return &e;
    return nullptr;
}

Manifest readManifest(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) {
        if (errno == ENOENT) return {};
        throw RuntimeError("cannot read " + file.string() + ": " + std::strerror(errno));
    }
    std::stringstream text;
    text << in.rdbuf();
    return parseManifest(text.str(), file.string(), file.parent_path().string());
}

Manifest parseManifest(const std::string& text, const std::string& where, const std::string& folder) {
    Manifest m;
    json j;
    try {
        j = json::parse(text);
    } catch (const json::exception& e) {
        // A syntax error (nlohmann says "at line L, column C") or a number
        // too large for a double (out_of_range: "number overflow parsing").
        throw InputError(where + ": not a manifest (" + e.what() + ")");
    }
    if (!j.is_object() || !j.contains("outputs") || !j["outputs"].is_array())
        throw InputError(where + ": not a manifest (no \"outputs\" list)");
    if (!j.contains("format") || !j["format"].is_number_integer() || j["format"].get<std::int64_t>() != kFormat)
        throw InputError(where + ": manifest format " +
                         (j.contains("format") ? j["format"].dump() : std::string("missing")) + ", this cgem reads " +
                         std::to_string(kFormat) + " (delete it to rebuild everything)");
    std::size_t index = 0;
    for (const json& o : j["outputs"]) {
        const std::string at = where + ": outputs[" + std::to_string(index++) + "]";
        if (!o.is_object()) throw InputError(at + ": not an object");
        ManifestEntry e;
        e.path = field<std::string>(o, "path", at);
        if (const std::string why = whyNotAnOutputPath(e.path); !why.empty())
            throw InputError(at + ": \"path\": \"" + e.path + "\" is not a file inside " + folder + " (" + why +
                             "); delete the manifest to rebuild everything");
        if (m.find(e.path)) throw InputError(at + ": \"path\": \"" + e.path + "\" is listed twice");
        e.scene = field<std::string>(o, "scene", at);
        e.kind = field<std::string>(o, "kind", at);
        e.codec = field<std::string>(o, "codec", at);
        if (o.contains("alt")) e.alt = field<std::string>(o, "alt", at);
        e.width = integer<int>(o, "width", at);
        e.height = integer<int>(o, "height", at);
        e.fps = integer<int>(o, "fps", at);
        e.frames = integer<std::int64_t>(o, "frames", at);
        e.durationSec = field<double>(o, "duration", at);
        e.bytes = integer<std::int64_t>(o, "bytes", at);
        e.sha256 = field<std::string>(o, "sha256", at);
        e.key = field<std::string>(o, "key", at);
        if (o.contains("key_parts")) e.keyParts = field<std::map<std::string, std::string>>(o, "key_parts", at);
        m.outputs.push_back(std::move(e));
    }
    return m;
}

std::string manifestText(Manifest manifest) {
    std::stable_sort(manifest.outputs.begin(), manifest.outputs.end(),
                     [](const ManifestEntry& a, const ManifestEntry& b) { return a.path < b.path; });
    nlohmann::ordered_json j;
    j["format"] = kFormat;
    j["generator"] = "cgem build";
    j["outputs"] = nlohmann::ordered_json::array();
    for (const ManifestEntry& e : manifest.outputs) j["outputs"].push_back(toJson(e));
    // Names that are not UTF-8 (a scene file's, say) are written with U+FFFD
    // for each bad byte: JSON text is UTF-8, and nlohmann would throw.
    return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

void writeManifest(const std::filesystem::path& file, Manifest manifest) {
    const std::string text = manifestText(std::move(manifest));
    writeFileAtomically(file, reinterpret_cast<const unsigned char*>(text.data()), text.size(), "manifest");
}

}  // namespace cgem::build
