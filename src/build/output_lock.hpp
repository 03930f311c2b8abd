#pragma once
// One cgem build at a time into an output folder: two builds into one --out
// each read the manifest, render, and write it back, so without a lock the
// last writer wins (other scenes' entries lost) and a manifest can record
// one build's size with the other's file. The lock is flock(2) on a hidden
// file in the folder, held for the whole build; `build --check` takes it
// shared, so it never reads a manifest a build is halfway through.
#include <filesystem>
#include <functional>

namespace cgem::build {

class OutputLock {
public:
    enum class Mode { Exclusive, Shared };
    // Waits for the lock, calling onWait once first when another process
    // holds it. A folder that has no lock file yet is not locked in Shared
    // mode (no build ever ran there). Throws RuntimeError naming the file
    // when it cannot be made or locked.
    OutputLock(const std::filesystem::path& outDir, Mode mode, const std::function<void()>& onWait);
    ~OutputLock();
    OutputLock(const OutputLock&) = delete;
    OutputLock& operator=(const OutputLock&) = delete;

    static constexpr const char* kFileName = ".cgem-build.lock";

private:
    int fd_ = -1;
};

}  // namespace cgem::build
