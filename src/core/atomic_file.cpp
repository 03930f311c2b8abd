#include "core/atomic_file.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>

namespace cgem {

namespace fs = std::filesystem;

namespace {

std::string errnoText(int err) { return std::error_code(err, std::generic_category()).message(); }

}  // namespace

std::string temporaryName(const std::string& base, const std::string& tag, const std::string& extension) {
    constexpr std::size_t kNameMax = 255;
    std::string tail = tag + extension;
    if (tail.size() + 2 > kNameMax) tail = tag;  // an absurd extension: keep the name legal
    std::string head = base.substr(0, std::min(base.size(), kNameMax - 1 - tail.size()));
    return "." + head + tail;
}

std::string unpredictableTag(const char* kind) {
    std::array<std::uint8_t, 8> bytes{};
    std::size_t got = 0;
    while (got < bytes.size()) {
        const ssize_t n = ::getrandom(bytes.data() + got, bytes.size() - got, 0);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0)
            throw RuntimeError(std::string("cannot draw a random temporary name: getrandom: ") + errnoText(errno));
        got += static_cast<std::size_t>(n);
    }
    std::string tag = kind;
    char hex[3];
    for (std::uint8_t b : bytes) {
        std::snprintf(hex, sizeof hex, "%02x", b);
        tag += hex;
    }
    return tag;
}

bool isTemporaryName(const std::string& name) {
    constexpr std::size_t kHexDigits = 16;
    const std::string tag = ".tmp-";
    if (name.size() < 1 + tag.size() + kHexDigits || name[0] != '.') return false;
    for (std::size_t at = name.find(tag, 1); at != std::string::npos; at = name.find(tag, at + 1)) {
        const std::size_t hex = at + tag.size();
        if (hex + kHexDigits > name.size()) return false;
        const bool digits = std::all_of(name.begin() + static_cast<std::ptrdiff_t>(hex),
                                        name.begin() + static_cast<std::ptrdiff_t>(hex + kHexDigits),
                                        [](unsigned char c) { return std::isdigit(c) || (c >= 'a' && c <= 'f'); });
        const std::size_t after = hex + kHexDigits;
        if (digits && (after == name.size() || name[after] == '.')) return true;
    }
    return false;
}

void markTemporaryInUse(int fd) {
    while (::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EINTR) {}
}

bool isAbandonedTemporary(const fs::path& path, double minAgeSeconds) {
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0) return false;
    const bool dir = S_ISDIR(st.st_mode);
    if (!dir && !S_ISREG(st.st_mode)) return false;  // a link or FIFO under such a name was never cgem's
    const auto changed = std::chrono::seconds(st.st_mtim.tv_sec) + std::chrono::nanoseconds(st.st_mtim.tv_nsec);
    const auto now = std::chrono::system_clock::now().time_since_epoch();
    if (std::chrono::duration<double>(now - changed).count() < minAgeSeconds) return false;
    const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC | (dir ? O_DIRECTORY : 0));
    if (fd < 0) return false;
    int r = 0;
    do r = ::flock(fd, LOCK_EX | LOCK_NB);
    while (r != 0 && errno == EINTR);
    ::close(fd);
    return r == 0;
}

AtomicOutputPath::AtomicOutputPath(fs::path finalPath, SyncFunction sync, TagFunction tag)
    : final_(std::move(finalPath)), sync_(sync ? std::move(sync) : SyncFunction(::fsync)) {
    if (!tag) tag = [] { return unpredictableTag(); };
    fs::path dir = final_.parent_path();
    if (dir.empty()) dir = ".";
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw InputError("output directory does not exist: " + dir.string() + " (for " + final_.string() + ")");
    if (fs::is_directory(final_, ec)) throw InputError("output path is a directory: " + final_.string());
    // A name that is taken (by chance, or planted) is never reused: draw again.
    for (int attempt = 0; attempt < 16; ++attempt) {
        // Keep the extension last so libraries that pick a format by name still can.
        temp_ = dir / temporaryName(final_.stem().string(), tag(), final_.extension().string());
        // 0666 less the umask, as any new file the user makes.
        fd_ = ::open(temp_.c_str(), O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd_ >= 0) {
            markTemporaryInUse(fd_);
            return;
        }
        if (errno != EEXIST) break;
    }
    const int err = errno;
    const fs::path tried = temp_;
    temp_.clear();
    throw RuntimeError("cannot create a temporary file for " + final_.string() + ": " + tried.string() + ": " +
                       errnoText(err));
}

bool AtomicOutputPath::nameHoldsTheFileWritten() const {
    struct stat written {
    }, named{};
    return ::fstat(fd_, &written) == 0 && ::lstat(temp_.c_str(), &named) == 0 && named.st_dev == written.st_dev &&
           named.st_ino == written.st_ino;
}

AtomicOutputPath::~AtomicOutputPath() {
    // Remove the temporary only while its name is still the file made here
    // (after a failed rename the descriptor is closed: nothing to compare).
    if (!committed_ && !temp_.empty() && (fd_ < 0 || nameHoldsTheFileWritten())) ::unlink(temp_.c_str());
    if (fd_ >= 0) ::close(fd_);
}

void AtomicOutputPath::commit(const std::string& what) {
    if (committed_) return;
    auto failed = [&](const char* step, int err) {
        return RuntimeError("cannot write " + (what.empty() ? std::string() : what + " ") + final_.string() + ": " +
                            step + " " + temp_.string() + ": " + errnoText(err));
    };
    if (sync_(fd_) != 0 && errno != EINVAL)
        throw failed("fsync", errno);  // EINVAL: a file system that cannot sync (fine)
    // The rename goes by name: the name must still be the file written
    // through fd_, not something moved in under it since (which would land
    // under the final name in its place).
    if (!nameHoldsTheFileWritten())
        throw RuntimeError("cannot write " + (what.empty() ? std::string() : what + " ") + final_.string() + ": " +
                           temp_.string() + " was replaced by another file while it was written; nothing was moved");
    // The lock that says "in use" lives on the open file, not the
    // descriptor: a duplicate keeps it held from the checked close to the
    // rename, so a cleanup never takes the file in between.
    const int holder = ::fcntl(fd_, F_DUPFD_CLOEXEC, 0);
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) {
        const int err = errno;
        if (holder >= 0) ::close(holder);
        throw failed("close", err);
    }
    const int moved = ::rename(temp_.c_str(), final_.c_str());
    const int err = errno;
    if (holder >= 0) ::close(holder);
    if (moved != 0)
        throw RuntimeError("cannot move " + temp_.string() + " to " + final_.string() + ": " + errnoText(err));
    committed_ = true;
}

void writeFileAtomically(const fs::path& path, const unsigned char* bytes, std::size_t size, const std::string& what,
                         SyncFunction sync) {
    AtomicOutputPath out(path, std::move(sync));
    std::size_t done = 0;
    while (done < size) {
        const ssize_t n = ::write(out.fd(), bytes + done, size - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int err = n == 0 ? ENOSPC : errno;
            throw RuntimeError("cannot write " + what + " " + path.string() + ": write " + out.tempPath().string() +
                               ": " + errnoText(err));
        }
        done += static_cast<std::size_t>(n);
    }
    out.commit(what);
}

}  // namespace cgem
