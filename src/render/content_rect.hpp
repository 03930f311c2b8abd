#pragma once
// The part of the frame a scene's triangles can touch. llvmpipe clears,
// draws and reads back every pixel of its framebuffer, and on a lesson frame
// most of them are background (the cone sweep's figure covers some 40 % of
// it, the decomposition's 15 %): drawing only this rectangle and filling the
// rest with the background colour on the CPU saves most of that work.
#include "core/image.hpp"
#include "render/mesh_builder.hpp"

#include <glm/mat4x4.hpp>

#include <vector>

namespace cgem::render {

// The pixels of a width x height frame that triangles made of `vertices`
// (world space) can cover when drawn with `clipFromWorld` (clipFromWorld()'s
// kind: w is the distance in front of the eye), grown by `margin` pixels on
// every side and clipped to the frame; the whole frame when a vertex lies
// nearer the eye than half the near plane, or behind it (its projection
// then bounds nothing).
// Empty when there are no vertices. Rows count from the framebuffer's first
// row, as glViewport and glReadPixels do.
PixelRect contentRect(const std::vector<Vertex>& vertices, const glm::mat4& clipFromWorld, int width, int height,
                      int margin);

// Sets every pixel of `image` outside `keep` to `colour`.
void fillOutside(ImageRGBA8& image, const PixelRect& keep, Rgba8 colour);

}  // namespace cgem::render
