#pragma once
// Write-then-rename: a result appears under its final name only once it is
// complete, and a failed run never clobbers what the user already had.
#include <filesystem>
#include <functional>
#include <string>

namespace cgem {

// A hidden temporary's name beside a final one: "." + base + tag + extension,
// with base shortened so the whole stays within NAME_MAX (255 bytes): a final
// name that fits must never fail because its temporary does not.
std::string temporaryName(const std::string& base, const std::string& tag, const std::string& extension);

// ".tmp-" and 16 random hex digits: a temporary's tag nobody can guess ahead
// of time (a predictable name is one an attacker can plant a symlink under).
std::string unpredictableTag(const char* kind = ".tmp-");

// Whether a file name is one of cgem's temporaries: "." + base + ".tmp-" +
// 16 hex digits, then nothing or an extension.
bool isTemporaryName(const std::string& filename);

// Whether `path`, a temporary's name, is a regular file or directory nobody
// is writing: the writer holds flock on it while it lives, so a lock this
// call can take means the writer is gone (killed before it could remove it).
// `minAgeSeconds` since its last change guards the instant between a
// writer's open and its lock.
bool isAbandonedTemporary(const std::filesystem::path& path, double minAgeSeconds = 2.0);

// Takes the writer's flock on a temporary just made (see above). Best effort:
// a file system without locks only loses the cleanup of what a kill leaves.
void markTemporaryInUse(int fd);

// Flushes a descriptor to stable storage: fsync, or a test's stand-in.
using SyncFunction = std::function<int(int fd)>;

// Draws a temporary's tag: unpredictableTag(), or a test's stand-in that
// names the file ahead of time, to plant something under it.
using TagFunction = std::function<std::string()>;

class AtomicOutputPath {
public:
    // Creates a new, empty temporary file in the same directory as finalPath
    // (so the rename cannot cross file systems), under an unpredictable name,
    // with O_EXCL | O_NOFOLLOW: it is always a file this process made, never
    // one planted there or a link to one. Throws InputError when the
    // directory does not exist or finalPath is a directory, RuntimeError when
    // the file cannot be made. A name already taken is never opened: the
    // tag is drawn again (16 times at most) from `tag` (default
    // unpredictableTag()).
    explicit AtomicOutputPath(std::filesystem::path finalPath, SyncFunction sync = {}, TagFunction tag = {});
    ~AtomicOutputPath();  // closes and removes the temporary unless commit() ran
    AtomicOutputPath(const AtomicOutputPath&) = delete;
    AtomicOutputPath& operator=(const AtomicOutputPath&) = delete;

    const std::filesystem::path& tempPath() const { return temp_; }
    const std::filesystem::path& finalPath() const { return final_; }
    // The temporary, open for reading and writing: write through this, never
    // by opening tempPath() again.
    int fd() const { return fd_; }

    // Syncs the file to disk (a crash after the rename must not leave an
    // empty or partial file under the final name), closes it (checked) and
    // renames it onto the final name. Throws RuntimeError on failure, leaving
    // the final name as it was; `what` names the file in that message
    // ("still": "cannot write still out/a.png: ...").
    void commit(const std::string& what = {});

private:
    // Whether the temporary's name is still the file fd_ has open (not one
    // moved in under it since).
    bool nameHoldsTheFileWritten() const;

    std::filesystem::path final_;
    std::filesystem::path temp_;
    SyncFunction sync_;
    int fd_ = -1;
    bool committed_ = false;
};

// Writes `bytes` to `path` atomically: a temporary beside it, every write(2)
// checked (a full disk is an error, never a short file), fsync, close checked,
// then rename. On any failure the temporary is removed and `path` is untouched.
// `what` names the file in messages ("still", "manifest"); `sync` replaces
// fsync in tests.
void writeFileAtomically(const std::filesystem::path& path, const unsigned char* bytes, std::size_t size,
                         const std::string& what, SyncFunction sync = {});

}  // namespace cgem
