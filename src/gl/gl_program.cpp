#include "gl/gl_program.hpp"

#include "core/error.hpp"

#include <string>

namespace cgem::gl {

namespace {

GLuint compileShader(GLenum type, const char* source) {
    const GLuint shader = glCreateShader(type);
    if (shader == 0) throw RuntimeError("glCreateShader failed");
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096] = {};
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        glDeleteShader(shader);
        throw RuntimeError(std::string("GL shader compilation failed: ") + log);
    }
    return shader;
}

GLuint linkShaders(GLuint vs, GLuint fs) {
    const GLuint program = glCreateProgram();
    if (program == 0) throw RuntimeError("glCreateProgram failed");
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[4096] = {};
        glGetProgramInfoLog(program, sizeof log, nullptr, log);
        glDeleteProgram(program);
        throw RuntimeError(std::string("GL program link failed: ") + log);
    }
    return program;
}

}  // namespace

GLuint linkProgram(const char* vertexShader, const char* fragmentShader) {
    const GLuint vs = compileShader(GL_VERTEX_SHADER, vertexShader);
    GLuint fs = 0, program = 0;
    try {
        fs = compileShader(GL_FRAGMENT_SHADER, fragmentShader);
        program = linkShaders(vs, fs);
    } catch (...) {
        glDeleteShader(vs);
        if (fs) glDeleteShader(fs);
        throw;
    }
    // The program keeps what it needs; the shaders go when it does.
    glDeleteShader(vs);
    glDeleteShader(fs);
    checkGl("shader set-up");
    return program;
}

GLint uniformLocation(GLuint program, const char* name) {
    const GLint loc = glGetUniformLocation(program, name);
    if (loc < 0) throw RuntimeError(std::string("the GL program has no uniform '") + name + "'");
    return loc;
}

}  // namespace cgem::gl
