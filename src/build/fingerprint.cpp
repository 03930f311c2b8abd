#include "build/fingerprint.hpp"

#include "build/sha256.hpp"

#include <link.h>

#include <algorithm>
#include <system_error>

namespace cgem::build {

namespace fs = std::filesystem;

std::string loadedLibrariesFingerprint() {
    std::vector<std::string> names;
    dl_iterate_phdr(
        [](dl_phdr_info* info, std::size_t, void* out) {
            if (info->dlpi_name && *info->dlpi_name)
                static_cast<std::vector<std::string>*>(out)->push_back(info->dlpi_name);
            return 0;
        },
        &names);
    std::vector<std::string> described;
    for (const std::string& name : names) {
        std::error_code ec;
        const fs::path real = fs::canonical(name, ec);
        if (ec) continue;  // the vDSO and the like have no file
        const auto size = fs::file_size(real, ec);
        described.push_back(real.filename().string() + " " + (ec ? std::string("?") : std::to_string(size)));
    }
    std::sort(described.begin(), described.end());
    Sha256 h;
    for (const std::string& d : described) h.addField(d);
    return h.hex();
}

std::string filesFingerprint(const std::vector<fs::path>& files) {
    Sha256 h;
    for (const fs::path& f : files) {
        std::error_code ec;
        h.addField(f.filename().string());
        h.addField(fs::exists(f, ec) ? sha256OfFile(f) : std::string("missing"));
    }
    return h.hex();
}

}  // namespace cgem::build
