#pragma once
// Where a render's time goes, stage by stage, for `cgem render --timings` and
// scripts/bench.sh. Off unless asked for: every user holds a pointer that is
// null when nobody measures, so the hot path pays one branch.
#include <array>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>

namespace cgem {

enum class Stage : std::size_t {
    Evaluate,  // scene evaluation and label placement
    Tessellate,  // shapes into triangles, the frame's vertex upload
    Draw,  // GL drawing, finished
    AntiAlias,  // the multisample resolve, or FXAA
    Readback,  // glReadPixels (the frame is drawn upside down: no row flip)
    Overlay,  // labels, screen text and matrices composited on the CPU
    Convert,  // RGBA to the codec's pixel format (swscale)
    Encode,  // the codec and the muxer
    Count
};

inline const char* stageName(Stage s) {
    static constexpr const char* kNames[] = {"evaluate", "tessellate", "draw",    "antialias",
                                             "readback", "overlay",    "convert", "encode"};
    return kNames[static_cast<std::size_t>(s)];
}

// Stages run on different threads (evaluation and drawing on one, colour
// conversion and encoding on the encoder's), so the totals are atomics.
class StageTimes {
public:
    void add(Stage s, std::chrono::steady_clock::duration d) {
        ns_[static_cast<std::size_t>(s)].fetch_add(std::chrono::duration_cast<std::chrono::nanoseconds>(d).count(),
                                                   std::memory_order_relaxed);
    }
    double seconds(Stage s) const { return 1e-9 * static_cast<double>(ns_[static_cast<std::size_t>(s)].load()); }

private:
    std::array<std::atomic<std::int64_t>, static_cast<std::size_t>(Stage::Count)> ns_{};
};

// Adds the time from construction to destruction to a stage; nothing when
// times is null.
class StageClock {
public:
    StageClock(StageTimes* times, Stage stage) : times_(times), stage_(stage) {
        if (times_) start_ = std::chrono::steady_clock::now();
    }
    ~StageClock() {
        if (times_) times_->add(stage_, std::chrono::steady_clock::now() - start_);
    }
    StageClock(const StageClock&) = delete;
    StageClock& operator=(const StageClock&) = delete;

private:
    StageTimes* times_;
    Stage stage_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace cgem
