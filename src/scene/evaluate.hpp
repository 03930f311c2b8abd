#pragma once
// Evaluates a scene at a time: a pure function of (scene, t). Frame i of a
// render is evaluate(scene, i / fps); nothing accumulates between frames, so
// any frame can be rendered alone and output is deterministic.
#include "core/diagnostics.hpp"
#include "core/draw_list.hpp"
#include "scene/scene.hpp"
#include "scene/value.hpp"

#include <map>
#include <string>

namespace cgem::scene {

// Easing curve on u in [0, 1], mapping 0 to 0 and 1 to 1.
double ease(Easing easing, double u);

// The track's value at time t: held before the first and after the last key.
double sampleTrack(const std::vector<Keyframe>& keys, double timeSec);
// The same for a vector track, component by component.
glm::dvec3 sampleVectorTrack(const std::vector<Keyframe>& keys, double timeSec);

// The handout's warning, enforced in one place: `axis` (written at `at`) as a
// unit vector, normalized with a warning to `warn` when it is not unit; a zero
// or non-finite axis is an InputError at `at`. `role` names it in messages.
glm::dvec3 unitAxisAt(const glm::dvec3& axis, const SourceLoc& at, const WarningSink& warn, const std::string& role);

// Evaluates one expression against already-evaluated named values (and the
// built-in x, y, z, identity). Operands the operation table marks as axes are
// normalized and, when not unit, reported to `warn` with their position; zero
// axes throw InputError.
Value evaluateExpr(const Expr& expr, const Environment& env, double timeSec, const WarningSink& warn);

// All named values at time t, in dependency order.
Environment evaluateValues(const Scene& scene, double timeSec, const WarningSink& warn);

// The camera at time t: between keys, orientation by shortest-arc slerp.
CameraView evaluateCamera(const CameraDef& camera, const Environment& env, double timeSec, const WarningSink& warn);

// How visible an object's timeline makes it at t: 0 outside show: [t0, t1],
// 1 inside, easing in and out over `fade` seconds.
double timelineFactor(const Timeline& show, double timeSec);

// The frame at time t, ready for the renderer.
DrawList evaluate(const Scene& scene, double timeSec, const WarningSink& warn);

}  // namespace cgem::scene
