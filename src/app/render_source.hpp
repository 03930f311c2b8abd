#pragma once
// What a render's frames are of, for the part tag concat checks (see
// encode/part_tag.hpp): the scene as it decides the pictures
// (scene::renderIdentity: not its outputs or comments), the frame size and
// rate, and every option that changes frames or packets. Parts rendered
// from other scenes or with other options never join.
#include "app/frame_options.hpp"
#include "scene/scene.hpp"

#include <string>

namespace cgem::app {

// 16 hex digits of a SHA-256 over those. `sceneText` is the bytes the scene
// was loaded from (it must parse); `settings` the scene's after the frame
// options were applied.
std::string renderSourceId(const std::string& sceneText, const scene::Settings& settings, const FrameOptions& fo);

}  // namespace cgem::app
