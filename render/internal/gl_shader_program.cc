#include "render/internal/gl_shader_program.h"

#include <stdexcept>
#include <vector>

#include "render/internal/gl_api.h"

namespace marlo::render {
namespace {

GLuint Compile(const std::string& name, GLenum stage, const char* source) {
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    throw std::runtime_error("shader program '" + name + "': the " +
                             (stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                             " shader does not compile: " + log.data());
  }
  return shader;
}

}  // namespace

GlShaderProgram::GlShaderProgram(const std::string& name, const char* vertex_source,
                                 const char* fragment_source) {
  const GLuint vertex = Compile(name, GL_VERTEX_SHADER, vertex_source);
  GLuint fragment = 0;
  try {
    fragment = Compile(name, GL_FRAGMENT_SHADER, fragment_source);
  } catch (...) {
    glDeleteShader(vertex);
    throw;
  }
  program_ = glCreateProgram();
  glAttachShader(program_, vertex);
  glAttachShader(program_, fragment);
  glLinkProgram(program_);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = GL_FALSE;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetProgramiv(program_, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
    glGetProgramInfoLog(program_, length, nullptr, log.data());
    glDeleteProgram(program_);
    throw std::runtime_error("shader program '" + name + "' does not link: " + log.data());
  }
  gl::CheckError("building shader program '" + name + "'");
}

GlShaderProgram::~GlShaderProgram() { glDeleteProgram(program_); }

void GlShaderProgram::Use() const { glUseProgram(program_); }

int GlShaderProgram::Location(const char* uniform) {
  auto found = locations_.find(uniform);
  if (found != locations_.end()) return found->second;
  const int location = glGetUniformLocation(program_, uniform);
  locations_.emplace(uniform, location);
  return location;
}

// Eigen matrices are column-major like GL's, so no transpose is needed.
void GlShaderProgram::Set(const char* uniform, const Eigen::Matrix4f& value) {
  glUniformMatrix4fv(Location(uniform), 1, GL_FALSE, value.data());
}
void GlShaderProgram::Set(const char* uniform, const Eigen::Matrix3f& value) {
  glUniformMatrix3fv(Location(uniform), 1, GL_FALSE, value.data());
}
void GlShaderProgram::Set(const char* uniform, const Eigen::Vector4f& value) {
  glUniform4fv(Location(uniform), 1, value.data());
}
void GlShaderProgram::Set(const char* uniform, const Eigen::Vector3f& value) {
  glUniform3fv(Location(uniform), 1, value.data());
}
void GlShaderProgram::Set(const char* uniform, const Eigen::Vector2f& value) {
  glUniform2fv(Location(uniform), 1, value.data());
}
void GlShaderProgram::Set(const char* uniform, float value) {
  glUniform1f(Location(uniform), value);
}
void GlShaderProgram::Set(const char* uniform, int value) { glUniform1i(Location(uniform), value); }

}  // namespace marlo::render
