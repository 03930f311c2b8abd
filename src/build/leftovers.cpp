#include "build/leftovers.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"

#include <set>

namespace cgem::build {

namespace fs = std::filesystem;

std::vector<fs::path> abandonedTemporaries(const fs::path& outDir, const std::vector<std::string>& paths) {
    std::set<fs::path> dirs = {outDir};
    for (const std::string& p : paths) dirs.insert((outDir / p).parent_path());
    std::set<fs::path> found;
    for (const fs::path& dir : dirs) {
        std::error_code ec;
        // Not following a link: a folder of the output that is a link is refused elsewhere.
        if (!fs::is_directory(fs::symlink_status(dir, ec))) continue;
        for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
            if (isTemporaryName(e.path().filename().string()) && isAbandonedTemporary(e.path())) found.insert(e.path());
    }
    return {found.begin(), found.end()};
}

void removeTemporary(const fs::path& temporary) {
    std::error_code ec;
    if (fs::is_directory(fs::symlink_status(temporary, ec)))
        fs::remove_all(temporary, ec);
    else
        fs::remove(temporary, ec);
    if (ec) throw RuntimeError("build: cannot remove " + temporary.string() + ": " + ec.message());
}

}  // namespace cgem::build
