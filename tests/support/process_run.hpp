#pragma once
// Running a command line through /bin/sh, as the tests run the cgem binary:
// a test says `cd`, redirections, `ulimit` and background jobs as a person at
// a shell would. The popen read loops and the std::system wait-status
// decoding were copied into each test that did so.
#include <string>

namespace cgem::test {

struct ShellResult {
    int code = -1;  // the exit status; -1 when killed by a signal or never started
    std::string out;  // standard output (a command wanting stderr too says 2>&1)
};

// popen: returns once the command has exited and all it started closed the
// pipe, with everything it printed.
ShellResult runShell(const std::string& command);

// std::system: the exit status (-1 as above), the output going where the
// test's goes. For commands whose output is redirected or does not matter.
int shellStatus(const std::string& command);

}  // namespace cgem::test
