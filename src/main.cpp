#include "cli/cli.hpp"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>

int main(int argc, char** argv) {
    // A file-size limit (ulimit -f) makes write() fail with EFBIG, reported like
    // a full disk, instead of killing the process with nothing said.
    std::signal(SIGXFSZ, SIG_IGN);
    std::vector<std::string> args(argv + 1, argv + argc);
    int code = cgem::cli::run(args, std::cout, std::cerr);
    // Output that never reached its file is a failure, as in coreutils'
    // close_stdout: a full disk or a closed pipe must not exit 0.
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
