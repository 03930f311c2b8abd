#pragma once
// Compiling and linking the renderer's GLSL programs, with the driver's log
// in the error when they fail.
#include "gl/gl.hpp"

namespace cgem::gl {

// A program from a vertex and a fragment shader's source. Throws RuntimeError
// with the compile or link log.
GLuint linkProgram(const char* vertexShader, const char* fragmentShader);

// Every uniform is used by the shaders, so a missing one is a broken program:
// throws RuntimeError naming it.
GLint uniformLocation(GLuint program, const char* name);

}  // namespace cgem::gl
