#pragma once
// Where cgem's helper files live: beside the running binary (a build tree), or
// in ../libexec/cgem/ from it (an installed tree: bin/cgem, libexec/cgem/).
#include <filesystem>
#include <string>
#include <vector>

namespace cgem {

// The places to look for helper `name`, in order; empty when the running
// binary's own path cannot be read.
std::vector<std::filesystem::path> helperCandidates(const std::string& name);

// "(looked for A, B)" for an error message.
std::string lookedFor(const std::vector<std::filesystem::path>& tried);

}  // namespace cgem
