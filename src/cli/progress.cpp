#include "cli/progress.hpp"

#include "app/value_text.hpp"

#include <cstdlib>
#include <unistd.h>

namespace cgem::cli {

namespace {

// A count of frames for a rate: exact as a double (far below 2^53).
double frames(long long count) { return static_cast<double>(count); }

}  // namespace

Progress::Progress(std::string label, long long total, std::FILE* out)
    : label_(std::move(label)),
      total_(total),
      out_(out),
      live_(interactive(out)),
      start_(std::chrono::steady_clock::now()),
      lastDraw_(start_) {}

Progress::Progress(std::string label, long long total, Mode mode, std::vector<std::string> outputs, std::FILE* out)
    : Progress(std::move(label), total, out) {
    mode_ = mode;
    outputs_ = std::move(outputs);
    if (mode_ == Mode::Json) live_ = false;
}

void Progress::printJson(long long done, bool finished) {
    const double elapsed = elapsedSec();
    const double fps = elapsed > 0 ? frames(done) / elapsed : 0;
    const double eta = fps > 0 ? frames(total_ - done) / fps : 0;
    std::string line = "{\"frame\": " + std::to_string(done) + ", \"frames\": " + std::to_string(total_);
    char numbers[96];
    std::snprintf(numbers, sizeof numbers, ", \"fps\": %.2f, \"eta_s\": %.2f, \"elapsed_s\": %.2f", fps, eta, elapsed);
    line += numbers;
    line +=
        ", \"output\": " + app::jsonString(outputs_.empty() ? std::string() : outputs_.front()) + ", \"outputs\": [";
    for (std::size_t i = 0; i < outputs_.size(); ++i) line += (i ? ", " : "") + app::jsonString(outputs_[i]);
    line += "]";
    if (finished) line += ", \"done\": true";
    line += "}\n";
    std::fputs(line.c_str(), out_);
    std::fflush(out_);
}

bool Progress::interactive(std::FILE* out) {
    const char* ci = std::getenv("CI");
    if (ci && *ci && std::string(ci) != "0" && std::string(ci) != "false") return false;
    return ::isatty(::fileno(out)) == 1;
}

double Progress::elapsedSec() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(long long done) {
    const auto now = std::chrono::steady_clock::now();
    if (mode_ == Mode::Json) {
        // Once a second; the last line comes from finish().
        if (now - lastDraw_ >= std::chrono::seconds(1) && done < total_) {
            lastDraw_ = now;
            printJson(done, false);
        }
        return;
    }
    if (!live_) return;
    // Redraw at most 10 times a second, and always at the end.
    if (done < total_ && now - lastDraw_ < std::chrono::milliseconds(100)) return;
    lastDraw_ = now;
    const double elapsed = elapsedSec();
    const double fps = elapsed > 0 ? frames(done) / elapsed : 0;
    const double eta = fps > 0 ? frames(total_ - done) / fps : 0;
    constexpr int kWidth = 30;
    const int filled = total_ > 0 ? static_cast<int>(kWidth * done / total_) : kWidth;
    std::string bar(static_cast<size_t>(filled), '#');
    bar.resize(kWidth, '-');
    std::fprintf(out_, "\r%s [%s] %lld/%lld frames  %.1f fps  ETA %.0fs ", label_.c_str(), bar.c_str(), done, total_,
                 fps, eta);
    std::fflush(out_);
}

void Progress::finish() {
    if (mode_ == Mode::Json) {
        printJson(total_, true);
        return;
    }
    const double elapsed = elapsedSec();
    if (live_) std::fputc('\n', out_);
    std::fprintf(out_, "%s: %lld frames in %.2f s (%.1f fps)\n", label_.c_str(), total_, elapsed,
                 elapsed > 0 ? frames(total_) / elapsed : 0.0);
    std::fflush(out_);
}

}  // namespace cgem::cli
