#pragma once
// Render progress on stderr: a live bar on a terminal, one summary line
// otherwise (CI logs, pipes), so logs stay readable; or, for dashboards and
// schedulers, one JSON object a line, once a second and at the end.
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace cgem::cli {

class Progress {
public:
    enum class Mode { Auto, Json };
    Progress(std::string label, long long total, std::FILE* out = stderr);
    // Json: {"frame": N, "frames": T, "fps": F, "eta_s": E, "output": FIRST, "outputs": [...]}
    // each second, and once more at the end with "done": true (the summary
    // line is not printed then).
    Progress(std::string label, long long total, Mode mode, std::vector<std::string> outputs, std::FILE* out = stderr);
    void update(long long done);
    // Prints the summary line (and ends the live bar).
    void finish();

    // A live bar only on an interactive terminal and not under CI.
    static bool interactive(std::FILE* out);

private:
    double elapsedSec() const;
    void printJson(long long done, bool finished);
    std::string label_;
    Mode mode_ = Mode::Auto;
    std::vector<std::string> outputs_;
    long long total_;
    std::FILE* out_;
    bool live_;
    std::chrono::steady_clock::time_point start_;
    std::chrono::steady_clock::time_point lastDraw_;
};

}  // namespace cgem::cli
