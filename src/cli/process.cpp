#include "cli/process.hpp"

#include "cli/command_table.hpp"

#include "core/helper_paths.hpp"

#include <malloc.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

namespace cgem::cli {

int runProcess(const std::vector<std::string>& args, MediaCommands* media) {
    // A file-size limit (ulimit -f) makes write() fail with EFBIG, reported like
    // a full disk, instead of killing the process with nothing said.
    std::signal(SIGXFSZ, SIG_IGN);
    int code = run(args, std::cout, std::cerr, media);
    // Output that never reached its file is a failure: a full disk or a
    // closed pipe must not exit 0.
    std::cout.flush();
    errno = 0;
    const bool flushed = std::fflush(stdout) == 0;
    const int flushError = errno;
    const bool lost = !flushed || !std::cout || std::ferror(stdout) || std::fclose(stdout) != 0;
    if (lost) {
        const int why = flushError ? flushError : errno;
        std::cerr << "cgem: error: writing standard output: " << (why ? std::strerror(why) : "write failed") << "\n";
        if (code == 0) code = 1;
    }
    return code;
}

void keepFreedHeapMemory() {
    // glibc's defaults raise the mmap threshold to the largest block freed so
    // far and trim a heap whenever its free top passes twice that. A render
    // frees and allocates big blocks all the time (x264 is closed and opened
    // afresh on every keyframe-grid restart, with its frame threads), so the
    // threads' arena heaps were made and unmapped again and again: 262 heaps of
    // 64 MB in a 240-frame 720p render, each page faulted in anew. A fixed trim
    // threshold also fixes the mmap threshold (128 KiB): big blocks get their
    // own mappings, returned whole when freed, and the heaps stay. Measured on
    // the cone sweep: 1080p60 peak RSS 650-730 -> 603-618 MB, steady from run
    // to run; wall and CPU the same within the noise.
    constexpr int kTrimThreshold = 1 << 30;
    ::mallopt(M_TRIM_THRESHOLD, kTrimThreshold);
}

int execMedia(char** argv) {
    const std::vector<std::filesystem::path> tried = helperCandidates("cgem-media");
    for (const std::filesystem::path& candidate : tried) {
        if (::access(candidate.c_str(), X_OK) == 0) {
            ::execv(candidate.c_str(), argv);
            std::cerr << "cgem: error: could not start " << candidate.string() << ": " << std::strerror(errno) << "\n";
            return 1;
        }
    }
    const bool help = argv[1] && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0);
    // Help still helps without the media half: the light commands' help, and why the rest is missing.
    const int code = help ? runProcess({argv[1]}, nullptr) : 1;
    std::cerr << (help ? "cgem: note: " : "cgem: error: ") << mediaCommandsText()
              << " need cgem-media, which is not installed beside cgem";
    if (!tried.empty()) std::cerr << " " << lookedFor(tried);
    std::cerr << "\n";
    return code;
}

}  // namespace cgem::cli
