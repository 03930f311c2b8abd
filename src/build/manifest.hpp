#pragma once
// out/manifest.json: every output of a build with what it is, its bytes'
// SHA-256 and the content key it was made for, so a later build can skip what
// is unchanged and CI can verify the files (`cgem build --check`).
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace cgem::build {

struct ManifestEntry {
    std::string path;  // relative to the manifest's directory, '/'-separated
    std::string scene;  // the scene file, relative to the manifest's directory ("" for none)
    std::string kind;  // "video", "figure", "captions", "sheet"
    std::string codec;  // "h264", "png", "webvtt", ...
    std::string alt;  // the scene's alt text ("" when it has none)
    int width = 0, height = 0, fps = 0;
    std::int64_t frames = 0;  // captions: how many
    double durationSec = 0;
    std::int64_t bytes = 0;
    std::string sha256;
    std::string key;  // the content key (hex SHA-256 of everything that determines the file)
    // The parts of the key by name ("scene", "command", "cgem", ...), to say
    // what changed when the key does.
    std::map<std::string, std::string> keyParts;
};

struct Manifest {
    std::vector<ManifestEntry> outputs;  // sorted by path
    const ManifestEntry* find(const std::string& path) const;
};

// An absent file is an empty manifest; a malformed one is an InputError
// naming the file (and line and column where the JSON parser says), and so
// is an entry whose path is not a relative path inside the manifest's
// folder (see whyNotAnOutputPath): a manifest is read, hashed and linked
// from, so it must never name /etc/shadow, ../x or //host/x.
Manifest readManifest(const std::filesystem::path& file);
// The same from the file's text; `where` names it in messages, `folder` is
// the manifest's directory (for the message about a path outside it).
Manifest parseManifest(const std::string& text, const std::string& where, const std::string& folder);

// Why `path` cannot name an output inside the folder ("" when it can): it
// must be relative, '/'-separated, with no empty, "." or ".." component
// and no control character.
std::string whyNotAnOutputPath(const std::string& path);

// What is at DIR/PATH, where PATH passed whyNotAnOutputPath, looking at each
// component without following links: a link anywhere on the way (a
// symlinked out/posters) or a FIFO, device or folder at the end is
// NotARegularFile, never followed or opened.
enum class OutputFileState { Missing, RegularFile, NotARegularFile };
OutputFileState outputFileState(const std::filesystem::path& dir, const std::string& path);
// The manifest's JSON text, sorted by path (what writeManifest writes).
std::string manifestText(Manifest manifest);
// Sorted by path, written through a temporary file and renamed into place.
void writeManifest(const std::filesystem::path& file, Manifest manifest);

}  // namespace cgem::build
