#pragma once
// Reads a scene file (YAML) into the plain Scene model, strictly: unknown keys,
// wrong types, undefined names and cycles are errors naming file:line:column.
// All errors found are reported together in one InputError, one per line.
#include "core/diagnostics.hpp"
#include "scene/scene.hpp"

#include <string>

namespace cgem::scene {

// Scene files larger than this are refused before parsing.
inline constexpr std::size_t kMaxSceneFileBytes = 4u << 20;

Scene loadSceneFile(const std::string& path, const WarningSink& warn);

// `fileName` is used in messages only.
Scene loadSceneString(const std::string& text, const std::string& fileName, const WarningSink& warn);

// Parses an angle or number as the scene language writes them: 1.5, 90deg,
// 1.2rad, pi, 2pi/3, -pi/4, 3/4. Returns false if the text is not one.
bool parseNumber(const std::string& text, double& out);

}  // namespace cgem::scene
