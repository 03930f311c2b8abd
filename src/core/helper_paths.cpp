#include "core/helper_paths.hpp"

namespace cgem {

std::vector<std::filesystem::path> helperCandidates(const std::string& name) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (ec) return {};
    return {self.parent_path() / name, self.parent_path().parent_path() / "libexec" / "cgem" / name};
}

std::string lookedFor(const std::vector<std::filesystem::path>& tried) {
    std::string text;
    for (const auto& p : tried) text += (text.empty() ? "(looked for " : ", ") + p.string();
    return text.empty() ? text : text + ")";
}

}  // namespace cgem
