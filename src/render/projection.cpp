#include "render/projection.hpp"

#include "math/camera.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace cgem::render {

namespace {
constexpr double kFar = 200.0;
}  // namespace

glm::dmat4 clipFromWorld(const CameraView& camera, double aspect) {
    const glm::dmat4 viewFromWorld = math::lookAtGuarded(camera.eye, camera.target, camera.upHint);
    const glm::dmat4 clipFromView = glm::perspective(glm::radians(camera.fovYDeg), aspect, kNearPlane, kFar);
    return clipFromView * viewFromWorld;
}

ScreenPoint projectToScreen(const CameraView& camera, const glm::dvec3& world, int width, int height) {
    const glm::dvec4 clip = clipFromWorld(camera, static_cast<double>(width) / height) * glm::dvec4(world, 1.0);
    if (clip.w <= kNearPlane * 0.5) return {};
    const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
    // NDC y points up; image rows go down.
    return {{(ndc.x * 0.5 + 0.5) * width, (0.5 - ndc.y * 0.5) * height}, true};
}

}  // namespace cgem::render
