#include "encode/atomic_dir.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>

namespace cgem::encode {

namespace fs = std::filesystem;

namespace {

std::string errnoText(int err) { return std::error_code(err, std::generic_category()).message(); }

}  // namespace

AtomicOutputDir::AtomicOutputDir(const fs::path& finalDir, const std::string& framePattern) {
    // "out/frames/" names the directory out/frames.
    std::string text = finalDir.string();
    while (text.size() > 1 && text.back() == '/') text.pop_back();
    final_ = text;
    const std::string name = final_.filename().string();
    if (name.empty() || name == "." || name == ".." || text == "/")
        throw InputError("cannot use \"" + finalDir.string() +
                         "\" as an image sequence directory: name a new or "
                         "dedicated directory, e.g. out/frames/");

    // The pattern is PREFIX%0NdSUFFIX.
    const auto percent = framePattern.find('%');
    const auto d = framePattern.find('d', percent);
    if (percent == std::string::npos || d == std::string::npos)
        throw std::invalid_argument("AtomicOutputDir: frame pattern needs %0Nd: " + framePattern);
    prefix_ = framePattern.substr(0, percent);
    suffix_ = framePattern.substr(d + 1);
    const std::string width = framePattern.substr(percent + 1, d - percent - 1);
    digits_ = width.empty() ? 1 : static_cast<std::size_t>(std::max(1, std::stoi(width)));

    fs::path dir = final_.parent_path();
    if (dir.empty()) dir = ".";
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw InputError("output directory does not exist: " + dir.string() + " (for " + finalDir.string() + ")");
    checkReplaceable();

    // An unpredictable name, made by mkdir (which never follows a link).
    temp_ = dir / temporaryName(name, unpredictableTag(), "");
    if (::mkdir(temp_.c_str(), 0777) != 0) {
        const int err = errno;
        const fs::path tried = temp_;
        temp_.clear();
        throw RuntimeError("cannot create " + tried.string() + ": " + errnoText(err));
    }
    fd_ = ::open(temp_.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd_ < 0) {
        const int err = errno;
        ::rmdir(temp_.c_str());
        const fs::path tried = temp_;
        temp_.clear();
        throw RuntimeError("cannot open " + tried.string() + ": " + errnoText(err));
    }
    markTemporaryInUse(fd_);  // held until the destructor closes it, after the rename
}

AtomicOutputDir::~AtomicOutputDir() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_ && !temp_.empty()) {
        std::error_code ec;
        fs::remove_all(temp_, ec);
    }
}

bool AtomicOutputDir::isSequenceFile(const std::string& name) const {
    if (name.size() < prefix_.size() + suffix_.size() + digits_) return false;
    if (name.compare(0, prefix_.size(), prefix_) != 0) return false;
    if (name.compare(name.size() - suffix_.size(), suffix_.size(), suffix_) != 0) return false;
    const auto begin = name.begin() + static_cast<std::ptrdiff_t>(prefix_.size());
    const auto end = name.end() - static_cast<std::ptrdiff_t>(suffix_.size());
    return std::all_of(begin, end, [](unsigned char c) { return std::isdigit(c) != 0; });
}

void AtomicOutputDir::checkReplaceable() const {
    std::error_code ec;
    const fs::file_status st = fs::symlink_status(final_, ec);
    if (!fs::exists(st)) return;
    if (!fs::is_directory(st))
        throw InputError("image sequence output " + final_.string() + "/ exists and is not a directory");
    for (const fs::directory_entry& e : fs::directory_iterator(final_, ec)) {
        const std::string entry = e.path().filename().string();
        if (!e.is_regular_file(ec) || e.is_symlink(ec) || !isSequenceFile(entry))
            throw InputError("image sequence output " + final_.string() + "/ holds \"" + entry +
                             "\", which is not a frame of a previous sequence (" + prefix_ + std::string(digits_, 'N') +
                             suffix_ + "); refusing to replace it: choose a new directory or empty this one");
    }
    if (ec) throw RuntimeError("cannot list " + final_.string() + ": " + ec.message());
}

void AtomicOutputDir::commit() {
    if (committed_) return;
    checkReplaceable();  // again: the directory may have changed while frames were written
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(final_, ec))) {
        if (::rename(temp_.c_str(), final_.c_str()) != 0)
            throw RuntimeError("cannot move " + temp_.string() + " to " + final_.string() + ": " + errnoText(errno));
        committed_ = true;
        return;
    }
    // Swap the two directories in one step, then delete the old sequence,
    // which now sits under the temporary name.
    fs::path old = temp_;
    if (::renameat2(AT_FDCWD, temp_.c_str(), AT_FDCWD, final_.c_str(), RENAME_EXCHANGE) != 0) {
        const int err = errno;
        if (err != EINVAL && err != ENOSYS && err != ENOTSUP)
            throw RuntimeError("cannot exchange " + temp_.string() + " and " + final_.string() + ": " + errnoText(err));
        // No exchange on this file system: move the old one aside first.
        old = final_.parent_path() / ("." + final_.filename().string() + unpredictableTag(".old-"));
        if (::rename(final_.c_str(), old.c_str()) != 0)
            throw RuntimeError("cannot move " + final_.string() + " aside: " + errnoText(errno));
        if (::rename(temp_.c_str(), final_.c_str()) != 0) {
            const int moveErr = errno;
            if (::rename(old.c_str(), final_.c_str()) != 0) {
                // Leave the old sequence where it is rather than lose it.
                throw RuntimeError("cannot move " + temp_.string() + " to " + final_.string() + " (" +
                                   errnoText(moveErr) + "); the previous sequence is now in " + old.string());
            }
            throw RuntimeError("cannot move " + temp_.string() + " to " + final_.string() + ": " + errnoText(moveErr));
        }
    }
    committed_ = true;
    fs::remove_all(old, ec);  // the new sequence is in place either way
}

}  // namespace cgem::encode
