#pragma once
// WebVTT (https://www.w3.org/TR/webvtt1/): the captions file beside a video,
// which HTML5 <track> elements and most players read.
#include "core/timed_text.hpp"

#include <string>

namespace cgem::encode {

// "WEBVTT", then one numbered cue per caption: "00:00:01.500 --> 00:00:03.000"
// and its text, with &, < and > escaped (and blank lines inside a text, which
// would end the cue, dropped).
std::string webvttText(const Captions& captions);

// "HH:MM:SS.mmm", rounded to the millisecond.
std::string webvttTimestamp(double seconds);

}  // namespace cgem::encode
