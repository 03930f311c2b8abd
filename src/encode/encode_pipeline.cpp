#include "encode/encode_pipeline.hpp"

#include "core/error.hpp"

#include <algorithm>

namespace cgem::encode {

EncodePipeline::EncodePipeline(std::vector<std::unique_ptr<FrameSink>> sinks, int width, int height,
                               std::size_t buffers, const std::function<void(std::size_t)>& onWorkerStart)
    : sinks_(std::move(sinks)),
      width_(width),
      height_(height),
      // Two at least: repeat() keeps the last frame while the next is drawn.
      maxBuffers_(std::max<std::size_t>(buffers, 2)) {
    for (int i = 0; i < 2; ++i) {
        buffers_.emplace_back(width_, height_);
        uses_.push_back(0);
    }
    // One thread per output: a codec that encodes inside its send call
    // (libvpx) does not hold up the others.
    next_.assign(sinks_.size(), 0);
    for (std::size_t k = 0; k < sinks_.size(); ++k)
        workers_.emplace_back([this, k, start = onWorkerStart] {
            if (start) start(k);
            run(k);
        });
}

EncodePipeline::~EncodePipeline() {
    {
        std::lock_guard lock(mutex_);
        abandon_ = true;
    }
    changed_.notify_all();
    joinWorkers();
}

void EncodePipeline::joinWorkers() {
    for (auto& worker : workers_)
        if (worker.joinable()) worker.join();
}

void EncodePipeline::rethrowFailure() {
    if (failure_) std::rethrow_exception(failure_);
}

ImageRGBA8& EncodePipeline::nextBuffer() {
    std::unique_lock lock(mutex_);
    if (lent_ != SIZE_MAX) throw RuntimeError("EncodePipeline::nextBuffer called twice without submit");
    std::size_t free = SIZE_MAX;
    bool grow = false;
    changed_.wait(lock, [&] {
        if (failure_) return true;
        for (std::size_t i = 0; i < buffers_.size(); ++i)
            if (uses_[i] == 0 && i != last_) {
                free = i;
                return true;
            }
        grow = buffers_.size() < maxBuffers_;
        return grow;
    });
    rethrowFailure();
    if (grow) {
        // Only this thread adds buffers; the encoding threads read those
        // queued before, whose references a deque's push_back keeps.
        buffers_.emplace_back(width_, height_);
        uses_.push_back(0);
        free = buffers_.size() - 1;
    }
    lent_ = free;
    return buffers_[free];
}

void EncodePipeline::send(std::size_t buffer, bool repeat) {
    {
        std::lock_guard lock(mutex_);
        rethrowFailure();
        uses_[buffer] += static_cast<int>(sinks_.size());  // one use per output
        queue_.push_back({buffer, repeat});
    }
    changed_.notify_all();
}

void EncodePipeline::submit() {
    std::size_t buffer;
    {
        std::lock_guard lock(mutex_);
        if (lent_ == SIZE_MAX) throw RuntimeError("EncodePipeline::submit without nextBuffer");
        buffer = lent_;
        lent_ = SIZE_MAX;
        last_ = buffer;
    }
    send(buffer, false);
}

void EncodePipeline::repeat() {
    if (last_ == SIZE_MAX) throw RuntimeError("EncodePipeline::repeat before any frame");
    send(last_, true);
}

void EncodePipeline::run(std::size_t k) {
    FrameSink& sink = *sinks_[k];
    for (;;) {
        Queued next;
        const ImageRGBA8* image;
        {
            std::unique_lock lock(mutex_);
            const auto waiting = [&] { return next_[k] - queueBase_ < queue_.size(); };
            changed_.wait(lock, [&] { return abandon_ || failure_ || closing_ || waiting(); });
            // Abandoned, another output failed, or closing with nothing left.
            if (abandon_ || failure_ || !waiting()) return;
            next = queue_[next_[k] - queueBase_];
            image = &buffers_[next.buffer];  // under the lock: the drawing side may be adding a buffer
        }
        try {
            // The outputs only read a queued buffer; the drawing side waits
            // for its use count to drop before lending it again.
            if (next.repeat)
                sink.writeRepeat(*image);
            else
                sink.write(*image);
        } catch (...) {
            {
                std::lock_guard lock(mutex_);
                if (!failure_) failure_ = std::current_exception();
            }
            changed_.notify_all();
            return;
        }
        {
            std::lock_guard lock(mutex_);
            --uses_[next.buffer];
            ++next_[k];
            // A frame leaves the queue once every output has written it.
            while (!queue_.empty() && *std::min_element(next_.begin(), next_.end()) > queueBase_) {
                queue_.pop_front();
                ++queueBase_;
            }
        }
        changed_.notify_all();
    }
}

void EncodePipeline::drain() {
    {
        std::lock_guard lock(mutex_);
        closing_ = true;
    }
    changed_.notify_all();
    joinWorkers();
    rethrowFailure();
}

void EncodePipeline::finish() {
    drain();
    // Every output complete before any is moved into place: one that fails
    // or is stopped leaves every final name as it was.
    for (auto& sink : sinks_) sink->complete();
    for (auto& sink : sinks_) sink->commit();
}

std::size_t EncodePipeline::buffersFor(int width, int height, std::size_t budgetBytes) {
    const std::size_t frameBytes =
        4 * static_cast<std::size_t>(std::max(width, 1)) * static_cast<std::size_t>(std::max(height, 1));
    return std::clamp<std::size_t>(budgetBytes / frameBytes, 3, 24);
}

std::size_t EncodePipeline::buffersInUse() const {
    std::lock_guard lock(mutex_);
    std::size_t n = 0;
    for (std::size_t i = 0; i < buffers_.size(); ++i)
        if (uses_[i] > 0 || i == lent_ || i == last_) ++n;
    return n;
}

std::size_t EncodePipeline::buffersMade() const {
    std::lock_guard lock(mutex_);
    return buffers_.size();
}

}  // namespace cgem::encode
