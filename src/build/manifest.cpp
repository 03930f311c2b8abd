#include "build/manifest.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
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

}  // namespace

std::string whyNotAnOutputPath(const std::string& path) {
    if (path.empty()) return "it is empty";
    if (path.front() == '/') return "it is absolute";
    for (const unsigned char c : path)
        if (c < 0x20 || c == 0x7f) return "it holds a control character";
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
        if (slash == std::string::npos) return S_ISREG(st.st_mode) ? OutputFileState::RegularFile : OutputFileState::NotARegularFile;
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
    Manifest m;
    std::ifstream in(file);
    if (!in) {
        if (errno == ENOENT) return m;
        throw RuntimeError("cannot read " + file.string() + ": " + std::strerror(errno));
    }
    std::stringstream text;
    text << in.rdbuf();
    json j;
    try {
        j = json::parse(text.str());
    } catch (const json::parse_error& e) {
        // nlohmann says "at line L, column C" in its message.
        throw InputError(file.string() + ": not a manifest (" + e.what() + ")");
    }
    const std::string where = file.string();
    if (!j.is_object() || !j.contains("outputs") || !j["outputs"].is_array())
        throw InputError(where + ": not a manifest (no \"outputs\" list)");
    if (j.value("format", 0) != kFormat)
        throw InputError(where + ": manifest format " + std::to_string(j.value("format", 0)) + ", this cgem reads " +
                         std::to_string(kFormat) + " (delete it to rebuild everything)");
    std::size_t index = 0;
    for (const json& o : j["outputs"]) {
        const std::string at = where + ": outputs[" + std::to_string(index++) + "]";
        ManifestEntry e;
        e.path = field<std::string>(o, "path", at);
        if (const std::string why = whyNotAnOutputPath(e.path); !why.empty())
            throw InputError(at + ": \"path\": \"" + e.path + "\" is not a file inside " +
                             file.parent_path().string() + " (" + why + "); delete the manifest to rebuild everything");
        e.scene = field<std::string>(o, "scene", at);
        e.kind = field<std::string>(o, "kind", at);
        e.codec = field<std::string>(o, "codec", at);
        if (o.contains("alt")) e.alt = field<std::string>(o, "alt", at);
        e.width = field<int>(o, "width", at);
        e.height = field<int>(o, "height", at);
        e.fps = field<int>(o, "fps", at);
        e.frames = field<std::int64_t>(o, "frames", at);
        e.durationSec = field<double>(o, "duration", at);
        e.bytes = field<std::int64_t>(o, "bytes", at);
        e.sha256 = field<std::string>(o, "sha256", at);
        e.key = field<std::string>(o, "key", at);
        if (o.contains("key_parts")) e.keyParts = field<std::map<std::string, std::string>>(o, "key_parts", at);
        m.outputs.push_back(std::move(e));
    }
    return m;
}

void writeManifest(const std::filesystem::path& file, Manifest manifest) {
    std::sort(manifest.outputs.begin(), manifest.outputs.end(),
              [](const ManifestEntry& a, const ManifestEntry& b) { return a.path < b.path; });
    nlohmann::ordered_json j;
    j["format"] = kFormat;
    j["generator"] = "cgem build";
    j["outputs"] = nlohmann::ordered_json::array();
    for (const ManifestEntry& e : manifest.outputs) j["outputs"].push_back(toJson(e));
    const std::string text = j.dump(2) + "\n";
    writeFileAtomically(file, reinterpret_cast<const unsigned char*>(text.data()), text.size(), "manifest");
}

}  // namespace cgem::build
