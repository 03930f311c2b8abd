#pragma once
// Write-then-rename for a directory of files (an image sequence): the files
// are written into a hidden temporary directory beside the final one, which
// replaces the final directory in one rename when complete. A failed or
// abandoned run leaves the final directory as it was.
//
// An existing final directory is replaced only when it is empty or holds
// nothing but files of the same sequence (a previous render), so frames of a
// longer earlier render never linger and nothing else is ever deleted; any
// other content is an InputError.
#include <filesystem>
#include <string>

namespace cgem::encode {

class AtomicOutputDir {
public:
    // framePattern is the sequence's av_get_frame_filename pattern
    // ("frame_%05d.png"): names it can produce count as a previous render.
    AtomicOutputDir(const std::filesystem::path& finalDir, const std::string& framePattern);
    ~AtomicOutputDir();  // removes the temporary directory unless commit() ran
    AtomicOutputDir(const AtomicOutputDir&) = delete;
    AtomicOutputDir& operator=(const AtomicOutputDir&) = delete;

    const std::filesystem::path& tempPath() const { return temp_; }
    const std::filesystem::path& finalPath() const { return final_; }
    // The temporary directory, open (O_DIRECTORY | O_NOFOLLOW) since it was
    // made: frames are created in it through this descriptor (openat), so a
    // directory swapped in under its name cannot receive them.
    int fd() const { return fd_; }

    // Puts the temporary directory in the final one's place (an atomic
    // exchange where the file system has one) and deletes the old sequence.
    void commit();

    // Whether name is one the pattern produces ("frame_00012.png").
    bool isSequenceFile(const std::string& name) const;

private:
    // Throws InputError unless final_ is absent, or a directory holding only sequence files.
    void checkReplaceable() const;

    std::filesystem::path final_;
    std::filesystem::path temp_;
    std::string prefix_, suffix_;
    std::size_t digits_ = 1;  // at least 1
    int fd_ = -1;
    bool committed_ = false;
};

}  // namespace cgem::encode
