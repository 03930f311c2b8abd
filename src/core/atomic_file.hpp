#pragma once
// Write-then-rename: a result appears under its final name only once it is
// complete, and a failed run never clobbers what the user already had.
#include <filesystem>
#include <string>

namespace cgem {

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

}  // namespace cgem
