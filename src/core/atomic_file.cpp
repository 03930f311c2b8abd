#include "core/atomic_file.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <system_error>
#include <fcntl.h>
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

void writeFileAtomically(const fs::path& path, const unsigned char* bytes, std::size_t size, const std::string& what) {
    AtomicOutputPath out(path);
    const std::string temp = out.tempPath().string();
    auto failed = [&](const char* step) {
        return RuntimeError("cannot write " + what + " " + path.string() + ": " + step + " " + temp + ": " +
                            std::strerror(errno));
    };
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) throw failed("open");
    std::size_t done = 0;
    while (done < size) {
        const ssize_t n = ::write(fd, bytes + done, size - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            if (n == 0) errno = ENOSPC;
            const RuntimeError error = failed("write");
            ::close(fd);
            throw error;
        }
        done += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0 && errno != EINVAL) {  // EINVAL: a file system that cannot sync (fine)
        const RuntimeError error = failed("fsync");
        ::close(fd);
        throw error;
    }
    if (::close(fd) != 0) throw failed("close");
    out.commit();
}

}  // namespace cgem
