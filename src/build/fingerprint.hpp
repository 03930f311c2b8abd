#pragma once
// What besides a scene determines a build's output bytes: the program itself
// and every shared library it runs with (codecs, Mesa, libm...), and the
// files it reads (fonts). Each as a SHA-256, for content keys that hold in a
// fresh CI checkout with a restored cache: contents, never mtimes.
#include <filesystem>
#include <string>
#include <vector>

namespace cgem::build {

// Every shared library this process has loaded, by file name (after
// symlinks, so libx264.so.164 and its version) and size; sorted, so the load
// order does not matter.
std::string loadedLibrariesFingerprint();

// The files' contents, in the order given; a missing file counts as such.
std::string filesFingerprint(const std::vector<std::filesystem::path>& files);

}  // namespace cgem::build
