#pragma once
// What of a scene file decides its pictures: the document with settings.output
// (where the pictures go) left out, in one canonical form (yaml-cpp's
// emitter: comments, spacing and flow/block style gone). cgem build keys an
// output on it, so moving an output or editing a comment renders nothing else.
#include <string>

namespace cgem::scene {

// `yamlText` must parse (load the scene first for the real errors).
std::string renderIdentity(const std::string& yamlText);

}  // namespace cgem::scene
