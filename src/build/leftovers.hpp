#pragma once
// Temporaries a killed render left in a build's output folder: a render
// removes its own on any exit it sees (an error, SIGINT, SIGTERM, the
// build's death), but nothing runs on SIGKILL or a crash. The next build
// removes them and `build --check` reports them.
#include <filesystem>
#include <string>
#include <vector>

namespace cgem::build {

// cgem's temporaries nobody is writing, in outDir and in the folder of each
// of `paths` (relative to outDir, as the manifest lists them), sorted.
std::vector<std::filesystem::path> abandonedTemporaries(const std::filesystem::path& outDir,
                                                        const std::vector<std::string>& paths);

// Removes one (a PNG sequence's is a folder). Throws RuntimeError on failure.
void removeTemporary(const std::filesystem::path& temporary);

}  // namespace cgem::build
