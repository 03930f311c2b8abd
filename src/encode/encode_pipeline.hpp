#pragma once
// Runs the outputs (colour conversion and encoding) each on its own thread,
// so the next frame is drawn while the last one is encoded. The caller draws
// into buffers the pipeline lends (a few, reused: no allocation per frame)
// and hands them over in order; every sink sees the frames in that order, so
// the bytes written are the same as writing each frame in turn.
#include "core/image.hpp"
#include "encode/frame_sink.hpp"

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace cgem::encode {

class EncodePipeline {
public:
    // Takes the sinks (opened by the caller); at most `buffers` frames of
    // width x height, at least 2: one being drawn while the others wait or
    // are encoded. More buffers let drawing run further ahead. A buffer is
    // made only when drawing is that far ahead, so memory follows the
    // queue's actual depth.
    // Each output encodes on its own thread, in frame order. `onWorkerStart`,
    // when given, runs first on each output's thread with the output's index
    // (the CLI routes stop signals there, so they interrupt a blocked write).
    EncodePipeline(std::vector<std::unique_ptr<FrameSink>> sinks, int width, int height, std::size_t buffers = 3,
                   const std::function<void(std::size_t sink)>& onWorkerStart = {});

    // How many frames of width x height to let drawing run ahead by: as many
    // as `budgetBytes` holds, from 3 to 24. The encoders do not take frames
    // at an even pace (x264 drains its lookahead at every keyframe-grid
    // restart, then fills it again without encoding), and a deeper queue
    // keeps drawing busy meanwhile.
    static std::size_t buffersFor(int width, int height, std::size_t budgetBytes = kQueueBudgetBytes);
    static constexpr std::size_t kQueueBudgetBytes = 48u << 20;
    // Without finish(): stops the thread and abandons the sinks (their
    // temporary files go; nothing reaches a final name).
    ~EncodePipeline();
    EncodePipeline(const EncodePipeline&) = delete;
    EncodePipeline& operator=(const EncodePipeline&) = delete;

    // A buffer to draw the next frame into (its old contents are stale),
    // waiting while every buffer is queued or being encoded. Rethrows the
    // error an output met, if one did.
    ImageRGBA8& nextBuffer();
    // Hands the buffer nextBuffer() gave to the outputs.
    void submit();
    // Sends the frame submitted last once more (a held frame, not drawn again).
    void repeat();
    // Waits until every frame is written and the encoding threads have ended.
    // Rethrows the error an output met. Idempotent.
    void drain();
    // drain(), then completes every sink (flush, trailer, close) and only
    // then commits them all (moving the files into place), on this thread,
    // so an output that fails or is stopped leaves all the final names as
    // they were. A caller that routed signals to the encoding
    // thread takes them back between the two (a GIF builds its palette here).
    void finish();

    std::size_t buffersInUse() const;  // for tests: never more than were made
    std::size_t buffersMade() const;  // for tests: grows with the queue's depth, up to `buffers`

private:
    void run(std::size_t sink);
    void joinWorkers();
    void send(std::size_t buffer, bool repeat);
    void rethrowFailure();  // with the lock held

    std::vector<std::unique_ptr<FrameSink>> sinks_;
    int width_, height_;
    std::size_t maxBuffers_;
    std::deque<ImageRGBA8> buffers_;  // grows up to maxBuffers_; a deque keeps lent references valid
    std::vector<int> uses_;  // per buffer: queued or being encoded
    struct Queued {
        std::size_t buffer;
        bool repeat;  // the frame before, again: FrameSink::writeRepeat
    };
    std::deque<Queued> queue_;  // in frame order, until every output has written the frame
    std::uint64_t queueBase_ = 0;  // frame number of queue_.front()
    std::vector<std::uint64_t> next_;  // per output: the frame number it writes next
    std::size_t lent_ = SIZE_MAX;  // given by nextBuffer(), not yet submitted
    std::size_t last_ = SIZE_MAX;  // submitted last (kept for repeat())
    bool closing_ = false;  // no more frames: the thread ends when the queue is empty
    bool abandon_ = false;  // the thread ends now
    std::exception_ptr failure_;
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    std::vector<std::thread> workers_;  // one per output
};

}  // namespace cgem::encode
