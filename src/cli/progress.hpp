#pragma once
// Render progress on stderr: a live bar on a terminal, one summary line
// otherwise (CI logs, pipes), so logs stay readable.
#include <chrono>
#include <cstdio>
#include <string>

namespace cgem::cli {

class Progress {
public:
    Progress(std::string label, long long total, std::FILE* out = stderr);
    void update(long long done);
    // Prints the summary line (and ends the live bar).
    void finish();

    // A live bar only on an interactive terminal and not under CI.
    static bool interactive(std::FILE* out);

private:
    double elapsedSec() const;
    std::string label_;
    long long total_;
    std::FILE* out_;
    bool live_;
    std::chrono::steady_clock::time_point start_;
    std::chrono::steady_clock::time_point lastDraw_;
};

}  // namespace cgem::cli
