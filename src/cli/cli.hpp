#pragma once
// The cgem command line. run() is main() minus the process: it takes the
// arguments and streams, and returns the exit code (0 ok, 1 runtime failure,
// 2 bad usage or bad input), so tests can drive it in-process.
#include <iosfwd>
#include <string>
#include <vector>

namespace cgem::cli {

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace cgem::cli
