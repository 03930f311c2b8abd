#include "cli/progress.hpp"

#include <cstdlib>
#include <unistd.h>

namespace cgem::cli {

Progress::Progress(std::string label, long long total, std::FILE* out)
    : label_(std::move(label)), total_(total), out_(out), live_(interactive(out)),
      start_(std::chrono::steady_clock::now()), lastDraw_(start_) {}

bool Progress::interactive(std::FILE* out) {
    const char* ci = std::getenv("CI");
    if (ci && *ci && std::string(ci) != "0" && std::string(ci) != "false") return false;
    return ::isatty(::fileno(out)) == 1;
}

double Progress::elapsedSec() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(long long done) {
    if (!live_) return;
    const auto now = std::chrono::steady_clock::now();
    // Redraw at most 10 times a second, and always at the end.
    if (done < total_ && now - lastDraw_ < std::chrono::milliseconds(100)) return;
    lastDraw_ = now;
    const double elapsed = elapsedSec();
    const double fps = elapsed > 0 ? done / elapsed : 0;
    const double eta = fps > 0 ? (total_ - done) / fps : 0;
    constexpr int kWidth = 30;
    const int filled = total_ > 0 ? static_cast<int>(kWidth * done / total_) : kWidth;
    std::string bar(static_cast<size_t>(filled), '#');
    bar.resize(kWidth, '-');
    std::fprintf(out_, "\r%s [%s] %lld/%lld frames  %.1f fps  ETA %.0fs ", label_.c_str(), bar.c_str(), done, total_,
                 fps, eta);
    std::fflush(out_);
}

void Progress::finish() {
    const double elapsed = elapsedSec();
    if (live_) std::fputc('\n', out_);
    std::fprintf(out_, "%s: %lld frames in %.2f s (%.1f fps)\n", label_.c_str(), total_, elapsed,
                 elapsed > 0 ? total_ / elapsed : 0.0);
    std::fflush(out_);
}

}  // namespace cgem::cli
