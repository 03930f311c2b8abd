#pragma once
// Stopping work on request, one way in every layer: work asks its StopToken
// between steps (a shape, a label, a packet, a frame) and, when a stop was
// asked for, throws Cancelled, which says which signal asked. The renderer,
// the encoders and the commands share these two types; a front end makes the
// token (from the signal flag a handler sets, or a test's question).
#include <atomic>
#include <functional>
#include <stdexcept>
#include <string>

namespace cgem {

struct Cancelled : std::runtime_error {
    // `signal`: the signal that asked (SIGINT, SIGTERM), or 0 for none (a
    // test's or a caller's own request).
    explicit Cancelled(int by)
        : std::runtime_error(by != 0 ? "stopped by signal " + std::to_string(by) : "stopped on request"), signal(by) {}
    int signal;
};

class StopToken {
public:
    StopToken() = default;  // never asks
    // `question` says what asks for a stop: nonzero (a signal number, or
    // true) to stop, 0 to go on.
    explicit StopToken(std::function<int()> question) : question_(std::move(question)) {}
    // A handler's flag: the signal it stored, 0 while none arrived. The flag
    // must outlive the token.
    static StopToken onFlag(const std::atomic<int>& flag) {
        return StopToken([&flag] { return flag.load(std::memory_order_relaxed); });
    }

    // Whether anything can ask (a step that costs something only to be
    // able to stop, like finishing GL mid-frame, is skipped otherwise).
    bool canAsk() const { return static_cast<bool>(question_); }
    // 0 while going on; else what asked (a signal number, or 1).
    int asked() const { return question_ ? question_() : 0; }
    void throwIfAsked() const {
        if (const int what = asked()) throw Cancelled(what == 1 ? 0 : what);
    }

private:
    std::function<int()> question_;
};

}  // namespace cgem
