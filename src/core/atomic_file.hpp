#pragma once
// Write-then-rename: a result appears under its final name only once it is
// complete, and a failed run never clobbers what the user already had.
#include <filesystem>
#include <string>

namespace cgem {

// A hidden temporary's name beside a final one: "." + base + tag + extension,
// with base shortened so the whole stays within NAME_MAX (255 bytes): a final
// name that fits must never fail because its temporary does not.
std::string temporaryName(const std::string& base, const std::string& tag, const std::string& extension);

class AtomicOutputPath {
public:
    // Chooses a unique temporary name in the same directory as finalPath (so
    // the rename cannot cross file systems). Throws InputError when the
    // directory does not exist.
    explicit AtomicOutputPath(std::filesystem::path finalPath);
    ~AtomicOutputPath();  // removes the temporary file unless commit() ran
    AtomicOutputPath(const AtomicOutputPath&) = delete;
    AtomicOutputPath& operator=(const AtomicOutputPath&) = delete;

    const std::filesystem::path& tempPath() const { return temp_; }
    const std::filesystem::path& finalPath() const { return final_; }

    // Renames the temporary file onto the final name. Throws RuntimeError on failure.
    void commit();

private:
    std::filesystem::path final_;
    std::filesystem::path temp_;
    bool committed_ = false;
};

// Writes `bytes` to `path` atomically: a temporary beside it, every write(2)
// checked (a full disk is an error, never a short file), fsync, close checked,
// then rename. On any failure the temporary is removed and `path` is untouched.
// `what` names the file in messages ("still", "manifest").
void writeFileAtomically(const std::filesystem::path& path, const unsigned char* bytes, std::size_t size,
                         const std::string& what);

}  // namespace cgem
