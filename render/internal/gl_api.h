#pragma once
// Internal to marlo_render (not installed): the one place OpenGL headers come in. Debian's
// libOSMesa exports the whole GL 4.5 core API, so prototypes link directly
// against it and no loader is needed; public headers never include this.

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
// osmesa.h includes GL/gl.h; glext.h adds the post-1.1 core functions.
#include <GL/glext.h>

#include <string>

namespace marlo::render::gl {

// Throws std::runtime_error "OpenGL error <code> after <what>" if the GL
// error flag is set; called after each set-up step so failures name the step.
void CheckError(const std::string& what);

}  // namespace marlo::render::gl
