#pragma once
// A scene's captions as timed text: each ${...} field filled with its value at
// the caption's start (numbers as a label's template formats them).
#include "core/diagnostics.hpp"
#include "core/timed_text.hpp"
#include "scene/scene.hpp"

namespace cgem::scene {

Captions timedCaptions(const Scene& scene, const WarningSink& warn);

}  // namespace cgem::scene
