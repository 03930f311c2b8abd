#include "encode/encode_pipeline.hpp"
#include "core/error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace cgem::encode {
namespace {

// A sink that remembers the first pixel of every frame it is given, and can
// be slow, fail at a frame, wait for a gate the test opens, or count
// finish() calls.
struct Log {
    std::vector<int> firstPixels;  // read once the writing thread has ended
    std::atomic<int> written{0};  // readable while it runs
    std::atomic<int> completed{0};
    std::atomic<int> finished{0};  // committed
};

class RecordingSink final : public FrameSink {
public:
    RecordingSink(Log& log, int failAt = -1, std::chrono::milliseconds delay = {},
                  const std::atomic<bool>* gate = nullptr)
        : log_(log), failAt_(failAt), delay_(delay), gate_(gate) {}
    void write(const ImageRGBA8& frame) override {
        while (gate_ && !*gate_) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        std::this_thread::sleep_for(delay_);
        if (written_ == failAt_) throw RuntimeError("disk full at frame " + std::to_string(written_));
        log_.firstPixels.push_back(frame.at(0, 0).r);
        ++log_.written;
        ++written_;
    }
    void complete() override { ++log_.completed; }
    void commit() override {
        if (log_.completed.load() == 0) throw RuntimeError("commit() before complete()");
        ++log_.finished;
    }
    std::int64_t framesWritten() const override { return written_; }

private:
    Log& log_;
    int failAt_;
    std::chrono::milliseconds delay_;
    const std::atomic<bool>* gate_;  // writes wait while it is false
    int written_ = 0;
};

// A sink whose writes wait until the test opens the gate.
std::unique_ptr<FrameSink> gatedSink(Log& log, const std::atomic<bool>& open) {
    return std::make_unique<RecordingSink>(log, -1, std::chrono::milliseconds{}, &open);
}

std::vector<std::unique_ptr<FrameSink>> sinks(Log& log, int failAt = -1, std::chrono::milliseconds delay = {}) {
    std::vector<std::unique_ptr<FrameSink>> v;
    v.push_back(std::make_unique<RecordingSink>(log, failAt, delay));
    return v;
}

void drawFrame(ImageRGBA8& image, int value) {
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) image.set(x, y, {static_cast<std::uint8_t>(value), 0, 0, 255});
}

TEST(EncodePipeline, FramesReachEverySinkInOrderWithRepeats) {
    Log a, b;
    auto both = sinks(a, -1, std::chrono::milliseconds(1));  // slow: drawing runs ahead and must wait for buffers
    both.push_back(std::make_unique<RecordingSink>(b));
    EncodePipeline pipeline(std::move(both), 8, 4, 3);
    std::vector<int> expected;
    for (int i = 0; i < 40; ++i) {
        if (i % 5 == 4) {  // a held frame: sent again, not drawn
            pipeline.repeat();
            expected.push_back(expected.back());
        } else {
            ImageRGBA8& image = pipeline.nextBuffer();
            drawFrame(image, i);
            pipeline.submit();
            expected.push_back(i);
        }
        EXPECT_LE(pipeline.buffersInUse(), 3u);
    }
    pipeline.finish();
    EXPECT_EQ(a.firstPixels, expected);
    EXPECT_EQ(b.firstPixels, expected);
    EXPECT_EQ(a.finished.load(), 1);
    EXPECT_EQ(b.finished.load(), 1);
}

TEST(EncodePipeline, ABufferIsNotLentWhileItsFrameWaits) {
    // Two buffers, a slow sink: if drawing reused a queued buffer, a later
    // frame's pixels would be written in an earlier frame's place.
    Log log;
    EncodePipeline pipeline(sinks(log, -1, std::chrono::milliseconds(2)), 4, 4, 2);
    std::vector<int> expected;
    for (int i = 0; i < 20; ++i) {
        drawFrame(pipeline.nextBuffer(), 10 + i);
        pipeline.submit();
        pipeline.repeat();  // keeps the last buffer busy twice over
        expected.insert(expected.end(), {10 + i, 10 + i});
    }
    pipeline.finish();
    EXPECT_EQ(log.firstPixels, expected);
}

