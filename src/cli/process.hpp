#pragma once
// main() for both binaries: runs the command line and makes output that never
// reached standard output a failure, as coreutils' close_stdout does.
#include "cli/cli.hpp"

#include <string>
#include <vector>

namespace cgem::cli {

int runProcess(const std::vector<std::string>& args, MediaCommands* media);

// Makes glibc keep the heap memory a render frees instead of handing it back
// to the system at once. Called first in cgem-media's main(); see process.cpp.
void keepFreedHeapMemory();

// Replaces this process with cgem-media (beside this binary, or in
// ../libexec/cgem/), given the same command line. Returns only on failure,
// with the exit code after saying why.
int execMedia(char** argv);

}  // namespace cgem::cli
