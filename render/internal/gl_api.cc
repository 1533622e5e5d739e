#include "render/internal/gl_api.h"

#include <sstream>
#include <stdexcept>

namespace marlo::render::gl {

void CheckError(const std::string& what) {
  const GLenum error = glGetError();
  if (error == GL_NO_ERROR) return;
  std::ostringstream message;
  message << "OpenGL error 0x" << std::hex << error << " after " << what;
  throw std::runtime_error(message.str());
}

}  // namespace marlo::render::gl
