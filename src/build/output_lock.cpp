#include "build/output_lock.hpp"

#include "core/error.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace cgem::build {

OutputLock::OutputLock(const std::filesystem::path& outDir, Mode mode, const std::function<void()>& onWait) {
    const std::filesystem::path file = outDir / kFileName;
    const bool exclusive = mode == Mode::Exclusive;
    // O_NOFOLLOW: a link planted under the name is refused, never created through.
    fd_ = ::open(file.c_str(), (exclusive ? O_RDWR | O_CREAT : O_RDONLY) | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd_ < 0) {
        if (!exclusive && errno == ENOENT) return;
        throw RuntimeError("build: cannot open the lock " + file.string() + ": " + std::strerror(errno));
    }
    const int how = exclusive ? LOCK_EX : LOCK_SH;
    if (::flock(fd_, how | LOCK_NB) == 0) return;
    if (errno != EWOULDBLOCK) {
        const int err = errno;
        ::close(fd_);
        throw RuntimeError("build: cannot lock " + file.string() + ": " + std::strerror(err));
    }
    if (onWait) onWait();
    while (::flock(fd_, how) != 0) {
        if (errno == EINTR) continue;
        const int err = errno;
        ::close(fd_);
        throw RuntimeError("build: cannot lock " + file.string() + ": " + std::strerror(err));
    }
}

OutputLock::~OutputLock() {
    if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

}  // namespace cgem::build
