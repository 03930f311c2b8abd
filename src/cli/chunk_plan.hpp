#pragma once
// cgem plan: a scene's frames cut into N parts on the keyframe grid, for a
// scheduler to render side by side (render --frames) and join (concat). The
// cut depends only on the frame count, the frame rate and N.
#include "cli/command_support.hpp"

#include <vector>

namespace cgem::cli {

// At most `chunks` ranges covering 0..frames-1 in order, each starting on the
// grid (a multiple of keyframeInterval(fps)), as even as whole 2 s segments
// allow; fewer when there are fewer segments than chunks.
std::vector<app::FrameRange> planChunks(long long frames, int fps, int chunks);

}  // namespace cgem::cli
