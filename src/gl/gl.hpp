#pragma once
// The one place that includes the OpenGL headers. Functions are linked
// directly (Mesa's libOSMesa exports the whole GL 4.5 API through its dispatch
// table), so no loader is needed.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <string>

namespace cgem::gl {

// Throws RuntimeError naming `what` if glGetError reports anything.
void checkGl(const char* what);

}  // namespace cgem::gl
