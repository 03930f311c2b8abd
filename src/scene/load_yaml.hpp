#pragma once
// Opening a scene file: read strictly (unknown keys, wrong types, undefined
// names and cycles are errors naming file:line:column, all reported together in
// one InputError, one per line), then evaluate its first and last frames once so
// a zero axis fails and a non-unit one is reported before any rendering.
#include "core/diagnostics.hpp"
#include "core/limits.hpp"
#include "scene/numbers.hpp"
#include "scene/scene.hpp"

#include <string>

namespace cgem::scene {

// `textRead`, when given, receives the bytes the scene was made from: what
// a caller keys or tags on must be these, never a second read of the file
// (which may have changed in between).
Scene loadSceneFile(const std::string& path, const WarningSink& warn, std::string* textRead = nullptr);

// A scene file's bytes, refused past kMaxSceneFileBytes (so /dev/zero or an
// endless pipe stops there); InputError naming the file otherwise.
std::string readSceneFile(const std::string& path);

// `fileName` is used in messages only.
Scene loadSceneString(const std::string& text, const std::string& fileName, const WarningSink& warn);

// Only reading: the YAML into the model, with its checks; evaluates nothing.
Scene readSceneString(const std::string& text, const std::string& fileName, const WarningSink& warn);

}  // namespace cgem::scene
