#include "core/atomic_file.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <system_error>
#include <unistd.h>

namespace cgem {

namespace fs = std::filesystem;

std::string temporaryName(const std::string& base, const std::string& tag, const std::string& extension) {
    constexpr std::size_t kNameMax = 255;
    std::string tail = tag + extension;
    if (tail.size() + 2 > kNameMax) tail = tag;  // an absurd extension: keep the name legal
    std::string head = base.substr(0, std::min(base.size(), kNameMax - 1 - tail.size()));
    return "." + head + tail;
}

AtomicOutputPath::AtomicOutputPath(fs::path finalPath) : final_(std::move(finalPath)) {
    fs::path dir = final_.parent_path();
    if (dir.empty()) dir = ".";
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw InputError("output directory does not exist: " + dir.string() + " (for " + final_.string() + ")");
    if (fs::is_directory(final_, ec))
        throw InputError("output path is a directory: " + final_.string());
    static std::atomic<unsigned> counter{0};
    // Keep the extension last so libraries that pick a format by name still can.
    const std::string tag = ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    temp_ = dir / temporaryName(final_.stem().string(), tag, final_.extension().string());
}

AtomicOutputPath::~AtomicOutputPath() {
    if (!committed_) {
        std::error_code ec;
        fs::remove(temp_, ec);
    }
}

void AtomicOutputPath::commit() {
    std::error_code ec;
    fs::rename(temp_, final_, ec);
    if (ec) throw RuntimeError("cannot move " + temp_.string() + " to " + final_.string() + ": " + ec.message());
    committed_ = true;
}

}  // namespace cgem