TEST(EncodePipeline, AnOutputsErrorReachesTheDrawingSideAndNothingIsFinished) {
    Log log;
    EncodePipeline pipeline(sinks(log, 3), 4, 4, 2);
    bool thrown = false;
    try {
        for (int i = 0; i < 100; ++i) {
            drawFrame(pipeline.nextBuffer(), i);
            pipeline.submit();
        }
        pipeline.finish();
    } catch (const RuntimeError& e) {
        thrown = true;
        EXPECT_NE(std::string(e.what()).find("disk full at frame 3"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(thrown);
    EXPECT_EQ(log.firstPixels, (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(log.finished.load(), 0);
}

TEST(EncodePipeline, AbandonedWithoutFinishTheSinksAreNotFinished) {
    Log log;
    {
        EncodePipeline pipeline(sinks(log, -1, std::chrono::milliseconds(1)), 4, 4, 3);
        for (int i = 0; i < 5; ++i) {
            drawFrame(pipeline.nextBuffer(), i);
            pipeline.submit();
        }
    }  // e.g. a stop request: the destructor ends the thread
    EXPECT_EQ(log.finished.load(), 0);
    EXPECT_LE(log.firstPixels.size(), 5u);
}

TEST(EncodePipeline, DrawingRunsAheadByAtMostTheBuffersAndTheyAreMadeOnlyWhenNeeded) {
    Log log;
    std::atomic<bool> open{false};
    std::vector<std::unique_ptr<FrameSink>> gated;
    gated.push_back(gatedSink(log, open));
    EncodePipeline pipeline(std::move(gated), 4, 4, 6);
    EXPECT_EQ(pipeline.buffersMade(), 2u);  // nothing drawn yet: no more than the minimum
    // The sink takes nothing: five frames wait, the sixth buffer is being drawn.
    for (int i = 0; i < 5; ++i) {
        drawFrame(pipeline.nextBuffer(), 20 + i);
        pipeline.submit();
        EXPECT_EQ(pipeline.buffersMade(), std::max<std::size_t>(2, static_cast<std::size_t>(i) + 1));
    }
    drawFrame(pipeline.nextBuffer(), 25);
    EXPECT_EQ(pipeline.buffersMade(), 6u);
    EXPECT_EQ(pipeline.buffersInUse(), 6u);
    pipeline.submit();
    open = true;  // the next frame waits for a buffer to come back, and none is added
    for (int i = 6; i < 30; ++i) {
        drawFrame(pipeline.nextBuffer(), 20 + i);
        pipeline.submit();
        EXPECT_LE(pipeline.buffersMade(), 6u);
    }
    pipeline.finish();
    std::vector<int> expected;
    for (int i = 0; i < 30; ++i) expected.push_back(20 + i);
    EXPECT_EQ(log.firstPixels, expected);
}

TEST(EncodePipeline, EachOutputEncodesOnItsOwnThread) {
    // The first output takes nothing until the gate opens; the second must
    // not wait for it (a codec that encodes inside its send call, like
    // libvpx, would otherwise hold up every other output).
    Log gatedLog, freeLog;
    std::atomic<bool> open{false};
    std::vector<std::unique_ptr<FrameSink>> two;
    two.push_back(gatedSink(gatedLog, open));
    two.push_back(std::make_unique<RecordingSink>(freeLog));
    std::vector<std::size_t> started;
    std::mutex startedMutex;
    EncodePipeline pipeline(std::move(two), 4, 4, 8, [&](std::size_t k) {
        std::lock_guard lock(startedMutex);
        started.push_back(k);
    });
    for (int i = 0; i < 5; ++i) {
        drawFrame(pipeline.nextBuffer(), 40 + i);
        pipeline.submit();
    }
    pipeline.repeat();
    for (int waited = 0; freeLog.written < 6 && waited < 5000; ++waited)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    EXPECT_EQ(freeLog.written.load(), 6);
    EXPECT_EQ(gatedLog.written.load(), 0);
    EXPECT_EQ(pipeline.buffersInUse(), 5u);  // every frame still waits for the gated output
    open = true;
    pipeline.finish();
    const std::vector<int> expected = {40, 41, 42, 43, 44, 44};
    EXPECT_EQ(gatedLog.firstPixels, expected);
    EXPECT_EQ(freeLog.firstPixels, expected);
    std::sort(started.begin(), started.end());
    EXPECT_EQ(started, (std::vector<std::size_t>{0, 1}));  // the start hook ran on each output's thread
}

TEST(EncodePipeline, TheQueueHoldsWhatItsByteBudgetAllowsWithinBounds) {
    const std::size_t frame720 = 4u * 1280 * 720;
    EXPECT_EQ(EncodePipeline::buffersFor(1280, 720), EncodePipeline::kQueueBudgetBytes / frame720);
    EXPECT_EQ(EncodePipeline::buffersFor(1280, 720, 10 * frame720), 10u);
    EXPECT_EQ(EncodePipeline::buffersFor(7680, 4320), 3u);  // never fewer than three
    EXPECT_EQ(EncodePipeline::buffersFor(64, 48), 24u);  // nor more than 24
    EXPECT_EQ(EncodePipeline::buffersFor(0, 0), 24u);  // a degenerate size is not a division by zero
}

TEST(EncodePipeline, MisuseIsAnError) {
    Log log;
    EncodePipeline pipeline(sinks(log), 4, 4);
    EXPECT_THROW(pipeline.repeat(), RuntimeError);
    EXPECT_THROW(pipeline.submit(), RuntimeError);
    pipeline.nextBuffer();
    EXPECT_THROW(pipeline.nextBuffer(), RuntimeError);
}

}  // namespace
}  // namespace cgem::encode
