#pragma once
// The two kinds of failure the CLI distinguishes by exit code:
//   InputError   - the user's input or usage is wrong (exit 2);
//   RuntimeError - something failed while doing valid work (exit 1), e.g. a
//                  library call returned an error code.
#include <stdexcept>
#include <string>

namespace cgem {

// Where a value came from in a source file; line and column are 1-based, 0 = unknown.
struct SourceLoc {
    std::string file;
    int line = 0;
    int column = 0;

    bool known() const { return line > 0; }
    // "file:line:column", or just "file" when no position is known.
    std::string str() const;
};

class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class RuntimeError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace cgem
