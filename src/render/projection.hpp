#pragma once
// Where the camera puts world points: shared by the 3D pass and the overlays
// that anchor labels to world points.
#include "core/draw_list.hpp"

#include <glm/glm.hpp>

namespace cgem::render {

// The distance from the eye at which the view starts: nearer is clipped away.
// A point's clip w is its distance in front of the eye.
constexpr double kNearPlane = 0.05;

// clipFromWorld for a camera and an aspect ratio (also used by tests to know
// where a world point lands).
glm::dmat4 clipFromWorld(const CameraView& camera, double aspect);

// Where a world point lands in a w x h image: pixel coordinates, x right, y
// down. `visible` is false behind the camera.
struct ScreenPoint {
    glm::dvec2 px{0};
    bool visible = false;
};
ScreenPoint projectToScreen(const CameraView& camera, const glm::dvec3& world, int width, int height);

}  // namespace cgem::render
