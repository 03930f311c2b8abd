#include "support/process_run.hpp"

#include <cstdio>
#include <cstdlib>

#include <sys/wait.h>

namespace cgem::test {

namespace {
int exitCodeOf(int waitStatus) { return waitStatus != -1 && WIFEXITED(waitStatus) ? WEXITSTATUS(waitStatus) : -1; }
}  // namespace

ShellResult runShell(const std::string& command) {
    ShellResult r;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr) return r;
    char buf[4096];
    std::size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
    r.code = exitCodeOf(::pclose(pipe));
    return r;
}

int shellStatus(const std::string& command) { return exitCodeOf(std::system(command.c_str())); }

}  // namespace cgem::test
