#include "cli/chunk_plan.hpp"

#include "core/keyframes.hpp"

#include <algorithm>

namespace cgem::cli {

std::vector<app::FrameRange> planChunks(long long frames, int fps, int chunks) {
    std::vector<app::FrameRange> out;
    if (frames <= 0 || chunks <= 0) return out;
    const long long segment = keyframeInterval(fps);
    const long long segments = (frames + segment - 1) / segment;
    const long long n = std::min<long long>(chunks, segments);
    for (long long k = 0; k < n; ++k) {
        // Segments k*S/n .. (k+1)*S/n - 1: sizes differ by at most one segment.
        const long long firstSegment = k * segments / n, endSegment = (k + 1) * segments / n;
        out.push_back({firstSegment * segment, std::min(frames, endSegment * segment) - 1});
    }
    return out;
}

}  // namespace cgem::cli
