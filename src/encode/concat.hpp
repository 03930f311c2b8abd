#pragma once
// Joins parts made by `cgem render --frames A-B` into one file by stream
// copy: no decoding, no encoding. Parts that follow `cgem plan`'s ranges hold
// the very packets of the single render (encoders restart on the keyframe
// grid in every render), so the join decodes frame for frame to it.
#include <cstdint>
#include <string>
#include <vector>

namespace cgem::encode {

struct ConcatResult {
    std::int64_t frames = 0;  // video frames in the joined file
    bool captionsCopied = false;  // the first part's .vtt went beside the output
};

// `parts` in order; all of the output's container (.mp4, .webm or .avi), made
// with the same settings, each starting where the one before ended.
// InputError, naming the part, for anything else: another container or
// codec, other stream parameters, a gap or an overlap between parts; GIF,
// PNG sequences and Y4M cannot be joined this way. The output is written
// through a temporary: a failed join leaves nothing. A .vtt beside the first
// part (the scene's captions) is copied beside the output.
//
// With `whole`, the parts must also be all of the clip, its first frame to
// its last (a scheduler's join, where a missing last part would otherwise
// give a shorter video): what is missing is an InputError naming the frames.
ConcatResult concatParts(const std::vector<std::string>& parts, const std::string& output, bool whole = false);

}  // namespace cgem::encode
