#pragma once
// The lesson's named colours. Every symbol keeps one colour across all media;
// scenes name them rather than repeat RGB values.
#include "core/draw_list.hpp"

#include <map>
#include <string>

namespace cgem::scene {

const std::map<std::string, Color>& palette();

// The colour of text and uncoloured objects: dark ink on light, light on dark.
Color inkFor(const Color& background);

}  // namespace cgem::scene
