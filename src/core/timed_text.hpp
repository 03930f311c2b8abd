#pragma once
// Captions as plain data: what the scene layer makes of a scene's captions:
// and what the encoders and the WebVTT writer take.
#include <string>
#include <vector>

namespace cgem {

struct TimedText {
    double startSec = 0;
    double endSec = 0;
    std::string text;  // UTF-8, one or more lines
};

using Captions = std::vector<TimedText>;

}  // namespace cgem
